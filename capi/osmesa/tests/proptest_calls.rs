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

/// The buffer-object rows do what they say through the C ABI: data uploaded with
/// glBufferData reads back with glGetBufferSubData, a glMapBuffer write lands in the store,
/// GL_BUFFER_MAPPED follows the map, and a vertex array at an offset into the buffer draws
/// (the harness passes offsets, never addresses, while a buffer is bound).
#[test]
fn buffer_rows_upload_map_and_draw() {
    use glemu::gl_enums as gl;
    use Call::*;
    count_panics();
    let before = panics();
    let seq = [
        GenBuffers(2),
        BindBuffer(gl::ARRAY_BUFFER, 1),
        BufferData(gl::ARRAY_BUFFER, 1024, false, gl::STATIC_DRAW),
        GetBufferSubData(gl::ARRAY_BUFFER, 4, 16),
        MapBuffer(gl::ARRAY_BUFFER, gl::READ_WRITE),
        GetBufferParameteriv(gl::ARRAY_BUFFER, gl::BUFFER_MAPPED),
        SetOffset(0),
        VertexPointer(2, gl::SHORT, 0),
        EnableClientState(gl::VERTEX_ARRAY),
        DrawArrays(gl::TRIANGLES, 0, 30),
        GetError,
        UnmapBuffer(gl::ARRAY_BUFFER),
        GetBufferSubData(gl::ARRAY_BUFFER, 0, 16),
        GetBufferParameteriv(gl::ARRAY_BUFFER, gl::BUFFER_MAPPED),
        // The mapped pattern as shorts spans ±32767.
        Ortho([-32768.0, 32768.0, -32768.0, 32768.0, -1.0, 1.0]),
        DrawArrays(gl::TRIANGLES, 0, 30),
        BindBuffer(gl::PIXEL_PACK_BUFFER, 2),
        BufferData(gl::PIXEL_PACK_BUFFER, 4096, true, gl::STREAM_READ),
        ReadPixels(0, 0, 4, 4, gl::RGBA, gl::UNSIGNED_BYTE),
        GetBufferSubData(gl::PIXEL_PACK_BUFFER, 0, 64),
        DeleteBuffers(1),
        DrawArrays(gl::TRIANGLES, 0, 30),
        GetError,
    ];
    let o = run(&seq);
    assert_eq!(panics(), before, "glemu panicked");
    let pixels: Vec<u8> = (0..20).map(|i| (i * 31 % 251) as u8).collect();
    assert_eq!(&o.reads[..16], &pixels[4..20], "glBufferData / glGetBufferSubData");
    assert_eq!(&o.reads[512..516], &1i32.to_le_bytes(), "GL_BUFFER_MAPPED while mapped");
    let mapped: Vec<u8> = (0..16).map(|i| (i * 7) as u8).collect();
    assert_eq!(&o.reads[516..532], &mapped[..], "the write through the mapped pointer");
    assert_eq!(&o.reads[1028..1032], &0i32.to_le_bytes(), "GL_BUFFER_MAPPED after unmapping");
    assert_eq!(o.errors, [gl::INVALID_OPERATION, 0, 0], "drawing from the mapped buffer, then none");
    assert!(o.color.iter().any(|&b| b != 0x55), "the buffer-backed array drew");
    // The pack buffer's 4×4 RGBA readback equals the colour buffer's first row's first pixels.
    let row0 = &o.color[..16];
    assert_eq!(&o.reads[16 * 1024 + 1032..16 * 1024 + 1032 + 16], row0, "glReadPixels into the pack buffer");
}

/// The framebuffer-object rows do what they say: a renderbuffer framebuffer is cleared red
/// (the window stays as it was), read back, blitted into the window; an incomplete one gives
/// INVALID_FRAMEBUFFER_OPERATION; queries record their values.
#[test]
fn framebuffer_rows_render_read_and_blit() {
    use glemu::gl_enums as gl;
    use Call::*;
    count_panics();
    let before = panics();
    let seq = [
        GenFramebuffers(1),
        GenRenderbuffers(2),
        BindFramebuffer(gl::FRAMEBUFFER, 1),
        CheckFramebufferStatus(gl::FRAMEBUFFER),
        Clear(gl::COLOR_BUFFER_BIT),
        GetError,
        BindRenderbuffer(gl::RENDERBUFFER, 1),
        RenderbufferStorage(gl::RENDERBUFFER, 0, gl::RGBA8, 8, 8),
        FramebufferRenderbuffer(gl::FRAMEBUFFER, gl::COLOR_ATTACHMENT0, gl::RENDERBUFFER, 1),
        BindRenderbuffer(gl::RENDERBUFFER, 2),
        // 8 samples: above MAX_SAMPLES (4), INVALID_VALUE.
        RenderbufferStorage(gl::RENDERBUFFER, 8, gl::DEPTH24_STENCIL8, 8, 8),
        GetError,
        RenderbufferStorage(gl::RENDERBUFFER, 0, gl::DEPTH24_STENCIL8, 8, 8),
        FramebufferRenderbuffer(gl::FRAMEBUFFER, gl::DEPTH_STENCIL_ATTACHMENT, gl::RENDERBUFFER, 2),
        CheckFramebufferStatus(gl::FRAMEBUFFER),
        GetFramebufferAttachmentParameteriv(gl::FRAMEBUFFER, gl::DEPTH_STENCIL_ATTACHMENT, gl::FRAMEBUFFER_ATTACHMENT_OBJECT_NAME),
        GetRenderbufferParameteriv(gl::RENDERBUFFER_STENCIL_SIZE),
        ClearColor([1.0, 0.0, 0.0, 1.0]),
        Clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT | gl::STENCIL_BUFFER_BIT),
        ReadPixels(0, 0, 1, 1, gl::RGBA, gl::UNSIGNED_BYTE),
        BindFramebuffer(gl::DRAW_FRAMEBUFFER, 0),
        BlitFramebuffer([0, 0, 8, 8, 0, 0, 4, 4], gl::COLOR_BUFFER_BIT, gl::LINEAR),
        GetError,
    ];
    let o = run(&seq);
    assert_eq!(panics(), before, "glemu panicked");
    assert_eq!(&o.reads[0..4], &gl::FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT.to_le_bytes());
    assert_eq!(&o.reads[4..8], &gl::FRAMEBUFFER_COMPLETE.to_le_bytes());
    assert_eq!(&o.reads[8..12], &2i32.to_le_bytes(), "the depth-stencil attachment's name");
    assert_eq!(&o.reads[12..16], &8i32.to_le_bytes(), "8 stencil bits");
    assert_eq!(&o.reads[16..20], &[255, 0, 0, 255], "the framebuffer object's pixel");
    assert_eq!(o.errors, [gl::INVALID_FRAMEBUFFER_OPERATION, gl::INVALID_VALUE, 0, 0], "incomplete clear, 8 samples, then none");
    // The window: red where the blit wrote (4 × 4 at the origin), untouched (0x55) elsewhere.
    let w = 16usize;
    assert_eq!(&o.color[..4], &[255, 0, 0, 255], "blitted");
    assert_eq!(&o.color[4 * (5 * w + 5)..4 * (5 * w + 5) + 4], &[0x55; 4], "outside the blit");
}
