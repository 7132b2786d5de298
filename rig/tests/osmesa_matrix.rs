//! Every OSMesa format × type against Mesa: `rig/tests/c/osm_matrix.c` asks OSMesaCreateContextExt
//! and OSMesaMakeCurrent for 7 formats × 7 types and prints, for each pair taken, the
//! OSMesaGetIntegerv and OSMesaGetColorBuffer answers, the colour bits, the bytes of a cleared
//! pixel and the memory row the bottom window row lands in with OSMESA_Y_UP 1 and 0, then
//! OSMESA_ROW_LENGTH's effect for every layout. Run on Mesa's libOSMesa (llvmpipe, library path
//! cleared, GL_RENDERER checked) and on glemu, the two outputs must be the same line for line
//! but for the divergences recorded in tests/README.md ("OSMesa formats", "OSMesa 16-bit and
//! float buffers"), each checked here for exactly what it is:
//! - BGRA and ARGB with GL_UNSIGNED_SHORT / GL_FLOAT: Mesa 22.3 writes RGBA order whatever
//!   the layout; glemu writes the order the layout names — the same channel values, permuted;
//! - RGB with GL_UNSIGNED_SHORT: llvmpipe's R16G16B16 target leaves the buffer zero; glemu
//!   writes Mesa's RGBA 16-bit values without the alpha;
//! - BGR: Mesa refuses it with every type; glemu takes it with the three types RGB takes and
//!   writes Mesa's RGB (8-bit, float) or RGBA (16-bit) values in reverse order.

use glemu_rig::probe;
use std::collections::BTreeMap;

/// The program's lines by their key (the text before the first ':'), on Mesa's llvmpipe
/// (`mesa`) or on glemu.
fn run(bin: &std::path::Path, mesa: bool) -> BTreeMap<String, String> {
    probe::run_keyed(bin, mesa.then_some("llvmpipe")).unwrap_or_else(|e| panic!("{e}"))
}

/// The bytes after "first pixel", grouped into channels of `size` bytes.
fn channels(line: &str, size: usize) -> Vec<Vec<u8>> {
    let rest = line.split("first pixel").nth(1).expect("a first pixel").split(';').next().unwrap();
    let bytes: Vec<u8> = rest.split_whitespace().map(|h| u8::from_str_radix(h, 16).unwrap()).collect();
    bytes.chunks(size).map(<[u8]>::to_vec).collect()
}

/// `line` with its first pixel's bytes replaced (the rest is compared as text).
fn without_pixel(line: &str) -> String {
    let (head, tail) = line.split_once("first pixel").unwrap();
    format!("{head}first pixel …;{}", tail.split_once(';').unwrap().1)
}

/// The part of a line from "bottom row" on (where each Y_UP setting puts the bottom row).
fn rows(line: &str) -> &str {
    &line[line.find("bottom row").expect("rows")..]
}

#[test]
fn every_format_and_type_as_mesa_takes_it() {
    let bin = probe::build("osm_matrix").unwrap_or_else(|e| panic!("{e}"));
    let mesa = run(&bin, true);
    let glemu = run(&bin, false);
    let _ = std::fs::remove_file(&bin);
    assert_eq!(mesa.len(), 7 * 7 + 12, "49 format × type lines and Mesa's 12 row-length lines");
    let taken = |m: &BTreeMap<String, String>| m.iter().filter(|(k, v)| !k.starts_with("row-length") && v.contains("size")).count();
    assert_eq!(taken(&mesa), 13, "Mesa 22.3 takes RGBA, BGRA, ARGB, RGB × 3 types and RGB_565");
    let mut diverged = Vec::new();
    for (key, g) in &glemu {
        let (fmt, ty) = key.trim_start_matches("row-length ").split_once(' ').unwrap();
        let size = match ty {
            "UNSIGNED_SHORT" => 2,
            "FLOAT" => 4,
            _ => 1,
        };
        let m = mesa.get(key);
        match (fmt, ty, m) {
            ("BGRA" | "ARGB", "UNSIGNED_SHORT" | "FLOAT", Some(m)) if !key.starts_with("row-length") => {
                let (mc, gc) = (channels(m, size), channels(g, size));
                let order: [usize; 4] = if fmt == "BGRA" { [2, 1, 0, 3] } else { [3, 0, 1, 2] };
                assert_eq!(gc, order.map(|c| mc[c].clone()), "{key}: Mesa's RGBA channels in the layout's order");
                assert_eq!(without_pixel(g), without_pixel(m), "{key}");
                diverged.push(key.clone());
            }
            ("RGB", "UNSIGNED_SHORT", Some(m)) if !key.starts_with("row-length") => {
                assert!(channels(m, 2).iter().all(|c| c == &[0, 0]), "{key}: llvmpipe's RGB 16-bit target left zeros: {m}");
                let rgba = channels(&mesa["RGBA UNSIGNED_SHORT"], 2);
                assert_eq!(channels(g, 2), rgba[..3], "{key}: Mesa's RGBA 16-bit values without alpha");
                assert_eq!(rows(g), rows(&mesa["RGBA UNSIGNED_SHORT"]), "{key}: rows as RGBA's");
                assert_eq!(without_pixel(g).split("bottom row").next(), without_pixel(m).split("bottom row").next(), "{key}");
                diverged.push(key.clone());
            }
            ("BGR", _, m) => {
                if key.starts_with("row-length") {
                    assert!(m.is_none(), "Mesa has no BGR buffer to lay out");
                    let rgb = &mesa[&format!("row-length RGB {ty}")];
                    assert_eq!(g, rgb, "{key}: as RGB's");
                } else if g.contains("refused") {
                    assert_eq!(Some(g), m, "{key}: refused as Mesa refuses it");
                    continue;
                } else {
                    assert_eq!(m.map(String::as_str), Some(" make-current refused"), "{key}: Mesa refuses BGR");
                    assert!(["UNSIGNED_BYTE", "UNSIGNED_SHORT", "FLOAT"].contains(&ty), "{key}: glemu takes BGR only with RGB's types");
                    let from = if ty == "UNSIGNED_SHORT" { "RGBA" } else { "RGB" };
                    let mut want = channels(&mesa[&format!("{from} {ty}")], size);
                    want.truncate(3);
                    want.reverse();
                    assert_eq!(channels(g, size), want, "{key}: Mesa's RGB values reversed");
                }
                diverged.push(key.clone());
            }
            _ => assert_eq!(Some(g), m, "{key}: glemu's line against Mesa's"),
        }
    }
    for key in mesa.keys() {
        assert!(glemu.contains_key(key), "{key}: printed on Mesa, not on glemu");
    }
    assert_eq!(diverged.len(), 4 + 1 + 6, "the recorded divergences and no others: {diverged:?}");
}
