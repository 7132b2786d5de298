//! Span fill per fragment path (`glemu::internals::fragment::FragmentPath` through `FragmentSink`): a
//! 256×256 region drawn as two triangles (rasterized by `raster::triangle::rasterize`, whose
//! setup is < 1 % of the time here) into a 256² RGBA8 framebuffer with 24-bit depth, for each
//! specialised path the state selects. The bench id names the state; the chosen stages
//! (`FragmentPath::describe`) are printed once before each bench.
//! See benches/README.md for the command and measured figures.

use criterion::{black_box, criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};
use glemu::internals::fragment::texturing::{ClassicMode, CombineK, TexK, TexRef, UnitK};
use glemu::internals::fragment::{FragmentInputs, FragmentPath, FragmentSink};
use glemu::internals::framebuffer::{FbConfig, Framebuffer};
use glemu::internals::raster::triangle::{rasterize, TriParams};
use glemu::internals::raster::{var, ClipRect, WinVertex};
use glemu::internals::state::fragment::{BlendFactor, CompareFunc, FogMode};
use glemu::internals::state::State;
use glemu::internals::texture::sample::Sampler;
use glemu::internals::texture::{BaseFormat, Filter, Level, Params, Target, Wrap};
use std::sync::Arc;

mod common;

const S: u32 = 256;

#[derive(Clone, Copy)]
enum Color {
    /// The same colour at every vertex, each channel ·255 an integer (far from a rounding
    /// tie), so the constant-colour proof (fragment/flat.rs) succeeds.
    Flat,
    /// Different colours per vertex, alpha 0.6.
    Smooth,
}

/// The two triangles covering [0, 256)², n_var varyings: colour, fog coordinate (slot 8,
/// 1 … 9 across the region), unit 0's (s, t, 0, 1) = window position / 256.
fn quad(color: Color, n_var: usize) -> ([[WinVertex; 3]; 2], TriParams) {
    let s = S as f32;
    let v = |x: f32, y: f32, k: usize| {
        let mut w = WinVertex { x, y, z: 0.2 + 0.5 * (x + y) / (2.0 * s), inv_w: 1.0, ..WinVertex::default() };
        let c = match color {
            Color::Flat => [0.2, 0.6, 0.8, 1.0],
            Color::Smooth => [[1.0, 0.2, 0.1, 0.6], [0.1, 1.0, 0.3, 0.6], [0.2, 0.3, 1.0, 0.6], [0.9, 0.9, 0.2, 0.6]][k],
        };
        w.var[var::COLOR..var::COLOR + 4].copy_from_slice(&c);
        w.var[var::FOG] = 1.0 + 8.0 * (x + y) / (2.0 * s);
        w.var[var::TEX..var::TEX + 4].copy_from_slice(&[x / s, y / s, 0.0, 1.0]);
        w
    };
    let (a, b, c, d) = (v(0.0, 0.0, 0), v(s, 0.0, 1), v(s, s, 2), v(0.0, s, 3));
    ([[a, b, c], [a, c, d]], TriParams { n_var, ..TriParams::default() })
}

/// A 256² RGBA8 texture of pseudo-random opaque texels, as unit 0 with `mode`, filtered `filter`.
fn texture(mode: ClassicMode, filter: Filter) -> TexRef {
    let texels = (0..S * S).map(|i| i.wrapping_mul(2_654_435_761) | 0xff00_0000).collect();
    let level = Arc::new(Level { width: S, height: S, border: 0, internal_format: 0x1908, base: BaseFormat::Rgba, texels });
    let params = Params { min_filter: filter, mag_filter: filter, wrap: [Wrap::Repeat; 3], ..Params::default() };
    let sampler = Sampler::new(Target::T2D, &params, vec![vec![level]], false);
    let env = CombineK::classic(mode, BaseFormat::Rgba, [0.0; 4]);
    let unit = UnitK { unit: 0, target: Target::T2D, sampler, env, bias: 0.0 };
    TexRef(Arc::new(TexK { units: vec![unit], needs_primary: false }))
}

struct Case {
    name: &'static str,
    color: Color,
    n_var: usize,
    depth: bool,
    fog: bool,
    blend: bool,
    tex: Option<(ClassicMode, Filter)>,
    general: bool,
}

const BASE: Case =
    Case { name: "", color: Color::Smooth, n_var: 4, depth: false, fog: false, blend: false, tex: None, general: false };

fn cases() -> Vec<Case> {
    vec![
        Case { name: "flat_depth", color: Color::Flat, depth: true, ..BASE },
        Case { name: "smooth", ..BASE },
        Case { name: "smooth_depth", depth: true, ..BASE },
        Case { name: "smooth_depth_general_path", depth: true, general: true, ..BASE },
        Case { name: "smooth_depth_fog_linear", depth: true, fog: true, n_var: 9, ..BASE },
        Case { name: "smooth_blend_src_alpha", blend: true, ..BASE },
        Case { name: "tex_replace_nearest", n_var: 16, tex: Some((ClassicMode::Replace, Filter::Nearest)), ..BASE },
        Case { name: "tex_replace_linear", n_var: 16, tex: Some((ClassicMode::Replace, Filter::Linear)), ..BASE },
        Case {
            name: "tex_modulate_linear_depth",
            n_var: 16,
            depth: true,
            tex: Some((ClassicMode::Modulate, Filter::Linear)),
            ..BASE
        },
    ]
}

fn state(c: &Case) -> (State, FragmentInputs) {
    let mut st = State::default();
    st.enables.dither = false;
    if c.depth {
        // LEQUAL with writes: every repetition of the same quad passes again.
        st.enables.depth_test = true;
        st.depth.func = CompareFunc::Lequal;
        st.depth.write = true;
    }
    if c.fog {
        st.enables.fog = true;
        st.fog.mode = FogMode::Linear;
        st.fog.start = 0.0;
        st.fog.end = 10.0;
        st.fog.color = [0.5, 0.5, 0.5, 1.0];
    }
    if c.blend {
        st.enables.blend = true;
        let k = &mut st.color;
        (k.src_rgb, k.dst_rgb, k.src_alpha, k.dst_alpha) =
            (BlendFactor::SrcAlpha, BlendFactor::OneMinusSrcAlpha, BlendFactor::SrcAlpha, BlendFactor::OneMinusSrcAlpha);
    }
    let inp = FragmentInputs { color_sum: false, tex: c.tex.map(|(m, f)| texture(m, f)), count: None };
    (st, inp)
}

fn bench_fragment(cr: &mut Criterion) {
    let clip = ClipRect { x0: 0, y0: 0, x1: S as i32, y1: S as i32 };
    let mut g = cr.benchmark_group("fragment");
    g.throughput(Throughput::Elements((S * S) as u64));
    for c in cases() {
        let (st, inp) = state(&c);
        let mut fb = Framebuffer::new(S, S, FbConfig { depth_bits: 24, stencil_bits: 8, accum_bits: 0 });
        let far = fb.depth_max();
        fb.depth.fill(far);
        let path = if c.general { FragmentPath::general(&st, &fb, &inp) } else { FragmentPath::new(&st, &fb, &inp) };
        println!("fragment/{}: stages [{}]", c.name, path.describe());
        let (tris, p) = quad(c.color, c.n_var);
        let mut sink = FragmentSink::new(&path, &mut fb);
        for t in &tris {
            rasterize(t, &p, &clip, &mut sink);
        }
        drop(sink);
        // The quad was drawn once before timing: every pixel written (none left at the
        // cleared 0), and with the depth test every depth below the far value.
        assert!(fb.color.iter().all(|&px| px != 0), "{}: pixels not drawn", c.name);
        if c.depth {
            assert!(fb.depth.iter().all(|&d| d < far), "{}: depth not written", c.name);
        }
        let mut sink = FragmentSink::new(&path, &mut fb);
        g.bench_function(BenchmarkId::new("fill_256x256", c.name), |b| {
            b.iter(|| {
                for t in black_box(&tris) {
                    rasterize(t, &p, &clip, &mut sink);
                }
            })
        });
    }
    g.finish();
}


criterion_group! { name = benches; config = common::config(); targets = bench_fragment }
criterion_main!(benches);
