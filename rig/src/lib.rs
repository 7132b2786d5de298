//! glemu-rig: conformance and speed rig.
//!
//! One render program (`glemu-render`) drives any OSMesa implementation through the C ABI, so the
//! same scene code runs on glemu and on Mesa; implementations differ only by which libOSMesa the
//! child process loads (see `impls`). `compare` measures how far two pictures are apart.
//!
//! Running it:
//! - `cargo test -p glemu-rig` — conformance of every scene (builds glemu-osmesa too);
//!   `-- --nocapture` prints the figure tables; pictures land in target/conformance/.
//! - `target/debug/glemu-render --lib /usr/lib/x86_64-linux-gnu/libOSMesa.so.8 --scene lit_smooth
//!   --size 256 256 --out x.png` (run with `env -u LD_LIBRARY_PATH GALLIUM_DRIVER=softpipe` for
//!   Mesa); `--list` names the scenes.
//! - `cargo build --release -p glemu-osmesa -p glemu-rig && target/release/glemu-bench` — speed
//!   table of glemu vs llvmpipe (LP_NUM_THREADS=2 and 0) and softpipe; Markdown and JSON in
//!   target/bench/; `glemu-startup` — whole-process time of a one-frame program.
//! - `target/release/glemu-chart [--quick]` — the speed-against-accuracy chart (`chart`):
//!   target/chart/chart.{png,svg,json,md}.
//! - `glemu-diff A.png B.png [OUT.png]` — the comparison figures for any two pictures.
//! - `target/release/glemu-report --out DIR [--quick]` — static HTML conformance report (pictures,
//!   heat maps, figures, benchmark table, stability matrix) in DIR/index.html.

#[allow(clippy::all, non_upper_case_globals, non_snake_case, unused)]
pub mod gl {
    include!(concat!(env!("OUT_DIR"), "/gl_bindings.rs"));
}

pub mod chart;
pub mod compare;
pub mod impls;
pub mod json;
pub mod picture;
pub mod report;
pub mod scenes;
pub mod shapes;
