//! Tests of `tnl::lighting`, run through `TnlSetup`. Expected values are the §2.14.1
//! formulas evaluated in f64; the tolerance 1e-5 covers float32 rounding of a handful of
//! operations (far below 1/255). Where noted, the same scene was drawn with llvmpipe
//! (Mesa 22.3.6) as a GL_POINT and read back; those bytes are asserted too.

// Normals such as (0.7071, 0, −0.7071) are written to four decimals on purpose, not as
// 1/√2.
#![allow(clippy::approx_constant)]

use super::super::{slot, transform::TnlSetup};
use crate::state::lighting::{ColorControl, ColorMaterialMode, Faces};
use crate::state::State;
use crate::vertex::VertexIn;
use glam::Mat4;

const EPS: f32 = 1e-5;

fn vert(pos: [f32; 3], normal: [f32; 3], color: [f32; 4]) -> VertexIn {
    VertexIn {
        pos: [pos[0], pos[1], pos[2], 1.0],
        normal,
        color,
        tex: [[0.0, 0.0, 0.0, 1.0]; 4],
        edge: true,
        secondary: [0.0; 3],
        fog: 0.0,
    }
}

fn lit_state() -> State {
    let mut st = State::default();
    st.enables.lighting = true;
    st.enables.light[0] = true;
    st
}

fn run_mv(st: &State, mv: Mat4, v: VertexIn) -> [f32; slot::COUNT] {
    let t = TnlSetup::new(st, &mv, &Mat4::IDENTITY, &[Mat4::IDENTITY; crate::state::MAX_TEXTURE_UNITS], 0xF);
    let mut out = Vec::new();
    t.run(st, &[v], &mut out);
    out[0].attr
}

fn run(st: &State, v: VertexIn) -> [f32; slot::COUNT] {
    run_mv(st, Mat4::IDENTITY, v)
}

fn assert_rgba(a: &[f32], want: [f64; 4], what: &str) {
    for i in 0..4 {
        assert!(
            (a[i] as f64 - want[i]).abs() < EPS as f64,
            "{what}: component {i}: got {:?}, want {want:?}",
            &a[..4]
        );
    }
}

fn norm(v: [f64; 3]) -> [f64; 3] {
    let l = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    v.map(|x| x / l)
}

#[test]
fn directional_light_ambient_diffuse_specular() {
    let mut st = lit_state();
    let l = &mut st.lighting.lights[0];
    l.position = [1.0, 1.0, 1.0, 0.0];
    l.ambient = [0.1, 0.1, 0.1, 1.0];
    st.lighting.materials[0].specular = [0.5, 0.5, 0.5, 1.0];
    st.lighting.materials[0].shininess = 10.0;
    let a = run(&st, vert([0.3, -0.2, -2.0], [0.0, 0.0, 1.0], [1.0; 4]));
    let lv = norm([1.0, 1.0, 1.0]);
    let h = norm([lv[0], lv[1], lv[2] + 1.0]);
    let c = 0.2 * 0.2 + 0.1 * 0.2 + 0.8 * lv[2] + 0.5 * h[2].powf(10.0);
    assert_rgba(&a[slot::FRONT..], [c, c, c, 1.0], "front");
    // llvmpipe (Mesa 22.3.6) reads back 172 for this scene.
    assert_eq!((a[slot::FRONT] * 255.0).round(), 172.0);
    assert_rgba(&a[slot::BACK..], [c, c, c, 1.0], "one-sided: back = front");
    assert_rgba(&a[slot::FRONT_SPEC..], [0.0; 4], "no separate specular");
    assert_eq!(a[slot::FOG], 2.0, "fog coordinate is |z_eye|");
}

#[test]
fn positional_light_with_attenuation_and_local_viewer() {
    let mut st = lit_state();
    let l = &mut st.lighting.lights[0];
    l.position = [0.0, 0.0, 5.0, 1.0];
    l.ambient = [0.5, 0.5, 0.5, 1.0];
    l.attenuation = [1.0, 0.5, 0.25];
    st.lighting.materials[0].specular = [0.25, 0.25, 0.25, 1.0];
    st.lighting.materials[0].shininess = 3.0;
    st.lighting.model.local_viewer = true;
    let p: [f64; 3] = [1.0, 0.0, 1.0];
    let a = run(&st, vert(p.map(|x| x as f32), [0.0, 0.0, 1.0], [1.0; 4]));
    let vp = [-p[0], -p[1], 5.0 - p[2]];
    let d = (vp[0] * vp[0] + vp[1] * vp[1] + vp[2] * vp[2]).sqrt();
    let att = 1.0 / (1.0 + 0.5 * d + 0.25 * d * d);
    let l = norm(vp);
    let e = norm([-p[0], -p[1], -p[2]]);
    let h = norm([l[0] + e[0], l[1] + e[1], l[2] + e[2]]);
    let c = 0.04 + att * (0.5 * 0.2 + 0.8 * l[2] + 0.25 * h[2].powf(3.0));
    assert_rgba(&a[slot::FRONT..], [c, c, c, 1.0], "front");
}

#[test]
fn positional_light_w_divides_the_light_but_not_the_vertex() {
    // Measured on llvmpipe (Mesa 22.3.6): light (0,0,2,2), normal +z, vertex (2,0,0,2)
    // gives 101/255 = 0.04 + 0.8·n·L with L from (0,0,1) to (2,0,0).
    let mut st = lit_state();
    st.lighting.lights[0].position = [0.0, 0.0, 2.0, 2.0];
    let mut v = vert([0.0; 3], [0.0, 0.0, 1.0], [1.0; 4]);
    v.pos = [2.0, 0.0, 0.0, 2.0];
    let a = run(&st, v);
    let c = 0.04 + 0.8 * norm([-2.0, 0.0, 1.0])[2];
    assert_rgba(&a[slot::FRONT..], [c, c, c, 1.0], "front");
    assert_eq!((a[slot::FRONT] * 255.0).round(), 101.0);
}

#[test]
fn spot_light_inside_and_outside_the_cone() {
    let mut st = lit_state();
    let l = &mut st.lighting.lights[0];
    l.position = [0.0, 0.0, 5.0, 1.0];
    l.ambient = [0.5, 0.5, 0.5, 1.0];
    l.spot_direction = [0.0, 0.0, -2.0]; // normalized by the pipeline
    l.spot_cutoff = 30.0;
    l.spot_exponent = 2.0;
    // Inside: cos = 5/√26 > cos 30°.
    let a = run(&st, vert([1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [1.0; 4]));
    let cos_a = 5.0 / 26f64.sqrt();
    let spot = cos_a.powf(2.0);
    let c = 0.04 + spot * (0.5 * 0.2 + 0.8 * cos_a);
    assert_rgba(&a[slot::FRONT..], [c, c, c, 1.0], "inside");
    // The same scene on llvmpipe (Mesa 22.3.6) reads back 227 and 10.
    assert_eq!((a[slot::FRONT] * 255.0).round(), 227.0);
    // Outside: cos = 5/√41 < cos 30°: only the scene colour (spot also removes ambient).
    let a = run(&st, vert([4.0, 0.0, 0.0], [0.0, 0.0, 1.0], [1.0; 4]));
    assert_rgba(&a[slot::FRONT..], [0.04, 0.04, 0.04, 1.0], "outside");
    assert_eq!((a[slot::FRONT] * 255.0).round(), 10.0);
}

#[test]
fn two_sided_back_uses_negated_normal_and_back_material() {
    let mut st = lit_state();
    st.lighting.model.two_side = true;
    st.lighting.materials[1].diffuse = [0.0, 0.0, 1.0, 0.5];
    st.lighting.materials[1].ambient = [0.0, 0.0, 0.0, 1.0];
    let a = run(&st, vert([0.0, 0.0, 0.0], [0.0, 0.0, -1.0], [1.0; 4]));
    // Front: n·L = −1, nothing but the scene colour.
    assert_rgba(&a[slot::FRONT..], [0.04, 0.04, 0.04, 1.0], "front");
    // Back: −n·L = 1; back scene = 0 (ambient 0), alpha from the back diffuse.
    assert_rgba(&a[slot::BACK..], [0.0, 0.0, 1.0, 0.5], "back");
}

#[test]
fn color_material_replaces_ambient_and_diffuse() {
    let mut st = lit_state();
    st.enables.color_material = true;
    // Light at 60° from the normal: n·L = 0.5.
    st.lighting.lights[0].position = [3f32.sqrt() / 2.0, 0.0, 0.5, 0.0];
    let a = run(&st, vert([0.0; 3], [0.0, 0.0, 1.0], [1.0, 0.0, 0.5, 0.25]));
    let nl = 0.5;
    assert_rgba(&a[slot::FRONT..], [0.2 + nl, 0.0, 0.2 * 0.5 + 0.5 * nl, 0.25], "front");
    // Only the back tracks: the front keeps its material.
    st.lighting.color_material_face = Faces::Back;
    st.lighting.color_material_mode = ColorMaterialMode::Diffuse;
    let a = run(&st, vert([0.0; 3], [0.0, 0.0, 1.0], [1.0, 0.0, 0.5, 0.25]));
    let c = 0.04 + 0.8 * nl;
    assert_rgba(&a[slot::FRONT..], [c, c, c, 1.0], "front material unchanged");
}

#[test]
fn separate_specular_goes_to_the_secondary_colour() {
    let mut st = lit_state();
    st.lighting.lights[0].specular = [0.1, 0.1, 0.1, 1.0];
    st.lighting.materials[0].specular = [1.0, 1.0, 1.0, 1.0];
    st.lighting.materials[0].shininess = 4.0;
    let v = vert([0.0; 3], [0.0, 0.0, 1.0], [1.0; 4]);
    let a = run(&st, v);
    assert_rgba(&a[slot::FRONT..], [0.94, 0.94, 0.94, 1.0], "single colour");
    st.lighting.model.color_control = ColorControl::SeparateSpecular;
    let a = run(&st, v);
    assert_rgba(&a[slot::FRONT..], [0.84, 0.84, 0.84, 1.0], "primary");
    assert_rgba(&a[slot::FRONT_SPEC..], [0.1, 0.1, 0.1, 1.0], "secondary");
}

#[test]
fn normalize_and_rescale_under_uniform_scale() {
    let mut st = lit_state();
    let mv = Mat4::from_scale(glam::Vec3::splat(2.0));
    let unit = vert([0.0; 3], [0.0, 0.0, 1.0], [1.0; 4]);
    let long = vert([0.0; 3], [0.0, 0.0, 0.75], [1.0; 4]);
    // Neither: the normal shrinks to 0.5 (inverse transpose of a 2× scale).
    assert_rgba(&run_mv(&st, mv, unit)[slot::FRONT..], [0.44, 0.44, 0.44, 1.0], "plain");
    st.enables.rescale_normal = true;
    assert_rgba(&run_mv(&st, mv, unit)[slot::FRONT..], [0.84, 0.84, 0.84, 1.0], "rescale, unit");
    // RESCALE keeps a non-unit normal's length; NORMALIZE does not.
    assert_rgba(&run_mv(&st, mv, long)[slot::FRONT..], [0.64, 0.64, 0.64, 1.0], "rescale, 0.75");
    st.enables.normalize = true;
    assert_rgba(&run_mv(&st, mv, long)[slot::FRONT..], [0.84, 0.84, 0.84, 1.0], "normalize");
    // llvmpipe (Mesa 22.3.6) reads back 112, 163 and 214 (= 0.44, 0.64, 0.84) for the
    // plain, rescaled and normalized cases.
}

#[test]
fn zero_shininess_with_attenuation_follows_mesa() {
    // Mesa's generated program feeds n·L as LIT's exponent when the shininess is 0 and the
    // light is attenuated: specular = (n·L)^(n·L) instead of 1.
    let mut st = lit_state();
    let l = &mut st.lighting.lights[0];
    l.position = [0.0, 0.0, 1.0, 1.0];
    l.spot_cutoff = 90.0;
    st.lighting.materials[0].specular = [0.25, 0.25, 0.25, 1.0];
    let p = [1.0f32, 0.0, 0.0];
    let a = run(&st, vert(p, [0.0, 0.0, 1.0], [1.0; 4]));
    let nl = 1.0 / 2f64.sqrt();
    let spot = 1.0; // exponent 0
    let c = 0.04 + spot * (0.8 * nl + 0.25 * nl.powf(nl));
    assert_rgba(&a[slot::FRONT..], [c, c, c, 1.0], "front");
    // llvmpipe (Mesa 22.3.6) reads back 204 here (the spec's value would give 218).
    assert_eq!((a[slot::FRONT] * 255.0).round(), 204.0);
    // Without attenuation the factor is 1 whenever n·L > 0.
    st.lighting.lights[0].spot_cutoff = 180.0;
    let a = run(&st, vert(p, [0.0, 0.0, 1.0], [1.0; 4]));
    let c = 0.04 + 0.8 * nl + 0.25;
    assert_rgba(&a[slot::FRONT..], [c, c, c, 1.0], "no attenuation");
    assert_eq!((a[slot::FRONT] * 255.0).round(), 218.0);
}

#[test]
fn two_sided_zero_front_shininess_uses_pow_0_0_equal_0() {
    // Front shininess 0, back 10 (so Mesa computes half vectors) and n·h < 0 on the front:
    // llvmpipe's pow(0, 0) is 0, so no specular; llvmpipe reads back 153.
    let mut st = lit_state();
    st.lighting.model.two_side = true;
    st.lighting.lights[0].position = [1.0, 0.0, 0.01, 0.0];
    st.lighting.lights[0].ambient = [0.0, 0.0, 0.0, 1.0];
    for m in &mut st.lighting.materials {
        m.specular = [1.0; 4];
    }
    st.lighting.materials[1].shininess = 10.0;
    let a = run(&st, vert([1.0, 0.0, 0.0], [0.7071, 0.0, -0.7071], [1.0; 4]));
    let l = norm([1.0, 0.0, 0.01]);
    let c = 0.04 + 0.8 * (0.7071 * l[0] - 0.7071 * l[2]);
    assert_rgba(&a[slot::FRONT..], [c, c, c, 1.0], "front");
    assert_eq!((a[slot::FRONT] * 255.0).round(), 153.0);
}

#[test]
fn unlit_colour_is_clamped_and_nan_safe() {
    let st = State::default();
    let a = run(&st, vert([0.0; 3], [0.0, 0.0, 1.0], [2.0, -1.0, 0.5, f32::NAN]));
    assert_eq!(&a[slot::FRONT..slot::FRONT + 4], &[1.0, 0.0, 0.5, 0.0]);
    assert_eq!(&a[slot::BACK..slot::BACK + 4], &[1.0, 0.0, 0.5, 0.0]);
    // A zero normal under NORMALIZE gives NaN inside; the output stays in [0, 1].
    let mut st = lit_state();
    st.enables.normalize = true;
    let a = run(&st, vert([0.0; 3], [0.0, 0.0, 0.0], [1.0; 4]));
    assert!(a[..16].iter().all(|c| (0.0..=1.0).contains(c)), "{:?}", &a[..16]);
}
