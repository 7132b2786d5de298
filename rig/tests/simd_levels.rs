//! Every instruction-set level gives the same pixels: every scene rendered by glemu through
//! the C ABI at the CPU's own level, with GLEMU_NO_AVX512 (AVX2 at most) and with
//! GLEMU_NO_AVX2 (the SSE2 baseline instances), compared byte for byte. On a CPU without
//! AVX-512 the first two are the same level, and without AVX2 all three are; the test then
//! still checks what it can (it prints which levels the CPU has).
//!
//! Needs target/<profile>/(deps/)libOSMesa.so from package glemu-osmesa (a dev-dependency).

use glemu_rig::impls::{self, Impl, RenderJob};
use glemu_rig::scenes;
use std::path::{Path, PathBuf};

const RENDER: &str = env!("CARGO_BIN_EXE_glemu-render");
const W: u32 = 301;
const H: u32 = 233;
const LEVELS: [(&str, Option<&str>); 3] = [("native", None), ("no-avx512", Some("GLEMU_NO_AVX512")), ("sse2", Some("GLEMU_NO_AVX2"))];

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
                job.env.push((v.into(), "1".into()));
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
    assert!(checked >= 35, "the 35 scenes of the table ran ({checked})");
}
