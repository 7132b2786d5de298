//! [`Harness`]: the buffers every pointer handed to GL points into, and the execution of
//! one [`Call`] on its context (the module note of mod.rs says what the pointers honour).

use super::*;

/// The buffers every pointer handed to GL points into (they outlive the context).
pub struct Harness {
    ctx: OSMesaContext,
    color: Vec<u8>,
    arrays: Vec<u8>,
    idx8: Vec<u8>,
    idx16: Vec<u16>,
    idx32: Vec<u32>,
    pixels: Vec<u8>,
    read: Vec<u8>,
    textures: Vec<u32>,
    buffers: Vec<u32>,
    framebuffers: Vec<u32>,
    renderbuffers: Vec<u32>,
    /// What pointer calls and pixel transfers pass while a buffer is bound (see `SetOffset`).
    offset: usize,
    out: Outcome,
    /// Skip the inputs of the known glemu bugs listed at [`known_bug`].
    pub avoid_known_bugs: bool,
    /// glCallList calls still allowed in this run (see [`CALL_LISTS`]).
    call_lists_left: u32,
}

/// glCallList calls per run. GL bounds nesting (GL_MAX_LIST_NESTING, 64 in glemu) but not
/// branching: a list that calls itself twice takes 2^64 steps to run, in glemu as in Mesa
/// (the application's problem, not a bug). With at most two glCallList per sequence, a list
/// body holding both can only be reached by a third call, so recursion stays linear (≤ 64
/// levels of one self-call) and every run stays short.
pub const CALL_LISTS: u32 = 2;

impl Harness {
    /// A fresh RGBA context (depth 24, stencil 8, accum 16), current on a W×H buffer.
    pub fn new() -> Harness {
        let ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 16, null_mut());
        assert!(!ctx.is_null(), "OSMesaCreateContextExt");
        // Deterministic contents: floats for the arrays (so GL_FLOAT pointers see ordinary
        // vertices; other types reinterpret the bytes), a byte ramp for images.
        let mut arrays = Vec::with_capacity(ELEMS * ELEM_BYTES + 64);
        for i in 0..(ELEMS * ELEM_BYTES + 64) / 4 {
            let v = ((i * 37 % 29) as f32 - 14.0) / 10.0;
            arrays.extend_from_slice(&v.to_le_bytes());
        }
        let idx: Vec<usize> = (0..ELEMS).map(|i| (i * 7 + 3) % ELEMS).collect();
        let mut h = Harness {
            ctx,
            // Room for W×H pixels of four floats (the widest buffer `MakeCurrent` binds).
            color: vec![0x55; (W * H * 16) as usize],
            arrays,
            idx8: idx.iter().map(|&i| i as u8).collect(),
            idx16: idx.iter().map(|&i| i as u16).collect(),
            idx32: idx.iter().map(|&i| i as u32).collect(),
            pixels: (0..PIX).map(|i| (i * 31 % 251) as u8).collect(),
            read: vec![0; PIX],
            textures: Vec::new(),
            buffers: Vec::new(),
            framebuffers: Vec::new(),
            renderbuffers: Vec::new(),
            offset: 0,
            avoid_known_bugs: false,
            call_lists_left: CALL_LISTS,
            out: Outcome { color: Vec::new(), reads: Vec::new(), errors: Vec::new(), bad_error: None, after: 0 },
        };
        // SAFETY: the buffer holds W×H RGBA pixels of any type and outlives the context
        // (destroyed in `finish` / Drop before the Vec is freed).
        let ok = unsafe { OSMesaMakeCurrent(h.ctx, h.color.as_mut_ptr().cast(), gl::UNSIGNED_BYTE, W, H) };
        assert_eq!(ok, 1, "OSMesaMakeCurrent");
        h
    }

    fn error(&mut self) {
        let e = glGetError();
        if !valid_error(e) && self.out.bad_error.is_none() {
            self.out.bad_error = Some(e);
        }
        self.out.errors.push(e);
    }

    fn arr(&self) -> *const c_void {
        self.arrays.as_ptr().cast()
    }

    /// The pointer a call with `client` memory passes under the buffer binding `pname`: an
    /// offset while a buffer is bound (GL then never reads client memory for it), `client`
    /// otherwise. None when the binding cannot be read (inside glBegin/glEnd): the call is
    /// skipped rather than risk passing an offset as an address.
    fn via_buffer<T>(&self, pname: u32, client: *const T) -> Option<*const T> {
        let mut v: i32 = -1;
        // SAFETY: room for the one GLint a binding query writes.
        unsafe { glGetIntegerv(pname, &mut v) };
        match v {
            0 => Some(client),
            v if v > 0 => Some(self.offset as *const T),
            _ => None,
        }
    }

    /// With an element buffer bound, whether the `count` indices of type `ty` at offset `p`
    /// stay below [`ELEMS`], the application's side of the contract for client-memory arrays
    /// (the buffer holds whatever was uploaded or mapped; an index past a client array makes
    /// any GL read past it). Indices that cannot be read back (range, mapped) leave the draw
    /// to GL's own error. Without an element buffer the harness's indices are all in range.
    fn buffer_indices_in_range(&mut self, p: *const c_void, count: i32, ty: u32) -> bool {
        let mut bound: i32 = 0;
        // SAFETY: room for the one GLint a binding query writes.
        unsafe { glGetIntegerv(gl::ELEMENT_ARRAY_BUFFER_BINDING, &mut bound) };
        let size = match ty {
            gl::UNSIGNED_BYTE => 1,
            gl::UNSIGNED_SHORT => 2,
            gl::UNSIGNED_INT => 4,
            _ => return true,
        };
        if bound == 0 || count <= 0 || count as usize * size > self.read.len() {
            return true;
        }
        // The part of the indices the store holds (the core reads no further).
        let mut store: i32 = 0;
        // SAFETY: room for one GLint.
        unsafe { glGetBufferParameteriv(gl::ELEMENT_ARRAY_BUFFER, gl::BUFFER_SIZE, &mut store) };
        let avail = (store.max(0) as usize).saturating_sub(p as usize);
        let n = (count as usize * size).min(avail) / size * size;
        self.read.fill(0);
        // SAFETY: `read` holds n bytes.
        unsafe { glGetBufferSubData(gl::ELEMENT_ARRAY_BUFFER, p as isize, n as isize, self.read.as_mut_ptr().cast()) };
        self.read[..n].chunks_exact(size).all(|b| {
            let i = match size {
                1 => b[0] as usize,
                2 => u16::from_ne_bytes([b[0], b[1]]) as usize,
                _ => u32::from_ne_bytes([b[0], b[1], b[2], b[3]]) as usize,
            };
            i < ELEMS
        })
    }

    /// Buffer name `i`: 0, one generated here, or one never generated (bound: created).
    fn buffer_name(&self, i: u32) -> u32 {
        match i {
            0 => 0,
            1..=3 => self.buffers.get(i as usize - 1).copied().unwrap_or(i),
            _ => 1000 + i,
        }
    }

    /// Framebuffer or renderbuffer name `i`: 0, one generated here, or one never generated
    /// (bound: created).
    fn fbo_name(&self, names: &[u32], i: u32) -> u32 {
        match i {
            0 => 0,
            1..=3 => names.get(i as usize - 1).copied().unwrap_or(i),
            _ => 2000 + i,
        }
    }

    /// Make one call.
    pub fn call(&mut self, c: &Call) {
        use Call::*;
        if self.avoid_known_bugs && known_bug(c) {
            return;
        }
        // SAFETY: (every unsafe call below): pointers are NULL or into this harness's buffers,
        // which are large enough for what the call reads or writes (module note).
        // SAFETY: a call of the C ABI with pointers to live locals of the sizes it reads and
        // writes.
        unsafe {
            match *c {
                Enable(x) => glEnable(x),
                Disable(x) => glDisable(x),
                BlendFunc(a, b) => glBlendFunc(a, b),
                BlendEquation(a) => glBlendEquation(a),
                BlendColor(v) => glBlendColor(v[0], v[1], v[2], v[3]),
                DepthFunc(a) => glDepthFunc(a),
                AlphaFunc(a, r) => glAlphaFunc(a, r),
                StencilFunc(f, r, m) => glStencilFunc(f, r, m),
                StencilOp(a, b, d) => glStencilOp(a, b, d),
                StencilMask(m) => glStencilMask(m),
                ColorMask(m) => glColorMask(m[0], m[1], m[2], m[3]),
                DepthMask(m) => glDepthMask(m),
                ShadeModel(m) => glShadeModel(m),
                CullFace(m) => glCullFace(m),
                FrontFace(m) => glFrontFace(m),
                PolygonMode(f, m) => glPolygonMode(f, m),
                PolygonOffset(a, b) => glPolygonOffset(a, b),
                LineWidth(w) => glLineWidth(w),
                PointSize(w) => glPointSize(w),
                Hint(t, m) => glHint(t, m),
                Fogi(p, v) => glFogi(p, v),
                Fogfv(p, v) => glFogfv(p, v.as_ptr()),
                TexParameteri(t, p, v) => glTexParameteri(t, p, v),
                TexParameterf(t, p, v) => glTexParameterf(t, p, v),
                TexEnvi(t, p, v) => glTexEnvi(t, p, v),
                TexEnvfv(t, p, v) => glTexEnvfv(t, p, v.as_ptr()),
                TexGeni(t, p, v) => glTexGeni(t, p, v),
                TexGenfv(t, p, v) => glTexGenfv(t, p, v.as_ptr()),
                Lightfv(l, p, v) => glLightfv(l, p, v.as_ptr()),
                Materialfv(f, p, v) => glMaterialfv(f, p, v.as_ptr()),
                LightModelfv(p, v) => glLightModelfv(p, v.as_ptr()),
                ColorMaterial(f, m) => glColorMaterial(f, m),
                Begin(m) => glBegin(m),
                End => glEnd(),
                Vertex2f(x, y) => glVertex2f(x, y),
                Vertex3f(x, y, z) => glVertex3f(x, y, z),
                Vertex4f(v) => glVertex4f(v[0], v[1], v[2], v[3]),
                Normal3f(x, y, z) => glNormal3f(x, y, z),
                TexCoord2f(s, t) => glTexCoord2f(s, t),
                TexCoord4f(v) => glTexCoord4f(v[0], v[1], v[2], v[3]),
                MultiTexCoord2f(u, s, t) => glMultiTexCoord2f(u, s, t),
                Color4f(v) => glColor4f(v[0], v[1], v[2], v[3]),
                Color4ub(v) => glColor4ub(v[0], v[1], v[2], v[3]),
                EdgeFlag(f) => glEdgeFlag(f),
                Rectf(v) => glRectf(v[0], v[1], v[2], v[3]),
                RasterPos3f(x, y, z) => glRasterPos3f(x, y, z),
                // ≤ 16×16 bits under any unpack setting of the table: < 1 KB.
                Bitmap(w, h, v) => {
                    if let Some(p) = self.via_buffer(gl::PIXEL_UNPACK_BUFFER_BINDING, self.pixels.as_ptr()) {
                        glBitmap(w, h, v[0], v[1], v[2], v[3], p)
                    }
                }
                EnableClientState(a) => glEnableClientState(a),
                DisableClientState(a) => glDisableClientState(a),
                VertexPointer(n, t, st) => {
                    if let Some(p) = self.via_buffer(gl::ARRAY_BUFFER_BINDING, self.arr()) {
                        glVertexPointer(n, t, st, p)
                    }
                }
                NormalPointer(t, st) => {
                    if let Some(p) = self.via_buffer(gl::ARRAY_BUFFER_BINDING, self.arr()) {
                        glNormalPointer(t, st, p)
                    }
                }
                ColorPointer(n, t, st) => {
                    if let Some(p) = self.via_buffer(gl::ARRAY_BUFFER_BINDING, self.arr()) {
                        glColorPointer(n, t, st, p)
                    }
                }
                TexCoordPointer(n, t, st) => {
                    if let Some(p) = self.via_buffer(gl::ARRAY_BUFFER_BINDING, self.arr()) {
                        glTexCoordPointer(n, t, st, p)
                    }
                }
                DrawArrays(m, first, count) => glDrawArrays(m, first, count),
                DrawElements(m, count, ty) => {
                    let p: *const c_void = match ty {
                        gl::UNSIGNED_BYTE => self.idx8.as_ptr().cast(),
                        gl::UNSIGNED_SHORT => self.idx16.as_ptr().cast(),
                        _ => self.idx32.as_ptr().cast(),
                    };
                    if let Some(p) = self.via_buffer(gl::ELEMENT_ARRAY_BUFFER_BINDING, p) {
                        if self.buffer_indices_in_range(p, count, ty) {
                            glDrawElements(m, count, ty, p)
                        }
                    }
                }
                ArrayElement(i) => glArrayElement(i),
                GenTextures(n) => {
                    let mut names = [0u32; 4];
                    glGenTextures(n, names.as_mut_ptr());
                    self.textures.extend(names.iter().take(n.max(0) as usize));
                }
                BindTexture(t, i) => glBindTexture(t, self.name(i)),
                DeleteTextures(i) => {
                    let n = [self.name(i)];
                    glDeleteTextures(1, n.as_ptr())
                }
                TexImage2D { target, level, ifmt, w, h, border, fmt, ty, null: nul } => {
                    let p = if nul { null() } else { self.pixels.as_ptr().cast() };
                    if let Some(p) = self.via_buffer(gl::PIXEL_UNPACK_BUFFER_BINDING, p) {
                        glTexImage2D(target, level, ifmt, w, h, border, fmt, ty, p)
                    }
                }
                TexSubImage2D { target, level, x, y, w, h, fmt, ty } => {
                    if let Some(p) = self.via_buffer(gl::PIXEL_UNPACK_BUFFER_BINDING, self.pixels.as_ptr().cast()) {
                        glTexSubImage2D(target, level, x, y, w, h, fmt, ty, p)
                    }
                }
                CopyTexImage2D { target, level, ifmt, x, y, w, h, border } => {
                    glCopyTexImage2D(target, level, ifmt, x, y, w, h, border)
                }
                CopyTexSubImage2D { target, level, xo, yo, x, y, w, h } => {
                    glCopyTexSubImage2D(target, level, xo, yo, x, y, w, h)
                }
                PixelStorei(p, v) => glPixelStorei(p, v),
                MatrixMode(m) => glMatrixMode(m),
                LoadIdentity => glLoadIdentity(),
                LoadMatrixf(m) => glLoadMatrixf(m.as_ptr()),
                MultMatrixf(m) => glMultMatrixf(m.as_ptr()),
                Translatef(x, y, z) => glTranslatef(x, y, z),
                Rotatef(v) => glRotatef(v[0], v[1], v[2], v[3]),
                Scalef(x, y, z) => glScalef(x, y, z),
                Frustum(v) => glFrustum(v[0] as f64, v[1] as f64, v[2] as f64, v[3] as f64, v[4] as f64, v[5] as f64),
                Ortho(v) => glOrtho(v[0] as f64, v[1] as f64, v[2] as f64, v[3] as f64, v[4] as f64, v[5] as f64),
                Viewport(x, y, w, h) => glViewport(x, y, w, h),
                Scissor(x, y, w, h) => glScissor(x, y, w, h),
                DepthRange(n, f) => glDepthRange(n as f64, f as f64),
                ClipPlane(p, v) => {
                    let d = v.map(|x| x as f64);
                    glClipPlane(p, d.as_ptr())
                }
                PushMatrix => glPushMatrix(),
                PopMatrix => glPopMatrix(),
                PushAttrib(m) => glPushAttrib(m),
                PopAttrib => glPopAttrib(),
                Clear(m) => glClear(m),
                ClearColor(v) => glClearColor(v[0], v[1], v[2], v[3]),
                ClearDepth(d) => glClearDepth(d as f64),
                ClearStencil(s) => glClearStencil(s),
                ClearAccum(v) => glClearAccum(v[0], v[1], v[2], v[3]),
                Accum(op, v) => glAccum(op, v),
                ReadPixels(x, y, w, h, f, t) => {
                    self.read.fill(0xcc);
                    if let Some(p) = self.via_buffer(gl::PIXEL_PACK_BUFFER_BINDING, self.read.as_ptr()) {
                        glReadPixels(x, y, w, h, f, t, p as *mut c_void)
                    }
                    self.out.reads.extend_from_slice(&self.read[..16 * 1024]);
                }
                GenLists(n) => {
                    glGenLists(n);
                }
                NewList(n, m) => glNewList(n, m),
                EndList => glEndList(),
                CallList(n) => {
                    if self.call_lists_left > 0 {
                        self.call_lists_left -= 1;
                        glCallList(n)
                    }
                }
                DeleteLists(n, r) => glDeleteLists(n, r),
                GetError => self.error(),
                Finish => glFinish(),
                MakeCurrent(ty) => {
                    let ok = OSMesaMakeCurrent(self.ctx, self.color.as_mut_ptr().cast(), ty, W, H);
                    assert_eq!(ok, 1, "OSMesaMakeCurrent({ty:#x})");
                }
                GenBuffers(n) => {
                    let mut names = [0u32; 4];
                    glGenBuffers(n, names.as_mut_ptr());
                    self.buffers.extend(names.iter().take(n.max(0) as usize));
                }
                BindBuffer(t, i) => glBindBuffer(t, self.buffer_name(i)),
                DeleteBuffers(i) => {
                    let n = [self.buffer_name(i)];
                    glDeleteBuffers(1, n.as_ptr())
                }
                // `size` ≤ PIX: the source holds that many bytes.
                BufferData(t, size, nul, usage) => {
                    let p = if nul { null() } else { self.pixels.as_ptr().cast() };
                    glBufferData(t, size, p, usage)
                }
                BufferSubData(t, off, size) => glBufferSubData(t, off, size, self.pixels.as_ptr().cast()),
                GetBufferSubData(t, off, size) => {
                    self.read.fill(0xcc);
                    glGetBufferSubData(t, off, size, self.read.as_mut_ptr().cast());
                    self.out.reads.extend_from_slice(&self.read[..512]);
                }
                MapBuffer(t, access) => {
                    let p = glMapBuffer(t, access) as *mut u8;
                    let mut size: i32 = -1;
                    glGetBufferParameteriv(t, gl::BUFFER_SIZE, &mut size);
                    if !p.is_null() && size > 0 {
                        // The whole store is mapped; write a pattern over it as an
                        // application would (read-only maps too: GL gives no error).
                        for i in 0..size as usize {
                            p.add(i).write((i * 7) as u8);
                        }
                    }
                }
                UnmapBuffer(t) => {
                    glUnmapBuffer(t);
                }
                GetBufferParameteriv(t, pname) => {
                    let mut v: i32 = 0x5555;
                    glGetBufferParameteriv(t, pname, &mut v);
                    self.out.reads.extend_from_slice(&v.to_le_bytes());
                }
                SetOffset(i) => self.offset = BUFFER_OFFSETS[i as usize],
                SecondaryColor3f(v) => glSecondaryColor3f(v[0], v[1], v[2]),
                SecondaryColor3ub(v) => glSecondaryColor3ub(v[0], v[1], v[2]),
                FogCoordf(f) => glFogCoordf(f),
                SecondaryColorPointer(n, t, st) => {
                    if let Some(p) = self.via_buffer(gl::ARRAY_BUFFER_BINDING, self.arr()) {
                        glSecondaryColorPointer(n, t, st, p)
                    }
                }
                FogCoordPointer(t, st) => {
                    if let Some(p) = self.via_buffer(gl::ARRAY_BUFFER_BINDING, self.arr()) {
                        glFogCoordPointer(t, st, p)
                    }
                }
                GenQueries(n) => {
                    let mut ids = [0u32; 3];
                    glGenQueries(n, if n > 3 { null_mut() } else { ids.as_mut_ptr() });
                }
                DeleteQueries(id) => glDeleteQueries(1, &id),
                BeginQuery(t, id) => glBeginQuery(t, id),
                EndQuery(t) => glEndQuery(t),
                GetQueryiv(t, p) => {
                    let mut v = 0;
                    glGetQueryiv(t, p, &mut v);
                }
                PointParameterf(p, v) => glPointParameterf(p, v),
                PointParameterfv(p, v) => glPointParameterfv(p, v.as_ptr()),
                GetQueryObjectuiv(id, p) => {
                    let mut v = 0;
                    glGetQueryObjectuiv(id, p, &mut v);
                }
                GenFramebuffers(n) => {
                    let mut names = [0u32; 4];
                    glGenFramebuffers(n, names.as_mut_ptr());
                    self.framebuffers.extend(names.iter().take(n.max(0) as usize));
                }
                GenRenderbuffers(n) => {
                    let mut names = [0u32; 4];
                    glGenRenderbuffers(n, names.as_mut_ptr());
                    self.renderbuffers.extend(names.iter().take(n.max(0) as usize));
                }
                BindFramebuffer(t, i) => glBindFramebuffer(t, self.fbo_name(&self.framebuffers, i)),
                BindRenderbuffer(t, i) => glBindRenderbuffer(t, self.fbo_name(&self.renderbuffers, i)),
                DeleteFramebuffers(i) => {
                    let n = [self.fbo_name(&self.framebuffers, i)];
                    glDeleteFramebuffers(1, n.as_ptr())
                }
                DeleteRenderbuffers(i) => {
                    let n = [self.fbo_name(&self.renderbuffers, i)];
                    glDeleteRenderbuffers(1, n.as_ptr())
                }
                RenderbufferStorage(t, samples, f, w, h) => glRenderbufferStorageMultisample(t, samples, f, w, h),
                FramebufferRenderbuffer(t, a, rt, i) => glFramebufferRenderbuffer(t, a, rt, self.fbo_name(&self.renderbuffers, i)),
                FramebufferTexture2D(t, a, tt, i, level) => glFramebufferTexture2D(t, a, tt, self.name(i), level),
                CheckFramebufferStatus(t) => {
                    let v = glCheckFramebufferStatus(t);
                    self.out.reads.extend_from_slice(&v.to_le_bytes());
                }
                GetFramebufferAttachmentParameteriv(t, a, p) => {
                    let mut v: i32 = 0x5555;
                    glGetFramebufferAttachmentParameteriv(t, a, p, &mut v);
                    self.out.reads.extend_from_slice(&v.to_le_bytes());
                }
                GetRenderbufferParameteriv(p) => {
                    let mut v: i32 = 0x5555;
                    glGetRenderbufferParameteriv(gl::RENDERBUFFER, p, &mut v);
                    self.out.reads.extend_from_slice(&v.to_le_bytes());
                }
                BlitFramebuffer(r, mask, filter) => glBlitFramebuffer(r[0], r[1], r[2], r[3], r[4], r[5], r[6], r[7], mask, filter),
                GenerateMipmap(t) => glGenerateMipmap(t),
                // n ≤ 3 < the 4 entries of `bufs` (the enclosing unsafe block's contract).
                DrawBuffers(n, bufs, arb) => {
                    if arb {
                        glDrawBuffersARB(n, bufs.as_ptr())
                    } else {
                        glDrawBuffers(n, bufs.as_ptr())
                    }
                }
            }
        }
    }

    /// Texture name `i`: 0, one generated here, or one never generated.
    fn name(&self, i: u32) -> u32 {
        match i {
            0 => 0,
            1..=4 => self.textures.get(i as usize - 1).copied().unwrap_or(i),
            _ => 1000 + i,
        }
    }

    /// glFinish, the final glGetError pair, then destroy the context.
    pub fn finish(mut self) -> Outcome {
        glFinish();
        self.error();
        self.out.after = glGetError();
        OSMesaDestroyContext(self.ctx);
        self.ctx = null_mut();
        self.out.color = std::mem::take(&mut self.color);
        std::mem::replace(&mut self.out, Outcome { color: Vec::new(), reads: Vec::new(), errors: Vec::new(), bad_error: None, after: 0 })
    }
}

impl Drop for Harness {
    fn drop(&mut self) {
        if !self.ctx.is_null() {
            OSMesaDestroyContext(self.ctx);
        }
    }
}
