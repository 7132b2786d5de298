//! The accumulation ops on an RGB565 colour buffer (OSMESA_RGB_565 contexts): the same
//! arithmetic as `kernels`, with the colour read as 5/6/5-bit fixed point and RETURN rounded
//! to 5/6/5 bits. The buffer stores 8-bit values whose top bits are the channel and whose low
//! bits replicate them (see `framebuffer`); alpha is stored as 255 (1.0). A plain per-pixel
//! loop: this format is rare with an accumulation buffer, so it is not tuned.

use super::kernels::{s16, sat, stored16, ROUND_MAGIC};
use super::{AccumMode, AccumOp};
use crate::framebuffer::Quantize;

/// Bits of R, G, B, A (alpha converts as 8 bits: it always holds 255).
const BITS: [u32; 4] = [5, 6, 5, 8];

/// Per channel: stored byte → `k · (1/(2^bits − 1))` in f32, as Mesa unpacks.
fn lut() -> &'static [[f32; 256]; 4] {
    static LUT: std::sync::OnceLock<[[f32; 256]; 4]> = std::sync::OnceLock::new();
    LUT.get_or_init(|| {
        let mut t = [[0.0; 256]; 4];
        for (c, bits) in BITS.iter().enumerate() {
            let inv = 1.0 / ((1u32 << bits) - 1) as f32;
            for (v, e) in t[c].iter_mut().enumerate() {
                *e = (v as u32 >> (8 - bits)) as f32 * inv;
            }
        }
        t
    })
}

/// The four components of a stored pixel as fixed point.
fn read(lut: &[[f32; 256]; 4], p: u32) -> [f32; 4] {
    let b = p.to_le_bytes();
    [lut[0][b[0] as usize], lut[1][b[1] as usize], lut[2][b[2] as usize], lut[3][b[3] as usize]]
}

/// Clamp, round half to even to 5/6/5 bits, re-expand by bit replication.
fn pack(x: [f32; 4]) -> u32 {
    let mut b = [0u8; 4];
    for (k, bits) in BITS.iter().enumerate() {
        let max = ((1u32 << bits) - 1) as f32;
        let q = (sat(x[k]) * max + ROUND_MAGIC).to_bits() & 0xff;
        b[k] = ((q << (8 - bits)) | (q >> (2 * bits - 8))) as u8;
    }
    u32::from_le_bytes(b)
}

/// `f(channels, colour components, stored pixel)` for each pixel of a row.
#[inline(always)]
fn each(acc: &mut [f32], color: &mut [u32], f: impl Fn(&mut [f32], [f32; 4], &mut u32)) {
    let lut = lut();
    for (a, p) in acc.chunks_exact_mut(4).zip(color.iter_mut()) {
        f(a, read(lut, *p), p);
    }
}

/// One op over a row: `acc` has 4 channels per pixel of `color`. `mask` is the per-byte
/// colour mask (set bits are written), `q` the format's quantisation. The op is chosen once
/// per row, outside the pixel loop.
pub fn row(mode: AccumMode, op: AccumOp, value: f32, acc: &mut [f32], color: &mut [u32], mask: u32, q: Quantize) {
    let scale = value * 32767.0;
    let ret = |s: f32| {
        move |a: &mut [f32], _: [f32; 4], p: &mut u32| {
            let v = pack([a[0] * s, a[1] * s, a[2] * s, a[3] * s]);
            *p = q.apply((v & mask) | (*p & !mask));
        }
    };
    match (mode, op) {
        (AccumMode::Float, AccumOp::Load) => each(acc, color, |a, c, _| (0..4).for_each(|k| a[k] = c[k] * value)),
        (AccumMode::Float, AccumOp::Accum) => each(acc, color, |a, c, _| (0..4).for_each(|k| a[k] += c[k] * value)),
        (AccumMode::Float, AccumOp::Mult) => acc.iter_mut().for_each(|a| *a *= value),
        (AccumMode::Float, AccumOp::Add) => acc.iter_mut().for_each(|a| *a += value),
        (AccumMode::Float, AccumOp::Return) => each(acc, color, ret(value)),
        (AccumMode::Mesa, AccumOp::Load) => each(acc, color, |a, c, _| (0..4).for_each(|k| a[k] = s16(c[k] * scale) as f32)),
        (AccumMode::Mesa, AccumOp::Accum) => each(acc, color, |a, c, _| {
            (0..4).for_each(|k| a[k] = stored16(a[k]).wrapping_add(s16(c[k] * scale)) as f32)
        }),
        (AccumMode::Mesa, AccumOp::Mult) => acc.iter_mut().for_each(|a| *a = s16(stored16(*a) as f32 * value) as f32),
        (AccumMode::Mesa, AccumOp::Add) => acc.iter_mut().for_each(|a| *a = stored16(*a).wrapping_add(s16(scale)) as f32),
        (AccumMode::Mesa, AccumOp::Return) => each(acc, color, ret(value / 32767.0)),
    }
}
