//! The per-vertex stages (§2.11–2.14) for a batch: object → eye → clip coordinates, the
//! eye-space normal, lighting, user clip distances, the fog coordinate and texture
//! coordinates, written as [`ClipVertex`]es.
//!
//! [`TnlSetup::new`] runs when state changes and settles every choice (normal mode, lit or
//! unlit and which lighting routine, enabled clip planes); [`TnlSetup::run`] only computes.
//!
//! As Mesa's fixed-function vertex program (ffvertex_prog.c), in float32:
//! - clip = (P·M)·v with the product P·M formed once; eye = M·v (the MAD chain
//!   x·c0 + y·c1 + z·c2 + w·c3).
//! - Normals: n_eye = (M⁻¹)ᵀ n using the upper 3×3 of the 4×4 inverse (identity if M is
//!   singular, as Mesa's matrix code falls back to); then NORMALIZE (n · rsq(n·n)) or, when
//!   only RESCALE_NORMAL is on, n · 1/√(m⁻¹₃₁² + m⁻¹₃₂² + m⁻¹₃₃²) (third row of M⁻¹; 1 when
//!   that sum is below 1e-12). Mesa lights in object space when the modelview preserves
//!   lengths and no light is positional; that is the same result up to rounding.
//! - Fog coordinate: |z_eye| (Mesa's default fog distance mode EYE_PLANE_ABSOLUTE; not the
//!   radial distance) when FOG_COORD_SRC is FRAGMENT_DEPTH; the vertex's fog coordinate as
//!   given when it is FOG_COORD (§3.10).
//! - User clip distances: eye-space plane · eye position (Mesa uses clip-space planes with
//!   clip coordinates; the same value up to rounding); 0 for disabled planes.
//! - Unlit: both colours are the vertex colour clamped to [0, 1]; both secondary colours
//!   are the vertex's secondary colour clamped to [0, 1] (§2.14.1: used only by the colour
//!   sum, GL_COLOR_SUM).
//!   When lighting is one-sided, BACK = FRONT, so primitive assembly can always choose by
//!   facing.

use super::lighting::{LightSetup, LitInput};
use super::texgen::TexSetup;
use super::{slot, ClipVertex};
use crate::state::{State, MAX_CLIP_PLANES, MAX_TEXTURE_UNITS};
use crate::vertex::VertexIn;
use glam::{Mat4, Vec3, Vec4};

#[derive(Clone, Copy, Debug, PartialEq)]
enum NormalMode {
    AsIs,
    Rescale(f32),
    Normalize,
}

/// Per-vertex work prepared for the current state.
pub struct TnlSetup {
    modelview: Mat4,
    mvp: Mat4,
    /// Columns of M⁻¹'s upper 3×3: n_eye[i] = n · normal_cols[i].
    normal_cols: [Vec3; 3],
    normal_mode: NormalMode,
    need_normal: bool,
    light: Option<LightSetup>,
    planes: [[f32; 4]; MAX_CLIP_PLANES],
    /// Bit i: user clip plane i is enabled.
    pub user_mask: u8,
    tex: TexSetup,
    /// FOG_COORD_SRC is FOG_COORD: the fog slot takes the vertex's fog coordinate.
    fog_coord: bool,
}

fn dot4(a: [f32; 4], b: [f32; 4]) -> f32 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]
}

fn clamp01(c: [f32; 4]) -> [f32; 4] {
    c.map(|x| x.max(0.0).min(1.0))
}

impl TnlSetup {
    /// `tex_matrices`: the top of each unit's texture matrix stack; `units_mask`: bit u set
    /// when unit u's coordinates are used (the others may pass through unchanged).
    pub fn new(
        st: &State,
        modelview: &Mat4,
        projection: &Mat4,
        tex_matrices: &[Mat4; MAX_TEXTURE_UNITS],
        units_mask: u8,
    ) -> TnlSetup {
        let inv = crate::matrix::inverse(modelview).unwrap_or(Mat4::IDENTITY);
        let normal_cols = [inv.x_axis.truncate(), inv.y_axis.truncate(), inv.z_axis.truncate()];
        let normal_mode = if st.enables.normalize {
            NormalMode::Normalize
        } else if st.enables.rescale_normal {
            let f = inv.x_axis.z * inv.x_axis.z
                + inv.y_axis.z * inv.y_axis.z
                + inv.z_axis.z * inv.z_axis.z;
            NormalMode::Rescale(if f < 1e-12 { 1.0 } else { 1.0 / f.sqrt() })
        } else {
            NormalMode::AsIs
        };
        let light = st.enables.lighting.then(|| LightSetup::new(st));
        let tex = TexSetup::new(st, tex_matrices, units_mask);
        let mut user_mask = 0u8;
        let mut planes = [[0.0f32; 4]; MAX_CLIP_PLANES];
        for i in 0..MAX_CLIP_PLANES {
            if st.enables.clip_plane[i] {
                user_mask |= 1 << i;
                planes[i] = st.transform.clip_planes[i].map(|x| x as f32);
            }
        }
        TnlSetup {
            modelview: *modelview,
            mvp: *projection * *modelview,
            normal_cols,
            normal_mode,
            need_normal: light.is_some() || tex.needs_normal(),
            light,
            planes,
            user_mask,
            tex,
            fog_coord: st.fog.coord_src == crate::state::fragment::FogCoordSrc::FogCoord,
        }
    }

    /// Whether lighting is on (the colours come from [`LightSetup`]).
    #[cfg_attr(not(feature = "internals"), allow(dead_code))] // for the tests and benches
    pub fn lit(&self) -> bool {
        self.light.is_some()
    }

    #[inline]
    fn eye_normal(&self, n: [f32; 3]) -> Vec3 {
        let n = Vec3::from_array(n);
        let c = &self.normal_cols;
        let ne = Vec3::new(n.dot(c[0]), n.dot(c[1]), n.dot(c[2]));
        match self.normal_mode {
            NormalMode::AsIs => ne,
            NormalMode::Rescale(f) => ne * f,
            NormalMode::Normalize => ne * (1.0 / ne.dot(ne).sqrt()),
        }
    }

    /// Transform and light `input`, replacing the contents of `out`.
    ///
    /// Vertex reuse: a vertex's result depends only on its inputs, and indexed draws (and
    /// meshes drawn as triangle lists) repeat vertices. With lighting on — where the work
    /// is — a small direct-mapped cache keyed by the input's bits gives a repeated vertex a
    /// copy of the first one's result: the same bits as computing it again.
    pub fn run(&self, _st: &State, input: &[VertexIn], out: &mut Vec<ClipVertex>) {
        out.clear();
        out.reserve(input.len());
        if self.light.is_none() || input.len() < 6 {
            for v in input {
                self.push_vertex(v, out);
            }
            return;
        }
        const SLOTS: usize = 128;
        // Index into `input` / `out` of the vertex last stored in each slot.
        let mut slot = [u32::MAX; SLOTS];
        for (i, v) in input.iter().enumerate() {
            let h = vertex_hash(v) as usize % SLOTS;
            let j = slot[h] as usize;
            if j < i && same_bits(&input[j], v) {
                let cv = out[j];
                out.push(cv);
            } else {
                slot[h] = i as u32;
                self.push_vertex(v, out);
            }
        }
    }

    /// [`TnlSetup::vertex`] built in place at the end of `out` (no copy of the struct).
    #[inline]
    fn push_vertex(&self, v: &VertexIn, out: &mut Vec<ClipVertex>) {
        out.push(ClipVertex::default());
        if let Some(cv) = out.last_mut() {
            self.vertex_into(v, cv);
        }
    }

    #[cfg(test)]
    fn vertex(&self, v: &VertexIn) -> ClipVertex {
        let mut cv = ClipVertex::default();
        self.vertex_into(v, &mut cv);
        cv
    }

    /// The vertex `v` into `cv`, which holds `ClipVertex::default()`.
    #[inline]
    fn vertex_into(&self, v: &VertexIn, cv: &mut ClipVertex) {
        let obj = Vec4::from_array(v.pos);
        let eye = self.modelview * obj;
        cv.clip = (self.mvp * obj).to_array();
        cv.edge = v.edge;
        let e = eye.to_array();
        for i in 0..MAX_CLIP_PLANES {
            if self.user_mask & (1 << i) != 0 {
                cv.user[i] = dot4(self.planes[i], e);
            }
        }
        let normal = if self.need_normal { self.eye_normal(v.normal) } else { Vec3::Z };
        let a = &mut cv.attr;
        match &self.light {
            Some(ls) => {
                let o = ls.light(&LitInput { eye, normal, color: Vec4::from_array(v.color) });
                a[slot::FRONT..slot::FRONT + 4].copy_from_slice(&o.front);
                a[slot::BACK..slot::BACK + 4].copy_from_slice(&o.back);
                a[slot::FRONT_SPEC..slot::FRONT_SPEC + 4].copy_from_slice(&o.front_spec);
                a[slot::BACK_SPEC..slot::BACK_SPEC + 4].copy_from_slice(&o.back_spec);
            }
            None => {
                let c = clamp01(v.color);
                a[slot::FRONT..slot::FRONT + 4].copy_from_slice(&c);
                a[slot::BACK..slot::BACK + 4].copy_from_slice(&c);
                let [r, g, b] = v.secondary;
                let s = clamp01([r, g, b, 0.0]);
                a[slot::FRONT_SPEC..slot::FRONT_SPEC + 4].copy_from_slice(&s);
                a[slot::BACK_SPEC..slot::BACK_SPEC + 4].copy_from_slice(&s);
            }
        }
        a[slot::FOG] = if self.fog_coord { v.fog } else { eye.z.abs() };
        self.tex.apply(v, eye, normal, &mut a[slot::TEX..slot::COUNT]);
    }
}

/// Whether `a` and `b` have the same bits in every input of [`TnlSetup::vertex`] (floats
/// compared as bits: -0 ≠ +0 and a NaN equals itself, so equal means identical computations).
/// The position comes first: different vertices differ there almost always.
#[inline]
fn same_bits(a: &VertexIn, b: &VertexIn) -> bool {
    let eq = |x: &[f32], y: &[f32]| x.iter().zip(y).all(|(p, q)| p.to_bits() == q.to_bits());
    eq(&a.pos, &b.pos)
        && eq(&a.normal, &b.normal)
        && eq(&a.color, &b.color)
        && a.tex.iter().zip(&b.tex).all(|(p, q)| eq(p, q))
        && a.edge == b.edge
        && eq(&a.secondary, &b.secondary)
        && a.fog.to_bits() == b.fog.to_bits()
}

/// Slot hash of a vertex: its position and normal bits, FNV-style.
#[inline]
fn vertex_hash(v: &VertexIn) -> u32 {
    v.pos.iter().chain(&v.normal).fold(0x811C_9DC5u32, |h, x| (h ^ x.to_bits()).wrapping_mul(0x0100_0193))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::state::State;

    fn vert(pos: [f32; 4]) -> VertexIn {
        VertexIn {
            pos,
            normal: [0.0, 0.0, 1.0],
            color: [0.25, 0.5, 0.75, 1.0],
            tex: [
                [1.0, 2.0, 3.0, 4.0],
                [5.0, 6.0, 7.0, 8.0],
                [0.0, 0.0, 0.0, 1.0],
                [0.5, 0.5, 0.5, 1.0],
            ],
            edge: false,
            secondary: [0.0; 3],
            fog: 0.0,
        }
    }

    #[test]
    fn clip_coords_distances_fog_texcoords_edge() {
        let mut st = State::default();
        st.enables.clip_plane[1] = true;
        st.transform.clip_planes[1] = [1.0, 0.0, 0.0, 0.5]; // x_eye + 0.5 ≥ 0
        st.transform.clip_planes[2] = [0.0, 1.0, 0.0, 0.0]; // disabled
        let mv = Mat4::from_translation(Vec3::new(1.0, 0.0, -4.0));
        let proj = crate::matrix::frustum(-1.0, 1.0, -1.0, 1.0, 1.0, 10.0).unwrap();
        let t = TnlSetup::new(&st, &mv, &proj, &[Mat4::IDENTITY; MAX_TEXTURE_UNITS], 0xF);
        assert_eq!(t.user_mask, 0b10);
        let mut out = Vec::new();
        t.run(&st, &[vert([-2.0, 1.0, 0.0, 1.0])], &mut out);
        let v = &out[0];
        let eye = Vec4::new(-1.0, 1.0, -4.0, 1.0);
        let want = proj * eye;
        for i in 0..4 {
            assert!((v.clip[i] - want[i]).abs() < 1e-5, "{:?} vs {want:?}", v.clip);
        }
        assert_eq!(v.user, [0.0, -0.5, 0.0, 0.0, 0.0, 0.0]);
        assert_eq!(v.attr[slot::FOG], 4.0);
        assert_eq!(&v.attr[slot::FRONT..slot::FRONT + 4], &[0.25, 0.5, 0.75, 1.0]);
        assert_eq!(&v.attr[slot::BACK..slot::BACK + 4], &[0.25, 0.5, 0.75, 1.0]);
        assert_eq!(&v.attr[slot::FRONT_SPEC..slot::FRONT_SPEC + 4], &[0.0; 4]);
        assert_eq!(&v.attr[slot::TEX + 4..slot::TEX + 8], &[5.0, 6.0, 7.0, 8.0]);
        assert!(!v.edge);
        assert!(!t.lit());
    }

    /// Unlit, the secondary colour goes clamped to both secondary slots (§2.14.1, used by
    /// GL_COLOR_SUM); FOG_COORD_SRC = FOG_COORD puts the vertex's fog coordinate, as given,
    /// in the fog slot (§3.10) instead of |z_eye|.
    #[test]
    fn unlit_secondary_colour_and_fog_coordinate() {
        let mut st = State::default();
        let mv = Mat4::from_translation(Vec3::new(0.0, 0.0, -4.0));
        let mut v = vert([0.0, 0.0, 0.0, 1.0]);
        v.secondary = [0.5, 1.5, -0.25];
        v.fog = -3.5;
        let mut out = Vec::new();
        TnlSetup::new(&st, &mv, &Mat4::IDENTITY, &[Mat4::IDENTITY; MAX_TEXTURE_UNITS], 0).run(&st, &[v], &mut out);
        assert_eq!(&out[0].attr[slot::FRONT_SPEC..slot::FRONT_SPEC + 3], &[0.5, 1.0, 0.0]);
        assert_eq!(&out[0].attr[slot::BACK_SPEC..slot::BACK_SPEC + 3], &[0.5, 1.0, 0.0]);
        assert_eq!(out[0].attr[slot::FOG], 4.0, "FRAGMENT_DEPTH: |z_eye|");
        st.fog.coord_src = crate::state::fragment::FogCoordSrc::FogCoord;
        TnlSetup::new(&st, &mv, &Mat4::IDENTITY, &[Mat4::IDENTITY; MAX_TEXTURE_UNITS], 0).run(&st, &[v], &mut out);
        assert_eq!(out[0].attr[slot::FOG], -3.5, "FOG_COORD: the coordinate as given");
    }

    /// Repeated vertices (as indexed draws give) are served from the reuse cache: the
    /// results equal vertex-by-vertex computation bit for bit, -0/+0 and NaN included.
    #[test]
    fn reused_vertices_match_computed_ones() {
        let mut st = State::default();
        st.enables.lighting = true;
        st.enables.light[0] = true;
        let mv = Mat4::from_rotation_x(0.3) * Mat4::from_translation(Vec3::new(0.1, 0.0, -4.0));
        let t = TnlSetup::new(&st, &mv, &crate::matrix::frustum(-1.0, 1.0, -1.0, 1.0, 1.0, 10.0).unwrap(), &[Mat4::IDENTITY; MAX_TEXTURE_UNITS], 0xF);
        let mut base: Vec<VertexIn> = (0..40).map(|i| {
            let mut v = vert([i as f32 * 0.1, (i * 7 % 5) as f32 * 0.2, 0.3, 1.0]);
            v.normal = [0.0, (i as f32).sin(), (i as f32).cos()];
            v
        }).collect();
        base[3].pos[2] = -0.0;
        base[4].pos[2] = 0.0;
        base[5].normal[0] = f32::NAN;
        let input: Vec<VertexIn> = (0..600).map(|k| base[(k * 13 + k / 7) % base.len()]).collect();
        let mut got = Vec::new();
        t.run(&st, &input, &mut got);
        let want: Vec<ClipVertex> = input.iter().map(|v| t.vertex(v)).collect();
        let bits = |c: &ClipVertex| (c.clip.map(f32::to_bits), c.user.map(f32::to_bits), c.attr.map(f32::to_bits), c.edge);
        assert_eq!(got.len(), want.len());
        for (i, (g, w)) in got.iter().zip(&want).enumerate() {
            assert_eq!(bits(g), bits(w), "vertex {i}");
        }
    }

    #[test]
    fn singular_modelview_does_not_produce_nan_normals() {
        let mut st = State::default();
        st.enables.lighting = true;
        st.enables.light[0] = true;
        let mv = Mat4::from_scale(Vec3::new(1.0, 1.0, 0.0));
        let t = TnlSetup::new(&st, &mv, &Mat4::IDENTITY, &[Mat4::IDENTITY; MAX_TEXTURE_UNITS], 0xF);
        let mut out = Vec::new();
        t.run(&st, &[vert([0.0, 0.0, 0.0, 1.0])], &mut out);
        // Mesa falls back to the identity inverse: the normal is used as given.
        assert!((out[0].attr[slot::FRONT] - 0.84).abs() < 1e-6, "{:?}", &out[0].attr[..4]);
    }
}
