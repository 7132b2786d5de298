//! glClear's buffer fills (§4.2.3): each limited to a rectangle (the scissor box when the
//! scissor test is on) and to the colour / depth / stencil write masks; the accumulation
//! buffer's fill too (GL_ACCUM_BUFFER_BIT), so that it stays in order with deferred glAccum.

use crate::framebuffer::{FbView, Framebuffer};
use crate::raster::ClipRect;

fn fill<T: Copy>(buf: &mut [T], w: usize, b: (usize, usize, usize, usize), f: impl Fn(T) -> T) {
    let (x0, y0, x1, y1) = b;
    for y in y0..y1 {
        for v in &mut buf[y * w + x0..y * w + x1] {
            *v = f(*v);
        }
    }
}

/// `fill` for a value written whole (no mask): plain stores, and one run over the buffer
/// when the rectangle spans whole rows (the usual full-window clear).
fn fill_value<T: Copy>(buf: &mut [T], w: usize, b: (usize, usize, usize, usize), value: T) {
    fill_rows(buf, w, b, |run| run.fill(value));
}

/// [`fill_value`] for the 32-bit colour and depth buffers: with AVX2 where the CPU has it
/// (the baseline build fills with 16-byte stores, the limit of a band's clear).
fn fill_u32(buf: &mut [u32], w: usize, b: (usize, usize, usize, usize), value: u32) {
    fill_u32_at(crate::simd::isa(), buf, w, b, value)
}

#[inline(always)]
fn fill_u32_body(buf: &mut [u32], w: usize, b: (usize, usize, usize, usize), value: u32) {
    fill_rows(buf, w, b, |run| run.fill(value));
}

crate::simd::multiversion! {
    /// The fill at each level (the wider stores of AVX2 and AVX-512).
    fn fill_u32_at(buf: &mut [u32], w: usize, b: (usize, usize, usize, usize), value: u32) = fill_u32_body;
}

/// `f` on each row's run x0..x1 of rows y0..y1 (one run when the rows are whole).
#[inline(always)]
fn fill_rows<T>(buf: &mut [T], w: usize, (x0, y0, x1, y1): (usize, usize, usize, usize), mut f: impl FnMut(&mut [T])) {
    if x0 == 0 && x1 == w {
        f(&mut buf[y0 * w..y1 * w]);
    } else {
        for y in y0..y1 {
            f(&mut buf[y * w + x0..y * w + x1]);
        }
    }
}

/// The colour, depth and stencil part of one glClear, decided (values, masks, rectangle)
/// when the command runs and applied then or later, band by band (`fragment::deferred`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ClearOp {
    pub rect: ClipRect,
    /// RGBA8 value and the bits it replaces (none when the mask is 0).
    pub color: Option<(u32, u32)>,
    /// The same for a 16-bit or float colour buffer: the value as stored and the channels
    /// written (`framebuffer/wide.rs`).
    pub wide: Option<([f32; 4], [bool; 4])>,
    /// Fixed-point depth (none when the depth mask is off or there is no depth buffer).
    pub depth: Option<u32>,
    /// Value and write mask, both masked to the buffer's bits (none when the mask is 0).
    pub stencil: Option<(u8, u8)>,
    /// The accumulation value stored (GL_ACCUM_BUFFER_BIT; none without the bit or a buffer).
    pub accum: Option<[f32; 4]>,
}

impl ClearOp {
    pub fn new(rect: ClipRect) -> ClearOp {
        ClearOp { rect, color: None, wide: None, depth: None, stencil: None, accum: None }
    }
    /// Whether applying it changes nothing.
    pub fn is_noop(&self) -> bool {
        self.rect.is_empty() || (self.color.is_none() && self.wide.is_none() && self.depth.is_none() && self.stencil.is_none() && self.accum.is_none())
    }
}

/// Apply `op` to the rows `view` holds (the whole buffer for [`Framebuffer::view_mut`]).
pub fn apply(view: &mut FbView, op: &ClearOp) {
    let w = view.width as usize;
    let rows = ClipRect { x0: 0, y0: view.y0 as i32, x1: w as i32, y1: (view.y0 + view.rows) as i32 };
    let r = op.rect.intersect(&rows);
    if r.is_empty() {
        return;
    }
    let y0 = view.y0 as i32;
    let b = (r.x0 as usize, (r.y0 - y0) as usize, r.x1 as usize, (r.y1 - y0) as usize);
    match op.color {
        Some((value, u32::MAX)) => fill_u32(view.color, w, b, value),
        Some((value, mask)) if mask != 0 => fill(view.color, w, b, |old| (value & mask) | (old & !mask)),
        _ => {}
    }
    if let Some((value, mask)) = op.wide {
        if view.wide.len() >= w * view.rows as usize {
            fill(view.wide, w, b, |old| std::array::from_fn(|c| if mask[c] { value[c] } else { old[c] }));
        }
    }
    if let Some(value) = op.depth {
        if !view.depth.is_empty() {
            fill_u32(view.depth, w, b, value);
        }
    }
    if let Some(value) = op.accum {
        if view.accum.len() >= 4 * w * view.rows as usize {
            for y in b.1..b.3 {
                for px in view.accum[4 * (y * w + b.0)..4 * (y * w + b.2)].chunks_exact_mut(4) {
                    px.copy_from_slice(&value);
                }
            }
        }
    }
    if !view.stencil.is_empty() {
        match op.stencil {
            // Every bit written: the old value does not matter.
            Some((value, u8::MAX)) => fill_value(view.stencil, w, b, value),
            Some((value, m)) if m != 0 => fill(view.stencil, w, b, |old| (value & m) | (old & !m)),
            _ => {}
        }
    }
}

/// Colour: `value` (RGBA8 packed) where `mask` has bits, the old value elsewhere.
#[cfg_attr(not(feature = "internals"), allow(dead_code))] // for the tests and benches
pub fn color(fb: &mut Framebuffer, r: ClipRect, value: u32, mask: u32) {
    apply(&mut fb.view_mut(), &ClearOp { color: Some((value, mask)), ..ClearOp::new(r) });
}

/// Depth: `value` in the buffer's fixed point (callers skip this when the depth mask is off).
#[cfg_attr(not(feature = "internals"), allow(dead_code))] // for the tests and benches
pub fn depth(fb: &mut Framebuffer, r: ClipRect, value: u32) {
    apply(&mut fb.view_mut(), &ClearOp { depth: Some(value), ..ClearOp::new(r) });
}

/// Stencil: `value` through `write_mask` (both already masked to the buffer's bits).
#[cfg_attr(not(feature = "internals"), allow(dead_code))] // for the tests and benches
pub fn stencil(fb: &mut Framebuffer, r: ClipRect, value: u8, write_mask: u8) {
    apply(&mut fb.view_mut(), &ClearOp { stencil: Some((value, write_mask)), ..ClearOp::new(r) });
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `r` intersected with the framebuffer, as (x0, y0, x1, y1) in pixels; None when empty.
    fn bounds(fb: &Framebuffer, r: ClipRect) -> Option<(usize, usize, usize, usize)> {
        let all = ClipRect { x0: 0, y0: 0, x1: fb.width() as i32, y1: fb.height() as i32 };
        let c = r.intersect(&all);
        (!c.is_empty()).then_some((c.x0 as usize, c.y0 as usize, c.x1 as usize, c.y1 as usize))
    }
    use crate::framebuffer::FbConfig;

    /// The whole-value fills give what the masked read-modify-write gives.
    #[test]
    fn fast_fills_match_masked_fills() {
        for (stencil_bits, rect) in [(8, ClipRect { x0: 0, y0: 0, x1: 9, y1: 5 }), (8, ClipRect { x0: 2, y0: 1, x1: 7, y1: 4 }), (4, ClipRect { x0: -3, y0: 2, x1: 99, y1: 99 })] {
            let mut fb = Framebuffer::new(9, 5, FbConfig { depth_bits: 24, stencil_bits, accum_bits: 0 });
            for (i, p) in fb.color.iter_mut().enumerate() {
                *p = (i as u32).wrapping_mul(0x9E37_79B9);
            }
            let max = fb.stencil_max();
            for (i, s) in fb.stencil.iter_mut().enumerate() {
                *s = (i as u8).wrapping_mul(37) & max;
            }
            let mut want = fb.clone();
            color(&mut fb, rect, 0x1122_3344, u32::MAX);
            stencil(&mut fb, rect, 0x5 & want.stencil_max(), want.stencil_max());
            depth(&mut fb, rect, 77);
            let (w, b) = (want.width() as usize, bounds(&want, rect).unwrap());
            // The masked write's formula with every bit written (mask u32::MAX).
            #[allow(clippy::erasing_op)]
            fill(&mut want.color, w, b, |old| (0x1122_3344 & u32::MAX) | (old & !u32::MAX));
            let (v, m) = (0x5 & want.stencil_max(), want.stencil_max());
            fill(&mut want.stencil, w, b, |old| (v & m) | (old & !m));
            fill(&mut want.depth, w, b, |_| 77);
            assert_eq!((&fb.color, &fb.stencil, &fb.depth), (&want.color, &want.stencil, &want.depth), "{rect:?}");
        }
    }

    /// A clear applied band by band gives what it gives on the whole buffer.
    #[test]
    fn banded_clear_matches_whole_clear() {
        let mut fb = Framebuffer::new(7, 9, FbConfig { depth_bits: 16, stencil_bits: 8, accum_bits: 0 });
        for (i, p) in fb.color.iter_mut().enumerate() {
            *p = (i as u32).wrapping_mul(0x0101_0107);
        }
        for rect in [ClipRect { x0: 1, y0: 2, x1: 6, y1: 8 }, ClipRect { x0: -5, y0: -5, x1: 50, y1: 50 }] {
            for mask in [u32::MAX, 0x00ff_00ff] {
                let op = ClearOp { rect, color: Some((0xdead_beef, mask)), wide: None, depth: Some(99), stencil: Some((3, 0x0f)), accum: None };
                let mut whole = fb.clone();
                apply(&mut whole.view_mut(), &op);
                let mut banded = fb.clone();
                for mut band in banded.bands_mut(2) {
                    apply(&mut band, &op);
                }
                assert_eq!((&whole.color, &whole.depth, &whole.stencil), (&banded.color, &banded.depth, &banded.stencil));
            }
        }
    }
}
