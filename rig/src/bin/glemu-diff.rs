//! glemu-diff: compares two PNG pictures the way the conformance test does.
//! usage: glemu-diff OURS.png REFERENCE.png [SIDE_BY_SIDE.png]
//! Prints the figures as a Markdown row; writes "ours | reference | difference ×16" if asked.

use glemu_rig::compare::{compare, write_side_by_side, TABLE_HEADER};
use glemu_rig::picture::Picture;
use std::path::Path;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if args.len() < 2 || args.len() > 3 {
        eprintln!("usage: glemu-diff OURS.png REFERENCE.png [SIDE_BY_SIDE.png]");
        std::process::exit(2);
    }
    let run = || -> Result<(), String> {
        let a = Picture::load_png(Path::new(&args[0]))?;
        let b = Picture::load_png(Path::new(&args[1]))?;
        let d = compare(&a, &b)?;
        println!("{TABLE_HEADER}\n| {} vs {} | {d} |", args[0], args[1]);
        if let Some(out) = args.get(2) {
            write_side_by_side(&a, &b, Path::new(out))?;
        }
        Ok(())
    };
    if let Err(e) = run() {
        eprintln!("glemu-diff: {e}");
        std::process::exit(1);
    }
}
