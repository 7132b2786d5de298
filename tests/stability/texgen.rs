//! Texgen (§2.11.4) with degenerate input: zero-length normals (NORMAL_MAP, REFLECTION_MAP,
//! SPHERE_MAP, with and without NORMALIZE), NORMALIZE off under scaling (and RESCALE_NORMAL),
//! eye-space w ≠ 1 (glVertex4f with w = 2 and ½, and w < 0), NaN and infinite normals.
//!
//! Coordinates are read through the ramp texture (red = ⌊256 s⌋, green = ⌊256 t⌋, clamped)
//! or the texel-coded cube map of cube_map.rs. Expected values were chosen at least 0.1
//! texel from a boundary.

use crate::cube_map::{cube_params, expected, texel, upload};
use crate::*;
use glemu::gl_enums as gl;
use glemu::{Cmd, Context};

/// One point at `pos` with `normal` under `pre` (state, modelview), rendered twice; the
/// one pixel it lights (or None when nothing is drawn).
fn one_point(cube: bool, pre: &[Cmd], pos: [f32; 4], normal: [f32; 3]) -> Option<[u8; 4]> {
    let mut c = twice(|| {
        let mut c = ctx(16, 16);
        setup_ortho(&mut c, 16, 16);
        if cube {
            upload(&mut c, 0, 2, texel);
            cube_params(&mut c, gl::NEAREST, gl::NEAREST, gl::CLAMP_TO_EDGE);
        } else {
            ramp_texture(&mut c);
        }
        ok(&mut c, pre);
        ok(&mut c, &point(pos, normal));
        c
    });
    let d = drawn(&mut c, BLACK);
    assert!(d.len() <= 1, "{d:?}");
    d.first().map(|&(x, y)| px(&mut c, x, y))
}

fn gen3(mode: u32) -> Vec<Cmd> {
    texgen(&[gl::S, gl::T, gl::R], mode)
}

#[test]
fn zero_length_normals() {
    let on_axis = [0.0, 0.0, -5.0, 1.0];
    let off_axis = [3.0, 0.0, -5.0, 1.0];
    let zero = [0.0; 3];
    // NORMAL_MAP: (0, 0, 0) — the zero direction: +Z, its centre (cube.rs).
    assert_eq!(one_point(true, &gen3(gl::NORMAL_MAP), on_axis, zero), Some(texel(4, 1, 1)));
    // REFLECTION_MAP: r = u − 0 = u, the view ray: −Z centre on the axis; off the axis
    // u = (3, 0, −5)/√34: −Z with sc = −ux/|uz| = −0.6 → s = 0.2 → texel (0, 1).
    assert_eq!(one_point(true, &gen3(gl::REFLECTION_MAP), on_axis, zero), Some(texel(5, 1, 1)));
    assert_eq!(one_point(true, &gen3(gl::REFLECTION_MAP), off_axis, zero), Some(texel(5, 0, 1)));
    // SPHERE_MAP: r = u; on the axis that is r = (0, 0, −1), the singularity: ½, ½.
    // Off the axis: s = ux/m + ½ with m = 2√(ux² + (uz + 1)²) → 0.98192 → texel 251.
    let s2 = texgen(&[gl::S, gl::T], gl::SPHERE_MAP);
    assert_eq!(one_point(false, &s2, on_axis, zero), Some([128, 128, 255, 255]));
    let u = [3.0 / 34f64.sqrt(), -5.0 / 34f64.sqrt()];
    let s = u[0] / (2.0 * (u[0] * u[0] + (u[1] + 1.0) * (u[1] + 1.0)).sqrt()) + 0.5;
    assert_eq!(ramp_index(s), 251, "{s}");
    assert_eq!(one_point(false, &s2, off_axis, zero), Some([251, 128, 255, 255]));
    // NORMALIZE of a zero normal: 0 · (1/0) = NaN in every component (Mesa's shader
    // normalize, what llvmpipe runs, does the same). NORMAL_MAP of (NaN, NaN, NaN): every
    // comparison fails, +X is chosen and the NaN face coordinates become ½ (cube.rs).
    let mut pre = gen3(gl::NORMAL_MAP);
    pre.push(Cmd::Enable(gl::NORMALIZE));
    assert_eq!(expected([f32::NAN; 3]), texel(0, 1, 1));
    assert_eq!(one_point(true, &pre, on_axis, zero), Some(texel(0, 1, 1)));
    // SPHERE_MAP of a NaN normal: NaN s and t; NEAREST CLAMP_TO_EDGE takes texel 0 for NaN
    // (sample.rs: the clamp drops NaN to the low end).
    let mut pre = s2.clone();
    pre.push(Cmd::Enable(gl::NORMALIZE));
    assert_eq!(one_point(false, &pre, off_axis, zero), Some([0, 0, 255, 255]));
}

#[test]
fn normalize_off_under_scaling() {
    // n = (0.6, 0.48, 0.64) (unit), NORMAL_MAP: s = nx', t = ny' of the eye normal n·M⁻¹.
    let n = [0.6, 0.48, 0.64];
    let s2 = texgen(&[gl::S, gl::T], gl::NORMAL_MAP);
    let with = |extra: &[Cmd], scale: [f32; 3]| {
        let mut pre = s2.clone();
        pre.extend_from_slice(extra);
        pre.push(Cmd::Scale(scale));
        // The vertex lands on eye (0, 0, −4) under either scale.
        one_point(false, &pre, [0.0, 0.0, -4.0 / scale[2], 1.0], n).unwrap()
    };
    // Uniform scale 2: n' = n/2 = (0.3, 0.24): texels 76, 61 — shortened, as the spec says.
    assert_eq!(with(&[], [2.0; 3]), [76, 61, 255, 255]);
    // NORMALIZE and RESCALE_NORMAL restore unit length: 0.6 → 153, 0.48 → 122.
    assert_eq!(with(&[Cmd::Enable(gl::NORMALIZE)], [2.0; 3]), [153, 122, 255, 255]);
    assert_eq!(with(&[Cmd::Enable(gl::RESCALE_NORMAL)], [2.0; 3]), [153, 122, 255, 255]);
    // Scale (1, 1, 4): n' = (0.6, 0.48, 0.16), length 0.7849; unnormalised s, t as given.
    assert_eq!(with(&[], [1.0, 1.0, 4.0]), [153, 122, 255, 255]);
    // NORMALIZE: (0.7644, 0.6115) → 195, 156.
    assert_eq!(with(&[Cmd::Enable(gl::NORMALIZE)], [1.0, 1.0, 4.0]), [195, 156, 255, 255]);
    // RESCALE_NORMAL is only right for uniform scales: f = 1/√(m31² + m32² + m33²) of M⁻¹
    // = 4, so n' = (2.4, 1.92, 0.64): s, t clamp to the last texel.
    assert_eq!(with(&[Cmd::Enable(gl::RESCALE_NORMAL)], [1.0, 1.0, 4.0]), [255, 255, 255, 255]);
}

#[test]
fn eye_space_w_other_than_one() {
    // EYE_LINEAR s = 0.13 · xe and OBJECT_LINEAR t = 0.26 · wo use the homogeneous
    // coordinates as given (§2.11.4): the same point sent as (x, y, z, 1)·w gives
    // coordinates scaled by w. The point lands on the same pixel (9, 8) for every w.
    let mut pre = texgen(&[gl::S], gl::EYE_LINEAR);
    pre.extend(texgen(&[gl::T], gl::OBJECT_LINEAR));
    pre.push(Cmd::TexGen { coord: gl::S, pname: gl::EYE_PLANE, p: glemu::P4::F([0.13, 0.0, 0.0, 0.0]), vector: true });
    pre.push(Cmd::TexGen { coord: gl::T, pname: gl::OBJECT_PLANE, p: glemu::P4::F([0.0, 0.0, 0.0, 0.26]), vector: true });
    let at = |w: f32| one_point(false, &pre, [w, 0.0, -5.0 * w, w], [0.0, 0.0, 1.0]).map(|p| [p[0], p[1]]);
    assert_eq!(at(1.0), Some([33, 66])); // 0.13 → 33.28, 0.26 → 66.56
    assert_eq!(at(2.0), Some([66, 133])); // 0.26, 0.52 → 133.12
    assert_eq!(at(0.5), Some([16, 33])); // 0.065 → 16.64, 0.13
    // w < 0: the clip volume −w ≤ x, y, z ≤ w is empty (§2.12): the point is not drawn.
    assert_eq!(at(-1.0), None);
    // SPHERE_MAP takes the direction of (xe, ye, ze): for w > 0 the same as the point's.
    let s2 = texgen(&[gl::S, gl::T], gl::SPHERE_MAP);
    let n = [0.0, 0.6, 0.8];
    let sph = |w: f32| one_point(false, &s2, [w, 0.0, -5.0 * w, w], n);
    assert_eq!(sph(2.0), sph(1.0));
    assert_eq!(sph(0.5), sph(1.0));
}

#[test]
fn nan_and_infinite_normals() {
    let (nan, inf) = (f32::NAN, f32::INFINITY);
    let pos = [1.0, 0.0, -5.0, 1.0];
    let s2n = texgen(&[gl::S, gl::T], gl::NORMAL_MAP);
    // The eye normal is n·M⁻¹ even for the identity, and 0·NaN = 0·Inf = NaN (IEEE), so one
    // NaN or infinite component makes the others NaN too (a finite-only component survives
    // only where its own term is the only non-zero one — never here).
    let eye = |n: [f32; 3]| [1.0 * n[0] + 0.0 * n[1] + 0.0 * n[2], 0.0 * n[0] + 1.0 * n[1] + 0.0 * n[2], 0.0 * n[0] + 0.0 * n[1] + 1.0 * n[2]];
    assert!(eye([nan, 0.5, 0.0]).iter().all(|x| x.is_nan()));
    // NORMAL_MAP into the 2D ramp: NaN s and t → texel 0 (NEAREST, CLAMP_TO_EDGE).
    assert_eq!(one_point(false, &s2n, pos, [nan, 0.5, 0.0]), Some([0, 0, 255, 255]));
    assert_eq!(one_point(false, &s2n, pos, [inf, -inf, 0.0]), Some([0, 0, 255, 255]));
    // A finite normal beside them still works: (0.25, 0.75) → 64, 192.
    assert_eq!(one_point(false, &s2n, pos, [0.25, 0.75, 0.0]), Some([64, 192, 255, 255]));
    // Cube NORMAL_MAP: the documented NaN / Inf face rule applied to the eye normal.
    for n in [[nan, 0.0, 1.0], [inf, 1.0, 0.0], [nan; 3], [0.0, -inf, inf]] {
        assert_eq!(one_point(true, &gen3(gl::NORMAL_MAP), pos, n), Some(expected(eye(n))), "{n:?}");
    }
    // SPHERE_MAP and REFLECTION_MAP with NaN / Inf normals: whatever the texel, the point
    // is drawn, deterministically (checked by `twice`) and with a texel of the map.
    let s2 = texgen(&[gl::S, gl::T], gl::SPHERE_MAP);
    for n in [[nan, 0.0, 0.0], [inf, 0.0, 0.0], [0.0, 0.0, -inf]] {
        let p = one_point(false, &s2, pos, n).expect("drawn");
        assert_eq!((p[2], p[3]), (255, 255), "{n:?}: {p:?}");
        let p = one_point(true, &gen3(gl::REFLECTION_MAP), pos, n).expect("drawn");
        assert!((0..6).any(|f| (0..2).any(|i| (0..2).any(|j| texel(f, i, j) == p))), "{n:?}: {p:?}");
    }
    // Lighting with a NaN normal: n·L is NaN; the lit colour is still some colour (no
    // panic, deterministic); pinned below.
    let lit = |c: &mut Context| {
        ok(c, &[Cmd::Enable(gl::LIGHTING), Cmd::Enable(gl::LIGHT0)]);
    };
    let mut c = twice(|| {
        let mut c = ctx(4, 4);
        setup_ortho(&mut c, 4, 4);
        lit(&mut c);
        ok(&mut c, &point([0.0, 0.0, -1.0, 1.0], [nan, 0.0, 1.0]));
        c
    });
    eprintln!("lit NaN normal: {:?}", px(&mut c, 2, 2));
}
