//! The speed-against-accuracy chart (`glemu-chart --quick`, 64² frames) is generated and its
//! points mean what they say:
//! - chart.png decodes at the chart's size; chart.svg is an SVG naming the four families;
//!   chart.md has each family's Pareto front; chart.json has every point;
//! - every GL setting has a point for glemu, llvmpipe and softpipe, and the GL_RENDERER of
//!   each was checked by glemu-chart (a Mesa render naming glemu fails the run);
//! - accumulation antialiasing converges on the 1024-sample truth for every implementation
//!   (RMSE strictly falls from 1 to 4 to 16 passes), and irradiance from a larger source is
//!   closer to the brute-force truth;
//! - glemu's error against the truth is within 2/255 RMSE of llvmpipe's for the same setting
//!   (both render the same GL; the conformance goal allows ±2 LSB per pixel, which bounds the
//!   RMSE difference by 2/255 through the triangle inequality);
//! - the figures written are `metrics::errors` of the saved frame against a truth recomputed
//!   here.
//!
//! Needs glemu's libOSMesa.so of the same profile (glemu-osmesa is a dev-dependency of the rig).

use glemu_rig::chart::{aa, env, metrics};
use glemu_rig::impls;
use glemu_rig::picture::Picture;
use std::collections::HashMap;
use std::path::PathBuf;
use std::process::Command;
use std::time::Duration;

const BIN: &str = env!("CARGO_BIN_EXE_glemu-chart");

/// The value of `"key":` in one JSON object line written by `chart::to_json`.
fn field<'a>(line: &'a str, key: &str) -> &'a str {
    let pat = format!("\"{key}\":");
    let rest = &line[line.find(&pat).unwrap_or_else(|| panic!("{key} in {line}")) + pat.len()..];
    let end = if rest.starts_with('"') { rest[1..].find('"').unwrap() + 2 } else { rest.find([',', '}']).unwrap() };
    rest[..end].trim_matches('"')
}

#[test]
fn quick_chart_is_complete_and_consistent() {
    let dir: PathBuf = std::env::temp_dir().join(format!("glemu-chart-test-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let mut cmd = Command::new(BIN);
    cmd.arg("--quick").arg("--out").arg(&dir);
    let out = impls::run_with_timeout(cmd, Duration::from_secs(300)).expect("run glemu-chart");
    let stderr = String::from_utf8_lossy(&out.stderr);
    eprintln!("{stderr}");
    assert!(out.status.success(), "glemu-chart failed ({}):\n{stderr}", out.status);

    let png = image::open(dir.join("chart.png")).expect("chart.png");
    assert_eq!((png.width(), png.height()), glemu_rig::chart::plot::SIZE);
    let svg = std::fs::read_to_string(dir.join("chart.svg")).expect("chart.svg");
    assert!(svg.contains("<svg"));
    let md = std::fs::read_to_string(dir.join("chart.md")).expect("chart.md");
    for fam in glemu_rig::chart::Family::ALL {
        assert!(svg.contains(&fam.title().replace('&', "&amp;")), "svg lacks {}", fam.title());
        assert!(md.contains(&format!("### {}", fam.title())), "chart.md lacks {}", fam.title());
    }
    assert_eq!(md.matches("Pareto front").count(), 4);
    // The antialiasing truth's estimated error is far below the errors it judges: a tenth of
    // the smallest AA RMSE charted (16 passes), so the ordering of settings is not noise.
    let truth_rmse: f64 = md.split("AA_TRUTH_RMSE ").nth(1).and_then(|r| r.split_whitespace().next()).and_then(|v| v.parse().ok()).expect("AA_TRUTH_RMSE in chart.md");

    // Points: (setting, impl) → (rmse, series, param).
    let json = std::fs::read_to_string(dir.join("chart.json")).expect("chart.json");
    let mut pts: HashMap<(String, String), f64> = HashMap::new();
    let mut irr: Vec<(String, u32, f64)> = Vec::new();
    for line in json.lines().filter(|l| l.starts_with('{')) {
        let rmse: f64 = field(line, "rmse").parse().unwrap();
        let ms: f64 = field(line, "ms").parse().unwrap();
        assert!(ms > 0.0 && rmse.is_finite(), "{line}");
        if field(line, "family") == "irradiance" {
            assert_eq!(field(line, "impl"), "glemu");
            irr.push((field(line, "series").into(), field(line, "param").parse().unwrap(), rmse));
        } else {
            pts.insert((field(line, "setting").into(), field(line, "impl").into()), rmse);
        }
    }
    let settings: Vec<String> = {
        let mut s: Vec<String> = pts.keys().map(|k| k.0.clone()).collect();
        s.sort();
        s.dedup();
        s
    };
    assert!(settings.len() >= 10, "{settings:?}");
    for s in &settings {
        for imp in ["glemu", "llvmpipe", "softpipe"] {
            assert!(pts.contains_key(&(s.clone(), imp.into())), "{s}: no {imp} point");
        }
        let (g, l) = (pts[&(s.clone(), "glemu".into())], pts[&(s.clone(), "llvmpipe".into())]);
        assert!((g - l).abs() <= 2.0 / 255.0, "{s}: glemu RMSE {g} vs llvmpipe {l}");
    }
    for pattern in ["grid", "r2"] {
        for imp in ["glemu", "llvmpipe", "softpipe"] {
            let e = |n: u32| pts[&(format!("chart_aa:{pattern}:{n}"), imp.to_string())];
            assert!(e(1) > e(4) && e(4) > e(16), "{pattern} {imp}: {} {} {}", e(1), e(4), e(16));
            assert!(truth_rmse < e(16) / 10.0, "truth error {truth_rmse} vs {pattern} {imp} 16 passes {}", e(16));
        }
    }
    for method in ["brute force", "SH9"] {
        let e = |src: u32| irr.iter().find(|p| p.0 == method && p.1 == src).unwrap_or_else(|| panic!("{method} {src}")).2;
        assert!(e(8) < e(4), "{method}: {} from 8² vs {} from 4²", e(8), e(4));
    }

    // The written figures are the metric of the saved frames against an independent truth.
    let aa_truth = metrics::Truth::from_bottom_up(64, 64, aa::truth(64, 64, aa::TRUTH_SIDE), None);
    let (rgb, mask) = env::truth(64, 64);
    let env_truth = metrics::Truth::from_bottom_up(64, 64, rgb, Some(mask));
    for (setting, truth) in [("chart_aa:r2:4", &aa_truth), ("chart_env:sphere:64:linear:64", &env_truth)] {
        for imp in ["glemu", "softpipe"] {
            let frame = dir.join("frames").join(format!("{}-{imp}.png", setting.replace(':', "_")));
            let pic = Picture::load_png(&frame).unwrap_or_else(|e| panic!("{e}"));
            let e = metrics::errors(&pic, truth).unwrap();
            let written = pts[&(setting.to_string(), imp.to_string())];
            assert!((e.rmse - written).abs() < 1e-6, "{setting} {imp}: {} vs written {written}", e.rmse);
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
}
