//! Buffer objects (GL 2.1 §2.9, ARB_vertex_buffer_object, ARB_pixel_buffer_object): the
//! gl*Buffer* commands and their errors, and the helpers through which vertex arrays,
//! element indices (§2.9.1–2.9.2) and pixel transfers (§4.3.5) read or write a bound buffer.
//!
//! None of these commands is compiled into a display list (§5.4): they execute at once,
//! and inside glBegin/glEnd they are INVALID_OPERATION. Commands that read a buffer while
//! it is compiled (glTexImage, glBitmap, array draws) read it when they are compiled.
//!
//! A buffer's bytes are used by commands that also need the context mutably (drawing,
//! unpacking an image). `Context::lend_buffers` moves the table out for such a command
//! and back after it (also when it panics); those commands never touch buffer objects.

use crate::context::Context;
use crate::error::{ErrorCode, GlResult};
use crate::gl_enums as gl;
use crate::state::buffers::{Access, BufferTable, BufferTarget, Usage};
use crate::state::Got;
use std::panic::{catch_unwind, resume_unwind, AssertUnwindSafe};

impl Context {
    /// The binding of `t` (0: none).
    pub fn buffer_binding(&self, t: BufferTarget) -> u32 {
        match t {
            BufferTarget::Array => self.client.arrays.array_buffer,
            BufferTarget::ElementArray => self.client.arrays.element_buffer,
            BufferTarget::PixelPack => self.client.pixel.pack_buffer,
            BufferTarget::PixelUnpack => self.client.pixel.unpack_buffer,
        }
    }

    fn buffer_binding_mut(&mut self, t: BufferTarget) -> &mut u32 {
        match t {
            BufferTarget::Array => &mut self.client.arrays.array_buffer,
            BufferTarget::ElementArray => &mut self.client.arrays.element_buffer,
            BufferTarget::PixelPack => &mut self.client.pixel.pack_buffer,
            BufferTarget::PixelUnpack => &mut self.client.pixel.unpack_buffer,
        }
    }

    /// The buffer object bound to the GLenum `target`: INVALID_OPERATION inside
    /// glBegin/glEnd or with none bound, INVALID_ENUM for a target that is not one.
    fn bound_buffer(&self, target: u32) -> GlResult<u32> {
        if self.in_begin() {
            return Err(ErrorCode::InvalidOperation);
        }
        let t = BufferTarget::from_gl(target).ok_or(ErrorCode::InvalidEnum)?;
        match self.buffer_binding(t) {
            0 => Err(ErrorCode::InvalidOperation),
            name => Ok(name),
        }
    }

    /// glGenBuffers: `out.len()` names (n must equal it; negative is INVALID_VALUE).
    pub fn gen_buffers(&mut self, n: i32, out: &mut [u32]) {
        if self.in_begin() {
            return self.record(ErrorCode::InvalidOperation);
        }
        if n < 0 {
            return self.record(ErrorCode::InvalidValue);
        }
        self.buffers.gen(out);
    }

    /// glDeleteBuffers: a mapped buffer is unmapped first, and every binding to a deleted
    /// buffer in this context reverts to 0 (§2.9), the per-array bindings included. Such an
    /// array's pointer is reset to NULL as well: its offset is no client address, and an
    /// array whose buffer is gone reads nothing rather than arbitrary memory.
    pub fn delete_buffers(&mut self, n: i32, names: &[u32]) {
        if self.in_begin() {
            return self.record(ErrorCode::InvalidOperation);
        }
        if n < 0 {
            return self.record(ErrorCode::InvalidValue);
        }
        for &name in names {
            if name == 0 || !self.buffers.delete(name) {
                continue;
            }
            for t in [BufferTarget::Array, BufferTarget::ElementArray, BufferTarget::PixelPack, BufferTarget::PixelUnpack] {
                let b = self.buffer_binding_mut(t);
                if *b == name {
                    *b = 0;
                }
            }
            let kinds: Vec<_> = crate::vertex::arrays::ArrayState::kinds().collect();
            for k in kinds {
                let d = self.client.arrays.desc_mut(k);
                if d.buffer == name {
                    d.buffer = 0;
                    d.ptr = 0;
                }
            }
        }
    }

    /// Bindings restored by glPopClientAttrib to buffers deleted since the push revert to 0
    /// (as glDeleteBuffers would have done had they been bound), so no binding ever names a
    /// buffer that is not there.
    pub(crate) fn drop_stale_buffer_bindings(&mut self) {
        for t in [BufferTarget::Array, BufferTarget::ElementArray, BufferTarget::PixelPack, BufferTarget::PixelUnpack] {
            let name = self.buffer_binding(t);
            if !self.buffers.exists(name) {
                *self.buffer_binding_mut(t) = 0;
            }
        }
        let kinds: Vec<_> = crate::vertex::arrays::ArrayState::kinds().collect();
        for k in kinds {
            let d = self.client.arrays.desc(k);
            if d.buffer != 0 && !self.buffers.exists(d.buffer) {
                let d = self.client.arrays.desc_mut(k);
                d.buffer = 0;
                d.ptr = 0;
            }
        }
    }

    /// glIsBuffer: true only for a name that has been bound and not deleted since.
    pub fn is_buffer(&mut self, name: u32) -> bool {
        if self.in_begin() {
            self.record(ErrorCode::InvalidOperation);
            return false;
        }
        self.buffers.exists(name)
    }

    /// glBindBuffer: binding a name for the first time makes it a buffer object.
    pub fn bind_buffer(&mut self, target: u32, name: u32) {
        if self.in_begin() {
            return self.record(ErrorCode::InvalidOperation);
        }
        let Some(t) = BufferTarget::from_gl(target) else { return self.record(ErrorCode::InvalidEnum) };
        self.buffers.create(name);
        *self.buffer_binding_mut(t) = name;
    }

    /// glBufferData: a new store of `size` bytes, from `data` (None: NULL, contents
    /// undefined — zero here). A short `data` is zero-padded (the C layer passes `size`
    /// bytes). A mapped buffer is unmapped first (GL 3.0 §2.9.2 says so; GL 2.1 is silent,
    /// and Mesa does the same).
    pub fn buffer_data(&mut self, target: u32, size: isize, data: Option<&[u8]>, usage: u32) {
        let r = (|| {
            if self.in_begin() {
                return Err(ErrorCode::InvalidOperation);
            }
            let t = BufferTarget::from_gl(target).ok_or(ErrorCode::InvalidEnum)?;
            if size < 0 {
                return Err(ErrorCode::InvalidValue);
            }
            let usage = Usage::from_gl(usage).ok_or(ErrorCode::InvalidEnum)?;
            let name = self.buffer_binding(t);
            let b = self.buffers.get_mut(name).ok_or(ErrorCode::InvalidOperation)?;
            let mut store = Vec::new();
            store.try_reserve_exact(size as usize).map_err(|_| ErrorCode::OutOfMemory)?;
            let src = data.unwrap_or(&[]);
            let n = src.len().min(size as usize);
            store.extend_from_slice(&src[..n]);
            store.resize(size as usize, 0);
            b.data = store;
            b.usage = usage;
            b.access = Access::ReadWrite;
            b.mapped = false;
            Ok(())
        })();
        if let Err(e) = r {
            self.record(e);
        }
    }

    /// The checks of glBufferSubData / glGetBufferSubData (§2.9.2): the range within the
    /// store, the buffer unmapped.
    fn sub_data_range(&self, target: u32, offset: isize, size: isize) -> GlResult<(u32, std::ops::Range<usize>)> {
        let name = self.bound_buffer(target)?;
        if offset < 0 || size < 0 {
            return Err(ErrorCode::InvalidValue);
        }
        let b = self.buffers.get(name).ok_or(ErrorCode::InvalidOperation)?;
        let end = (offset as usize).checked_add(size as usize).ok_or(ErrorCode::InvalidValue)?;
        if end > b.data.len() {
            return Err(ErrorCode::InvalidValue);
        }
        if b.mapped {
            return Err(ErrorCode::InvalidOperation);
        }
        Ok((name, offset as usize..end))
    }

    /// glBufferSubData: `data` holds the `size` bytes (None: NULL, nothing is written).
    pub fn buffer_sub_data(&mut self, target: u32, offset: isize, size: isize, data: Option<&[u8]>) {
        match self.sub_data_range(target, offset, size) {
            Ok((name, r)) => {
                if let (Some(src), Some(b)) = (data, self.buffers.get_mut(name)) {
                    let n = src.len().min(r.len());
                    b.data[r.start..r.start + n].copy_from_slice(&src[..n]);
                }
            }
            Err(e) => self.record(e),
        }
    }

    /// glGetBufferSubData into `out` (at most `size` bytes are written).
    pub fn get_buffer_sub_data(&mut self, target: u32, offset: isize, size: isize, out: &mut [u8]) {
        match self.sub_data_range(target, offset, size) {
            Ok((name, r)) => {
                if let Some(b) = self.buffers.get(name) {
                    let n = out.len().min(r.len());
                    out[..n].copy_from_slice(&b.data[r.start..r.start + n]);
                }
            }
            Err(e) => self.record(e),
        }
    }

    /// glMapBuffer: the address of the whole store, valid until glUnmapBuffer, glBufferData
    /// or glDeleteBuffers; None (NULL) with the error recorded.
    pub fn map_buffer(&mut self, target: u32, access: u32) -> Option<*mut u8> {
        let r = (|| {
            if self.in_begin() {
                return Err(ErrorCode::InvalidOperation);
            }
            let t = BufferTarget::from_gl(target).ok_or(ErrorCode::InvalidEnum)?;
            let access = Access::from_gl(access).ok_or(ErrorCode::InvalidEnum)?;
            let name = self.buffer_binding(t);
            let b = self.buffers.get_mut(name).ok_or(ErrorCode::InvalidOperation)?;
            if b.mapped {
                return Err(ErrorCode::InvalidOperation);
            }
            b.mapped = true;
            b.access = access;
            Ok(b.data.as_mut_ptr())
        })();
        r.map_err(|e| self.record(e)).ok()
    }

    /// glUnmapBuffer: TRUE (the store is never lost); FALSE with INVALID_OPERATION when the
    /// buffer is not mapped or none is bound.
    pub fn unmap_buffer(&mut self, target: u32) -> bool {
        let r = self.bound_buffer(target).and_then(|name| {
            let b = self.buffers.get_mut(name).ok_or(ErrorCode::InvalidOperation)?;
            if !b.mapped {
                return Err(ErrorCode::InvalidOperation);
            }
            b.mapped = false;
            Ok(())
        });
        r.map_err(|e| self.record(e)).is_ok()
    }

    /// glGetBufferParameteriv: BUFFER_SIZE, BUFFER_USAGE, BUFFER_ACCESS, BUFFER_MAPPED.
    pub fn get_buffer_parameter(&mut self, target: u32, pname: u32) -> Option<Got> {
        let r = (|| {
            if self.in_begin() {
                return Err(ErrorCode::InvalidOperation);
            }
            BufferTarget::from_gl(target).ok_or(ErrorCode::InvalidEnum)?;
            if !matches!(pname, gl::BUFFER_SIZE | gl::BUFFER_USAGE | gl::BUFFER_ACCESS | gl::BUFFER_MAPPED) {
                return Err(ErrorCode::InvalidEnum);
            }
            let name = self.bound_buffer(target)?;
            let b = self.buffers.get(name).ok_or(ErrorCode::InvalidOperation)?;
            Ok(match pname {
                gl::BUFFER_SIZE => Got::int(b.data.len() as i64),
                gl::BUFFER_USAGE => Got::enum_(b.usage.to_gl()),
                gl::BUFFER_ACCESS => Got::enum_(b.access.to_gl()),
                _ => Got::bool(b.mapped),
            })
        })();
        r.map_err(|e| self.record(e)).ok()
    }

    /// glGetBufferPointerv(BUFFER_MAP_POINTER): the mapped address, NULL when unmapped.
    pub fn get_buffer_pointer(&mut self, target: u32, pname: u32) -> Option<*mut u8> {
        let r = (|| {
            if self.in_begin() {
                return Err(ErrorCode::InvalidOperation);
            }
            BufferTarget::from_gl(target).ok_or(ErrorCode::InvalidEnum)?;
            if pname != gl::BUFFER_MAP_POINTER {
                return Err(ErrorCode::InvalidEnum);
            }
            let name = self.bound_buffer(target)?;
            let b = self.buffers.get_mut(name).ok_or(ErrorCode::InvalidOperation)?;
            Ok(if b.mapped { b.data.as_mut_ptr() } else { std::ptr::null_mut() })
        })();
        r.map_err(|e| self.record(e)).ok()
    }

    /// Whether buffer `name` is mapped (a use of its data is then INVALID_OPERATION).
    pub(crate) fn buffer_mapped(&self, name: u32) -> bool {
        self.buffers.get(name).is_some_and(|b| b.mapped)
    }

    /// Run `f` with the buffer table moved out of the context (see the module note); it is
    /// put back afterwards, also when `f` panics (so a mapped store is never freed).
    pub(crate) fn lend_buffers<R>(&mut self, f: impl FnOnce(&mut Context, &mut BufferTable) -> R) -> R {
        let mut table = std::mem::take(&mut self.buffers);
        let r = catch_unwind(AssertUnwindSafe(|| f(&mut *self, &mut table)));
        self.buffers = table;
        r.unwrap_or_else(|p| resume_unwind(p))
    }

    /// The range a pixel transfer of `len` bytes of type `ty` at `offset` covers in buffer
    /// `name` (§3.6.4, §4.3.2 as ARB_pixel_buffer_object amends them): INVALID_OPERATION
    /// when the buffer is mapped, the range leaves its store, or `offset` is not a multiple
    /// of the size of one datum of `ty` (Table 3.5). `len` None (bad arguments, which the
    /// command itself reports) gives the rest of the store from `offset`.
    fn pixel_buffer_range(&self, name: u32, offset: usize, len: Option<usize>, ty: u32) -> GlResult<std::ops::Range<usize>> {
        let b = self.buffers.get(name).ok_or(ErrorCode::InvalidOperation)?;
        if b.mapped || offset % datum_bytes(ty) != 0 {
            return Err(ErrorCode::InvalidOperation);
        }
        let size = b.data.len();
        match len {
            // A transfer of nothing accesses nothing, wherever it points.
            Some(0) => Ok(offset.min(size)..offset.min(size)),
            Some(n) => match offset.checked_add(n) {
                Some(end) if end <= size => Ok(offset..end),
                _ => Err(ErrorCode::InvalidOperation),
            },
            None => Ok(offset.min(size)..size),
        }
    }

    /// For a command that unpacks `len` bytes (glTexImage, glTexSubImage, glBitmap): None
    /// when no PIXEL_UNPACK_BUFFER is bound (the caller reads client memory). Otherwise its
    /// pointer is `offset` into the buffer, and `f` runs with those bytes — or, when they are
    /// out of range or the buffer is mapped, INVALID_OPERATION is recorded instead.
    /// `ty` is the command's type (GL_BITMAP for glBitmap).
    pub fn with_unpack_buffer<R: Default>(&mut self, offset: usize, len: Option<usize>, ty: u32, f: impl FnOnce(&mut Context, &[u8]) -> R) -> Option<R> {
        let name = self.client.pixel.unpack_buffer;
        if name == 0 {
            return None;
        }
        Some(match self.pixel_buffer_range(name, offset, len, ty) {
            Ok(r) => self.lend_buffers(|c, t| f(c, t.get(name).map_or(&[][..], |b| &b.data[r]))),
            Err(e) => {
                self.record(e);
                R::default()
            }
        })
    }

    /// As [`Context::with_unpack_buffer`] for a command that packs `len` bytes into
    /// PIXEL_PACK_BUFFER (glReadPixels, glGetTexImage).
    pub fn with_pack_buffer(&mut self, offset: usize, len: Option<usize>, ty: u32, f: impl FnOnce(&mut Context, &mut [u8])) -> bool {
        let name = self.client.pixel.pack_buffer;
        if name == 0 {
            return false;
        }
        match self.pixel_buffer_range(name, offset, len, ty) {
            Ok(r) => self.lend_buffers(|c, t| {
                if let Some(b) = t.get_mut(name) {
                    f(c, &mut b.data[r]);
                }
            }),
            Err(e) => self.record(e),
        }
        true
    }
}

/// The bytes of one datum of a pixel type (Table 3.5; a packed type is one datum); 1 for
/// GL_BITMAP and for types that are not pixel types (the command reports those).
fn datum_bytes(ty: u32) -> usize {
    match ty {
        gl::UNSIGNED_SHORT
        | gl::SHORT
        | gl::UNSIGNED_SHORT_5_6_5
        | gl::UNSIGNED_SHORT_5_6_5_REV
        | gl::UNSIGNED_SHORT_4_4_4_4
        | gl::UNSIGNED_SHORT_4_4_4_4_REV
        | gl::UNSIGNED_SHORT_5_5_5_1
        | gl::UNSIGNED_SHORT_1_5_5_5_REV => 2,
        gl::UNSIGNED_INT
        | gl::INT
        | gl::FLOAT
        | gl::UNSIGNED_INT_8_8_8_8
        | gl::UNSIGNED_INT_8_8_8_8_REV
        | gl::UNSIGNED_INT_10_10_10_2
        | gl::UNSIGNED_INT_2_10_10_10_REV => 4,
        _ => 1,
    }
}
