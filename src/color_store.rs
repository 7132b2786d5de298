//! The colour buffer's storage: a vector of glemu's own, or the application's memory.
//!
//! OSMesa renders into the buffer the application passes to OSMesaMakeCurrent. When that
//! buffer holds exactly the framebuffer's layout (RGBA bytes, rows of `width` pixels,
//! bottom row first, 4-byte aligned: `u32::from_le_bytes([r, g, b, a])` per pixel on a
//! little-endian machine), the C layer hands it to the framebuffer as a [`ClientColor`] and
//! glemu renders into it directly, as Mesa does: no copy at glFinish, and the buffer's
//! pixels are the colour buffer's (what the application left there is what blending and
//! glReadPixels see). Other layouts keep glemu's own storage and are copied in and out
//! (`Framebuffer::import` / `export`).
//!
//! The application's memory is only ever reached through [`ColorStore`]'s slices, which
//! borrow the store, during GL calls and while a background batch renders between them
//! (`fragment::deferred::overlap`, which takes the storage out of the framebuffer and gives
//! it back at the next flush). So the application may read and write its buffer after
//! glFinish / glFlush (which finish every batch) until its next drawing call — the
//! contract OSMesaMakeCurrent states in `include/GL/osmesa.h`.

use std::ops::{Deref, DerefMut};
use std::ptr::NonNull;

/// Memory of the application's that holds the colour buffer (see the module note).
#[derive(Debug)]
pub struct ClientColor {
    ptr: NonNull<u32>,
    len: usize,
}

// SAFETY: the memory is used only through `&`/`&mut` borrows of the store (module note),
// which the borrow rules keep exclusive, from whichever thread holds the context.
unsafe impl Send for ClientColor {}

impl ClientColor {
    /// The `len` pixels at `ptr`; None when `ptr` is NULL or not aligned for `u32`.
    ///
    /// # Safety
    /// `ptr` is valid for reads and writes of `len` `u32` values for as long as the value
    /// (or the framebuffer holding it) exists, and nothing else accesses that memory while
    /// glemu holds a borrow of it (during GL calls and background rendering, which
    /// finishes before any call that ends the binding returns).
    pub unsafe fn new(ptr: *mut u32, len: usize) -> Option<ClientColor> {
        let ptr = NonNull::new(ptr)?;
        (ptr.as_ptr().align_offset(std::mem::align_of::<u32>()) == 0 && len <= isize::MAX as usize / 4).then_some(ClientColor { ptr, len })
    }

    /// Pixels held.
    pub fn len(&self) -> usize {
        self.len
    }

    /// Whether it holds no pixels.
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }
}

/// The colour buffer's storage (see the module note); derefs to its pixels.
#[derive(Debug)]
pub enum ColorStore {
    Own(Vec<u32>),
    Client(ClientColor),
}

/// A copy is glemu's own (the application's memory is not shared).
impl Clone for ColorStore {
    fn clone(&self) -> Self {
        ColorStore::Own(self.to_vec())
    }
}

/// Equal when the pixels are (wherever they are stored).
impl PartialEq for ColorStore {
    fn eq(&self, o: &ColorStore) -> bool {
        **self == **o
    }
}

impl Default for ColorStore {
    fn default() -> Self {
        ColorStore::Own(Vec::new())
    }
}

impl From<Vec<u32>> for ColorStore {
    fn from(v: Vec<u32>) -> Self {
        ColorStore::Own(v)
    }
}

impl ColorStore {
    /// Whether this is the application's memory.
    pub fn is_client(&self) -> bool {
        matches!(self, ColorStore::Client(_))
    }
}

impl Deref for ColorStore {
    type Target = [u32];
    fn deref(&self) -> &[u32] {
        match self {
            ColorStore::Own(v) => v,
            // SAFETY: `ClientColor::new`'s contract; the borrow is tied to `self`.
            ColorStore::Client(c) => unsafe { std::slice::from_raw_parts(c.ptr.as_ptr(), c.len) },
        }
    }
}

impl DerefMut for ColorStore {
    fn deref_mut(&mut self) -> &mut [u32] {
        match self {
            ColorStore::Own(v) => v,
            // SAFETY: as in `deref`; `&mut self` makes the borrow exclusive.
            ColorStore::Client(c) => unsafe { std::slice::from_raw_parts_mut(c.ptr.as_ptr(), c.len) },
        }
    }
}
