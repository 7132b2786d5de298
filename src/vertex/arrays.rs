//! Client vertex arrays (§2.8): pointer state, and fetching vertices from the arrays.
//!
//! The core never dereferences a client pointer. It stores each pointer as an address;
//! before a draw the C layer asks [`ArrayState::extent`] how many bytes each enabled array
//! needs for the indices drawn and hands the core [`ArraySlices`]. Reads outside a slice
//! (a short array) fall back to the current attribute instead of reading past it.
//!
//! An array given while ARRAY_BUFFER was bound (§2.9.1) keeps that buffer's name and its
//! pointer is an offset: it is never among the extents, and the core supplies its slice —
//! the buffer's bytes from the offset on ([`ArrayState::with_buffers`]) — so a bad offset is
//! a short (or empty) slice, never a wild address.

use crate::gl_enums as gl;
use crate::state::MAX_TEXTURE_UNITS;

/// The component type of an array (Table 2.4).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CompType {
    Byte,
    UByte,
    Short,
    UShort,
    Int,
    UInt,
    Float,
    Double,
}

impl CompType {
    pub fn from_gl(t: u32) -> Option<CompType> {
        Some(match t {
            gl::BYTE => CompType::Byte,
            gl::UNSIGNED_BYTE => CompType::UByte,
            gl::SHORT => CompType::Short,
            gl::UNSIGNED_SHORT => CompType::UShort,
            gl::INT => CompType::Int,
            gl::UNSIGNED_INT => CompType::UInt,
            gl::FLOAT => CompType::Float,
            gl::DOUBLE => CompType::Double,
            _ => return None,
        })
    }
    pub fn to_gl(self) -> u32 {
        match self {
            CompType::Byte => gl::BYTE,
            CompType::UByte => gl::UNSIGNED_BYTE,
            CompType::Short => gl::SHORT,
            CompType::UShort => gl::UNSIGNED_SHORT,
            CompType::Int => gl::INT,
            CompType::UInt => gl::UNSIGNED_INT,
            CompType::Float => gl::FLOAT,
            CompType::Double => gl::DOUBLE,
        }
    }
    pub fn bytes(self) -> usize {
        match self {
            CompType::Byte | CompType::UByte => 1,
            CompType::Short | CompType::UShort => 2,
            CompType::Int | CompType::UInt | CompType::Float => 4,
            CompType::Double => 8,
        }
    }
    /// Read component `i` at `bytes` (native endianness); `normalize` maps integers as
    /// colours and normals are mapped (Table 2.9).
    fn read(self, bytes: &[u8], i: usize, normalize: bool) -> Option<f32> {
        use crate::convert::*;
        let n = self.bytes();
        let b = bytes.get(i * n..i * n + n)?;
        Some(match self {
            CompType::Byte => {
                let v = b[0] as i8;
                if normalize { byte_to_float(v) } else { v as f32 }
            }
            CompType::UByte => {
                if normalize { ubyte_to_float(b[0]) } else { b[0] as f32 }
            }
            CompType::Short => {
                let v = i16::from_ne_bytes([b[0], b[1]]);
                if normalize { short_to_float(v) } else { v as f32 }
            }
            CompType::UShort => {
                let v = u16::from_ne_bytes([b[0], b[1]]);
                if normalize { ushort_to_float(v) } else { v as f32 }
            }
            CompType::Int => {
                let v = i32::from_ne_bytes([b[0], b[1], b[2], b[3]]);
                if normalize { int_to_float(v) } else { v as f32 }
            }
            CompType::UInt => {
                let v = u32::from_ne_bytes([b[0], b[1], b[2], b[3]]);
                if normalize { uint_to_float(v) } else { v as f32 }
            }
            CompType::Float => f32::from_ne_bytes([b[0], b[1], b[2], b[3]]),
            CompType::Double => {
                let mut a = [0u8; 8];
                a.copy_from_slice(b);
                f64::from_ne_bytes(a) as f32
            }
        })
    }
}

/// One array's pointer state.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ArrayDesc {
    pub enabled: bool,
    pub size: usize,
    pub ty: CompType,
    /// The stride as given (0 = tightly packed).
    pub stride: usize,
    /// The client address (never dereferenced by the core), or with `buffer` the offset
    /// into that buffer object (§2.9.1).
    pub ptr: usize,
    /// The ARRAY_BUFFER binding when the pointer was given (…_ARRAY_BUFFER_BINDING);
    /// 0 for client memory.
    pub buffer: u32,
}

impl ArrayDesc {
    fn new(size: usize, ty: CompType) -> ArrayDesc {
        ArrayDesc { enabled: false, size, ty, stride: 0, ptr: 0, buffer: 0 }
    }
    pub fn elem_bytes(&self) -> usize {
        self.size * self.ty.bytes()
    }
    pub fn effective_stride(&self) -> usize {
        if self.stride == 0 { self.elem_bytes() } else { self.stride }
    }
    /// Bytes needed to read elements 0..=max_index.
    pub fn extent(&self, max_index: usize) -> usize {
        max_index.saturating_mul(self.effective_stride()).saturating_add(self.elem_bytes())
    }
    fn fetch(&self, data: &[u8], index: usize, normalize: bool, out: &mut [f32]) -> bool {
        let Some(start) = index.checked_mul(self.effective_stride()) else { return false };
        let Some(elem) = data.get(start..) else { return false };
        if elem.len() < self.elem_bytes() {
            return false;
        }
        if self.ty == CompType::Float {
            // The common case without the per-component type dispatch (`CompType::read`'s
            // Float arm: the native-endian bits as they are; `elem_bytes` bytes are there).
            for (o, b) in out.iter_mut().zip(elem.chunks_exact(4)).take(self.size) {
                *o = f32::from_ne_bytes([b[0], b[1], b[2], b[3]]);
            }
            return true;
        }
        for (i, o) in out.iter_mut().enumerate().take(self.size) {
            match self.ty.read(elem, i, normalize) {
                Some(v) => *o = v,
                None => return false,
            }
        }
        true
    }
}

/// GL_CLIENT_VERTEX_ARRAY_BIT.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ArrayState {
    pub vertex: ArrayDesc,
    pub normal: ArrayDesc,
    pub color: ArrayDesc,
    pub tex: [ArrayDesc; MAX_TEXTURE_UNITS],
    pub edge: ArrayDesc,
    /// glSecondaryColorPointer (size 3).
    pub secondary: ArrayDesc,
    /// glFogCoordPointer (size 1).
    pub fog: ArrayDesc,
    /// glIndexPointer (size 1): state only, never read (an RGBA context has no use for it).
    pub index: ArrayDesc,
    pub client_active_texture: usize,
    /// ARRAY_BUFFER_BINDING (Table 6.8, vertex-array group).
    pub array_buffer: u32,
    /// ELEMENT_ARRAY_BUFFER_BINDING (Table 6.8, vertex-array group).
    pub element_buffer: u32,
}

impl Default for ArrayState {
    fn default() -> Self {
        ArrayState {
            vertex: ArrayDesc::new(4, CompType::Float),
            normal: ArrayDesc::new(3, CompType::Float),
            color: ArrayDesc::new(4, CompType::Float),
            tex: [ArrayDesc::new(4, CompType::Float); MAX_TEXTURE_UNITS],
            edge: ArrayDesc::new(1, CompType::UByte),
            secondary: ArrayDesc::new(3, CompType::Float),
            fog: ArrayDesc::new(1, CompType::Float),
            index: ArrayDesc::new(1, CompType::Float),
            client_active_texture: 0,
            array_buffer: 0,
            element_buffer: 0,
        }
    }
}

/// Which array a slice belongs to.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ArrayKind {
    /// The vertex array.
    Vertex,
    /// The normal array.
    Normal,
    /// The colour array.
    Color,
    /// The texture coordinate array of a unit.
    Tex(usize),
    /// The edge flag array.
    Edge,
    /// The secondary colour array.
    SecondaryColor,
    /// The fog coordinate array.
    FogCoord,
    /// The colour index array (state only).
    Index,
}

/// The bytes of each enabled array, as the C layer found them.
#[derive(Clone, Copy, Debug, Default)]
pub struct ArraySlices<'a> {
    /// The vertex array's bytes.
    pub vertex: Option<&'a [u8]>,
    /// The normal array's bytes.
    pub normal: Option<&'a [u8]>,
    /// The colour array's bytes.
    pub color: Option<&'a [u8]>,
    /// Each unit's texture coordinate array's bytes.
    pub tex: [Option<&'a [u8]>; MAX_TEXTURE_UNITS],
    /// The edge flag array's bytes.
    pub edge: Option<&'a [u8]>,
    /// The secondary colour array's bytes.
    pub secondary: Option<&'a [u8]>,
    /// The fog coordinate array's bytes.
    pub fog: Option<&'a [u8]>,
}

impl ArraySlices<'_> {
    /// The same slices with `kind`'s replaced by `data`.
    pub fn set<'b>(self, kind: ArrayKind, data: &'b [u8]) -> ArraySlices<'b>
    where
        Self: 'b,
    {
        let mut s: ArraySlices<'b> = self;
        match kind {
            ArrayKind::Vertex => s.vertex = Some(data),
            ArrayKind::Normal => s.normal = Some(data),
            ArrayKind::Color => s.color = Some(data),
            ArrayKind::Tex(i) => s.tex[i.min(MAX_TEXTURE_UNITS - 1)] = Some(data),
            ArrayKind::Edge => s.edge = Some(data),
            ArrayKind::SecondaryColor => s.secondary = Some(data),
            ArrayKind::FogCoord => s.fog = Some(data),
            ArrayKind::Index => {}
        }
        s
    }
}

impl ArrayState {
    pub fn desc(&self, kind: ArrayKind) -> &ArrayDesc {
        match kind {
            ArrayKind::Vertex => &self.vertex,
            ArrayKind::Normal => &self.normal,
            ArrayKind::Color => &self.color,
            ArrayKind::Tex(i) => &self.tex[i.min(MAX_TEXTURE_UNITS - 1)],
            ArrayKind::Edge => &self.edge,
            ArrayKind::SecondaryColor => &self.secondary,
            ArrayKind::FogCoord => &self.fog,
            ArrayKind::Index => &self.index,
        }
    }

    /// The pointer state of array `kind`, to be set by a gl*Pointer command.
    pub fn desc_mut(&mut self, kind: ArrayKind) -> &mut ArrayDesc {
        match kind {
            ArrayKind::Vertex => &mut self.vertex,
            ArrayKind::Normal => &mut self.normal,
            ArrayKind::Color => &mut self.color,
            ArrayKind::Tex(i) => &mut self.tex[i.min(MAX_TEXTURE_UNITS - 1)],
            ArrayKind::Edge => &mut self.edge,
            ArrayKind::SecondaryColor => &mut self.secondary,
            ArrayKind::FogCoord => &mut self.fog,
            ArrayKind::Index => &mut self.index,
        }
    }

    /// Every array kind.
    pub fn kinds() -> impl Iterator<Item = ArrayKind> {
        [ArrayKind::Vertex, ArrayKind::Normal, ArrayKind::Color, ArrayKind::Edge, ArrayKind::SecondaryColor, ArrayKind::FogCoord]
            .into_iter()
            .chain((0..MAX_TEXTURE_UNITS).map(ArrayKind::Tex))
    }

    /// Every enabled array in client memory with a non-null pointer, and the bytes it needs
    /// for indices up to `max_index`: what the C layer must turn into slices. Arrays in
    /// buffer objects are not listed (their pointers are offsets; the core has their bytes).
    pub fn extents(&self, max_index: usize) -> Vec<(ArrayKind, usize, usize)> {
        Self::kinds()
            .filter_map(|k| {
                let d = self.desc(k);
                (d.enabled && d.buffer == 0 && d.ptr != 0).then(|| (k, d.ptr, d.extent(max_index)))
            })
            .collect()
    }

    /// The buffer objects the enabled arrays read from (a draw's sources, §2.9.1).
    pub fn source_buffers(&self) -> impl Iterator<Item = u32> + '_ {
        Self::kinds().map(|k| self.desc(k)).filter(|d| d.enabled && d.buffer != 0).map(|d| d.buffer)
    }

    /// `client` with the slices of the enabled arrays that live in buffer objects: each
    /// the buffer's bytes from the array's offset on (short or empty when the offset or
    /// the elements lie beyond the store; `fetch` then skips what is missing).
    pub fn with_buffers<'b>(&self, client: ArraySlices<'b>, table: &'b crate::state::buffers::BufferTable) -> ArraySlices<'b> {
        let mut s = client;
        for k in Self::kinds() {
            let d = self.desc(k);
            if d.enabled && d.buffer != 0 {
                s = s.set(k, table.tail(d.buffer, d.ptr));
            }
        }
        s
    }

    pub fn flag_mut(&mut self, cap: u32) -> Option<&mut bool> {
        Some(match cap {
            gl::VERTEX_ARRAY => &mut self.vertex.enabled,
            gl::NORMAL_ARRAY => &mut self.normal.enabled,
            gl::COLOR_ARRAY => &mut self.color.enabled,
            gl::TEXTURE_COORD_ARRAY => &mut self.tex[self.client_active_texture].enabled,
            gl::EDGE_FLAG_ARRAY => &mut self.edge.enabled,
            gl::SECONDARY_COLOR_ARRAY => &mut self.secondary.enabled,
            gl::FOG_COORD_ARRAY => &mut self.fog.enabled,
            gl::INDEX_ARRAY => &mut self.index.enabled,
            _ => return None,
        })
    }

    pub fn is_enabled(&self, cap: u32) -> Option<bool> {
        let mut c = self.clone();
        c.flag_mut(cap).map(|f| *f)
    }

    /// Fill `v` (pre-set to the current attributes) from the enabled arrays at `index`.
    /// Returns false when the vertex array is disabled or too short (no vertex is made).
    pub fn fetch(&self, s: &ArraySlices, index: usize, v: &mut super::VertexIn) -> bool {
        if let (true, Some(d)) = (self.normal.enabled, s.normal) {
            let mut n = v.normal;
            if self.normal.fetch(d, index, true, &mut n) {
                v.normal = n;
            }
        }
        if let (true, Some(d)) = (self.color.enabled, s.color) {
            let mut c = [0.0, 0.0, 0.0, 1.0];
            if self.color.fetch(d, index, true, &mut c) {
                v.color = c;
            }
        }
        for u in 0..MAX_TEXTURE_UNITS {
            if let (true, Some(d)) = (self.tex[u].enabled, s.tex[u]) {
                let mut t = [0.0, 0.0, 0.0, 1.0];
                if self.tex[u].fetch(d, index, false, &mut t) {
                    v.tex[u] = t;
                }
            }
        }
        if let (true, Some(d)) = (self.secondary.enabled, s.secondary) {
            let mut c = [0.0; 3];
            if self.secondary.fetch(d, index, true, &mut c) {
                v.secondary = c;
            }
        }
        if let (true, Some(d)) = (self.fog.enabled, s.fog) {
            let mut f = [0.0];
            if self.fog.fetch(d, index, false, &mut f) {
                v.fog = f[0];
            }
        }
        if let (true, Some(d)) = (self.edge.enabled, s.edge) {
            let mut e = [1.0];
            if self.edge.fetch(d, index, false, &mut e) {
                v.edge = e[0] != 0.0;
            }
        }
        if !self.vertex.enabled {
            return false;
        }
        let Some(d) = s.vertex else { return false };
        let mut p = [0.0, 0.0, 0.0, 1.0];
        if !self.vertex.fetch(d, index, false, &mut p) {
            return false;
        }
        v.pos = p;
        true
    }
}
