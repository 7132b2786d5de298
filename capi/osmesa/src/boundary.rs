//! The one boundary every `extern "C"` function goes through.
//!
//! * No panic crosses into C: the work runs under glemu_ffi's guard (shared with libglut);
//!   a panic (a bug in glemu) turns into the return type's default value ([`CDefault`]).
//! * The current context is thread-local (`CURRENT`), as OSMesa's is. With no current
//!   context a GL call does nothing and returns the default (0, GL_FALSE, NULL).
//! * The context is locked for the call (`Mutex`), so one context made current on two
//!   threads cannot race: their calls are serialised. (OSMesa does not promise that; here
//!   it is simply true.)
//! * Contexts handed to C are registered in `LIVE`; a handle is only ever looked up there,
//!   never dereferenced, so a NULL, stale or garbage `OSMesaContext` is recognised as such.

use crate::context::{Bound, OsContext};
use glemu::Context;
use std::cell::RefCell;
use std::sync::{Arc, Mutex, MutexGuard};

pub use glemu_ffi::CDefault;

thread_local! {
    /// This thread's current context (OSMesaMakeCurrent), holding it alive while current.
    static CURRENT: RefCell<Option<Arc<OsContext>>> = const { RefCell::new(None) };
}

/// Every context created and not yet destroyed. A handle is the address of its entry.
static LIVE: Mutex<Vec<Arc<OsContext>>> = Mutex::new(Vec::new());

fn lock<T>(m: &Mutex<T>) -> MutexGuard<'_, T> {
    // A panic while a context was locked poisons it; the state is still memory-safe, and
    // a GL context must stay usable, so the poison is ignored.
    m.lock().unwrap_or_else(|e| e.into_inner())
}

/// Run `f`, turning a panic into `R::c_default()` (glemu_ffi's guard).
pub fn guard<R: CDefault>(f: impl FnOnce() -> R) -> R {
    glemu_ffi::guard("libOSMesa (glemu)", f)
}

/// Run `f` on the locked current context and its binding; default without one.
pub fn with_bound<R: CDefault>(f: impl FnOnce(&mut Bound) -> R) -> R {
    guard(|| match current() {
        Some(ctx) => {
            let mut b = ctx.lock();
            if b.destroyed {
                return R::c_default();
            }
            f(&mut b)
        }
        None => R::c_default(),
    })
}

/// Run `f` on the locked current GL context; default without one.
pub fn with_gl<R: CDefault>(f: impl FnOnce(&mut Context) -> R) -> R {
    with_bound(|b| f(&mut b.gl))
}

/// The body of every unimplemented entry point: records GL_INVALID_OPERATION through
/// [`Context::unsupported`] and returns the default.
pub fn unsupported<R: CDefault>(name: &str) -> R {
    with_gl(|c| {
        c.unsupported(name);
        R::c_default()
    })
}

/// This thread's current context.
pub fn current() -> Option<Arc<OsContext>> {
    CURRENT.try_with(|c| c.try_borrow().ok().and_then(|c| c.clone())).ok().flatten()
}

/// Make `ctx` current on this thread (None: release). Returns the previous one.
pub fn set_current(ctx: Option<Arc<OsContext>>) -> Option<Arc<OsContext>> {
    CURRENT
        .try_with(|c| c.try_borrow_mut().ok().map(|mut c| std::mem::replace(&mut *c, ctx)))
        .ok()
        .flatten()
        .flatten()
}

impl OsContext {
    /// Lock the context for one call.
    pub fn lock(&self) -> MutexGuard<'_, Bound> {
        lock(&self.bound)
    }

    /// The opaque handle C sees.
    pub fn handle(self: &Arc<Self>) -> *mut crate::osmesa::osmesa_context {
        Arc::as_ptr(self) as *mut crate::osmesa::osmesa_context
    }
}

/// Register a new context; returns its handle.
pub fn register(ctx: OsContext) -> *mut crate::osmesa::osmesa_context {
    let ctx = Arc::new(ctx);
    let h = ctx.handle();
    lock(&LIVE).push(ctx);
    h
}

/// The live context behind `handle` (None for NULL, destroyed or unknown handles).
pub fn lookup(handle: *const crate::osmesa::osmesa_context) -> Option<Arc<OsContext>> {
    if handle.is_null() {
        return None;
    }
    lock(&LIVE).iter().find(|c| std::ptr::eq(c.handle(), handle)).cloned()
}

/// Unregister `handle`; returns the context (it is freed when its last user lets go:
/// a thread where it is still current keeps it alive; `Bound::destroyed` makes its calls
/// no-ops).
pub fn unregister(handle: *const crate::osmesa::osmesa_context) -> Option<Arc<OsContext>> {
    let mut live = lock(&LIVE);
    let i = live.iter().position(|c| std::ptr::eq(c.handle(), handle))?;
    Some(live.swap_remove(i))
}
