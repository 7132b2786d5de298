//! Client pointers → values and slices. Every read and write of application memory in the
//! GL exports goes through these, so the NULL checks and the unaligned access live in one
//! place. (C programs do pass pointers into packed structs; reads are unaligned-safe.)

/// `N` values at `p`, or None for NULL.
///
/// # Safety
/// `p` is NULL or points to `N` readable values of `T` (any alignment).
pub unsafe fn read<T: Copy, const N: usize>(p: *const T) -> Option<[T; N]> {
    if p.is_null() {
        return None;
    }
    // SAFETY: non-NULL, and the caller promises N readable values.
    Some(unsafe { std::ptr::read_unaligned(p as *const [T; N]) })
}

/// `n` values at `p` padded to four with `pad` (at most four are read); None for NULL.
///
/// # Safety
/// `p` is NULL or points to `n` readable values of `T`.
pub unsafe fn read4<T: Copy>(p: *const T, n: usize, pad: T) -> Option<[T; 4]> {
    if p.is_null() {
        return None;
    }
    let mut out = [pad; 4];
    for (i, o) in out.iter_mut().enumerate().take(n.min(4)) {
        // SAFETY: i < n, within what the caller promised.
        *o = unsafe { std::ptr::read_unaligned(p.add(i)) };
    }
    Some(out)
}

/// `len` bytes at `p` as a slice; empty for NULL or a zero length.
///
/// # Safety
/// `p` is NULL or `len` bytes at `p` are readable and not written during `'a`.
pub unsafe fn bytes<'a>(p: *const u8, len: usize) -> &'a [u8] {
    if p.is_null() || len == 0 || len > isize::MAX as usize || (p as usize).checked_add(len).is_none() {
        return &[];
    }
    // SAFETY: the caller promises the bytes; bytes have no alignment.
    unsafe { std::slice::from_raw_parts(p, len) }
}

/// `len` writable bytes at `p`; empty for NULL or a zero length.
///
/// # Safety
/// `p` is NULL or `len` bytes at `p` are writable and not otherwise accessed during `'a`.
pub unsafe fn bytes_mut<'a>(p: *mut u8, len: usize) -> &'a mut [u8] {
    if p.is_null() || len == 0 || len > isize::MAX as usize || (p as usize).checked_add(len).is_none() {
        return &mut [];
    }
    // SAFETY: as above.
    unsafe { std::slice::from_raw_parts_mut(p, len) }
}

/// `n` values at `p` (empty for NULL or n ≤ 0).
///
/// # Safety
/// `p` is NULL or points to `n` readable values.
pub unsafe fn read_n<T: Copy>(p: *const T, n: i32) -> Vec<T> {
    if p.is_null() || n <= 0 {
        return Vec::new();
    }
    // SAFETY: the caller promises `n` values; each read is unaligned-safe.
    (0..n as usize).map(|i| unsafe { std::ptr::read_unaligned(p.add(i)) }).collect()
}

/// Write `vals` to consecutive `T`s at `p` (nothing for NULL).
///
/// # Safety
/// `p` is NULL or has room for as many `T`s as `vals` yields.
pub unsafe fn write<T>(p: *mut T, vals: impl IntoIterator<Item = T>) {
    if p.is_null() {
        return;
    }
    for (i, v) in vals.into_iter().enumerate() {
        // SAFETY: the caller promises room for every value yielded.
        unsafe { std::ptr::write_unaligned(p.add(i), v) };
    }
}

/// A vertex-attribute component type of the gl*{b,s,i,f,d,ub,us,ui} entry points and its
/// two conversions to float (Table 2.9): as is (positions, texture coordinates) and
/// normalised (colours and normals given as integers).
pub trait Comp: Copy {
    fn raw(self) -> f32;
    fn norm(self) -> f32;
}

macro_rules! comp {
    ($t:ty, $norm:expr) => {
        impl Comp for $t {
            fn raw(self) -> f32 {
                self as f32
            }
            fn norm(self) -> f32 {
                $norm(self)
            }
        }
    };
}
use glemu::convert as cv;
comp!(i8, cv::byte_to_float);
comp!(u8, cv::ubyte_to_float);
comp!(i16, cv::short_to_float);
comp!(u16, cv::ushort_to_float);
comp!(i32, cv::int_to_float);
comp!(u32, cv::uint_to_float);
comp!(f32, |x: f32| x);
comp!(f64, |x: f64| x as f32);

/// `v` in the first components of `init`, converted as-is.
pub fn raw<T: Comp, const N: usize>(v: &[T; N], mut init: [f32; 4]) -> [f32; 4] {
    for (o, x) in init.iter_mut().zip(v) {
        *o = x.raw();
    }
    init
}

/// `v` in the first components of `init`, normalised (floats as-is).
pub fn norm<T: Comp, const N: usize>(v: &[T; N], mut init: [f32; 4]) -> [f32; 4] {
    for (o, x) in init.iter_mut().zip(v) {
        *o = x.norm();
    }
    init
}
