//! Point parameters (glPointParameter, §3.4): errors, queries, glPushAttrib(POINT_BIT),
//! display lists, and the derived size in pixels (the spec's radial eye distance; the
//! conformance scene `point_params` compares sizes with llvmpipe where the two agree).

use crate::{ctx, run};
use glemu::gl_enums as gl;
use glemu::{Cmd, P4};

fn pp(pname: u32, v: [f32; 4], vector: bool) -> Cmd {
    Cmd::PointParameter { pname, p: P4::F(v), vector }
}
fn floats(c: &mut glemu::Context, pname: u32) -> Vec<f32> {
    c.get(pname).unwrap().to_floats().collect()
}

#[test]
fn initial_values_table_6_12() {
    let mut c = ctx(4, 4);
    assert_eq!(floats(&mut c, gl::POINT_SIZE_MIN), vec![0.0]);
    assert_eq!(floats(&mut c, gl::POINT_SIZE_MAX), vec![255.0], "the largest supported size");
    assert_eq!(floats(&mut c, gl::POINT_FADE_THRESHOLD_SIZE), vec![1.0]);
    assert_eq!(floats(&mut c, gl::POINT_DISTANCE_ATTENUATION), vec![1.0, 0.0, 0.0]);
}

#[test]
fn errors() {
    let mut c = ctx(4, 4);
    for pname in [gl::POINT_SIZE_MIN, gl::POINT_SIZE_MAX, gl::POINT_FADE_THRESHOLD_SIZE] {
        assert_eq!(run(&mut c, &[pp(pname, [-1.0, 0.0, 0.0, 0.0], false)]), gl::INVALID_VALUE, "{pname:#x} < 0");
        assert_eq!(run(&mut c, &[pp(pname, [f32::NAN, 0.0, 0.0, 0.0], true)]), gl::INVALID_VALUE, "{pname:#x} NaN");
    }
    assert_eq!(floats(&mut c, gl::POINT_SIZE_MIN), vec![0.0], "failed calls change nothing");
    assert_eq!(run(&mut c, &[pp(gl::POINT_SIZE, [2.0; 4], false)]), gl::INVALID_ENUM);
    // The attenuation's three values: the …v forms only (Mesa reads them from the scalar).
    assert_eq!(run(&mut c, &[pp(gl::POINT_DISTANCE_ATTENUATION, [2.0, 0.0, 0.0, 0.0], false)]), gl::INVALID_ENUM);
    // Point sprites are not rendered: their parameter is refused like an unknown one.
    let origin = Cmd::PointParameter { pname: gl::POINT_SPRITE_COORD_ORIGIN, p: P4::I([gl::LOWER_LEFT as i32, 0, 0, 0]), vector: false };
    assert_eq!(run(&mut c, &[origin]), gl::INVALID_ENUM);
    // Allowed values, integer forms too; between Begin and End: INVALID_OPERATION.
    assert_eq!(run(&mut c, &[
        pp(gl::POINT_SIZE_MIN, [0.0; 4], false),
        Cmd::PointParameter { pname: gl::POINT_SIZE_MAX, p: P4::I([7, 0, 0, 0]), vector: false },
        Cmd::PointParameter { pname: gl::POINT_DISTANCE_ATTENUATION, p: P4::I([1, 2, 3, 0]), vector: true },
        pp(gl::POINT_FADE_THRESHOLD_SIZE, [0.5, 0.0, 0.0, 0.0], true),
    ]), gl::NO_ERROR);
    assert_eq!(floats(&mut c, gl::POINT_SIZE_MAX), vec![7.0]);
    assert_eq!(floats(&mut c, gl::POINT_DISTANCE_ATTENUATION), vec![1.0, 2.0, 3.0]);
    assert_eq!(floats(&mut c, gl::POINT_FADE_THRESHOLD_SIZE), vec![0.5]);
    c.submit(Cmd::Begin(gl::POINTS));
    assert_eq!(run(&mut c, &[pp(gl::POINT_SIZE_MIN, [1.0; 4], false)]), gl::INVALID_OPERATION);
    c.submit(Cmd::End);
}

#[test]
fn point_bit_and_display_lists() {
    let mut c = ctx(4, 4);
    run(&mut c, &[
        Cmd::PushAttrib(gl::POINT_BIT),
        pp(gl::POINT_SIZE_MIN, [2.0; 4], false),
        pp(gl::POINT_DISTANCE_ATTENUATION, [0.0, 1.0, 0.0, 0.0], true),
        Cmd::PopAttrib,
    ]);
    assert_eq!(floats(&mut c, gl::POINT_SIZE_MIN), vec![0.0]);
    assert_eq!(floats(&mut c, gl::POINT_DISTANCE_ATTENUATION), vec![1.0, 0.0, 0.0]);
    c.new_list(1, gl::COMPILE);
    run(&mut c, &[pp(gl::POINT_SIZE_MAX, [9.0; 4], false)]);
    c.end_list();
    assert_eq!(floats(&mut c, gl::POINT_SIZE_MAX), vec![255.0], "COMPILE does not execute");
    run(&mut c, &[Cmd::CallList(1)]);
    assert_eq!(floats(&mut c, gl::POINT_SIZE_MAX), vec![9.0]);
}

/// Pixels a white point at eye position `eye` makes white in a 64² buffer (black), frustum ±1 at 1.
fn covered(extra: &[Cmd], eye: [f32; 3], viewport: (i32, i32)) -> usize {
    let mut c = ctx(64, 64);
    run(&mut c, &[
        Cmd::MatrixMode(gl::PROJECTION),
        Cmd::Frustum([-1.0, 1.0, -1.0, 1.0, 1.0, 10.0]),
        Cmd::MatrixMode(gl::MODELVIEW),
        Cmd::Viewport(0, 0, viewport.0, viewport.1),
        Cmd::ClearColor([0.0; 4]),
        Cmd::Clear(gl::COLOR_BUFFER_BIT),
        Cmd::Color([1.0; 4]),
    ]);
    run(&mut c, extra);
    assert_eq!(run(&mut c, &[Cmd::Begin(gl::POINTS), Cmd::Vertex([eye[0], eye[1], eye[2], 1.0]), Cmd::End]), gl::NO_ERROR);
    let mut px = vec![0u8; 64 * 64 * 4];
    c.read_pixels(0, 0, 64, 64, gl::RGBA, gl::UNSIGNED_BYTE, &mut px);
    px.chunks_exact(4).filter(|p| p[0] == 255).count()
}

#[test]
fn derived_size_uses_the_eye_distance() {
    let att = |a: [f32; 3]| pp(gl::POINT_DISTANCE_ATTENUATION, [a[0], a[1], a[2], 0.0], true);
    let quad = [Cmd::PointSize(8.0), att([0.0, 0.0, 1.0 / 16.0])];
    // On the axis at distance 4: 8 · √(16 / 16) = 8 → 8 × 8.
    assert_eq!(covered(&quad, [0.0, 0.0, -4.0], (64, 64)), 64);
    // At (3, 0, −4) the distance is 5 (§3.4: from the eye, not |z_eye| as Mesa takes it,
    // which gives 8 × 8 there): 8 · 4/5 = 6.4 → 6 × 6.
    assert_eq!(covered(&quad, [3.0, 0.0, -4.0], (64, 64)), 36);
    // Clamped to POINT_SIZE_MIN / MAX.
    let min = [Cmd::PointSize(8.0), att([0.0, 0.0, 1.0]), pp(gl::POINT_SIZE_MIN, [3.0; 4], false)];
    assert_eq!(covered(&min, [0.0, 0.0, -4.0], (64, 64)), 9);
    let max = [Cmd::PointSize(8.0), pp(gl::POINT_SIZE_MAX, [5.0; 4], false)];
    assert_eq!(covered(&max, [0.0, 0.0, -4.0], (64, 64)), 25, "the clamp applies without attenuation too");
    // No fade without multisampling (§3.4): full alpha below the threshold.
    let fade = [Cmd::PointSize(2.0), pp(gl::POINT_FADE_THRESHOLD_SIZE, [20.0; 4], false), Cmd::Enable(gl::BLEND),
        Cmd::BlendFuncSeparate(gl::SRC_ALPHA, gl::ONE_MINUS_SRC_ALPHA, gl::ONE, gl::ZERO)];
    assert_eq!(covered(&fade, [0.0, 0.0, -4.0], (64, 64)), 4);
    // A wide attenuated point is not clipped to the viewport (§3.4: only its vertex is
    // clipped; llvmpipe clips the square to the viewport, 32 × 32 here).
    let wide = [Cmd::PointSize(50.0), att([1.0, 0.0001, 0.0])];
    assert_eq!(covered(&wide, [0.0, 0.0, -4.0], (32, 32)), 41 * 41);
}
