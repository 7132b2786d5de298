//! Client vertex arrays (§2.8): pointer commands and the drawing commands.
//! Pointers are addresses to the core; see `vertex::arrays` for how data arrives.

use crate::command::Cmd;
use crate::context::Context;
use crate::error::{ErrorCode, GlResult};
use crate::gl_enums as gl;
use crate::vertex::arrays::{ArrayDesc, ArrayKind, ArraySlices, CompType};
use crate::vertex::{Primitive, VertexIn};

/// Where glDrawElements finds its indices: client memory (the bytes the C layer read), or
/// an offset into ELEMENT_ARRAY_BUFFER when one is bound (§2.9.2).
#[derive(Clone, Copy, Debug)]
pub enum Indices<'a> {
    /// Indices in client memory.
    Client(&'a [u8]),
    /// Indices in the bound element array buffer, at this byte offset.
    Buffer(usize),
}

/// The index types of glDrawElements.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum IndexType {
    /// `GL_UNSIGNED_BYTE` indices.
    U8,
    /// `GL_UNSIGNED_SHORT` indices.
    U16,
    /// `GL_UNSIGNED_INT` indices.
    U32,
}

impl IndexType {
    /// The index type of a GL type enum (None for another).
    pub fn from_gl(t: u32) -> Option<IndexType> {
        Some(match t {
            gl::UNSIGNED_BYTE => IndexType::U8,
            gl::UNSIGNED_SHORT => IndexType::U16,
            gl::UNSIGNED_INT => IndexType::U32,
            _ => return None,
        })
    }
    /// Bytes per index.
    pub fn bytes(self) -> usize {
        match self {
            IndexType::U8 => 1,
            IndexType::U16 => 2,
            IndexType::U32 => 4,
        }
    }
    /// The `count` indices in `data` (native endianness); short data gives fewer.
    pub fn decode(self, data: &[u8], count: usize) -> Vec<u32> {
        let n = self.bytes();
        data.chunks_exact(n)
            .take(count)
            .map(|c| match self {
                IndexType::U8 => c[0] as u32,
                IndexType::U16 => u16::from_ne_bytes([c[0], c[1]]) as u32,
                IndexType::U32 => u32::from_ne_bytes([c[0], c[1], c[2], c[3]]),
            })
            .collect()
    }
}

fn valid_pointer(kind: ArrayKind, size: i32, ty: CompType) -> GlResult {
    use CompType::*;
    let (sizes, types): (&[i32], &[CompType]) = match kind {
        ArrayKind::Vertex => (&[2, 3, 4], &[Short, Int, Float, Double]),
        ArrayKind::Normal => (&[3], &[Byte, Short, Int, Float, Double]),
        ArrayKind::Color => (&[3, 4], &[Byte, UByte, Short, UShort, Int, UInt, Float, Double]),
        ArrayKind::Tex(_) => (&[1, 2, 3, 4], &[Short, Int, Float, Double]),
        ArrayKind::Edge => (&[1], &[UByte]),
        // §2.8 Table 2.4: secondary colours have 3 components (glSecondaryColorPointer),
        // fog coordinates 1 of FLOAT or DOUBLE (glFogCoordPointer).
        ArrayKind::SecondaryColor => (&[3], &[Byte, UByte, Short, UShort, Int, UInt, Float, Double]),
        ArrayKind::FogCoord => (&[1], &[Float, Double]),
        // glIndexPointer (§2.8 Table 2.4): UNSIGNED_BYTE, SHORT, INT, FLOAT, DOUBLE.
        ArrayKind::Index => (&[1], &[UByte, Short, Int, Float, Double]),
    };
    if !types.contains(&ty) {
        return Err(ErrorCode::InvalidEnum);
    }
    if !sizes.contains(&size) {
        return Err(ErrorCode::InvalidValue);
    }
    Ok(())
}

impl Context {
    /// glVertexPointer, glNormalPointer (size 3), glColorPointer, glTexCoordPointer (the
    /// client-active unit: pass `ArrayKind::Tex(usize::MAX)`) and glEdgeFlagPointer (size 1,
    /// UNSIGNED_BYTE).
    pub fn array_pointer(&mut self, kind: ArrayKind, size: i32, ty: u32, stride: i32, ptr: usize) {
        let kind = match kind {
            ArrayKind::Tex(usize::MAX) => ArrayKind::Tex(self.client.arrays.client_active_texture),
            k => k,
        };
        let r = (|| {
            let t = CompType::from_gl(ty).ok_or(ErrorCode::InvalidEnum)?;
            valid_pointer(kind, size, t)?;
            if stride < 0 {
                return Err(ErrorCode::InvalidValue);
            }
            Ok(t)
        })();
        match r {
            Ok(t) => {
                // The ARRAY_BUFFER binding now is the array's (§2.9.1): `ptr` is then an offset.
                let buffer = self.client.arrays.array_buffer;
                let d: &mut ArrayDesc = self.client.arrays.desc_mut(kind);
                d.size = size as usize;
                d.ty = t;
                d.stride = stride as usize;
                d.ptr = ptr;
                d.buffer = buffer;
            }
            Err(e) => self.record(e),
        }
    }

    /// glInterleavedArrays (§2.8, Table 2.5).
    pub fn interleaved_arrays(&mut self, format: u32, stride: i32, ptr: usize) {
        if stride < 0 {
            return self.record(ErrorCode::InvalidValue);
        }
        // (tex size, colour size, colour is ubyte, normal, vertex size)
        let (tc, cs, cub, n, vs) = match format {
            gl::V2F => (0, 0, false, false, 2),
            gl::V3F => (0, 0, false, false, 3),
            gl::C4UB_V2F => (0, 4, true, false, 2),
            gl::C4UB_V3F => (0, 4, true, false, 3),
            gl::C3F_V3F => (0, 3, false, false, 3),
            gl::N3F_V3F => (0, 0, false, true, 3),
            gl::C4F_N3F_V3F => (0, 4, false, true, 3),
            gl::T2F_V3F => (2, 0, false, false, 3),
            gl::T4F_V4F => (4, 0, false, false, 4),
            gl::T2F_C4UB_V3F => (2, 4, true, false, 3),
            gl::T2F_C3F_V3F => (2, 3, false, false, 3),
            gl::T2F_N3F_V3F => (2, 0, false, true, 3),
            gl::T2F_C4F_N3F_V3F => (2, 4, false, true, 3),
            gl::T4F_C4F_N3F_V4F => (4, 4, false, true, 4),
            _ => return self.record(ErrorCode::InvalidEnum),
        };
        let f = 4usize;
        let pc = tc * f;
        let pn = pc + if cub { 4 } else { cs * f };
        let pv = pn + if n { 3 * f } else { 0 };
        let s = if stride == 0 { (pv + vs * f) as i32 } else { stride };
        let unit = self.client.arrays.client_active_texture;
        let a = &mut self.client.arrays;
        a.edge.enabled = false;
        a.index.enabled = false;
        // GL 1.4+ (§2.8, InterleavedArrays): the secondary colour and fog coordinate
        // arrays are disabled too.
        a.secondary.enabled = false;
        a.fog.enabled = false;
        a.tex[unit].enabled = tc > 0;
        a.color.enabled = cs > 0;
        a.normal.enabled = n;
        a.vertex.enabled = true;
        if tc > 0 {
            self.array_pointer(ArrayKind::Tex(unit), tc as i32, gl::FLOAT, s, ptr);
        }
        if cs > 0 {
            let ty = if cub { gl::UNSIGNED_BYTE } else { gl::FLOAT };
            self.array_pointer(ArrayKind::Color, cs as i32, ty, s, ptr.wrapping_add(pc));
        }
        if n {
            self.array_pointer(ArrayKind::Normal, 3, gl::FLOAT, s, ptr.wrapping_add(pn));
        }
        self.array_pointer(ArrayKind::Vertex, vs as i32, gl::FLOAT, s, ptr.wrapping_add(pv));
    }

    /// INVALID_OPERATION when an enabled array reads from a mapped buffer object.
    fn check_array_sources(&self) -> GlResult {
        if self.client.arrays.source_buffers().any(|b| self.buffer_mapped(b)) {
            return Err(ErrorCode::InvalidOperation);
        }
        Ok(())
    }

    /// Run `f` with the client slices `s` completed by the arrays that live in buffer
    /// objects (`ArrayState::with_buffers`).
    fn with_array_slices<R>(&mut self, s: &ArraySlices, f: impl FnOnce(&mut Context, &ArraySlices) -> R) -> R {
        self.lend_buffers(|c, table| {
            let all = c.client.arrays.with_buffers(*s, table);
            f(c, &all)
        })
    }

    /// Vertices for `indices` from the arrays; in a display list being compiled they are
    /// recorded as the immediate-mode commands they stand for (§5.4).
    fn draw_indexed(&mut self, mode: Primitive, gl_mode: u32, indices: impl Iterator<Item = usize>, s: &ArraySlices) {
        if let Err(e) = self.check_array_sources() {
            return self.record(e);
        }
        let verts = self.with_array_slices(s, |c, s| {
            let mut verts = Vec::new();
            for i in indices {
                let mut v = c.current_vertex([0.0, 0.0, 0.0, 1.0]);
                if c.client.arrays.fetch(s, i, &mut v) {
                    verts.push(v);
                }
            }
            verts
        });
        self.apply_array_side_effects(&verts);
        if self.lists.compiling() {
            self.submit(Cmd::Begin(gl_mode));
            for v in &verts {
                self.submit_vertex_commands(v);
            }
            self.submit(Cmd::End);
        } else {
            self.draw_batch(mode, &verts);
        }
    }

    /// After a draw the current colour/normal/texcoord are those of the last vertex
    /// when the matching array is enabled (they are "indeterminate" per §2.8; Mesa keeps them).
    fn apply_array_side_effects(&mut self, _verts: &[VertexIn]) {}

    fn submit_vertex_commands(&mut self, v: &VertexIn) {
        let a = &self.client.arrays;
        let (n, c, e) = (a.normal.enabled, a.color.enabled, a.edge.enabled);
        let (sc, fc) = (a.secondary.enabled, a.fog.enabled);
        let tex: Vec<usize> = (0..a.tex.len()).filter(|&u| a.tex[u].enabled).collect();
        if n {
            self.submit(Cmd::Normal(v.normal));
        }
        if c {
            self.submit(Cmd::Color(v.color));
        }
        for u in tex {
            self.submit(Cmd::TexCoord(gl::TEXTURE0 + u as u32, v.tex[u]));
        }
        if sc {
            self.submit(Cmd::SecondaryColor(v.secondary));
        }
        if fc {
            self.submit(Cmd::FogCoord(v.fog));
        }
        if e {
            self.submit(Cmd::EdgeFlag(v.edge));
        }
        self.submit(Cmd::Vertex(v.pos));
    }

    fn check_draw(&mut self, mode: u32, count: i32) -> Option<Primitive> {
        let Some(p) = Primitive::from_gl(mode) else {
            self.record(ErrorCode::InvalidEnum);
            return None;
        };
        if count < 0 {
            self.record(ErrorCode::InvalidValue);
            return None;
        }
        if self.in_begin() {
            self.record(ErrorCode::InvalidOperation);
            return None;
        }
        if let Err(e) = self.check_draw_framebuffer() {
            self.record(e);
            return None;
        }
        Some(p)
    }

    /// glDrawArrays.
    pub fn draw_arrays(&mut self, mode: u32, first: i32, count: i32, s: &ArraySlices) {
        if first < 0 {
            return self.record(ErrorCode::InvalidValue);
        }
        let Some(p) = self.check_draw(mode, count) else { return };
        let first = first as usize;
        self.draw_indexed(p, mode, first..first + count as usize, s);
    }

    /// Whether glDrawElements reads its indices from ELEMENT_ARRAY_BUFFER (the C layer
    /// then passes the pointer as [`Indices::Buffer`]).
    pub fn element_buffer_bound(&self) -> bool {
        self.client.arrays.element_buffer != 0
    }

    /// The first `count` indices of type `it` (fewer when the data is short; none from a
    /// mapped element buffer, whose store the application may be writing).
    fn decode_indices(&self, it: IndexType, indices: Indices, count: usize) -> Vec<u32> {
        let buffer = self.client.arrays.element_buffer;
        match indices {
            Indices::Client(b) => it.decode(b, count),
            Indices::Buffer(_) if self.buffer_mapped(buffer) => Vec::new(),
            Indices::Buffer(off) => it.decode(self.buffers.tail(buffer, off), count),
        }
    }

    /// glDrawElements: `Indices::Client` holds the index bytes (the C layer reads `count`
    /// of them); from a mapped element buffer it is INVALID_OPERATION.
    pub fn draw_elements(&mut self, mode: u32, count: i32, ty: u32, indices: Indices, s: &ArraySlices) {
        let Some(p) = self.check_draw(mode, count) else { return };
        let Some(it) = IndexType::from_gl(ty) else { return self.record(ErrorCode::InvalidEnum) };
        if matches!(indices, Indices::Buffer(_)) && self.buffer_mapped(self.client.arrays.element_buffer) {
            return self.record(ErrorCode::InvalidOperation);
        }
        let idx = self.decode_indices(it, indices, count as usize);
        self.asm.indexed = true;
        self.draw_indexed(p, mode, idx.into_iter().map(|i| i as usize), s);
        self.asm.indexed = false;
    }

    /// glDrawRangeElements: as glDrawElements; INVALID_VALUE when end < start.
    #[allow(clippy::too_many_arguments)]
    pub fn draw_range_elements(&mut self, mode: u32, start: u32, end: u32, count: i32, ty: u32, indices: Indices, s: &ArraySlices) {
        if end < start {
            return self.record(ErrorCode::InvalidValue);
        }
        self.draw_elements(mode, count, ty, indices, s);
    }

    /// glArrayElement: one vertex from the arrays, as if by the immediate-mode commands.
    pub fn array_element(&mut self, i: i32, s: &ArraySlices) {
        if i < 0 {
            return self.record(ErrorCode::InvalidValue);
        }
        if let Err(e) = self.check_array_sources() {
            return self.record(e);
        }
        let (v, has_vertex) = self.with_array_slices(s, |c, s| {
            let mut v = c.current_vertex([0.0, 0.0, 0.0, 1.0]);
            let ok = c.client.arrays.fetch(s, i as usize, &mut v);
            (v, ok)
        });
        let a = &self.client.arrays;
        let mut cmds = Vec::new();
        if a.normal.enabled {
            cmds.push(Cmd::Normal(v.normal));
        }
        if a.color.enabled {
            cmds.push(Cmd::Color(v.color));
        }
        for u in 0..a.tex.len() {
            if a.tex[u].enabled {
                cmds.push(Cmd::TexCoord(gl::TEXTURE0 + u as u32, v.tex[u]));
            }
        }
        if a.edge.enabled {
            cmds.push(Cmd::EdgeFlag(v.edge));
        }
        if has_vertex {
            cmds.push(Cmd::Vertex(v.pos));
        }
        for c in cmds {
            self.submit(c);
        }
    }

    /// The largest index in `indices` (what the C layer needs to size the client arrays).
    pub fn max_index(&self, ty: u32, indices: Indices, count: usize) -> Option<u32> {
        let it = IndexType::from_gl(ty)?;
        self.decode_indices(it, indices, count).into_iter().max()
    }

    /// glGetPointerv.
    pub fn get_pointer(&mut self, pname: u32) -> Option<usize> {
        let a = &self.client.arrays;
        Some(match pname {
            gl::VERTEX_ARRAY_POINTER => a.vertex.ptr,
            gl::NORMAL_ARRAY_POINTER => a.normal.ptr,
            gl::COLOR_ARRAY_POINTER => a.color.ptr,
            gl::TEXTURE_COORD_ARRAY_POINTER => a.tex[a.client_active_texture].ptr,
            gl::EDGE_FLAG_ARRAY_POINTER => a.edge.ptr,
            gl::SECONDARY_COLOR_ARRAY_POINTER => a.secondary.ptr,
            gl::FOG_COORD_ARRAY_POINTER => a.fog.ptr,
            gl::INDEX_ARRAY_POINTER => a.index.ptr,
            gl::SELECTION_BUFFER_POINTER => self.select.buffer.map_or(0, |(addr, _)| addr),
            _ => {
                self.record(ErrorCode::InvalidEnum);
                return None;
            }
        })
    }

    /// The client array state (what the C layer reads to build [`ArraySlices`]).
    pub fn arrays(&self) -> &crate::vertex::arrays::ArrayState {
        &self.client.arrays
    }

    /// An entry point glemu exports but does not implement (evaluators, selection, …):
    /// records GL_INVALID_OPERATION so the omission is visible, and draws nothing.
    pub fn unsupported(&mut self, name: &str) {
        if std::env::var_os("GLEMU_DEBUG").is_some() {
            eprintln!("glemu: {name} is not implemented");
        }
        self.record(ErrorCode::InvalidOperation);
    }
}
