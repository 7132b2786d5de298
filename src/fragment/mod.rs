//! The per-fragment pipeline (§3.8–§4.1), run on the spans the rasterizer produces.
//!
//! Files: one per fragment operation in `ops/` (fog, alpha, stencil, depth, blend, write),
//! `texturing.rs` (coordinates and environments), `stages/` (the stage chunk loops and their
//! selection), `general.rs` (the per-pixel reference path), `flat.rs` (constant-colour
//! primitives), `wide.rs` (16-bit and float colour buffers), `deferred/` (banded and threaded
//! rendering), `clear.rs`, `convert.rs`.
//!
//! ## Order (spec order; scissor and pixel ownership are the rasterizer's clip rectangle)
//! ```text
//!  colour = var·w (perspective-correct) ─► texturing (texturing.rs) ─► colour sum
//!  ─► fog ─► alpha test ─► stencil test ─► depth test (+ stencil ops) ─► blend ─► colour mask
//!  ─► RGBA8 write (quantised to RGB / RGB565 buffers, see `framebuffer.rs`)
//! ```
//! When there is no alpha test, depth/stencil run first ("early z"): colour cannot then
//! influence them, so the pixels are the same and occluded fragments are never shaded.
//!
//! ## Speed: a path chosen when state changes, never a per-pixel branch on GL state
//! [`FragmentPath::new`] turns GL state into precomputed constants ([`Consts`]) and a short
//! list of stage functions (tiny-skia style): shade, alpha test, depth/stencil, write. Each
//! stage is a loop over a chunk of up to [`CHUNK`] pixels specialised with const generic
//! parameters (fog mode, colour sum, alpha func, depth func and write mask, blend mode,
//! colour mask), so inside a loop there is no test of GL state, only of the per-pixel
//! "alive" mask. Stencil, unusual blend factor combinations and the general path
//! ([`FragmentPath::general`]: one pixel at a time, every op read from [`Consts`]) use the
//! same op functions with runtime enums; the tests in `tests.rs` prove every specialised
//! combination gives the same pixels as the general path.
//!
//! The loops are written to vectorise: the chunk keeps colour as one array per channel,
//! shading runs on every pixel of the chunk (dead ones too) and the depth test and the
//! replace-mode colour write select instead of branching. The common opaque state (LESS or
//! LEQUAL depth test with writes, ≤ 24-bit depth, no alpha / stencil / fog / blending, all
//! channels written) has one fused stage doing depth, shading and write in two loops. Every
//! stage that gains from wider vectors is compiled for each level by `simd::multiversion!`
//! and runs at the level the path was chosen for (`crate::simd::isa`) — the same IEEE
//! operations in the same order (Rust never contracts into FMA), so the same bits; the
//! AVX-512 stages written by hand are in simd/avx512/. Spans may be rendered
//! immediately or recorded and rendered later by bands on several threads (`deferred.rs`).
//!
//! ## Occlusion queries
//! While a SAMPLES_PASSED query is active (state, like the rest), [`FragmentPath::new`] gives
//! the general path, which returns per span the fragments that passed the depth test and adds
//! them to the query's shared counter (`crate::query`); no specialised stage counts or tests
//! for counting. Deferred spans keep the path (and counter) of their draw call.
//!
//! ## Precision
//! Colour math in f32 until the write; conversion to unorm8 rounds ties to even and
//! blending is 8-bit unorm arithmetic, both as llvmpipe does (see `convert.rs`, `ops/blend.rs`).
//! Depth compares in the buffer's fixed point (16/24/32 bits, rounded to nearest).
//! No dithering (Mesa does not dither either).

pub use ops::blend;
pub mod clear;
pub mod convert;
pub mod deferred;
pub use ops::fog;
pub mod ops;
mod flat;
mod general;
pub(crate) mod stages;
pub use ops::stencil;
pub mod texturing;
#[cfg(test)]
mod tests;
pub mod wide;
mod workers;

use crate::framebuffer::{FbView, Framebuffer, Quantize};
use crate::raster::{Plane, Planes, SpanSink};
use crate::state::fragment::CompareFunc;
use crate::state::State;
use blend::BlendK;
use fog::FogK;
use stencil::StencilK;

/// Rows × 8-pixel steps of a triangle's bounding box from which the constant-colour proof
/// is tried (see [`FragmentPath::flat_color`]; measured on the aa8/aa32 scenes).
const FLAT_MIN_STEPS: i64 = 16;

/// Pixels processed per stage call.
pub const CHUNK: usize = 64;

/// What the fragment stage needs that is not in [`State`] groups it owns.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct FragmentInputs {
    /// Add the secondary colour (SPEC slot) to the primary: GL_COLOR_SUM, or lighting with
    /// GL_SEPARATE_SPECULAR_COLOR (§3.9). The lead's derived-state code sets it.
    pub color_sum: bool,
    /// The enabled texture units with complete textures (None: no texturing).
    pub tex: Option<texturing::TexRef>,
    /// The active occlusion query's counter (`crate::query`): fragments passing the depth
    /// test are counted, on the general path.
    pub count: Option<crate::query::SampleCounter>,
}

/// Depth test constants (present only when the test is enabled and a depth buffer exists).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DepthK {
    pub func: CompareFunc,
    pub write: bool,
    /// 2^bits − 1 as f64.
    pub max: f64,
}

/// Every constant the fragment ops need, precomputed from GL state.
/// `None` means the op is disabled (or has no buffer to act on).
#[derive(Clone, Debug, PartialEq)]
pub struct Consts {
    pub color_sum: bool,
    /// Texturing (None when no unit is enabled with a complete texture).
    pub tex: Option<texturing::TexRef>,
    pub fog: Option<FogK>,
    /// Alpha test function and reference (clamped to [0, 1]).
    pub alpha: Option<(CompareFunc, f32)>,
    /// Front and back stencil state.
    pub stencil: Option<[StencilK; 2]>,
    pub depth: Option<DepthK>,
    pub blend: Option<BlendK>,
    /// The logical operation's masks (`ops/logic.rs`), when COLOR_LOGIC_OP is enabled with an
    /// operation other than COPY; `blend` is then None (§4.1.8).
    pub logic: Option<[u32; 4]>,
    /// Bits of each RGBA8 pixel the colour write may change (0: no colour writes).
    pub color_mask: u32,
    /// Quantisation of written colours to the buffer's colour format (RGB, RGB565).
    pub quant: Quantize,
    /// A 16-bit or float colour buffer's write (`wide.rs`); None for RGBA8 storage.
    pub wide: Option<wide::WideK>,
}

impl Consts {
    pub fn new(st: &State, fb: &Framebuffer, inp: &FragmentInputs) -> Consts {
        let en = &st.enables;
        let c = &st.color;
        let fog = en.fog.then(|| FogK::new(&st.fog));
        let alpha = (en.alpha_test && c.alpha_func != CompareFunc::Always)
            .then_some((c.alpha_func, c.alpha_ref));
        let smax = fb.stencil_max();
        let stencil = (en.stencil_test && fb.has_stencil())
            .then(|| [StencilK::new(&st.stencil.front, smax), StencilK::new(&st.stencil.back, smax)]);
        let depth = (en.depth_test && fb.has_depth()).then_some(DepthK {
            func: st.depth.func,
            write: st.depth.write,
            max: fb.depth_max() as f64,
        });
        let logic = (en.color_logic_op && c.logic_op != ops::logic::LogicOp::COPY).then(|| c.logic_op.masks());
        let blend = (en.blend && !en.color_logic_op).then(|| BlendK {
            src_rgb: c.src_rgb,
            dst_rgb: c.dst_rgb,
            src_alpha: c.src_alpha,
            dst_alpha: c.dst_alpha,
            eq_rgb: c.eq_rgb,
            eq_alpha: c.eq_alpha,
            color: convert::unorm8x4(c.blend_color),
        });
        let mut color_mask = 0u32;
        if c.draws() {
            for (i, on) in c.color_mask.iter().enumerate() {
                if *on {
                    color_mask |= 0xff << (8 * i);
                }
            }
        }
        let quant = fb.color_format().quantize();
        let wide = fb.color_format().is_wide().then(|| wide::WideK {
            store: crate::framebuffer::wide::Store::new(fb.color_format(), fb.color_clamp),
            blend_color: c.blend_color,
            mask: if c.draws() { c.color_mask } else { [false; 4] },
        });
        Consts { color_sum: inp.color_sum, tex: inp.tex.clone(), fog, alpha, stencil, depth, blend, logic, color_mask, quant, wide }
    }
}

/// The fragment path for the current state: constants plus the chosen stage functions.
#[derive(Clone, Debug)]
pub struct FragmentPath {
    pub k: Consts,
    imp: Impl,
    /// Where the samples that pass are counted (an occlusion query is active).
    count: Option<crate::query::SampleCounter>,
}

#[derive(Clone, Copy, Debug)]
enum Impl {
    Staged(stages::Stages),
    General,
    /// The general path into a 16-bit or float colour buffer (`wide.rs`).
    Wide,
}

impl FragmentPath {
    /// The specialised path for `st` (choose it again whenever state changes).
    ///
    /// With an occlusion query active it is the general path, which counts the fragments
    /// passing the depth test (`crate::query`); the specialised stages never count.
    pub fn new(st: &State, fb: &Framebuffer, inp: &FragmentInputs) -> FragmentPath {
        if inp.count.is_some() {
            return FragmentPath::general(st, fb, inp);
        }
        let k = Consts::new(st, fb, inp);
        let imp = if k.wide.is_some() { Impl::Wide } else { Impl::Staged(stages::Stages::select(&k)) };
        FragmentPath { k, imp, count: None }
    }
    /// The specialised path at level `isa` (the tests compare the levels).
    #[cfg(test)]
    pub(crate) fn new_at(st: &State, fb: &Framebuffer, inp: &FragmentInputs, isa: crate::simd::Isa) -> FragmentPath {
        let k = Consts::new(st, fb, inp);
        let imp = if k.wide.is_some() { Impl::Wide } else { Impl::Staged(stages::Stages::select_at(&k, isa)) };
        FragmentPath { k, imp, count: None }
    }
    /// The general (reference) path: every op decided per pixel from [`Consts`].
    pub fn general(st: &State, fb: &Framebuffer, inp: &FragmentInputs) -> FragmentPath {
        let k = Consts::new(st, fb, inp);
        let imp = if k.wide.is_some() { Impl::Wide } else { Impl::General };
        FragmentPath { k, imp, count: inp.count.clone() }
    }
    /// Whether the path draws into a 16-bit or float colour buffer (never deferred).
    pub fn is_wide(&self) -> bool {
        matches!(self.imp, Impl::Wide)
    }
    /// Whether drawing with this path can change any buffer at all.
    #[cfg_attr(not(feature = "internals"), allow(dead_code))] // for the tests and benches
    pub fn writes_anything(&self) -> bool {
        let k = &self.k;
        k.color_mask != 0
            || k.depth.is_some_and(|d| d.write)
            || k.stencil.is_some_and(|s| s.iter().any(|f| f.write_mask != 0))
    }
    /// Whether primitives of constant colour have their own path, and if so whether the
    /// colour sum is part of the colour ([`flat::constant_color`] proves for that).
    pub(crate) fn flat_spec(&self) -> Option<bool> {
        match &self.imp {
            Impl::Staged(s) if s.has_flat() => Some(self.k.color_sum),
            _ => None,
        }
    }
    /// The constant colour of a triangle with `planes` and pixel `bounds`, when this path
    /// has a constant-colour variant and every fragment provably gets that colour.
    ///
    /// Small triangles are not tried: the proof costs about as much as shading a few dozen
    /// pixels (a row of up to 8 is one vector step), so it pays only from [`FLAT_MIN_STEPS`].
    ///
    /// A flat-shaded triangle ([`Planes::flat_colors`]) needs no proof: its fragments'
    /// colour is the provoking vertex's (§2.14.7), exactly, as llvmpipe's constant
    /// interpolation of flat colours gives it (`flat.rs`).
    pub(crate) fn flat_color(&self, planes: &Planes, bounds: (i32, i32, i32, i32)) -> Option<u32> {
        if let (Some(c), Some(spec)) = (planes.flat_colors, self.flat_spec()) {
            return Some(flat::exact(c, spec));
        }
        let (x0, y0, x1, y1) = bounds;
        let steps = (y1 as i64 - y0 as i64 + 1) * ((x1 as i64 - x0 as i64 + 8) / 8);
        if steps < FLAT_MIN_STEPS {
            return None;
        }
        self.flat_spec().and_then(|spec| flat::constant_color(planes, bounds, spec))
    }
    /// A short name of the chosen stages (for tests and debugging).
    #[cfg_attr(not(feature = "internals"), allow(dead_code))] // for the tests and benches
    pub fn describe(&self) -> String {
        match &self.imp {
            Impl::Staged(s) => s.describe(),
            Impl::General => "general".into(),
            Impl::Wide => "wide".into(),
        }
    }
}

/// Evaluate a plane at a pixel centre: a·xc + (b·yc + c). Every path uses this form (with
/// the row part precomputed or not, the same float operations) so they agree bit for bit.
#[inline(always)]
pub(crate) fn eval(p: &Plane, xc: f32, row: f32) -> f32 {
    p.a * xc + row
}
#[inline(always)]
pub(crate) fn row_part(p: &Plane, yc: f32) -> f32 {
    p.b * yc + p.c
}

/// Receives the rasterizer's spans and runs the fragment path on them.
pub struct FragmentSink<'a> {
    path: &'a FragmentPath,
    view: FbView<'a>,
    /// The stages' scratch chunk, reused from span to span.
    chunk: Box<stages::Chunk>,
}

impl<'a> FragmentSink<'a> {
    /// A sink writing to the whole framebuffer.
    pub fn new(path: &'a FragmentPath, fb: &'a mut Framebuffer) -> FragmentSink<'a> {
        FragmentSink::with_view(path, fb.view_mut())
    }
    /// A sink writing to one band of rows (see [`Framebuffer::bands_mut`]); spans outside
    /// the band are ignored.
    pub fn with_view(path: &'a FragmentPath, view: FbView<'a>) -> FragmentSink<'a> {
        FragmentSink { path, view, chunk: Box::new(stages::Chunk::new()) }
    }
}

impl SpanSink for FragmentSink<'_> {
    fn primitive(&mut self, _planes: &Planes) {
        self.chunk.flat = None;
    }
    fn edges(&mut self, planes: &Planes, edges: &[crate::raster::edge::Edge], bounds: (i32, i32, i32, i32)) {
        self.chunk.flat = self.path.flat_color(planes, bounds);
        crate::raster::edge::for_each_span(edges, bounds, |y, x0, x1| self.span(planes, y, x0, x1));
        self.chunk.flat = None;
    }
    fn span(&mut self, planes: &Planes, y: i32, x0: i32, x1: i32) {
        self.path.span(&mut self.view, &mut self.chunk, planes, y, x0, x1);
    }
}

impl FragmentPath {
    /// Run the path on pixels x0..x1 of row y (clipped to `view`; rows outside it ignored).
    #[inline]
    pub(crate) fn span(&self, view: &mut FbView, chunk: &mut stages::Chunk, planes: &Planes, y: i32, x0: i32, x1: i32) {
        let Some(off) = view.row_offset(y) else { return };
        let x0 = x0.max(0);
        let x1 = x1.min(view.width as i32);
        if x0 >= x1 {
            return;
        }
        match &self.imp {
            Impl::Staged(s) => s.run(&self.k, planes, view, chunk, off, y, x0, x1),
            Impl::General => {
                let passed = general::span::<general::Rgba8Out>(&self.k, planes, view, off, y, x0, x1);
                if let Some(c) = &self.count {
                    c.add(passed);
                }
            }
            Impl::Wide => {
                let passed = general::span::<wide::WideOut>(&self.k, planes, view, off, y, x0, x1);
                if let Some(c) = &self.count {
                    c.add(passed);
                }
            }
        }
    }

    /// The whole-triangle constant-colour path with this path's constants, if it has one:
    /// for a triangle whose colour `flat_color` proved constant, the same pixels as its
    /// spans through [`FragmentPath::span`].
    pub(crate) fn flat_poly(&self) -> Option<(stages::FlatPolyFn, &Consts)> {
        match &self.imp {
            Impl::Staged(s) => s.flat_poly().map(|f| (f, &self.k)),
            Impl::General | Impl::Wide => None,
        }
    }

    /// The whole-triangle textured path with this path's constants, if it has one (see
    /// simd/avx512/tex_poly.rs): the same pixels as the triangle's spans through [`FragmentPath::span`].
    #[cfg(target_arch = "x86_64")]
    pub(crate) fn tex_poly(&self) -> Option<(crate::simd::avx512::tex_poly::TexPolyFn, &Consts)> {
        match &self.imp {
            Impl::Staged(s) => s.tex_poly().map(|f| (f, &self.k)),
            Impl::General | Impl::Wide => None,
        }
    }

    /// Whether `o` renders exactly like `self` (same constants, same kind of path).
    pub fn same_as(&self, o: &FragmentPath) -> bool {
        self.k == o.k
            && self.count == o.count
            && matches!((&self.imp, &o.imp), (Impl::Staged(_), Impl::Staged(_)) | (Impl::General, Impl::General) | (Impl::Wide, Impl::Wide))
    }
}
