//! Making a cube map from the scene (the lecture's "texture creation from scene"): six 90°
//! views from one point, each rendered with the context's own pipeline and read back with
//! its glReadPixels.
//!
//! Face f (axes S, T, M of `cube.rs`) is rendered with
//! - projection glFrustum(−near, near, −near, near, near, far): 90° each way, so window
//!   x/w ∈ [−1, 1] is sc/|ma| and y/w is tc/|ma|;
//! - modelview with eye x = S, eye y = T and the view direction −z_eye = M (rows S, T, −M,
//!   then the translation to `center`). For +X that is looking down +x with up −y, as
//!   gluLookAt(c, c + x̂, −ŷ) would give; for +Y down +y with up +z; for ±Z up −y.
//!
//! Pixel (i, j) of a size × size viewport then shows direction
//! M + (2(i + ½)/N − 1)·S + (2(j + ½)/N − 1)·T — exactly texel (i, j)'s centre, since
//! glReadPixels' row 0 is the bottom (t = 0) as glTexImage2D's first row is. (S, T, −M) is
//! right-handed for every face, so front faces stay front faces.
//!
//! The framebuffer may be smaller than `size`: the face is then rendered in tiles, the
//! viewport offset by −(tile origin) (GL allows negative viewport origins), calling `draw`
//! once per tile. `draw` should clear what it needs and must not replace the modelview
//! (it may push, multiply and pop; set light positions inside it so they see the face's
//! view). Saved and restored around the capture: the viewport, the matrix mode, the
//! projection and modelview matrices on top of their stacks and the pack pixel-store modes.
//! Must not be called between glBegin and glEnd, or while compiling a display list (the
//! capture's own commands are executed, not compiled).

use super::cube::{CubeMap, Face};
use super::image::EnvImage;
use crate::context::Context;
use crate::gl_enums as gl;
use crate::state::fragment::PixelStoreModes;
use crate::Cmd;

/// The modelview (column-major, as glLoadMatrixf takes it) of face `f` seen from `center`.
pub fn face_view_matrix(f: Face, center: [f32; 3]) -> [f32; 16] {
    let [s, t, m] = f.axes();
    let rows = [s, t, m.map(|c| -c)];
    let mut out = [0.0f32; 16];
    for (r, row) in rows.iter().enumerate() {
        for c in 0..3 {
            out[c * 4 + r] = row[c];
        }
        out[12 + r] = -(row[0] * center[0] + row[1] * center[1] + row[2] * center[2]);
    }
    out[15] = 1.0;
    out
}

/// Render the six faces of a `size`² cube map from `center` (see the module note).
pub fn capture_cube(ctx: &mut Context, center: [f32; 3], size: u32, near: f32, far: f32, draw: &mut dyn FnMut(&mut Context)) -> CubeMap {
    let saved_vp = ctx.st.viewport.clone();
    let saved_mode = ctx.st.transform.matrix_mode;
    let saved_proj = ctx.mats.projection.top().to_cols_array();
    let saved_mv = ctx.mats.modelview.top().to_cols_array();
    let saved_pack = ctx.client.pixel.pack;
    ctx.client.pixel.pack = PixelStoreModes::default();

    let (fw, fh) = (ctx.fb.width().max(1), ctx.fb.height().max(1));
    let n = near as f64;
    let mut cube = CubeMap::new(size);
    let mut buf = Vec::new();
    for f in Face::ALL {
        let img: &mut EnvImage = cube.face_mut(f);
        for ty in (0..size).step_by(fh as usize) {
            for tx in (0..size).step_by(fw as usize) {
                ctx.execute(Cmd::MatrixMode(gl::PROJECTION));
                ctx.execute(Cmd::LoadIdentity);
                ctx.execute(Cmd::Frustum([-n, n, -n, n, n, far as f64]));
                ctx.execute(Cmd::MatrixMode(gl::MODELVIEW));
                ctx.execute(Cmd::LoadMatrix(face_view_matrix(f, center)));
                ctx.execute(Cmd::Viewport(-(tx as i32), -(ty as i32), size as i32, size as i32));
                draw(ctx);
                let (w, h) = ((size - tx).min(fw), (size - ty).min(fh));
                buf.clear();
                buf.resize(w as usize * h as usize * 16, 0u8);
                ctx.read_pixels(0, 0, w as i32, h as i32, gl::RGBA, gl::FLOAT, &mut buf);
                for j in 0..h {
                    for i in 0..w {
                        let o = (j as usize * w as usize + i as usize) * 16;
                        let c: [f32; 4] = std::array::from_fn(|k| f32::from_ne_bytes(buf[o + 4 * k..o + 4 * k + 4].try_into().unwrap()));
                        img.set(tx + i, ty + j, c);
                    }
                }
            }
        }
    }

    ctx.client.pixel.pack = saved_pack;
    ctx.execute(Cmd::MatrixMode(gl::PROJECTION));
    ctx.execute(Cmd::LoadMatrix(saved_proj));
    ctx.execute(Cmd::MatrixMode(gl::MODELVIEW));
    ctx.execute(Cmd::LoadMatrix(saved_mv));
    ctx.execute(Cmd::Viewport(saved_vp.x, saved_vp.y, saved_vp.w, saved_vp.h));
    ctx.st.transform.matrix_mode = saved_mode;
    cube
}
