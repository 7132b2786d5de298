//! Display lists (§5.4).

use crate::boundary::with_gl;
use crate::ptr;
use crate::types::*;
use glemu::raw::params;
use glemu::Cmd;

#[no_mangle]
pub extern "C" fn glNewList(list: GLuint, mode: GLenum) {
    with_gl(|c| c.new_list(list, mode));
}
#[no_mangle]
pub extern "C" fn glEndList() {
    with_gl(|c| c.end_list());
}
#[no_mangle]
pub extern "C" fn glGenLists(range: GLsizei) -> GLuint {
    with_gl(|c| c.gen_lists(range))
}
#[no_mangle]
pub extern "C" fn glDeleteLists(list: GLuint, range: GLsizei) {
    with_gl(|c| c.delete_lists(list, range));
}
#[no_mangle]
pub extern "C" fn glIsList(list: GLuint) -> GLboolean {
    with_gl(|c| from_bool(c.is_list(list)))
}
#[no_mangle]
pub extern "C" fn glCallList(list: GLuint) {
    with_gl(|c| c.submit(Cmd::CallList(list)));
}
#[no_mangle]
pub extern "C" fn glListBase(base: GLuint) {
    with_gl(|c| c.submit(Cmd::ListBase(base)));
}

/// # Safety
/// `lists` is NULL (no list is called; errors are still checked) or holds `n` names of
/// `type` (1, 2, 3 or 4 bytes each, Table 5.? of §5.4).
#[no_mangle]
pub unsafe extern "C" fn glCallLists(n: GLsizei, ty: GLenum, lists: *const c_void) {
    with_gl(|c| {
        let len = params::list_name_bytes(ty).unwrap_or(0).saturating_mul(n.max(0) as usize);
        // SAFETY: the function's contract (`len` bytes = n names of the type).
        let data = unsafe { ptr::bytes(lists as *const u8, len) };
        c.call_lists_typed(n, ty, data);
    });
}
