//! (b) The committed headers compile as strict C89 and C++98 (tools/check_headers.sh).

use std::path::PathBuf;
use std::process::Command;

#[test]
fn headers_compile_as_c89_and_cxx98() {
    let script = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../tools/check_headers.sh");
    let out = Command::new("sh").arg(&script).output().expect("sh runs");
    let log = format!("{}{}", String::from_utf8_lossy(&out.stdout), String::from_utf8_lossy(&out.stderr));
    assert!(out.status.success(), "check_headers.sh failed:\n{log}");
    assert!(log.contains("ok:   gcc -std=c89") && log.contains("ok:   g++ -std=c++98"), "{log}");
}
