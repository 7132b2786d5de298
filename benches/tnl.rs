//! Transform and lighting (`glemu::internals::tnl::transform::TnlSetup::run`): 1024 distinct vertices
//! of a tessellated sphere (so the vertex-reuse cache never hits) through modelview,
//! projection, normal transform with GL_NORMALIZE and lighting, into clip vertices.
//! See benches/README.md for the command and measured figures.

use criterion::{black_box, criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};
use glam::{Mat4, Vec3};
use glemu::internals::state::{State, MAX_TEXTURE_UNITS};
use glemu::internals::tnl::transform::TnlSetup;
use glemu::internals::tnl::ClipVertex;
use glemu::internals::vertex::VertexIn;

mod common;

const N: usize = 1024;

/// 32 × 32 points of a unit sphere, normal = position, colour varying with the position.
fn sphere() -> Vec<VertexIn> {
    let mut v = Vec::with_capacity(N);
    for i in 0..32 {
        for j in 0..32 {
            let theta = (i as f32 + 0.5) / 32.0 * std::f32::consts::PI;
            let phi = j as f32 / 32.0 * std::f32::consts::TAU;
            let n = [theta.sin() * phi.cos(), theta.sin() * phi.sin(), theta.cos()];
            v.push(VertexIn {
                pos: [n[0], n[1], n[2], 1.0],
                normal: n,
                color: [0.5 + 0.5 * n[0], 0.5 + 0.5 * n[1], 0.5 + 0.5 * n[2], 1.0],
                tex: [[0.0, 0.0, 0.0, 1.0]; MAX_TEXTURE_UNITS],
                edge: true,
                secondary: [0.0; 3],
                fog: 0.0,
            });
        }
    }
    v
}

/// `lights` = 0 (unlit), 1 (directional, white, specular shininess 32) or 2 (plus a
/// positional light with distance attenuation): the state of a typical lit-object demo.
fn state(lights: usize) -> State {
    let mut st = State::default();
    st.enables.normalize = true;
    if lights > 0 {
        st.enables.lighting = true;
        let m = &mut st.lighting.materials;
        for face in m.iter_mut() {
            face.specular = [1.0, 1.0, 1.0, 1.0];
            face.shininess = 32.0;
        }
        let l0 = &mut st.lighting.lights[0];
        st.enables.light[0] = true;
        l0.position = [0.3, 0.5, 0.8, 0.0];
    }
    if lights > 1 {
        st.enables.light[1] = true;
        let l1 = &mut st.lighting.lights[1];
        l1.position = [2.0, -1.0, 1.0, 1.0];
        l1.diffuse = [0.4, 0.4, 1.0, 1.0];
        l1.specular = [0.5, 0.5, 0.5, 1.0];
        l1.attenuation = [1.0, 0.05, 0.01];
    }
    st
}

fn bench_tnl(c: &mut Criterion) {
    let input = sphere();
    let modelview = Mat4::from_translation(Vec3::new(0.0, 0.0, -4.0))
        * Mat4::from_axis_angle(Vec3::new(1.0, 1.0, 0.0).normalize(), 0.6)
        * Mat4::from_scale(Vec3::splat(1.5));
    let projection = Mat4::perspective_rh_gl(1.0, 1.0, 0.5, 20.0);
    let tex = [Mat4::IDENTITY; MAX_TEXTURE_UNITS];
    let mut g = c.benchmark_group("tnl");
    g.throughput(Throughput::Elements(N as u64));
    for (name, lights) in [("unlit", 0), ("1_light", 1), ("2_lights", 2)] {
        let st = state(lights);
        let setup = TnlSetup::new(&st, &modelview, &projection, &tex, 0);
        assert_eq!(setup.lit(), lights > 0);
        let mut out: Vec<ClipVertex> = Vec::with_capacity(N);
        g.bench_function(BenchmarkId::new("1024_vertices", name), |b| {
            b.iter(|| {
                setup.run(&st, black_box(&input), &mut out);
                black_box(&out);
            })
        });
    }
    g.finish();
}


criterion_group! { name = benches; config = common::config(); targets = bench_tnl }
criterion_main!(benches);
