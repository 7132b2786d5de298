//! The portable levels of [`Lanes`], plain Rust that every target compiles: [`One`], one lane
//! of plain values — the form the per-fragment rules take, so a rule written over `Lanes`
//! (e.g. `lanes::depth_unorm`) is the same source at one lane and at sixteen — and
//! [`Portable`], four lanes in arrays, which LLVM turns into the target's vector
//! instructions (SSE2 on x86-64, NEON on AArch64). Each operation is the scalar rule's; the
//! x86-specific semantics the trait fixes (maxps/minps with NaN, cvtps2dq's rounding, the
//! 16-bit lerp modulo 2^16) are written out once, in [`One`], and [`Portable`] applies them
//! lane by lane.

use super::lanes::Lanes;
use crate::state::fragment::CompareFunc;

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

#[inline(always)]
fn zip3<T: Copy, U>(a: [T; 4], b: [T; 4], c: [T; 4], f: impl Fn(T, T, T) -> U) -> [U; 4] {
    [f(a[0], b[0], c[0]), f(a[1], b[1], c[1]), f(a[2], b[2], c[2]), f(a[3], b[3], c[3])]
}

/// One 16-bit half of [`Lanes::lerp16`].
#[inline(always)]
fn lerp_half(a: u16, b: u16, w: u16) -> u16 {
    (a << 8).wrapping_add(b.wrapping_sub(a).wrapping_mul(w)).wrapping_add(128) >> 8
}

/// The token of the one-lane level (the per-fragment form of the lane rules).
#[derive(Clone, Copy, Debug)]
pub(crate) struct One;

impl Lanes for One {
    const N: usize = 1;
    type F = f32;
    type I = i32;
    type M = bool;

    #[inline(always)]
    fn splat_f(self, x: f32) -> f32 {
        x
    }
    #[inline(always)]
    fn splat_i(self, x: i32) -> i32 {
        x
    }
    #[inline(always)]
    fn load_f(self, v: &[f32]) -> f32 {
        v[0]
    }
    #[inline(always)]
    fn store_u(self, v: i32, out: &mut [u32]) {
        out[0] = v as u32;
    }
    #[inline(always)]
    fn add_f(self, a: f32, b: f32) -> f32 {
        a + b
    }
    #[inline(always)]
    fn mul_f(self, a: f32, b: f32) -> f32 {
        a * b
    }
    #[inline(always)]
    fn to_f(self, a: i32) -> f32 {
        a as f32
    }
    #[inline(always)]
    fn lt_f(self, a: f32, b: f32) -> bool {
        a < b
    }
    #[inline(always)]
    fn bits(self, a: f32) -> i32 {
        a.to_bits() as i32
    }
    #[inline(always)]
    fn max_f(self, a: f32, b: f32) -> f32 {
        if a > b {
            a
        } else {
            b
        }
    }
    #[inline(always)]
    fn min_f(self, a: f32, b: f32) -> f32 {
        if a < b {
            a
        } else {
            b
        }
    }
    #[inline(always)]
    fn frac(self, s: f32) -> f32 {
        // ⌊s⌋ by truncation and a correction (f32::floor is a libm call on baseline x86-64).
        let t = (s as i32) as f32;
        let t = t - if t > s { 1.0 } else { 0.0 };
        if s.abs() < 8_388_608.0 {
            s - t
        } else {
            0.0
        }
    }
    #[inline(always)]
    fn round_i(self, x: f32) -> i32 {
        ((x + MAGIC) - MAGIC) as i32
    }
    #[inline(always)]
    fn trunc_i(self, x: f32) -> i32 {
        x as i32
    }
    #[inline(always)]
    fn add_i(self, a: i32, b: i32) -> i32 {
        a.wrapping_add(b)
    }
    #[inline(always)]
    fn sub_i(self, a: i32, b: i32) -> i32 {
        a.wrapping_sub(b)
    }
    #[inline(always)]
    fn mul_i(self, a: i32, b: i32) -> i32 {
        a.wrapping_mul(b)
    }
    #[inline(always)]
    fn and_i(self, a: i32, b: i32) -> i32 {
        a & b
    }
    #[inline(always)]
    fn or_i(self, a: i32, b: i32) -> i32 {
        a | b
    }
    #[inline(always)]
    fn min_i(self, a: i32, b: i32) -> i32 {
        a.min(b)
    }
    #[inline(always)]
    fn gt_i(self, a: i32, b: i32) -> i32 {
        -((a > b) as i32)
    }
    #[inline(always)]
    fn select_i(self, m: bool, a: i32, b: i32) -> i32 {
        if m {
            a
        } else {
            b
        }
    }
    #[inline(always)]
    fn cmp_u<const F: u8>(self, a: i32, b: i32) -> bool {
        CompareFunc::from_u8(F).test(a as u32, b as u32)
    }
    #[inline(always)]
    fn sra8(self, a: i32) -> i32 {
        a >> 8
    }
    #[inline(always)]
    fn srl8(self, a: i32) -> i32 {
        ((a as u32) >> 8) as i32
    }
    #[inline(always)]
    fn sll8(self, a: i32) -> i32 {
        ((a as u32) << 8) as i32
    }
    #[inline(always)]
    fn lerp16(self, a: i32, b: i32, w: i32) -> i32 {
        let (a, b, w) = (a as u32, b as u32, w as u32);
        let lo = lerp_half(a as u16, b as u16, w as u16) as u32;
        let hi = lerp_half((a >> 16) as u16, (b >> 16) as u16, (w >> 16) as u16) as u32;
        (lo | hi << 16) as i32
    }
    #[inline(always)]
    fn gather(self, tex: &[u32], idx: i32) -> i32 {
        let last = tex.len().saturating_sub(1);
        tex.get((idx.max(0) as usize).min(last)).copied().unwrap_or(0) as i32
    }
}

impl Lanes for Portable {
    const N: usize = 4;
    type F = [f32; 4];
    type I = [i32; 4];
    type M = [bool; 4];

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
    fn add_f(self, a: [f32; 4], b: [f32; 4]) -> [f32; 4] {
        zip(a, b, |x, y| One.add_f(x, y))
    }
    #[inline(always)]
    fn mul_f(self, a: [f32; 4], b: [f32; 4]) -> [f32; 4] {
        zip(a, b, |x, y| One.mul_f(x, y))
    }
    #[inline(always)]
    fn to_f(self, a: [i32; 4]) -> [f32; 4] {
        map(a, |x| One.to_f(x))
    }
    #[inline(always)]
    fn lt_f(self, a: [f32; 4], b: [f32; 4]) -> [bool; 4] {
        zip(a, b, |x, y| One.lt_f(x, y))
    }
    #[inline(always)]
    fn bits(self, a: [f32; 4]) -> [i32; 4] {
        map(a, |x| One.bits(x))
    }
    #[inline(always)]
    fn max_f(self, a: [f32; 4], b: [f32; 4]) -> [f32; 4] {
        zip(a, b, |x, y| One.max_f(x, y))
    }
    #[inline(always)]
    fn min_f(self, a: [f32; 4], b: [f32; 4]) -> [f32; 4] {
        zip(a, b, |x, y| One.min_f(x, y))
    }
    #[inline(always)]
    fn frac(self, s: [f32; 4]) -> [f32; 4] {
        map(s, |s| One.frac(s))
    }
    #[inline(always)]
    fn round_i(self, x: [f32; 4]) -> [i32; 4] {
        map(x, |x| One.round_i(x))
    }
    #[inline(always)]
    fn trunc_i(self, x: [f32; 4]) -> [i32; 4] {
        map(x, |x| One.trunc_i(x))
    }
    #[inline(always)]
    fn add_i(self, a: [i32; 4], b: [i32; 4]) -> [i32; 4] {
        zip(a, b, |x, y| One.add_i(x, y))
    }
    #[inline(always)]
    fn sub_i(self, a: [i32; 4], b: [i32; 4]) -> [i32; 4] {
        zip(a, b, |x, y| One.sub_i(x, y))
    }
    #[inline(always)]
    fn mul_i(self, a: [i32; 4], b: [i32; 4]) -> [i32; 4] {
        zip(a, b, |x, y| One.mul_i(x, y))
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
        zip(a, b, |x, y| One.gt_i(x, y))
    }
    #[inline(always)]
    fn select_i(self, m: [bool; 4], a: [i32; 4], b: [i32; 4]) -> [i32; 4] {
        [One.select_i(m[0], a[0], b[0]), One.select_i(m[1], a[1], b[1]), One.select_i(m[2], a[2], b[2]), One.select_i(m[3], a[3], b[3])]
    }
    #[inline(always)]
    fn cmp_u<const F: u8>(self, a: [i32; 4], b: [i32; 4]) -> [bool; 4] {
        zip(a, b, |x, y| One.cmp_u::<F>(x, y))
    }
    #[inline(always)]
    fn sra8(self, a: [i32; 4]) -> [i32; 4] {
        map(a, |x| One.sra8(x))
    }
    #[inline(always)]
    fn srl8(self, a: [i32; 4]) -> [i32; 4] {
        map(a, |x| One.srl8(x))
    }
    #[inline(always)]
    fn sll8(self, a: [i32; 4]) -> [i32; 4] {
        map(a, |x| One.sll8(x))
    }
    #[inline(always)]
    fn lerp16(self, a: [i32; 4], b: [i32; 4], w: [i32; 4]) -> [i32; 4] {
        zip3(a, b, w, |a, b, w| One.lerp16(a, b, w))
    }
    #[inline(always)]
    fn gather(self, tex: &[u32], idx: [i32; 4]) -> [i32; 4] {
        map(idx, |i| One.gather(tex, i))
    }
}
