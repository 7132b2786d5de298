//! glEnable(GL_COLOR_MATERIAL) against Mesa: `rig/tests/c/osm_colormat.c` runs seven short
//! command sequences and prints the front diffuse material and a lit quad's colour after each.
//!
//! GL 2.1 §2.14.3: while COLOR_MATERIAL is enabled the chosen material parameters track the
//! current colour, so enabling it makes them the current colour at once. glemu does that in
//! every case. Mesa 22.3 (llvmpipe and softpipe alike: the state is core Mesa's) does it only
//! when nothing of a glMaterial call is still pending in its vertex module at the glEnable: after
//! glMaterial → glColorMaterial → glEnable (the Red Book's colormat.c) its material stays the
//! glMaterial value, and the same sequence with a glGetMaterialfv or a primitive between gives
//! the current colour — a query changing the picture (§6.1 says queries change no state). The
//! test asserts both sides case by case: where Mesa is consistent the two are equal; in the three
//! sequences where its pending glMaterial lands after the enable, Mesa keeps the glMaterial value
//! and glemu has the current colour (the divergence recorded in tests/README.md, §2.14.3).

use glemu_rig::probe;
use std::collections::BTreeMap;

/// The program's lines by case (values trimmed), on Mesa's `driver` or (None) on glemu.
fn run(bin: &std::path::Path, driver: Option<&str>) -> BTreeMap<String, String> {
    let lines = probe::run_keyed(bin, driver).unwrap_or_else(|e| panic!("{e}"));
    lines.into_iter().map(|(k, v)| (k, v.trim().to_string())).collect()
}

const WHITE: &str = "diffuse 1.000 1.000 1.000; pixel 255 255 255; error 0x0";
const GREY: &str = "diffuse 0.500 0.500 0.500; pixel 128 128 128; error 0x0";
const GREEN: &str = "diffuse 0.000 1.000 0.000; pixel 0 255 0; error 0x0";
const TRACKED: &str = "diffuse 0.250 0.500 0.750; pixel 64 128 191; error 0x0";

#[test]
fn enabling_color_material_takes_the_current_colour() {
    let bin = probe::build("osm_colormat").unwrap_or_else(|e| panic!("{e}"));
    let ours = run(&bin, None);
    // (case, glemu = the spec, Mesa 22.3)
    let cases = [
        ("material_then_enable", WHITE, GREY),
        ("material_query_then_enable", WHITE, WHITE),
        ("material_draw_then_enable", WHITE, WHITE),
        ("green_material_then_enable", GREEN, GREY),
        ("material_green_then_enable", GREEN, GREY),
        ("enabled_then_colour", TRACKED, TRACKED),
        ("tracked_then_disabled", TRACKED, TRACKED),
    ];
    assert_eq!(ours.len(), cases.len(), "{ours:?}");
    for driver in ["llvmpipe", "softpipe"] {
        let mesa = run(&bin, Some(driver));
        assert_eq!(mesa.len(), cases.len(), "{mesa:?}");
        for (case, spec, mesa_22_3) in cases {
            assert_eq!(ours[case], spec, "glemu, {case}");
            assert_eq!(mesa[case], mesa_22_3, "{driver}, {case}");
        }
    }
}
