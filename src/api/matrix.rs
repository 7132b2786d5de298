//! Matrix commands (§2.11.2): mode, load, multiply, the stacks.

use crate::context::Context;
use crate::error::{ErrorCode, GlResult};
use crate::gl_enums as gl;
use crate::matrix::{self, Stack};
use crate::state::transform::MatrixMode;
use glam::{Mat4, Vec3};
use crate::state::dirty::Dirty;

impl Context {
    fn current_stack(&mut self) -> &mut Stack {
        match self.st.transform.matrix_mode {
            MatrixMode::ModelView => &mut self.mats.modelview,
            MatrixMode::Projection => &mut self.mats.projection,
            MatrixMode::Texture => &mut self.mats.texture[self.st.active_texture],
        }
    }

    fn change_top(&mut self, f: impl FnOnce(&mut Mat4)) -> GlResult {
        f(self.current_stack().top_mut());
        self.touch(Dirty::MATRICES);
        Ok(())
    }

    pub(crate) fn matrix_mode(&mut self, mode: u32) -> GlResult {
        self.st.transform.matrix_mode = match mode {
            gl::MODELVIEW => MatrixMode::ModelView,
            gl::PROJECTION => MatrixMode::Projection,
            gl::TEXTURE => MatrixMode::Texture,
            _ => return Err(ErrorCode::InvalidEnum),
        };
        Ok(())
    }

    pub(crate) fn load_identity(&mut self) -> GlResult {
        self.change_top(|m| *m = Mat4::IDENTITY)
    }

    pub(crate) fn load_matrix(&mut self, m: [f32; 16]) -> GlResult {
        self.change_top(|t| *t = Mat4::from_cols_array(&m))
    }

    pub(crate) fn mult_matrix(&mut self, m: [f32; 16]) -> GlResult {
        self.change_top(|t| *t *= Mat4::from_cols_array(&m))
    }

    pub(crate) fn translate(&mut self, v: [f32; 3]) -> GlResult {
        self.change_top(|t| *t *= Mat4::from_translation(Vec3::from_array(v)))
    }

    pub(crate) fn scale(&mut self, v: [f32; 3]) -> GlResult {
        self.change_top(|t| *t *= Mat4::from_scale(Vec3::from_array(v)))
    }

    pub(crate) fn rotate(&mut self, angle: f32, v: [f32; 3]) -> GlResult {
        let r = matrix::rotate(angle, v[0], v[1], v[2]);
        self.change_top(|t| *t *= r)
    }

    pub(crate) fn frustum(&mut self, p: [f64; 6]) -> GlResult {
        let m = matrix::frustum(p[0], p[1], p[2], p[3], p[4], p[5]).ok_or(ErrorCode::InvalidValue)?;
        self.change_top(|t| *t *= m)
    }

    pub(crate) fn ortho(&mut self, p: [f64; 6]) -> GlResult {
        let m = matrix::ortho(p[0], p[1], p[2], p[3], p[4], p[5]).ok_or(ErrorCode::InvalidValue)?;
        self.change_top(|t| *t *= m)
    }

    pub(crate) fn push_matrix(&mut self) -> GlResult {
        let s = self.current_stack();
        if s.depth() >= s.max {
            return Err(ErrorCode::StackOverflow);
        }
        let top = *s.top();
        s.items.push(top);
        Ok(())
    }

    pub(crate) fn pop_matrix(&mut self) -> GlResult {
        let s = self.current_stack();
        if s.depth() <= 1 {
            return Err(ErrorCode::StackUnderflow);
        }
        s.items.pop();
        self.touch(Dirty::MATRICES);
        Ok(())
    }

    /// The modelview matrix on top of its stack.
    pub fn modelview(&self) -> &Mat4 {
        self.mats.modelview.top()
    }

    /// The projection matrix on top of its stack.
    pub fn projection(&self) -> &Mat4 {
        self.mats.projection.top()
    }
}
