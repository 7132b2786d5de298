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

use glemu_rig::impls::{self, run_with_timeout};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Duration;

fn build() -> PathBuf {
    let exe = std::env::current_exe().unwrap();
    let lib = impls::glemu_lib_dir(&impls::profile_dir(&exe)).expect("glemu-lib");
    let dir = impls::target_dir(&exe).join("color-material");
    std::fs::create_dir_all(&dir).unwrap();
    let bin = dir.join(format!("osm_colormat.{}", std::process::id()));
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let out = Command::new(std::env::var("CC").unwrap_or_else(|_| "cc".into()))
        .args(["-std=c89", "-pedantic", "-Wall", "-Wextra", "-Werror"])
        .arg(format!("-I{}", root.join("../include").display()))
        .arg(root.join("tests/c/osm_colormat.c"))
        .arg(format!("-L{}", lib.display()))
        .args(["-l:libOSMesa.so.8", "-o"])
        .arg(&bin)
        .output()
        .expect("cc runs (apt-get install build-essential)");
    assert!(out.status.success(), "building osm_colormat.c: {}", String::from_utf8_lossy(&out.stderr));
    bin
}

/// The program's lines by case, on Mesa's `driver` or (None) on glemu.
fn run(bin: &Path, driver: Option<&str>) -> BTreeMap<String, String> {
    let mut cmd = Command::new(bin);
    for k in ["LD_LIBRARY_PATH", "LD_PRELOAD", "GALLIUM_DRIVER"] {
        cmd.env_remove(k);
    }
    match driver {
        Some(d) => cmd.env("GALLIUM_DRIVER", d),
        None => {
            let exe = std::env::current_exe().unwrap();
            cmd.env("LD_LIBRARY_PATH", impls::glemu_lib_dir(&impls::profile_dir(&exe)).unwrap())
        }
    };
    let o = run_with_timeout(cmd, Duration::from_secs(60)).expect("osm_colormat runs");
    assert!(o.status.success(), "osm_colormat: {}\n{}", o.status, String::from_utf8_lossy(&o.stderr));
    let stderr = String::from_utf8_lossy(&o.stderr);
    let renderer = stderr.lines().find_map(|l| l.strip_prefix("renderer: ")).unwrap_or("");
    let want = driver.unwrap_or("glemu");
    assert!(renderer.contains(want) && (driver.is_none() || !renderer.contains("glemu")), "{want} expected: {renderer:?}");
    String::from_utf8(o.stdout)
        .unwrap()
        .lines()
        .map(|l| {
            let (k, v) = l.split_once(':').unwrap();
            (k.to_string(), v.trim().to_string())
        })
        .collect()
}

const WHITE: &str = "diffuse 1.000 1.000 1.000; pixel 255 255 255; error 0x0";
const GREY: &str = "diffuse 0.500 0.500 0.500; pixel 128 128 128; error 0x0";
const GREEN: &str = "diffuse 0.000 1.000 0.000; pixel 0 255 0; error 0x0";
const TRACKED: &str = "diffuse 0.250 0.500 0.750; pixel 64 128 191; error 0x0";

#[test]
fn enabling_color_material_takes_the_current_colour() {
    let bin = build();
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
