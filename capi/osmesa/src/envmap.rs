//! The C functions of include/GL/glemu_envmap.h: environment-map tools over caller-provided
//! float RGBA arrays. They need no context; each one checks its arguments (NULL or
//! misaligned pointers, sizes ≤ 0 or above GLEMU_ENVMAP_MAX_SIZE, byte counts that
//! overflow, supersample outside 1..16, work beyond the limits below), copies its inputs,
//! calls `glemu::envmap`, and only then writes the outputs — so inputs and outputs may
//! overlap, and on error nothing is written. Work limits (below) bound every call's time. A panic becomes GLEMU_ENVMAP_INTERNAL
//! through [`crate::boundary::guard`].

use glemu::envmap::{self, CubeMap, DualParaboloid, EnvImage, Face, LatLongMap, SphereMap};
use std::os::raw::{c_float, c_int};

pub const OK: c_int = 0;
pub const NULL_POINTER: c_int = -1;
pub const BAD_SIZE: c_int = -2;
pub const TOO_LARGE: c_int = -3;
pub const BAD_VALUE: c_int = -4;
pub const INTERNAL: c_int = -5;
pub const MAX_SIZE: c_int = 16384;
pub const MAX_SUPERSAMPLE: c_int = 16;
/// Work limits, so that no call runs for more than a few minutes: texel pairs for the
/// brute-force irradiance (~1 ns each), for the glossy filter (a powf each), and bilinear
/// samples for a conversion (output texels × supersample²).
const MAX_PAIRS: u64 = 1 << 36;
const MAX_GLOSSY_PAIRS: u64 = 1 << 34;
const MAX_SAMPLES: u64 = 1 << 32;

type R<T> = Result<T, c_int>;

fn run(f: impl FnOnce() -> R<()>) -> c_int {
    crate::boundary::guard(|| Some(f())).map_or(INTERNAL, |r| r.err().unwrap_or(OK))
}

fn size(n: c_int) -> R<u32> {
    if n <= 0 {
        Err(BAD_SIZE)
    } else if n > MAX_SIZE {
        Err(TOO_LARGE)
    } else {
        Ok(n as u32)
    }
}

fn supersample(n: c_int) -> R<u32> {
    if (1..=MAX_SUPERSAMPLE).contains(&n) {
        Ok(n as u32)
    } else {
        Err(BAD_VALUE)
    }
}

/// Number of floats in a w × h RGBA image, if it fits in memory.
fn floats(w: u32, h: u32) -> R<usize> {
    let n = (w as usize).checked_mul(h as usize).and_then(|n| n.checked_mul(4)).ok_or(TOO_LARGE)?;
    if n > isize::MAX as usize / 4 {
        return Err(TOO_LARGE);
    }
    Ok(n)
}

fn check_ptr<T>(p: *const T) -> R<()> {
    if p.is_null() || !(p as usize).is_multiple_of(std::mem::align_of::<T>()) {
        Err(NULL_POINTER)
    } else {
        Ok(())
    }
}

/// # Safety
/// `p` points to w × h × 4 readable floats (checked non-NULL and aligned here).
unsafe fn read_image(p: *const c_float, w: u32, h: u32) -> R<EnvImage> {
    let n = floats(w, h)?;
    check_ptr(p)?;
    // SAFETY: the caller's promise; the values are copied and dropped at once.
    let s = unsafe { crate::ptr::values(p, n) };
    Ok(EnvImage { width: w, height: h, data: s.chunks_exact(4).map(|c| [c[0], c[1], c[2], c[3]]).collect() })
}

/// # Safety
/// `faces` is NULL or points to six pointers, each to size² × 4 readable floats.
unsafe fn read_cube(faces: *const *const c_float, n: u32) -> R<CubeMap> {
    check_ptr(faces)?;
    // SAFETY: six readable pointers.
    let ptrs: [*const c_float; 6] = unsafe { std::ptr::read(faces as *const [*const c_float; 6]) };
    let mut cube = CubeMap::new(n);
    for (i, p) in ptrs.into_iter().enumerate() {
        // SAFETY: the caller's promise for each face.
        cube.faces[i] = unsafe { read_image(p, n, n)? };
    }
    Ok(cube)
}

/// Check an output pointer before any work.
fn out_ok(p: *mut c_float, w: u32, h: u32) -> R<()> {
    floats(w, h)?;
    check_ptr(p as *const c_float)
}

/// # Safety
/// `faces` is NULL or points to six pointers; each is checked.
unsafe fn out_cube_ok(faces: *const *mut c_float, n: u32) -> R<[*mut c_float; 6]> {
    check_ptr(faces)?;
    // SAFETY: six readable pointers.
    let ptrs: [*mut c_float; 6] = unsafe { std::ptr::read(faces as *const [*mut c_float; 6]) };
    for p in ptrs {
        out_ok(p, n, n)?;
    }
    Ok(ptrs)
}

/// # Safety
/// `p` has room for the image's floats (checked by `out_ok`).
unsafe fn write_image(p: *mut c_float, img: &EnvImage) {
    // SAFETY: `img.data` is our own memory; `p` has room for it.
    unsafe { crate::ptr::copy_out(img.data.as_flattened(), p) };
}

/// # Safety
/// As `write_image`, per face.
unsafe fn write_cube(ptrs: [*mut c_float; 6], cube: &CubeMap) {
    for (p, f) in ptrs.into_iter().zip(&cube.faces) {
        // SAFETY: checked by `out_cube_ok`.
        unsafe { write_image(p, f) };
    }
}

fn work(face_size: u32, out_size: u32, limit: u64) -> R<()> {
    let pairs = 36 * (face_size as u64).pow(2) * (out_size as u64).pow(2);
    if pairs > limit {
        return Err(TOO_LARGE);
    }
    Ok(())
}

/// A conversion's output texels (`images` of w × h) times supersample².
fn samples(images: u64, w: u32, h: u32, ss: u32) -> R<()> {
    if images * w as u64 * h as u64 * (ss as u64).pow(2) > MAX_SAMPLES {
        return Err(TOO_LARGE);
    }
    Ok(())
}

/// # Safety
/// See include/GL/glemu_envmap.h: `faces` six readable face_size² RGBA float faces, `out`
/// room for out_size² RGBA floats.
#[no_mangle]
pub unsafe extern "C" fn glemuCubeToSphere(face_size: c_int, faces: *const *const c_float, out_size: c_int, ss: c_int, out: *mut c_float) -> c_int {
    run(|| {
        let (n, m, ss) = (size(face_size)?, size(out_size)?, supersample(ss)?);
        samples(1, m, m, ss)?;
        out_ok(out, m, m)?;
        // SAFETY: the header's contract.
        let cube = unsafe { read_cube(faces, n)? };
        let s = envmap::cube_to_sphere(&cube, m, ss);
        // SAFETY: the header's contract: the caller's arrays hold the images of the sizes given
        // (checked for NULL and sizes above).
        unsafe { write_image(out, &s.0) };
        Ok(())
    })
}

/// # Safety
/// See include/GL/glemu_envmap.h.
#[no_mangle]
pub unsafe extern "C" fn glemuSphereToCube(in_size: c_int, sphere: *const c_float, face_size: c_int, ss: c_int, faces: *const *mut c_float) -> c_int {
    run(|| {
        let (n, m, ss) = (size(in_size)?, size(face_size)?, supersample(ss)?);
        samples(6, m, m, ss)?;
        // SAFETY: the header's contract.
        let outs = unsafe { out_cube_ok(faces, m)? };
        // SAFETY: the header's contract: the caller's arrays hold the images of the sizes given
        // (checked for NULL and sizes above).
        let img = unsafe { read_image(sphere, n, n)? };
        let cube = envmap::sphere_to_cube(&SphereMap(img), m, ss);
        // SAFETY: the header's contract: the caller's arrays hold the images of the sizes given
        // (checked for NULL and sizes above).
        unsafe { write_cube(outs, &cube) };
        Ok(())
    })
}

/// # Safety
/// See include/GL/glemu_envmap.h.
#[no_mangle]
pub unsafe extern "C" fn glemuCubeToLatLong(face_size: c_int, faces: *const *const c_float, out_width: c_int, out_height: c_int, ss: c_int, out: *mut c_float) -> c_int {
    run(|| {
        let (n, w, h, ss) = (size(face_size)?, size(out_width)?, size(out_height)?, supersample(ss)?);
        samples(1, w, h, ss)?;
        out_ok(out, w, h)?;
        // SAFETY: the header's contract.
        let cube = unsafe { read_cube(faces, n)? };
        let ll = envmap::cube_to_latlong(&cube, w, h, ss);
        // SAFETY: the header's contract: the caller's arrays hold the images of the sizes given
        // (checked for NULL and sizes above).
        unsafe { write_image(out, &ll.0) };
        Ok(())
    })
}

/// # Safety
/// See include/GL/glemu_envmap.h.
#[no_mangle]
pub unsafe extern "C" fn glemuLatLongToCube(in_width: c_int, in_height: c_int, latlong: *const c_float, face_size: c_int, ss: c_int, faces: *const *mut c_float) -> c_int {
    run(|| {
        let (w, h, m, ss) = (size(in_width)?, size(in_height)?, size(face_size)?, supersample(ss)?);
        samples(6, m, m, ss)?;
        // SAFETY: the header's contract.
        let outs = unsafe { out_cube_ok(faces, m)? };
        // SAFETY: the header's contract: the caller's arrays hold the images of the sizes given
        // (checked for NULL and sizes above).
        let img = unsafe { read_image(latlong, w, h)? };
        let cube = envmap::latlong_to_cube(&LatLongMap(img), m, ss);
        // SAFETY: the header's contract: the caller's arrays hold the images of the sizes given
        // (checked for NULL and sizes above).
        unsafe { write_cube(outs, &cube) };
        Ok(())
    })
}

/// # Safety
/// See include/GL/glemu_envmap.h.
#[no_mangle]
pub unsafe extern "C" fn glemuCubeToParaboloid(face_size: c_int, faces: *const *const c_float, out_size: c_int, ss: c_int, front: *mut c_float, back: *mut c_float) -> c_int {
    run(|| {
        let (n, m, ss) = (size(face_size)?, size(out_size)?, supersample(ss)?);
        samples(2, m, m, ss)?;
        out_ok(front, m, m)?;
        out_ok(back, m, m)?;
        // SAFETY: the header's contract.
        let cube = unsafe { read_cube(faces, n)? };
        let p = envmap::cube_to_paraboloid(&cube, m, ss);
        // SAFETY: the header's contract: the caller's arrays hold the images of the sizes given
        // (checked for NULL and sizes above).
        unsafe {
            write_image(front, &p.front);
            write_image(back, &p.back);
        }
        Ok(())
    })
}

/// # Safety
/// See include/GL/glemu_envmap.h.
#[no_mangle]
pub unsafe extern "C" fn glemuParaboloidToCube(in_size: c_int, front: *const c_float, back: *const c_float, face_size: c_int, ss: c_int, faces: *const *mut c_float) -> c_int {
    run(|| {
        let (n, m, ss) = (size(in_size)?, size(face_size)?, supersample(ss)?);
        samples(6, m, m, ss)?;
        // SAFETY: the header's contract.
        let outs = unsafe { out_cube_ok(faces, m)? };
        // SAFETY: the header's contract: the caller's arrays hold the images of the sizes given
        // (checked for NULL and sizes above).
        let p = unsafe { DualParaboloid { front: read_image(front, n, n)?, back: read_image(back, n, n)? } };
        let cube = envmap::paraboloid_to_cube(&p, m, ss);
        // SAFETY: the header's contract: the caller's arrays hold the images of the sizes given
        // (checked for NULL and sizes above).
        unsafe { write_cube(outs, &cube) };
        Ok(())
    })
}

/// # Safety
/// See include/GL/glemu_envmap.h.
#[no_mangle]
pub unsafe extern "C" fn glemuIrradianceBruteForce(face_size: c_int, faces: *const *const c_float, out_size: c_int, out: *const *mut c_float) -> c_int {
    run(|| {
        let (n, m) = (size(face_size)?, size(out_size)?);
        work(n, m, MAX_PAIRS)?;
        // SAFETY: the header's contract.
        let outs = unsafe { out_cube_ok(out, m)? };
        // SAFETY: the header's contract: the caller's arrays hold the images of the sizes given
        // (checked for NULL and sizes above).
        let cube = unsafe { read_cube(faces, n)? };
        let e = envmap::irradiance_brute_force(&cube, m);
        // SAFETY: the header's contract: the caller's arrays hold the images of the sizes given
        // (checked for NULL and sizes above).
        unsafe { write_cube(outs, &e) };
        Ok(())
    })
}

/// # Safety
/// See include/GL/glemu_envmap.h; `coeffs` NULL or room for 36 floats.
#[no_mangle]
pub unsafe extern "C" fn glemuIrradianceSH9(face_size: c_int, faces: *const *const c_float, out_size: c_int, out: *const *mut c_float, coeffs: *mut c_float) -> c_int {
    run(|| {
        let (n, m) = (size(face_size)?, size(out_size)?);
        if !coeffs.is_null() {
            check_ptr(coeffs as *const c_float)?;
        }
        // SAFETY: the header's contract.
        let outs = unsafe { out_cube_ok(out, m)? };
        // SAFETY: the header's contract: the caller's arrays hold the images of the sizes given
        // (checked for NULL and sizes above).
        let cube = unsafe { read_cube(faces, n)? };
        let sh = envmap::Sh9::project(&cube);
        let e = sh.irradiance_cube(m);
        // SAFETY: the header's contract: the caller's arrays hold the images of the sizes given
        // (checked for NULL and sizes above).
        unsafe { write_cube(outs, &e) };
        if !coeffs.is_null() {
            // SAFETY: room for 36 floats; the coefficients are our own memory.
            unsafe { crate::ptr::copy_out(sh.coeffs.as_flattened(), coeffs) };
        }
        Ok(())
    })
}

/// # Safety
/// See include/GL/glemu_envmap.h.
#[no_mangle]
pub unsafe extern "C" fn glemuGlossy(face_size: c_int, faces: *const *const c_float, out_size: c_int, exponent: c_float, out: *const *mut c_float) -> c_int {
    run(|| {
        let (n, m) = (size(face_size)?, size(out_size)?);
        if exponent.is_nan() || exponent < 0.0 {
            return Err(BAD_VALUE);
        }
        work(n, m, MAX_GLOSSY_PAIRS)?;
        // SAFETY: the header's contract.
        let outs = unsafe { out_cube_ok(out, m)? };
        // SAFETY: the header's contract: the caller's arrays hold the images of the sizes given
        // (checked for NULL and sizes above).
        let cube = unsafe { read_cube(faces, n)? };
        let g = envmap::prefilter_glossy(&cube, m, exponent);
        // SAFETY: the header's contract: the caller's arrays hold the images of the sizes given
        // (checked for NULL and sizes above).
        unsafe { write_cube(outs, &g) };
        Ok(())
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cube(n: usize, v: f32) -> Vec<Vec<f32>> {
        vec![vec![v; n * n * 4]; 6]
    }

    #[test]
    fn in_place_nan_misaligned_and_limits() {
        // In place: the irradiance of a constant 0.5 written over its own input faces.
        let mut faces = cube(4, 0.5);
        let ins: Vec<*const f32> = faces.iter().map(|f| f.as_ptr()).collect();
        let outs: Vec<*mut f32> = faces.iter_mut().map(|f| f.as_mut_ptr()).collect();
        // SAFETY: six 4² RGBA faces, read before written (the function copies its inputs).
        let r = unsafe { glemuIrradianceSH9(4, ins.as_ptr(), 4, outs.as_ptr(), std::ptr::null_mut()) };
        assert_eq!(r, OK);
        assert!(faces.iter().all(|f| f.iter().all(|&c| (c - 0.5).abs() < 1e-5)), "SH9 of a constant is the constant");
        // NaN and infinite texels: no panic, a defined return.
        let mut bad = cube(4, f32::NAN);
        bad[2][5] = f32::INFINITY;
        let ins: Vec<*const f32> = bad.iter().map(|f| f.as_ptr()).collect();
        let mut out = vec![0.0f32; 8 * 8 * 4];
        // SAFETY: as above; `out` holds 8² RGBA.
        assert_eq!(unsafe { glemuCubeToSphere(4, ins.as_ptr(), 8, 2, out.as_mut_ptr()) }, OK);
        let mut outs6 = cube(2, 0.0);
        let o6: Vec<*mut f32> = outs6.iter_mut().map(|f| f.as_mut_ptr()).collect();
        // SAFETY: as above.
        assert_eq!(unsafe { glemuGlossy(4, ins.as_ptr(), 2, f32::INFINITY, o6.as_ptr()) }, OK);
        // SAFETY: the arrays passed hold the floats of the sizes given.
        assert_eq!(unsafe { glemuIrradianceBruteForce(4, ins.as_ptr(), 2, o6.as_ptr()) }, OK);
        // A misaligned output pointer is refused before anything is written.
        let faces = cube(4, 0.5);
        let ins: Vec<*const f32> = faces.iter().map(|f| f.as_ptr()).collect();
        // SAFETY: one byte into `out`'s allocation.
        let mis = unsafe { (out.as_mut_ptr() as *mut u8).add(1) } as *mut f32;
        // SAFETY: refused before any access.
        assert_eq!(unsafe { glemuCubeToSphere(4, ins.as_ptr(), 8, 1, mis) }, NULL_POINTER);
        // Work limits: a 4096² sphere map supersampled 16× is 2^32 samples (allowed: only
        // checked here, not run); 2^32 + one row is refused.
        assert_eq!(samples(1, 4096, 4096, 16), Ok(()));
        assert_eq!(samples(1, 4096, 4097, 16), Err(TOO_LARGE));
        assert_eq!(size(MAX_SIZE + 1), Err(TOO_LARGE));
        assert_eq!(size(-5), Err(BAD_SIZE));
        assert_eq!(floats(u32::MAX, u32::MAX), Err(TOO_LARGE), "(2^32)² × 4 overflows usize");
        assert_eq!(floats(3, 2), Ok(24));
    }
}

/// No current context (glemuCaptureCube).
pub const NO_CONTEXT: c_int = -6;

/// glemuCaptureCube: the six faces of a cube map made from the scene (the C face of
/// `glemu::envmap::capture_cube`). Only GL calls, each through its own exported entry point,
/// so `draw` may call any gl* function (no lock is held while it runs).
///
/// # Safety
/// See include/GL/glemu_envmap.h: `faces` six writable face_size² RGBA float faces; `draw`
/// a function the caller provides.
#[no_mangle]
pub unsafe extern "C" fn glemuCaptureCube(
    center: *const c_float,
    face_size: c_int,
    znear: c_float,
    zfar: c_float,
    draw: Option<unsafe extern "C" fn(*mut std::ffi::c_void)>,
    user: *mut std::ffi::c_void,
    faces: *const *mut c_float,
) -> c_int {
    use crate::gl::{pixels, state, transform};
    use glemu::gl_enums as gl;
    let checked = run(|| {
        check_ptr(center)?;
        let n = size(face_size)?;
        let Some(_) = draw else { return Err(NULL_POINTER) };
        if !(znear > 0.0 && zfar > znear && zfar.is_finite()) {
            return Err(BAD_VALUE);
        }
        // SAFETY: the header's contract.
        unsafe { out_cube_ok(faces, n)? };
        let (mut w, mut h) = (0, 0);
        // SAFETY: valid out pointers.
        unsafe {
            if crate::osmesa::OSMesaGetCurrentContext().is_null() {
                return Err(NO_CONTEXT);
            }
            crate::osmesa::OSMesaGetIntegerv(0x20, &mut w);
            crate::osmesa::OSMesaGetIntegerv(0x21, &mut h);
        }
        if w < face_size || h < face_size {
            return Err(TOO_LARGE);
        }
        Ok(())
    });
    if checked != OK {
        return checked;
    }
    let (Some(draw), n) = (draw, face_size) else { return NULL_POINTER };
    // SAFETY: checked above (non-null, six writable faces).
    let c = unsafe { std::ptr::read(center as *const [c_float; 3]) };
    // SAFETY: the header's contract: the caller's arrays hold the images of the sizes given
    // (checked for NULL and sizes above).
    let outs: [*mut c_float; 6] = unsafe { std::ptr::read(faces as *const [*mut c_float; 6]) };
    let (near, far) = (znear as f64, zfar as f64);
    state::glPushAttrib(gl::VIEWPORT_BIT | gl::TRANSFORM_BIT);
    state::glPushClientAttrib(gl::CLIENT_PIXEL_STORE_BIT);
    for (pname, v) in [(gl::PACK_ALIGNMENT, 4), (gl::PACK_ROW_LENGTH, 0), (gl::PACK_SKIP_ROWS, 0), (gl::PACK_SKIP_PIXELS, 0), (gl::PACK_SWAP_BYTES, 0)] {
        pixels::glPixelStorei(pname, v);
    }
    transform::glMatrixMode(gl::PROJECTION);
    transform::glPushMatrix();
    transform::glMatrixMode(gl::MODELVIEW);
    transform::glPushMatrix();
    for (face, out) in Face::ALL.iter().zip(outs) {
        transform::glViewport(0, 0, n, n);
        transform::glMatrixMode(gl::PROJECTION);
        transform::glLoadIdentity();
        transform::glFrustum(-near, near, -near, near, near, far);
        transform::glMatrixMode(gl::MODELVIEW);
        let m = envmap::capture::face_view_matrix(*face, c);
        // SAFETY: a 16-float matrix of our own.
        unsafe { transform::glLoadMatrixf(m.as_ptr()) };
        // SAFETY: the caller's function with the caller's pointer.
        unsafe { draw(user) };
        // SAFETY: `out` holds n² RGBA floats (checked).
        unsafe { pixels::glReadPixels(0, 0, n, n, gl::RGBA, gl::FLOAT, out as *mut std::ffi::c_void) };
    }
    transform::glMatrixMode(gl::MODELVIEW);
    transform::glPopMatrix();
    transform::glMatrixMode(gl::PROJECTION);
    transform::glPopMatrix();
    state::glPopClientAttrib();
    state::glPopAttrib();
    OK
}
