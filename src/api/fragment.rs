//! Fragment-operation commands (§4.1–4.2): depth, stencil, alpha test, blending, colour
//! mask, clear values, scissor, fog (§3.11), glClear, glClearAccum / glAccum, glPixelStore.
//!
//! Validation and GL errors only; the work is in `crate::fragment`.

use crate::command::P4;
use crate::context::Context;
use crate::error::{ErrorCode, GlResult};
use crate::fragment::{clear, convert};
use crate::gl_enums as gl;
use crate::state::fragment::{
    BlendEquation, BlendFactor, CompareFunc, LogicOp, FogCoordSrc, FogMode, PixelStoreParam, PixelStoreState,
    StencilOp,
};

// Clamp to [0, 1]; NaN → 0.
use crate::fragment::convert::sat01 as clamp01;
use crate::state::dirty::Dirty;

/// Which faces a glStencil*Separate call changes: (front, back).
fn faces(face: u32) -> GlResult<(bool, bool)> {
    match face {
        gl::FRONT => Ok((true, false)),
        gl::BACK => Ok((false, true)),
        gl::FRONT_AND_BACK => Ok((true, true)),
        _ => Err(ErrorCode::InvalidEnum),
    }
}

impl Context {
    pub(crate) fn depth_func(&mut self, f: u32) -> GlResult {
        let f = CompareFunc::from_gl(f).ok_or(ErrorCode::InvalidEnum)?;
        let ch = self.st.depth.func != f;
        self.st.depth.func = f;
        if ch {
            self.touch(Dirty::DEPTH_BUFFER);
        }
        Ok(())
    }

    pub(crate) fn depth_mask(&mut self, m: bool) -> GlResult {
        let ch = self.st.depth.write != m;
        self.st.depth.write = m;
        if ch {
            self.touch(Dirty::DEPTH_BUFFER);
        }
        Ok(())
    }

    pub(crate) fn clear_depth(&mut self, d: f64) -> GlResult {
        self.st.depth.clear = if d.is_nan() { 0.0 } else { d.clamp(0.0, 1.0) };
        Ok(())
    }

    pub(crate) fn stencil_func_separate(&mut self, face: u32, f: u32, r: i32, m: u32) -> GlResult {
        let (front, back) = faces(face)?;
        let func = CompareFunc::from_gl(f).ok_or(ErrorCode::InvalidEnum)?;
        // §4.1.5: ref is clamped to [0, 2^s − 1].
        let max = self.fb.stencil_max() as i32;
        let reference = r.clamp(0, max);
        for (on, st) in [(front, &mut self.st.stencil.front), (back, &mut self.st.stencil.back)] {
            if on {
                st.func = func;
                st.reference = reference;
                st.value_mask = m;
            }
        }
        self.touch(Dirty::STENCIL_BUFFER);
        Ok(())
    }

    pub(crate) fn stencil_op_separate(&mut self, face: u32, sfail: u32, dpfail: u32, dppass: u32) -> GlResult {
        let (front, back) = faces(face)?;
        let op = |e| StencilOp::from_gl(e).ok_or(ErrorCode::InvalidEnum);
        let (a, b, c) = (op(sfail)?, op(dpfail)?, op(dppass)?);
        for (on, st) in [(front, &mut self.st.stencil.front), (back, &mut self.st.stencil.back)] {
            if on {
                st.sfail = a;
                st.dpfail = b;
                st.dppass = c;
            }
        }
        self.touch(Dirty::STENCIL_BUFFER);
        Ok(())
    }

    pub(crate) fn stencil_mask_separate(&mut self, face: u32, m: u32) -> GlResult {
        let (front, back) = faces(face)?;
        if front {
            self.st.stencil.front.write_mask = m;
        }
        if back {
            self.st.stencil.back.write_mask = m;
        }
        self.touch(Dirty::STENCIL_BUFFER);
        Ok(())
    }

    pub(crate) fn clear_stencil(&mut self, s: i32) -> GlResult {
        self.st.stencil.clear = s;
        Ok(())
    }

    pub(crate) fn alpha_func(&mut self, f: u32, r: f32) -> GlResult {
        let f = CompareFunc::from_gl(f).ok_or(ErrorCode::InvalidEnum)?;
        self.st.color.alpha_func = f;
        self.st.color.alpha_ref = clamp01(r);
        self.touch(Dirty::COLOR_BUFFER);
        Ok(())
    }

    /// glBlendFunc(Separate). GL 2.1 Table 4.2: SRC_ALPHA_SATURATE is a source factor only.
    pub(crate) fn blend_func_separate(&mut self, src_rgb: u32, dst_rgb: u32, src_a: u32, dst_a: u32) -> GlResult {
        let src = |e| BlendFactor::from_gl(e).ok_or(ErrorCode::InvalidEnum);
        let dst = |e| match BlendFactor::from_gl(e) {
            Some(BlendFactor::SrcAlphaSaturate) | None => Err(ErrorCode::InvalidEnum),
            Some(f) => Ok(f),
        };
        let (a, b, c, d) = (src(src_rgb)?, dst(dst_rgb)?, src(src_a)?, dst(dst_a)?);
        let cb = &mut self.st.color;
        cb.src_rgb = a;
        cb.dst_rgb = b;
        cb.src_alpha = c;
        cb.dst_alpha = d;
        self.touch(Dirty::COLOR_BUFFER);
        Ok(())
    }

    pub(crate) fn blend_equation_separate(&mut self, rgb: u32, alpha: u32) -> GlResult {
        let e = |v| BlendEquation::from_gl(v).ok_or(ErrorCode::InvalidEnum);
        let (a, b) = (e(rgb)?, e(alpha)?);
        self.st.color.eq_rgb = a;
        self.st.color.eq_alpha = b;
        self.touch(Dirty::COLOR_BUFFER);
        Ok(())
    }

    /// glLogicOp (§4.1.10): one of the sixteen operations, else INVALID_ENUM.
    pub(crate) fn logic_op(&mut self, op: u32) -> GlResult {
        self.st.color.logic_op = LogicOp::from_gl(op).ok_or(ErrorCode::InvalidEnum)?;
        self.touch(Dirty::COLOR_BUFFER);
        Ok(())
    }

    /// glClearIndex: kept as the integer Mesa stores (truncated toward zero; the spec leaves
    /// the fixed-point form to the implementation, §4.2.3).
    pub(crate) fn clear_index(&mut self, i: f32) -> GlResult {
        self.st.color.clear_index = if i.is_finite() { (i.trunc() as i32) as f32 } else { 0.0 };
        Ok(())
    }

    /// glIndexMask.
    pub(crate) fn index_mask(&mut self, m: u32) -> GlResult {
        self.st.color.index_mask = m;
        Ok(())
    }

    /// glBlendColor: components clamped to [0, 1] (GL 2.1 §4.1.8).
    pub(crate) fn blend_color(&mut self, c: [f32; 4]) -> GlResult {
        self.st.color.blend_color = c.map(clamp01);
        self.touch(Dirty::COLOR_BUFFER);
        Ok(())
    }

    pub(crate) fn color_mask(&mut self, m: [bool; 4]) -> GlResult {
        let ch = self.st.color.color_mask != m;
        self.st.color.color_mask = m;
        if ch {
            self.touch(Dirty::COLOR_BUFFER);
        }
        Ok(())
    }

    pub(crate) fn clear_color(&mut self, c: [f32; 4]) -> GlResult {
        self.st.color.clear_color = c.map(clamp01);
        self.st.color.clear_color_unclamped = c;
        Ok(())
    }

    pub(crate) fn scissor(&mut self, x: i32, y: i32, w: i32, h: i32) -> GlResult {
        if w < 0 || h < 0 {
            return Err(ErrorCode::InvalidValue);
        }
        self.st.scissor.set_box(x, y, w, h);
        self.touch(Dirty::SCISSOR);
        Ok(())
    }

    /// glFog{f,i}[v]. Integer FOG_COLOR components map to [-1, 1] as colours do (§2.14.2);
    /// other integer parameters convert directly.
    pub(crate) fn fog(&mut self, pname: u32, p: P4) -> GlResult {
        let v = p.floats()[0];
        let f = &mut self.st.fog;
        match pname {
            gl::FOG_MODE => f.mode = FogMode::from_gl(v as u32).ok_or(ErrorCode::InvalidEnum)?,
            gl::FOG_DENSITY => {
                if v.is_nan() || v < 0.0 {
                    return Err(ErrorCode::InvalidValue);
                }
                f.density = v;
            }
            gl::FOG_START => f.start = v,
            gl::FOG_END => f.end = v,
            gl::FOG_INDEX => f.index = v,
            gl::FOG_COLOR => f.color = p.colors().map(clamp01),
            gl::FOG_COORD_SRC => {
                f.coord_src = match v as u32 {
                    gl::FOG_COORD => FogCoordSrc::FogCoord,
                    gl::FRAGMENT_DEPTH => FogCoordSrc::FragmentDepth,
                    _ => return Err(ErrorCode::InvalidEnum),
                }
            }
            _ => return Err(ErrorCode::InvalidEnum),
        }
        self.touch(Dirty::FOG);
        Ok(())
    }

    /// glClear (§4.2.3): the scissor box and the write masks apply; dithering does not.
    pub(crate) fn clear(&mut self, mask: u32) -> GlResult {
        let known = gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT | gl::STENCIL_BUFFER_BIT | gl::ACCUM_BUFFER_BIT;
        if mask & !known != 0 {
            return Err(ErrorCode::InvalidValue);
        }
        self.check_draw_framebuffer()?;
        // Nothing is written in selection mode (Mesa 22.3; `crate::select`).
        if self.selecting() {
            return Ok(());
        }
        let rect = if self.st.enables.scissor_test {
            self.st.scissor.rect()
        } else {
            crate::raster::ClipRect { x0: 0, y0: 0, x1: self.fb.width() as i32, y1: self.fb.height() as i32 }
        };
        let st = &self.st;
        let fb = &mut self.fb;
        // Colour, depth and stencil are cleared now or, when drawing is deferred, in the
        // queue's order (`fragment::deferred`); see `Context::clear_buffers`.
        let mut op = clear::ClearOp::new(rect);
        if mask & gl::COLOR_BUFFER_BIT != 0 && st.color.draws() && fb.color_format().is_wide() {
            let store = crate::framebuffer::wide::Store::new(fb.color_format(), fb.color_clamp);
            op.wide = Some((store.apply(st.color.clear_color_unclamped), st.color.color_mask));
        } else if mask & gl::COLOR_BUFFER_BIT != 0 && st.color.draws() {
            let v = crate::framebuffer::pack_rgba(convert::unorm8x4(st.color.clear_color));
            let v = fb.color_format().quantize().apply(v);
            let mut m = 0u32;
            for (i, on) in st.color.color_mask.iter().enumerate() {
                if *on {
                    m |= 0xff << (8 * i);
                }
            }
            op.color = Some((v, m));
        }
        if mask & gl::DEPTH_BUFFER_BIT != 0 && st.depth.write && fb.has_depth() {
            // Rounded to nearest like fragment depths, from the f64 (exact for 32 bits).
            let v = (st.depth.clear.clamp(0.0, 1.0) * fb.depth_max() as f64).round_ties_even() as u32;
            op.depth = Some(v);
        }
        if mask & gl::STENCIL_BUFFER_BIT != 0 && fb.has_stencil() {
            let max = fb.stencil_max();
            // Clears use the front write mask (§4.2.2).
            op.stencil = Some((st.stencil.clear as u8 & max, st.stencil.front.write_mask as u8 & max));
        }
        if mask & gl::ACCUM_BUFFER_BIT != 0 && fb.has_accum() {
            op.accum = Some(self.config.accum_mode.clear_value(st.accum_clear));
        }
        self.clear_buffers(op);
        Ok(())
    }

    /// glClearAccum: clamped to [-1, 1] when specified (§4.2.3). NaN becomes 0, or −1 in Mesa
    /// accumulation mode, as Mesa's clamp gives it (probed: glGet reads −1).
    pub(crate) fn clear_accum(&mut self, c: [f32; 4]) -> GlResult {
        let nan = if self.config.accum_mode == crate::accum::AccumMode::Mesa { -1.0 } else { 0.0 };
        self.st.accum_clear = c.map(|v| if v.is_nan() { nan } else { v.clamp(-1.0, 1.0) });
        Ok(())
    }

    /// glAccum (§4.2.4): INVALID_ENUM for an unknown op, then INVALID_OPERATION without an
    /// accumulation buffer (inside glBegin/glEnd the command table refuses it). The op runs
    /// over the scissor box when the scissor test is on; the work is in `crate::accum`.
    pub(crate) fn accum(&mut self, op: u32, value: f32) -> GlResult {
        let op = crate::accum::AccumOp::from_gl(op).ok_or(ErrorCode::InvalidEnum)?;
        self.check_draw_framebuffer()?;
        // A framebuffer object has no accumulation buffer, and the draw and read framebuffers
        // must be one (EXT_framebuffer_blit, ARB_framebuffer_object §4.2.4): INVALID_OPERATION.
        if !self.fb.has_accum() || self.fbo.table.draw != self.fbo.table.read {
            return Err(ErrorCode::InvalidOperation);
        }
        if self.selecting() {
            return Ok(());
        }
        let rect = if self.st.enables.scissor_test {
            self.st.scissor.rect()
        } else {
            crate::raster::ClipRect { x0: 0, y0: 0, x1: self.fb.width() as i32, y1: self.fb.height() as i32 }
        };
        let target = crate::accum::ReturnTarget { color_mask: self.st.color.color_mask, draws: self.st.color.draws() };
        // With deferred drawing the op joins the queue: it then runs band by band after the
        // band's earlier spans and clears, while the band is in the cache (an accumulated
        // frame's passes never leave it). Otherwise it runs now on the whole rectangle.
        if self.defers() {
            let mode = self.config.accum_mode;
            if let Some(k) = crate::accum::RowOp::new(mode, op, value, target, self.fb.color_format()) {
                self.derived.queue.record_accum(k, rect, self.fb.width(), self.fb.height());
                self.derived.queue.kick(&mut self.fb);
            }
        } else {
            crate::accum::apply(&mut self.fb, self.config.accum_mode, op, value, rect, target);
        }
        Ok(())
    }

    /// The accumulation buffer's values, four per pixel, with every deferred glAccum and
    /// clear applied (None without an accumulation buffer). For tests and tools.
    pub fn accum_buffer(&mut self) -> Option<&mut Vec<f32>> {
        self.flush_deferred();
        self.fb.accum.as_mut()
    }

    /// glPixelStore{i,f} (§3.6.1, §4.3.2): integer parameters round a float argument to the
    /// nearest integer, as Mesa does; booleans are "nonzero".
    pub fn pixel_store(&mut self, pname: u32, v: f32) {
        if self.in_begin() {
            return self.record(ErrorCode::InvalidOperation);
        }
        let Some((pack, p)) = PixelStoreState::param(pname) else {
            return self.record(ErrorCode::InvalidEnum);
        };
        let i = if v.is_nan() { 0 } else { v.round().clamp(i32::MIN as f32, i32::MAX as f32) as i32 };
        let m = if pack { &mut self.client.pixel.pack } else { &mut self.client.pixel.unpack };
        match p {
            PixelStoreParam::SwapBytes => m.swap_bytes = v != 0.0,
            PixelStoreParam::LsbFirst => m.lsb_first = v != 0.0,
            PixelStoreParam::Alignment => {
                if !matches!(i, 1 | 2 | 4 | 8) {
                    return self.record(ErrorCode::InvalidValue);
                }
                m.alignment = i;
            }
            _ if i < 0 => self.record(ErrorCode::InvalidValue),
            PixelStoreParam::RowLength => m.row_length = i,
            PixelStoreParam::ImageHeight => m.image_height = i,
            PixelStoreParam::SkipRows => m.skip_rows = i,
            PixelStoreParam::SkipPixels => m.skip_pixels = i,
            PixelStoreParam::SkipImages => m.skip_images = i,
        }
    }
}


#[cfg(test)]
mod tests {
    use crate::command::{Cmd, P4};
    use crate::context::{Context, ContextConfig};
    use crate::framebuffer::{pack_rgba, unpack_rgba};
    use crate::gl_enums as gl;
    use crate::state::fragment::{BlendFactor, CompareFunc, FogMode, StencilOp};

    fn ctx(accum: u32) -> Context {
        Context::new(ContextConfig { depth_bits: 24, stencil_bits: 8, accum_bits: accum, ..Default::default() }, 4, 4)
    }
    fn run(c: &mut Context, cmd: Cmd) -> u32 {
        c.execute(cmd);
        // The tests read `c.fb` directly: render what the command queued (clears).
        c.flush_deferred();
        c.get_error()
    }

    #[test]
    fn clear_honours_scissor_and_masks() {
        let mut c = ctx(16);
        c.fb.color.fill(pack_rgba([1, 2, 3, 4]));
        c.fb.depth.fill(7);
        c.fb.stencil.fill(0x0F);
        run(&mut c, Cmd::ClearColor([1.0, 0.5, 2.0, -1.0]));
        run(&mut c, Cmd::ColorMask([true, true, false, true]));
        run(&mut c, Cmd::ClearDepth(0.5));
        run(&mut c, Cmd::ClearStencil(0xF0));
        run(&mut c, Cmd::StencilMaskSeparate(gl::FRONT, 0x3C));
        run(&mut c, Cmd::ClearAccum([2.0, -0.5, 0.25, -3.0]));
        run(&mut c, Cmd::Scissor(1, 2, 2, 5));
        run(&mut c, Cmd::Enable(gl::SCISSOR_TEST));
        let all = gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT | gl::STENCIL_BUFFER_BIT | gl::ACCUM_BUFFER_BIT;
        assert_eq!(run(&mut c, Cmd::Clear(all)), gl::NO_ERROR);
        for y in 0..4 {
            for x in 0..4 {
                let i = c.fb.index(x, y);
                let inside = (1..3).contains(&x) && (2..4).contains(&y);
                let px = unpack_rgba(c.fb.color[i]);
                let acc = &c.fb.accum.as_ref().unwrap()[4 * i..4 * i + 4];
                if inside {
                    // 0.5·255 = 127.5 → 128; blue masked; alpha clamped to 0.
                    assert_eq!(px, [255, 128, 3, 0], "({x},{y})");
                    assert_eq!(c.fb.depth[i], 0x80_0000);
                    assert_eq!(c.fb.stencil[i], (0xF0 & 0x3C) | (0x0F & !0x3C));
                    assert_eq!(acc, &[1.0, -0.5, 0.25, -1.0]);
                } else {
                    assert_eq!(px, [1, 2, 3, 4], "({x},{y})");
                    assert_eq!((c.fb.depth[i], c.fb.stencil[i]), (7, 0x0F));
                    assert_eq!(acc, &[0.0; 4]);
                }
            }
        }
        // Depth mask off: depth untouched; scissor off: whole buffer.
        run(&mut c, Cmd::DepthMask(false));
        run(&mut c, Cmd::Disable(gl::SCISSOR_TEST));
        run(&mut c, Cmd::ClearDepth(1.0));
        run(&mut c, Cmd::Clear(gl::DEPTH_BUFFER_BIT | gl::COLOR_BUFFER_BIT));
        assert_eq!(c.fb.depth[0], 7);
        assert_eq!(unpack_rgba(c.fb.color[0]), [255, 128, 3, 0]);
        assert_eq!(run(&mut c, Cmd::Clear(0x8000_0000)), gl::INVALID_VALUE);
        // DrawBuffer(NONE): colour clears do nothing.
        run(&mut c, Cmd::DrawBuffer(gl::NONE));
        run(&mut c, Cmd::ClearColor([0.0; 4]));
        run(&mut c, Cmd::Clear(gl::COLOR_BUFFER_BIT));
        assert_eq!(unpack_rgba(c.fb.color[0]), [255, 128, 3, 0]);
    }

    #[test]
    fn validation_and_clamping() {
        let mut c = ctx(0);
        assert_eq!(run(&mut c, Cmd::DepthFunc(gl::LEQUAL)), gl::NO_ERROR);
        assert_eq!(c.st.depth.func, CompareFunc::Lequal);
        assert_eq!(run(&mut c, Cmd::DepthFunc(gl::FRONT)), gl::INVALID_ENUM);
        assert_eq!(run(&mut c, Cmd::StencilFuncSeparate(gl::BACK, gl::GREATER, 999, 0xF)), gl::NO_ERROR);
        assert_eq!((c.st.stencil.back.reference, c.st.stencil.front.reference), (255, 0));
        assert_eq!(run(&mut c, Cmd::StencilFuncSeparate(gl::LEFT, gl::GREATER, 1, 1)), gl::INVALID_ENUM);
        assert_eq!(run(&mut c, Cmd::StencilOpSeparate(gl::FRONT_AND_BACK, gl::INCR_WRAP, gl::DECR_WRAP, gl::INVERT)), gl::NO_ERROR);
        assert_eq!(c.st.stencil.back.dppass, StencilOp::Invert);
        assert_eq!(run(&mut c, Cmd::StencilOpSeparate(gl::FRONT, gl::KEEP, gl::KEEP, gl::ONE)), gl::INVALID_ENUM);
        assert_eq!(run(&mut c, Cmd::AlphaFunc(gl::GEQUAL, 1.5)), gl::NO_ERROR);
        assert_eq!(c.st.color.alpha_ref, 1.0);
        let ok = run(&mut c, Cmd::BlendFuncSeparate(gl::SRC_ALPHA_SATURATE, gl::CONSTANT_COLOR, gl::ONE, gl::ZERO));
        assert_eq!(ok, gl::NO_ERROR);
        assert_eq!(c.st.color.dst_rgb, BlendFactor::ConstantColor);
        let bad = run(&mut c, Cmd::BlendFuncSeparate(gl::ONE, gl::SRC_ALPHA_SATURATE, gl::ONE, gl::ZERO));
        assert_eq!(bad, gl::INVALID_ENUM, "SRC_ALPHA_SATURATE is a source factor only in GL 2.1");
        assert_eq!(c.st.color.src_rgb, BlendFactor::SrcAlphaSaturate, "a failed call changes nothing");
        assert_eq!(run(&mut c, Cmd::BlendEquationSeparate(gl::MIN, gl::FUNC_ADD)), gl::NO_ERROR);
        assert_eq!(run(&mut c, Cmd::BlendEquationSeparate(gl::LOGIC_OP, gl::FUNC_ADD)), gl::INVALID_ENUM);
        run(&mut c, Cmd::BlendColor([2.0, -1.0, 0.5, f32::NAN]));
        assert_eq!(c.st.color.blend_color, [1.0, 0.0, 0.5, 0.0]);
        assert_eq!(run(&mut c, Cmd::Scissor(0, 0, -1, 2)), gl::INVALID_VALUE);
        assert_eq!(run(&mut c, Cmd::Fog(gl::FOG_MODE, P4::I([gl::LINEAR as i32, 0, 0, 0]))), gl::NO_ERROR);
        assert_eq!(c.st.fog.mode, FogMode::Linear);
        assert_eq!(run(&mut c, Cmd::Fog(gl::FOG_MODE, P4::F([gl::NEVER as f32, 0.0, 0.0, 0.0]))), gl::INVALID_ENUM);
        assert_eq!(run(&mut c, Cmd::Fog(gl::FOG_DENSITY, P4::F([-1.0, 0.0, 0.0, 0.0]))), gl::INVALID_VALUE);
        assert_eq!(run(&mut c, Cmd::Fog(gl::FOG_COLOR, P4::I([i32::MAX, 0, i32::MIN, i32::MAX]))), gl::NO_ERROR);
        // Integer colours map by Table 2.9 ((2c + 1) / (2³² − 1)), then clamp to [0, 1].
        assert_eq!(c.st.fog.color, [1.0, crate::convert::int_to_float(0), 0.0, 1.0]);
        assert_eq!(run(&mut c, Cmd::Fog(gl::FOG_COORD_SRC, P4::I([gl::FOG_COORD as i32, 0, 0, 0]))), gl::NO_ERROR);
        assert_eq!(run(&mut c, Cmd::Fog(gl::LINE_WIDTH, P4::F([1.0; 4]))), gl::INVALID_ENUM);
        run(&mut c, Cmd::ClearDepth(7.0));
        assert_eq!(c.st.depth.clear, 1.0);
        c.dirty = crate::state::dirty::Dirty::NONE;
        run(&mut c, Cmd::ColorMask([false; 4]));
        assert_eq!(c.dirty, crate::state::dirty::Dirty::COLOR_BUFFER, "a state change marks its group");
    }

    #[test]
    fn accum_validation() {
        let mut c = ctx(0);
        assert_eq!(run(&mut c, Cmd::Accum(gl::LOAD, 1.0)), gl::INVALID_OPERATION, "no accumulation buffer");
        assert_eq!(run(&mut c, Cmd::Accum(gl::ONE, 1.0)), gl::INVALID_ENUM, "the op is checked first, as Mesa");
        let mut c = ctx(16);
        assert_eq!(run(&mut c, Cmd::Accum(gl::ONE, 1.0)), gl::INVALID_ENUM);
        assert_eq!(run(&mut c, Cmd::Accum(gl::RETURN, 1.0)), gl::NO_ERROR);
        run(&mut c, Cmd::Begin(gl::POINTS));
        assert_eq!(run(&mut c, Cmd::Accum(gl::RETURN, 1.0)), gl::INVALID_OPERATION, "inside glBegin/glEnd");
        run(&mut c, Cmd::End);
        assert_eq!(c.get_error(), gl::NO_ERROR);
    }

    #[test]
    fn pixel_store_validation() {
        let mut c = ctx(0);
        c.pixel_store(gl::UNPACK_ALIGNMENT, 3.0);
        assert_eq!(c.get_error(), gl::INVALID_VALUE);
        c.pixel_store(gl::PACK_ROW_LENGTH, -1.0);
        assert_eq!(c.get_error(), gl::INVALID_VALUE);
        c.pixel_store(gl::PACK_SKIP_ROWS, 2.6);
        assert_eq!((c.get_error(), c.client.pixel.pack.skip_rows), (gl::NO_ERROR, 3));
        c.pixel_store(gl::UNPACK_SWAP_BYTES, 1.0);
        assert!(c.client.pixel.unpack.swap_bytes && !c.client.pixel.pack.swap_bytes);
        c.pixel_store(gl::DEPTH_FUNC, 1.0);
        assert_eq!(c.get_error(), gl::INVALID_ENUM);
        assert_eq!(c.client.pixel.get(gl::PACK_SKIP_ROWS).unwrap().values(), &[3.0]);
    }
}
