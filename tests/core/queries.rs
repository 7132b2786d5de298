//! State queries (§6.1) and their type conversions.

use crate::{ctx, run};
use glemu::gl_enums as gl;
use glemu::Cmd;

#[test]
fn initial_state() {
    let mut c = ctx(32, 16);
    let vp: Vec<i32> = c.get(gl::VIEWPORT).unwrap().to_ints().collect();
    assert_eq!(vp, vec![0, 0, 32, 16], "the viewport starts as the buffer");
    let mv: Vec<f32> = c.get(gl::MODELVIEW_MATRIX).unwrap().to_floats().collect();
    assert_eq!(mv, glam::Mat4::IDENTITY.to_cols_array().to_vec());
    assert_eq!(c.get(gl::DEPTH_BITS).unwrap().to_ints().next(), Some(24));
    assert_eq!(c.get(gl::STENCIL_BITS).unwrap().to_ints().next(), Some(8));
    assert!(c.is_enabled(gl::DITHER));
    assert!(!c.is_enabled(gl::LIGHTING));
    let cc: Vec<f32> = c.get(gl::CURRENT_COLOR).unwrap().to_floats().collect();
    assert_eq!(cc, vec![1.0; 4]);
    assert_eq!(c.get_error(), gl::NO_ERROR);
    assert!(c.get(0xFFFF).is_none());
    assert_eq!(c.get_error(), gl::INVALID_ENUM);
}

#[test]
fn colors_as_integers_map_linearly() {
    let mut c = ctx(4, 4);
    c.submit(Cmd::Color([1.0, 0.0, 0.5, -1.0]));
    let i: Vec<i32> = c.get(gl::CURRENT_COLOR).unwrap().to_ints().collect();
    assert_eq!(i[0], i32::MAX);
    assert_eq!(i[1], 0);
    assert!((i[2] as i64 - (i32::MAX as i64 / 2)).abs() <= 1);
    assert_eq!(i[3], -i32::MAX);
}

#[test]
fn matrices_compose_like_gl() {
    let mut c = ctx(4, 4);
    run(&mut c, &[Cmd::Translate([1.0, 2.0, 3.0]), Cmd::Scale([2.0, 2.0, 2.0])]);
    let m: Vec<f32> = c.get(gl::MODELVIEW_MATRIX).unwrap().to_floats().collect();
    assert_eq!(&m[12..16], &[1.0, 2.0, 3.0, 1.0]);
    assert_eq!(m[0], 2.0);
    let t: Vec<f32> = c.get(gl::TRANSPOSE_MODELVIEW_MATRIX).unwrap().to_floats().collect();
    assert_eq!(t[3], 1.0);
    assert_eq!(t[7], 2.0);
}

#[test]
fn clip_plane_is_stored_in_eye_space() {
    let mut c = ctx(4, 4);
    run(&mut c, &[Cmd::Translate([0.0, 0.0, -5.0]), Cmd::ClipPlane(gl::CLIP_PLANE0, [0.0, 0.0, 1.0, 0.0])]);
    // Object plane z = 0 is eye plane z = -5: (0, 0, 1, 5).
    let p = c.get_clip_plane(gl::CLIP_PLANE0).unwrap();
    assert_eq!(p, [0.0, 0.0, 1.0, 5.0]);
}

#[test]
fn push_pop_attrib_round_trips_lighting() {
    let mut c = ctx(4, 4);
    run(&mut c, &[Cmd::PushAttrib(gl::LIGHTING_BIT), Cmd::Enable(gl::LIGHTING), Cmd::ShadeModel(gl::FLAT)]);
    assert_eq!(c.get(gl::SHADE_MODEL).unwrap().to_ints().next(), Some(gl::FLAT as i32));
    run(&mut c, &[Cmd::PopAttrib]);
    assert!(!c.is_enabled(gl::LIGHTING));
    assert_eq!(c.get(gl::SHADE_MODEL).unwrap().to_ints().next(), Some(gl::SMOOTH as i32));
}
