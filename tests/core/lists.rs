//! Display lists (§5.4): compile, execute, nesting, names.

use crate::ctx;
use glemu::gl_enums as gl;
use glemu::Cmd;

#[test]
fn compile_records_without_executing_and_call_replays() {
    let mut c = ctx(8, 8);
    let l = c.gen_lists(2);
    assert!(l > 0 && c.is_list(l) && c.is_list(l + 1));
    c.new_list(l, gl::COMPILE);
    c.submit(Cmd::Enable(gl::DEPTH_TEST));
    c.end_list();
    assert!(!c.is_enabled(gl::DEPTH_TEST), "COMPILE does not execute");
    c.submit(Cmd::CallList(l));
    assert!(c.is_enabled(gl::DEPTH_TEST));
    c.new_list(l + 1, gl::COMPILE_AND_EXECUTE);
    c.submit(Cmd::Enable(gl::BLEND));
    c.end_list();
    assert!(c.is_enabled(gl::BLEND), "COMPILE_AND_EXECUTE executes");
    assert_eq!(c.get_error(), gl::NO_ERROR);
}

#[test]
fn call_lists_adds_the_base_at_execution() {
    let mut c = ctx(8, 8);
    let l = c.gen_lists(3);
    c.new_list(l + 2, gl::COMPILE);
    c.submit(Cmd::Enable(gl::CULL_FACE));
    c.end_list();
    c.submit(Cmd::ListBase(l));
    c.submit(Cmd::CallLists(vec![2]));
    assert!(c.is_enabled(gl::CULL_FACE));
}

#[test]
fn list_errors() {
    let mut c = ctx(8, 8);
    c.new_list(0, gl::COMPILE);
    assert_eq!(c.get_error(), gl::INVALID_VALUE);
    c.new_list(5, gl::TRIANGLES);
    assert_eq!(c.get_error(), gl::INVALID_ENUM);
    c.end_list();
    assert_eq!(c.get_error(), gl::INVALID_OPERATION);
    assert_eq!(c.gen_lists(-1), 0);
    assert_eq!(c.get_error(), gl::INVALID_VALUE);
    c.new_list(5, gl::COMPILE);
    c.new_list(6, gl::COMPILE);
    assert_eq!(c.get_error(), gl::INVALID_OPERATION, "glNewList while compiling");
    c.end_list();
    c.delete_lists(5, 1);
    assert!(!c.is_list(5));
}

#[test]
fn a_list_calling_itself_terminates() {
    let mut c = ctx(8, 8);
    let l = c.gen_lists(1);
    c.new_list(l, gl::COMPILE);
    c.submit(Cmd::CallList(l));
    c.end_list();
    c.submit(Cmd::CallList(l));
    assert_eq!(c.get_error(), gl::NO_ERROR);
}
