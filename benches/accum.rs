//! The accumulation buffer's operations (`glemu::internals::accum::apply`, what glAccum runs) over a
//! whole 1024×1024 RGBA8 buffer, in both storage modes: `float` (f32 per channel) and `mesa`
//! (Mesa's SNORM16 arithmetic, bit-exact). Two thread settings: `auto` is what glAccum
//! uses (1024² reaches `PARALLEL_MIN_PIXELS`, so one band-taking thread per core, at most 8,
//! or GLEMU_THREADS), `1_thread` runs on the calling thread only.
//!
//! Repeated ops must not drift into other arithmetic (float MULT 0.5 a thousand times would
//! end in subnormals; ACCUM would overflow), so the value alternates between iterations:
//! ACCUM ±0.5, MULT 0.5 / 2, ADD ±0.25; LOAD and RETURN are idempotent.
//! See benches/README.md for the command and measured figures.

use criterion::{black_box, criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};
use glemu::internals::accum::{apply, apply_with_threads, default_threads, AccumMode, AccumOp, ReturnTarget};
use glemu::internals::framebuffer::{FbConfig, Framebuffer};
use glemu::internals::raster::ClipRect;

mod common;

const S: u32 = 1024;

fn framebuffer(mode: AccumMode) -> Framebuffer {
    let mut fb = Framebuffer::new(S, S, FbConfig { depth_bits: 0, stencil_bits: 0, accum_bits: 16 });
    for (i, p) in fb.color.iter_mut().enumerate() {
        *p = (i as u32).wrapping_mul(2_654_435_761);
    }
    // Realistic contents: half of a frame loaded.
    apply(&mut fb, mode, AccumOp::Load, 0.5, RECT, TARGET);
    fb
}

const RECT: ClipRect = ClipRect { x0: 0, y0: 0, x1: S as i32, y1: S as i32 };
const TARGET: ReturnTarget = ReturnTarget { color_mask: [true; 4], draws: true };

/// The op's value at iteration `i`.
fn value(op: AccumOp, i: u64) -> f32 {
    let odd = i & 1 == 1;
    match op {
        AccumOp::Accum => if odd { -0.5 } else { 0.5 },
        AccumOp::Load => 1.0,
        AccumOp::Return => 1.0,
        AccumOp::Mult => if odd { 2.0 } else { 0.5 },
        AccumOp::Add => if odd { -0.25 } else { 0.25 },
    }
}

fn bench_accum(c: &mut Criterion) {
    let mut g = c.benchmark_group("accum");
    g.throughput(Throughput::Elements((S * S) as u64));
    println!("accum: auto = {} threads", default_threads());
    let ops = [
        ("ACCUM", AccumOp::Accum),
        ("LOAD", AccumOp::Load),
        ("RETURN", AccumOp::Return),
        ("MULT", AccumOp::Mult),
        ("ADD", AccumOp::Add),
    ];
    for (mname, mode) in [("float", AccumMode::Float), ("mesa", AccumMode::Mesa)] {
        let mut fb = framebuffer(mode);
        for (oname, op) in ops {
            for threads in [None, Some(1)] {
                let tname = if threads.is_some() { "1_thread" } else { "auto" };
                let mut i = 0u64;
                g.bench_function(BenchmarkId::new(format!("{mname}/{oname}"), tname), |b| {
                    b.iter(|| {
                        let v = value(op, i);
                        i += 1;
                        match threads {
                            None => apply(&mut fb, mode, op, v, RECT, TARGET),
                            Some(t) => apply_with_threads(&mut fb, mode, op, v, RECT, TARGET, t),
                        }
                        black_box(fb.color[12345]);
                    })
                });
            }
        }
    }
    g.finish();
}


criterion_group! { name = benches; config = common::config(); targets = bench_accum }
criterion_main!(benches);
