//! Tests of `tnl::texgen`, run through `TnlSetup`. Expected values are the §2.11.4
//! formulas evaluated in f64; the tolerance 1e-6 covers float32 rounding of a dozen
//! operations on values of magnitude ≤ 10 (far below any texel size). Values marked
//! "Mesa" were read from Mesa 22.3.6 (glRasterPos, GL_CURRENT_RASTER_TEXTURE_COORDS).

use super::super::{slot, transform::TnlSetup};
use crate::state::texgen::TexGenMode;
use crate::state::{State, MAX_TEXTURE_UNITS};
use crate::vertex::VertexIn;
use glam::{DVec3, Mat4, Vec3};

const EPS: f32 = 1e-6;

fn vert(pos: [f32; 4], normal: [f32; 3]) -> VertexIn {
    VertexIn {
        pos,
        normal,
        color: [1.0; 4],
        tex: [[0.1, 0.2, 0.3, 0.4], [1.0, 2.0, 3.0, 4.0], [0.0, 0.0, 0.0, 1.0], [5.0, 6.0, 7.0, 8.0]],
        edge: true,
        secondary: [0.0; 3],
        fog: 0.0,
    }
}

/// Texture coordinates of unit `u` for `v` under modelview `mv` and texture matrices `tm`.
fn tex_mt(st: &State, mv: Mat4, tm: [Mat4; MAX_TEXTURE_UNITS], v: VertexIn, u: usize) -> [f32; 4] {
    let t = TnlSetup::new(st, &mv, &Mat4::IDENTITY, &tm, 0xF);
    let mut out = Vec::new();
    t.run(st, &[v], &mut out);
    let mut r = [0.0; 4];
    r.copy_from_slice(&out[0].attr[slot::TEX + 4 * u..slot::TEX + 4 * u + 4]);
    r
}

fn tex(st: &State, mv: Mat4, v: VertexIn, u: usize) -> [f32; 4] {
    tex_mt(st, mv, [Mat4::IDENTITY; MAX_TEXTURE_UNITS], v, u)
}

fn gen(st: &mut State, u: usize, coords: &[usize], mode: TexGenMode) {
    for &i in coords {
        st.enables.tex[u].gen[i] = true;
        st.texunits[u].gen.coords[i].mode = mode;
    }
}

fn close(a: &[f32], b: &[f64]) -> bool {
    a.iter().zip(b).all(|(x, y)| (*x as f64 - y).abs() < EPS as f64)
}

/// §2.11.4 sphere map in f64.
fn sphere_ref(e: DVec3, n: DVec3) -> (f64, f64) {
    let u = e.normalize();
    let r = u - 2.0 * n.dot(u) * n;
    let m = 2.0 * (r.x * r.x + r.y * r.y + (r.z + 1.0) * (r.z + 1.0)).sqrt();
    (r.x / m + 0.5, r.y / m + 0.5)
}

#[test]
fn no_generation_passes_coordinates_through() {
    let st = State::default();
    let v = vert([1.0, 2.0, 3.0, 1.0], [0.0, 0.0, 1.0]);
    for u in 0..MAX_TEXTURE_UNITS {
        assert_eq!(tex(&st, Mat4::IDENTITY, v, u), v.tex[u]);
    }
}

#[test]
fn sphere_map_at_known_normals() {
    let mut st = State::default();
    gen(&mut st, 0, &[0, 1], TexGenMode::SphereMap);
    let cases: [([f32; 3], [f32; 3]); 4] = [
        ([1.0, 0.0, -5.0], [0.0, 0.0, 1.0]),
        ([1.0, 2.0, -5.0], [0.0, 0.6, 0.8]),
        ([-3.0, 0.5, -2.0], [0.6, 0.0, 0.8]),
        ([1.0, 0.0, -5.0], [0.0, 0.0, 2.0]), // unnormalised normal used as given
    ];
    for (p, n) in cases {
        let t = tex(&st, Mat4::IDENTITY, vert([p[0], p[1], p[2], 1.0], n), 0);
        let (s, tt) = sphere_ref(Vec3::from(p).as_dvec3(), Vec3::from(n).as_dvec3());
        assert!(close(&t[..2], &[s, tt]), "{p:?} {n:?}: {t:?} vs {s} {tt}");
        assert_eq!(&t[2..], &[0.3, 0.4], "r and q are not generated");
    }
    // Mesa: n = (0,0,1) at (1,0,-5) gives s = 0.549269; (0,0,2) gives 0.512465.
    let t = tex(&st, Mat4::IDENTITY, vert([1.0, 0.0, -5.0, 1.0], [0.0, 0.0, 1.0]), 0);
    assert!((t[0] - 0.549269).abs() < 1e-6 && t[1] == 0.5, "{t:?}");
}

#[test]
fn sphere_map_ignores_eye_w_and_guards_singularities() {
    let mut st = State::default();
    gen(&mut st, 0, &[0, 1], TexGenMode::SphereMap);
    let n = [0.0, 0.6, 0.8];
    let a = tex(&st, Mat4::IDENTITY, vert([1.0, 2.0, -5.0, 2.0], n), 0);
    let b = tex(&st, Mat4::IDENTITY, vert([0.5, 1.0, -2.5, 1.0], n), 0);
    assert!(close(&a[..2], &[b[0] as f64, b[1] as f64]), "{a:?} {b:?}");
    // r = (0, 0, -1): n ⟂ u. Vertex at the eye: u = 0. Mesa's rastpos gives 0.5, 0.5 for both.
    let sing = tex(&st, Mat4::IDENTITY, vert([0.0, 0.0, -5.0, 1.0], [1.0, 0.0, 0.0]), 0);
    assert_eq!(&sing[..2], &[0.5, 0.5]);
    let at_eye = tex(&st, Mat4::IDENTITY, vert([0.0, 0.0, 0.0, 1.0], [0.0, 0.0, 1.0]), 0);
    assert_eq!(&at_eye[..2], &[0.5, 0.5]);
    let nan = tex(&st, Mat4::IDENTITY, vert([f32::NAN, 0.0, 0.0, 1.0], [0.0, 0.0, 1.0]), 0);
    assert!(nan.iter().all(|x| !x.is_infinite()), "no panic, {nan:?}");
}

#[test]
fn reflection_and_normal_maps() {
    let mut st = State::default();
    gen(&mut st, 1, &[0, 1, 2], TexGenMode::ReflectionMap);
    gen(&mut st, 3, &[0, 1, 2], TexGenMode::NormalMap);
    let v = vert([1.0, 2.0, -5.0, 1.0], [0.0, 0.6, 0.8]);
    let r = tex(&st, Mat4::IDENTITY, v, 1);
    let u = DVec3::new(1.0, 2.0, -5.0).normalize();
    let n = DVec3::new(0.0, 0.6, 0.8);
    let want = u - 2.0 * n.dot(u) * n;
    assert!(close(&r[..3], &want.to_array()), "{r:?} vs {want:?}");
    // Mesa: 0.182574 0.978598 -0.0949386.
    assert!((r[0] - 0.182574).abs() < 1e-6 && (r[1] - 0.978598).abs() < 1e-6 && (r[2] + 0.0949386).abs() < 1e-6);
    assert_eq!(r[3], 4.0, "q passes through");
    let nm = tex(&st, Mat4::IDENTITY, v, 3);
    assert_eq!(nm, [0.0, 0.6, 0.8, 8.0]);
    // The eye-space normal: NORMALIZE applies (as lighting's normal).
    st.enables.normalize = true;
    let nm = tex(&st, Mat4::IDENTITY, vert([0.0, 0.0, -1.0, 1.0], [0.0, 3.0, 4.0]), 3);
    assert!(close(&nm[..3], &[0.0, 0.6, 0.8]), "{nm:?}");
    // Rotated modelview: the normal is in eye space.
    st.enables.normalize = false;
    let mv = Mat4::from_rotation_z(std::f32::consts::FRAC_PI_2);
    let nm = tex(&st, mv, vert([0.0, 0.0, -1.0, 1.0], [1.0, 0.0, 0.0]), 3);
    assert!(close(&nm[..3], &[0.0, 1.0, 0.0]), "{nm:?}");
    // At the eye the reflection vector is 0 (Mesa: 0 0 0).
    let z = tex(&st, Mat4::IDENTITY, vert([0.0, 0.0, 0.0, 1.0], [0.0, 0.0, 1.0]), 1);
    assert_eq!(&z[..3], &[0.0, 0.0, 0.0]);
}

#[test]
fn object_and_eye_linear() {
    let mut st = State::default();
    gen(&mut st, 0, &[0], TexGenMode::ObjectLinear);
    st.texunits[0].gen.coords[0].object_plane = [1.0, 2.0, 3.0, 4.0];
    gen(&mut st, 0, &[1], TexGenMode::EyeLinear);
    st.texunits[0].gen.coords[1].eye_plane = [1.0, 0.0, 0.0, 0.0];
    let mv = Mat4::from_translation(Vec3::new(5.0, 0.0, 0.0));
    // Mesa: object 14 (the modelview plays no part), eye 6.
    let t = tex(&st, mv, vert([1.0, 1.0, 1.0, 2.0], [0.0, 0.0, 1.0]), 0);
    assert_eq!(t, [14.0, 11.0, 0.3, 0.4]);
}

/// The plane glTexGen(EYE_PLANE) stores: p · M⁻¹ (computed here in f64).
fn eye_plane(p: [f32; 4], m: Mat4) -> [f32; 4] {
    let inv = m.as_dmat4().inverse();
    let p = glam::DVec4::from_array(p.map(|x| x as f64));
    let r = inv.transpose() * p;
    r.to_array().map(|x| x as f32)
}

#[test]
fn eye_linear_under_translate_scale_mirror_matches_object_linear() {
    let plane = [1.0, 1.0, 1.0, 0.5];
    let mvs = [
        Mat4::from_translation(Vec3::new(1.0, -2.0, 3.0)),
        Mat4::from_scale(Vec3::new(2.0, 0.5, 4.0)),
        Mat4::from_scale(Vec3::new(-1.0, 1.0, 1.0)) * Mat4::from_translation(Vec3::new(0.5, 0.0, -3.0)),
    ];
    for mv in mvs {
        let mut st = State::default();
        gen(&mut st, 2, &[0], TexGenMode::EyeLinear);
        st.texunits[2].gen.coords[0].eye_plane = eye_plane(plane, mv);
        gen(&mut st, 2, &[1], TexGenMode::ObjectLinear);
        st.texunits[2].gen.coords[1].object_plane = plane;
        for p in [[0.0, 0.0, 0.0, 1.0], [1.0, -2.0, 0.5, 1.0], [3.0, 1.0, -1.0, 1.0]] {
            let t = tex(&st, mv, vert(p, [0.0, 0.0, 1.0]), 2);
            assert!((t[0] - t[1]).abs() < 1e-5, "{mv:?} {p:?}: eye {} object {}", t[0], t[1]);
        }
    }
}

#[test]
fn texture_matrix_after_generation() {
    let mut st = State::default();
    gen(&mut st, 1, &[0, 1, 2], TexGenMode::NormalMap);
    let mut tm = [Mat4::IDENTITY; MAX_TEXTURE_UNITS];
    tm[1] = Mat4::from_translation(Vec3::new(10.0, 20.0, 30.0));
    tm[3] = Mat4::from_scale(Vec3::new(2.0, 2.0, 2.0));
    let v = vert([1.0, 2.0, -5.0, 1.0], [0.0, 3.0, 4.0]);
    // Generated (0, 3, 4) with the vertex's q = 4, then translated by q · (10, 20, 30)
    // (Mesa, with q = 1: 10 23 34 1).
    assert_eq!(tex_mt(&st, Mat4::IDENTITY, tm, v, 1), [40.0, 83.0, 124.0, 4.0]);
    // No generation: the matrix alone (Mesa: (1,2,3,4) under the translation → 41 82 123 4).
    assert_eq!(tex_mt(&st, Mat4::IDENTITY, tm, v, 3), [10.0, 12.0, 14.0, 8.0]);
    assert_eq!(tex_mt(&st, Mat4::IDENTITY, tm, v, 0), v.tex[0], "identity matrix skipped");
}

#[test]
fn masked_units_pass_through_and_normal_need() {
    let mut st = State::default();
    gen(&mut st, 0, &[0, 1], TexGenMode::SphereMap);
    let tm = [Mat4::from_scale(Vec3::splat(3.0)); MAX_TEXTURE_UNITS];
    let t = super::TexSetup::new(&st, &tm, 0b10);
    assert!(!t.needs_normal(), "unit 0 is masked out");
    let mut out = [0.0; 16];
    let v = vert([1.0, 2.0, 3.0, 1.0], [0.0, 0.0, 1.0]);
    t.apply(&v, glam::Vec4::new(1.0, 2.0, 3.0, 1.0), Vec3::Z, &mut out);
    assert_eq!(&out[..4], &v.tex[0]);
    assert_eq!(&out[4..8], &[3.0, 6.0, 9.0, 4.0], "from_scale leaves w");
    assert!(super::TexSetup::new(&st, &tm, 0b1).needs_normal());
    gen(&mut st, 2, &[0], TexGenMode::EyeLinear);
    assert!(!super::TexSetup::new(&st, &tm, 0b100).needs_normal());
}
