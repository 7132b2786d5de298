//! The whole-triangle textured path: one function per triangle for the common lit or unlit
//! textured surface, written for AVX-512 by hand.
//!
//! ## Why
//! The environment-mapped spheres of the benchmarks are 768 triangles whose spans average
//! 12–13 pixels at 512²: per span the staged path ran a chain of calls (the span clipping,
//! the row parts, the depth stage, the texture coordinates, the sampler's kernel and level
//! function, the shading, the write), each reloading its constants, and passed the
//! fragments between them through the chunk's arrays — more time than the pixels. Here the
//! triangle's constants are set up once, and each block of sixteen pixels goes from depth
//! to texel to colour to memory in registers.
//!
//! ## Blocks
//! The triangle's spans are cut into blocks of sixteen pixels, a block taking the rest of
//! one span and the start of the next (`Pack`): one block per span left four lanes in ten
//! idle. Each lane computes its own row's plane values (b·y_c + c, `row_part`'s operations),
//! and the sampler's three-row window (`window3`) serves blocks over two texel rows.
//!
//! ## When (`Stages::select`)
//! Depth test LESS or LEQUAL with writes, ≤ 24 bits; no stencil or alpha test, no fog, no
//! colour sum, no blending, every channel written to an RGBA8 buffer; one texture unit whose
//! sampler is a single bilinear level — 2D (`Sampler::block16`: LINEAR for both filters,
//! no mipmaps, no border, REPEAT or CLAMP_TO_EDGE on both axes) or a cube map's level 0
//! under the same rules, not seamless (`Sampler::cube_block16`); its environment either
//! gives the texel itself (`TexK::is_direct`) or the classic MODULATE
//! (`TexK::is_modulate`). Chosen only on CPUs with AVX-512 F/BW/VL, only by the band
//! workers (`deferred::Work::band`) after the coarse depth test.
//!
//! ## The same pixels
//! The operations of the staged path, lane for lane, in its order (pixels of one
//! triangle never overlap, so which block shades a pixel, and when, changes nothing): the
//! spans of `edge::for_each_span` clipped as `FragmentPath::span` clips them; `Depth16` and the
//! compare of depth.rs; the coordinates of `texturing::fill_coords` (s = (a·x + row)·iq
//! with iq = 1/(q plane) — per row when q/w is constant over the triangle, as there; for a
//! cube map (S, T, R) as the direction and `cube::project_chunk_body`'s faces);
//! `Block16`, the step of the AVX-512 level function (a cube block on one face: that face's;
//! on several: `CubeBlock16`, the step of the joint cube kernel, which gives each lane the
//! texels and weights of its face's level function); `stages::shade_modulate`'s
//! 1/(1/w), colour·w, × unorm texel × scale, clamp; write.rs's unorm8 and packing. No
//! fused multiply-add anywhere (Rust never contracts, and the intrinsics here are separate
//! multiplies and adds). The deferred tests render 2D and cube textured passes (every
//! wrap, q mode and environment here) through it and through immediate rendering (the
//! staged path), compare the bytes and check that it ran; `Block16` with dead lanes is
//! tested against the scalar filter (simd/avx512/sample.rs).

use super::depth::{fixed16, lanes};
use super::sample::{Block16, CubeBlock16};
use crate::fragment::Consts;
use crate::simd::lanes::Lanes as _;
use crate::simd::Avx512;
use crate::framebuffer::FbView;
use crate::raster::edge::{self, Edge};
use crate::raster::{var, Plane};
use crate::state::fragment::CompareFunc;
use crate::texture::sample::{Block16Wrap, Sampler};
use std::arch::x86_64::*;

/// (consts, planes, edges, pixel bounds, band): a textured triangle's spans in the band's
/// rows. The planes as the deferred queue stores them: depth, 1/w, then the varyings up to
/// the last that is not all zero (`deferred::Recorded::compact_planes`).
pub(crate) type TexPolyFn = fn(&Consts, &[Plane], &[Edge; 3], (i32, i32, i32, i32), &mut FbView);

/// Calls of the whole-triangle textured path (the deferred tests check that it ran).
#[cfg(test)]
pub(crate) static TEX_POLYS: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);

/// Blocks of a cube map on several faces (the tests check that some ran).
#[cfg(test)]
pub(crate) static JOINT_BLOCKS: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);

/// The instance for the depth function (LESS, LEQUAL), the sampler's wraps, the target
/// (a cube map, else 2D) and MODULATE (else the texel is the colour). The caller has checked
/// everything else (module note).
pub(crate) fn tex_poly_fn(_: Avx512, func: CompareFunc, wrap: Block16Wrap, cube: bool, modulate: bool) -> Option<TexPolyFn> {
    macro_rules! pick {
        ($f:literal, $c:literal) => {
            match (wrap, modulate) {
                (Block16Wrap::RepeatPot, false) => Some(tex_poly::<$f, true, false, false, $c> as TexPolyFn),
                (Block16Wrap::RepeatPot, true) => Some(tex_poly::<$f, true, false, true, $c>),
                (Block16Wrap::RepeatNpot, false) => Some(tex_poly::<$f, true, true, false, $c>),
                (Block16Wrap::RepeatNpot, true) => Some(tex_poly::<$f, true, true, true, $c>),
                (Block16Wrap::Edge, false) => Some(tex_poly::<$f, false, false, false, $c>),
                (Block16Wrap::Edge, true) => Some(tex_poly::<$f, false, false, true, $c>),
            }
        };
    }
    match (func, cube) {
        (CompareFunc::Less, false) => pick!(1, false),
        (CompareFunc::Lequal, false) => pick!(3, false),
        (CompareFunc::Less, true) => pick!(1, true),
        (CompareFunc::Lequal, true) => pick!(3, true),
        _ => None,
    }
}

fn tex_poly<const F: u8, const REP: bool, const NPOT: bool, const MOD: bool, const CUBE: bool>(k: &Consts, p: &[Plane], edges: &[Edge; 3], bounds: (i32, i32, i32, i32), view: &mut FbView) {
    #[cfg(test)]
    TEX_POLYS.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    let Some(tk) = &k.tex else { return };
    let Some(u) = tk.0.units.first() else { return };
    let base = var::TEX + 4 * u.unit;
    let at = |i: usize| p.get(i).copied().unwrap_or_default();
    let var = |i: usize| at(2 + i);
    let t = Tri {
        maxf: k.depth.map_or(0.0, |d| d.max) as f32,
        z: at(0),
        inv_w: at(1),
        str_: [var(base), var(base + 1), var(base + 2)],
        q: var(base + 3),
        color: [var(var::COLOR), var(var::COLOR + 1), var(var::COLOR + 2), var(var::COLOR + 3)],
        scale: [u.env.rgb.scale, u.env.rgb.scale, u.env.rgb.scale, u.env.alpha.scale],
    };
    // SAFETY: reached only through `tex_poly_fn`, which takes the Avx512 token.
    unsafe { poly::<F, REP, NPOT, MOD, CUBE>(&t, &u.sampler, edges, bounds, view) }
}

/// How the texels are fetched: one 2D level, or a cube map's faces (a block on one face by
/// that face's `Block16`, as the staged path's batch of one face; else `CubeBlock16`, as
/// its joint kernel — the same texels either way).
// One per triangle, on the stack: the size difference does not matter.
#[allow(clippy::large_enum_variant)]
enum Sampling<'a> {
    Flat(Block16<'a>),
    Cube { one: [Block16<'a>; 6], joint: CubeBlock16<'a> },
}

/// How a 2D triangle's 1/(q/w) is found: once per row (q/w constant over the triangle), as
/// the shading's 1/(1/w) (the q plane is the 1/w plane), or per pixel.
const Q_CONST: u8 = 0;
const Q_W: u8 = 1;
const Q_PIXEL: u8 = 2;

/// The planes and constants of one triangle.
struct Tri {
    maxf: f32,
    z: Plane,
    inv_w: Plane,
    /// S, T and R (over w).
    str_: [Plane; 3],
    /// Q (over w).
    q: Plane,
    color: [Plane; 4],
    /// The environment's RGB, RGB, RGB and alpha scales.
    scale: [f32; 4],
}

#[target_feature(enable = "avx512f,avx512bw,avx512vl,avx2")]
unsafe fn poly<const F: u8, const REP: bool, const NPOT: bool, const MOD: bool, const CUBE: bool>(t: &Tri, sampler: &Sampler, edges: &[Edge; 3], bounds: (i32, i32, i32, i32), view: &mut FbView) {
    // Built here, where the intrinsics inline (the block types hold vectors).
    let s = if CUBE {
        let Some((_, faces, off)) = sampler.cube_block16() else { return };
        // SAFETY: (the blocks made here): this function has AVX-512 F/BW, which their methods
        // need; `off` is the sampler's `cube_offsets` of `faces` (Sampler::cube_block16).
        let Some(joint) = (unsafe { CubeBlock16::new(faces, off) }) else { return };
        // (Not array::from_fn: its closure would not inline Block16::new's intrinsics.)
        let face = |f: usize| faces.get(f).and_then(|l| l.first());
        let (Some(l0), Some(l1), Some(l2), Some(l3), Some(l4), Some(l5)) = (face(0), face(1), face(2), face(3), face(4), face(5)) else { return };
        // SAFETY: as above.
        let (Some(b0), Some(b1), Some(b2), Some(b3), Some(b4), Some(b5)) = (unsafe { (Block16::new(l0), Block16::new(l1), Block16::new(l2), Block16::new(l3), Block16::new(l4), Block16::new(l5)) }) else { return };
        Sampling::Cube { one: [b0, b1, b2, b3, b4, b5], joint }
    } else {
        let Some((_, l)) = sampler.block16() else { return };
        // SAFETY: as for the cube map's blocks.
        let Some(b) = (unsafe { Block16::new(l) }) else { return };
        Sampling::Flat(b)
    };
    let s = &s;
    let bits = |p: &Plane| [p.a.to_bits(), p.b.to_bits(), p.c.to_bits()];
    let qm = if t.q.a == 0.0 && t.q.b == 0.0 {
        Q_CONST
    } else if bits(&t.q) == bits(&t.inv_w) {
        // q = 1 (no projective coordinates, as texgen gives): 1/(q/w) is the 1/(1/w) the
        // shading computes, the same operations on the same bits.
        Q_W
    } else {
        Q_PIXEL
    };
    let none = Seg { d: std::ptr::null_mut(), c: std::ptr::null_mut(), x: 0, y: 0, m: 0 };
    let mut pk = Pack { filled: 0, segs: [none; 2], nseg: 0 };
    // A block may hold pointers into two rows: both come from the buffers' base pointers
    // (a borrow per row would end the last row's).
    let (depth, color) = (view.depth.as_mut_ptr(), view.color.as_mut_ptr());
    edge::for_each_span(edges, bounds, |y, x0, x1| {
        let Some((x0, o, n)) = view.span_range(y, x0, x1) else { return };
        // SAFETY: o + n ≤ the length of both buffers (`span_range`).
        let (mut x, mut left, mut d, mut c) = unsafe { (x0, n, depth.add(o), color.add(o)) };
        while left > 0 {
            if pk.nseg == 2 {
                // SAFETY: the segments' pointers address their pixels (`Pack::add`).
                unsafe { block::<F, REP, NPOT, MOD>(t, s, qm, &pk) };
                pk.reset();
            }
            let k = left.min(16 - pk.filled);
            pk.add(x, y, k, d, c);
            if pk.filled == 16 {
                // SAFETY: as above.
                unsafe { block::<F, REP, NPOT, MOD>(t, s, qm, &pk) };
                pk.reset();
            }
            // SAFETY: k ≤ left pixels remain in the span.
            unsafe { (d, c) = (d.add(k), c.add(k)) };
            x += k as i32;
            left -= k;
        }
    });
    if pk.filled > 0 {
        // SAFETY: as above.
        unsafe { block::<F, REP, NPOT, MOD>(t, s, qm, &pk) };
    }
}

/// One span's part of a block: its lanes `m`, its row `y`, and x, depth and colour pointers
/// displaced so that lane L is pixel x + L.
#[derive(Clone, Copy)]
struct Seg {
    d: *mut u32,
    c: *mut u32,
    x: i32,
    y: i32,
    m: __mmask16,
}

/// A block being filled: up to sixteen pixels from at most two consecutive spans (rows)
/// of the triangle — spans average 12–13 pixels on the benchmark spheres, so one block per
/// span would leave four lanes in ten idle. Pixels of one triangle never overlap, so the
/// order in which its blocks are shaded changes nothing. Two segments, always both
/// processed (the second's lanes empty when there is one): a varying count would be a
/// mispredicted branch per block. (Scalars only: the lane vectors are built when the
/// block is shaded, as masked stores to memory would stall the loads.)
struct Pack {
    filled: usize,
    segs: [Seg; 2],
    nseg: usize,
}

impl Pack {
    /// Pixels x .. x + k of row y into the next k lanes (k ≤ 16 − filled, nseg < 2); `d`
    /// and `c` point at pixel x's depth and colour.
    #[inline(always)]
    fn add(&mut self, x: i32, y: i32, k: usize, d: *mut u32, c: *mut u32) {
        let f = self.filled;
        let m = (((1u32 << k) - 1) << f) as __mmask16;
        let g = Seg { d: d.wrapping_sub(f), c: c.wrapping_sub(f), x: x - f as i32, y, m };
        if self.nseg == 0 {
            // The second segment's lanes empty, its pointers valid.
            self.segs = [g, Seg { m: 0, ..g }];
        } else {
            self.segs[1] = g;
        }
        self.nseg += 1;
        self.filled += k;
    }

    fn reset(&mut self) {
        self.filled = 0;
        self.nseg = 0;
    }
}

/// Shade the block's pixels: depth, coordinates, texel, colour, stores.
/// Always inlined into `poly`'s row loop (compiled with the features; closures inherit
/// them), so that the triangle's constants are set up once, not per block.
#[inline(always)]
unsafe fn block<const F: u8, const REP: bool, const NPOT: bool, const MOD: bool>(t: &Tri, smp: &Sampling, qm: u8, pk: &Pack) {
    // SAFETY: `block` is inlined into `poly`, which has AVX-512 F/BW/VL (this function's contract); the
    // depth and colour accesses are masked to the segments' lanes, whose pointers address
    // their pixels (`Pack::add`); the other loads and stores are of local arrays of sixteen.
    unsafe {
        let set = _mm512_set1_ps;
        let segs = &pk.segs;
        // Each lane's x and row centre; then the planes' row parts b·y_c + c, the operations
        // of `row_part` on each lane's own row.
        let [g0, g1] = segs;
        let xv = _mm512_mask_mov_epi32(_mm512_set1_epi32(g0.x), g1.m, _mm512_set1_epi32(g1.x));
        let yv = _mm512_mask_mov_epi32(_mm512_set1_epi32(g0.y), g1.m, _mm512_set1_epi32(g1.y));
        let iota = _mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
        let yc = _mm512_add_ps(_mm512_cvtepi32_ps(yv), set(0.5));
        // A function, not a closure: a closure defined here would not have the features
        // (`block` has none of its own) and, when not inlined, would call the intrinsics.
        #[inline(always)]
        fn row_parts(p: &Plane, yc: __m512) -> __m512 {
            // SAFETY: inlined into `poly`, which has the features.
            unsafe { _mm512_add_ps(_mm512_mul_ps(_mm512_set1_ps(p.b), yc), _mm512_set1_ps(p.c)) }
        }
        let row = |p: &Plane| row_parts(p, yc);
        let [ps, pt, pr] = &t.str_;
        let (sa, ta, ra, qa, wa) = (set(ps.a), set(pt.a), set(pr.a), set(t.q.a), set(t.inv_w.a));
        let (zero, one, inv255) = (_mm512_setzero_ps(), set(1.0), set(1.0 / 255.0));
        let byte = _mm512_set1_epi32(0xFF);
        let lanes = lanes(pk.filled);
        let xc = _mm512_add_ps(_mm512_cvtepi32_ps(_mm512_add_epi32(xv, iota)), set(0.5));
        let zi = fixed16(_mm512_add_ps(_mm512_mul_ps(set(t.z.a), xc), row(&t.z)), set(t.maxf));
        let old = _mm512_mask_loadu_epi32(_mm512_maskz_loadu_epi32(g0.m, g0.d as *const _), g1.m, g1.d as *const _);
        // (`assume`: this function runs with the features, the block's contract above.)
        let pass = lanes & super::assume().cmp_u::<F>(zi, old);
        if pass == 0 {
            return;
        }
        for g in segs {
            _mm512_mask_storeu_epi32(g.d as *mut _, g.m & pass, zi);
        }
        // 1/(1/w): the shading's, and the 2D coordinates' when q = 1.
        let w = if MOD || qm == Q_W { _mm512_div_ps(one, _mm512_add_ps(_mm512_mul_ps(wa, xc), row(&t.inv_w))) } else { one };
        let (sr, tr) = (row(ps), row(pt));
        let texel = match smp {
            Sampling::Flat(b) => {
                let iq = match qm {
                    // q/w constant over the triangle: one reciprocal per row (as
                    // `fill_coords`), here in each lane.
                    Q_CONST => _mm512_div_ps(one, row(&t.q)),
                    Q_W => w,
                    _ => _mm512_div_ps(one, _mm512_add_ps(_mm512_mul_ps(qa, xc), row(&t.q))),
                };
                let s = _mm512_mul_ps(_mm512_add_ps(_mm512_mul_ps(sa, xc), sr), iq);
                let tt = _mm512_mul_ps(_mm512_add_ps(_mm512_mul_ps(ta, xc), tr), iq);
                b.at::<REP, NPOT>(s, tt, pass)
            }
            Sampling::Cube { one, joint } => {
                // The direction (S, T, R; q and w only scale it), projected as
                // `cube::project_chunk_body` does in the staged kernel.
                let mut dir = [[0f32; 16]; 3];
                for (v, (a, r)) in dir.iter_mut().zip([(sa, sr), (ta, tr), (ra, row(pr))]) {
                    _mm512_storeu_ps(v.as_mut_ptr(), _mm512_add_ps(_mm512_mul_ps(a, xc), r));
                }
                let (mut face, mut fs, mut ft) = ([0u8; 16], [0f32; 16], [0f32; 16]);
                crate::texture::cube::project_chunk_body(&dir[0], &dir[1], &dir[2], &mut face, &mut fs, &mut ft);
                let (fs, ft) = (_mm512_loadu_ps(fs.as_ptr()), _mm512_loadu_ps(ft.as_ptr()));
                let fv = _mm_loadu_si128(face.as_ptr() as *const __m128i);
                let f0 = face[pass.trailing_zeros() as usize & 15];
                if _mm_mask_cmpeq_epi8_mask(pass, fv, _mm_set1_epi8(f0 as i8)) == pass {
                    one[f0 as usize % 6].at::<REP, NPOT>(fs, ft, pass)
                } else {
                    #[cfg(test)]
                    JOINT_BLOCKS.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                    joint.at::<REP, NPOT>(fs, ft, &face)
                }
            }
        };
        let v = if MOD {
            // (A loop, not array::from_fn: its closure would not inherit the features.)
            let mut bits = [_mm512_setzero_si512(); 4];
            for (ch, bits) in bits.iter_mut().enumerate() {
                let col = _mm512_mul_ps(_mm512_add_ps(_mm512_mul_ps(set(t.color[ch].a), xc), row(&t.color[ch])), w);
                // Byte ch of each texel into its lane (indices within each 16-byte lane; the
                // other bytes' have bit 7 set: zeros).
                let ix = |k: u32| (0x8080_8000 | (4 * k + ch as u32)) as i32;
                let b = _mm512_shuffle_epi8(texel, _mm512_setr4_epi32(ix(0), ix(1), ix(2), ix(3)));
                let tex = _mm512_mul_ps(_mm512_cvtepi32_ps(b), inv255);
                // clamp(0, 1) then sat01: NaN → 0 (vmaxps returns its second operand).
                let c = _mm512_min_ps(_mm512_max_ps(_mm512_mul_ps(_mm512_mul_ps(col, tex), set(t.scale[ch])), zero), one);
                *bits = super::write::unit_to_bits(c);
            }
            // The low byte of each channel's bits into its byte: a | (b & mask) is one
            // ternary-logic operation (0xF8).
            let v = _mm512_and_si512(bits[0], byte);
            let v = _mm512_ternarylogic_epi32::<0xF8>(v, _mm512_slli_epi32::<8>(bits[1]), _mm512_set1_epi32(0xFF00));
            let v = _mm512_ternarylogic_epi32::<0xF8>(v, _mm512_slli_epi32::<16>(bits[2]), _mm512_set1_epi32(0xFF_0000));
            _mm512_or_si512(v, _mm512_slli_epi32::<24>(bits[3]))
        } else {
            texel
        };
        for g in segs {
            _mm512_mask_storeu_epi32(g.c as *mut _, g.m & pass, v);
        }
    }
}
