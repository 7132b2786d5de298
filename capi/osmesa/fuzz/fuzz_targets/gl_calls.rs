//! Fuzz target: the input bytes are a sequence of GL calls (opcode byte, then the call's
//! argument bytes — the table and harness of ../tests/calls, shared with the property test),
//! run through the C functions on a fresh 16×16 OSMesa context.
//!
//! A failure is: any panic inside glemu (the C boundary would swallow it, so a panic hook
//! aborts first), a crash or out-of-bounds access (libFuzzer + AddressSanitizer), a
//! glGetError value that is not a GL error code, glGetError not NO_ERROR right after being
//! read, or two runs of the same input giving different pixels, reads or errors.
//!
//! Inputs hitting the known bugs listed in `calls::known_bug` are skipped (set
//! GLEMU_FUZZ_KNOWN_BUGS=1 to include them).
//!
//! Built by `cargo fuzz` (cfg `fuzzing`) it is a libFuzzer target; built plainly it is a
//! replay binary: every file named on the command line (or stdin without arguments) is run
//! once, and it prints how many inputs passed.
#![cfg_attr(fuzzing, no_main)]

#[path = "../../tests/calls/mod.rs"]
mod calls;

fn setup() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        let default = std::panic::take_hook();
        std::panic::set_hook(Box::new(move |info| {
            default(info);
            std::process::abort();
        }));
    });
}

fn one(data: &[u8]) {
    setup();
    let avoid = std::env::var_os("GLEMU_FUZZ_KNOWN_BUGS").is_none();
    let seq = calls::decode_all(data, 400);
    let a = calls::run_with(&seq, avoid);
    assert_eq!(a.bad_error, None, "not a GL error code: {seq:?}");
    assert_eq!(a.after, 0, "glGetError after glGetError: {seq:?}");
    let b = calls::run_with(&seq, avoid);
    assert!(a == b, "two runs differ: {seq:?}");
}

#[cfg(fuzzing)]
libfuzzer_sys::fuzz_target!(|data: &[u8]| one(data));

#[cfg(not(fuzzing))]
fn main() {
    use std::io::Read;
    let files: Vec<String> = std::env::args().skip(1).collect();
    let mut n = 0usize;
    if files.is_empty() {
        let mut data = Vec::new();
        std::io::stdin().read_to_end(&mut data).expect("stdin");
        one(&data);
        n += 1;
    }
    for f in &files {
        let p = std::path::Path::new(f);
        let paths: Vec<std::path::PathBuf> = if p.is_dir() {
            std::fs::read_dir(p).expect("dir").map(|e| e.expect("entry").path()).collect()
        } else {
            vec![p.to_path_buf()]
        };
        for p in paths {
            // A running fuzzer may delete corpus files meanwhile: skip those.
            match std::fs::read(&p) {
                Ok(data) => {
                    one(&data);
                    n += 1;
                }
                Err(e) => eprintln!("skipped {}: {e}", p.display()),
            }
        }
    }
    println!("{n} inputs passed");
}
