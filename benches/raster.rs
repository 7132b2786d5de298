//! Triangle setup (`glemu::internals::raster::triangle::rasterize`): snapping, facing, edge functions,
//! pixel bounds and the attribute planes, for batches of 256 triangles of about 50 and 5000
//! pixels at varied sub-pixel positions.
//! - `setup`: the sink keeps the edges without walking them (setup cost alone).
//! - `setup+spans`: the sink walks the edges into spans (`raster::edge::for_each_span`)
//!   and only counts them — everything up to the fragment stage.
//!
//! See benches/README.md for the command and measured figures.

use criterion::{black_box, criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};
use glemu::internals::raster::edge::Edge;
use glemu::internals::raster::triangle::{rasterize, TriParams};
use glemu::internals::raster::{var, ClipRect, Planes, SpanSink, WinVertex};

mod common;

const BATCH: usize = 256;
const CLIP: ClipRect = ClipRect { x0: 0, y0: 0, x1: 1024, y1: 1024 };

/// Keeps each triangle's planes and bounds; never produces spans.
#[derive(Default)]
struct SetupOnly {
    sum: f32,
    area: i64,
}

impl SpanSink for SetupOnly {
    fn span(&mut self, _: &Planes, _: i32, _: i32, _: i32) {}
    fn edges(&mut self, planes: &Planes, edges: &[Edge], b: (i32, i32, i32, i32)) {
        self.sum += planes.z.a + planes.var[planes.n_var - 1].c;
        self.area += (b.2 - b.0) as i64 * (b.3 - b.1) as i64 + edges.len() as i64;
    }
}

/// Walks the edges (the default `SpanSink::edges`) and counts the pixels of the spans.
#[derive(Default)]
struct CountSpans {
    pixels: u64,
}

impl SpanSink for CountSpans {
    fn span(&mut self, _: &Planes, _: i32, x0: i32, x1: i32) {
        self.pixels += (x1 - x0) as u64;
    }
}

/// Right triangles with legs `leg` (area leg²/2), spread over the 1024² clip rectangle,
/// half of them clockwise, with smooth colour and (for n_var 16) texture coordinates.
fn triangles(leg: f32, n_var: usize) -> Vec<[WinVertex; 3]> {
    (0..BATCH)
        .map(|i| {
            let fx = (i as f32 * 0.618_034).fract();
            let fy = (i as f32 * 0.414_214).fract();
            let ox = (i % 16) as f32 * (1000.0 - leg) / 16.0 + fx;
            let oy = (i / 16) as f32 * (1000.0 - leg) / 16.0 + fy;
            let corner = |x: f32, y: f32, k: usize| {
                let mut v = WinVertex { x: ox + x, y: oy + y, z: 0.25 + 0.1 * k as f32, inv_w: 1.0, ..WinVertex::default() };
                for j in 0..n_var {
                    v.var[j] = ((k * 7 + j * 3) % 11) as f32 / 10.0;
                }
                if n_var > var::TEX + 3 {
                    v.var[var::TEX + 3] = 1.0;
                }
                v
            };
            let (a, b, c) = (corner(0.0, 0.0, 0), corner(leg, 0.0, 1), corner(0.0, leg, 2));
            if i % 2 == 0 {
                [a, b, c]
            } else {
                [a, c, b]
            }
        })
        .collect()
}

fn bench_raster(c: &mut Criterion) {
    let mut g = c.benchmark_group("raster");
    g.throughput(Throughput::Elements(BATCH as u64));
    // Legs 10 and 100 pixels: 50 and 5000 pixels per triangle.
    for (size, leg) in [("50px", 10.0f32), ("5000px", 100.0)] {
        for (what, n_var) in [("color", 4usize), ("color+tex", 16)] {
            let tris = triangles(leg, n_var);
            let p = TriParams { n_var, ..TriParams::default() };
            g.bench_function(BenchmarkId::new(format!("setup/{what}"), size), |b| {
                let mut sink = SetupOnly::default();
                b.iter(|| {
                    for t in black_box(&tris) {
                        rasterize(t, &p, &CLIP, &mut sink);
                    }
                    black_box((sink.sum, sink.area));
                })
            });
        }
        let tris = triangles(leg, 4);
        let p = TriParams { n_var: 4, ..TriParams::default() };
        let mut check = CountSpans::default();
        for t in &tris {
            rasterize(t, &p, &CLIP, &mut check);
        }
        // Each triangle covers about leg²/2 pixels (exactly, up to the tie rule on the
        // diagonal: a few pixels per triangle either way).
        let expect = (leg * leg / 2.0) as u64 * BATCH as u64;
        assert!(check.pixels.abs_diff(expect) <= expect / 5, "{} pixels, expected about {expect}", check.pixels);
        g.bench_function(BenchmarkId::new("setup+spans/color", size), |b| {
            let mut sink = CountSpans::default();
            b.iter(|| {
                for t in black_box(&tris) {
                    rasterize(t, &p, &CLIP, &mut sink);
                }
                black_box(sink.pixels);
            })
        });
    }
    g.finish();
}


criterion_group! { name = benches; config = common::config(); targets = bench_raster }
criterion_main!(benches);
