//! glBegin / glEnd and the vertex commands between them (§2.6).
//! A glVertex call captures the current attributes into a [`VertexIn`]; glEnd hands the
//! batch to `draw_batch`.

use super::{Primitive, VertexIn};
use crate::context::Context;
use crate::error::{ErrorCode, GlResult};
use crate::gl_enums as gl;
use crate::state::MAX_TEXTURE_UNITS;

#[derive(Default)]
pub struct Assembler {
    pub mode: Option<Primitive>,
    pub verts: Vec<VertexIn>,
    /// Set while glDrawElements draws: Mesa splits indexed quads differently (draw.rs).
    pub indexed: bool,
}

impl Assembler {
    pub fn active(&self) -> bool {
        self.mode.is_some()
    }
}

impl Context {
    /// The current attributes with position `pos`.
    pub(crate) fn current_vertex(&self, pos: [f32; 4]) -> VertexIn {
        let c = &self.st.current;
        let [r, g, b, _] = c.secondary;
        VertexIn { pos, normal: c.normal, color: c.color, tex: c.tex, edge: c.edge_flag, secondary: [r, g, b], fog: c.fog_coord }
    }

    pub(crate) fn begin(&mut self, mode: u32) -> GlResult {
        if self.asm.active() {
            return Err(ErrorCode::InvalidOperation);
        }
        let p = Primitive::from_gl(mode).ok_or(ErrorCode::InvalidEnum)?;
        // An incomplete framebuffer object: the error at glBegin, no primitive begins (§4.4.4.4).
        self.check_draw_framebuffer()?;
        self.asm.mode = Some(p);
        self.asm.verts.clear();
        Ok(())
    }

    pub(crate) fn end(&mut self) -> GlResult {
        let Some(mode) = self.asm.mode.take() else { return Err(ErrorCode::InvalidOperation) };
        let verts = std::mem::take(&mut self.asm.verts);
        self.draw_batch(mode, &verts);
        self.asm.verts = verts;
        self.update_color_material();
        self.asm.verts.clear();
        Ok(())
    }

    pub(crate) fn vertex(&mut self, pos: [f32; 4]) {
        // Outside glBegin/glEnd a vertex has no effect (§2.6.3).
        if self.asm.active() {
            let v = self.current_vertex(pos);
            self.asm.verts.push(v);
        }
    }

    pub(crate) fn color(&mut self, c: [f32; 4]) -> GlResult {
        self.st.current.color = c;
        if !self.in_begin() {
            self.update_color_material();
        }
        Ok(())
    }

    pub(crate) fn tex_coord(&mut self, unit: u32, t: [f32; 4]) -> GlResult {
        let u = unit.wrapping_sub(gl::TEXTURE0) as usize;
        if u >= MAX_TEXTURE_UNITS {
            return Err(ErrorCode::InvalidEnum);
        }
        self.st.current.tex[u] = t;
        Ok(())
    }

    /// glRect: a polygon (x1,y1) (x2,y1) (x2,y2) (x1,y2) at z = 0 (§2.10).
    pub(crate) fn rect(&mut self, r: [f32; 4]) -> GlResult {
        self.check_draw_framebuffer()?;
        let [x1, y1, x2, y2] = r;
        let verts: Vec<VertexIn> = [[x1, y1], [x2, y1], [x2, y2], [x1, y2]]
            .iter()
            .map(|&[x, y]| self.current_vertex([x, y, 0.0, 1.0]))
            .collect();
        self.draw_batch(Primitive::Polygon, &verts);
        Ok(())
    }
}
