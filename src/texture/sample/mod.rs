//! Texture sampling (§3.8.7 wrap, §3.8.8 λ and minification, §3.8.9 magnification) for
//! 1D, 2D and cube map textures, and GL_TEXTURE_CUBE_MAP_SEAMLESS (ARB_seamless_cube_map).
//!
//! ## Design
//! [`Sampler::new`] picks, per (target, filter set, wrap S, wrap T, power-of-two, border),
//! one chunk kernel and two whole-chunk level functions (NEAREST, LINEAR) by
//! monomorphisation (const generics; kernels.rs), so no loop branches on GL state:
//! - `k_fixed`: min = mag (NEAREST or LINEAR, no mipmaps) on 1D/2D: no λ at all.
//! - `k_lod`: 1D/2D with λ: λ for the chunk, then the whole chunk through the level
//!   functions when every fragment takes the same path (all magnified, or all on the same
//!   mip level(s)), else per fragment: magnify/minify, level(s), weight.
//! - `k_cube`: project (s, t, r) to (face, s, t) (cube.rs), face-coordinate derivatives,
//!   then per fragment as `k_lod`; `SEAM` selects seamless LINEAR fetches. Its body is
//!   compiled three times (baseline, AVX2, AVX-512: the same float operations, so the same
//!   bits) and the CPU's instance chosen; the AVX-512 one batches faces by compress/expand
//!   and, for LINEAR without λ, samples a chunk on several faces in one pass (`joint`).
//!
//! Texels are filtered in 8.8 fixed point exactly as llvmpipe does (below), four channels
//! at once in the 16-bit lanes of a u64 (SWAR: `spread`/`lerp`/`pack`). 2D LINEAR and
//! NEAREST with REPEAT or CLAMP_TO_EDGE and no border — the common case — have level
//! functions written once over the SIMD layer's lanes (simd/sample.rs), compiled at every
//! level (portable four lanes, SSE2 four, AVX2 eight; LINEAR at AVX-512 sixteen, with its
//! own fetch, simd/avx512/sample.rs), bit-identical to the scalar ones here
//! (simd/sample_tests.rs); the level is the run-time one (`crate::simd::isa`).
//!
//! Throughput per kernel: bench.rs (figures in doc/tuning.md).
//!
//! Files: kernels.rs (kernels, selection), cube_kernel.rs (the cube kernel), depth.rs
//! (depth comparison), reference.rs (f64 reference), tests.rs, fuzz.rs, cube_tests.rs,
//! bench.rs; the lane level functions are in `simd/sample.rs` and `simd/<level>/`.
//!
//! ## Coordinates, and what NaN/Inf do
//! Per axis (u = s·w, w = inner width): REPEAT and MIRRORED_REPEAT reduce s to [0, 1] in
//! float first (s − ⌊s⌋, so 1e6 is an exact texel edge, not an overflow); the clamp modes
//! clamp u in float before any integer conversion. `f32::max` drops NaN, so a NaN
//! coordinate clamps to the low end (texel 0 / the left border for CLAMP_TO_BORDER); under
//! REPEAT/MIRRORED_REPEAT NaN and ±Inf (Inf − Inf = NaN) give fraction NaN whose integer
//! conversion is 0: texel 0 (LINEAR: texels w−1 and 0 with weight ½, as for s = 0). Every
//! index is then range-checked (`get` with the border colour as fallback), so no float can
//! index out of bounds or panic.
//!
//! ## llvmpipe findings (Debian Mesa 22.3.6, LLVM 15, probed with /tmp OSMesa programs)
//! 1. LINEAR weights: fixed = round_half_even(u·256) − 128, i0 = fixed >> 8,
//!    weight = fixed & 255 (8 bits, i.e. round(frac(u − ½)·256) with carry into i0).
//!    Reproduced bit-exactly on a 2×1 and a 2×2 RGBA texture magnified over 512 and 64×64
//!    pixels (0 mismatches of 512 / 4096).
//! 2. Lerp: lerp(a, b, w) = (a·256 + w·(b − a) + 128) >> 8 (arithmetic shift), bilinear =
//!    lerp_t(lerp_s(t00, t10), lerp_s(t01, t11)): s first, rounding after each step.
//! 3. NEAREST at an exact texel edge (u integer) picks ⌊u⌋, the texel to the right (spec).
//!    softpipe agrees.
//! 4. λ = ½·log2_approx(ρ²), ρ² = max(|∂(u,v)/∂x|², |∂(u,v)/∂y|²) — the exact Euclidean
//!    lengths (a 45° rotated mapping gives λ + ½), with log2_approx(x) = e + (m − 1) for
//!    x = m·2^e, m ∈ [1, 2) (piecewise linear, ≤ 0.086 below log2, so λ ≤ 0.043 low).
//!    Used here (fits every probe exactly); the spec's f(x, y) latitude is about ρ, so
//!    this is a small divergence from log2 ρ, kept to match Mesa bit for bit.
//! 5. *_MIPMAP_LINEAR weight = trunc(frac(λ)·256) (λ in 8.8 fixed point, truncated; 0
//!    mismatches of 1536 probe values; rounding gave 133 mismatches), same lerp as 2.
//! 6. *_MIPMAP_NEAREST: llvmpipe takes level ⌊λ + ½⌋ (at λ exactly ½ it already uses level
//!    1, at 1.5 level 2). The spec says level 0 for λ ≤ ½ and ⌈λ + ½⌉ − 1 otherwise; we
//!    follow the spec (differs only at exact halves).
//! 7. c (mag/min switch-over): llvmpipe and softpipe both use c = 0 (probe p5.c: MAG
//!    LINEAR, MIN NEAREST_MIPMAP_NEAREST, ρ = 1.1 → λ ≈ 0.1 already samples NEAREST). We
//!    follow the spec: c = ½ for MAG = LINEAR with MIN = NEAREST_MIPMAP_{NEAREST,LINEAR}.
//! 8. Cube maps: llvmpipe forces CLAMP_TO_EDGE; we honour the application's wrap modes
//!    (spec) unless seamless is on. Face ties: see cube.rs (Z > Y > X; ±0 positive; zero
//!    vector → +Z centre), probed.
//! 9. Seamless LINEAR (probe p6.c, 2×2 faces, 8 edge and 2 corner directions): 9 of 10
//!    bit-exact, one 1 LSB off; llvmpipe's corners also average the three real texels.
//! 10. Cube λ: from the derivatives of the projected face (s, t) — invariant to |ma|
//!     (probe p7.c, |ma| = 0.5, 1, 2, LINEAR_MIPMAP_LINEAR): reproduced exactly.
//!
//! Differences by construction (not llvmpipe): REPEAT reduces s with s − ⌊s⌋ in float
//! before the fixed-point step, so for negative s the 8-bit weight may differ by one in
//! rare rounding ties; seamless corners take the average of the three real texels
//! (ARB_seamless_cube_map), rounded to nearest (matched llvmpipe in both probed corners).

// max/min instead of clamp: f32::max drops NaN (NaN → the low end), clamp would keep it.
#![allow(clippy::manual_clamp)]
// Kernels index several parallel per-fragment arrays by one index.
#![allow(clippy::needless_range_loop)]

use super::cube;
use super::{BaseFormat, Filter, LevelRef, Params, Target, Wrap};
use crate::simd::Isa;
use std::sync::Arc;

pub const CHUNK: usize = crate::fragment::CHUNK;
/// MAX_TEXTURE_LOD_BIAS: |object bias + unit bias| is clamped to this.
pub const MAX_TEXTURE_LOD_BIAS: f32 = 16.0;

/// Texture coordinates of up to CHUNK fragments, already divided by q.
#[derive(Clone, Debug)]
pub struct TexCoords {
    pub s: [f32; CHUNK],
    pub t: [f32; CHUNK],
    pub r: [f32; CHUNK],
    /// Derivatives of (s, t, r) along window x and y per fragment (filled only when
    /// `Sampler::needs_derivatives()`).
    pub dx: [[f32; CHUNK]; 3],
    pub dy: [[f32; CHUNK]; 3],
}

impl Default for TexCoords {
    fn default() -> Self {
        TexCoords { s: [0.0; CHUNK], t: [0.0; CHUNK], r: [0.0; CHUNK], dx: [[0.0; CHUNK]; 3], dy: [[0.0; CHUNK]; 3] }
    }
}

// Wrap modes as const-generic parameters.
pub(crate) const REPEAT: u8 = 0;
pub(crate) const CLAMP: u8 = 1;
pub(crate) const EDGE: u8 = 2;
pub(crate) const BORDER: u8 = 3;
pub(crate) const MIRROR: u8 = 4;

fn wrap_code(w: Wrap) -> u8 {
    match w {
        Wrap::Repeat => REPEAT,
        Wrap::Clamp => CLAMP,
        Wrap::ClampToEdge => EDGE,
        Wrap::ClampToBorder => BORDER,
        Wrap::MirroredRepeat => MIRROR,
    }
}

/// One level as the kernels see it.
#[derive(Clone, Debug)]
pub(crate) struct Lvl {
    pub(crate) texels: LevelRef,
    /// Inner size.
    pub(crate) w: i32,
    pub(crate) h: i32,
    pub(crate) wf: f32,
    pub(crate) hf: f32,
    /// Border columns and rows (rows 0 for 1D).
    pub(crate) b: i32,
    pub(crate) bt: i32,
    pub(crate) stride: isize,
    /// Index of inner texel (0, 0).
    pub(crate) origin: isize,
}

impl Lvl {
    fn new(l: &LevelRef) -> Lvl {
        let b = l.border as i32;
        let bt = if l.height <= 1 { 0 } else { b };
        // Level::inner_width/height, saturating (a malformed level must not panic).
        let w = l.width.saturating_sub(2 * l.border).max(1) as i32;
        let h = if l.height <= 1 { 1 } else { l.height.saturating_sub(2 * l.border).max(1) as i32 };
        let stride = l.width as isize;
        Lvl { texels: l.clone(), w, h, wf: w as f32, hf: h as f32, b, bt, stride, origin: bt as isize * stride + b as isize }
    }

    /// Texel (i, j) in inner coordinates; outside the stored image (border included) → `bc`.
    #[inline(always)]
    /// `cs`/`ct` (constants after monomorphisation): whether i/j can be out of range.
    fn fetch(&self, i: i32, j: i32, bc: u32, cs: bool, ct: bool) -> u32 {
        if (cs && (i < -self.b || i >= self.w + self.b)) || (ct && (j < -self.bt || j >= self.h + self.bt)) {
            return bc;
        }
        let idx = self.origin + j as isize * self.stride + i as isize;
        self.texels.texels.get(idx as usize).copied().unwrap_or(bc)
    }
}

pub(crate) struct Inner {
    pub(crate) target: Target,
    pub(crate) base: BaseFormat,
    /// `faces[f][i]`.
    pub(crate) faces: Vec<Vec<Lvl>>,
    /// Border colour as an RGBA8 texel after the base-format expansion.
    pub(crate) border: u32,
    pub(crate) min: Filter,
    pub(crate) mag: Filter,
    pub(crate) c: f32,
    pub(crate) lod_bias: f32,
    pub(crate) min_lod: f32,
    pub(crate) max_lod: f32,
    kernel: Kernel,
    /// Whole-chunk NEAREST and LINEAR on one level (the λ kernels use them when every
    /// fragment of a chunk takes the same level).
    near: LevelFn,
    lin: LevelFn,
    /// Cube maps sampled with LINEAR on level 0 only (no λ, not seamless) on AVX-512 CPUs:
    /// the bilinear of a chunk's fragments on several faces in one pass, and the faces'
    /// element offsets it needs (`avx512::sample::cube_offsets`; kernels.rs).
    #[cfg_attr(not(target_arch = "x86_64"), allow(dead_code))] // read by the x86-64 levels
    joint: Option<(JointFn, [i64; 6])>,
    /// Set when the whole sampler is `avx512::sample::Block16` on level 0 (see [`Sampler::block16`]).
    #[cfg_attr(not(target_arch = "x86_64"), allow(dead_code))] // read by the x86-64 levels
    block16: Option<Block16Wrap>,
    /// A depth texture's comparison and mode (sample_depth.rs; `kernel` is its kernel).
    pub(crate) depth: Option<depth::DepthK>,
    /// The level the kernels were chosen for (the cube kernel dispatches on it).
    pub(crate) isa: Isa,
}

/// The wrap modes of a sampler that is one bilinear level on AVX-512 (`avx512::sample::Block16`'s
/// `REP` and `NPOT`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Block16Wrap {
    /// REPEAT on S and T, a power-of-two level.
    RepeatPot,
    /// REPEAT on S and T, other sizes.
    RepeatNpot,
    /// CLAMP_TO_EDGE on S and T.
    Edge,
}

pub(crate) type Kernel = fn(&Inner, &TexCoords, usize, f32, &mut [u32; CHUNK]);
/// (level, border colour, coordinates, n, out)
pub(crate) type LevelFn = fn(&Lvl, u32, &TexCoords, usize, &mut [u32; CHUNK]);
/// (faces, their element offsets, each fragment's face, face coordinates, n, out)
pub(crate) type JointFn = fn(&[Vec<Lvl>], &[i64; 6], &[u8; CHUNK], &TexCoords, usize, &mut [u32; CHUNK]);

/// A complete texture ready to be sampled (built when state is validated).
#[derive(Clone)]
pub struct Sampler {
    inner: Arc<Inner>,
}

impl std::fmt::Debug for Sampler {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let k = &self.inner;
        let l0 = &k.faces[0][0];
        f.debug_struct("Sampler")
            .field("target", &k.target)
            .field("base", &k.base)
            .field("size", &(l0.w, l0.h))
            .field("levels", &k.faces[0].len())
            .field("min", &k.min)
            .field("mag", &k.mag)
            .finish()
    }
}

impl Sampler {
    /// `levels[face][i]` is level base_level + i of that face (1 face, or 6 in the order
    /// +X, −X, +Y, −Y, +Z, −Z); the object is known complete. `seamless`:
    /// GL_TEXTURE_CUBE_MAP_SEAMLESS.
    ///
    /// Defensive normalisation (a contract breach must not panic across the C boundary): an
    /// empty face list or face becomes a 1×1 (0, 0, 0, 1) image, missing cube faces repeat
    /// face 0, and every face keeps as many levels as the shortest one.
    pub fn new(target: Target, params: &Params, levels: Vec<Vec<LevelRef>>, seamless: bool) -> Sampler {
        Sampler::new_at(crate::simd::isa(), target, params, levels, seamless)
    }

    /// [`Sampler::new`] with the kernels of level `isa` (the tests compare the levels).
    pub(crate) fn new_at(isa: Isa, target: Target, params: &Params, levels: Vec<Vec<LevelRef>>, seamless: bool) -> Sampler {
        let levels = normalise(target, levels);
        let base = levels[0][0].base;
        let (depth_bits, depth_mask) = (levels[0][0].depth_bits(), levels[0][0].depth_mask());
        let faces: Vec<Vec<Lvl>> = levels.iter().map(|f| f.iter().map(Lvl::new).collect()).collect();
        let l0 = &faces[0][0];
        let pot = (l0.w as u32).is_power_of_two() && (l0.h as u32).is_power_of_two();
        let min = params.min_filter;
        let mag = if params.mag_filter == Filter::Nearest { Filter::Nearest } else { Filter::Linear };
        let c = if mag == Filter::Linear && matches!(min, Filter::NearestMipmapNearest | Filter::NearestMipmapLinear) { 0.5 } else { 0.0 };
        let ws = wrap_code(params.wrap[0]);
        let wt = if target == Target::T1D { EDGE } else { wrap_code(params.wrap[1]) };
        let needs = min.is_mipmap() || min != mag;
        let border0 = faces[0][0].b == 0;
        let (kernel, near, lin) = select_kernel(isa, target, needs, mag == Filter::Linear, ws, wt, pot, seamless, border0);
        let joint = select_joint(isa, target, needs, mag == Filter::Linear, ws, wt, pot, seamless, border0, &faces);
        // What `select_kernel` chose in this case: k_fixed with the AVX-512 bilinear level.
        // Or with `joint`: the cube's faces by `avx512::sample::CubeBlock16` (its wraps).
        let block16 = match ((target == Target::T2D || joint.is_some()) && !needs && mag == Filter::Linear && border0 && isa.level() == crate::simd::Level::Avx512, ws, wt) {
            (true, REPEAT, REPEAT) if pot => Some(Block16Wrap::RepeatPot),
            (true, REPEAT, REPEAT) => Some(Block16Wrap::RepeatNpot),
            (true, EDGE, EDGE) => Some(Block16Wrap::Edge),
            _ => None,
        };
        // A depth texture: its own kernel, no whole-triangle or joint fast path, and the
        // texture environment sees DEPTH_TEXTURE_MODE's format.
        let (kernel, joint, block16, depth, base) = if base.is_depth() {
            let dk = depth::DepthK::new(isa, &params.depth, depth_bits, depth_mask, params.border_color);
            (depth::select(target, ws, wt), None, None, Some(dk), params.depth.mode.base())
        } else {
            (kernel, joint, block16, None, base)
        };
        let inner = Inner {
            target,
            base,
            faces,
            border: expand_border(base, params.border_color),
            min,
            mag,
            c,
            lod_bias: params.lod_bias,
            min_lod: params.min_lod,
            max_lod: params.max_lod,
            kernel,
            near,
            lin,
            joint,
            block16,
            depth,
            isa,
        };
        Sampler { inner: Arc::new(inner) }
    }

    pub fn base_format(&self) -> BaseFormat {
        self.inner.base
    }

    /// Whether the R coordinate is read (R/Q for 1D and 2D: the depth comparison); the
    /// fragment stage computes it only then (cube maps always take (s, t, r)).
    pub fn needs_r(&self) -> bool {
        self.inner.depth.is_some_and(|d| d.compare)
    }

    /// Whether λ matters (min filter ≠ mag filter in effect, or mipmapped); when false the
    /// caller may leave dx/dy unset.
    pub fn needs_derivatives(&self) -> bool {
        let k = &self.inner;
        k.min.is_mipmap() || k.min != k.mag
    }

    /// RGBA8 texel colours (R in the low byte) of fragments 0..n. `bias`: the texture
    /// unit's TEXTURE_LOD_BIAS (added to the object's own, clamped to ±MAX_TEXTURE_LOD_BIAS).
    pub fn sample(&self, c: &TexCoords, n: usize, bias: f32, out: &mut [u32; CHUNK]) {
        let k = &*self.inner;
        let b = (k.lod_bias + bias).max(-MAX_TEXTURE_LOD_BIAS).min(MAX_TEXTURE_LOD_BIAS);
        (k.kernel)(k, c, n.min(CHUNK), b, out)
    }

    /// When sampling is exactly the bilinear of level 0 by `avx512::sample::Block16` (2D, LINEAR
    /// for both filters, no mipmaps, no border, REPEAT or CLAMP_TO_EDGE on both axes, an
    /// AVX-512 CPU): its wrap modes and the level, for callers that sample block by block.
    #[cfg_attr(not(target_arch = "x86_64"), allow(dead_code))] // read by the x86-64 levels
    pub(crate) fn block16(&self) -> Option<(Block16Wrap, &Lvl)> {
        let k = &*self.inner;
        k.block16.filter(|_| k.target == Target::T2D).map(|w| (w, &k.faces[0][0]))
    }

    /// When sampling a cube map is exactly its faces' bilinear on level 0 by
    /// `avx512::sample::CubeBlock16` (the `joint` kernel's case: LINEAR for both filters, no
    /// mipmaps, not seamless, no border, REPEAT or CLAMP_TO_EDGE on both axes, faces of one
    /// layout, an AVX-512 CPU) — and, for blocks on one face, by `Block16` on that face: the
    /// wraps, the faces and their element offsets.
    #[cfg_attr(not(target_arch = "x86_64"), allow(dead_code))] // read by the x86-64 levels
    pub(crate) fn cube_block16(&self) -> Option<(Block16Wrap, &[Vec<Lvl>], &[i64; 6])> {
        let k = &*self.inner;
        match (k.block16, &k.joint) {
            (Some(w), Some((_, off))) if k.target == Target::Cube => Some((w, &k.faces, off)),
            _ => None,
        }
    }

    #[cfg(test)]
    pub(crate) fn inner(&self) -> &Inner {
        &self.inner
    }
}

fn normalise(target: Target, mut levels: Vec<Vec<LevelRef>>) -> Vec<Vec<LevelRef>> {
    let black = || {
        Arc::new(super::Level { width: 1, height: 1, border: 0, internal_format: 0x1908, base: BaseFormat::Rgba, texels: vec![0xFF00_0000] })
    };
    levels.truncate(target.faces());
    if levels.is_empty() {
        levels.push(vec![]);
    }
    for f in levels.iter_mut() {
        if f.is_empty() {
            f.push(black());
        }
    }
    while levels.len() < target.faces() {
        let f0 = levels[0].clone();
        levels.push(f0);
    }
    let keep = levels.iter().map(Vec::len).min().unwrap_or(1);
    for f in levels.iter_mut() {
        f.truncate(keep);
    }
    levels
}

/// The border colour as a texel of base format `base` (Table 3.20 applied to R, G, B, A).
fn expand_border(base: BaseFormat, c: [f32; 4]) -> u32 {
    let q = |v: f32| (v.max(0.0).min(1.0) * 255.0 + 0.5) as u32;
    let [r, g, b, a] = c.map(q);
    let (r, g, b, a) = match base {
        BaseFormat::Alpha => (0, 0, 0, a),
        BaseFormat::Luminance => (r, r, r, 255),
        BaseFormat::LuminanceAlpha => (r, r, r, a),
        BaseFormat::Intensity => (r, r, r, r),
        BaseFormat::Rgb => (r, g, b, 255),
        BaseFormat::Rgba => (r, g, b, a),
        // Depth samplers keep their border as a depth value (`depth::DepthK`).
        BaseFormat::Depth => (r, r, r, 255),
    };
    r | g << 8 | b << 16 | a << 24
}

// ---- SWAR 8.8 filtering: lanes R, B, G, A of 16 bits in a u64 ----

#[inline(always)]
pub(crate) fn spread(t: u32) -> u64 {
    let v = t as u64;
    (v & 0x00FF_00FF) | ((v & 0xFF00_FF00) << 24)
}

#[inline(always)]
pub(crate) fn pack(x: u64) -> u32 {
    ((x & 0x00FF_00FF) | ((x >> 24) & 0xFF00_FF00)) as u32
}

/// (a·(256 − w) + b·w + 128) >> 8 per lane, w in 0..=256 (= llvmpipe's a + (w(b−a) + 128) >> 8).
#[inline(always)]
pub(crate) fn lerp(a: u64, b: u64, w: u32) -> u64 {
    ((a * (256 - w) as u64 + b * w as u64 + 0x0080_0080_0080_0080) >> 8) & 0x00FF_00FF_00FF_00FF
}

#[inline(always)]
fn bilerp(t00: u32, t10: u32, t01: u32, t11: u32, ws: u32, wt: u32) -> u32 {
    let a = lerp(spread(t00), spread(t10), ws);
    let b = lerp(spread(t01), spread(t11), ws);
    pack(lerp(a, b, wt))
}

// ---- per-axis coordinate rules ----

const MAGIC: f32 = 12_582_912.0; // 1.5·2^23: adding and subtracting rounds half to even

/// round_half_even(u·256) for |u·256| < 2^22, i.e. sizes below 16384 texels (u is clamped
/// or reduced to [−0.5, size + 0.5] before; MAX_TEXTURE_SIZE is 4096); NaN → 0.
#[inline(always)]
fn fixed8(u: f32) -> i32 {
    ((u * 256.0 + MAGIC) - MAGIC) as i32
}

/// ⌊s⌋ as an integer when |s| < 2^31 (then exact); None otherwise (huge, ±Inf, NaN).
/// Written out because `f32::floor` is a libm call on baseline x86_64 (no SSE4.1).
#[inline(always)]
fn ifloor(s: f32) -> Option<i32> {
    if s.abs() < 2_147_483_648.0 {
        let i = s as i32;
        Some(i - ((i as f32) > s) as i32)
    } else {
        None
    }
}

/// s − ⌊s⌋ in [0, 1] (1 only by rounding of tiny negative s); huge |s| (an integer) → 0;
/// ±Inf and NaN → NaN.
#[inline(always)]
fn frac(s: f32) -> f32 {
    match ifloor(s) {
        Some(i) => s - i as f32,
        None => s * 0.0, // 0 for huge finite s, NaN for ±Inf and NaN
    }
}

/// MIRRORED_REPEAT's s' (§3.8.7), before the CLAMP_TO_EDGE clamp. |s| ≥ 2^31 counts as even.
#[inline(always)]
fn mirror(s: f32) -> f32 {
    match ifloor(s) {
        Some(i) if i & 1 != 0 => 1.0 - (s - i as f32),
        Some(i) => s - i as f32,
        None => s * 0.0, // 0 for huge finite s, NaN for ±Inf and NaN
    }
}

/// Wrap an integer index into 0..n for REPEAT (i in −n..2n).
#[inline(always)]
fn rep<const POT: bool>(i: i32, n: i32) -> i32 {
    if POT {
        i & (n - 1)
    } else {
        let i = if i < 0 { i + n } else { i };
        if i >= n {
            i - n
        } else {
            i
        }
    }
}

/// NEAREST index along one axis; may be −1 or n for CLAMP_TO_BORDER.
#[inline(always)]
fn near_axis<const W: u8, const POT: bool>(s: f32, n: i32, nf: f32) -> i32 {
    match W {
        REPEAT => rep::<POT>((frac(s) * nf) as i32, n),
        BORDER => {
            let x = (s * nf).max(-0.5).min(nf + 0.5);
            let i = x as i32;
            i - ((i as f32) > x) as i32
        }
        MIRROR => (mirror(s) * nf).max(0.0).min(nf - 1.0) as i32,
        _ => (s * nf).max(0.0).min(nf - 1.0) as i32, // CLAMP and CLAMP_TO_EDGE
    }
}

/// `lin_axis` for REPEAT (`pot`: a power of two) or CLAMP_TO_EDGE, for the lane tests.
#[cfg(test)]
pub(crate) fn lin_axis_for_tests(rep: bool, pot: bool, s: f32, n: i32, nf: f32) -> (i32, i32, u32) {
    match (rep, pot) {
        (true, true) => lin_axis::<REPEAT, true>(s, n, nf),
        (true, false) => lin_axis::<REPEAT, false>(s, n, nf),
        _ => lin_axis::<EDGE, true>(s, n, nf),
    }
}

/// `near_axis`, as [`lin_axis_for_tests`].
#[cfg(test)]
pub(crate) fn near_axis_for_tests(rep: bool, pot: bool, s: f32, n: i32, nf: f32) -> i32 {
    match (rep, pot) {
        (true, true) => near_axis::<REPEAT, true>(s, n, nf),
        (true, false) => near_axis::<REPEAT, false>(s, n, nf),
        _ => near_axis::<EDGE, true>(s, n, nf),
    }
}

/// LINEAR indices and 8-bit weight of the second along one axis.
#[inline(always)]
fn lin_axis<const W: u8, const POT: bool>(s: f32, n: i32, nf: f32) -> (i32, i32, u32) {
    let edge = |u: f32| {
        let v = fixed8(u.max(0.5).min(nf - 0.5)) - 128;
        let i0 = v >> 8;
        (i0, (i0 + 1).min(n - 1), (v & 255) as u32)
    };
    match W {
        REPEAT => {
            let v = fixed8(frac(s) * nf) - 128;
            let i0 = v >> 8;
            (rep::<POT>(i0, n), rep::<POT>(i0 + 1, n), (v & 255) as u32)
        }
        CLAMP => {
            let v = fixed8(s.max(0.0).min(1.0) * nf) - 128;
            (v >> 8, (v >> 8) + 1, (v & 255) as u32)
        }
        BORDER => {
            let v = fixed8((s * nf).max(-0.5).min(nf + 0.5)) - 128;
            (v >> 8, (v >> 8) + 1, (v & 255) as u32)
        }
        MIRROR => edge(mirror(s) * nf),
        _ => edge(s * nf),
    }
}

/// The LINEAR, CLAMP_TO_EDGE value at (s, t) of a borderless `w × h` RGBA8 image
/// (`texels`, row-major): what llvmpipe's blit computes for each destination pixel when it
/// generates a mipmap level (`mipmap.rs`).
pub(crate) fn linear_edge(texels: &[u32], w: u32, h: u32, s: f32, t: f32) -> u32 {
    let (n, m) = (w as i32, h as i32);
    let (i0, i1, ws) = lin_axis::<EDGE, false>(s, n, w as f32);
    let (j0, j1, wt) = lin_axis::<EDGE, false>(t, m, h as f32);
    let f = |i: i32, j: i32| texels.get((j * n + i) as usize).copied().unwrap_or(0);
    bilerp(f(i0, j0), f(i1, j0), f(i0, j1), f(i1, j1), ws, wt)
}

const fn checks(w: u8) -> bool {
    w == CLAMP || w == BORDER
}

#[inline(always)]
pub(crate) fn nearest<const WS: u8, const WT: u8, const POT: bool, const D2: bool>(l: &Lvl, bc: u32, s: f32, t: f32) -> u32 {
    let i = near_axis::<WS, POT>(s, l.w, l.wf);
    let j = if D2 { near_axis::<WT, POT>(t, l.h, l.hf) } else { 0 };
    l.fetch(i, j, bc, checks(WS), D2 && checks(WT))
}

#[inline(always)]
pub(crate) fn linear<const WS: u8, const WT: u8, const POT: bool, const D2: bool>(l: &Lvl, bc: u32, s: f32, t: f32) -> u32 {
    let (i0, i1, ws) = lin_axis::<WS, POT>(s, l.w, l.wf);
    if D2 {
        let (j0, j1, wt) = lin_axis::<WT, POT>(t, l.h, l.hf);
        let f = |i, j| l.fetch(i, j, bc, checks(WS), checks(WT));
        bilerp(f(i0, j0), f(i1, j0), f(i0, j1), f(i1, j1), ws, wt)
    } else {
        let f = |i| l.fetch(i, 0, bc, checks(WS), false);
        pack(lerp(spread(f(i0)), spread(f(i1)), ws))
    }
}

// ---- λ ----

/// ⌈λ + ½⌉ − 1 for λ > ½ (§3.8.8), without libm (trunc works for positive values;
/// saturating for huge λ).
#[inline(always)]
fn mip_nearest(lam: f32) -> usize {
    let x = lam + 0.5;
    let i = x as i32;
    (i + ((i as f32) < x) as i32 - 1).max(0) as usize
}

/// llvmpipe's log2 approximation: e + (m − 1) for x = m·2^e (finite for every input:
/// 0 → −127, Inf/NaN → 128..129).
#[inline(always)]
pub(crate) fn log2_approx(x: f32) -> f32 {
    let b = x.to_bits();
    let e = ((b >> 23) & 255) as i32 - 127;
    let m = f32::from_bits((b & 0x007F_FFFF) | 0x3F80_0000);
    e as f32 + (m - 1.0)
}

/// λ of §3.8.8 from the squared scale factor ρ², the total bias, and the LOD clamp.
#[inline(always)]
pub(crate) fn lambda(k: &Inner, rho2: f32, bias: f32) -> f32 {
    (0.5 * log2_approx(rho2) + bias).max(k.min_lod).min(k.max_lod)
}

/// Filter and level choice for one fragment on face `levels` (§3.8.8–3.8.9), then the
/// sample. `SEAM`: cube map with seamless LINEAR fetches (`face` is its face).
#[inline(always)]
fn filtered<const WS: u8, const WT: u8, const POT: bool, const D2: bool, const SEAM: bool>(
    k: &Inner,
    face: usize,
    lam: f32,
    s: f32,
    t: f32,
) -> u32 {
    let levels = &k.faces[face];
    let bc = k.border;
    let one = |d: usize, lin: bool| -> u32 {
        let l = &levels[d];
        match (lin, SEAM) {
            (false, _) => nearest::<WS, WT, POT, D2>(l, bc, s, t),
            (true, false) => linear::<WS, WT, POT, D2>(l, bc, s, t),
            (true, true) => seamless_linear(k, face, d, s, t),
        }
    };
    if lam <= k.c {
        return one(0, k.mag == Filter::Linear);
    }
    let q = levels.len() - 1;
    match k.min {
        Filter::Nearest => one(0, false),
        Filter::Linear => one(0, true),
        Filter::NearestMipmapNearest | Filter::LinearMipmapNearest => {
            let d = if lam <= 0.5 { 0 } else { mip_nearest(lam) };
            one(d.min(q), k.min == Filter::LinearMipmapNearest)
        }
        Filter::NearestMipmapLinear | Filter::LinearMipmapLinear => {
            let lin = k.min == Filter::LinearMipmapLinear;
            let fx = (lam.max(0.0) * 256.0) as i32;
            let d = (fx >> 8) as usize;
            if d >= q {
                return one(q, lin);
            }
            let w = (fx & 255) as u32;
            let (a, b) = (one(d, lin), one(d + 1, lin));
            pack(lerp(spread(a), spread(b), w))
        }
    }
}

mod kernels;
pub(crate) mod depth;
pub(crate) mod cube_kernel;
use cube_kernel::seamless_linear;
use kernels::{select_joint, select_kernel};

#[cfg(test)]
pub(crate) mod reference;

#[cfg(test)]
pub(crate) mod tests;

#[cfg(test)]
mod cube_tests;

#[cfg(test)]
mod fuzz;

#[cfg(test)]
mod bench;
