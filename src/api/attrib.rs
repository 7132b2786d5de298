//! glPushAttrib / glPopAttrib, glPushClientAttrib / glPopClientAttrib (§6.1.14, Table 6.2–6.45).
//!
//! A push saves the whole state (a few KB; cheaper than tracking groups) with its mask;
//! a pop writes back only the groups in the mask, including the enables each group owns.

use crate::context::Context;
use crate::error::{ErrorCode, GlResult};
use crate::gl_enums as gl;
use crate::state::{ClientState, Enables, State};
use crate::state::dirty::Dirty;

/// GL_MAX_ATTRIB_STACK_DEPTH and GL_MAX_CLIENT_ATTRIB_STACK_DEPTH.
pub const MAX_ATTRIB_STACK_DEPTH: usize = 16;

pub struct SavedAttrib {
    mask: u32,
    st: Box<State>,
    /// GL_TEXTURE_BIT: the parameters of every bound texture object, by (target, name).
    textures: Vec<(crate::texture::Target, u32, crate::texture::Params)>,
}

pub struct SavedClientAttrib {
    mask: u32,
    client: Box<ClientState>,
}

/// Copy the enables of the groups in `mask` from `saved` into `cur`.
fn restore_enables(mask: u32, cur: &mut Enables, saved: &Enables) {
    if mask & gl::ENABLE_BIT != 0 {
        *cur = *saved;
        return;
    }
    if mask & gl::POLYGON_BIT != 0 {
        cur.cull_face = saved.cull_face;
        cur.polygon_offset_fill = saved.polygon_offset_fill;
        cur.polygon_offset_line = saved.polygon_offset_line;
        cur.polygon_offset_point = saved.polygon_offset_point;
    }
    if mask & gl::LIGHTING_BIT != 0 {
        cur.lighting = saved.lighting;
        cur.light = saved.light;
        cur.color_material = saved.color_material;
    }
    if mask & gl::LINE_BIT != 0 {
        cur.line_stipple = saved.line_stipple;
    }
    if mask & gl::POINT_BIT != 0 {
        // Table 6.12: POINT_SPRITE's attribute group is point/enable.
        cur.point_sprite = saved.point_sprite;
    }
    if mask & gl::FOG_BIT != 0 {
        // Table 6.11: COLOR_SUM's attribute group is fog/enable.
        cur.fog = saved.fog;
        cur.color_sum = saved.color_sum;
    }
    if mask & gl::DEPTH_BUFFER_BIT != 0 {
        cur.depth_test = saved.depth_test;
    }
    if mask & gl::STENCIL_BUFFER_BIT != 0 {
        cur.stencil_test = saved.stencil_test;
    }
    if mask & gl::COLOR_BUFFER_BIT != 0 {
        cur.alpha_test = saved.alpha_test;
        cur.blend = saved.blend;
        cur.dither = saved.dither;
        cur.color_logic_op = saved.color_logic_op;
        cur.index_logic_op = saved.index_logic_op;
    }
    if mask & gl::TRANSFORM_BIT != 0 {
        cur.clip_plane = saved.clip_plane;
        cur.normalize = saved.normalize;
        cur.rescale_normal = saved.rescale_normal;
    }
    if mask & gl::SCISSOR_BIT != 0 {
        cur.scissor_test = saved.scissor_test;
    }
    if mask & gl::TEXTURE_BIT != 0 {
        cur.tex = saved.tex;
    }
    if mask & gl::MULTISAMPLE_BIT != 0 {
        cur.multisample = saved.multisample;
        cur.sample_alpha_to_coverage = saved.sample_alpha_to_coverage;
        cur.sample_alpha_to_one = saved.sample_alpha_to_one;
        cur.sample_coverage = saved.sample_coverage;
    }
    if mask & gl::EVAL_BIT != 0 {
        cur.auto_normal = saved.auto_normal;
    }
}

fn restore(mask: u32, cur: &mut State, s: State) {
    restore_enables(mask, &mut cur.enables, &s.enables);
    let on = |bit: u32| mask & bit != 0;
    if on(gl::CURRENT_BIT) {
        cur.current = s.current;
    }
    if on(gl::POINT_BIT) {
        cur.point = s.point;
    }
    if on(gl::LINE_BIT) {
        cur.line = s.line;
    }
    if on(gl::POLYGON_BIT) {
        cur.polygon = s.polygon;
    }
    if on(gl::LIGHTING_BIT) {
        cur.lighting = s.lighting;
    }
    if on(gl::FOG_BIT) {
        cur.fog = s.fog;
    }
    if on(gl::DEPTH_BUFFER_BIT) {
        cur.depth = s.depth;
    }
    if on(gl::STENCIL_BUFFER_BIT) {
        cur.stencil = s.stencil;
    }
    if on(gl::COLOR_BUFFER_BIT) {
        cur.color = s.color;
    }
    if on(gl::TRANSFORM_BIT) {
        cur.transform = s.transform;
    }
    if on(gl::VIEWPORT_BIT) {
        cur.viewport = s.viewport;
    }
    if on(gl::SCISSOR_BIT) {
        cur.scissor = s.scissor;
    }
    if on(gl::HINT_BIT) {
        cur.hint = s.hint;
    }
    if on(gl::ACCUM_BUFFER_BIT) {
        cur.accum_clear = s.accum_clear;
    }
    if on(gl::LIST_BIT) {
        cur.list_base = s.list_base;
    }
    if on(gl::TEXTURE_BIT) {
        cur.active_texture = s.active_texture;
        // Every unit's environment and texgen (Tables 6.27, 6.29); the TEXTURE_xD and
        // TEXTURE_GEN_x enables are restored with the enables above.
        for (c, saved) in cur.texunits.iter_mut().zip(&s.texunits) {
            c.env = saved.env.clone();
            c.gen = saved.gen.clone();
            // The bound texture names (the objects' parameters: `restore_texture_params`).
            c.bound = saved.bound;
        }
    }
}

impl Context {
    /// The parameters of the objects bound on every unit and target (glPushAttrib's
    /// TEXTURE_BIT saves them, §6.1.14 / Table 6.24).
    fn saved_texture_params(&self) -> Vec<(crate::texture::Target, u32, crate::texture::Params)> {
        let mut v = Vec::new();
        for u in &self.st.texunits {
            for t in crate::texture::Target::ALL {
                let name = u.bound[t.index()];
                if let Some(o) = self.textures.get(name, t) {
                    if !v.iter().any(|(t2, n2, _)| *t2 == t && *n2 == name) {
                        v.push((t, name, o.params.clone()));
                    }
                }
            }
        }
        v
    }

    /// Put saved parameters back on the objects that still exist. A restored binding whose
    /// object was deleted meanwhile binds a fresh object of that name (as glBindTexture
    /// would), or the default object if the name now has another target.
    fn restore_texture_params(&mut self, saved: &[(crate::texture::Target, u32, crate::texture::Params)]) {
        for (t, name, p) in saved {
            if let Some(o) = self.textures.get_mut(*name, *t) {
                o.params = p.clone();
            }
        }
        for u in self.st.texunits.iter_mut() {
            for t in crate::texture::Target::ALL {
                let b = &mut u.bound[t.index()];
                if self.textures.get(*b, t).is_none() && self.textures.bind(*b, t).is_err() {
                    *b = 0;
                }
            }
        }
    }

    pub(crate) fn push_attrib(&mut self, mask: u32) -> GlResult {
        if self.attrib_stack.len() >= MAX_ATTRIB_STACK_DEPTH {
            return Err(ErrorCode::StackOverflow);
        }
        let textures = if mask & gl::TEXTURE_BIT != 0 { self.saved_texture_params() } else { Vec::new() };
        self.attrib_stack.push(SavedAttrib { mask, st: Box::new(self.st.clone()), textures });
        Ok(())
    }

    pub(crate) fn pop_attrib(&mut self) -> GlResult {
        let saved = self.attrib_stack.pop().ok_or(ErrorCode::StackUnderflow)?;
        let buffers_before = (self.st.color.draw_buffer, self.st.color.read_buffer);
        restore(saved.mask, &mut self.st, *saved.st);
        if saved.mask & gl::COLOR_BUFFER_BIT != 0 {
            self.restore_fb_buffers(buffers_before);
        }
        self.restore_texture_params(&saved.textures);
        self.touch(Dirty::ALL);
        Ok(())
    }

    /// The draw and read buffers glPopAttrib restored apply to the bound framebuffers as
    /// glDrawBuffer / glReadBuffer would (DRAW_BUFFER belongs to the framebuffer, §4.2.1);
    /// one the bound framebuffer cannot take (FRONT for a framebuffer object, an attachment
    /// for the window) leaves that buffer as it was, without an error.
    fn restore_fb_buffers(&mut self, (draw, read): (u32, u32)) {
        let (d, r) = (self.st.color.draw_buffer, self.st.color.read_buffer);
        self.st.color.set_draw_buffer(draw);
        self.st.color.set_read_buffer(read);
        let window_ok = |b: u32| crate::api::misc::check_buffer(b).is_ok();
        if d != draw && (if self.fbo.table.draw == 0 { window_ok(d) } else { self.fbo_draw_buffer(d).is_ok() }) {
            self.st.color.set_draw_buffer(d);
        }
        if r != read && (if self.fbo.table.read == 0 { window_ok(r) && r != gl::NONE } else { self.fbo_read_buffer(r).is_ok() }) {
            self.st.color.set_read_buffer(r);
        }
    }

    /// glPushClientAttrib.
    pub fn push_client_attrib(&mut self, mask: u32) {
        if self.in_begin() {
            return self.record(ErrorCode::InvalidOperation);
        }
        if self.client_attrib_stack.len() >= MAX_ATTRIB_STACK_DEPTH {
            return self.record(ErrorCode::StackOverflow);
        }
        self.client_attrib_stack.push(SavedClientAttrib { mask, client: Box::new(self.client.clone()) });
    }

    /// glPopClientAttrib.
    pub fn pop_client_attrib(&mut self) {
        if self.in_begin() {
            return self.record(ErrorCode::InvalidOperation);
        }
        let Some(saved) = self.client_attrib_stack.pop() else {
            return self.record(ErrorCode::StackUnderflow);
        };
        let c = *saved.client;
        if saved.mask & gl::CLIENT_PIXEL_STORE_BIT != 0 {
            self.client.pixel = c.pixel;
        }
        if saved.mask & gl::CLIENT_VERTEX_ARRAY_BIT != 0 {
            self.client.arrays = c.arrays;
        }
        self.drop_stale_buffer_bindings();
    }
}

#[cfg(test)]
mod tests {
    use crate::{Cmd, Context, ContextConfig};
    use crate::gl_enums as gl;

    #[test]
    fn pop_restores_only_the_pushed_groups() {
        let mut c = Context::new(ContextConfig::default(), 4, 4);
        c.submit(Cmd::Enable(gl::DEPTH_TEST));
        c.submit(Cmd::PushAttrib(gl::DEPTH_BUFFER_BIT));
        c.submit(Cmd::Disable(gl::DEPTH_TEST));
        c.submit(Cmd::Enable(gl::BLEND));
        c.submit(Cmd::PopAttrib);
        assert!(c.is_enabled(gl::DEPTH_TEST));
        assert!(c.is_enabled(gl::BLEND), "BLEND is not in DEPTH_BUFFER_BIT");
        assert_eq!(c.get_error(), gl::NO_ERROR);
        c.submit(Cmd::PopAttrib);
        assert_eq!(c.get_error(), gl::STACK_UNDERFLOW);
    }

    #[test]
    fn push_overflows_at_the_limit() {
        let mut c = Context::new(ContextConfig::default(), 4, 4);
        for _ in 0..super::MAX_ATTRIB_STACK_DEPTH {
            c.submit(Cmd::PushAttrib(gl::ALL_ATTRIB_BITS));
        }
        assert_eq!(c.get_error(), gl::NO_ERROR);
        c.submit(Cmd::PushAttrib(gl::ALL_ATTRIB_BITS));
        assert_eq!(c.get_error(), gl::STACK_OVERFLOW);
    }
}
