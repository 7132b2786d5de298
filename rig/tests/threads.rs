//! Deferred, band-parallel rendering gives the pixels of immediate rendering: every scene
//! rendered by glemu through the C ABI with GLEMU_THREADS=0 (each span rendered when it is
//! produced), 1 (recorded, rendered by bands on the calling thread) and 2 (bands shared by
//! two threads), compared byte for byte. The size is odd so the last band is a short one,
//! and large enough that the lit scenes pass the threshold for using a second thread.
//! The accumulation scenes run too, in both accumulation modes: glAccum and the accumulation
//! clear join the deferred queue, so an accumulated frame is rendered band by band.
//!
//! Needs target/<profile>/(deps/)libOSMesa.so from package glemu-osmesa (a dev-dependency).

use glemu_rig::impls::{self, Impl, RenderJob};
use glemu_rig::scenes;
use std::path::{Path, PathBuf};

const RENDER: &str = env!("CARGO_BIN_EXE_glemu-render");
const W: u32 = 613;
const H: u32 = 417;

fn out(scene: &str, threads: &str) -> PathBuf {
    impls::target_dir(Path::new(RENDER))
        .join("threads")
        .join(format!("{scene}-{threads}.png"))
}

#[test]
fn every_scene_is_identical_with_0_1_and_2_threads() {
    let mut checked = 0;
    let plain = scenes::names().into_iter().map(|s| (s, None));
    let accum = scenes::ACCUM_SCENES.iter().flat_map(|s| [(s.name, Some("float")), (s.name, Some("mesa"))]);
    for (scene, accum_mode) in plain.chain(accum) {
        let mut pictures = Vec::new();
        for threads in ["0", "1", "2"] {
            let tag = format!("{threads}{}", accum_mode.map_or(String::new(), |m| format!("-{m}")));
            let mut job = RenderJob::new(scene, W, H, out(scene, &tag));
            job.env.push(("GLEMU_THREADS".into(), threads.into()));
            if let Some(m) = accum_mode {
                job.accum_bits = 16;
                job.env.push(("GLEMU_ACCUM".into(), m.into()));
            }
            let r = impls::render(Impl::Glemu, Path::new(RENDER), &job)
                .unwrap_or_else(|e| panic!("{scene} with GLEMU_THREADS={threads}: {e}"));
            assert!(r.renderer.contains("glemu"), "{scene}: renderer {:?}", r.renderer);
            pictures.push((threads, r.picture));
        }
        let (_, reference) = &pictures[0];
        assert!(
            reference.rgba.chunks_exact(4).any(|p| p != &reference.rgba[..4]),
            "{scene}: the picture is one flat colour, nothing was drawn"
        );
        for (threads, p) in &pictures[1..] {
            assert_eq!((p.width, p.height), (reference.width, reference.height));
            let first = p.rgba.iter().zip(&reference.rgba).position(|(a, b)| a != b);
            assert_eq!(
                first.map(|i| (i / 4 % W as usize, i / 4 / W as usize)),
                None,
                "{scene} ({accum_mode:?}): GLEMU_THREADS={threads} differs from immediate rendering at this pixel"
            );
        }
        checked += 1;
    }
    assert!(checked >= 10, "only {checked} scenes");
}
