//! Client vertex arrays (§2.8): the pointer commands, client state, and the drawing
//! commands, which turn the application's arrays into byte slices for the core.
//!
//! The core keeps array pointers as addresses and never dereferences them. Before a draw
//! it says which bytes each enabled array needs for the largest index drawn
//! (`ArrayState::extents`); those become slices here. Index data is `count` × the index
//! size bytes. A NULL index pointer, or `count` 0, draws nothing (errors still checked).
//!
//! With a buffer object bound (§2.9.1–2.9.2) pointers are offsets and are never read here:
//! arrays given while ARRAY_BUFFER was bound are not among the extents, and with
//! ELEMENT_ARRAY_BUFFER bound the index pointer goes to the core as `Indices::Buffer`.

use crate::boundary::with_gl;
use crate::ptr;
use crate::types::*;
use glemu::raw::{IndexType, Indices};
use glemu::gl_enums as gl;
use glemu::raw::{ArrayKind, ArraySlices};
use glemu::Context;

/// Slices over every enabled array for indices `0 ..= max_index` (none for `None`).
///
/// # Safety
/// GL's contract for drawing from client arrays: each enabled array's pointer addresses
/// elements `0 ..= max_index` with its size, type and stride (§2.8), readable and
/// unchanged during the draw. Indices the application draws are what it promised.
unsafe fn slices<'a>(c: &Context, max_index: Option<usize>) -> ArraySlices<'a> {
    let mut s = ArraySlices::default();
    let Some(max) = max_index else { return s };
    for (kind, addr, len) in c.arrays().extents(max) {
        // SAFETY: the function's contract; `ptr::bytes` refuses spans that wrap around.
        let data: &'a [u8] = unsafe { ptr::bytes(addr as *const u8, len) };
        s = s.set(kind, data);
    }
    s
}

/// The largest index glDrawArrays(first, count) reads, if it reads any.
fn last_index(first: GLint, count: GLsizei) -> Option<usize> {
    (first >= 0 && count > 0).then(|| (first as usize).checked_add(count as usize - 1)).flatten()
}

/// The index bytes of glDrawElements: `count` indices of `ty` (none for a bad type,
/// which the core rejects).
///
/// # Safety
/// `indices` is NULL or holds `count` indices of `ty`.
unsafe fn index_bytes<'a>(count: GLsizei, ty: GLenum, indices: *const c_void) -> &'a [u8] {
    let size = IndexType::from_gl(ty).map_or(0, IndexType::bytes);
    // SAFETY: the caller's contract.
    unsafe { ptr::bytes(indices as *const u8, size.saturating_mul(count.max(0) as usize)) }
}

fn draw_arrays(c: &mut Context, mode: GLenum, first: GLint, count: GLsizei) {
    // SAFETY: GL's contract for the enabled arrays and the range drawn.
    let s = unsafe { slices(c, last_index(first, count)) };
    c.draw_arrays(mode, first, count, &s);
}

/// # Safety
/// `indices` is NULL or holds `count` indices of `ty`; the arrays as for glDrawArrays.
unsafe fn draw_elements(c: &mut Context, mode: GLenum, count: GLsizei, ty: GLenum, indices: *const c_void, range: Option<(GLuint, GLuint)>) {
    let idx = if c.element_buffer_bound() {
        Indices::Buffer(indices as usize)
    } else {
        // SAFETY: the caller's contract.
        Indices::Client(unsafe { index_bytes(count, ty, indices) })
    };
    let max = c.max_index(ty, idx, count.max(0) as usize).map(|m| m as usize);
    // SAFETY: GL's contract: the arrays hold every index drawn (the actual largest index
    // is used, not the range the application claims).
    let s = unsafe { slices(c, max) };
    match range {
        Some((start, end)) => c.draw_range_elements(mode, start, end, count, ty, idx, &s),
        None => c.draw_elements(mode, count, ty, idx, &s),
    }
}

#[no_mangle]
pub extern "C" fn glDrawArrays(mode: GLenum, first: GLint, count: GLsizei) {
    with_gl(|c| draw_arrays(c, mode, first, count));
}

/// # Safety
/// `indices` is NULL (nothing is drawn) or holds `count` indices of `type`; every enabled
/// array holds the elements those indices name.
#[no_mangle]
pub unsafe extern "C" fn glDrawElements(mode: GLenum, count: GLsizei, ty: GLenum, indices: *const c_void) {
    // SAFETY: the function's contract.
    with_gl(|c| unsafe { draw_elements(c, mode, count, ty, indices, None) });
}

/// # Safety
/// As glDrawElements.
#[no_mangle]
pub unsafe extern "C" fn glDrawRangeElements(mode: GLenum, start: GLuint, end: GLuint, count: GLsizei, ty: GLenum, indices: *const c_void) {
    // SAFETY: the function's contract.
    with_gl(|c| unsafe { draw_elements(c, mode, count, ty, indices, Some((start, end))) });
}

#[no_mangle]
pub extern "C" fn glArrayElement(i: GLint) {
    with_gl(|c| {
        // SAFETY: GL's contract: the enabled arrays hold element i.
        let s = unsafe { slices(c, (i >= 0).then_some(i as usize)) };
        c.array_element(i, &s);
    });
}

/// glMultiDrawArrays: glDrawArrays for each (`first[i]`, `count[i]`) (GL 1.4).
///
/// # Safety
/// `first` and `count` are NULL (nothing is drawn) or hold `drawcount` values each.
#[no_mangle]
pub unsafe extern "C" fn glMultiDrawArrays(mode: GLenum, first: *const GLint, count: *const GLsizei, drawcount: GLsizei) {
    with_gl(|c| {
        if drawcount < 0 {
            // The error of a negative count (INVALID_VALUE, after the mode check).
            return c.draw_arrays(mode, 0, drawcount, &ArraySlices::default());
        }
        for i in 0..drawcount as usize {
            // SAFETY: the function's contract; i < drawcount.
            let (Some(f), Some(n)) = (unsafe { (ptr::read_at(first, i), ptr::read_at(count, i)) }) else { return };
            draw_arrays(c, mode, f, n);
        }
    });
}

/// glMultiDrawElements: glDrawElements for each (`count[i]`, `indices[i]`) (GL 1.4).
///
/// # Safety
/// `count` and `indices` are NULL (nothing is drawn) or hold `drawcount` entries, each
/// index pointer as for glDrawElements.
#[no_mangle]
pub unsafe extern "C" fn glMultiDrawElements(mode: GLenum, count: *const GLsizei, ty: GLenum, indices: *const *const c_void, drawcount: GLsizei) {
    with_gl(|c| {
        if drawcount < 0 {
            return c.draw_arrays(mode, 0, drawcount, &ArraySlices::default());
        }
        // `indices` is an array of pointers (offsets with an element buffer) in client
        // memory either way (GL 1.5 §2.9.2).
        for i in 0..drawcount as usize {
            // SAFETY: the function's contract; i < drawcount.
            let (Some(n), Some(idx)) = (unsafe { (ptr::read_at(count, i), ptr::read_at(indices, i)) }) else { return };
            // SAFETY: each index pointer as for glDrawElements (the function's contract).
            unsafe { draw_elements(c, mode, n, ty, idx, None) };
        }
    });
}

#[no_mangle]
pub extern "C" fn glVertexPointer(size: GLint, ty: GLenum, stride: GLsizei, pointer: *const c_void) {
    with_gl(|c| c.array_pointer(ArrayKind::Vertex, size, ty, stride, pointer as usize));
}
#[no_mangle]
pub extern "C" fn glNormalPointer(ty: GLenum, stride: GLsizei, pointer: *const c_void) {
    with_gl(|c| c.array_pointer(ArrayKind::Normal, 3, ty, stride, pointer as usize));
}
#[no_mangle]
pub extern "C" fn glColorPointer(size: GLint, ty: GLenum, stride: GLsizei, pointer: *const c_void) {
    with_gl(|c| c.array_pointer(ArrayKind::Color, size, ty, stride, pointer as usize));
}
/// The client-active texture unit's array.
#[no_mangle]
pub extern "C" fn glTexCoordPointer(size: GLint, ty: GLenum, stride: GLsizei, pointer: *const c_void) {
    with_gl(|c| c.array_pointer(ArrayKind::Tex(usize::MAX), size, ty, stride, pointer as usize));
}
#[no_mangle]
pub extern "C" fn glEdgeFlagPointer(stride: GLsizei, pointer: *const c_void) {
    with_gl(|c| c.array_pointer(ArrayKind::Edge, 1, gl::UNSIGNED_BYTE, stride, pointer as usize));
}
#[no_mangle]
pub extern "C" fn glSecondaryColorPointer(size: GLint, ty: GLenum, stride: GLsizei, pointer: *const c_void) {
    with_gl(|c| c.array_pointer(ArrayKind::SecondaryColor, size, ty, stride, pointer as usize));
}
#[no_mangle]
pub extern "C" fn glFogCoordPointer(ty: GLenum, stride: GLsizei, pointer: *const c_void) {
    with_gl(|c| c.array_pointer(ArrayKind::FogCoord, 1, ty, stride, pointer as usize));
}
#[no_mangle]
pub extern "C" fn glIndexPointer(ty: GLenum, stride: GLsizei, pointer: *const c_void) {
    with_gl(|c| c.array_pointer(ArrayKind::Index, 1, ty, stride, pointer as usize));
}
#[no_mangle]
pub extern "C" fn glInterleavedArrays(format: GLenum, stride: GLsizei, pointer: *const c_void) {
    with_gl(|c| c.interleaved_arrays(format, stride, pointer as usize));
}
#[no_mangle]
pub extern "C" fn glEnableClientState(array: GLenum) {
    with_gl(|c| c.set_client_state(array, true));
}
#[no_mangle]
pub extern "C" fn glDisableClientState(array: GLenum) {
    with_gl(|c| c.set_client_state(array, false));
}
#[no_mangle]
pub extern "C" fn glClientActiveTexture(texture: GLenum) {
    with_gl(|c| c.client_active_texture(texture));
}
#[no_mangle]
pub extern "C" fn glClientActiveTextureARB(texture: GLenum) {
    glClientActiveTexture(texture)
}
