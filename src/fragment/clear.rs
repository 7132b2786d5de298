//! glClear's buffer fills (§4.2.3): each limited to a rectangle (the scissor box when the
//! scissor test is on) and to the colour / depth / stencil write masks.

use crate::framebuffer::Framebuffer;
use crate::raster::ClipRect;

/// `r` intersected with the framebuffer, as (x0, y0, x1, y1) in pixels; None when empty.
fn bounds(fb: &Framebuffer, r: ClipRect) -> Option<(usize, usize, usize, usize)> {
    let all = ClipRect { x0: 0, y0: 0, x1: fb.width() as i32, y1: fb.height() as i32 };
    let c = r.intersect(&all);
    (!c.is_empty()).then_some((c.x0 as usize, c.y0 as usize, c.x1 as usize, c.y1 as usize))
}

fn fill<T: Copy>(buf: &mut [T], w: usize, b: (usize, usize, usize, usize), f: impl Fn(T) -> T) {
    let (x0, y0, x1, y1) = b;
    for y in y0..y1 {
        for v in &mut buf[y * w + x0..y * w + x1] {
            *v = f(*v);
        }
    }
}

/// Colour: `value` (RGBA8 packed) where `mask` has bits, the old value elsewhere.
pub fn color(fb: &mut Framebuffer, r: ClipRect, value: u32, mask: u32) {
    let Some(b) = bounds(fb, r) else { return };
    if mask == 0 {
        return;
    }
    let w = fb.width() as usize;
    fill(&mut fb.color, w, b, |old| (value & mask) | (old & !mask));
}

/// Depth: `value` in the buffer's fixed point (callers skip this when the depth mask is off).
pub fn depth(fb: &mut Framebuffer, r: ClipRect, value: u32) {
    let Some(b) = bounds(fb, r) else { return };
    let w = fb.width() as usize;
    if fb.has_depth() {
        fill(&mut fb.depth, w, b, |_| value);
    }
}

/// Stencil: `value` through `write_mask` (both already masked to the buffer's bits).
pub fn stencil(fb: &mut Framebuffer, r: ClipRect, value: u8, write_mask: u8) {
    let Some(b) = bounds(fb, r) else { return };
    let w = fb.width() as usize;
    if fb.has_stencil() && write_mask != 0 {
        fill(&mut fb.stencil, w, b, |old| (value & write_mask) | (old & !write_mask));
    }
}

/// Accumulation buffer: every pixel of the rectangle set to `value`.
pub fn accum(fb: &mut Framebuffer, r: ClipRect, value: [f32; 4]) {
    let Some((x0, y0, x1, y1)) = bounds(fb, r) else { return };
    let w = fb.width() as usize;
    if let Some(a) = fb.accum.as_mut() {
        for y in y0..y1 {
            for px in a[4 * (y * w + x0)..4 * (y * w + x1)].chunks_exact_mut(4) {
                px.copy_from_slice(&value);
            }
        }
    }
}
