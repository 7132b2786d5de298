//! The per-row kernels of the accumulation ops for 8-bit colour formats (RGBA8, RGB8), and
//! the conversions every path shares.
//!
//! A colour row is seen as its bytes, R G B A per pixel — the same order as the
//! accumulation channels — so every kernel is one elementwise loop over `4 · width`
//! channels, which LLVM vectorises (u8 → f32 widening, f32 → u8 narrowing) with no branch.
//! The f32 operations are exactly those the module documentation gives, in that order (Rust
//! never fuses a multiply-add), so vectorised and scalar evaluation cannot differ.

/// 1.5·2²³: adding it to a value in [−2²², 2²²] rounds to an integer (half to even, the
/// default rounding mode) that lands in the low mantissa bits.
pub const ROUND_MAGIC: f32 = 12_582_912.0;

/// `k / 255` as Mesa computes it: `k · (1.0f / 255.0f)`.
pub const INV255: f32 = 1.0 / 255.0;

// The byte view of a colour row relies on `pack_rgba` = `u32::from_le_bytes`.
const _: () = assert!(cfg!(target_endian = "little"), "the accumulation kernels assume a little-endian target");

/// The bytes of a colour row (R, G, B, A per pixel).
#[inline(always)]
pub fn bytes(color: &[u32]) -> &[u8] {
    // SAFETY: u8 has alignment 1 and every bit pattern is valid; same memory, same lifetime.
    unsafe { std::slice::from_raw_parts(color.as_ptr().cast::<u8>(), color.len() * 4) }
}

/// The bytes of a colour row, mutably.
#[inline(always)]
pub fn bytes_mut(color: &mut [u32]) -> &mut [u8] {
    // SAFETY: as `bytes`; the exclusive borrow of `color` is held for the result's lifetime.
    unsafe { std::slice::from_raw_parts_mut(color.as_mut_ptr().cast::<u8>(), color.len() * 4) }
}

/// Clamp to [0, 1]; NaN → 0 (as Mesa's float → unorm packing: `x < 0 → 0`, `x > 1 → max`,
/// and its NaN comes out 0).
#[inline(always)]
pub fn sat(x: f32) -> f32 {
    let x = if x > 0.0 { x } else { 0.0 };
    if x < 1.0 {
        x
    } else {
        1.0
    }
}

/// round(sat(x) · 255), half to even, as a byte.
#[inline(always)]
pub fn unorm8(x: f32) -> u8 {
    (sat(x) * 255.0 + ROUND_MAGIC).to_bits() as u8
}

/// C's `(GLshort)` of a float as x86-64 evaluates it (cvttss2si, then the low 16 bits):
/// truncation toward zero; values outside the i32 range and NaN become INT_MIN, i.e. 0.
#[inline(always)]
pub fn s16(x: f32) -> i16 {
    let i = x as i32;
    if x.abs() < 2_147_483_648.0 {
        i as i16
    } else {
        0
    }
}

/// [`s16`] for a value the caller has proven finite with |x| ≤ 2³⁰ (no range check).
///
/// # Safety
/// `x` is finite and |x| < 2³¹.
#[inline(always)]
unsafe fn s16_in_range(x: f32) -> i16 {
    // SAFETY: the caller's contract.
    unsafe { x.to_int_unchecked::<i32>() as i16 }
}

/// Largest |scale| for which `c · scale` (c ∈ [0, 1]) or `acc · value` (|acc| ≤ 2¹⁵, value
/// ≤ 2¹⁵) stays inside [−2³⁰, 2³⁰].
const FAST_LIMIT: f32 = 1_073_741_824.0;

/// The integer an f32 lane of a Mesa-mode buffer holds, as an i16 (wrapping); no conversion
/// instruction: `a + 1.5·2²³` has `a` in its low mantissa bits. Values that are not such
/// integers give some i16 (never undefined behaviour).
#[inline(always)]
pub fn stored16(a: f32) -> i16 {
    (a + ROUND_MAGIC).to_bits() as i16
}


/// The level the kernels run at: the run-time one (`crate::simd::isa`), or SSE2 at most
/// while a test asks for the baseline build.
pub fn isa() -> crate::simd::Isa {
    let isa = crate::simd::isa();
    if BASELINE_ONLY.load(std::sync::atomic::Ordering::Relaxed) {
        isa.cap(crate::simd::Level::Sse2)
    } else {
        isa
    }
}

/// Set by tests to run the baseline (SSE2) build of every kernel.
pub static BASELINE_ONLY: std::sync::atomic::AtomicBool = std::sync::atomic::AtomicBool::new(false);

/// A kernel compiled for every level by `simd::multiversion!` (chosen per call by [`isa`]).
/// The instances run the same IEEE f32 operations (FMA is not enabled, and Rust never
/// contracts), so their results are identical; wider levels only add lanes. A test runs the
/// baseline and the CPU's level and compares.
macro_rules! kernel {
    ($(#[$m:meta])* pub fn $name:ident($($a:ident: $t:ty),*) $body:block) => {
        $(#[$m])*
        pub fn $name($($a: $t),*) {
            #[inline(always)]
            fn imp($($a: $t),*) $body
            crate::simd::multiversion! {
                fn at($($a: $t),*) = imp;
            }
            at(isa(), $($a),*)
        }
    };
}

kernel! {
/// Float LOAD: `acc = c · value`.
pub fn float_load(acc: &mut [f32], color: &[u32], value: f32) {
    for (a, &b) in acc.iter_mut().zip(bytes(color)) {
        *a = (b as f32 * INV255) * value;
    }
}
}

kernel! {
/// Float ACCUM: `acc += c · value`.
pub fn float_accum(acc: &mut [f32], color: &[u32], value: f32) {
    for (a, &b) in acc.iter_mut().zip(bytes(color)) {
        *a += (b as f32 * INV255) * value;
    }
}
}

kernel! {
/// Float MULT: `acc ·= value`.
pub fn float_mult(acc: &mut [f32], value: f32) {
    for a in acc {
        *a *= value;
    }
}
}

kernel! {
/// Float ADD: `acc += value`.
pub fn float_add(acc: &mut [f32], value: f32) {
    for a in acc {
        *a += value;
    }
}
}

kernel! {
/// RETURN (both modes) into every channel: colour = round(clamp(acc · scale)).
pub fn ret_all(acc: &[f32], color: &mut [u32], scale: f32) {
    for (b, &a) in bytes_mut(color).iter_mut().zip(acc) {
        *b = unorm8(a * scale);
    }
}
}

kernel! {
/// RETURN through a colour mask: `keep[k]` is 0xFF for channels the mask protects.
pub fn ret_masked(acc: &[f32], color: &mut [u32], scale: f32, keep: [u8; 4]) {
    let mut keep16 = [0u8; 16];
    for (j, k) in keep16.iter_mut().enumerate() {
        *k = keep[j % 4];
    }
    let out = bytes_mut(color);
    let mut oc = out.chunks_exact_mut(16);
    let mut ac = acc.chunks_exact(16);
    for (o, a) in (&mut oc).zip(&mut ac) {
        for j in 0..16 {
            o[j] = (unorm8(a[j] * scale) & !keep16[j]) | (o[j] & keep16[j]);
        }
    }
    for (j, (o, &a)) in oc.into_remainder().iter_mut().zip(ac.remainder()).enumerate() {
        *o = (unorm8(a * scale) & !keep16[j]) | (*o & keep16[j]);
    }
}
}

kernel! {
/// Mesa LOAD: `acc = s16(c · scale)`, `scale = value · 32767`.
pub fn mesa_load(acc: &mut [f32], color: &[u32], scale: f32) {
    let c = bytes(color);
    if scale.abs() <= FAST_LIMIT {
        for (a, &b) in acc.iter_mut().zip(c) {
            // SAFETY: c ≤ 1 and |scale| ≤ 2³⁰ (NaN fails the test above).
            *a = unsafe { s16_in_range((b as f32 * INV255) * scale) } as f32;
        }
    } else {
        for (a, &b) in acc.iter_mut().zip(c) {
            *a = s16((b as f32 * INV255) * scale) as f32;
        }
    }
}
}

kernel! {
/// Mesa ACCUM: `acc = wrap16(acc + s16(c · scale))`.
pub fn mesa_accum(acc: &mut [f32], color: &[u32], scale: f32) {
    let c = bytes(color);
    if scale.abs() <= FAST_LIMIT {
        for (a, &b) in acc.iter_mut().zip(c) {
            // SAFETY: as in `mesa_load`.
            let d = unsafe { s16_in_range((b as f32 * INV255) * scale) };
            *a = stored16(*a).wrapping_add(d) as f32;
        }
    } else {
        for (a, &b) in acc.iter_mut().zip(c) {
            *a = stored16(*a).wrapping_add(s16((b as f32 * INV255) * scale)) as f32;
        }
    }
}
}

kernel! {
/// Mesa MULT: `acc = s16(acc · value)`.
pub fn mesa_mult(acc: &mut [f32], value: f32) {
    if value.abs() <= 32768.0 {
        for a in acc {
            // SAFETY: |stored16| ≤ 2¹⁵ and |value| ≤ 2¹⁵ (NaN fails the test above).
            *a = unsafe { s16_in_range(stored16(*a) as f32 * value) } as f32;
        }
    } else {
        for a in acc {
            *a = s16(stored16(*a) as f32 * value) as f32;
        }
    }
}
}

kernel! {
/// Mesa ADD: `acc = wrap16(acc + incr)`, `incr = s16(value · 32767)`.
pub fn mesa_add(acc: &mut [f32], incr: i16) {
    for a in acc {
        *a = stored16(*a).wrapping_add(incr) as f32;
    }
}
}
