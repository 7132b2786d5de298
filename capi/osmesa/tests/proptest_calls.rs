//! Property test over random sequences (1..200 calls) of ~100 GL entry points with random
//! arguments (tests/calls: the table, and the in-test buffers that keep every pointer within
//! GL's contract), run through the C functions on a real OSMesa context:
//!
//! * no panic happens inside glemu (the boundary would swallow it, so a panic hook counts
//!   them) and the process survives;
//! * every glGetError value is one of GL's codes, and after glGetError has been read once it
//!   returns GL_NO_ERROR (glemu keeps one error flag, as Mesa does);
//! * the same sequence on a fresh context gives the same framebuffer bytes, the same
//!   glReadPixels results and the same errors (determinism, with the helper threads of the
//!   deferred renderer at whatever GLEMU_THREADS says).
//!
//! 256 cases by default (well under a second on the development VM); PROPTEST_CASES=N runs more.

mod calls;
use calls::*;
use proptest::prelude::*;
use std::sync::atomic::{AtomicUsize, Ordering};

thread_local! {
    /// Panics on this (test) thread.
    static PANICS: std::cell::Cell<usize> = const { std::cell::Cell::new(0) };
}
/// Panics on glemu's renderer helper threads ("glemu-raster", src/fragment/workers.rs),
/// which work for whichever thread flushed.
static HELPER_PANICS: AtomicUsize = AtomicUsize::new(0);

/// Count every panic, also those the C boundary catches (and print them as usual). Test
/// threads count their own, so the deliberately panicking ignored tests, when run, do
/// not disturb the others.
fn count_panics() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        let default = std::panic::take_hook();
        std::panic::set_hook(Box::new(move |info| {
            if std::thread::current().name().is_some_and(|n| n.starts_with("glemu")) {
                HELPER_PANICS.fetch_add(1, Ordering::SeqCst);
            } else {
                PANICS.with(|p| p.set(p.get() + 1));
            }
            default(info);
        }));
    });
}

/// Panics so far (this thread's and the helpers').
fn panics() -> usize {
    PANICS.with(|p| p.get()) + HELPER_PANICS.load(Ordering::SeqCst)
}

/// One call: an opcode and the bytes its arguments are decoded from (so proptest shrinks
/// both the sequence and each call's arguments).
fn call() -> impl Strategy<Value = Call> {
    (any::<u8>(), proptest::collection::vec(any::<u8>(), 32))
        .prop_map(|(op, args)| Call::decode(op, &mut Src::new(&args)))
}

fn cases() -> u32 {
    std::env::var("PROPTEST_CASES").ok().and_then(|v| v.parse().ok()).unwrap_or(256)
}

fn check(seq: &[Call], avoid_known_bugs: bool) -> Result<(), TestCaseError> {
    count_panics();
    let before = panics();
    let a = run_with(seq, avoid_known_bugs);
    let b = run_with(seq, avoid_known_bugs);
    prop_assert_eq!(panics(), before, "a panic inside glemu (see stderr)");
    prop_assert_eq!(a.bad_error, None, "glGetError returned a value that is not a GL error code");
    prop_assert_eq!(a.after, 0, "glGetError right after glGetError");
    prop_assert_eq!(&a.errors, &b.errors, "errors differ between two runs");
    prop_assert!(a.color == b.color, "framebuffer differs between two runs");
    prop_assert!(a.reads == b.reads, "glReadPixels results differ between two runs");
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: cases(), ..ProptestConfig::default() })]

    /// The whole call table (calls::known_bug is empty now: the bugs it filtered are fixed).
    #[test]
    fn random_call_sequences_are_safe_and_deterministic(seq in proptest::collection::vec(call(), 1..200)) {
        check(&seq, false)?;
    }
}

/// Regression (found by the property test): a zero-width sub-image with GL_UNPACK_ROW_LENGTH
/// 5 panicked in src/texture/unpack.rs (`layout` gives 0 bytes for width 0, the row loop
/// still sliced row j); the boundary turned it into a silent no-op. Fixed: nothing is read,
/// and the call's own checks give the error (texture 0 has no level 0, a negative offset).
#[test]
fn zero_width_tex_sub_image_does_not_panic() {
    use glemu::gl_enums as gl;
    use Call::*;
    count_panics();
    let before = panics();
    let seq = [
        PixelStorei(gl::UNPACK_ROW_LENGTH, 5),
        TexSubImage2D { target: gl::TEXTURE_2D, level: 0, x: -2, y: -2, w: 0, h: 2, fmt: gl::RGBA, ty: gl::UNSIGNED_BYTE },
    ];
    let o = run(&seq);
    assert_eq!(panics(), before, "glemu panicked");
    assert_ne!(o.errors, [0], "an error is expected: no level 0 / negative offset");
}

/// The table is not vacuous: a short hand-made sequence draws, and errors are seen.
#[test]
fn the_harness_draws_and_records_errors() {
    use Call::*;
    let seq = [
        ClearColor([0.0, 0.0, 1.0, 1.0]),
        Clear(glemu::gl_enums::COLOR_BUFFER_BIT),
        Begin(glemu::gl_enums::TRIANGLES),
        Color4f([1.0, 0.0, 0.0, 1.0]),
        Vertex2f(-1.0, -1.0),
        Vertex2f(3.0, -1.0),
        Vertex2f(-1.0, 3.0),
        Enable(0xdead), // INVALID_OPERATION inside Begin/End
        End,
        GetError,
        Enable(0xdead),
    ];
    let o = run(&seq);
    assert_eq!(&o.color[..4], &[255, 0, 0, 255], "the triangle covers the buffer");
    assert_eq!(o.errors, [0x502, 0x500]);
    assert_eq!(o.after, 0);
    // Decoding arbitrary bytes yields calls (and never panics).
    let calls = decode_all(&[7, 200, 13, 0, 255, 36, 3, 43, 1, 2, 3, 39], 200);
    assert!(!calls.is_empty());
}

/// Regression (found by the property test, fixed in c6f2f65): GL_GENERATE_MIPMAP on, then a
/// 2×0 level 0 (NULL pixels) panicked in src/texture/mipmap.rs (`next_level` averaged
/// texels of the empty level). GL: a zero-sized image is legal (the texture is
/// incomplete); nothing to generate, no error.
#[test]
fn zero_sized_level_with_generate_mipmap_does_not_panic() {
    use glemu::gl_enums as gl;
    use Call::*;
    count_panics();
    let before = panics();
    let seq = [
        TexParameteri(gl::TEXTURE_2D, gl::GENERATE_MIPMAP, 1),
        TexImage2D { target: gl::TEXTURE_2D, level: 0, ifmt: gl::RGBA as i32, w: 2, h: 0, border: 0, fmt: gl::RGBA, ty: gl::UNSIGNED_BYTE, null: true },
    ];
    let o = run(&seq);
    assert_eq!(panics(), before, "glemu panicked");
    assert_eq!(o.errors, [0]);
}

/// Regression, the same from glCopyTexImage2D: a 2×4 copy with border 1 has inner width 0.
#[test]
fn copy_of_zero_inner_width_with_generate_mipmap_does_not_panic() {
    use glemu::gl_enums as gl;
    use Call::*;
    count_panics();
    let before = panics();
    let seq = [
        TexParameteri(gl::TEXTURE_2D, gl::GENERATE_MIPMAP, 1),
        CopyTexImage2D { target: gl::TEXTURE_2D, level: 0, ifmt: gl::RGB, x: -4, y: -4, w: 2, h: 4, border: 1 },
    ];
    let o = run(&seq);
    assert_eq!(panics(), before, "glemu panicked");
    assert_eq!(o.errors, [0]);
}

/// The random sequences reach the pixels: over 200 pseudo-random sequences of 150 calls
/// (a fixed LCG, so the figure is reproducible) a good share changes the colour buffer
/// from its fill, and both errors and NO_ERROR are seen. Measured when written: 106/200
/// changed the buffer (the rest end inside glBegin or a glNewList, behind a zero colour
/// mask or viewport, or with NaN matrices); the bound leaves room for table changes.
#[test]
fn random_sequences_are_not_vacuous() {
    let mut x: u64 = 0x9e37_79b9_7f4a_7c15;
    let mut byte = || {
        x = x.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        (x >> 33) as u8
    };
    let (mut drawn, mut errors, mut clean) = (0, 0, 0);
    for _ in 0..200 {
        let seq: Vec<Call> = (0..150)
            .map(|_| {
                let op = byte();
                let args: Vec<u8> = (0..32).map(|_| byte()).collect();
                Call::decode(op, &mut Src::new(&args))
            })
            .collect();
        let o = run_with(&seq, true);
        drawn += usize::from(o.color.iter().any(|&b| b != 0x55));
        errors += o.errors.iter().filter(|&&e| e != 0).count();
        clean += o.errors.iter().filter(|&&e| e == 0).count();
    }
    println!("{drawn}/200 sequences changed the colour buffer; glGetError: {errors} errors, {clean} NO_ERROR");
    assert!(drawn >= 80, "only {drawn}/200 sequences changed the colour buffer");
    assert!(errors > 0 && clean > 0, "errors {errors}, NO_ERROR {clean}");
}
