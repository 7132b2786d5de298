//! The portable level of [`Lanes`]: four lanes in arrays, plain Rust that every target
//! compiles (LLVM turns the array loops into the target's vector instructions: SSE2 on
//! x86-64, NEON on AArch64). Each operation is the scalar filter's, lane for lane; the
//! x86-specific semantics the trait fixes (maxps/minps with NaN, cvtps2dq's rounding, the
//! 16-bit lerp modulo 2^16) are written out.

use super::lanes::Lanes;

/// The token of the portable level: no instruction to prove, so anyone may make one.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Portable;

/// 1.5·2^23: adding and subtracting rounds half to even (|x| < 2^22).
const MAGIC: f32 = 12_582_912.0;

#[inline(always)]
fn map<T: Copy, U>(a: [T; 4], f: impl Fn(T) -> U) -> [U; 4] {
    [f(a[0]), f(a[1]), f(a[2]), f(a[3])]
}

#[inline(always)]
fn zip<T: Copy, U>(a: [T; 4], b: [T; 4], f: impl Fn(T, T) -> U) -> [U; 4] {
    [f(a[0], b[0]), f(a[1], b[1]), f(a[2], b[2]), f(a[3], b[3])]
}

/// One 16-bit half of [`Lanes::lerp16`].
#[inline(always)]
fn lerp_half(a: u16, b: u16, w: u16) -> u16 {
    (a << 8).wrapping_add(b.wrapping_sub(a).wrapping_mul(w)).wrapping_add(128) >> 8
}

impl Lanes for Portable {
    const N: usize = 4;
    type F = [f32; 4];
    type I = [i32; 4];

    #[inline(always)]
    fn splat_f(self, x: f32) -> [f32; 4] {
        [x; 4]
    }
    #[inline(always)]
    fn splat_i(self, x: i32) -> [i32; 4] {
        [x; 4]
    }
    #[inline(always)]
    fn load_f(self, v: &[f32]) -> [f32; 4] {
        [v[0], v[1], v[2], v[3]]
    }
    #[inline(always)]
    fn store_u(self, v: [i32; 4], out: &mut [u32]) {
        for (o, x) in out[..4].iter_mut().zip(v) {
            *o = x as u32;
        }
    }
    #[inline(always)]
    fn mul_f(self, a: [f32; 4], b: [f32; 4]) -> [f32; 4] {
        zip(a, b, |x, y| x * y)
    }
    #[inline(always)]
    fn max_f(self, a: [f32; 4], b: [f32; 4]) -> [f32; 4] {
        zip(a, b, |x, y| if x > y { x } else { y })
    }
    #[inline(always)]
    fn min_f(self, a: [f32; 4], b: [f32; 4]) -> [f32; 4] {
        zip(a, b, |x, y| if x < y { x } else { y })
    }
    #[inline(always)]
    fn frac(self, s: [f32; 4]) -> [f32; 4] {
        map(s, |s| {
            // ⌊s⌋ by truncation and a correction (f32::floor is a libm call on baseline x86-64).
            let t = (s as i32) as f32;
            let t = t - if t > s { 1.0 } else { 0.0 };
            if s.abs() < 8_388_608.0 {
                s - t
            } else {
                0.0
            }
        })
    }
    #[inline(always)]
    fn round_i(self, x: [f32; 4]) -> [i32; 4] {
        map(x, |x| ((x + MAGIC) - MAGIC) as i32)
    }
    #[inline(always)]
    fn trunc_i(self, x: [f32; 4]) -> [i32; 4] {
        map(x, |x| x as i32)
    }
    #[inline(always)]
    fn add_i(self, a: [i32; 4], b: [i32; 4]) -> [i32; 4] {
        zip(a, b, i32::wrapping_add)
    }
    #[inline(always)]
    fn sub_i(self, a: [i32; 4], b: [i32; 4]) -> [i32; 4] {
        zip(a, b, i32::wrapping_sub)
    }
    #[inline(always)]
    fn mul_i(self, a: [i32; 4], b: [i32; 4]) -> [i32; 4] {
        zip(a, b, i32::wrapping_mul)
    }
    #[inline(always)]
    fn and_i(self, a: [i32; 4], b: [i32; 4]) -> [i32; 4] {
        zip(a, b, |x, y| x & y)
    }
    #[inline(always)]
    fn or_i(self, a: [i32; 4], b: [i32; 4]) -> [i32; 4] {
        zip(a, b, |x, y| x | y)
    }
    #[inline(always)]
    fn min_i(self, a: [i32; 4], b: [i32; 4]) -> [i32; 4] {
        zip(a, b, i32::min)
    }
    #[inline(always)]
    fn gt_i(self, a: [i32; 4], b: [i32; 4]) -> [i32; 4] {
        zip(a, b, |x, y| -((x > y) as i32))
    }
    #[inline(always)]
    fn sra8(self, a: [i32; 4]) -> [i32; 4] {
        map(a, |x| x >> 8)
    }
    #[inline(always)]
    fn srl8(self, a: [i32; 4]) -> [i32; 4] {
        map(a, |x| ((x as u32) >> 8) as i32)
    }
    #[inline(always)]
    fn sll8(self, a: [i32; 4]) -> [i32; 4] {
        map(a, |x| ((x as u32) << 8) as i32)
    }
    #[inline(always)]
    fn lerp16(self, a: [i32; 4], b: [i32; 4], w: [i32; 4]) -> [i32; 4] {
        let mut r = [0i32; 4];
        for k in 0..4 {
            let (a, b, w) = (a[k] as u32, b[k] as u32, w[k] as u32);
            let lo = lerp_half(a as u16, b as u16, w as u16) as u32;
            let hi = lerp_half((a >> 16) as u16, (b >> 16) as u16, (w >> 16) as u16) as u32;
            r[k] = (lo | hi << 16) as i32;
        }
        r
    }
    #[inline(always)]
    fn gather(self, tex: &[u32], idx: [i32; 4]) -> [i32; 4] {
        let last = tex.len().saturating_sub(1);
        map(idx, |i| tex.get((i.max(0) as usize).min(last)).copied().unwrap_or(0) as i32)
    }
}
