//! Display lists (§5.4): lists hold commands in the same form immediate mode executes.

use crate::command::Cmd;
use crate::context::Context;
use crate::error::{ErrorCode, GlResult};
use crate::gl_enums as gl;
use std::collections::HashMap;
use std::sync::Arc;

/// Nesting limit of glCallList (GL_MAX_LIST_NESTING, at least 64).
pub const MAX_LIST_NESTING: usize = 64;

#[derive(Default)]
pub struct DisplayLists {
    lists: HashMap<u32, Arc<Vec<Cmd>>>,
    /// The list being compiled: name, mode COMPILE_AND_EXECUTE?, commands.
    compiling: Option<(u32, bool, Vec<Cmd>)>,
    nesting: usize,
}

impl DisplayLists {
    pub fn compiling(&self) -> bool {
        self.compiling.is_some()
    }
    pub fn compile_and_execute(&self) -> bool {
        matches!(self.compiling, Some((_, true, _)))
    }
    pub fn record(&mut self, cmd: Cmd) {
        if let Some((_, _, cmds)) = &mut self.compiling {
            cmds.push(cmd);
        }
    }
    /// Whether a display list is being executed (glCallList).
    pub fn replaying(&self) -> bool {
        self.nesting > 0
    }
    pub fn index(&self) -> u32 {
        self.compiling.as_ref().map_or(0, |c| c.0)
    }
    pub fn mode(&self) -> u32 {
        match self.compiling {
            Some((_, true, _)) => gl::COMPILE_AND_EXECUTE,
            Some((_, false, _)) => gl::COMPILE,
            None => 0,
        }
    }
}

impl Context {
    /// glGenLists: `range` consecutive unused names, or 0.
    pub fn gen_lists(&mut self, range: i32) -> u32 {
        if range < 0 {
            self.record(ErrorCode::InvalidValue);
            return 0;
        }
        if self.in_begin() {
            self.record(ErrorCode::InvalidOperation);
            return 0;
        }
        if range == 0 {
            return 0;
        }
        let range = range as u32;
        let mut base = 1u32;
        'search: while let Some(end) = base.checked_add(range) {
            for n in base..end {
                if self.lists.lists.contains_key(&n) {
                    base = n + 1;
                    continue 'search;
                }
            }
            for n in base..end {
                self.lists.lists.insert(n, Arc::new(Vec::new()));
            }
            return base;
        }
        0
    }

    /// glIsList.
    pub fn is_list(&mut self, list: u32) -> bool {
        if self.in_begin() {
            self.record(ErrorCode::InvalidOperation);
            return false;
        }
        self.lists.lists.contains_key(&list)
    }

    /// glDeleteLists: lists `list` .. `list + range` (range < 0 → INVALID_VALUE).
    pub fn delete_lists(&mut self, list: u32, range: i32) {
        if range < 0 {
            return self.record(ErrorCode::InvalidValue);
        }
        if self.in_begin() {
            return self.record(ErrorCode::InvalidOperation);
        }
        for n in list..list.saturating_add(range as u32) {
            self.lists.lists.remove(&n);
        }
    }

    /// glNewList: start compiling list `list` (mode COMPILE or COMPILE_AND_EXECUTE).
    pub fn new_list(&mut self, list: u32, mode: u32) {
        if self.in_begin() || self.lists.compiling() {
            return self.record(ErrorCode::InvalidOperation);
        }
        if list == 0 {
            return self.record(ErrorCode::InvalidValue);
        }
        let and_execute = match mode {
            gl::COMPILE => false,
            gl::COMPILE_AND_EXECUTE => true,
            _ => return self.record(ErrorCode::InvalidEnum),
        };
        self.lists.compiling = Some((list, and_execute, Vec::new()));
    }

    /// glEndList.
    pub fn end_list(&mut self) {
        if self.in_begin() {
            return self.record(ErrorCode::InvalidOperation);
        }
        match self.lists.compiling.take() {
            Some((name, _, cmds)) => {
                self.lists.lists.insert(name, Arc::new(cmds));
            }
            None => self.record(ErrorCode::InvalidOperation),
        }
    }

    pub(crate) fn call_list(&mut self, list: u32) -> GlResult {
        let Some(cmds) = self.lists.lists.get(&list).cloned() else { return Ok(()) };
        if self.lists.nesting >= MAX_LIST_NESTING {
            return Ok(());
        }
        self.lists.nesting += 1;
        for c in cmds.iter() {
            self.execute(c.clone());
        }
        self.lists.nesting -= 1;
        Ok(())
    }

    pub(crate) fn call_lists(&mut self, lists: &[u32]) -> GlResult {
        let base = self.st.list_base;
        for &l in lists {
            self.call_list(base.wrapping_add(l))?;
        }
        Ok(())
    }
}
