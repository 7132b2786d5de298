//! Every instruction-set level gives the same pixels: every scene rendered by glemu through
//! the C ABI at the CPU's own level and at each level below it (GLEMU_SIMD=avx2, sse2,
//! scalar; src/simd/), compared byte for byte. A level above the CPU's is capped to the CPU's
//! by glemu itself, so on a CPU without AVX2 the avx2 run repeats the sse2 one; the test
//! prints which levels the CPU has. (The AVX-512 instances run in the native pass on CPUs
//! that have AVX-512.)
//!
//! Needs target/<profile>/(deps/)libOSMesa.so from package glemu-osmesa (a dev-dependency).

use glemu_rig::impls::{self, Impl, RenderJob};
use glemu_rig::scenes;
use std::path::{Path, PathBuf};

const RENDER: &str = env!("CARGO_BIN_EXE_glemu-render");
const W: u32 = 301;
const H: u32 = 233;
const LEVELS: [(&str, Option<&str>); 4] = [("native", None), ("avx2", Some("avx2")), ("sse2", Some("sse2")), ("scalar", Some("scalar"))];

fn out(scene: &str, level: &str) -> PathBuf {
    impls::target_dir(Path::new(RENDER)).join("simd_levels").join(format!("{scene}-{level}.png"))
}

#[test]
fn every_scene_is_identical_at_every_simd_level() {
    #[cfg(target_arch = "x86_64")]
    eprintln!(
        "CPU: avx2 {}, avx512f {}",
        std::arch::is_x86_feature_detected!("avx2"),
        std::arch::is_x86_feature_detected!("avx512f")
    );
    let mut checked = 0;
    for scene in scenes::names() {
        let mut pictures = Vec::new();
        for (level, var) in LEVELS {
            let mut job = RenderJob::new(scene, W, H, out(scene, level));
            if let Some(v) = var {
                job.env.push(("GLEMU_SIMD".into(), v.into()));
            }
            let r = impls::render(Impl::Glemu, Path::new(RENDER), &job).unwrap_or_else(|e| panic!("{scene} at {level}: {e}"));
            assert!(r.renderer.contains("glemu"), "{scene}: renderer {:?}", r.renderer);
            pictures.push((level, r.picture));
        }
        let (_, reference) = &pictures[0];
        assert!(reference.rgba.chunks_exact(4).any(|p| p != &reference.rgba[..4]), "{scene}: one flat colour, nothing was drawn");
        for (level, p) in &pictures[1..] {
            let first = p.rgba.iter().zip(&reference.rgba).position(|(a, b)| a != b);
            assert_eq!(first.map(|i| (i / 4 % W as usize, i / 4 / W as usize)), None, "{scene}: {level} differs from the native level at this pixel");
        }
        checked += 1;
    }
    assert!(checked >= 37, "the 37 scenes of the table ran ({checked})");
}
