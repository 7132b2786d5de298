//! The colour-index commands in an RGBA context against Mesa: `rig/tests/c/osm_index.c`
//! prints CURRENT_INDEX after every glIndex form, INDEX_CLEAR_VALUE, INDEX_WRITEMASK, the
//! index limits of an RGBA context, the commands inside glBegin/glEnd, the attribute stacks,
//! display lists, glIndexPointer's errors and state, and what drawing with an index array and
//! clearing with an index mask of 0 leave in the RGBA buffer. Run on Mesa (llvmpipe and
//! softpipe) and on glemu, the lines must be equal but for the three recorded in
//! tests/README.md, each checked for what it is:
//! - glGetIntegerv of a current index beyond the GLint range (§6.1.2 says rounded to the
//!   nearest integer, and no more): Mesa's conversion wraps (1e10 → 1410065408), glemu
//!   saturates (2147483647);
//! - a negative INDEX_CLEAR_VALUE through glPushAttrib / glPopAttrib (§6.1.14: restored):
//!   Mesa's unsigned storage makes it 0, glemu restores it;
//! - glClearIndex replayed from a display list (§5.4: as if called): Mesa stores the float's
//!   bits (22 → 1102053376), glemu 22.

use glemu_rig::probe;

fn run(bin: &std::path::Path, driver: Option<&str>) -> Vec<String> {
    probe::run(bin, driver).unwrap_or_else(|e| panic!("{e}"))
}

#[test]
fn colour_index_state_as_mesa_but_for_the_recorded_divergences() {
    let bin = probe::build("osm_index").unwrap_or_else(|e| panic!("{e}"));
    let ours = run(&bin, None);
    for driver in ["llvmpipe", "softpipe"] {
        let mesa = run(&bin, Some(driver));
        assert_eq!(mesa.len(), ours.len(), "{driver}: {mesa:#?}\nglemu: {ours:#?}");
        for (m, g) in mesa.iter().zip(&ours) {
            let key = m.split(':').next().unwrap();
            let want = match key {
                "glIndexd(1e10)" => m.replace("int 1410065408", "int 2147483647"),
                "negative INDEX_CLEAR_VALUE after glPopAttrib" => m.replace("int 0 float 0 ", "int -3 float -3 "),
                "INDEX_CLEAR_VALUE from a list" => m.replace("int 1102053376 float 1.10205338e+09", "int 22 float 22"),
                _ => m.clone(),
            };
            if ["glIndexd(1e10)", "negative INDEX_CLEAR_VALUE after glPopAttrib", "INDEX_CLEAR_VALUE from a list"].contains(&key) {
                assert_ne!(&want, m, "{driver}, {key}: the recorded divergence is still there");
            }
            assert_eq!(g, &want, "{driver}, {key}");
        }
    }
}
