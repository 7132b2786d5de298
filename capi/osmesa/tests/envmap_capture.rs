//! glemuCaptureCube (include/GL/glemu_envmap.h): a cube map made from the scene through the C
//! ABI, its faces oriented as GL samples them (Table 3.19), the caller's state restored, and
//! its argument checks.

mod common;
use common::*;
use std::ffi::c_void;
use OSMesa::envmap::glemuCaptureCube;

/// Six coloured quads, one across each axis direction at distance 1 from the origin, plus a
/// white marker on the +X quad towards +y (so a flipped face shows).
unsafe extern "C" fn scene(_user: *mut c_void) {
    glClearColor(0.0, 0.0, 0.0, 1.0);
    glClear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
    let faces: [([f32; 3], [f32; 3], [f32; 3], [f32; 3]); 6] = [
        ([1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, 1.0, 0.0], [1.0, 0.0, 0.0]),
        ([-1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, 1.0, 0.0], [0.0, 1.0, 0.0]),
        ([0.0, 1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, 0.0, 1.0]),
        ([0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [1.0, 1.0, 0.0]),
        ([0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [1.0, 0.0, 1.0]),
        ([0.0, 0.0, -1.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 1.0, 1.0]),
    ];
    let quad = |c: [f32; 3], u: [f32; 3], v: [f32; 3], k: f32| {
        glBegin(gl::QUADS);
        for (a, b) in [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
            glVertex3f(c[0] + k * (a * u[0] + b * v[0]), c[1] + k * (a * u[1] + b * v[1]), c[2] + k * (a * u[2] + b * v[2]));
        }
        glEnd();
    };
    for (c, u, v, col) in faces {
        glColor3f(col[0], col[1], col[2]);
        quad(c, u, v, 1.0);
    }
    // The marker: slightly in front of the +X quad, centred at y = 0.5.
    glColor3f(1.0, 1.0, 1.0);
    quad([0.99, 0.5, 0.0], [0.0, 0.0, 1.0], [0.0, 1.0, 0.0], 0.15);
}

fn texel(face: &[f32], n: usize, s: f32, t: f32) -> [u8; 3] {
    let (i, j) = ((s * n as f32) as usize, (t * n as f32) as usize);
    let p = &face[4 * (j * n + i)..];
    [p[0], p[1], p[2]].map(|v| (v * 255.0).round() as u8)
}

#[test]
fn faces_have_gl_orientation_and_state_is_restored() {
    let _s = Session::rgba(64, 64, 0);
    const N: usize = 32;
    let mut faces = vec![vec![-1.0f32; N * N * 4]; 6];
    let ptrs: Vec<*mut f32> = faces.iter_mut().map(|f| f.as_mut_ptr()).collect();
    glViewport(3, 4, 50, 40);
    glMatrixMode(gl::PROJECTION);
    glLoadIdentity();
    glOrtho(-2.0, 2.0, -2.0, 2.0, -1.0, 1.0);
    glMatrixMode(gl::TEXTURE);
    let center = [0.0f32; 3];
    // SAFETY: six faces of N² RGBA floats, a 3-float centre.
    let r = unsafe { glemuCaptureCube(center.as_ptr(), N as i32, 0.1, 10.0, Some(scene), std::ptr::null_mut(), ptrs.as_ptr()) };
    assert_eq!(r, 0);
    assert_eq!(glGetError(), gl::NO_ERROR);
    let colours: [[u8; 3]; 6] = [[255, 0, 0], [0, 255, 0], [0, 0, 255], [255, 255, 0], [255, 0, 255], [0, 255, 255]];
    for (f, want) in colours.iter().enumerate() {
        assert_eq!(texel(&faces[f], N, 0.3, 0.7), *want, "face {f} shows its quad");
    }
    // +X: tc = −ry, so the marker at +y is at t < ½ (towards t = 0), s = ½ (rz = 0).
    assert_eq!(texel(&faces[0], N, 0.5, 0.25), [255, 255, 255], "the +y marker at t = ¼ on +X");
    assert_eq!(texel(&faces[0], N, 0.5, 0.75), [255, 0, 0]);
    // The caller's viewport, matrix mode and projection are back.
    let mut vp = [0i32; 4];
    // SAFETY: room for four GLints.
    unsafe { glGetIntegerv(gl::VIEWPORT, vp.as_mut_ptr()) };
    assert_eq!(vp, [3, 4, 50, 40]);
    let mut mode = 0;
    // SAFETY: a call of the C ABI with pointers to live locals of the sizes it reads and writes.
    unsafe { glGetIntegerv(gl::MATRIX_MODE, &mut mode) };
    assert_eq!(mode as u32, gl::TEXTURE);
    let mut p = [0f32; 16];
    // SAFETY: a call of the C ABI with pointers to live locals of the sizes it reads and writes.
    unsafe { glGetFloatv(gl::PROJECTION_MATRIX, p.as_mut_ptr()) };
    assert_eq!(p[0], 0.5, "glOrtho(−2, 2, …) still on the projection stack");
}

#[test]
fn bad_arguments_are_refused_without_drawing() {
    let mut face = vec![0f32; 16 * 16 * 4];
    let ptrs = [face.as_mut_ptr(); 6];
    let c = [0f32; 3];
    // SAFETY: valid pointers or NULL where the test says.
    unsafe {
        assert_eq!(glemuCaptureCube(c.as_ptr(), 16, 0.1, 10.0, Some(scene), std::ptr::null_mut(), ptrs.as_ptr()), -6, "no context");
        let _s = Session::rgba(8, 8, 0);
        assert_eq!(glemuCaptureCube(c.as_ptr(), 16, 0.1, 10.0, Some(scene), std::ptr::null_mut(), ptrs.as_ptr()), -3, "face larger than the buffer");
        assert_eq!(glemuCaptureCube(c.as_ptr(), 8, 0.1, 10.0, None, std::ptr::null_mut(), ptrs.as_ptr()), -1);
        assert_eq!(glemuCaptureCube(std::ptr::null(), 8, 0.1, 10.0, Some(scene), std::ptr::null_mut(), ptrs.as_ptr()), -1);
        assert_eq!(glemuCaptureCube(c.as_ptr(), 8, 0.1, 10.0, Some(scene), std::ptr::null_mut(), std::ptr::null()), -1);
        assert_eq!(glemuCaptureCube(c.as_ptr(), 0, 0.1, 10.0, Some(scene), std::ptr::null_mut(), ptrs.as_ptr()), -2);
        assert_eq!(glemuCaptureCube(c.as_ptr(), 8, 0.0, 10.0, Some(scene), std::ptr::null_mut(), ptrs.as_ptr()), -4);
        assert_eq!(glemuCaptureCube(c.as_ptr(), 8, 1.0, f32::NAN, Some(scene), std::ptr::null_mut(), ptrs.as_ptr()), -4);
    }
}
