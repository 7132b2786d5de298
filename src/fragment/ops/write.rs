//! The colour write (§4.1.8 blending, §4.1.10 the logical operation, §4.2.2 the colour mask,
//! the buffer's quantisation): one instance per fixed blend mode and mask, the general blend,
//! the logical operation, no write at all, and the direct
//! texel write of unlit REPLACE texturing (the AVX-512 REPLACE write is
//! simd/avx512/write.rs).

use super::blend::{self, fixed_blend, mode};
use crate::fragment::convert::unorm8x4;
use crate::fragment::stages::{Chunk, Rows};
use crate::fragment::texturing;
use crate::fragment::{Consts, CHUNK};
use crate::framebuffer::{pack_rgba, unpack_rgba, ColorFormat};
use crate::raster::Planes;
use crate::simd::multiversion;

multiversion! {
/// Colour write (blend, mask, quantisation), compiled for every level. Branch-free: every
/// pixel of the chunk is blended and dead pixels keep their old value, so the loop
/// vectorises (a fixed blend mode's factors fold to constants; GENERAL keeps its matches).
pub(crate) fn write<const B: u8, const MASKED: bool>(k: &Consts, c: &Chunk, row: &mut [u32]) = write_body;
}

#[inline(always)]
fn write_body<const B: u8, const MASKED: bool>(k: &Consts, c: &Chunk, row: &mut [u32]) {
    let bk = match (B, &k.blend) {
        (mode::GENERAL, Some(b)) => *b,
        _ => fixed_blend(B, k.blend.map_or([0; 4], |b| b.color)),
    };
    let (m, q) = (k.color_mask, k.quant);
    let n = c.len();
    let row = &mut row[..n];
    let [cr, cg, cb, ca] = &c.rgba;
    if B == mode::REPLACE {
        for i in 0..n {
            let old = row[i];
            let v = pack_rgba(unorm8x4([cr[i], cg[i], cb[i], ca[i]]));
            let v = q.apply(if MASKED { (v & m) | (old & !m) } else { v });
            row[i] = if c.alive[i] { v } else { old };
        }
        return;
    }
    for i in 0..n {
        let old = row[i];
        let s = unorm8x4([cr[i], cg[i], cb[i], ca[i]]);
        let v = pack_rgba(blend::blend(&bk, s, unpack_rgba(old)));
        let v = q.apply(if MASKED { (v & m) | (old & !m) } else { v });
        row[i] = if c.alive[i] { v } else { old };
    }
}

multiversion! {
/// Colour write with the logical operation (§4.1.10, `logic.rs`), compiled for every level:
/// the fragment colour in unorm8 quantised to the buffer's format, combined with the stored
/// pixel by the operation's masks, then the colour mask. Branch-free as [`write`].
pub(crate) fn write_logic<const MASKED: bool>(k: &Consts, c: &Chunk, row: &mut [u32]) = write_logic_body;
}

#[inline(always)]
fn write_logic_body<const MASKED: bool>(k: &Consts, c: &Chunk, row: &mut [u32]) {
    let Some(lm) = k.logic else { return };
    let (m, q) = (k.color_mask, k.quant);
    let n = c.len();
    let row = &mut row[..n];
    let [cr, cg, cb, ca] = &c.rgba;
    for i in 0..n {
        let old = row[i];
        let s = q.apply(pack_rgba(unorm8x4([cr[i], cg[i], cb[i], ca[i]])));
        let v = super::logic::apply(&lm, s, old);
        let v = q.apply(if MASKED { (v & m) | (old & !m) } else { v });
        row[i] = if c.alive[i] { v } else { old };
    }
}

pub(crate) fn write_none(_: crate::simd::Isa, _: &Consts, _: &Chunk, _: &mut [u32]) {}

multiversion! {
/// The direct textured write ([`texturing::TexK::is_direct`]): where the depth / stencil
/// stage let the fragment live, the texel is the colour (quantised to the buffer's format).
/// Compiled for AVX-512 as well, as [`shade_tex`] (the same bits).
pub(crate) fn write_direct(k: &Consts, p: &Planes, r: &Rows, c: &mut Chunk, row: &mut [u32]) = write_direct_body;
}

#[inline(always)]
pub(crate) fn write_direct_body(k: &Consts, p: &Planes, r: &Rows, c: &mut Chunk, row: &mut [u32]) {
    let Some(tk) = &k.tex else { return };
    let mut t = [0u32; CHUNK];
    texturing::sample_direct(&tk.0, p, c.x0, r.y, c.len(), &mut c.tex, &mut t);
    let q = k.quant;
    let n = c.len();
    let row = &mut row[..n];
    let alive = &c.alive[..n];
    if q == ColorFormat::Rgba8.quantize() {
        // RGBA8 buffers keep every bit: no quantisation. Every fragment alive (no depth or
        // stencil test, or all passed): a plain copy; else a select the compiler vectorises.
        if alive.iter().fold(true, |a, &b| a & b) {
            row.copy_from_slice(&t[..n]);
        } else {
            for ((o, &v), &a) in row.iter_mut().zip(&t[..n]).zip(alive) {
                let m = 0u32.wrapping_sub(a as u32);
                *o = (v & m) | (*o & !m);
            }
        }
    } else {
        for i in 0..n {
            let old = row[i];
            row[i] = if alive[i] { q.apply(t[i]) } else { old };
        }
    }
}
