//! Texture coordinate generation (§2.11.4) and the texture matrices (§2.11.2), per vertex.
//!
//! [`TexSetup::new`] settles, when state changes, what each coordinate of each unit does
//! (pass the vertex's coordinate through, or one of the five modes with its plane) and
//! whether the unit's texture matrix is the identity (then it is skipped). `apply` only
//! computes.
//!
//! Formulas (§2.11.4), float32 in the operation order of Mesa's fixed-function vertex
//! program (ffvertex_prog.c, what llvmpipe runs):
//! - OBJECT_LINEAR: p · (xo, yo, zo, wo); EYE_LINEAR: p' · (xe, ye, ze, we), p' the eye
//!   plane as stored (already times M⁻¹); dot products summed left to right.
//! - u = (xe, ye, ze) normalised (u · 1/√(u·u); w is ignored, as Mesa does: a vertex with
//!   we ≠ 1 uses the direction of its xyz); n = the eye-space normal as lighting has it
//!   (after NORMALIZE / RESCALE_NORMAL, otherwise as transformed).
//! - r = u − n (2 (n·u)); SPHERE_MAP: m⁻¹ = ½ / √(rx² + ry² + (rz + 1)²),
//!   s = rx m⁻¹ + ½, t = ry m⁻¹ + ½. REFLECTION_MAP: (rx, ry, rz). NORMAL_MAP: (nx, ny, nz).
//!
//! Singularities: a vertex at the eye (u·u = 0) gives u = 0, so r = 0 and s = t = ½; and
//! r = (0, 0, −1) (m = 0) gives s = t = ½. That is what Mesa's own software path gives
//! (main/rastpos.c guards both; probed: glRasterPos at these points yields 0.5, 0.5 and a
//! zero reflection vector). llvmpipe's drawing path divides by zero there instead (probed
//! with a 256-texel ramp and GL_POINTS: texel 0, i.e. NaN coordinates, for r = (0,0,−1), for
//! a vertex at the eye, and for the reflection map at the eye). A zero normal needs no guard
//! here (n is only multiplied); NaN inputs give NaN or finite values, never a panic.
//! The normal-map probe there confirms NORMALIZE and RESCALE_NORMAL apply to n.

use crate::state::texgen::TexGenMode;
use crate::state::{State, MAX_TEXTURE_UNITS};
use crate::vertex::VertexIn;
use glam::{Mat4, Vec3, Vec4};

/// What one coordinate gets.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Gen {
    /// The vertex's coordinate.
    Pass,
    Object([f32; 4]),
    Eye([f32; 4]),
    Sphere,
    Reflect,
    Normal,
}

#[derive(Clone, Copy, Debug, PartialEq)]
struct UnitSetup {
    gen: [Gen; 4],
    /// The texture matrix, `None` when it is the identity.
    matrix: Option<Mat4>,
}

/// Texture-coordinate stage prepared for the current state.
#[derive(Clone, Debug)]
pub struct TexSetup {
    units: [UnitSetup; MAX_TEXTURE_UNITS],
    /// Units that generate a coordinate or have a texture matrix; the others pass through.
    work: u8,
    /// Some unit needs u and r (sphere or reflection map).
    reflect: bool,
    normal: bool,
}

impl Default for TexSetup {
    fn default() -> Self {
        let u = UnitSetup { gen: [Gen::Pass; 4], matrix: None };
        TexSetup { units: [u; MAX_TEXTURE_UNITS], work: 0, reflect: false, normal: false }
    }
}

#[inline]
fn dot3(a: Vec3, b: Vec3) -> f32 {
    a.x * b.x + a.y * b.y + a.z * b.z
}

#[inline]
fn dot4(p: &[f32; 4], v: Vec4) -> f32 {
    p[0] * v.x + p[1] * v.y + p[2] * v.z + p[3] * v.w
}

impl TexSetup {
    /// Units whose bit is clear in `units_mask` pass their coordinates through unchanged
    /// (the rasterizer does not read them).
    pub fn new(st: &State, tex_matrices: &[Mat4; MAX_TEXTURE_UNITS], units_mask: u8) -> TexSetup {
        let mut s = TexSetup::default();
        for u in 0..MAX_TEXTURE_UNITS {
            if units_mask & (1 << u) == 0 {
                continue;
            }
            let en = &st.enables.tex[u].gen;
            let coords = &st.texunits[u].gen.coords;
            let unit = &mut s.units[u];
            for i in 0..4 {
                if !en[i] {
                    continue;
                }
                let c = &coords[i];
                unit.gen[i] = match c.mode {
                    TexGenMode::ObjectLinear => Gen::Object(c.object_plane),
                    TexGenMode::EyeLinear => Gen::Eye(c.eye_plane),
                    TexGenMode::SphereMap => Gen::Sphere,
                    TexGenMode::ReflectionMap => Gen::Reflect,
                    TexGenMode::NormalMap => Gen::Normal,
                };
                s.reflect |= matches!(unit.gen[i], Gen::Sphere | Gen::Reflect);
                s.normal |= c.mode.needs_normal();
            }
            let m = tex_matrices[u];
            unit.matrix = (m != Mat4::IDENTITY).then_some(m);
            if unit.matrix.is_some() || unit.gen.iter().any(|g| *g != Gen::Pass) {
                s.work |= 1 << u;
            }
        }
        s
    }

    /// Whether `apply` needs the eye-space normal (sphere / reflection / normal maps).
    pub fn needs_normal(&self) -> bool {
        self.normal
    }

    /// Write s, t, r, q of every unit into `out` (4 × MAX_TEXTURE_UNITS floats).
    #[inline]
    pub fn apply(&self, v: &VertexIn, eye: Vec4, normal: Vec3, out: &mut [f32]) {
        for u in 0..MAX_TEXTURE_UNITS {
            out[4 * u..4 * u + 4].copy_from_slice(&v.tex[u]);
        }
        if self.work == 0 {
            return;
        }
        let (r, inv_m) = if self.reflect { reflection(eye, normal) } else { (Vec3::ZERO, 0.0) };
        let obj = Vec4::from_array(v.pos);
        for u in 0..MAX_TEXTURE_UNITS {
            if self.work & (1 << u) == 0 {
                continue;
            }
            let unit = &self.units[u];
            let o = &mut out[4 * u..4 * u + 4];
            for i in 0..4 {
                o[i] = match unit.gen[i] {
                    Gen::Pass => o[i],
                    Gen::Object(p) => dot4(&p, obj),
                    Gen::Eye(p) => dot4(&p, eye),
                    Gen::Sphere => r[i] * inv_m + 0.5,
                    Gen::Reflect => r[i],
                    Gen::Normal => normal[i],
                };
            }
            if let Some(m) = &unit.matrix {
                let t = *m * Vec4::new(o[0], o[1], o[2], o[3]);
                o.copy_from_slice(&t.to_array());
            }
        }
    }
}

/// The reflection vector r = u − 2 (n·u) n and the sphere map's ½ / √(rx² + ry² + (rz+1)²)
/// (0 where that root is 0).
#[inline]
fn reflection(eye: Vec4, n: Vec3) -> (Vec3, f32) {
    let e = eye.truncate();
    let len2 = dot3(e, e);
    let u = if len2 > 0.0 { e * (1.0 / len2.sqrt()) } else { Vec3::ZERO };
    let nu = dot3(n, u);
    let two_nu = nu + nu;
    let r = u - n * two_nu;
    let f = r + Vec3::Z;
    let m2 = dot3(f, f);
    let inv_m = if m2 > 0.0 { (1.0 / m2.sqrt()) * 0.5 } else { 0.0 };
    (r, inv_m)
}

#[cfg(test)]
mod tests;
