//! Bad input gets the spec's GL error (§2.5) and changes nothing.

use crate::{ctx, run};
use glemu::gl_enums as gl;
use glemu::{Cmd, P4};

#[test]
fn invalid_enums() {
    let mut c = ctx(8, 8);
    assert_eq!(run(&mut c, &[Cmd::Enable(0xFFFF)]), gl::INVALID_ENUM);
    assert_eq!(run(&mut c, &[Cmd::MatrixMode(gl::TRIANGLES)]), gl::INVALID_ENUM);
    assert_eq!(run(&mut c, &[Cmd::Begin(0x42)]), gl::INVALID_ENUM);
    assert_eq!(run(&mut c, &[Cmd::DepthFunc(gl::ONE)]), gl::INVALID_ENUM);
    assert_eq!(run(&mut c, &[Cmd::Light(gl::LIGHT0 + 8, gl::DIFFUSE, P4::F([1.0; 4]))]), gl::INVALID_ENUM);
    assert_eq!(run(&mut c, &[Cmd::ShadeModel(gl::LINE)]), gl::INVALID_ENUM);
    assert_eq!(run(&mut c, &[Cmd::Hint(gl::FOG_HINT, gl::ONE)]), gl::INVALID_ENUM);
    // Features glemu does not render are refused, not drawn wrong.
    assert_eq!(run(&mut c, &[Cmd::Enable(gl::LINE_SMOOTH)]), gl::INVALID_ENUM);
    assert_eq!(run(&mut c, &[Cmd::Enable(gl::LINE_STIPPLE)]), gl::NO_ERROR, "line stipple is drawn (§3.4.2)");
    assert_eq!(run(&mut c, &[Cmd::Enable(gl::POLYGON_STIPPLE)]), gl::INVALID_ENUM);
    assert_eq!(run(&mut c, &[Cmd::Enable(gl::COLOR_LOGIC_OP)]), gl::NO_ERROR, "logic ops are drawn (§4.1.10)");
    assert_eq!(run(&mut c, &[Cmd::LogicOp(gl::CLEAR - 1)]), gl::INVALID_ENUM);
}

#[test]
fn invalid_values() {
    let mut c = ctx(8, 8);
    assert_eq!(run(&mut c, &[Cmd::Viewport(0, 0, -1, 4)]), gl::INVALID_VALUE);
    assert_eq!(run(&mut c, &[Cmd::Frustum([-1.0, 1.0, -1.0, 1.0, 0.0, 10.0])]), gl::INVALID_VALUE);
    assert_eq!(run(&mut c, &[Cmd::Ortho([1.0, 1.0, -1.0, 1.0, 0.0, 10.0])]), gl::INVALID_VALUE);
    assert_eq!(run(&mut c, &[Cmd::Material(gl::FRONT, gl::SHININESS, P4::F([129.0, 0.0, 0.0, 0.0]))]), gl::INVALID_VALUE);
    assert_eq!(run(&mut c, &[Cmd::Light(gl::LIGHT0, gl::SPOT_CUTOFF, P4::F([91.0, 0.0, 0.0, 0.0]))]), gl::INVALID_VALUE);
    assert_eq!(run(&mut c, &[Cmd::Light(gl::LIGHT0, gl::SPOT_CUTOFF, P4::F([180.0, 0.0, 0.0, 0.0]))]), gl::NO_ERROR);
    assert_eq!(run(&mut c, &[Cmd::Scissor(0, 0, -2, 2)]), gl::INVALID_VALUE);
    assert_eq!(run(&mut c, &[Cmd::LineWidth(0.0)]), gl::INVALID_VALUE);
    assert_eq!(run(&mut c, &[Cmd::PointSize(-1.0)]), gl::INVALID_VALUE);
    assert_eq!(run(&mut c, &[Cmd::Clear(0x8000_0000)]), gl::INVALID_VALUE);
}

#[test]
fn first_error_sticks_until_read() {
    let mut c = ctx(8, 8);
    c.submit(Cmd::Enable(0xFFFF));
    c.submit(Cmd::Viewport(0, 0, -1, -1));
    assert_eq!(c.get_error(), gl::INVALID_ENUM);
    assert_eq!(c.get_error(), gl::NO_ERROR);
}

#[test]
fn inside_begin_end_only_vertex_commands_are_allowed() {
    let mut c = ctx(8, 8);
    c.submit(Cmd::Begin(gl::TRIANGLES));
    c.submit(Cmd::Vertex([0.0, 0.0, 0.0, 1.0]));
    c.submit(Cmd::Enable(gl::DEPTH_TEST));
    assert_eq!(c.get_error(), gl::INVALID_OPERATION);
    assert!(c.get(gl::DEPTH_TEST).is_none(), "glGet inside Begin/End is an error");
    assert_eq!(c.get_error(), gl::INVALID_OPERATION);
    c.submit(Cmd::Begin(gl::TRIANGLES));
    assert_eq!(c.get_error(), gl::INVALID_OPERATION, "nested glBegin");
    c.submit(Cmd::End);
    assert_eq!(c.get_error(), gl::NO_ERROR);
    assert!(!c.is_enabled(gl::DEPTH_TEST), "the refused glEnable changed nothing");
    c.submit(Cmd::End);
    assert_eq!(c.get_error(), gl::INVALID_OPERATION, "glEnd without glBegin");
}

#[test]
fn matrix_stacks_overflow_and_underflow() {
    let mut c = ctx(8, 8);
    assert_eq!(run(&mut c, &[Cmd::PopMatrix]), gl::STACK_UNDERFLOW);
    for _ in 0..31 {
        c.submit(Cmd::PushMatrix);
    }
    assert_eq!(c.get_error(), gl::NO_ERROR);
    assert_eq!(c.get(gl::MODELVIEW_STACK_DEPTH).unwrap().to_ints().next(), Some(32));
    assert_eq!(run(&mut c, &[Cmd::PushMatrix]), gl::STACK_OVERFLOW);
    c.submit(Cmd::MatrixMode(gl::PROJECTION));
    assert_eq!(run(&mut c, &[Cmd::PopMatrix]), gl::STACK_UNDERFLOW);
}

#[test]
fn nan_and_inf_never_crash() {
    let mut c = ctx(16, 16);
    let nan = f32::NAN;
    let inf = f32::INFINITY;
    c.submit(Cmd::Enable(gl::LIGHTING));
    c.submit(Cmd::Enable(gl::LIGHT0));
    c.submit(Cmd::Enable(gl::NORMALIZE));
    c.submit(Cmd::Rotate(nan, [1.0, 0.0, 0.0]));
    c.submit(Cmd::Begin(gl::TRIANGLES));
    c.submit(Cmd::Normal([0.0, 0.0, 0.0]));
    c.submit(Cmd::Vertex([nan, 0.0, 0.0, 1.0]));
    c.submit(Cmd::Vertex([inf, -inf, 0.0, 1.0]));
    c.submit(Cmd::Vertex([1e30, 1e30, 0.0, 0.0]));
    c.submit(Cmd::End);
    c.submit(Cmd::LoadIdentity);
    c.submit(Cmd::Begin(gl::LINES));
    c.submit(Cmd::Vertex([nan, nan, nan, nan]));
    c.submit(Cmd::Vertex([1.0, 1.0, 0.0, 1.0]));
    c.submit(Cmd::End);
    c.submit(Cmd::Begin(gl::POINTS));
    c.submit(Cmd::Vertex([0.0, 0.0, 0.0, 0.0]));
    c.submit(Cmd::End);
    assert_eq!(c.get_error(), gl::NO_ERROR);
}
