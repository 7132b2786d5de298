//! The examples that drive glemu's C ABI from Rust — `OSMesa::OsMesaContext` with the
//! compatibility bindings (examples/c_abi.rs) and the `gl` crate beside them
//! (examples/gl_crate.rs) — against pictures computed here from the spec's rules.

#[path = "../../examples/c_abi.rs"]
#[allow(dead_code)]
mod c_abi;
#[path = "../../examples/gl_crate.rs"]
#[allow(dead_code)]
mod gl_crate;

#[test]
fn texgen_stripes_blend_through_the_accumulation_buffer() {
    let size = 128usize;
    let px = c_abi::render(size as u32).unwrap();
    // s = x/2 + 1/2 over the quad (the object plane), the second pass's s moved by 1/8;
    // NEAREST picks texel ⌊4s⌋ (REPEAT); even texels red, odd white; 0.75 and 0.25 weights.
    let texel = |s: f32| ((4.0 * s).floor() as i64).rem_euclid(4);
    let color = |t: i64| if t % 2 == 0 { [255.0, 0.0, 0.0] } else { [255.0, 255.0, 255.0] };
    for y in [3, 64, 120] {
        for x in 0..size {
            let s = (x as f32 + 0.5) / size as f32;
            let (a, b) = (color(texel(s)), color(texel(s + 0.125)));
            let p = &px[(y * size + x) * 4..][..4];
            for c in 0..3 {
                let want = 0.75 * a[c] + 0.25 * b[c];
                // ±1: the accumulation buffer's 16-bit steps.
                assert!((p[c] as f32 - want).abs() <= 1.0, "({x}, {y}) channel {c}: {} vs {want}", p[c]);
            }
        }
    }
}

#[test]
fn the_gl_crate_and_the_compatibility_bindings_share_the_context() {
    let px = gl_crate::render(64).unwrap();
    let at = |x: usize, y: usize| <[u8; 4]>::try_from(&px[(y * 64 + x) * 4..][..4]).unwrap();
    assert_eq!(at(2, 2), [0, 255, 0, 255], "the scissored clear");
    assert_eq!(at(2, 61), [0, 0, 255, 255], "the full clear");
    assert_eq!(at(61, 61), [255, 0, 0, 255], "the triangle");
    // The triangle is (48, 48), (64, 48), (64, 64) in window coordinates: below the
    // diagonal x = y inside it, above outside.
    assert_eq!(at(58, 55), [255, 0, 0, 255], "below the diagonal");
    assert_eq!(at(55, 58), [0, 0, 255, 255], "above the diagonal");
}

#[path = "../../examples/lit_scene.rs"]
#[allow(dead_code)]
mod lit_scene;

#[test]
fn the_lit_scene_example_draws_both_shadings_over_the_same_pixels() {
    let (w, h) = (96, 96);
    let flat = lit_scene::render(w, h, "lit_flat");
    let smooth = lit_scene::render(w, h, "lit_smooth");
    // The scene clears to (0, 0, 0, 0); the shade model changes colours, never which
    // pixels are covered (§2.14.7 is about colours only), so the two cover the same set.
    let covered = |v: &[u8]| v.chunks(4).map(|p| p != [0, 0, 0, 0]).collect::<Vec<_>>();
    let (cf, cs) = (covered(&flat), covered(&smooth));
    let n = cf.iter().filter(|&&c| c).count();
    assert!(n > (w * h) as usize / 10, "the objects cover {n} pixels");
    assert!(cf == cs, "flat and smooth cover different pixels");
    // Flat shading gives one colour per face; smooth shading interpolates.
    let distinct = |v: &[u8]| v.chunks(4).collect::<std::collections::BTreeSet<_>>().len();
    assert!(distinct(&flat) * 2 < distinct(&smooth), "{} flat colours, {} smooth", distinct(&flat), distinct(&smooth));
}
