//! (a) Every function gl.h, osmesa.h, glemu_glx.h and glemu_envmap.h declare is exported by the built
//! libOSMesa.so, nothing else is, the soname is libOSMesa.so.8, and OSMesaGetProcAddress knows every
//! function (at the address of the export itself).

use std::collections::BTreeSet;
use std::ffi::CString;
use std::path::PathBuf;
use std::process::Command;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// Names of the functions a header declares (`GLAPI ret GLAPIENTRY name(`; the OSMesa
/// prototypes put the name on the line after GLAPIENTRY).
fn declared(header: &str) -> BTreeSet<String> {
    let text = std::fs::read_to_string(root().join(header)).unwrap();
    let mut names = BTreeSet::new();
    let mut rest = text.as_str();
    while let Some(i) = rest.find("GLAPIENTRY") {
        rest = &rest[i + "GLAPIENTRY".len()..];
        let t = rest.trim_start();
        let name: String = t.chars().take_while(|c| c.is_ascii_alphanumeric() || *c == '_').collect();
        if (name.starts_with("gl") || name.starts_with("OSMesa")) && t[name.len()..].trim_start().starts_with('(') {
            names.insert(name);
        }
    }
    names
}

/// Names of the functions glemu_envmap.h declares (`GLEMU_ENVMAP_API int name(`).
fn declared_envmap() -> BTreeSet<String> {
    let text = std::fs::read_to_string(root().join("include/GL/glemu_envmap.h")).unwrap();
    let mut names = BTreeSet::new();
    for decl in text.split("GLEMU_ENVMAP_API").skip(1) {
        let mut words = decl.split(|c: char| !(c.is_ascii_alphanumeric() || c == '_')).filter(|w| !w.is_empty());
        if words.next() == Some("int") {
            if let Some(name) = words.next() {
                names.insert(name.to_string());
            }
        }
    }
    names
}

/// The cdylib this test run built: target/<profile>/deps/libOSMesa.so, next to this test
/// (`cargo build` also copies it to target/<profile>/).
fn shared_library() -> PathBuf {
    let exe = std::env::current_exe().unwrap();
    let deps = exe.parent().unwrap();
    let so = [deps.join("libOSMesa.so"), deps.parent().unwrap().join("libOSMesa.so")]
        .into_iter()
        .find(|p| p.exists())
        .unwrap_or_else(|| deps.join("libOSMesa.so"));
    assert!(so.exists(), "{} not built", so.display());
    so
}

fn exported() -> BTreeSet<String> {
    let out = Command::new("nm").args(["-D", "--defined-only"]).arg(shared_library()).output().expect("nm runs");
    assert!(out.status.success());
    String::from_utf8(out.stdout)
        .unwrap()
        .lines()
        .filter_map(|l| l.split_whitespace().nth(2))
        .map(|s| s.split('@').next().unwrap().to_string())
        .collect()
}

#[test]
fn headers_declare_what_the_function_list_says() {
    let gl = declared("include/GL/gl.h");
    let listed: BTreeSet<String> = std::fs::read_to_string(root().join("tools/gl_functions.txt"))
        .unwrap()
        .lines()
        .map(str::to_string)
        .collect();
    assert_eq!(gl.len(), 737);
    assert_eq!(gl, listed);
    assert_eq!(declared("include/GL/osmesa.h").len(), 13);
    assert_eq!(declared("include/GL/glemu_glx.h").into_iter().collect::<Vec<_>>(), ["glXGetProcAddress", "glXGetProcAddressARB"]);
    let envmap: Vec<String> = declared_envmap().into_iter().collect();
    assert_eq!(
        envmap,
        [
            "glemuCaptureCube",
            "glemuCubeToLatLong",
            "glemuCubeToParaboloid",
            "glemuCubeToSphere",
            "glemuGlossy",
            "glemuIrradianceBruteForce",
            "glemuIrradianceSH9",
            "glemuLatLongToCube",
            "glemuParaboloidToCube",
            "glemuSphereToCube",
        ]
    );
    assert!(declared("include/GL/glemu_envmap.h").is_empty(), "no GLAPIENTRY in glemu_envmap.h");
}

#[test]
fn shared_library_exports_every_declared_function_and_nothing_else() {
    let mut want = declared("include/GL/gl.h");
    want.extend(declared("include/GL/osmesa.h"));
    want.extend(declared("include/GL/glemu_glx.h"));
    want.extend(declared_envmap());
    let have = exported();
    let missing: Vec<_> = want.difference(&have).collect();
    let extra: Vec<_> = have.difference(&want).collect();
    assert!(missing.is_empty(), "not exported: {missing:?}");
    assert!(extra.is_empty(), "exported but not in the headers: {extra:?}");
}

#[test]
fn soname_is_libosmesa_so_8() {
    let out = Command::new("readelf").arg("-d").arg(shared_library()).output().expect("readelf runs");
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.contains("Library soname: [libOSMesa.so.8]"), "{text}");
}

#[test]
fn get_proc_address_knows_every_function() {
    let mut want = declared("include/GL/gl.h");
    want.extend(declared("include/GL/osmesa.h"));
    assert_eq!(want.iter().cloned().collect::<Vec<_>>(), OSMesa::procs::NAMES.iter().map(|s| s.to_string()).collect::<Vec<_>>());
    for name in &want {
        let c = CString::new(name.as_str()).unwrap();
        // SAFETY: a NUL-terminated name.
        let p = unsafe { OSMesa::OSMesaGetProcAddress(c.as_ptr()) };
        assert!(p.is_some(), "OSMesaGetProcAddress({name}) is NULL");
    }
    let addr = |n: &str| {
        let c = CString::new(n).unwrap();
        // SAFETY: as above.
        unsafe { OSMesa::OSMesaGetProcAddress(c.as_ptr()) }.map(|f| f as *const ())
    };
    assert_eq!(addr("glClear"), Some(OSMesa::glClear as *const ()));
    assert_eq!(addr("OSMesaMakeCurrent"), Some(OSMesa::OSMesaMakeCurrent as *const ()));
    assert_eq!(addr("glMultiTexCoord2fARB"), Some(OSMesa::glMultiTexCoord2fARB as *const ()));
    assert_eq!(addr("glBindBufferARB"), Some(OSMesa::glBindBufferARB as *const ()));
    assert_eq!(addr("glMapBuffer"), Some(OSMesa::glMapBuffer as *const ()));
    assert_eq!(addr("glNotAFunction"), None);
    assert_eq!(addr("glclear"), None, "names are case-sensitive");
    assert_eq!(addr(""), None);
    // SAFETY: NULL is allowed.
    assert!(unsafe { OSMesa::OSMesaGetProcAddress(std::ptr::null()) }.is_none());
}
