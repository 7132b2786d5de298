//! The typed calls of client vertex arrays and framebuffer objects: arrays are given as
//! slices for the one draw that reads them (so nothing keeps a pointer), framebuffer and
//! renderbuffer names as GL's `u32`.

use super::enums::*;
use super::Gl;
use crate::error::{ErrorCode, GlError};
use crate::gl_enums as gl;
use crate::raw::{ArrayKind, ArraySlices, Indices};
use crate::state::MAX_TEXTURE_UNITS;

/// The arrays of one draw: float components, tightly packed (`size` per vertex).
#[derive(Clone, Copy, Debug, Default)]
pub struct Arrays<'a> {
    /// Positions, `vertex_size` (2, 3 or 4) floats per vertex.
    pub vertex: &'a [f32],
    /// Components per position (2, 3 or 4).
    pub vertex_size: i32,
    /// Normals, three floats per vertex.
    pub normal: Option<&'a [f32]>,
    /// Colours, four floats per vertex (RGBA).
    pub color: Option<&'a [f32]>,
    /// Texture coordinates per unit, two floats (s, t) per vertex.
    pub tex_coord: [Option<&'a [f32]>; MAX_TEXTURE_UNITS],
}

/// A float slice's bytes.
fn bytes(v: &[f32]) -> &[u8] {
    // SAFETY: f32 has no padding and every byte pattern is a valid u8; the length is the
    // slice's size in bytes and u8's alignment is 1, so the view stays inside `v`.
    unsafe { std::slice::from_raw_parts(v.as_ptr().cast::<u8>(), std::mem::size_of_val(v)) }
}

impl Gl {
    /// Point the client arrays at `a` (float, tightly packed) with exactly its arrays
    /// enabled; the vertices it holds, or an error when a given array is shorter.
    fn set_arrays<'a>(&mut self, a: &Arrays<'a>, call: &'static str) -> Result<(ArraySlices<'a>, usize), GlError> {
        let bad = GlError { code: ErrorCode::InvalidValue, call };
        if !(2..=4).contains(&a.vertex_size) {
            return Err(bad);
        }
        let n = a.vertex.len() / a.vertex_size as usize;
        // A bound array buffer would make the pointers offsets into it: the slices are the data.
        self.ctx.bind_buffer(gl::ARRAY_BUFFER, 0);
        let mut s = ArraySlices::default();
        let mut set = |gl: &mut Gl, kind: ArrayKind, cap: u32, unit: Option<u32>, data: Option<&'a [f32]>, size: i32| -> Result<(), GlError> {
            if let Some(u) = unit {
                gl.ctx.client_active_texture(gl::TEXTURE0 + u);
            }
            match data {
                Some(d) if d.len() < n * size as usize => Err(bad),
                Some(d) => {
                    gl.ctx.set_client_state(cap, true);
                    gl.ctx.array_pointer(kind, size, gl::FLOAT, 0, 0);
                    s = s.set(kind, bytes(d));
                    Ok(())
                }
                None => {
                    gl.ctx.set_client_state(cap, false);
                    Ok(())
                }
            }
        };
        set(self, ArrayKind::Vertex, gl::VERTEX_ARRAY, None, Some(a.vertex), a.vertex_size)?;
        set(self, ArrayKind::Normal, gl::NORMAL_ARRAY, None, a.normal, 3)?;
        set(self, ArrayKind::Color, gl::COLOR_ARRAY, None, a.color, 4)?;
        for (u, t) in a.tex_coord.iter().enumerate() {
            set(self, ArrayKind::Tex(u), gl::TEXTURE_COORD_ARRAY, Some(u as u32), *t, 2)?;
        }
        self.ctx.client_active_texture(gl::TEXTURE0);
        for cap in [gl::EDGE_FLAG_ARRAY, gl::SECONDARY_COLOR_ARRAY, gl::FOG_COORD_ARRAY] {
            self.ctx.set_client_state(cap, false);
        }
        self.check(call)?;
        Ok((s, n))
    }

    /// Draw vertices `first .. first + count` of `arrays` (glDrawArrays with exactly the
    /// arrays given enabled; GL_INVALID_VALUE if they hold fewer vertices). The client
    /// arrays are left pointing nowhere useful and the ARRAY_BUFFER binding at 0.
    ///
    /// `glDrawArrays`; its errors are returned.
    pub fn draw_arrays(&mut self, mode: Primitive, first: usize, count: usize, arrays: &Arrays) -> Result<(), GlError> {
        let (s, n) = self.set_arrays(arrays, "glDrawArrays")?;
        if first.checked_add(count).is_none_or(|end| end > n) {
            return Err(GlError { code: ErrorCode::InvalidValue, call: "glDrawArrays" });
        }
        let (Ok(first), Ok(count)) = (i32::try_from(first), i32::try_from(count)) else {
            return Err(GlError { code: ErrorCode::InvalidValue, call: "glDrawArrays" });
        };
        self.ctx.draw_arrays(mode.into(), first, count, &s);
        self.check("glDrawArrays")
    }

    /// Draw the vertices of `arrays` that `indices` name (glDrawElements with UNSIGNED_INT
    /// indices from client memory; GL_INVALID_VALUE for an index past the arrays). The
    /// ARRAY_BUFFER and ELEMENT_ARRAY_BUFFER bindings are left at 0.
    ///
    /// `glDrawElements`; its errors are returned.
    pub fn draw_elements(&mut self, mode: Primitive, indices: &[u32], arrays: &Arrays) -> Result<(), GlError> {
        let (s, n) = self.set_arrays(arrays, "glDrawElements")?;
        if indices.iter().any(|&i| i as usize >= n) {
            return Err(GlError { code: ErrorCode::InvalidValue, call: "glDrawElements" });
        }
        let Ok(count) = i32::try_from(indices.len()) else {
            return Err(GlError { code: ErrorCode::InvalidValue, call: "glDrawElements" });
        };
        let idx: Vec<u8> = indices.iter().flat_map(|i| i.to_ne_bytes()).collect();
        // A bound element array buffer would take the indices as an offset: unbind it.
        self.ctx.bind_buffer(gl::ELEMENT_ARRAY_BUFFER, 0);
        self.ctx.draw_elements(mode.into(), count, gl::UNSIGNED_INT, Indices::Client(&idx), &s);
        self.check("glDrawElements")
    }

    /// `n` unused framebuffer object names.
    ///
    /// `glGenFramebuffers`; its errors are returned.
    pub fn gen_framebuffers(&mut self, n: usize) -> Result<Vec<u32>, GlError> {
        let mut names = vec![0; n];
        self.ctx.gen_framebuffers(i32::try_from(n).unwrap_or(i32::MAX), &mut names);
        self.check("glGenFramebuffers").map(|_| names)
    }

    /// Bind framebuffer `name` (0: the window) to `target`.
    ///
    /// `glBindFramebuffer`; its errors are returned.
    pub fn bind_framebuffer(&mut self, target: FramebufferTarget, name: u32) -> Result<(), GlError> {
        self.ctx.bind_framebuffer(target.into(), name);
        self.check("glBindFramebuffer")
    }

    /// Attach level `level` of a 2D texture or cube face `texture` (0: detach) to
    /// `attachment` of the framebuffer bound to `target`.
    ///
    /// `glFramebufferTexture2D`; its errors are returned.
    pub fn framebuffer_texture_2d(&mut self, target: FramebufferTarget, attachment: Attachment, tex_target: ImageTarget, texture: u32, level: i32) -> Result<(), GlError> {
        self.ctx.framebuffer_texture(2, target.into(), attachment.into(), tex_target.into(), texture, level);
        self.check("glFramebufferTexture2D")
    }

    /// `n` unused renderbuffer names.
    ///
    /// `glGenRenderbuffers`; its errors are returned.
    pub fn gen_renderbuffers(&mut self, n: usize) -> Result<Vec<u32>, GlError> {
        let mut names = vec![0; n];
        self.ctx.gen_renderbuffers(i32::try_from(n).unwrap_or(i32::MAX), &mut names);
        self.check("glGenRenderbuffers").map(|_| names)
    }

    /// Bind renderbuffer `name` (0: none).
    ///
    /// `glBindRenderbuffer`; its errors are returned.
    pub fn bind_renderbuffer(&mut self, name: u32) -> Result<(), GlError> {
        self.ctx.bind_renderbuffer(gl::RENDERBUFFER, name);
        self.check("glBindRenderbuffer")
    }

    /// Storage for the bound renderbuffer: `samples` 0 for a single-sample one.
    ///
    /// `glRenderbufferStorageMultisample`; its errors are returned.
    pub fn renderbuffer_storage(&mut self, samples: i32, format: RenderbufferFormat, width: i32, height: i32) -> Result<(), GlError> {
        self.ctx.renderbuffer_storage(gl::RENDERBUFFER, samples, format.into(), width, height);
        self.check("glRenderbufferStorageMultisample")
    }

    /// Attach renderbuffer `rb` (0: detach) to `attachment` of the framebuffer bound to
    /// `target`.
    ///
    /// `glFramebufferRenderbuffer`; its errors are returned.
    pub fn framebuffer_renderbuffer(&mut self, target: FramebufferTarget, attachment: Attachment, rb: u32) -> Result<(), GlError> {
        self.ctx.framebuffer_renderbuffer(target.into(), attachment.into(), gl::RENDERBUFFER, rb);
        self.check("glFramebufferRenderbuffer")
    }

    /// The completeness of the framebuffer bound to `target` (§4.4.4.2).
    ///
    /// `glCheckFramebufferStatus`; its errors are returned.
    pub fn check_framebuffer_status(&mut self, target: FramebufferTarget) -> Result<FramebufferStatus, GlError> {
        let s = self.ctx.check_framebuffer_status(target.into());
        self.check("glCheckFramebufferStatus")?;
        FramebufferStatus::try_from(s).map_err(|code| GlError { code, call: "glCheckFramebufferStatus" })
    }

    /// Copy a rectangle (x0, y0, x1, y1) of the read framebuffer to one of the draw
    /// framebuffer, resolving multisample buffers.
    ///
    /// `glBlitFramebuffer`; its errors are returned.
    pub fn blit_framebuffer(&mut self, src: [i32; 4], dst: [i32; 4], mask: ClearMask, filter: Filter) -> Result<(), GlError> {
        self.ctx.blit_framebuffer(src, dst, mask.into(), filter.into());
        self.check("glBlitFramebuffer")
    }
}
