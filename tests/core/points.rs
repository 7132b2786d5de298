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
    // POINT_SPRITE_COORD_ORIGIN: LOWER_LEFT or UPPER_LEFT, else INVALID_VALUE (as Mesa).
    let origin = |e: u32| Cmd::PointParameter { pname: gl::POINT_SPRITE_COORD_ORIGIN, p: P4::I([e as i32, 0, 0, 0]), vector: false };
    assert_eq!(run(&mut c, &[origin(gl::LINEAR)]), gl::INVALID_VALUE);
    assert_eq!(c.get(gl::POINT_SPRITE_COORD_ORIGIN).unwrap().to_ints().next(), Some(gl::UPPER_LEFT as i32), "initial value");
    assert_eq!(run(&mut c, &[origin(gl::LOWER_LEFT)]), gl::NO_ERROR);
    assert_eq!(c.get(gl::POINT_SPRITE_COORD_ORIGIN).unwrap().to_ints().next(), Some(gl::LOWER_LEFT as i32));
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

/// Point sprites (GL 2.0 §3.4.1): POINT_SPRITE (point/enable), COORD_REPLACE per unit and
/// POINT_SPRITE_COORD_ORIGIN, all in POINT_BIT; the coordinates a sprite's fragments get.
#[test]
fn point_sprite_state_and_coordinates() {
    let mut c = ctx(4, 4);
    let replace = |on: i32| Cmd::TexEnv { target: gl::POINT_SPRITE, pname: gl::COORD_REPLACE, p: P4::I([on, 0, 0, 0]), vector: false };
    assert!(!c.is_enabled(gl::POINT_SPRITE));
    run(&mut c, &[Cmd::ActiveTexture(gl::TEXTURE1), replace(1)]);
    assert_eq!(c.get_tex_env(gl::POINT_SPRITE, gl::COORD_REPLACE).unwrap().to_ints().next(), Some(1));
    run(&mut c, &[Cmd::ActiveTexture(gl::TEXTURE0)]);
    assert_eq!(c.get_tex_env(gl::POINT_SPRITE, gl::COORD_REPLACE).unwrap().to_ints().next(), Some(0), "per unit");
    run(&mut c, &[Cmd::PushAttrib(gl::POINT_BIT), Cmd::Enable(gl::POINT_SPRITE), replace(1), Cmd::PopAttrib]);
    assert!(!c.is_enabled(gl::POINT_SPRITE), "POINT_BIT restores POINT_SPRITE");
    assert_eq!(c.get_tex_env(gl::POINT_SPRITE, gl::COORD_REPLACE).unwrap().to_ints().next(), Some(0), "and COORD_REPLACE");
    run(&mut c, &[Cmd::PushAttrib(gl::ENABLE_BIT), Cmd::Enable(gl::POINT_SPRITE), Cmd::PopAttrib]);
    assert!(!c.is_enabled(gl::POINT_SPRITE), "ENABLE_BIT too");
    assert_eq!(c.get_error(), gl::NO_ERROR);

    // A size-4 sprite at (8, 8) of a 16² buffer, unit 0 replaced, t from the top (UPPER_LEFT):
    // its fragments are the 4 × 4 pixels 6..9 and their s are ½ + (x + ½ − 8)/4.
    let mut c = ctx(16, 16);
    let tex: Vec<u8> = (0..16u8).flat_map(|i| [i * 16, 0, 0, 255]).collect();
    c.tex_image(2, gl::TEXTURE_2D, 0, gl::RGBA as i32, 16, 1, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(&tex));
    run(&mut c, &[
        Cmd::MatrixMode(gl::PROJECTION),
        Cmd::Ortho([0.0, 16.0, 0.0, 16.0, -1.0, 1.0]),
        Cmd::MatrixMode(gl::MODELVIEW),
        Cmd::ClearColor([0.0, 0.0, 0.0, 0.0]),
        Cmd::Clear(gl::COLOR_BUFFER_BIT),
        Cmd::TexParameter(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, P4::I([gl::NEAREST as i32, 0, 0, 0]), false),
        Cmd::TexParameter(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, P4::I([gl::NEAREST as i32, 0, 0, 0]), false),
        Cmd::TexEnv { target: gl::TEXTURE_ENV, pname: gl::TEXTURE_ENV_MODE, p: P4::I([gl::REPLACE as i32, 0, 0, 0]), vector: false },
        Cmd::Enable(gl::TEXTURE_2D),
        Cmd::Enable(gl::POINT_SPRITE),
        replace(1),
        Cmd::PointSize(4.0),
        Cmd::Begin(gl::POINTS),
        Cmd::TexCoord(gl::TEXTURE0, [0.99, 0.0, 0.0, 1.0]),
        Cmd::Vertex([8.0, 8.0, 0.0, 1.0]),
        Cmd::End,
    ]);
    assert_eq!(c.get_error(), gl::NO_ERROR);
    let mut px = vec![0u8; 16 * 16 * 4];
    c.read_pixels(0, 0, 16, 16, gl::RGBA, gl::UNSIGNED_BYTE, &mut px);
    let covered: Vec<(usize, usize)> = (0..256).filter(|i| px[4 * i + 3] != 0).map(|i| (i % 16, i / 16)).collect();
    let want: Vec<(usize, usize)> = (6..10).flat_map(|y| (6..10).map(move |x| (x, y))).collect();
    assert_eq!(covered, want);
    for x in 6..10usize {
        let s = 0.5 + (x as f32 + 0.5 - 8.0) / 4.0;
        let texel = (s * 16.0).floor() as u8;
        assert_eq!(px[4 * (8 * 16 + x)], texel * 16, "s at x = {x}");
    }
}

/// Polygon vertices drawn as points (glPolygonMode POINT, §3.5.4) take the derived size
/// too: a triangle at eye distances 4, 5 and 5 with size 8 and c = 1/16 gives 8², 6² and 6².
#[test]
fn polygon_mode_points_are_attenuated() {
    let mut c = ctx(64, 64);
    run(&mut c, &[
        Cmd::MatrixMode(gl::PROJECTION),
        Cmd::Frustum([-1.0, 1.0, -1.0, 1.0, 1.0, 10.0]),
        Cmd::MatrixMode(gl::MODELVIEW),
        Cmd::ClearColor([0.0; 4]),
        Cmd::Clear(gl::COLOR_BUFFER_BIT),
        Cmd::PolygonMode(gl::FRONT_AND_BACK, gl::POINT),
        Cmd::PointSize(8.0),
        pp(gl::POINT_DISTANCE_ATTENUATION, [0.0, 0.0, 1.0 / 16.0, 0.0], true),
        Cmd::Begin(gl::TRIANGLES),
        Cmd::Vertex([0.0, 0.0, -4.0, 1.0]),
        Cmd::Vertex([3.0, 0.0, -4.0, 1.0]),
        Cmd::Vertex([0.0, 3.0, -4.0, 1.0]),
        Cmd::End,
    ]);
    assert_eq!(c.get_error(), gl::NO_ERROR);
    let mut px = vec![0u8; 64 * 64 * 4];
    c.read_pixels(0, 0, 64, 64, gl::RGBA, gl::UNSIGNED_BYTE, &mut px);
    assert_eq!(px.chunks_exact(4).filter(|p| p[0] == 255).count(), 64 + 36 + 36);
}
