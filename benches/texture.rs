//! Texture sampling per filter (`glemu::internals::texture::sample::Sampler::sample`): a 256×256 screen
//! of fragments, in chunks of `CHUNK`, sampling a 256² RGBA8 texture (REPEAT; mipmapped
//! filters get the full chain down to 1×1). The coordinates (and their derivatives) are
//! computed before timing, so only the sampler is measured.
//! - NEAREST and LINEAR map one texel to one pixel (no λ: min = mag).
//! - The mipmap filters map 1.5 texels to a pixel (λ ≈ 0.56: minified, between levels 0
//!   and 1), so LINEAR_MIPMAP_LINEAR (trilinear) really blends two levels.
//!
//! See benches/README.md for the command and measured figures.

use criterion::{black_box, criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};
use glemu::internals::texture::mipmap;
use glemu::internals::texture::sample::{Sampler, TexCoords, CHUNK};
use glemu::internals::texture::{BaseFormat, Filter, Level, LevelRef, Params, Target, Wrap};
use std::sync::Arc;

mod common;

const S: u32 = 256;

fn levels(mipmapped: bool) -> Vec<LevelRef> {
    let texels = (0..S * S).map(|i| i.wrapping_mul(2_654_435_761)).collect();
    let base = Level { width: S, height: S, border: 0, internal_format: 0x1908, base: BaseFormat::Rgba, texels };
    let mut v = vec![];
    if mipmapped {
        v = mipmap::generate(&base).into_iter().map(Arc::new).collect();
    }
    v.insert(0, Arc::new(base));
    v
}

/// The chunks of a 256² screen where pixel (x, y) samples ((x + ½)·scale/256, (y + ½)·scale/256).
fn screen(scale: f32) -> Vec<TexCoords> {
    let mut out = vec![];
    for y in 0..S {
        for x0 in (0..S as usize).step_by(CHUNK) {
            let mut c = TexCoords::default();
            for i in 0..CHUNK {
                c.s[i] = ((x0 + i) as f32 + 0.5) * scale / S as f32;
                c.t[i] = (y as f32 + 0.5) * scale / S as f32;
                c.dx[0][i] = scale / S as f32;
                c.dy[1][i] = scale / S as f32;
            }
            out.push(c);
        }
    }
    out
}

fn bench_texture(c: &mut Criterion) {
    let mut g = c.benchmark_group("texture");
    g.throughput(Throughput::Elements((S * S) as u64));
    let cases = [
        ("nearest", Filter::Nearest, Filter::Nearest, 1.0f32),
        ("linear", Filter::Linear, Filter::Linear, 1.0),
        ("linear_mipmap_nearest", Filter::LinearMipmapNearest, Filter::Linear, 1.5),
        ("linear_mipmap_linear", Filter::LinearMipmapLinear, Filter::Linear, 1.5),
    ];
    for (name, min, mag, scale) in cases {
        let params = Params { min_filter: min, mag_filter: mag, wrap: [Wrap::Repeat; 3], ..Params::default() };
        let lv = levels(min.is_mipmap());
        assert_eq!(lv.len(), if min.is_mipmap() { 9 } else { 1 });
        let sampler = Sampler::new(Target::T2D, &params, vec![lv], false);
        assert_eq!(sampler.needs_derivatives(), min.is_mipmap());
        let coords = screen(scale);
        let mut out = [0u32; CHUNK];
        g.bench_function(BenchmarkId::new("sample_256x256", name), |b| {
            b.iter(|| {
                let mut acc = 0u32;
                for cc in black_box(&coords) {
                    sampler.sample(cc, CHUNK, 0.0, &mut out);
                    acc = acc.wrapping_add(out[CHUNK - 1]);
                }
                black_box(acc)
            })
        });
    }
    g.finish();
}


criterion_group! { name = benches; config = common::config(); targets = bench_texture }
criterion_main!(benches);
