//! Selection (GL 2.1 §5.2) against Mesa: `rig/tests/c/osm_select.c` prints, line by line, the
//! state queries and errors of glSelectBuffer, glRenderMode and the name stack, and the hit
//! records of triangles, points, lines, the raster position, glBitmap, glRect, polygon modes,
//! overflow, an empty name stack, depth ranges, a pick region, and what glClear / glAccum /
//! glBitmap do in selection mode. Run on Mesa's libOSMesa (llvmpipe and softpipe, the library
//! path cleared, GL_RENDERER checked) and on glemu, the lines must be equal but for the
//! divergences recorded in tests/README.md (§5.2), each checked for exactly what it is:
//! - glRenderMode(SELECT) before glSelectBuffer, and FEEDBACK before glFeedbackBuffer: both
//!   INVALID_OPERATION; Mesa changes the mode anyway, glemu does not (§2.5: a command that
//!   generates an error has no other effect);
//! - a hit at window depth 1: the spec's greatest unsigned integer, 4294967295; Mesa's
//!   `(GLuint)(2³² · z)` wraps to 0.

use glemu_rig::probe;

/// The program's lines on Mesa's `driver` or (None) on glemu.
fn run(bin: &std::path::Path, driver: Option<&str>) -> Vec<String> {
    probe::run(bin, driver).unwrap_or_else(|e| panic!("{e}"))
}

#[test]
fn selection_as_mesa_but_for_the_recorded_divergences() {
    let bin = probe::build("osm_select").unwrap_or_else(|e| panic!("{e}"));
    let ours = run(&bin, None);
    for driver in ["llvmpipe", "softpipe"] {
        let mesa = run(&bin, Some(driver));
        assert_eq!(mesa.len(), ours.len(), "{driver}: {mesa:#?}\nglemu: {ours:#?}");
        let mut divergent = 0;
        for (m, g) in mesa.iter().zip(&ours) {
            let key = m.split(':').next().unwrap();
            let expected = match key {
                "SELECT before glSelectBuffer" => m.replace("mode 0x1c02", "mode 0x1c00"),
                "FEEDBACK before glFeedbackBuffer" => m.replace("mode 0x1c01", "mode 0x1c00"),
                _ => m.clone(),
            };
            if key == "hits" {
                // The records at depth 1 (triangle 2's maximum, quad 17 at the far plane):
                // 4294967295 on glemu where Mesa wraps to 0, and nothing else differs.
                assert_eq!(g.matches("4294967295").count(), 3, "{g}");
                let back = g.replace("z0..4294967295 2]", "z0..0 2]").replace("z4294967295..4294967295 17]", "z0..0 17]");
                assert_eq!(&back, m, "{driver}, {key}");
                divergent += 1;
                continue;
            }
            if &expected != m {
                divergent += 1;
            }
            assert_eq!(g, &expected, "{driver}, {key}");
        }
        assert_eq!(divergent, 3, "{driver}: the three recorded divergences, each seen");
    }
}
