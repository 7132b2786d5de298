//! glDrawBuffers (GL 2.0 §4.2.1, ARB_draw_buffers) through the safe API: MAX_DRAW_BUFFERS,
//! every error, DRAW_BUFFER0 = DRAW_BUFFER, the window and a framebuffer object, drawing,
//! glPushAttrib(COLOR_BUFFER_BIT) and display lists.

use crate::{ctx, run};
use glemu::gl_enums as gl;
use glemu::{Cmd, Context};

fn int(c: &mut Context, pname: u32) -> i64 {
    c.get(pname).expect("valid query").to_ints().next().unwrap() as i64
}

fn db(c: &mut Context, bufs: &[u32]) -> u32 {
    run(c, &[Cmd::DrawBuffers(bufs.len() as i32, bufs.to_vec())])
}

/// Clear to green and read pixel (0, 0) of the window.
fn clear_green(c: &mut Context) -> [u8; 4] {
    run(c, &[Cmd::ClearColor([0.0, 1.0, 0.0, 1.0]), Cmd::Clear(gl::COLOR_BUFFER_BIT)]);
    c.framebuffer().pixel(0, 0).unwrap()
}

#[test]
fn limits_queries_and_errors_on_the_window() {
    let mut c = ctx(2, 2);
    assert_eq!(int(&mut c, gl::MAX_DRAW_BUFFERS), 1);
    assert_eq!(int(&mut c, gl::DRAW_BUFFER0), gl::FRONT as i64, "DRAW_BUFFER0 is DRAW_BUFFER");
    assert!(c.get(gl::DRAW_BUFFER1).is_none(), "beyond MAX_DRAW_BUFFERS");
    assert_eq!(c.get_error(), gl::INVALID_ENUM);
    assert_eq!(db(&mut c, &[gl::FRONT_LEFT]), gl::NO_ERROR);
    assert_eq!((int(&mut c, gl::DRAW_BUFFER), int(&mut c, gl::DRAW_BUFFER0)), (gl::FRONT_LEFT as i64, gl::FRONT_LEFT as i64));
    // Names that may mean several buffers are not allowed in the list: INVALID_ENUM.
    for b in [gl::FRONT, gl::BACK, gl::LEFT, gl::RIGHT, gl::FRONT_AND_BACK, 0x1234] {
        assert_eq!(db(&mut c, &[b]), gl::INVALID_ENUM, "{b:#x}");
    }
    // Buffers the window lacks: INVALID_OPERATION.
    for b in [gl::FRONT_RIGHT, gl::BACK_LEFT, gl::BACK_RIGHT, gl::AUX0, gl::AUX3, gl::COLOR_ATTACHMENT0] {
        assert_eq!(db(&mut c, &[b]), gl::INVALID_OPERATION, "{b:#x}");
    }
    assert_eq!(int(&mut c, gl::DRAW_BUFFER0), gl::FRONT_LEFT as i64, "errors change nothing");
    // n < 0 (§2.5) and n > MAX_DRAW_BUFFERS: INVALID_VALUE, before the entries are looked at.
    assert_eq!(run(&mut c, &[Cmd::DrawBuffers(-1, vec![])]), gl::INVALID_VALUE);
    assert_eq!(db(&mut c, &[gl::FRONT_LEFT, gl::NONE]), gl::INVALID_VALUE);
    assert_eq!(db(&mut c, &[gl::FRONT, gl::FRONT]), gl::INVALID_VALUE);
    assert_eq!(run(&mut c, &[Cmd::DrawBuffers(1, vec![])]), gl::INVALID_VALUE, "a short list");
    // n = 0: colour 0 goes to NONE.
    assert_eq!(db(&mut c, &[]), gl::NO_ERROR);
    assert_eq!(int(&mut c, gl::DRAW_BUFFER), gl::NONE as i64);
    assert_eq!(clear_green(&mut c), [0, 0, 0, 0], "nothing drawn");
    assert_eq!(db(&mut c, &[gl::NONE]), gl::NO_ERROR);
    assert_eq!(db(&mut c, &[gl::FRONT_LEFT]), gl::NO_ERROR);
    assert_eq!(clear_green(&mut c), [0, 255, 0, 255], "FRONT_LEFT drawn into");
    // glDrawBuffer sets the same state.
    run(&mut c, &[Cmd::DrawBuffer(gl::FRONT)]);
    assert_eq!(int(&mut c, gl::DRAW_BUFFER0), gl::FRONT as i64);
    // Inside glBegin/glEnd.
    run(&mut c, &[Cmd::Begin(gl::POINTS)]);
    assert_eq!(db(&mut c, &[gl::NONE]), gl::INVALID_OPERATION);
    run(&mut c, &[Cmd::End]);
    assert_eq!(int(&mut c, gl::DRAW_BUFFER0), gl::FRONT as i64);
}

#[test]
fn framebuffer_objects_take_their_attachments() {
    let mut c = ctx(4, 4);
    let mut n = [0];
    c.gen_framebuffers(1, &mut n);
    c.bind_framebuffer(gl::FRAMEBUFFER, n[0]);
    let mut r = [0];
    c.gen_renderbuffers(1, &mut r);
    c.bind_renderbuffer(gl::RENDERBUFFER, r[0]);
    c.renderbuffer_storage(gl::RENDERBUFFER, 0, gl::RGBA8, 4, 4);
    c.framebuffer_renderbuffer(gl::FRAMEBUFFER, gl::COLOR_ATTACHMENT0, gl::RENDERBUFFER, r[0]);
    assert_eq!(c.get_error(), gl::NO_ERROR);
    assert_eq!(int(&mut c, gl::DRAW_BUFFER0), gl::COLOR_ATTACHMENT0 as i64);
    for b in [gl::FRONT_LEFT, gl::BACK_LEFT, gl::AUX0, gl::COLOR_ATTACHMENT1, gl::COLOR_ATTACHMENT15] {
        assert_eq!(db(&mut c, &[b]), gl::INVALID_OPERATION, "{b:#x}");
    }
    assert_eq!(db(&mut c, &[gl::FRONT]), gl::INVALID_ENUM);
    assert_eq!(db(&mut c, &[gl::NONE]), gl::NO_ERROR);
    assert_eq!(int(&mut c, gl::DRAW_BUFFER), gl::NONE as i64);
    assert_eq!(db(&mut c, &[gl::COLOR_ATTACHMENT0]), gl::NO_ERROR);
    assert_eq!(int(&mut c, gl::DRAW_BUFFER0), gl::COLOR_ATTACHMENT0 as i64);
    // The window keeps its own (per framebuffer, §4.2.1).
    c.bind_framebuffer(gl::FRAMEBUFFER, 0);
    assert_eq!(int(&mut c, gl::DRAW_BUFFER0), gl::FRONT as i64);
}

#[test]
fn push_attrib_and_display_lists() {
    let mut c = ctx(2, 2);
    run(&mut c, &[Cmd::PushAttrib(gl::COLOR_BUFFER_BIT), Cmd::DrawBuffers(1, vec![gl::NONE])]);
    assert_eq!(int(&mut c, gl::DRAW_BUFFER0), gl::NONE as i64);
    assert_eq!(run(&mut c, &[Cmd::PopAttrib]), gl::NO_ERROR);
    assert_eq!(int(&mut c, gl::DRAW_BUFFER0), gl::FRONT as i64, "COLOR_BUFFER_BIT holds it");
    // Compiled (GL 2.0 §5.4 does not exempt it), run at glCallList, errors included.
    let l = c.gen_lists(2);
    c.new_list(l, gl::COMPILE);
    c.submit(Cmd::DrawBuffers(1, vec![gl::NONE]));
    c.end_list();
    assert_eq!(int(&mut c, gl::DRAW_BUFFER0), gl::FRONT as i64, "COMPILE does not execute");
    assert_eq!(run(&mut c, &[Cmd::CallList(l)]), gl::NO_ERROR);
    assert_eq!(int(&mut c, gl::DRAW_BUFFER0), gl::NONE as i64);
    c.new_list(l + 1, gl::COMPILE);
    c.submit(Cmd::DrawBuffers(-1, vec![]));
    c.end_list();
    assert_eq!(c.get_error(), gl::NO_ERROR, "the error waits for the list to run");
    assert_eq!(run(&mut c, &[Cmd::CallList(l + 1)]), gl::INVALID_VALUE);
}
