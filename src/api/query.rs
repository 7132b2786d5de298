//! Occlusion queries (GL 1.5 §4.1.7, §6.1.12): glGenQueries, glDeleteQueries, glIsQuery,
//! glBeginQuery / glEndQuery (listable: `Cmd::BeginQuery`, `Cmd::EndQuery`), glGetQueryiv,
//! glGetQueryObject{i,ui}v, with the spec's errors. The objects and how samples are
//! counted: `crate::query`.

use crate::context::Context;
use crate::error::{ErrorCode, GlResult};
use crate::gl_enums as gl;
use crate::state::dirty::Dirty;

/// A value of glGetQueryObject: the caller converts it to GLint or GLuint (clamped).
pub type QueryValue = u64;

impl Context {
    /// glGenQueries: `out.len()` names (n < 0 → INVALID_VALUE).
    pub fn gen_queries(&mut self, n: i32, out: &mut [u32]) {
        if self.in_begin() {
            return self.record(ErrorCode::InvalidOperation);
        }
        if n < 0 {
            return self.record(ErrorCode::InvalidValue);
        }
        let names = self.queries.gen((n as usize).min(out.len()));
        out[..names.len()].copy_from_slice(&names);
    }

    /// glDeleteQueries: unused names and 0 are ignored; the active query is ended first.
    pub fn delete_queries(&mut self, n: i32, names: &[u32]) {
        if self.in_begin() {
            return self.record(ErrorCode::InvalidOperation);
        }
        if n < 0 {
            return self.record(ErrorCode::InvalidValue);
        }
        for &name in names.iter().take(n as usize) {
            if self.queries.active().is_some_and(|(a, _)| *a == name) {
                self.touch(Dirty::QUERY);
            }
            self.queries.delete(name);
        }
    }

    /// glIsQuery.
    pub fn is_query(&mut self, name: u32) -> bool {
        if self.in_begin() {
            self.record(ErrorCode::InvalidOperation);
            return false;
        }
        self.queries.is_query(name)
    }

    /// glBeginQuery (§4.1.7): INVALID_ENUM for a target other than SAMPLES_PASSED;
    /// INVALID_OPERATION when a query is already active, or for name 0. A name not in use
    /// becomes a query object (GL 2.1 does not require glGenQueries).
    pub(crate) fn begin_query(&mut self, target: u32, name: u32) -> GlResult {
        if target != gl::SAMPLES_PASSED {
            return Err(ErrorCode::InvalidEnum);
        }
        if self.queries.active().is_some() || name == 0 {
            return Err(ErrorCode::InvalidOperation);
        }
        self.queries.begin(name);
        self.touch(Dirty::QUERY);
        Ok(())
    }

    /// glEndQuery: INVALID_ENUM for a bad target, INVALID_OPERATION when none is active.
    pub(crate) fn end_query(&mut self, target: u32) -> GlResult {
        if target != gl::SAMPLES_PASSED {
            return Err(ErrorCode::InvalidEnum);
        }
        if self.queries.active().is_none() {
            return Err(ErrorCode::InvalidOperation);
        }
        self.queries.end();
        self.touch(Dirty::QUERY);
        Ok(())
    }

    /// glGetQueryiv: CURRENT_QUERY (the active query's name or 0) and QUERY_COUNTER_BITS.
    pub fn get_query(&mut self, target: u32, pname: u32) -> Option<i32> {
        let r = (|| {
            if self.in_begin() {
                return Err(ErrorCode::InvalidOperation);
            }
            if target != gl::SAMPLES_PASSED {
                return Err(ErrorCode::InvalidEnum);
            }
            match pname {
                gl::CURRENT_QUERY => Ok(self.queries.active().map_or(0, |(n, _)| *n as i32)),
                gl::QUERY_COUNTER_BITS => Ok(crate::query::COUNTER_BITS as i32),
                _ => Err(ErrorCode::InvalidEnum),
            }
        })();
        r.map_err(|e| self.record(e)).ok()
    }

    /// glGetQueryObject{i,ui}v: QUERY_RESULT (the samples counted; deferred drawing is
    /// rendered first, so it is exact) or QUERY_RESULT_AVAILABLE (then always TRUE: the
    /// result is ready once the flush is done). INVALID_OPERATION when `name` is not a query
    /// object or is the active query; INVALID_ENUM for another pname.
    pub fn get_query_object(&mut self, name: u32, pname: u32) -> Option<QueryValue> {
        let r = (|| {
            if self.in_begin() {
                return Err(ErrorCode::InvalidOperation);
            }
            if pname != gl::QUERY_RESULT && pname != gl::QUERY_RESULT_AVAILABLE {
                return Err(ErrorCode::InvalidEnum);
            }
            if self.queries.active().is_some_and(|(a, _)| *a == name) {
                return Err(ErrorCode::InvalidOperation);
            }
            let Some(counter) = self.queries.counter(name).cloned() else {
                return Err(ErrorCode::InvalidOperation);
            };
            self.flush_deferred();
            Ok(if pname == gl::QUERY_RESULT { counter.get() } else { 1 })
        })();
        r.map_err(|e| self.record(e)).ok()
    }
}
