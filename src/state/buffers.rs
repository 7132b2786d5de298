//! Buffer objects (GL 2.1 §2.9): the named data stores and their state (Table 6.9).
//!
//! The bindings themselves are client state and live where glPushClientAttrib saves them
//! (Tables 6.8 and 6.17): ARRAY_BUFFER, ELEMENT_ARRAY_BUFFER and the per-array bindings in
//! `vertex::arrays::ArrayState` (vertex-array group), PIXEL_PACK/UNPACK_BUFFER in
//! `state::fragment::PixelStoreState` (pixel-store group). This table only owns the objects.
//!
//! A mapped store is never reallocated: glMapBuffer hands the application the address of
//! `data`, which only glBufferData (after unmapping, §2.9.2 as GL 3.0 states it), glUnmapBuffer
//! and glDeleteBuffers end. While a buffer is mapped, the core neither reads nor writes its
//! data (every such use is INVALID_OPERATION, `api::buffers`), so the application's writes
//! through the pointer never race a Rust borrow.

use crate::gl_enums as gl;
use std::collections::{BTreeSet, HashMap};

/// The four binding points of GL 2.1 (§2.9, §4.3.5).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BufferTarget {
    Array,
    ElementArray,
    PixelPack,
    PixelUnpack,
}

impl BufferTarget {
    pub fn from_gl(t: u32) -> Option<BufferTarget> {
        Some(match t {
            gl::ARRAY_BUFFER => BufferTarget::Array,
            gl::ELEMENT_ARRAY_BUFFER => BufferTarget::ElementArray,
            gl::PIXEL_PACK_BUFFER => BufferTarget::PixelPack,
            gl::PIXEL_UNPACK_BUFFER => BufferTarget::PixelUnpack,
            _ => return None,
        })
    }
}

/// The usage hint of glBufferData (Table 2.7's BUFFER_USAGE). Only reported back.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Usage(u32);

impl Usage {
    pub const STATIC_DRAW: Usage = Usage(gl::STATIC_DRAW);
    pub fn from_gl(u: u32) -> Option<Usage> {
        matches!(
            u,
            gl::STREAM_DRAW
                | gl::STREAM_READ
                | gl::STREAM_COPY
                | gl::STATIC_DRAW
                | gl::STATIC_READ
                | gl::STATIC_COPY
                | gl::DYNAMIC_DRAW
                | gl::DYNAMIC_READ
                | gl::DYNAMIC_COPY
        )
        .then_some(Usage(u))
    }
    pub fn to_gl(self) -> u32 {
        self.0
    }
}

/// The access policy of glMapBuffer (BUFFER_ACCESS).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Access {
    ReadOnly,
    WriteOnly,
    ReadWrite,
}

impl Access {
    pub fn from_gl(a: u32) -> Option<Access> {
        Some(match a {
            gl::READ_ONLY => Access::ReadOnly,
            gl::WRITE_ONLY => Access::WriteOnly,
            gl::READ_WRITE => Access::ReadWrite,
            _ => return None,
        })
    }
    pub fn to_gl(self) -> u32 {
        match self {
            Access::ReadOnly => gl::READ_ONLY,
            Access::WriteOnly => gl::WRITE_ONLY,
            Access::ReadWrite => gl::READ_WRITE,
        }
    }
}

/// One buffer object: its data store and Table 2.7's state.
#[derive(Debug)]
pub struct Buffer {
    pub data: Vec<u8>,
    pub usage: Usage,
    pub access: Access,
    pub mapped: bool,
}

impl Default for Buffer {
    /// The state of a newly bound name (Table 2.7): empty, STATIC_DRAW, READ_WRITE, unmapped.
    fn default() -> Self {
        Buffer { data: Vec::new(), usage: Usage::STATIC_DRAW, access: Access::ReadWrite, mapped: false }
    }
}

/// Buffer object names and objects. A name from glGenBuffers is reserved but becomes a
/// buffer object only when first bound (§2.9: glIsBuffer is false until then).
#[derive(Debug)]
pub struct BufferTable {
    objects: HashMap<u32, Buffer>,
    /// Names handed out by glGenBuffers and not yet bound or deleted.
    reserved: BTreeSet<u32>,
    /// One past the highest name handed out or bound (0: u32::MAX was reached).
    next: u32,
}

impl Default for BufferTable {
    fn default() -> Self {
        BufferTable { objects: HashMap::new(), reserved: BTreeSet::new(), next: 1 }
    }
}

impl BufferTable {
    pub fn get(&self, name: u32) -> Option<&Buffer> {
        self.objects.get(&name)
    }
    pub fn get_mut(&mut self, name: u32) -> Option<&mut Buffer> {
        self.objects.get_mut(&name)
    }
    pub fn exists(&self, name: u32) -> bool {
        self.objects.contains_key(&name)
    }
    fn in_use(&self, name: u32) -> bool {
        name == 0 || self.objects.contains_key(&name) || self.reserved.contains(&name)
    }

    /// `out.len()` unused names, reserved (glGenBuffers): the names after the highest one in
    /// use, as Mesa gives them (constant time per name); only once u32::MAX has been reached
    /// are the gaps searched from 1.
    pub fn gen(&mut self, out: &mut [u32]) {
        for o in out.iter_mut() {
            let mut name = self.next;
            if name == 0 || self.in_use(name) {
                name = 1;
                while self.in_use(name) {
                    name = name.wrapping_add(1);
                }
            }
            self.reserved.insert(name);
            self.next = self.next.max(name.wrapping_add(1));
            *o = name;
        }
    }

    /// Make `name` a buffer object if it is not one yet (glBindBuffer).
    pub fn create(&mut self, name: u32) {
        if name != 0 && !self.objects.contains_key(&name) {
            self.reserved.remove(&name);
            self.objects.insert(name, Buffer::default());
            if self.next != 0 && name >= self.next {
                self.next = name.wrapping_add(1);
            }
        }
    }

    /// Delete `name` (object or reserved name); whether it was a buffer object.
    pub fn delete(&mut self, name: u32) -> bool {
        self.reserved.remove(&name);
        self.objects.remove(&name).is_some()
    }

    /// The bytes of `name` from `offset` on (empty when out of range or unbound), for
    /// readers that tolerate short data (vertex arrays, indices).
    pub fn tail(&self, name: u32, offset: usize) -> &[u8] {
        self.get(name).and_then(|b| b.data.get(offset..)).unwrap_or(&[])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_are_reserved_until_bound() {
        let mut t = BufferTable::default();
        let mut n = [0; 3];
        t.gen(&mut n);
        assert_eq!(n, [1, 2, 3]);
        assert!(!t.exists(2));
        t.create(2);
        assert!(t.exists(2));
        let mut m = [0; 1];
        t.gen(&mut m);
        assert_eq!(m, [4]);
        assert!(t.delete(2));
        assert!(!t.delete(1));
        t.gen(&mut m);
        assert_eq!(m, [5], "after the highest name used, not in the gaps");
        t.create(u32::MAX);
        t.gen(&mut m);
        assert_eq!(m, [1], "past u32::MAX the gaps are searched");
        t.gen(&mut m);
        assert_eq!(m, [2]);
    }
}
