//! Client pointers → values and slices. Every read and write of application memory in the
//! C exports (libOSMesa's and libglut's) goes through these, so the NULL checks, the length
//! limits and the unaligned access live in one place. (C programs do pass pointers into
//! packed structs; reads and writes are unaligned-safe.)

use std::borrow::Cow;
use std::ffi::{c_char, CStr};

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

/// Value `i` of the array at `p` (unaligned-safe), or None for NULL.
///
/// # Safety
/// `p` is NULL or points to at least `i + 1` readable values of `T`.
pub unsafe fn read_at<T: Copy>(p: *const T, i: usize) -> Option<T> {
    if p.is_null() {
        return None;
    }
    // SAFETY: non-NULL, and the caller promises value i.
    Some(unsafe { std::ptr::read_unaligned(p.add(i)) })
}

/// Write one value at `p` (nothing for NULL).
///
/// # Safety
/// `p` is NULL or has room for one `T`.
pub unsafe fn write_one<T>(p: *mut T, v: T) {
    if !p.is_null() {
        // SAFETY: non-NULL, room for one value by contract.
        unsafe { std::ptr::write_unaligned(p, v) };
    }
}

/// Copy `src` to the `src.len()` consecutive `T`s at `p` (nothing for NULL), bytewise, so
/// any alignment of `p` is fine.
///
/// # Safety
/// `p` is NULL or has room for `src.len()` values of `T`, not overlapping `src`.
pub unsafe fn copy_out<T: Copy>(src: &[T], p: *mut T) {
    if p.is_null() || src.is_empty() {
        return;
    }
    // SAFETY: the caller promises the room; bytes have no alignment.
    unsafe { std::ptr::copy_nonoverlapping(src.as_ptr() as *const u8, p as *mut u8, std::mem::size_of_val(src)) };
}

/// `n` values at `p`: borrowed when `p` is aligned for `T`, else copied (empty for NULL or
/// n = 0).
///
/// # Safety
/// `p` is NULL or `n` values of `T` at `p` are readable and not written during `'a`.
pub unsafe fn values<'a, T: Copy>(p: *const T, n: usize) -> Cow<'a, [T]> {
    if p.is_null() || n == 0 || n.checked_mul(std::mem::size_of::<T>()).is_none_or(|b| b > isize::MAX as usize) {
        return Cow::Borrowed(&[]);
    }
    if (p as usize).is_multiple_of(std::mem::align_of::<T>()) {
        // SAFETY: non-NULL, aligned, and the caller promises n readable values for 'a.
        Cow::Borrowed(unsafe { std::slice::from_raw_parts(p, n) })
    } else {
        // SAFETY: as above; each read is unaligned-safe.
        Cow::Owned((0..n).map(|i| unsafe { std::ptr::read_unaligned(p.add(i)) }).collect())
    }
}

/// The NUL-terminated string at `p`, or None for NULL.
///
/// # Safety
/// `p` is NULL or points to a NUL-terminated string not written during `'a`.
pub unsafe fn cstr<'a>(p: *const c_char) -> Option<&'a CStr> {
    if p.is_null() {
        return None;
    }
    // SAFETY: the caller promises a NUL-terminated string.
    Some(unsafe { CStr::from_ptr(p) })
}

/// The NUL-terminated string at `p` as text (invalid UTF-8 replaced; "" for NULL).
///
/// # Safety
/// As [`cstr`].
pub unsafe fn text(p: *const c_char) -> String {
    // SAFETY: the caller's promise.
    unsafe { cstr(p) }.map_or_else(String::new, |s| s.to_string_lossy().into_owned())
}

/// Write `v` as value `i` of the array at `p` (nothing for NULL).
///
/// # Safety
/// `p` is NULL or has room for at least `i + 1` values of `T`.
pub unsafe fn write_at<T>(p: *mut T, i: usize, v: T) {
    if !p.is_null() {
        // SAFETY: non-NULL, room for value i by contract.
        unsafe { std::ptr::write_unaligned(p.add(i), v) };
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn null_pointers_give_nothing() {
        // SAFETY: NULL is allowed everywhere.
        unsafe {
            assert_eq!(read::<u8, 4>(std::ptr::null()), None);
            assert_eq!(read_at::<i32>(std::ptr::null(), 3), None);
            assert!(values::<f32>(std::ptr::null(), 10).is_empty());
            assert!(cstr(std::ptr::null()).is_none());
            assert!(bytes(std::ptr::null(), 5).is_empty());
            write_one::<i32>(std::ptr::null_mut(), 1);
            copy_out(&[1.0f32], std::ptr::null_mut());
        }
    }

    #[test]
    fn unaligned_values_are_read_and_written() {
        let mut buf = [0u8; 17];
        let p = buf[1..].as_mut_ptr() as *mut f32;
        // SAFETY: 16 bytes from buf[1]: room for four f32 at any alignment.
        unsafe {
            copy_out(&[1.0f32, 2.0, 3.0, 4.0], p);
            assert_eq!(read_at(p as *const f32, 2), Some(3.0));
            assert_eq!(&*values(p as *const f32, 4), &[1.0, 2.0, 3.0, 4.0]);
            write_one(p.add(3), 9.0f32);
            assert_eq!(read::<f32, 4>(p), Some([1.0, 2.0, 3.0, 9.0]));
        }
    }
}
