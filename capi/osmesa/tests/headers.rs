//! (b) The committed headers compile as strict C89 and C++98 (tools/check_headers.sh for
//! gl.h and osmesa.h; glemu_envmap.h here, with a program that calls every function of it
//! through the built library).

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

/// glemu_envmap.h compiles alone as C89 and C++98 with warnings as errors, and a C89 program
/// linked to the built library calls its functions: results and error codes as documented.
#[test]
fn envmap_header_compiles_and_its_functions_link() {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..");
    let dir = std::env::temp_dir().join(format!("glemu-envmap-h-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let src = dir.join("t.c");
    std::fs::write(&src, ENVMAP_C).unwrap();
    std::fs::copy(&src, dir.join("t.cpp")).unwrap();
    let flags = ["-pedantic", "-Wall", "-Wextra", "-Werror"];
    for (cc, std_, file) in [("gcc", "-std=c89", "t.c"), ("g++", "-std=c++98", "t.cpp")] {
        let out = Command::new(cc)
            .arg(std_)
            .args(flags)
            .arg("-I")
            .arg(root.join("include"))
            .arg("-c")
            .arg(dir.join(file))
            .arg("-o")
            .arg(dir.join("t.o"))
            .output()
            .expect("compiler runs");
        assert!(out.status.success(), "{cc} {std_}: {}", String::from_utf8_lossy(&out.stderr));
    }
    // Link the C89 object to the library this test run built, and run it.
    let exe = std::env::current_exe().unwrap();
    let deps = exe.parent().unwrap();
    let so = [deps.join("libOSMesa.so"), deps.parent().unwrap().join("libOSMesa.so")]
        .into_iter()
        .find(|p| p.exists())
        .expect("libOSMesa.so built");
    let link = dir.join("libOSMesa.so.8");
    let _ = std::fs::remove_file(&link);
    std::os::unix::fs::symlink(&so, &link).unwrap();
    let bin = dir.join("t");
    let out = Command::new("gcc")
        .arg("-std=c89")
        .args(flags)
        .arg("-I")
        .arg(root.join("include"))
        .arg(&src)
        .arg(&link)
        .arg("-lm")
        .arg("-o")
        .arg(&bin)
        .output()
        .expect("gcc runs");
    assert!(out.status.success(), "link: {}", String::from_utf8_lossy(&out.stderr));
    let run = Command::new(&bin).env("LD_LIBRARY_PATH", &dir).output().expect("runs");
    let text = String::from_utf8_lossy(&run.stdout).to_string();
    let _ = std::fs::remove_dir_all(&dir);
    assert!(run.status.success(), "{text}{}", String::from_utf8_lossy(&run.stderr));
    assert_eq!(
        text.lines().collect::<Vec<_>>(),
        [
            // Conversions of a cube map whose +X face is red and the rest blue: the sphere
            // map's texel towards +x (s = ½ + 1/(2√2) = 0.854 → 13 of 16, t = ½ → row 8) is
            // red, its centre (+z) blue; every call returns 0.
            "sphere=0 red=1.00 centre_blue=1.00",
            "latlong=0 plus_x_red=1.00",
            "paraboloid=0 rim_red=1.00",
            "back=0 0 0",
            // Irradiance of a constant 0.5 is 0.5 (SH9 exactly, brute force within 1e-3,
            // glossy exactly); L00 = 0.5·4π·Y00 = 0.5·4π·0.282095 = 1.772.
            "brute=0 0.500 sh9=0 0.500 glossy=0 0.500 c00=1.772",
            // Bad arguments: NULL, size 0, too large, bad supersample, NaN exponent, work limit.
            "errors=-1 -1 -2 -3 -4 -4 -3",
        ],
        "{text}"
    );
}

const ENVMAP_C: &str = r#"
#include <GL/glemu_envmap.h>
#include <GL/glemu_envmap.h> /* the include guard makes a second inclusion harmless */
#include <stdio.h>
#include <stdlib.h>

#define N 8
static float faces_mem[6][N * N * 4];
static float out_mem[6][4 * 4 * 4];
static float img[64 * 32 * 4];
static float img2[16 * 16 * 4];

int main(void)
{
    const float *faces[6];
    float *outs[6];
    float coeffs[36];
    volatile float zero = 0.0f;
    int f, i, r, r2, r3;
    for (f = 0; f < 6; f++) {
        for (i = 0; i < N * N; i++) {
            faces_mem[f][4 * i + 0] = f == 0 ? 1.0f : 0.0f;
            faces_mem[f][4 * i + 1] = 0.0f;
            faces_mem[f][4 * i + 2] = f == 0 ? 0.0f : 1.0f;
            faces_mem[f][4 * i + 3] = 1.0f;
        }
        faces[f] = faces_mem[f];
        outs[f] = out_mem[f];
    }
    r = glemuCubeToSphere(N, faces, 16, 2, img2);
    printf("sphere=%d red=%.2f centre_blue=%.2f\n", r, img2[(8 * 16 + 13) * 4], img2[(8 * 16 + 8) * 4 + 2]);
    r = glemuCubeToLatLong(N, faces, 64, 32, 1, img);
    /* +x: s = 3/4 -> column 48, t = 1/2 -> row 16. */
    printf("latlong=%d plus_x_red=%.2f\n", r, img[(16 * 64 + 48) * 4]);
    r = glemuCubeToParaboloid(N, faces, 16, 1, img2, img);
    /* front image near +x: s ~ 1 -> column 15, row 8. */
    printf("paraboloid=%d rim_red=%.2f\n", r, img2[(8 * 16 + 15) * 4]);
    r = glemuParaboloidToCube(16, img2, img, 4, 1, outs);
    r2 = glemuSphereToCube(16, img2, 4, 1, outs);
    r3 = glemuLatLongToCube(64, 32, img, 4, 1, outs);
    printf("back=%d %d %d\n", r, r2, r3);
    for (f = 0; f < 6; f++)
        for (i = 0; i < N * N * 4; i++)
            faces_mem[f][i] = 0.5f;
    r = glemuIrradianceBruteForce(N, faces, 4, outs);
    printf("brute=%d %.3f ", r, out_mem[0][0]);
    r = glemuIrradianceSH9(N, faces, 4, outs, coeffs);
    printf("sh9=%d %.3f ", r, out_mem[3][21]);
    r = glemuGlossy(N, faces, 4, 10.0f, outs);
    printf("glossy=%d %.3f c00=%.3f\n", r, out_mem[5][62], coeffs[0]);
    outs[2] = NULL;
    printf("errors=%d %d %d %d %d %d %d\n",
           glemuCubeToSphere(N, NULL, 16, 1, img2),
           glemuIrradianceSH9(N, faces, 4, outs, NULL),
           glemuCubeToSphere(0, faces, 16, 1, img2),
           glemuCubeToLatLong(N, faces, 1 << 20, 2, 1, img),
           glemuCubeToSphere(N, faces, 16, 17, img2),
           glemuGlossy(N, faces, 4, zero / zero, outs),
           glemuIrradianceBruteForce(1024, faces, 1024, outs));
    return 0;
}
"#;
