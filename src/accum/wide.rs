//! glAccum on 16-bit and float colour buffers (`framebuffer/wide.rs`): the same operations
//! and modes as the RGBA8 kernels, with the colour read and written as floats.
//!
//! LOAD / ACCUM take the stored colour as it is (a float buffer's may lie outside [0, 1]);
//! RETURN writes `acc · value` through the buffer's store, so a 16-bit buffer clamps and
//! rounds to unorm16 and a float buffer keeps the value (clamped after OSMesaColorClamp) —
//! as Mesa's accum.c does (`_mesa_pack_float_rgba_row` into the colour buffer's format).
//! Mesa mode keeps its SNORM16 arithmetic: `s16(c · value · 32767)`, wrapping sums. Wide
//! buffers are never deferred, so these run once over the rectangle, per pixel.

use super::kernels::{float_add, float_mult, mesa_add, mesa_mult, s16, stored16};
use super::{AccumMode, AccumOp};
use crate::framebuffer::wide::Store;

/// One op over a row: `acc` four channels per pixel, `color` the same pixels.
#[allow(clippy::too_many_arguments)]
pub fn row(mode: AccumMode, op: AccumOp, value: f32, acc: &mut [f32], color: &mut [[f32; 4]], mask: [bool; 4], store: &Store) {
    let scale = value * 32767.0;
    let pixels = acc.chunks_exact_mut(4).zip(color.iter_mut());
    match (mode, op) {
        (AccumMode::Float, AccumOp::Load) => pixels.for_each(|(a, c)| a.iter_mut().zip(c).for_each(|(a, c)| *a = *c * value)),
        (AccumMode::Float, AccumOp::Accum) => pixels.for_each(|(a, c)| a.iter_mut().zip(c).for_each(|(a, c)| *a += *c * value)),
        (AccumMode::Mesa, AccumOp::Load) => pixels.for_each(|(a, c)| a.iter_mut().zip(c).for_each(|(a, c)| *a = s16(*c * scale) as f32)),
        (AccumMode::Mesa, AccumOp::Accum) => {
            pixels.for_each(|(a, c)| a.iter_mut().zip(c).for_each(|(a, c)| *a = stored16(*a).wrapping_add(s16(*c * scale)) as f32))
        }
        (AccumMode::Float, AccumOp::Mult) => float_mult(acc, value),
        (AccumMode::Float, AccumOp::Add) => float_add(acc, value),
        (AccumMode::Mesa, AccumOp::Mult) => mesa_mult(acc, value),
        (AccumMode::Mesa, AccumOp::Add) => mesa_add(acc, s16(scale)),
        (_, AccumOp::Return) => {
            let s = if mode == AccumMode::Mesa { value / 32767.0 } else { value };
            for (a, c) in pixels {
                let v: [f32; 4] = std::array::from_fn(|k| if mask[k] { a[k] * s } else { c[k] });
                *c = store.apply(v);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::framebuffer::ColorFormat;

    #[test]
    fn return_goes_through_the_store() {
        let f = Store::new(ColorFormat::Rgba32F, false);
        let mut acc = vec![0.0; 8];
        let mut c = vec![[0.5, 1.5, -0.25, 1.0], [0.0; 4]];
        row(AccumMode::Float, AccumOp::Load, 2.0, &mut acc, &mut c, [true; 4], &f);
        assert_eq!(&acc[..4], &[1.0, 3.0, -0.5, 2.0]);
        row(AccumMode::Float, AccumOp::Accum, 1.0, &mut acc, &mut c, [true; 4], &f);
        assert_eq!(&acc[..4], &[1.5, 4.5, -0.75, 3.0]);
        row(AccumMode::Float, AccumOp::Return, 0.5, &mut acc, &mut c, [true, true, false, true], &f);
        assert_eq!(c[0], [0.75, 2.25, -0.25, 1.5], "float buffers keep RETURN's values; blue masked");
        let s16 = Store::new(ColorFormat::Rgba16, false);
        row(AccumMode::Float, AccumOp::Return, 0.5, &mut acc, &mut c, [true; 4], &s16);
        assert_eq!(c[0], [0.75, 1.0, 0.0, 1.0].map(|v: f32| crate::framebuffer::wide::unorm16(v) as f32 / 65535.0));
        // Mesa mode: s16 truncation of c · value · 32767.
        let mut c = vec![[0.5, 1.0, 0.0, 0.25]];
        let mut acc = vec![0.0; 4];
        row(AccumMode::Mesa, AccumOp::Load, 1.0, &mut acc, &mut c, [true; 4], &f);
        assert_eq!(acc, [16383.0, 32767.0, 0.0, 8191.0]);
        row(AccumMode::Mesa, AccumOp::Return, 1.0, &mut acc, &mut c, [true; 4], &f);
        assert_eq!(c[0][1], 1.0);
    }
}
