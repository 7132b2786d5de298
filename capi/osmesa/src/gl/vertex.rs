//! Immediate-mode vertex specification (§2.6–2.7): glBegin/glEnd, glVertex, glNormal,
//! glColor, glTexCoord, glMultiTexCoord(ARB), glEdgeFlag, glRect.
//!
//! Each variant is converted to the command table's canonical form: positions and
//! texture coordinates as is, missing components from (0, 0, 0, 1); integer colours and
//! normals normalised by Table 2.9 (`glemu::convert`). The `…v` forms read their
//! components through `ptr::read`; a NULL pointer makes the call a no-op.

use crate::boundary::with_gl;
use crate::ptr::{self, Comp};
use crate::types::*;
use glemu::gl_enums as gl;
use glemu::Cmd;

const ORIGIN: [f32; 4] = [0.0, 0.0, 0.0, 1.0];

fn vertex<T: Comp, const N: usize>(v: &[T; N]) -> Cmd {
    Cmd::Vertex(ptr::raw(v, ORIGIN))
}
fn normal<T: Comp, const N: usize>(v: &[T; N]) -> Cmd {
    let [x, y, z, _] = ptr::norm(v, [0.0; 4]);
    Cmd::Normal([x, y, z])
}
fn color<T: Comp, const N: usize>(v: &[T; N]) -> Cmd {
    Cmd::Color(ptr::norm(v, [0.0, 0.0, 0.0, 1.0]))
}
fn secondary<T: Comp, const N: usize>(v: &[T; N]) -> Cmd {
    let [r, g, b, _] = ptr::norm(v, [0.0; 4]);
    Cmd::SecondaryColor([r, g, b])
}
fn fog_coord<T: Comp, const N: usize>(v: &[T; N]) -> Cmd {
    Cmd::FogCoord(ptr::raw(v, [0.0; 4])[0])
}
fn index<T: Comp, const N: usize>(v: &[T; N]) -> Cmd {
    Cmd::Index(ptr::raw(v, [0.0; 4])[0])
}
fn tex0<T: Comp, const N: usize>(v: &[T; N]) -> Cmd {
    Cmd::TexCoord(gl::TEXTURE0, ptr::raw(v, ORIGIN))
}


/// glMultiTexCoord{n}{t}[v] and the ARB aliases.
macro_rules! mtex {
    ($f:ident, $fv:ident, $fa:ident, $fva:ident, $t:ty, $n:literal, [$($a:ident),+]) => {
        #[no_mangle]
        pub extern "C" fn $f(target: GLenum, $($a: $t),+) {
            with_gl(|c| c.submit(Cmd::TexCoord(target, ptr::raw(&[$($a),+], ORIGIN))));
        }
        /// # Safety
        /// `v` is NULL (the call is ignored) or points to the components.
        #[no_mangle]
        pub unsafe extern "C" fn $fv(target: GLenum, v: *const $t) {
            with_gl(|c| {
                // SAFETY: the function's contract.
                if let Some(v) = unsafe { ptr::read::<$t, $n>(v) } {
                    c.submit(Cmd::TexCoord(target, ptr::raw(&v, ORIGIN)));
                }
            });
        }
        #[no_mangle]
        pub extern "C" fn $fa(target: GLenum, $($a: $t),+) {
            $f(target, $($a),+)
        }
        /// # Safety
        /// As the non-ARB function.
        #[no_mangle]
        pub unsafe extern "C" fn $fva(target: GLenum, v: *const $t) {
            // SAFETY: same contract.
            unsafe { $fv(target, v) }
        }
    };
}

#[no_mangle]
pub extern "C" fn glBegin(mode: GLenum) {
    with_gl(|c| c.submit(Cmd::Begin(mode)));
}

#[no_mangle]
pub extern "C" fn glEnd() {
    with_gl(|c| c.submit(Cmd::End));
}

#[no_mangle]
pub extern "C" fn glEdgeFlag(flag: GLboolean) {
    with_gl(|c| c.submit(Cmd::EdgeFlag(to_bool(flag))));
}

/// # Safety
/// `flag` is NULL (ignored) or points to one GLboolean.
#[no_mangle]
pub unsafe extern "C" fn glEdgeFlagv(flag: *const GLboolean) {
    with_gl(|c| {
        // SAFETY: the function's contract.
        if let Some([f]) = unsafe { ptr::read::<GLboolean, 1>(flag) } {
            c.submit(Cmd::EdgeFlag(to_bool(f)));
        }
    });
}

/// glRect{s,i,f,d}(x1, y1, x2, y2) and the two-pointer glRect…v.
macro_rules! rect {
    ($f:ident, $fv:ident, $t:ty) => {
        #[no_mangle]
        pub extern "C" fn $f(x1: $t, y1: $t, x2: $t, y2: $t) {
            with_gl(|c| c.submit(Cmd::Rect(ptr::raw(&[x1, y1, x2, y2], [0.0; 4]))));
        }
        /// # Safety
        /// `v1` and `v2` are NULL (the call is ignored) or each point to two values.
        #[no_mangle]
        pub unsafe extern "C" fn $fv(v1: *const $t, v2: *const $t) {
            with_gl(|c| {
                // SAFETY: the function's contract.
                let (a, b) = unsafe { (ptr::read::<$t, 2>(v1), ptr::read::<$t, 2>(v2)) };
                if let (Some([x1, y1]), Some([x2, y2])) = (a, b) {
                    c.submit(Cmd::Rect(ptr::raw(&[x1, y1, x2, y2], [0.0; 4])));
                }
            });
        }
    };
}
rect!(glRects, glRectsv, GLshort);
rect!(glRecti, glRectiv, GLint);
rect!(glRectf, glRectfv, GLfloat);
rect!(glRectd, glRectdv, GLdouble);

attr!(glVertex2s, glVertex2sv, GLshort, 2, [x, y], vertex);
attr!(glVertex2i, glVertex2iv, GLint, 2, [x, y], vertex);
attr!(glVertex2f, glVertex2fv, GLfloat, 2, [x, y], vertex);
attr!(glVertex2d, glVertex2dv, GLdouble, 2, [x, y], vertex);
attr!(glVertex3s, glVertex3sv, GLshort, 3, [x, y, z], vertex);
attr!(glVertex3i, glVertex3iv, GLint, 3, [x, y, z], vertex);
attr!(glVertex3f, glVertex3fv, GLfloat, 3, [x, y, z], vertex);
attr!(glVertex3d, glVertex3dv, GLdouble, 3, [x, y, z], vertex);
attr!(glVertex4s, glVertex4sv, GLshort, 4, [x, y, z, w], vertex);
attr!(glVertex4i, glVertex4iv, GLint, 4, [x, y, z, w], vertex);
attr!(glVertex4f, glVertex4fv, GLfloat, 4, [x, y, z, w], vertex);
attr!(glVertex4d, glVertex4dv, GLdouble, 4, [x, y, z, w], vertex);

attr!(glNormal3b, glNormal3bv, GLbyte, 3, [x, y, z], normal);
attr!(glNormal3s, glNormal3sv, GLshort, 3, [x, y, z], normal);
attr!(glNormal3i, glNormal3iv, GLint, 3, [x, y, z], normal);
attr!(glNormal3f, glNormal3fv, GLfloat, 3, [x, y, z], normal);
attr!(glNormal3d, glNormal3dv, GLdouble, 3, [x, y, z], normal);

attr!(glColor3b, glColor3bv, GLbyte, 3, [r, g, b], color);
attr!(glColor3s, glColor3sv, GLshort, 3, [r, g, b], color);
attr!(glColor3i, glColor3iv, GLint, 3, [r, g, b], color);
attr!(glColor3f, glColor3fv, GLfloat, 3, [r, g, b], color);
attr!(glColor3d, glColor3dv, GLdouble, 3, [r, g, b], color);
attr!(glColor3ub, glColor3ubv, GLubyte, 3, [r, g, b], color);
attr!(glColor3us, glColor3usv, GLushort, 3, [r, g, b], color);
attr!(glColor3ui, glColor3uiv, GLuint, 3, [r, g, b], color);
attr!(glColor4b, glColor4bv, GLbyte, 4, [r, g, b, a], color);
attr!(glColor4s, glColor4sv, GLshort, 4, [r, g, b, a], color);
attr!(glColor4i, glColor4iv, GLint, 4, [r, g, b, a], color);
attr!(glColor4f, glColor4fv, GLfloat, 4, [r, g, b, a], color);
attr!(glColor4d, glColor4dv, GLdouble, 4, [r, g, b, a], color);
attr!(glColor4ub, glColor4ubv, GLubyte, 4, [r, g, b, a], color);
attr!(glColor4us, glColor4usv, GLushort, 4, [r, g, b, a], color);
attr!(glColor4ui, glColor4uiv, GLuint, 4, [r, g, b, a], color);

attr!(glSecondaryColor3b, glSecondaryColor3bv, GLbyte, 3, [r, g, b], secondary);
attr!(glSecondaryColor3s, glSecondaryColor3sv, GLshort, 3, [r, g, b], secondary);
attr!(glSecondaryColor3i, glSecondaryColor3iv, GLint, 3, [r, g, b], secondary);
attr!(glSecondaryColor3f, glSecondaryColor3fv, GLfloat, 3, [r, g, b], secondary);
attr!(glSecondaryColor3d, glSecondaryColor3dv, GLdouble, 3, [r, g, b], secondary);
attr!(glSecondaryColor3ub, glSecondaryColor3ubv, GLubyte, 3, [r, g, b], secondary);
attr!(glSecondaryColor3us, glSecondaryColor3usv, GLushort, 3, [r, g, b], secondary);
attr!(glSecondaryColor3ui, glSecondaryColor3uiv, GLuint, 3, [r, g, b], secondary);

attr!(glFogCoordf, glFogCoordfv, GLfloat, 1, [coord], fog_coord);
attr!(glFogCoordd, glFogCoorddv, GLdouble, 1, [coord], fog_coord);
// glIndex: the value as given (no normalisation, §2.7), unsigned bytes included.
attr!(glIndexd, glIndexdv, GLdouble, 1, [c], index);
attr!(glIndexf, glIndexfv, GLfloat, 1, [c], index);
attr!(glIndexi, glIndexiv, GLint, 1, [c], index);
attr!(glIndexs, glIndexsv, GLshort, 1, [c], index);
attr!(glIndexub, glIndexubv, GLubyte, 1, [c], index);

attr!(glTexCoord1s, glTexCoord1sv, GLshort, 1, [s], tex0);
attr!(glTexCoord1i, glTexCoord1iv, GLint, 1, [s], tex0);
attr!(glTexCoord1f, glTexCoord1fv, GLfloat, 1, [s], tex0);
attr!(glTexCoord1d, glTexCoord1dv, GLdouble, 1, [s], tex0);
attr!(glTexCoord2s, glTexCoord2sv, GLshort, 2, [s, t], tex0);
attr!(glTexCoord2i, glTexCoord2iv, GLint, 2, [s, t], tex0);
attr!(glTexCoord2f, glTexCoord2fv, GLfloat, 2, [s, t], tex0);
attr!(glTexCoord2d, glTexCoord2dv, GLdouble, 2, [s, t], tex0);
attr!(glTexCoord3s, glTexCoord3sv, GLshort, 3, [s, t, r], tex0);
attr!(glTexCoord3i, glTexCoord3iv, GLint, 3, [s, t, r], tex0);
attr!(glTexCoord3f, glTexCoord3fv, GLfloat, 3, [s, t, r], tex0);
attr!(glTexCoord3d, glTexCoord3dv, GLdouble, 3, [s, t, r], tex0);
attr!(glTexCoord4s, glTexCoord4sv, GLshort, 4, [s, t, r, q], tex0);
attr!(glTexCoord4i, glTexCoord4iv, GLint, 4, [s, t, r, q], tex0);
attr!(glTexCoord4f, glTexCoord4fv, GLfloat, 4, [s, t, r, q], tex0);
attr!(glTexCoord4d, glTexCoord4dv, GLdouble, 4, [s, t, r, q], tex0);

mtex!(glMultiTexCoord1s, glMultiTexCoord1sv, glMultiTexCoord1sARB, glMultiTexCoord1svARB, GLshort, 1, [s]);
mtex!(glMultiTexCoord1i, glMultiTexCoord1iv, glMultiTexCoord1iARB, glMultiTexCoord1ivARB, GLint, 1, [s]);
mtex!(glMultiTexCoord1f, glMultiTexCoord1fv, glMultiTexCoord1fARB, glMultiTexCoord1fvARB, GLfloat, 1, [s]);
mtex!(glMultiTexCoord1d, glMultiTexCoord1dv, glMultiTexCoord1dARB, glMultiTexCoord1dvARB, GLdouble, 1, [s]);
mtex!(glMultiTexCoord2s, glMultiTexCoord2sv, glMultiTexCoord2sARB, glMultiTexCoord2svARB, GLshort, 2, [s, t]);
mtex!(glMultiTexCoord2i, glMultiTexCoord2iv, glMultiTexCoord2iARB, glMultiTexCoord2ivARB, GLint, 2, [s, t]);
mtex!(glMultiTexCoord2f, glMultiTexCoord2fv, glMultiTexCoord2fARB, glMultiTexCoord2fvARB, GLfloat, 2, [s, t]);
mtex!(glMultiTexCoord2d, glMultiTexCoord2dv, glMultiTexCoord2dARB, glMultiTexCoord2dvARB, GLdouble, 2, [s, t]);
mtex!(glMultiTexCoord3s, glMultiTexCoord3sv, glMultiTexCoord3sARB, glMultiTexCoord3svARB, GLshort, 3, [s, t, r]);
mtex!(glMultiTexCoord3i, glMultiTexCoord3iv, glMultiTexCoord3iARB, glMultiTexCoord3ivARB, GLint, 3, [s, t, r]);
mtex!(glMultiTexCoord3f, glMultiTexCoord3fv, glMultiTexCoord3fARB, glMultiTexCoord3fvARB, GLfloat, 3, [s, t, r]);
mtex!(glMultiTexCoord3d, glMultiTexCoord3dv, glMultiTexCoord3dARB, glMultiTexCoord3dvARB, GLdouble, 3, [s, t, r]);
mtex!(glMultiTexCoord4s, glMultiTexCoord4sv, glMultiTexCoord4sARB, glMultiTexCoord4svARB, GLshort, 4, [s, t, r, q]);
mtex!(glMultiTexCoord4i, glMultiTexCoord4iv, glMultiTexCoord4iARB, glMultiTexCoord4ivARB, GLint, 4, [s, t, r, q]);
mtex!(glMultiTexCoord4f, glMultiTexCoord4fv, glMultiTexCoord4fARB, glMultiTexCoord4fvARB, GLfloat, 4, [s, t, r, q]);
mtex!(glMultiTexCoord4d, glMultiTexCoord4dv, glMultiTexCoord4dARB, glMultiTexCoord4dvARB, GLdouble, 4, [s, t, r, q]);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn variants_become_the_canonical_form() {
        assert_eq!(vertex(&[1.0f32, 2.0]), Cmd::Vertex([1.0, 2.0, 0.0, 1.0]), "glVertex2: z 0, w 1");
        assert_eq!(vertex(&[1i16, 2, 3]), Cmd::Vertex([1.0, 2.0, 3.0, 1.0]), "integers as is");
        assert_eq!(vertex(&[1.0f64, 2.0, 3.0, 4.0]), Cmd::Vertex([1.0, 2.0, 3.0, 4.0]));
        assert_eq!(tex0(&[0.5f32]), Cmd::TexCoord(gl::TEXTURE0, [0.5, 0.0, 0.0, 1.0]), "glTexCoord1: (s, 0, 0, 1)");
        assert_eq!(tex0(&[3i32, 4]), Cmd::TexCoord(gl::TEXTURE0, [3.0, 4.0, 0.0, 1.0]));
        // Table 2.9: ubyte c/255; byte (2c+1)/255; colours missing alpha get 1.
        assert_eq!(color(&[255u8, 0, 51]), Cmd::Color([1.0, 0.0, 0.2, 1.0]));
        assert_eq!(color(&[127i8, -128, 0, 127]), Cmd::Color([1.0, -1.0, 1.0 / 255.0, 1.0]));
        assert_eq!(color(&[0.25f32, 0.5, 0.75, 0.0]), Cmd::Color([0.25, 0.5, 0.75, 0.0]), "floats as is");
        assert_eq!(color(&[u16::MAX, 0, 0]), Cmd::Color([1.0, 0.0, 0.0, 1.0]));
        assert_eq!(color(&[u32::MAX, 0, 0, u32::MAX]), Cmd::Color([1.0, 0.0, 0.0, 1.0]));
        assert_eq!(secondary(&[255u8, 0, 51]), Cmd::SecondaryColor([1.0, 0.0, 0.2]));
        assert_eq!(secondary(&[i16::MAX, i16::MIN, 0]), Cmd::SecondaryColor([1.0, -1.0, 1.0 / 65535.0]));
        assert_eq!(fog_coord(&[-2.5f64]), Cmd::FogCoord(-2.5), "fog coordinates as is");
        // Normals given as integers are normalised too.
        assert_eq!(normal(&[127i8, -128, 0]), Cmd::Normal([1.0, -1.0, 1.0 / 255.0]));
        assert_eq!(normal(&[i16::MAX, i16::MIN, 0]), Cmd::Normal([1.0, -1.0, 1.0 / 65535.0]));
        assert_eq!(normal(&[i32::MAX, i32::MIN, 0]), Cmd::Normal([1.0, -1.0, glemu::raw::convert::int_to_float(0)]));
        assert_eq!(normal(&[0.0f64, 0.0, 2.0]), Cmd::Normal([0.0, 0.0, 2.0]), "float normals as is");
    }
}
