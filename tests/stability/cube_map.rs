//! Cube maps (§3.8.6) where face selection fails: exact ties, ±0.0, the zero vector, NaN/Inf;
//! seams under LINEAR with seamless filtering off and on; λ at a face edge.
//!
//! Ground truth for ties and zeros is the rule documented in src/texture/cube.rs (probed on
//! llvmpipe; Table 3.19 itself does not break ties): Z beats Y beats X, a face is negative
//! only for a major component < 0 (so −0.0 is positive), and a 0/0 or NaN face coordinate
//! is ½. Each face is 2×2 NEAREST with texel (i, j) = (40 f + 10, 100 i + 20, 100 j + 20),
//! so a pixel names its face and texel.

use crate::*;
use glemu::gl_enums as gl;
use glemu::{Cmd, Context};

const FACES: [u32; 6] = [
    gl::TEXTURE_CUBE_MAP_POSITIVE_X,
    gl::TEXTURE_CUBE_MAP_NEGATIVE_X,
    gl::TEXTURE_CUBE_MAP_POSITIVE_Y,
    gl::TEXTURE_CUBE_MAP_NEGATIVE_Y,
    gl::TEXTURE_CUBE_MAP_POSITIVE_Z,
    gl::TEXTURE_CUBE_MAP_NEGATIVE_Z,
];

pub(crate) fn texel(f: usize, i: usize, j: usize) -> [u8; 4] {
    [40 * f as u8 + 10, 100 * i as u8 + 20, 100 * j as u8 + 20, 255]
}

pub(crate) fn cube_params(c: &mut Context, min: u32, mag: u32, wrap: u32) {
    ok(c, &[
        Cmd::TexParameter(gl::TEXTURE_CUBE_MAP, gl::TEXTURE_MIN_FILTER, i1(min), false),
        Cmd::TexParameter(gl::TEXTURE_CUBE_MAP, gl::TEXTURE_MAG_FILTER, i1(mag), false),
        Cmd::TexParameter(gl::TEXTURE_CUBE_MAP, gl::TEXTURE_WRAP_S, i1(wrap), false),
        Cmd::TexParameter(gl::TEXTURE_CUBE_MAP, gl::TEXTURE_WRAP_T, i1(wrap), false),
        Cmd::TexEnv { target: gl::TEXTURE_ENV, pname: gl::TEXTURE_ENV_MODE, p: i1(gl::REPLACE), vector: false },
        Cmd::Enable(gl::TEXTURE_CUBE_MAP),
    ]);
}

/// Faces of `size`² at `level`, texel colour from `f(face, i, j)`.
pub(crate) fn upload(c: &mut Context, level: i32, size: usize, f: impl Fn(usize, usize, usize) -> [u8; 4]) {
    c.pixel_store(gl::UNPACK_ALIGNMENT, 1.0);
    for (k, &t) in FACES.iter().enumerate() {
        let mut px = Vec::new();
        for j in 0..size {
            for i in 0..size {
                px.extend_from_slice(&f(k, i, j));
            }
        }
        c.tex_image(2, t, level, gl::RGBA as i32, size as i32, size as i32, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(&px));
    }
    assert_eq!(c.get_error(), gl::NO_ERROR);
}

/// The documented selection (cube.rs) and NEAREST on 2×2 faces: the texel of direction r.
pub(crate) fn expected(r: [f32; 3]) -> [u8; 4] {
    let (ax, ay, az) = (r[0].abs(), r[1].abs(), r[2].abs());
    let (axis, v) = if az >= ay && az >= ax {
        (2, r[2])
    } else if ay >= ax {
        (1, r[1])
    } else {
        (0, r[0])
    };
    let f = 2 * axis + (v < 0.0) as usize;
    // Table 3.19: (sc, tc) per face.
    let (sc, tc) = match f {
        0 => (-r[2], -r[1]),
        1 => (r[2], -r[1]),
        2 => (r[0], r[2]),
        3 => (r[0], -r[2]),
        4 => (r[0], -r[1]),
        _ => (-r[0], -r[1]),
    };
    let ma = v.abs() as f64;
    let coord = |x: f32| {
        let q = x as f64 / ma;
        let s = if q.is_nan() { 0.5 } else { (q + 1.0) / 2.0 };
        (s * 2.0).floor().clamp(0.0, 1.0) as usize
    };
    texel(f, coord(sc), coord(tc))
}

/// A point with cube coordinates r (glTexCoord3f), rendered twice; its pixel.
fn sample(r: [f32; 3]) -> [u8; 4] {
    let mut c = twice(|| {
        let mut c = ctx(4, 4);
        setup_ortho(&mut c, 4, 4);
        upload(&mut c, 0, 2, texel);
        cube_params(&mut c, gl::NEAREST, gl::NEAREST, gl::CLAMP_TO_EDGE);
        ok(&mut c, &[Cmd::TexCoord(gl::TEXTURE0, [r[0], r[1], r[2], 1.0]), Cmd::Begin(gl::POINTS), Cmd::Vertex([0.0, 0.0, 0.0, 1.0]), Cmd::End]);
        c
    });
    assert_eq!(drawn(&mut c, BLACK), vec![(2, 2)]);
    px(&mut c, 2, 2)
}

#[test]
fn exact_ties_signed_zeros_and_the_zero_vector() {
    let z = 0.0f32;
    let nz = -0.0f32;
    let cases: [([f32; 3], usize); 20] = [
        ([1.0, 1.0, 0.0], 2),    // |x| = |y| → +Y
        ([-1.0, 1.0, 0.0], 2),
        ([-1.0, -1.0, 0.0], 3),  // → −Y
        ([1.0, -1.0, 0.5], 3),
        ([1.0, 0.0, 1.0], 4),    // |x| = |z| → +Z
        ([0.0, -1.0, -1.0], 5),  // |y| = |z| → −Z
        ([1.0, 1.0, 1.0], 4),    // all equal → +Z
        ([-1.0, -1.0, -1.0], 5),
        ([2.0, -2.0, -2.0], 5),
        ([-3.0, 3.0, 3.0], 4),
        ([z, z, z], 4),          // the zero vector: +Z, its centre
        ([nz, nz, nz], 4),
        ([z, z, nz], 4),         // −0.0 counts as positive
        ([1.0, nz, z], 0),       // +X, tc = −(−0) = +0 → t = ½
        ([-1.0, nz, nz], 1),
        ([nz, 1.0, nz], 2),
        ([nz, -1.0, z], 3),
        ([z, z, -1e-30], 5),     // a tiny negative is negative
        ([1e-30, z, z], 0),
        ([nz, 1e-38, nz], 2),
    ];
    for (r, face) in cases {
        let want = expected(r);
        assert_eq!(want[0], 40 * face as u8 + 10, "model face for {r:?}");
        assert_eq!(sample(r), want, "{r:?}");
    }
    // The zero vector samples the +Z centre: s = t = ½ → texel (1, 1).
    assert_eq!(sample([0.0; 3]), texel(4, 1, 1));
}

#[test]
fn nan_and_infinite_directions_choose_a_face_and_no_nan_texel() {
    let (n, i) = (f32::NAN, f32::INFINITY);
    for r in [[n, 0.0, 1.0], [0.0, n, 0.0], [n, n, n], [i, 0.0, 0.0], [-i, 1.0, 1.0], [i, i, 0.0], [i, -i, -i], [n, i, -i], [1e38, -1e38, 3e38]] {
        let got = sample(r);
        assert_eq!(got, expected(r), "{r:?}");
    }
}

/// The seam between +Z and +X: directions (1, 0, 1 + ε) (on +Z at its +x edge) and
/// (1 + ε, 0, 1) (on +X at its edge towards +Z), faces of solid colours, LINEAR.
fn seam_pair(seamless: bool, eps: f32) -> ([u8; 4], [u8; 4]) {
    let colours = [[255, 0, 0, 255], [0, 255, 255, 255], [0, 255, 0, 255], [255, 0, 255, 255], [0, 0, 255, 255], [255, 255, 0, 255]];
    let mut c = twice(|| {
        let mut c = ctx(4, 4);
        setup_ortho(&mut c, 4, 4);
        upload(&mut c, 0, 2, |f, _, _| colours[f]);
        cube_params(&mut c, gl::LINEAR, gl::LINEAR, gl::CLAMP_TO_EDGE);
        if seamless {
            ok(&mut c, &[Cmd::Enable(gl::TEXTURE_CUBE_MAP_SEAMLESS)]);
        }
        for (x, r) in [(-1.0, [1.0, 0.0, 1.0 + eps]), (1.0, [1.0 + eps, 0.0, 1.0])] {
            ok(&mut c, &[Cmd::TexCoord(gl::TEXTURE0, [r[0], r[1], r[2], 1.0]), Cmd::Begin(gl::POINTS), Cmd::Vertex([x, 0.0, 0.0, 1.0]), Cmd::End]);
        }
        c
    });
    (px(&mut c, 1, 2), px(&mut c, 3, 2))
}

#[test]
fn linear_seams_break_without_seamless_and_are_continuous_with_it() {
    for eps in [1e-3f32, 1e-5] {
        // Off (CLAMP_TO_EDGE): each side filters within its own face: pure blue, pure red.
        let (z_side, x_side) = seam_pair(false, eps);
        assert_eq!((z_side, x_side), ([0, 0, 255, 255], [255, 0, 0, 255]), "ε {eps}");
        // On: the edge texel is blended with the neighbour face's, weight ≈ ½ from both
        // sides; across the edge the colour moves by at most 1 LSB (the weight changes by
        // ε/2 · 2 texels · 256 < 1 step of llvmpipe's 8-bit weights).
        let (a, b) = seam_pair(true, eps);
        for k in 0..4 {
            assert!((a[k] as i32 - b[k] as i32).abs() <= 1, "ε {eps}: {a:?} vs {b:?}");
        }
        assert!((a[0] as i32 - 128).abs() <= 1 && a[1] == 0 && (a[2] as i32 - 128).abs() <= 1, "{a:?}");
        // glemu: (128, 0, 128) on both sides. llvmpipe (probed, both ε): (127, 0, 128) on the
        // +Z side, (128, 0, 127) on the +X side — 1 LSB apart, its 8-bit weight rounding
        // (sample.rs, finding 9: seamless edges within 1 LSB of llvmpipe).
        assert_eq!((a, b), ([128, 0, 128, 255], [128, 0, 128, 255]), "ε {eps}");
    }
}

/// A 32×8 window; a quad from window x = `x0` to `x0 + 32` whose interpolated direction
/// (a, y, 1 − a), a from 0 to 1, crosses the +Z / +X edge at window x = x0 + 16. Levels 8²,
/// 4², 2², 1² have distinct colours, NEAREST_MIPMAP_NEAREST. Returns, per column, the
/// levels seen off level 0 (every pixel must be some level's colour).
fn lambda_columns(x0: f32) -> std::collections::BTreeMap<u32, Vec<usize>> {
    let level_colour = [[255u8, 0, 0, 255], [0, 255, 0, 255], [0, 0, 255, 255], [255, 255, 0, 255]];
    let mut c = twice(|| {
        let mut c = ctx(32, 8);
        ok(&mut c, &[
            Cmd::ClearColor([0.0, 0.0, 0.0, 1.0]),
            Cmd::Clear(gl::COLOR_BUFFER_BIT),
            Cmd::MatrixMode(gl::PROJECTION),
            Cmd::Ortho([0.0, 32.0, 0.0, 8.0, -1.0, 1.0]),
            Cmd::MatrixMode(gl::MODELVIEW),
        ]);
        for (lv, size) in [8usize, 4, 2, 1].into_iter().enumerate() {
            upload(&mut c, lv as i32, size, |_, _, _| level_colour[lv]);
        }
        cube_params(&mut c, gl::NEAREST_MIPMAP_NEAREST, gl::NEAREST, gl::CLAMP_TO_EDGE);
        let mut cmds = vec![Cmd::Begin(gl::QUADS)];
        let x1 = x0 + 32.0;
        for (x, y, r) in [(x0, 0.0, [0.0, -0.25, 1.0]), (x1, 0.0, [1.0, -0.25, 0.0]), (x1, 8.0, [1.0, 0.25, 0.0]), (x0, 8.0, [0.0, 0.25, 1.0])] {
            cmds.push(Cmd::TexCoord(gl::TEXTURE0, [r[0], r[1], r[2], 1.0]));
            cmds.push(Cmd::Vertex([x, y, 0.0, 1.0]));
        }
        cmds.push(Cmd::End);
        ok(&mut c, &cmds);
        c
    });
    let mut cols = std::collections::BTreeMap::new();
    for y in 0..8 {
        for x in 0..32 {
            let p = px(&mut c, x, y);
            if x as f32 + 0.5 < x0 || x as f32 + 0.5 > x0 + 32.0 {
                assert_eq!(p, BLACK);
                continue;
            }
            let lv = level_colour.iter().position(|&l| l == p).unwrap_or_else(|| panic!("({x},{y}) {p:?} is no level's colour"));
            if lv != 0 {
                cols.entry(x).or_insert_with(Vec::new).push(lv);
            }
        }
    }
    cols
}

#[test]
fn lambda_at_a_face_edge() {
    // Within a face the derivatives are below one texel per pixel (|ds/da| ≤ 2 near the
    // edge, a changes 1/32 per pixel, 8 texels: ½ texel per pixel): λ < 0, level 0.
    // Edge between 2×2 quads (window x = 16): every quad lies on one face: level 0 throughout.
    let between = lambda_columns(0.0);
    assert!(between.is_empty(), "{between:?}");
    // Edge inside a quad (x = 15: pixels 14 and 15 share a quad, 14 on +Z, 15 on +X).
    // Differencing the face coordinates of two faces would see s jump by a whole face
    // (≈ 1 on +Z, ≈ 0 on +X): λ ≈ log2(8) = 3, a line of the coarsest level. glemu
    // differentiates the direction (dr/dx, dr/dy over the quad) and projects that onto
    // each fragment's own face (the chain rule of Table 3.19's division, texture/cube.rs
    // `face_derivative`): λ stays continuous and the line does not appear. The spec leaves
    // derivatives across faces to the implementation.
    let inside = lambda_columns(-1.0);
    assert!(inside.is_empty(), "{inside:?}");
}
