//! The HTML conformance report (`glemu-report --quick`, 64² frames) is generated and complete:
//! index.html exists; every src/href in it is a relative file that exists and decodes as a 64×64
//! PNG; every scene has its row with its four pictures; each heat map is glemu's largest channel
//! difference against the scene's reference on the documented ramp (recomputed here from the
//! PNGs); the figures printed match `compare` of the PNGs; the renderer strings name llvmpipe,
//! softpipe and glemu; the benchmark tables (one per target/bench/*.json, frames or whole-process,
//! their .md/.json copied in) or the instruction to run glemu-bench is there; the chart of
//! glemu-chart (PNG, SVG link, Pareto table) or the instruction to run it; the stability matrix
//! has every row of tests/README.md's table, and every stability scene has its row with its
//! three pictures and heat map (each a valid PNG of the frame size). Where Debian's chromium is on PATH
//! the page is also loaded headless and its DOM checked; otherwise the test says it skipped that.
//!
//! Needs glemu's libOSMesa.so of the same profile (glemu-osmesa is a dev-dependency of the rig).

use glemu_rig::compare::compare;
use glemu_rig::impls::{self, Impl};
use glemu_rig::picture::Picture;
use glemu_rig::report;
use glemu_rig::scenes::stability::CASES;
use glemu_rig::scenes::{ACCUM_SCENES, SCENES};
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Duration;

const BIN: &str = env!("CARGO_BIN_EXE_glemu-report");
const SIZE: u32 = 64;
const README: &str = include_str!("../../tests/README.md");

/// The values of every `attr="…"` in `html`.
fn attr_values<'a>(html: &'a str, attr: &str) -> Vec<&'a str> {
    let pat = format!("{attr}=\"");
    html.match_indices(&pat)
        .map(|(i, _)| {
            let rest = &html[i + pat.len()..];
            &rest[..rest.find('"').expect("closing quote")]
        })
        .collect()
}

/// The ramp as the brief states it, written out independently of `report::heat_colour`.
fn expected_colour(d: u8) -> [u8; 4] {
    match d {
        0 => [0, 0, 0, 255],
        1 => [0, 0, 128, 255],
        2 => [0, 0, 255, 255],
        3..=8 => [255, 255, 0, 255],
        _ => [255, 0, 0, 255],
    }
}

fn load(dir: &Path, file: &str) -> Picture {
    Picture::load_png(&dir.join("img").join(file)).unwrap_or_else(|e| panic!("{e}"))
}

/// The row of `scene` of class `class` ("scene" or "stab"): from its `<tr class=…` to the next
/// one (or the end of the table).
fn row_of<'a>(html: &'a str, class: &str, scene: &str) -> &'a str {
    let start = html
        .find(&format!("id=\"{class}-{scene}\""))
        .unwrap_or_else(|| panic!("no {class} row for {scene}"));
    let rest = &html[start..];
    let end = rest[1..]
        .find(&format!("<tr class=\"{class}\""))
        .map(|e| e + 1)
        .or_else(|| rest.find("</tbody>"))
        .expect("row end");
    &rest[..end]
}

fn scene_row<'a>(html: &'a str, scene: &str) -> &'a str {
    row_of(html, "scene", scene)
}

fn chromium() -> Option<&'static str> {
    ["chromium", "chromium-browser"].into_iter().find(|b| {
        Command::new("which")
            .arg(b)
            .output()
            .is_ok_and(|o| o.status.success())
    })
}

#[test]
fn quick_report_is_complete() {
    let dir: PathBuf =
        std::env::temp_dir().join(format!("glemu-report-test-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let mut cmd = Command::new(BIN);
    cmd.arg("--quick").arg("--out").arg(&dir);
    let out = impls::run_with_timeout(cmd, Duration::from_secs(300)).expect("run glemu-report");
    let stderr = String::from_utf8_lossy(&out.stderr);
    eprintln!("{stderr}");
    assert!(
        out.status.success(),
        "glemu-report failed ({}):\n{stderr}",
        out.status
    );
    let scenes: Vec<&str> = SCENES.iter().chain(ACCUM_SCENES).map(|s| s.name).collect();
    for s in scenes.iter().chain(CASES.iter().map(|c| &c.scene)) {
        assert!(
            stderr.contains(&format!("] {s} ")),
            "no progress line for {s}"
        );
    }
    let html = std::fs::read_to_string(dir.join("index.html")).expect("index.html written");

    // Every reference is a relative file that exists; the pictures of img/ are valid PNGs of
    // the frame size, the chart's PNG decodes.
    let refs: Vec<&str> = attr_values(&html, "src")
        .into_iter()
        .chain(attr_values(&html, "href"))
        .collect();
    assert!(!refs.is_empty(), "no pictures referenced");
    for r in &refs {
        assert!(
            !r.contains(':') && !r.starts_with('/') && !r.contains(".."),
            "{r}: not a relative path inside the report"
        );
        assert!(dir.join(r).is_file(), "{r}: referenced but missing");
        if r.starts_with("img/") {
            let img = image::open(dir.join(r)).unwrap_or_else(|e| panic!("{r}: {e}"));
            assert_eq!((img.width(), img.height()), (SIZE, SIZE), "{r}");
        } else if r.ends_with(".png") {
            image::open(dir.join(r)).unwrap_or_else(|e| panic!("{r}: {e}"));
        } else {
            assert!(
                r.starts_with("bench/") || r.starts_with("chart/"),
                "{r}: unexpected link"
            );
        }
    }

    // Every scene: a row, its four pictures, the heat map and figures of its reference.
    assert_eq!(html.matches("<tr class=\"scene\"").count(), scenes.len());
    for s in &scenes {
        let row = scene_row(&html, s);
        for tag in ["glemu", "llvmpipe", "softpipe", "diff"] {
            let file = format!("img/{s}-{tag}.png");
            assert!(
                attr_values(row, "src").contains(&file.as_str()),
                "{s}: row lacks {file}"
            );
        }
        let (reference, _) = report::reference(s);
        let (g, r) = (
            load(&dir, &format!("{s}-glemu.png")),
            load(&dir, &format!("{s}-{}.png", reference.name())),
        );
        let heat = load(&dir, &format!("{s}-diff.png"));
        for y in 0..SIZE {
            for x in 0..SIZE {
                let (p, q) = (g.pixel(x, y), r.pixel(x, y));
                let d = (0..4).map(|k| p[k].abs_diff(q[k])).max().unwrap();
                assert_eq!(
                    heat.pixel(x, y),
                    expected_colour(d),
                    "{s}: heat map at ({x}, {y}), difference {d}"
                );
            }
        }
        let d = compare(&g, &r).unwrap();
        let fig = format!("<td>glemu vs {}</td><td>{:.3}%</td><td>{:.3}%</td><td>{}</td><td>{:.4}</td><td>{}</td>",
            reference.name(), d.within1_pct, d.within2_pct, d.over8, d.mean_abs, d.max);
        assert!(
            row.contains(&fig),
            "{s}: figures {fig} not in its row:\n{row}"
        );
        let m = compare(
            &load(&dir, &format!("{s}-softpipe.png")),
            &load(&dir, &format!("{s}-llvmpipe.png")),
        )
        .unwrap();
        assert!(
            row.contains(&format!(
                "<td>softpipe vs llvmpipe</td><td>{:.3}%</td>",
                m.within1_pct
            )),
            "{s}: Mesa figures"
        );
    }

    // The renderer strings seen, one line per implementation.
    for imp in Impl::ALL {
        let key = format!("<li class=\"renderer\" data-impl=\"{}\">", imp.name());
        let line = &html[html
            .find(&key)
            .unwrap_or_else(|| panic!("no renderer line for {}", imp.name()))..];
        let line = &line[key.len()..line.find("</li>").unwrap()];
        let renderer = line.split(" — ").next().unwrap();
        assert!(
            renderer.contains(imp.renderer_tag()),
            "{}: {line}",
            imp.name()
        );
        if imp != Impl::Glemu {
            assert!(
                line.contains("Mesa") && !renderer.contains("glemu"),
                "{}: {line}",
                imp.name()
            );
        }
    }

    // The benchmark tables when glemu-bench / glemu-startup have written them, else the
    // instruction: one table per JSON, of its kind, its files copied in and linked.
    let target = impls::target_dir(Path::new(BIN));
    let bench = target.join("bench");
    let jsons: Vec<PathBuf> = std::fs::read_dir(&bench)
        .map(|d| {
            d.flatten()
                .map(|e| e.path())
                .filter(|p| p.extension().is_some_and(|x| x == "json"))
                .collect()
        })
        .unwrap_or_default();
    if !jsons.is_empty() {
        let speed = &html[html.find("<h2>Speed").expect("speed section")..];
        let speed = &speed[..speed[1..].find("<h2>").map_or(speed.len(), |e| e + 1)];
        for j in &jsons {
            let parsed = report::parse_json(&std::fs::read_to_string(j).unwrap());
            let Ok(parsed) = parsed else { continue };
            let class = match parsed.get("kind").and_then(report::Json::str) {
                Some("process") => "process",
                _ => "bench",
            };
            let name = j.file_name().unwrap().to_string_lossy().into_owned();
            let at = speed
                .find(&format!("{name}</code></h3>"))
                .unwrap_or_else(|| panic!("no heading for {name}"));
            let part = &speed[at..];
            assert!(
                part.contains(&format!("<table class=\"{class}\">")),
                "{name}: no {class} table"
            );
            let copy = format!("bench/{name}");
            assert!(
                attr_values(part, "href").contains(&copy.as_str()),
                "{name} not linked"
            );
            assert_eq!(
                std::fs::read(dir.join(&copy)).unwrap(),
                std::fs::read(j).unwrap(),
                "{copy}: not a copy"
            );
            let md = j.with_extension("md");
            if md.exists() {
                let copy = format!("bench/{}", md.file_name().unwrap().to_string_lossy());
                assert!(
                    attr_values(part, "href").contains(&copy.as_str()),
                    "{copy} not linked"
                );
            }
        }
        // Every implementation of a frames table that has all four, and the process table's rows.
        for j in &jsons {
            let Ok(p) = report::parse_json(&std::fs::read_to_string(j).unwrap()) else {
                continue;
            };
            for r in p.get("results").map(|r| r.arr()).unwrap_or(&[]) {
                if let Some(label) = r.get("label").and_then(report::Json::str) {
                    assert!(
                        speed.contains(&format!("<td>{}</td>", report::esc(label))),
                        "{label} missing"
                    );
                }
            }
        }
    } else {
        assert!(
            html.contains("run glemu-bench"),
            "no bench JSON and no instruction"
        );
    }

    // The chart when glemu-chart has drawn it, else the instruction.
    let chart = target.join("chart");
    if chart.join("chart.png").exists() {
        assert!(
            attr_values(&html, "src").contains(&"chart/chart.png"),
            "chart not shown"
        );
        if chart.join("chart.svg").exists() {
            assert!(
                attr_values(&html, "href").contains(&"chart/chart.svg"),
                "SVG not linked"
            );
        }
        if let Ok(md) = std::fs::read_to_string(chart.join("chart.md")) {
            // Every row of its pipe tables (header and body; not the separators) is shown.
            let pipe: Vec<&str> = md
                .lines()
                .map(str::trim)
                .filter(|l| l.starts_with('|'))
                .collect();
            let separators = pipe
                .iter()
                .filter(|l| l.chars().all(|c| matches!(c, '|' | '-' | ':' | ' ')))
                .count();
            let cs = &html[html
                .find("<h3>Pareto front (chart.md)</h3>")
                .expect("Pareto table")..];
            let cs = &cs[..cs.find("<h2>").expect("next section")];
            assert_eq!(
                cs.matches("<tr>").count(),
                pipe.len() - separators,
                "Pareto rows"
            );
        }
    } else {
        assert!(
            html.contains("run glemu-chart"),
            "no chart and no instruction"
        );
    }

    // The stability matrix: every body row of the Markdown table, bars inside cells kept.
    let md = report::markdown_section(README, "## Stability matrix")
        .expect("section in tests/README.md");
    let md_rows = md.lines().filter(|l| l.starts_with('|')).count() - 2;
    let st = &html[html.find("<h2>Stability matrix</h2>").unwrap()..];
    let st = &st[st.find("<tbody>").expect("stability table")..];
    let st = &st[..st.find("</tbody>").unwrap()];
    assert_eq!(st.matches("<tr>").count(), md_rows);
    assert!(st.contains("cube ties |x| = |y|"), "escaped bars lost");

    // The stability pictures: after the matrix, a row per case with its three pictures and
    // the heat map against llvmpipe, each a PNG of the frame size (checked above), the
    // figures of glemu against llvmpipe; no stability scene is a conformance scene.
    let sp = &html[html
        .find("id=\"stability-pictures\"")
        .expect("stability pictures")..];
    assert_eq!(sp.matches("<tr class=\"stab\"").count(), CASES.len());
    for c in CASES {
        assert!(
            !scenes.contains(&c.scene),
            "{} is also a conformance scene",
            c.scene
        );
        let row = row_of(sp, "stab", c.scene);
        for tag in ["glemu", "llvmpipe", "softpipe", "diff"] {
            let file = format!("img/{}-{tag}.png", c.scene);
            assert!(
                attr_values(row, "src").contains(&file.as_str()),
                "{}: row lacks {file}",
                c.scene
            );
        }
        assert!(row.contains(&report::esc(c.shows)), "{}: caption", c.scene);
        let d = compare(
            &load(&dir, &format!("{}-glemu.png", c.scene)),
            &load(&dir, &format!("{}-llvmpipe.png", c.scene)),
        )
        .unwrap();
        assert!(
            row.contains(&format!(
                "<td>glemu vs llvmpipe</td><td>{:.3}%</td>",
                d.within1_pct
            )),
            "{}: figures",
            c.scene
        );
        assert!(!row.contains("class=\"err\""), "{}: {row}", c.scene);
    }

    match chromium() {
        Some(b) => {
            let mut c = Command::new(b);
            // Root in a container needs --no-sandbox; the machine's network is closed, so
            // Chromium's background connections are switched off; a fresh profile each run.
            c.args([
                "--headless",
                "--disable-gpu",
                "--no-sandbox",
                "--disable-background-networking",
                "--disable-component-update",
                "--disable-sync",
                "--no-first-run",
                "--dump-dom",
            ])
            .arg(format!("--user-data-dir={}", dir.join("chromium-profile").display()))
            .arg(format!("file://{}", dir.join("index.html").display()));
            let o = impls::run_with_timeout(c, Duration::from_secs(60)).expect("run chromium");
            let dom = String::from_utf8_lossy(&o.stdout);
            assert!(
                o.status.success(),
                "{b} failed: {}",
                String::from_utf8_lossy(&o.stderr)
            );
            assert_eq!(
                dom.matches("class=\"scene\"").count(),
                scenes.len(),
                "rows in {b}'s DOM"
            );
            assert!(
                dom.contains("class=\"md\""),
                "stability table missing from the DOM"
            );
            assert_eq!(
                dom.matches("class=\"stab\"").count(),
                CASES.len(),
                "stability pictures in {b}'s DOM"
            );
        }
        None => {
            println!("SKIPPED: chromium not installed (the headless-browser check of index.html)")
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
}
