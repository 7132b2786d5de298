//! Threads and contexts through the C functions.
//!
//! What glemu does (capi/osmesa/src/boundary.rs, lib.rs):
//! * The current context is thread-local (OSMesa's rule): OSMesaMakeCurrent on one thread
//!   does not change what is current on another.
//! * Each context is an `Arc<OsContext>` holding a `Mutex` around the GL context and its
//!   buffer binding; every gl* call locks it for the duration of the call. Two contexts on two
//!   threads therefore run fully in parallel (they share only the pool of parked renderer
//!   helper threads, src/fragment/workers.rs, which hands each flush its own helpers).
//! * One context current on two threads is allowed and memory-safe: calls are serialised by
//!   the lock, each call is atomic, but the threads' call *sequences* interleave (GL state,
//!   glBegin/glEnd, the error flag are all shared). The buffer binding belongs to the
//!   context, so the last OSMesaMakeCurrent on any thread chooses the buffer for all of them
//!   (as in Mesa). Mesa's OSMesa documents no locking for this case; glemu simply makes every
//!   call atomic.

mod common;
use common::*;
use std::sync::{Arc, Barrier};

/// With the full-window backdrop, a frame's estimated fragments (half each triangle's
/// bounding box) pass src/fragment/deferred.rs's PARALLEL_MIN_PIXELS (100 000), so both
/// contexts also use the shared helper-thread pool (seen with `strace -f`: two helper
/// threads start during the concurrent rounds; none without the backdrop).
const W: i32 = 384;
const H: i32 = 384;
const FRAMES: usize = 6;

/// A lit, depth-tested scene: a sphere of quad strips and a cube of quads under one
/// positional light, perspective; `variant` changes colours and light so the two threads'
/// pictures differ, `frame` the rotation.
fn scene(variant: usize, frame: usize) {
    let (r, g) = if variant == 0 { (0.9, 0.2) } else { (0.2, 0.9) };
    glClearColor(0.1, 0.1, 0.2 + 0.3 * variant as f32, 1.0);
    glClear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
    glEnable(gl::DEPTH_TEST);
    glEnable(gl::LIGHTING);
    glEnable(gl::LIGHT0);
    glEnable(gl::NORMALIZE);
    glMatrixMode(gl::PROJECTION);
    glLoadIdentity();
    glFrustum(-1.0, 1.0, -1.0, 1.0, 1.5, 20.0);
    glMatrixMode(gl::MODELVIEW);
    glLoadIdentity();
    let light = [if variant == 0 { 2.0 } else { -2.0 }, 3.0, 2.0, 1.0];
    let diffuse = [r, g, 0.3, 1.0];
    let spec = [1.0f32, 1.0, 1.0, 1.0];
    // SAFETY: four floats each.
    unsafe {
        glLightfv(gl::LIGHT0, gl::POSITION, light.as_ptr());
        glMaterialfv(gl::FRONT, gl::AMBIENT_AND_DIFFUSE, diffuse.as_ptr());
        glMaterialfv(gl::FRONT, gl::SPECULAR, spec.as_ptr());
    }
    glMaterialf(gl::FRONT, gl::SHININESS, 20.0);
    // A lit backdrop covering the window, at the far end of the depth range.
    glPushMatrix();
    glMatrixMode(gl::PROJECTION);
    glPushMatrix();
    glLoadIdentity();
    glBegin(gl::QUADS);
    glNormal3f(0.0, 0.3, 1.0);
    for (x, y) in [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
        glVertex3f(x, y, 0.999);
    }
    glEnd();
    glPopMatrix();
    glMatrixMode(gl::MODELVIEW);
    glPopMatrix();
    glTranslatef(0.0, 0.0, -5.0);
    glRotatef(15.0 * frame as f32, 0.3, 1.0, 0.0);
    // Sphere, radius 1.2, left.
    glPushMatrix();
    glTranslatef(-0.9, 0.0, 0.0);
    let (slices, stacks) = (16, 10);
    for i in 0..stacks {
        let lat = |k: usize| std::f32::consts::PI * (-0.5 + k as f32 / stacks as f32);
        glBegin(gl::QUAD_STRIP);
        for j in 0..=slices {
            let lon = 2.0 * std::f32::consts::PI * j as f32 / slices as f32;
            for k in [i + 1, i] {
                let (x, y, z) = (lon.cos() * lat(k).cos(), lon.sin() * lat(k).cos(), lat(k).sin());
                glNormal3f(x, y, z);
                glVertex3f(1.2 * x, 1.2 * y, 1.2 * z);
            }
        }
        glEnd();
    }
    glPopMatrix();
    // Cube, right, one normal a face.
    glTranslatef(1.2, 0.0, 0.0);
    glRotatef(30.0, 1.0, 0.0, 0.0);
    let faces: [([f32; 3], [[f32; 3]; 4]); 6] = [
        ([0.0, 0.0, 1.0], [[-1., -1., 1.], [1., -1., 1.], [1., 1., 1.], [-1., 1., 1.]]),
        ([0.0, 0.0, -1.0], [[-1., -1., -1.], [-1., 1., -1.], [1., 1., -1.], [1., -1., -1.]]),
        ([1.0, 0.0, 0.0], [[1., -1., -1.], [1., 1., -1.], [1., 1., 1.], [1., -1., 1.]]),
        ([-1.0, 0.0, 0.0], [[-1., -1., -1.], [-1., -1., 1.], [-1., 1., 1.], [-1., 1., -1.]]),
        ([0.0, 1.0, 0.0], [[-1., 1., -1.], [-1., 1., 1.], [1., 1., 1.], [1., 1., -1.]]),
        ([0.0, -1.0, 0.0], [[-1., -1., -1.], [1., -1., -1.], [1., -1., 1.], [-1., -1., 1.]]),
    ];
    glBegin(gl::QUADS);
    for (n, quad) in faces {
        glNormal3f(n[0], n[1], n[2]);
        for v in quad {
            glVertex3f(0.6 * v[0], 0.6 * v[1], 0.6 * v[2]);
        }
    }
    glEnd();
    glFinish();
}

/// Render `FRAMES` frames of `variant` on a fresh context current on this thread; the
/// barrier (if any) is passed by both threads before the first frame.
fn render(variant: usize, start: Option<&Barrier>) -> Vec<Vec<u8>> {
    let s = Session::rgba(W, H, 0);
    let renderer = glGetString(gl::RENDERER);
    assert!(!renderer.is_null());
    // SAFETY: glGetString returns a NUL-terminated string.
    let name = unsafe { std::ffi::CStr::from_ptr(renderer.cast()) }.to_string_lossy().into_owned();
    assert!(name.contains("glemu"), "renderer {name}");
    if let Some(b) = start {
        b.wait();
    }
    let frames = (0..FRAMES)
        .map(|f| {
            scene(variant, f);
            assert_eq!(glGetError(), 0, "variant {variant} frame {f}");
            s.buf.clone()
        })
        .collect();
    frames
}

#[test]
fn two_contexts_on_two_threads_render_as_one_at_a_time() {
    let alone: Vec<Vec<Vec<u8>>> = (0..2).map(|v| render(v, None)).collect();
    // Not vacuous: the scene is lit (shades vary) and the variants and frames differ.
    let distinct = |img: &[u8]| {
        let mut px: Vec<&[u8]> = img.chunks(4).collect();
        px.sort();
        px.dedup();
        px.len()
    };
    assert!(distinct(&alone[0][0]) > 50, "a lit, shaded picture: {} colours", distinct(&alone[0][0]));
    assert_ne!(alone[0][0], alone[1][0]);
    assert_ne!(alone[0][0], alone[0][1]);

    for round in 0..3 {
        let start = Arc::new(Barrier::new(2));
        let threads: Vec<_> = (0..2)
            .map(|v| {
                let start = start.clone();
                std::thread::spawn(move || render(v, Some(&start)))
            })
            .collect();
        let together: Vec<Vec<Vec<u8>>> = threads.into_iter().map(|t| t.join().expect("thread")).collect();
        for v in 0..2 {
            for f in 0..FRAMES {
                assert!(together[v][f] == alone[v][f], "round {round}: variant {v} frame {f} differs when rendered concurrently");
            }
        }
    }
}

/// One context current on two threads at once: every call is atomic (serialised by the
/// context's lock), so names handed out by glGenLists / glGenTextures on both threads are
/// all distinct; state and the error flag are the context's, shared by both threads.
#[test]
fn one_context_on_two_threads_serialises_calls() {
    let s = Session::rgba(8, 8, 0);
    let (handle, buf) = (s.ctx as usize, s.buf.as_ptr() as usize);
    let start = Arc::new(Barrier::new(2));
    let threads: Vec<_> = (0..2)
        .map(|t| {
            let start = start.clone();
            std::thread::spawn(move || {
                // SAFETY: a live context and the session's 8×8 RGBA buffer, which outlives
                // the threads.
                let ok = unsafe { OSMesaMakeCurrent(handle as OSMesaContext, buf as *mut _, gl::UNSIGNED_BYTE, 8, 8) };
                assert_eq!(ok, GL_TRUE);
                start.wait();
                let mut lists = Vec::new();
                let mut textures = Vec::new();
                for _ in 0..500 {
                    lists.push(glGenLists(1));
                    let mut name = 0;
                    // SAFETY: room for one name.
                    unsafe { glGenTextures(1, &mut name) };
                    textures.push(name);
                    glEnable(gl::LIGHT1 + t as u32);
                    glFinish();
                }
                if t == 0 {
                    glEnable(0xdead); // INVALID_ENUM, recorded in the shared context
                }
                // SAFETY: releasing this thread's binding.
                unsafe { OSMesaMakeCurrent(std::ptr::null_mut(), std::ptr::null_mut(), 0, 0, 0) };
                (lists, textures)
            })
        })
        .collect();
    let (mut lists, mut textures) = (Vec::new(), Vec::new());
    for t in threads {
        let (l, x) = t.join().expect("no crash on either thread");
        lists.extend(l);
        textures.extend(x);
    }
    for (what, names) in [("list", &mut lists), ("texture", &mut textures)] {
        assert!(names.iter().all(|&n| n != 0), "a {what} name of 0");
        names.sort();
        names.dedup();
        assert_eq!(names.len(), 1000, "{what} names handed out twice: calls were not serialised");
    }
    // Still current here; the other threads' state and error are this context's.
    assert_eq!(OSMesaGetCurrentContext(), s.ctx);
    assert_eq!(glIsEnabled(gl::LIGHT1), GL_TRUE);
    assert_eq!(glIsEnabled(gl::LIGHT2), GL_TRUE);
    assert_eq!(glGetError(), gl::INVALID_ENUM);
    assert_eq!(glGetError(), 0);
}

/// The buffer binding belongs to the context: after another thread makes the same context
/// current on a second buffer, this thread's drawing goes there too.
#[test]
fn the_last_make_current_chooses_the_buffer_for_every_thread() {
    let s = Session::rgba(4, 4, 0);
    let mut other = vec![0u8; 4 * 4 * 4];
    let (handle, p) = (s.ctx as usize, other.as_mut_ptr() as usize);
    std::thread::spawn(move || {
        // SAFETY: a live context and a 4×4 RGBA buffer that outlives its use below.
        let ok = unsafe { OSMesaMakeCurrent(handle as OSMesaContext, p as *mut _, gl::UNSIGNED_BYTE, 4, 4) };
        assert_eq!(ok, GL_TRUE);
    })
    .join()
    .unwrap();
    glClearColor(1.0, 0.0, 0.0, 1.0);
    glClear(gl::COLOR_BUFFER_BIT);
    glFinish();
    assert!(other.chunks(4).all(|p| p == [255, 0, 0, 255]), "the second buffer was cleared");
    assert!(s.buf.iter().all(|&b| b == 0), "the first buffer was not");
    // Rebind to the session's buffer before `other` goes away.
    let (ctx, b) = (s.ctx, s.buf.as_ptr() as *mut std::ffi::c_void);
    // SAFETY: the session's own buffer, which outlives the context.
    assert_eq!(unsafe { OSMesaMakeCurrent(ctx, b, gl::UNSIGNED_BYTE, 4, 4) }, GL_TRUE);
    drop(other);
}
