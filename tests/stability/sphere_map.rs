//! SPHERE_MAP (§2.11.4) where it fails: m → 0 (r → (0, 0, −1)), grazing normals, a triangle
//! whose vertices straddle the map's rim (the smear), and the eye moving around one object.
//!
//! The ground truth is the spec's formula in f64: u = e/|e|, r = u − 2 (n·u) n,
//! m = 2 √(rx² + ry² + (rz + 1)²), s = rx/m + ½, t = ry/m + ½, read through the ramp texture
//! (red = ⌊256 s⌋, green = ⌊256 t⌋). Every expected texel is at least 10⁻³ texel away from a
//! texel boundary, so f32 evaluation cannot move it.

use crate::*;
use glemu::gl_enums as gl;
use glemu::Cmd;

/// (s, t) of the spec's sphere map; `None` at the singularity m = 0 (or a vertex at the eye).
fn sphere_ref(e: [f64; 3], n: [f64; 3]) -> Option<(f64, f64)> {
    let len = (e[0] * e[0] + e[1] * e[1] + e[2] * e[2]).sqrt();
    if len == 0.0 {
        return None;
    }
    let u = e.map(|x| x / len);
    let nu = n[0] * u[0] + n[1] * u[1] + n[2] * u[2];
    let r: Vec<f64> = (0..3).map(|i| u[i] - 2.0 * nu * n[i]).collect();
    let m = 2.0 * (r[0] * r[0] + r[1] * r[1] + (r[2] + 1.0) * (r[2] + 1.0)).sqrt();
    (m > 0.0).then(|| (r[0] / m + 0.5, r[1] / m + 0.5))
}

fn texel_of(s: f64) -> u8 {
    let f = s * 256.0;
    let fr = f - f.floor();
    // Exact values (½) are exact in f32 too; others need a margin from the boundary, except
    // in the first and last texel, where the clamp gives the same texel on either side.
    assert!(!(1.0..255.0).contains(&f) || fr == 0.0 || (fr > 1e-3 && fr < 1.0 - 1e-3), "expected value {f} too close to a texel boundary");
    ramp_index(s)
}

fn setup(c: &mut Context) {
    setup_ortho(c, 16, 16);
    ramp_texture(c);
    ok(c, &texgen(&[gl::S, gl::T], gl::SPHERE_MAP));
}

/// A point at eye position `e` (integers: pixel e + 8) with normal `n`, rendered twice; its pixel.
fn sphere_point(e: [f32; 3], n: [f32; 3]) -> [u8; 4] {
    let mut c = twice(|| {
        let mut c = ctx(16, 16);
        setup(&mut c);
        ok(&mut c, &point([e[0], e[1], e[2], 1.0], n));
        c
    });
    let (x, y) = ((e[0] + 8.0) as u32, (e[1] + 8.0) as u32);
    assert_eq!(drawn(&mut c, BLACK), vec![(x, y)], "one pixel");
    px(&mut c, x, y)
}

#[test]
fn reflection_towards_minus_z_is_the_rim_and_the_exact_singularity_is_the_centre() {
    // On the view axis u = (0, 0, −1); n = (cos θ, 0, sin θ) gives r = (sin 2θ, 0, −cos 2θ):
    // m = 4 |sin θ| → 0 as θ → 0, and s = ½ ± cos θ / 2 → 1 from above, 0 from below (the
    // whole rim of the map is the one direction r = (0, 0, −1)).
    for th in [1e-3f64, -1e-3, 1e-2, -1e-2, 0.3, -0.3] {
        let n = [th.cos(), 0.0, th.sin()];
        let (s, t) = sphere_ref([0.0, 0.0, -5.0], n).unwrap();
        let p = sphere_point([0.0, 0.0, -5.0], n.map(|x| x as f32));
        assert_eq!(p, [texel_of(s), texel_of(t), 255, 255], "θ = {th}: s = {s}");
    }
    assert_eq!(sphere_point([0.0, 0.0, -5.0], [1e-3f32.cos(), 0.0, 1e-3f32.sin()])[0], 255, "rim from above");
    assert_eq!(sphere_point([0.0, 0.0, -5.0], [1e-3f32.cos(), 0.0, -(1e-3f32.sin())])[0], 0, "rim from below");
    // θ = 0 exactly: r = (0, 0, −1), m = 0, the spec divides by zero. glemu: s = t = ½
    // (texel 128), never NaN; the same for n along y and for a vertex at the eye (u = 0).
    assert_eq!(sphere_ref([0.0, 0.0, -5.0], [1.0, 0.0, 0.0]), None);
    assert_eq!(sphere_point([0.0, 0.0, -5.0], [1.0, 0.0, 0.0]), [128, 128, 255, 255]);
    assert_eq!(sphere_point([0.0, 0.0, -5.0], [0.0, -1.0, 0.0]), [128, 128, 255, 255]);
    assert_eq!(sphere_point([0.0, 0.0, 0.0], [0.0, 0.0, 1.0]), [128, 128, 255, 255], "vertex at the eye");
    // The normal facing the eye on the axis is the map's centre, not a singularity.
    assert_eq!(sphere_point([0.0, 0.0, -5.0], [0.0, 0.0, 1.0]), [128, 128, 255, 255]);
}

#[test]
fn grazing_normals_match_the_formula() {
    // n ⟂ u (r = u: the view ray passes the surface) and n·u = −0.01, off the axis.
    for e in [[2.0f64, 0.0, -5.0], [4.0, 0.0, -4.0], [-3.0, 0.0, -5.0], [0.0, 3.0, -4.0], [-2.0, -5.0, -3.0]] {
        let len = (e[0] * e[0] + e[1] * e[1] + e[2] * e[2]).sqrt();
        let u = e.map(|x| x / len);
        // z − (z·u) u: in the plane of u and the axis, perpendicular to u.
        let p: Vec<f64> = (0..3).map(|i| [0.0, 0.0, 1.0][i] - u[2] * u[i]).collect();
        let pl = (p[0] * p[0] + p[1] * p[1] + p[2] * p[2]).sqrt();
        for tilt in [0.0, 0.01] {
            let mut n: Vec<f64> = (0..3).map(|i| p[i] / pl - tilt * u[i]).collect();
            let nl = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
            n.iter_mut().for_each(|x| *x /= nl);
            let n = [n[0], n[1], n[2]];
            let (s, t) = sphere_ref(e, n).unwrap();
            let got = sphere_point(e.map(|x| x as f32), n.map(|x| x as f32));
            assert_eq!(got, [texel_of(s), texel_of(t), 255, 255], "e {e:?} tilt {tilt}: s {s} t {t}");
        }
    }
}

#[test]
fn a_triangle_straddling_the_rim_smears_across_the_whole_map() {
    // v0 and v1 have normals on either side of the singular direction (r → (0,0,−1)):
    // s ≈ 0.99 and ≈ 0.01, both on the rim. Texgen is per vertex and s is interpolated
    // linearly (orthographic: no perspective), so the pixels between sweep through the
    // whole map — the smear — instead of staying on the rim as per-pixel evaluation would.
    let verts = [([-6.0f64, -2.0, -50.0], 0.2f64), ([6.0, -2.0, -50.0], -0.2), ([0.0, 4.0, -50.0], f64::NAN)];
    let normals: Vec<[f64; 3]> = verts
        .iter()
        .map(|&(_, th)| if th.is_nan() { [0.0, 0.0, 1.0] } else { [th.cos(), 0.0, th.sin()] })
        .collect();
    let st: Vec<(f64, f64)> = verts.iter().zip(&normals).map(|(v, n)| sphere_ref(v.0, *n).unwrap()).collect();
    assert!(st[0].0 > 0.98 && st[1].0 < 0.02, "{st:?}");
    let mut c = twice(|| {
        let mut c = ctx(16, 16);
        setup(&mut c);
        let mut cmds = vec![Cmd::Begin(gl::TRIANGLES)];
        for (v, n) in verts.iter().zip(&normals) {
            cmds.push(Cmd::Normal(n.map(|x| x as f32)));
            cmds.push(Cmd::Vertex([v.0[0] as f32, v.0[1] as f32, v.0[2] as f32, 1.0]));
        }
        cmds.push(Cmd::End);
        ok(&mut c, &cmds);
        c
    });
    let pix = drawn(&mut c, BLACK);
    assert!(pix.len() > 30, "{}", pix.len());
    let mut reds = std::collections::BTreeSet::new();
    for (x, y) in pix {
        // Barycentrics of the pixel centre (eye x = px − 8).
        let (px_, py_) = (x as f64 - 8.0, y as f64 - 8.0);
        let [a, b, d] = [verts[0].0, verts[1].0, verts[2].0];
        let det = (b[0] - a[0]) * (d[1] - a[1]) - (d[0] - a[0]) * (b[1] - a[1]);
        let l1 = ((px_ - a[0]) * (d[1] - a[1]) - (d[0] - a[0]) * (py_ - a[1])) / det;
        let l2 = ((b[0] - a[0]) * (py_ - a[1]) - (px_ - a[0]) * (b[1] - a[1])) / det;
        let l0 = 1.0 - l1 - l2;
        let s = l0 * st[0].0 + l1 * st[1].0 + l2 * st[2].0;
        let got = px(&mut c, x, y);
        // ±1 texel: glemu interpolates in f32 from plane equations; an s within f32
        // rounding of a texel boundary may land on either side.
        assert!((got[0] as i32 - ramp_index(s) as i32).abs() <= 1, "({x},{y}) s = {s}: {got:?}");
        reds.insert(got[0]);
    }
    // The smear: the bottom row alone crosses from the right rim to the left through the centre.
    assert!(reds.iter().any(|&r| (100..156).contains(&r)) && *reds.first().unwrap() < 40 && *reds.last().unwrap() > 215, "{reds:?}");
}

#[test]
fn the_same_object_under_a_moving_eye_gets_different_coordinates() {
    // The vertex (0, 0, 0) with normal (0, 0, 1), seen from eyes translated along x: the
    // modelview moves it to (tx, 0, −5), u changes and with it r and s (the map is a
    // function of the view, not of the object).
    let mut seen = Vec::new();
    for tx in [0.0f32, 2.0, 4.0, -3.0, 6.0] {
        let mut c = twice(|| {
            let mut c = ctx(16, 16);
            setup(&mut c);
            ok(&mut c, &[Cmd::Translate([tx, 0.0, -5.0])]);
            ok(&mut c, &point([0.0, 0.0, 0.0, 1.0], [0.0, 0.0, 1.0]));
            c
        });
        let (s, t) = sphere_ref([tx as f64, 0.0, -5.0], [0.0, 0.0, 1.0]).unwrap();
        let got = px(&mut c, (tx + 8.0) as u32, 8);
        assert_eq!(got, [texel_of(s), texel_of(t), 255, 255], "tx {tx}: s {s}");
        seen.push(got[0]);
    }
    // tx = 0 sees the centre; ±x move s to either side; all five differ.
    assert_eq!(seen[0], 128);
    let mut d = seen.clone();
    d.sort();
    d.dedup();
    assert_eq!(d.len(), 5, "{seen:?}");
}
