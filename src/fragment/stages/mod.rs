//! The specialised stage functions and their selection from [`Consts`].
//!
//! Every stage loops over one chunk of a span. Const generic parameters carry the GL state
//! the loop depends on (a `u8` holds an enum's discriminant, 0 often meaning "off"); the
//! shared op functions take those as runtime enums and are inlined, so each instance
//! compiles to a loop without state tests. Selection (`Stages::select`) runs once per state
//! change; only the combinations listed there are instantiated, everything else uses a
//! runtime-parameterised variant of the same stage. The selection and the chunk loop that
//! runs the chosen stages are select.rs.

use super::convert::{depth_fixed_narrow, unorm8x4, NARROW_MAX};
use super::ops::depth::depth_body;
use super::ops::fog::{self, FogK};
use super::ops::{alpha, blend, depth, stencil, write};
use super::texturing::{self, TexScratch};
use super::{eval, row_part, Consts, CHUNK};
use crate::framebuffer::{pack_rgba, ColorFormat, FbView};
use crate::raster::{var, Planes};
use crate::simd::{multiversion, Isa};
use crate::state::fragment::{CompareFunc, FogMode};

mod select;
pub(crate) use select::Stages;

/// Row parts (b·yc + c) of every plane a span needs.
pub(crate) struct Rows {
    pub y: i32,
    pub z: f32,
    pub inv_w: f32,
    pub col: [f32; 8],
    pub fog: f32,
}

impl Rows {
    #[inline]
    pub fn new(p: &Planes, y: i32) -> Rows {
        let yc = y as f32 + 0.5;
        let mut col = [0.0; 8];
        for (i, c) in col.iter_mut().enumerate() {
            *c = row_part(&p.var[var::COLOR + i], yc);
        }
        Rows { y, z: row_part(&p.z, yc), inv_w: row_part(&p.inv_w, yc), col, fog: row_part(&p.var[var::FOG], yc) }
    }

    /// Only the depth plane's row part (`y` and `z`; the rest zero): all the depth and
    /// stencil stages read. [`Rows::complete`] adds the others.
    #[inline]
    pub fn depth_only(p: &Planes, y: i32) -> Rows {
        Rows { y, z: row_part(&p.z, y as f32 + 0.5), inv_w: 0.0, col: [0.0; 8], fog: 0.0 }
    }

    /// The row parts [`Rows::depth_only`] left out, the same values as [`Rows::new`].
    #[inline]
    pub fn complete(&mut self, p: &Planes) {
        *self = Rows::new(p, self.y);
    }
}

/// Colour of one untextured fragment: primary colour (perspective-correct), colour sum,
/// clamp to [0, 1] (§3.9), fog. (Textured fragments are shaded by chunk: [`shade_tex`].)
#[inline(always)]
pub(crate) fn shade_pixel(_k: &Consts, p: &Planes, r: &Rows, xc: f32, color_sum: bool, fog_mode: Option<FogMode>, fk: &FogK) -> [f32; 4] {
    let w = 1.0 / eval(&p.inv_w, xc, r.inv_w);
    let mut c = [0.0f32; 4];
    for (i, ci) in c.iter_mut().enumerate() {
        *ci = eval(&p.var[var::COLOR + i], xc, r.col[i]) * w;
    }
    if color_sum {
        for (i, ci) in c.iter_mut().enumerate().take(3) {
            *ci += eval(&p.var[var::SPEC + i], xc, r.col[4 + i]) * w;
        }
    }
    for ci in c.iter_mut() {
        *ci = super::convert::sat01(*ci);
    }
    if let Some(mode) = fog_mode {
        let fc = eval(&p.var[var::FOG], xc, r.fog) * w;
        fog::apply(fk, fog::factor(mode, fk, fc), &mut c);
    }
    c
}


/// One chunk of a span: pixels x0 .. x0 + n of row y. The colour is kept as one array per
/// channel (structure of arrays) so that the stage loops vectorise. It lives in the
/// [`super::FragmentSink`] and is reused from span to span; the stages write every
/// `rgba[..][..n]` and `alive[..n]` before they read them.
pub(crate) struct Chunk {
    pub x0: i32,
    pub n: usize,
    pub alive: [bool; CHUNK],
    pub rgba: [[f32; CHUNK]; 4],
    /// The current primitive's colour when it is provably constant (`flat.rs`), packed
    /// RGBA8 before quantisation; set per primitive by the sinks, None otherwise.
    pub flat: Option<u32>,
    /// The texturing stage's scratch (coordinates, texels, combiner arguments).
    pub tex: Box<TexScratch>,
}

impl Chunk {
    pub fn new() -> Chunk {
        Chunk { x0: 0, n: 0, alive: [false; CHUNK], rgba: [[0.0; CHUNK]; 4], flat: None, tex: TexScratch::new() }
    }
    #[inline(always)]
    pub(crate) fn xc(&self, i: usize) -> f32 {
        (self.x0 + i as i32) as f32 + 0.5
    }
    /// `n`, known to the compiler to be at most [`CHUNK`] (no bounds checks in the loops).
    #[inline(always)]
    pub(crate) fn len(&self) -> usize {
        self.n.min(CHUNK)
    }
    /// Eight flags per step (the byte-wise fold was a tenth of a short-span frame's
    /// stage time).
    pub(crate) fn any_alive(&self) -> bool {
        let a = &self.alive[..self.len()];
        let mut words = a.chunks_exact(8);
        let mut any = 0u64;
        for w in &mut words {
            any |= u64::from_ne_bytes(std::array::from_fn(|i| w[i] as u8));
        }
        any != 0 || words.remainder().iter().any(|&b| b)
    }
}

const FOG_NONE: FogK = FogK { mode: FogMode::Exp, density: 0.0, end: 0.0, scale: 0.0, color: [0.0; 3] };

/// The stage types whose instances are compiled per level (`multiversion!`) take the level
/// the stages were chosen for first.
pub(crate) type ShadeFn = fn(Isa, &Consts, &Planes, &Rows, &mut Chunk);
pub(crate) type AlphaFn = fn(&Consts, &mut Chunk);
/// (consts, planes, rows, chunk, depth row, stencil row, face: 0 front / 1 back)
/// Returns whether any fragment of the chunk is still alive.
pub(crate) type ZsFn = fn(Isa, &Consts, &Planes, &Rows, &mut Chunk, &mut [u32], &mut [u8], usize) -> bool;
pub(crate) type WriteFn = fn(Isa, &Consts, &Chunk, &mut [u32]);

/// Shades every pixel of the chunk, dead or alive (no branch per pixel, so the loop
/// vectorises; the colour of a dead pixel is never written). FOG: 0 = off, 1 + FogMode
/// discriminant.
#[inline(always)]
fn shade_body<const SPEC: bool, const FOG: u8>(k: &Consts, p: &Planes, r: &Rows, c: &mut Chunk) {
    let mode = if FOG == 0 { None } else { Some(FogMode::from_u8(FOG - 1)) };
    let fk = k.fog.as_ref().unwrap_or(&FOG_NONE);
    let n = c.len();
    let x0 = c.x0;
    let [cr, cg, cb, ca] = &mut c.rgba;
    for i in 0..n {
        let xc = (x0 + i as i32) as f32 + 0.5;
        let [r_, g_, b_, a_] = shade_pixel(k, p, r, xc, SPEC, mode, fk);
        cr[i] = r_;
        cg[i] = g_;
        cb[i] = b_;
        ca[i] = a_;
    }
}

multiversion! {
/// Shading with texturing (§3.8–3.10), one chunk at a time: the primary colour of every
/// pixel, the texture units (`texturing::apply`), then the colour sum, the clamp and fog as
/// in [`shade_pixel`]. Which of those run is decided once per chunk, not per pixel.
/// Compiled for every level; the same float operations lane for lane (Rust never contracts
/// a·b + c into an FMA), so the same bits.
pub(crate) fn shade_tex(k: &Consts, p: &Planes, r: &Rows, c: &mut Chunk) = shade_tex_body;
}

#[inline(always)]
fn shade_tex_body(k: &Consts, p: &Planes, r: &Rows, c: &mut Chunk) {
    let n = c.len();
    let x0 = c.x0;
    let mut w = [0.0f32; CHUNK];
    // Whole blocks of 16 lanes (`texturing::lanes16`); lanes n.. are never read.
    texturing::lanes16!(n, i, {
        let xc = (x0 + i as i32) as f32 + 0.5;
        w[i] = 1.0 / eval(&p.inv_w, xc, r.inv_w);
        for ch in 0..4 {
            c.rgba[ch][i] = eval(&p.var[var::COLOR + ch], xc, r.col[ch]) * w[i];
        }
    });
    if let Some(tk) = &k.tex {
        // w[i] = 1/(1/w) in lanes 0.. (whole blocks of 16), which `apply` may reuse.
        texturing::apply(&tk.0, p, x0, r.y, n, &mut c.rgba, &mut c.tex);
    }
    if k.color_sum {
        for i in 0..n {
            let xc = (x0 + i as i32) as f32 + 0.5;
            for ch in 0..3 {
                c.rgba[ch][i] += eval(&p.var[var::SPEC + ch], xc, r.col[4 + ch]) * w[i];
            }
        }
    }
    for ch in c.rgba.iter_mut() {
        texturing::lanes16!(n, i, {
            ch[i] = super::convert::sat01(ch[i]);
        });
    }
    if let Some(fk) = &k.fog {
        for i in 0..n {
            let xc = (x0 + i as i32) as f32 + 0.5;
            let fc = eval(&p.var[var::FOG], xc, r.fog) * w[i];
            let mut px = [c.rgba[0][i], c.rgba[1][i], c.rgba[2][i], c.rgba[3][i]];
            fog::apply(fk, fog::factor(fk.mode, fk, fc), &mut px);
            for ch in 0..4 {
                c.rgba[ch][i] = px[ch];
            }
        }
    }
}

multiversion! {
/// [`shade_tex`] for one unit with the classic MODULATE ([`texturing::TexK::is_modulate`]),
/// no colour sum and no fog: the texels first, then the primary colour, the modulation and
/// both clamps in one pass over the chunk (`shade_tex` makes four). The same operations on
/// the same values in the same order, so the same bits (tested against the general path).
pub(crate) fn shade_modulate(k: &Consts, p: &Planes, r: &Rows, c: &mut Chunk) = shade_modulate_body;
}

multiversion! {
/// [`shade_body`] at every level.
fn shade<const SPEC: bool, const FOG: u8>(k: &Consts, p: &Planes, r: &Rows, c: &mut Chunk) = shade_body;
}

#[inline(always)]
fn shade_modulate_body(k: &Consts, p: &Planes, r: &Rows, c: &mut Chunk) {
    let Some(tk) = &k.tex else { return };
    let Some(u) = tk.0.units.first() else { return };
    let n = c.len();
    let x0 = c.x0;
    let mut t = [0u32; CHUNK];
    texturing::sample_direct(&tk.0, p, x0, r.y, n, &mut c.tex, &mut t);
    let (sr, sa) = (u.env.rgb.scale, u.env.alpha.scale);
    // Whole blocks of 16 lanes (`texturing::lanes16`); lanes n.. are never read.
    texturing::lanes16!(n, i, {
        let xc = (x0 + i as i32) as f32 + 0.5;
        let w = 1.0 / eval(&p.inv_w, xc, r.inv_w);
        for ch in 0..4 {
            let col = eval(&p.var[var::COLOR + ch], xc, r.col[ch]) * w;
            let sc = if ch < 3 { sr } else { sa };
            c.rgba[ch][i] = super::convert::sat01((col * texturing::unorm(t[i], ch) * sc).clamp(0.0, 1.0));
        }
    });
}

/// (consts, planes, rows, chunk, depth row, colour row)
type FusedFn = fn(Isa, &Consts, &Planes, &Rows, &mut Chunk, &mut [u32], &mut [u32]);

multiversion! {
/// The common opaque path in one stage: the depth test of [`depth`] (≤ 24 bits, depth
/// writes on), then shading and an unmasked, unblended colour write in a single loop (the
/// colour never goes through the chunk). The same operations as the separate stages, so
/// the same pixels (the equivalence tests cover it like every other path).
/// `QUANT`: the colour format needs quantisation (RGB, 565); RGBA8 skips the identity.
/// Compiled for every level (eight pixels per instruction at AVX2); the same IEEE
/// operations, so the same bits.
fn fused<const F: u8, const SPEC: bool, const QUANT: bool>(k: &Consts, p: &Planes, r: &Rows, c: &mut Chunk, d: &mut [u32], row: &mut [u32]) = fused_body;
}

#[inline(always)]
fn fused_body<const F: u8, const SPEC: bool, const QUANT: bool>(k: &Consts, p: &Planes, r: &Rows, c: &mut Chunk, d: &mut [u32], row: &mut [u32]) {
    if !depth_body::<F, true, true>(k, p, r, c, d, &mut [], 0) {
        return;
    }
    let q = k.quant;
    let n = c.len();
    let x0 = c.x0;
    let row = &mut row[..n];
    let alive = &c.alive[..n];
    for i in 0..n {
        let xc = (x0 + i as i32) as f32 + 0.5;
        let v = pack_rgba(unorm8x4(shade_pixel(k, p, r, xc, SPEC, None, &FOG_NONE)));
        let v = if QUANT { q.apply(v) } else { v };
        let old = row[i];
        row[i] = if alive[i] { v } else { old };
    }
}

/// (consts, depth plane, packed colour, edges, pixel bounds, band): a constant-colour
/// triangle's spans in the band's rows, through the fused constant-colour path.
pub(crate) type FlatPolyFn = fn(&Consts, &crate::raster::Plane, u32, &[crate::raster::edge::Edge; 3], (i32, i32, i32, i32), &mut FbView);

/// (consts, planes, z row part, packed colour, chunk, depth row, colour row)
pub(crate) type FusedFlatFn = fn(Isa, &Consts, &Planes, f32, u32, &mut Chunk, &mut [u32], &mut [u32]);

multiversion! {
/// [`fused`] for a primitive of constant colour `v` ([`super::flat`] proved every fragment
/// gets it): the same depth test, then `v` written where it passed — no 1/w, no colour planes.
fn fused_flat<const F: u8, const QUANT: bool>(k: &Consts, p: &Planes, rz: f32, v: u32, c: &mut Chunk, d: &mut [u32], row: &mut [u32]) = fused_flat_body;
}

#[inline(always)]
fn fused_flat_body<const F: u8, const QUANT: bool>(k: &Consts, p: &Planes, rz: f32, v: u32, c: &mut Chunk, d: &mut [u32], row: &mut [u32]) {
    let f = CompareFunc::from_u8(F);
    let maxf = k.depth.map_or(0.0, |d| d.max) as f32;
    let v = if QUANT { k.quant.apply(v) } else { v };
    let n = c.len();
    let x0 = c.x0;
    let d = &mut d[..n];
    let row = &mut row[..n];
    // The depth loop of `depth_body` (the same test), with the colour write folded in.
    for i in 0..n {
        let xc = (x0 + i as i32) as f32 + 0.5;
        let z = depth_fixed_narrow(eval(&p.z, xc, rz), maxf);
        let pass = depth::test_one(f, true, true, z, &mut d[i]);
        let oc = row[i];
        row[i] = if pass { v } else { oc };
    }
}
