//! The GL this GLUT draws with: `libOSMesa.so.8` opened at run time (`dlopen`, resolved by the
//! dynamic loader's usual search, so LD_LIBRARY_PATH picks glemu or Mesa), the OSMesa entry
//! points found with `dlsym` and every gl* function with `OSMesaGetProcAddress`.
//!
//! Nothing of glemu is linked in: the same libglut drives any OSMesa, so a difference between
//! two pictures made with it is a difference between the GL implementations.
//!
//! A program that links `-lGL` and `-lglut` has already loaded the library under that soname;
//! `dlopen` then returns the same object, so the program and GLUT share one GL.

use std::ffi::{c_char, c_void, CStr};
use std::sync::OnceLock;

pub type GLenum = u32;
pub type GLint = i32;
pub type GLsizei = i32;
pub type GLfloat = f32;
pub type GLboolean = u8;
pub type GLbitfield = u32;
pub type GLubyte = u8;

pub const GL_NO_ERROR: GLenum = 0;
pub const GL_POINTS: GLenum = 0x0000;
pub const GL_LINES: GLenum = 0x0001;
pub const GL_LINE_LOOP: GLenum = 0x0002;
pub const GL_LINE_STRIP: GLenum = 0x0003;
pub const GL_TRIANGLES: GLenum = 0x0004;
pub const GL_TRIANGLE_STRIP: GLenum = 0x0005;
pub const GL_UNSIGNED_BYTE: GLenum = 0x1401;
pub const GL_UNSIGNED_SHORT: GLenum = 0x1403;
pub const GL_FLOAT: GLenum = 0x1406;
pub const GL_RGBA: GLenum = 0x1908;
pub const GL_VENDOR: GLenum = 0x1F00;
pub const GL_RENDERER: GLenum = 0x1F01;
pub const GL_VERSION: GLenum = 0x1F02;
pub const GL_EXTENSIONS: GLenum = 0x1F03;
pub const GL_VERTEX_ARRAY: GLenum = 0x8074;
pub const GL_NORMAL_ARRAY: GLenum = 0x8075;
pub const GL_TEXTURE_COORD_ARRAY: GLenum = 0x8078;
pub const GL_RED_BITS: GLenum = 0x0D52;
pub const GL_GREEN_BITS: GLenum = 0x0D53;
pub const GL_BLUE_BITS: GLenum = 0x0D54;
pub const GL_ALPHA_BITS: GLenum = 0x0D55;
pub const GL_DEPTH_BITS: GLenum = 0x0D56;
pub const GL_STENCIL_BITS: GLenum = 0x0D57;
pub const GL_ACCUM_RED_BITS: GLenum = 0x0D58;
pub const GL_ACCUM_GREEN_BITS: GLenum = 0x0D59;
pub const GL_ACCUM_BLUE_BITS: GLenum = 0x0D5A;
pub const GL_ACCUM_ALPHA_BITS: GLenum = 0x0D5B;
pub const GL_UNPACK_SWAP_BYTES: GLenum = 0x0CF0;
pub const GL_UNPACK_LSB_FIRST: GLenum = 0x0CF1;
pub const GL_UNPACK_ROW_LENGTH: GLenum = 0x0CF2;
pub const GL_UNPACK_SKIP_ROWS: GLenum = 0x0CF3;
pub const GL_UNPACK_SKIP_PIXELS: GLenum = 0x0CF4;
pub const GL_UNPACK_ALIGNMENT: GLenum = 0x0CF5;
pub const GL_CLIENT_PIXEL_STORE_BIT: GLbitfield = 0x0000_0001;

pub const OSMESA_RGBA: GLenum = GL_RGBA;
pub const OSMESA_Y_UP: GLint = 0x11;

/// The library GLUT opens (its soname; found through the loader's search path).
pub const OSMESA_SONAME: &CStr = c"libOSMesa.so.8";

pub type OSMesaContext = *mut c_void;

/// Declares the table of GL functions: field name, C name, signature.
macro_rules! gl_table {
    ($( $field:ident = $name:literal : fn($($arg:ty),*) $(-> $ret:ty)?; )*) => {
        /// Every GL and OSMesa function GLUT itself calls.
        #[allow(non_snake_case)]
        pub struct Gl {
            pub OSMesaCreateContextExt:
                unsafe extern "C" fn(GLenum, GLint, GLint, GLint, OSMesaContext) -> OSMesaContext,
            pub OSMesaDestroyContext: unsafe extern "C" fn(OSMesaContext),
            pub OSMesaMakeCurrent:
                unsafe extern "C" fn(OSMesaContext, *mut c_void, GLenum, GLsizei, GLsizei) -> GLboolean,
            pub OSMesaPixelStore: unsafe extern "C" fn(GLint, GLint),
            pub OSMesaGetProcAddress: unsafe extern "C" fn(*const c_char) -> *const c_void,
            $( pub $field: unsafe extern "C" fn($($arg),*) $(-> $ret)?, )*
        }

        // The target types are the table's field types, spelled once in the struct.
        #[allow(clippy::missing_transmute_annotations)]
        fn load_table(lib: *mut c_void) -> Result<Gl, String> {
            // SAFETY: GL and OSMesa calls of the loaded libOSMesa on the current window's context;
            // the pointers passed are to live data of the sizes the calls read.
            unsafe {
                let osmesa = |name: &CStr| -> Result<*mut c_void, String> {
                    let p = libc::dlsym(lib, name.as_ptr());
                    if p.is_null() {
                        Err(format!("libOSMesa.so.8 has no {}", name.to_string_lossy()))
                    } else {
                        Ok(p)
                    }
                };
                let get_proc: unsafe extern "C" fn(*const c_char) -> *const c_void =
                    std::mem::transmute(osmesa(c"OSMesaGetProcAddress")?);
                let gl = |name: &CStr| -> Result<*const c_void, String> {
                    let mut p = get_proc(name.as_ptr());
                    if p.is_null() {
                        p = libc::dlsym(lib, name.as_ptr());
                    }
                    if p.is_null() {
                        Err(format!("OSMesaGetProcAddress({}) is NULL", name.to_string_lossy()))
                    } else {
                        Ok(p)
                    }
                };
                Ok(Gl {
                    OSMesaCreateContextExt: std::mem::transmute(osmesa(c"OSMesaCreateContextExt")?),
                    OSMesaDestroyContext: std::mem::transmute(osmesa(c"OSMesaDestroyContext")?),
                    OSMesaMakeCurrent: std::mem::transmute(osmesa(c"OSMesaMakeCurrent")?),
                    OSMesaPixelStore: std::mem::transmute(osmesa(c"OSMesaPixelStore")?),
                    OSMesaGetProcAddress: get_proc,
                    $( $field: std::mem::transmute(gl($name)?), )*
                })
            }
        }
    };
}

gl_table! {
    get_error = c"glGetError": fn() -> GLenum;
    get_string = c"glGetString": fn(GLenum) -> *const GLubyte;
    get_integerv = c"glGetIntegerv": fn(GLenum, *mut GLint);
    viewport = c"glViewport": fn(GLint, GLint, GLsizei, GLsizei);
    finish = c"glFinish": fn();
    flush = c"glFlush": fn();
    enable_client_state = c"glEnableClientState": fn(GLenum);
    disable_client_state = c"glDisableClientState": fn(GLenum);
    vertex_pointer = c"glVertexPointer": fn(GLint, GLenum, GLsizei, *const c_void);
    normal_pointer = c"glNormalPointer": fn(GLenum, GLsizei, *const c_void);
    tex_coord_pointer = c"glTexCoordPointer": fn(GLint, GLenum, GLsizei, *const c_void);
    draw_arrays = c"glDrawArrays": fn(GLenum, GLint, GLsizei);
    draw_elements = c"glDrawElements": fn(GLenum, GLsizei, GLenum, *const c_void);
    begin = c"glBegin": fn(GLenum);
    end = c"glEnd": fn();
    vertex2f = c"glVertex2f": fn(GLfloat, GLfloat);
    translatef = c"glTranslatef": fn(GLfloat, GLfloat, GLfloat);
    bitmap = c"glBitmap": fn(GLsizei, GLsizei, GLfloat, GLfloat, GLfloat, GLfloat, *const GLubyte);
    pixel_storei = c"glPixelStorei": fn(GLenum, GLint);
    push_client_attrib = c"glPushClientAttrib": fn(GLbitfield);
    pop_client_attrib = c"glPopClientAttrib": fn();
}

static GL: OnceLock<Result<Gl, String>> = OnceLock::new();

fn load() -> Result<Gl, String> {
    // RTLD_GLOBAL: the program's own -lGL resolution and ours must be one library.
    // SAFETY: a NUL-terminated soname.
    let lib = unsafe { libc::dlopen(OSMESA_SONAME.as_ptr(), libc::RTLD_NOW | libc::RTLD_GLOBAL) };
    if lib.is_null() {
        // SAFETY: dlerror takes no arguments; its message is read at once.
        let err = unsafe { libc::dlerror() };
        // SAFETY: dlerror gives NULL or a NUL-terminated message.
        let msg = unsafe { glemu_ffi::ptr::text(err) };
        return Err(format!("cannot open libOSMesa.so.8: {msg}"));
    }
    load_table(lib)
}

/// The GL table, or the reason it could not be loaded.
pub fn try_gl() -> Result<&'static Gl, &'static str> {
    GL.get_or_init(load).as_ref().map_err(|e| e.as_str())
}

/// The GL table; a GLUT without GL cannot go on, so failure ends the program (as GLUT's
/// fatal errors do).
pub fn gl() -> &'static Gl {
    match try_gl() {
        Ok(g) => g,
        Err(e) => crate::fatal(e),
    }
}

/// `glGetString` as Rust text ("" for NULL).
pub fn string(name: GLenum) -> String {
    // SAFETY: GL and OSMesa calls of the loaded libOSMesa on the current window's context; the
    // pointers passed are to live data of the sizes the calls read.
    let p = unsafe { (gl().get_string)(name) };
    // SAFETY: glGetString gives NULL or a NUL-terminated string.
    unsafe { glemu_ffi::ptr::text(p as *const c_char) }
}

/// `glGetIntegerv` of one value; `None` when the implementation left it untouched (an
/// unsupported query) — the value is pre-set to a sentinel and any error is consumed.
pub fn integer(name: GLenum) -> Option<GLint> {
    const SENTINEL: GLint = i32::MIN + 7;
    let mut v = [SENTINEL; 4];
    // SAFETY: GL and OSMesa calls of the loaded libOSMesa on the current window's context; the
    // pointers passed are to live data of the sizes the calls read.
    unsafe { (gl().get_integerv)(name, v.as_mut_ptr()) };
    (v[0] != SENTINEL).then_some(v[0])
}
