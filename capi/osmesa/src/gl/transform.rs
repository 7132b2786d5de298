//! Coordinate transformation (§2.11–2.12): matrices and their stacks, viewport, depth
//! range, user clip planes. Double-precision matrices become f32 (the core's matrix type);
//! the transpose forms (ARB_transpose_matrix, GL 1.3) become glLoadMatrix / glMultMatrix of
//! the transposed matrix.

use crate::boundary::with_gl;
use crate::ptr;
use crate::types::*;
use glemu::Cmd;

/// 16 values at `m` as a column-major f32 matrix, transposed when `transpose`.
///
/// # Safety
/// `m` is NULL or points to 16 values.
unsafe fn matrix<T: Copy + Into<f64>>(m: *const T, transpose: bool) -> Option<[f32; 16]> {
    // SAFETY: the caller's contract.
    let v = unsafe { ptr::read::<T, 16>(m) }?;
    let mut out = [0.0f32; 16];
    for (i, o) in out.iter_mut().enumerate() {
        let src = if transpose { (i % 4) * 4 + i / 4 } else { i };
        *o = v[src].into() as f32;
    }
    Some(out)
}

/// glLoadMatrix / glMultMatrix and their transpose forms.
macro_rules! matrix_fn {
    ($f:ident, $t:ty, $transpose:expr, $cmd:path) => {
        /// # Safety
        /// `m` is NULL (the call is ignored) or points to 16 values.
        #[no_mangle]
        pub unsafe extern "C" fn $f(m: *const $t) {
            with_gl(|c| {
                // SAFETY: the function's contract.
                if let Some(m) = unsafe { matrix(m, $transpose) } {
                    c.submit($cmd(m));
                }
            });
        }
    };
}
matrix_fn!(glLoadMatrixf, GLfloat, false, Cmd::LoadMatrix);
matrix_fn!(glLoadMatrixd, GLdouble, false, Cmd::LoadMatrix);
matrix_fn!(glMultMatrixf, GLfloat, false, Cmd::MultMatrix);
matrix_fn!(glMultMatrixd, GLdouble, false, Cmd::MultMatrix);
matrix_fn!(glLoadTransposeMatrixf, GLfloat, true, Cmd::LoadMatrix);
matrix_fn!(glLoadTransposeMatrixd, GLdouble, true, Cmd::LoadMatrix);
matrix_fn!(glMultTransposeMatrixf, GLfloat, true, Cmd::MultMatrix);
matrix_fn!(glMultTransposeMatrixd, GLdouble, true, Cmd::MultMatrix);

#[no_mangle]
pub extern "C" fn glMatrixMode(mode: GLenum) {
    with_gl(|c| c.submit(Cmd::MatrixMode(mode)));
}
#[no_mangle]
pub extern "C" fn glLoadIdentity() {
    with_gl(|c| c.submit(Cmd::LoadIdentity));
}
#[no_mangle]
pub extern "C" fn glPushMatrix() {
    with_gl(|c| c.submit(Cmd::PushMatrix));
}
#[no_mangle]
pub extern "C" fn glPopMatrix() {
    with_gl(|c| c.submit(Cmd::PopMatrix));
}
#[no_mangle]
pub extern "C" fn glTranslatef(x: GLfloat, y: GLfloat, z: GLfloat) {
    with_gl(|c| c.submit(Cmd::Translate([x, y, z])));
}
#[no_mangle]
pub extern "C" fn glTranslated(x: GLdouble, y: GLdouble, z: GLdouble) {
    glTranslatef(x as f32, y as f32, z as f32)
}
#[no_mangle]
pub extern "C" fn glScalef(x: GLfloat, y: GLfloat, z: GLfloat) {
    with_gl(|c| c.submit(Cmd::Scale([x, y, z])));
}
#[no_mangle]
pub extern "C" fn glScaled(x: GLdouble, y: GLdouble, z: GLdouble) {
    glScalef(x as f32, y as f32, z as f32)
}
#[no_mangle]
pub extern "C" fn glRotatef(angle: GLfloat, x: GLfloat, y: GLfloat, z: GLfloat) {
    with_gl(|c| c.submit(Cmd::Rotate(angle, [x, y, z])));
}
#[no_mangle]
pub extern "C" fn glRotated(angle: GLdouble, x: GLdouble, y: GLdouble, z: GLdouble) {
    glRotatef(angle as f32, x as f32, y as f32, z as f32)
}
#[no_mangle]
pub extern "C" fn glFrustum(l: GLdouble, r: GLdouble, b: GLdouble, t: GLdouble, n: GLdouble, f: GLdouble) {
    with_gl(|c| c.submit(Cmd::Frustum([l, r, b, t, n, f])));
}
#[no_mangle]
pub extern "C" fn glOrtho(l: GLdouble, r: GLdouble, b: GLdouble, t: GLdouble, n: GLdouble, f: GLdouble) {
    with_gl(|c| c.submit(Cmd::Ortho([l, r, b, t, n, f])));
}
#[no_mangle]
pub extern "C" fn glViewport(x: GLint, y: GLint, width: GLsizei, height: GLsizei) {
    with_gl(|c| c.submit(Cmd::Viewport(x, y, width, height)));
}
#[no_mangle]
pub extern "C" fn glDepthRange(n: GLclampd, f: GLclampd) {
    with_gl(|c| c.submit(Cmd::DepthRange(n, f)));
}

/// # Safety
/// `equation` is NULL (the call is ignored) or points to four GLdoubles.
#[no_mangle]
pub unsafe extern "C" fn glClipPlane(plane: GLenum, equation: *const GLdouble) {
    with_gl(|c| {
        // SAFETY: the function's contract.
        if let Some(eq) = unsafe { ptr::read::<GLdouble, 4>(equation) } {
            c.submit(Cmd::ClipPlane(plane, eq));
        }
    });
}

/// # Safety
/// `equation` is NULL (nothing is written) or has room for four GLdoubles.
#[no_mangle]
pub unsafe extern "C" fn glGetClipPlane(plane: GLenum, equation: *mut GLdouble) {
    if equation.is_null() {
        return;
    }
    with_gl(|c| {
        if let Some(eq) = c.get_clip_plane(plane) {
            // SAFETY: the function's contract.
            unsafe { ptr::write(equation, eq) };
        }
    });
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn matrices_convert_and_transpose() {
        let m: Vec<f64> = (0..16).map(|i| i as f64).collect();
        // SAFETY: 16 readable doubles.
        let plain = unsafe { matrix(m.as_ptr(), false) }.unwrap();
        // SAFETY: a call of the C ABI with pointers to live locals of the sizes it reads and
        // writes.
        let t = unsafe { matrix(m.as_ptr(), true) }.unwrap();
        assert_eq!(plain, std::array::from_fn(|i| i as f32));
        // Row-major in → column-major out: element (row r, column c) at c·4 + r.
        assert_eq!(t[1], 4.0, "column 0, row 1 comes from the second row's first value");
        assert_eq!(t[4], 1.0);
        assert_eq!(t[15], 15.0);
        assert_eq!(t[3], 12.0);
        // SAFETY: NULL.
        assert_eq!(unsafe { matrix::<f32>(std::ptr::null(), true) }, None);
    }
}
