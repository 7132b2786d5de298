//! glemu-report: a static HTML conformance report, one command, no server.
//!
//! usage: glemu-report --out DIR [--quick] [--size N]
//!
//! Design: every conformance scene (`scenes::SCENES`, then `scenes::ACCUM_SCENES` with a 16-bit
//! accumulation buffer) is rendered by glemu, Mesa llvmpipe and Mesa softpipe exactly as
//! rig/tests/conformance.rs does it — `impls::render` starts a child `glemu-render` (found beside
//! this binary), Mesa by absolute path with LD_LIBRARY_PATH removed — and GL_RENDERER must name
//! the implementation (and GL_VERSION Mesa, for Mesa). The child writes `DIR/img/<scene>-<impl>.png`
//! itself; this program adds `DIR/img/<scene>-diff.png`, the per-pixel largest channel difference
//! of glemu against the scene's reference (llvmpipe, or softpipe for `SOFTPIPE_REFERENCE`) on the
//! ramp of `report::heat_colour`, and DIR/index.html with the pictures, the figures of
//! `compare::compare`, the renderer strings seen, the benchmark tables of glemu-bench and
//! glemu-startup (every target/bench/*.json as a table, the .md and .json copied to DIR/bench/
//! and linked), the speed-against-accuracy chart of glemu-chart (target/chart/chart.png and
//! chart.svg copied to DIR/chart/, its chart.md Pareto table converted; or the instruction to
//! run glemu-chart), and the stability matrix of tests/README.md (compiled in, converted from
//! Markdown) followed by the pictures of its cases: every `scenes::stability` scene through the
//! three implementations, with glemu's difference from llvmpipe — pictures, not assertions (Mesa
//! may differ on undefined cases), but each must render with no GL error.
//! Every link is relative and the CSS is inline, so DIR opens from file://.
//! `--quick` renders at 64² (what rig/tests/report.rs runs); the default is 256².
//! A failed render is reported in its row and makes the exit status 1; the page is still written.
//!
//! Build glemu's library in the same profile first:
//! cargo build --release -p glemu-osmesa -p glemu-rig && target/release/glemu-report --out report

use glemu_rig::compare::{compare, Diff};
use glemu_rig::impls::{self, Impl, RenderJob, Rendered};
use glemu_rig::report::{self, esc, HEAT_LEGEND};
use glemu_rig::scenes::stability::{self, CASES};
use glemu_rig::scenes::{ACCUM_SCENES, SCENES};
use std::collections::BTreeSet;
use std::path::{Path, PathBuf};
use std::time::Instant;

const TESTS_README: &str = include_str!("../../../tests/README.md");

const CSS: &str = "body{font:14px/1.4 sans-serif;margin:1em 2em;color:#222}\
table{border-collapse:collapse;margin:.5em 0}td,th{border:1px solid #bbb;padding:2px 6px;\
vertical-align:top;text-align:left}th{background:#eee}img{image-rendering:pixelated;\
background:#888;display:block}table.fig td{text-align:right}table.fig td:first-child{text-align:left}\
.err{color:#b00;white-space:pre-wrap}.sw{display:inline-block;width:1em;height:1em;\
border:1px solid #666;vertical-align:middle;margin:0 .3em 0 1em}code{background:#f3f3f3}\
tr.stab th{max-width:22em;font-weight:normal}tr.stab th small{display:block;margin-top:.3em}\
img.chart{max-width:100%;background:#fff}";

struct Opts {
    out: PathBuf,
    size: u32,
}

fn parse() -> Result<Opts, String> {
    let (mut out, mut size, mut quick) = (None, None, false);
    let mut it = std::env::args().skip(1);
    while let Some(a) = it.next() {
        match a.as_str() {
            "--out" => out = Some(PathBuf::from(it.next().ok_or("--out needs a folder")?)),
            "--quick" => quick = true,
            "--size" => {
                let n = it
                    .next()
                    .and_then(|s| s.parse::<u32>().ok())
                    .filter(|&n| n > 0);
                size = Some(n.ok_or("--size needs a positive number")?);
            }
            other => return Err(format!("unknown argument {other}")),
        }
    }
    let out = out.ok_or("usage: glemu-report --out DIR [--quick] [--size N]")?;
    Ok(Opts {
        out,
        size: size.unwrap_or(if quick { 64 } else { 256 }),
    })
}

/// One scene's results.
struct Row {
    scene: &'static str,
    accum_bits: u32,
    renders: Vec<(Impl, Result<Rendered, String>)>,
    /// (glemu vs reference, softpipe vs llvmpipe)
    figures: (Option<Diff>, Option<Diff>),
    error: Vec<String>,
}

fn render(
    imp: Impl,
    bin: &Path,
    scene: &str,
    accum_bits: u32,
    o: &Opts,
) -> Result<Rendered, String> {
    let out = o
        .out
        .join("img")
        .join(format!("{scene}-{}.png", imp.name()));
    let mut job = RenderJob::new(scene, o.size, o.size, out);
    job.accum_bits = accum_bits;
    let r = impls::render(imp, bin, &job)?;
    if let (Some(e), true) = (&r.gl_error, scene.starts_with("stab_")) {
        return Err(format!("{}: {e}", imp.name()));
    }
    if !r.renderer.contains(imp.renderer_tag()) {
        return Err(format!(
            "{}: GL_RENDERER {:?} does not name {}",
            imp.name(),
            r.renderer,
            imp.renderer_tag()
        ));
    }
    if imp != Impl::Glemu && (r.renderer.contains("glemu") || !r.version.contains("Mesa")) {
        return Err(format!(
            "{} is not Mesa: {:?} / {:?}",
            imp.name(),
            r.renderer,
            r.version
        ));
    }
    Ok(r)
}

fn run_scene(scene: &'static str, accum_bits: u32, bin: &Path, o: &Opts) -> Row {
    let renders: Vec<_> = Impl::ALL
        .into_iter()
        .map(|i| (i, render(i, bin, scene, accum_bits, o)))
        .collect();
    let pic = |i: Impl| {
        renders
            .iter()
            .find(|(j, _)| *j == i)
            .and_then(|(_, r)| r.as_ref().ok())
            .map(|r| &r.picture)
    };
    let mut error: Vec<String> = renders
        .iter()
        .filter_map(|(_, r)| r.as_ref().err().cloned())
        .collect();
    let (reference, _) = report::reference(scene);
    let ours = match (pic(Impl::Glemu), pic(reference)) {
        (Some(g), Some(r)) => {
            let diff = o.out.join("img").join(format!("{scene}-diff.png"));
            if let Err(e) = report::heat_map(g, r).and_then(|h| h.save(&diff)) {
                error.push(format!("heat map: {e}"));
            }
            compare(g, r).map_err(|e| error.push(e)).ok()
        }
        _ => None,
    };
    let mesa = match (pic(Impl::Softpipe), pic(Impl::Llvmpipe)) {
        (Some(s), Some(l)) => compare(s, l).ok(),
        _ => None,
    };
    Row {
        scene,
        accum_bits,
        renders,
        figures: (ours, mesa),
        error,
    }
}

fn figure_row(pair: &str, d: Option<&Diff>) -> String {
    match d {
        Some(d) => format!(
            "<tr><td>{pair}</td><td>{:.3}%</td><td>{:.3}%</td><td>{}</td><td>{:.4}</td><td>{}</td></tr>",
            d.within1_pct, d.within2_pct, d.over8, d.mean_abs, d.max
        ),
        None => format!("<tr><td>{pair}</td><td colspan=\"5\">–</td></tr>"),
    }
}

fn picture_cell(file: &str, alt: &str, shown: u32) -> String {
    format!(
        "<td><a href=\"img/{file}\"><img src=\"img/{file}\" width=\"{shown}\" height=\"{shown}\" alt=\"{}\"></a></td>",
        esc(alt)
    )
}

fn scene_row(r: &Row, size: u32) -> String {
    let shown = size.clamp(128, 256);
    let (reference, why) = report::reference(r.scene);
    let case = CASES.iter().find(|c| c.scene == r.scene);
    let (class, id) = if case.is_some() {
        ("stab", "stab")
    } else {
        ("scene", "scene")
    };
    let mut h = format!("<tr class=\"{class}\" id=\"{id}-{0}\"><th>{0}", r.scene);
    if let Some(c) = case {
        h += &format!("<br><small class=\"shows\">{}</small>", esc(c.shows));
    }
    if r.accum_bits > 0 {
        h += &format!(
            "<br><small>accumulation buffer {} bits; glemu in its default float mode</small>",
            r.accum_bits
        );
    }
    if let Some(why) = why {
        h += &format!("<br><small>reference: softpipe — {}</small>", esc(why));
    }
    h += "</th>";
    for (imp, res) in &r.renders {
        match res {
            Ok(_) => {
                h += &picture_cell(
                    &format!("{}-{}.png", r.scene, imp.name()),
                    imp.name(),
                    shown,
                )
            }
            Err(_) => h += "<td class=\"err\">no picture</td>",
        }
    }
    if r.figures.0.is_some() {
        h += &picture_cell(&format!("{}-diff.png", r.scene), "difference", shown);
    } else {
        h += "<td class=\"err\">no heat map</td>";
    }
    h += "<td><table class=\"fig\"><tr><th>pair</th><th>≤1 LSB</th><th>≤2 LSB</th><th>&gt;8 LSB px</th><th>mean /255</th><th>max</th></tr>";
    h += &figure_row(
        &format!("glemu vs {}", reference.name()),
        r.figures.0.as_ref(),
    );
    h += &figure_row("softpipe vs llvmpipe", r.figures.1.as_ref());
    h += "</table>";
    for e in &r.error {
        h += &format!("<div class=\"err\">{}</div>", esc(e));
    }
    h + "</td></tr>\n"
}

/// Copies `src` to `out_dir/name`; the relative link to it, or the error.
fn copy_in(src: &Path, out: &Path, sub: &str) -> Result<String, String> {
    let name = src
        .file_name()
        .ok_or("no file name")?
        .to_string_lossy()
        .into_owned();
    let dir = out.join(sub);
    std::fs::create_dir_all(&dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    std::fs::copy(src, dir.join(&name)).map_err(|e| format!("{}: {e}", src.display()))?;
    Ok(format!("{sub}/{name}"))
}

/// Every glemu-bench / glemu-startup JSON in target/bench/ as a table (the .md and .json
/// copied to DIR/bench/ and linked), or the instruction to run them.
fn bench_section(target: &Path, out: &Path) -> String {
    let dir = target.join("bench");
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .map(|d| {
            d.flatten()
                .map(|e| e.path())
                .filter(|p| p.extension().is_some_and(|e| e == "json"))
                .collect()
        })
        .unwrap_or_default();
    files.sort();
    if files.is_empty() {
        return format!(
            "<p>No benchmark results in <code>{}</code>: run glemu-bench and glemu-startup (<code>cargo build --release -p glemu-osmesa -p glemu-rig &amp;&amp; target/release/glemu-bench &amp;&amp; target/release/glemu-startup</code>) and generate the report again.</p>\n",
            esc(&dir.display().to_string())
        );
    }
    let mut h = String::new();
    for f in files {
        h += &format!("<h3><code>{}</code></h3>\n", esc(&f.display().to_string()));
        let text = std::fs::read_to_string(&f).map_err(|e| e.to_string());
        let table = text
            .and_then(|t| report::parse_json(&t))
            .and_then(|j| report::bench_json_html(&j));
        match table {
            Ok(t) => h += &t,
            Err(e) => {
                h += &format!("<p class=\"err\">not a glemu-bench file: {}</p>\n", esc(&e));
                continue;
            }
        }
        let mut links = Vec::new();
        for src in [f.with_extension("md"), f.clone()] {
            if !src.exists() {
                continue;
            }
            match copy_in(&src, out, "bench") {
                Ok(l) => links.push(format!("<a href=\"{0}\">{0}</a>", esc(&l))),
                Err(e) => links.push(format!("<span class=\"err\">{}</span>", esc(&e))),
            }
        }
        h += &format!("<p class=\"files\">Files: {}</p>\n", links.join(" · "));
    }
    h
}

/// The chart of glemu-chart (target/chart/): its PNG (linking the SVG) copied into DIR/chart/
/// and its chart.md Pareto table, or the instruction to run glemu-chart.
fn chart_section(target: &Path, out: &Path) -> String {
    let dir = target.join("chart");
    let png = dir.join("chart.png");
    if !png.exists() {
        return format!(
            "<p class=\"nochart\">No chart in <code>{}</code>: run glemu-chart (<code>cargo build --release -p glemu-osmesa -p glemu-rig &amp;&amp; target/release/glemu-chart</code>) and generate the report again.</p>\n",
            esc(&dir.display().to_string())
        );
    }
    let mut h = String::new();
    let img = match copy_in(&png, out, "chart") {
        Ok(l) => l,
        Err(e) => return format!("<p class=\"err\">{}</p>\n", esc(&e)),
    };
    let svg = dir.join("chart.svg");
    let link = if svg.exists() {
        copy_in(&svg, out, "chart").ok()
    } else {
        None
    };
    let pic = format!("<img class=\"chart\" src=\"{img}\" alt=\"time per frame against error\">");
    h += &match &link {
        Some(l) => format!("<p><a href=\"{l}\">{pic}</a><br><a href=\"{l}\">chart.svg</a></p>\n"),
        None => format!("<p>{pic}</p>\n"),
    };
    match std::fs::read_to_string(dir.join("chart.md")) {
        Ok(md) => {
            h += "<h3>Pareto front (chart.md)</h3>\n";
            h += &report::markdown_to_html(&md);
        }
        Err(e) => h += &format!("<p class=\"err\">chart.md: {}</p>\n", esc(&e.to_string())),
    }
    h
}

fn page(rows: &[Row], stab: &[Row], o: &Opts, target: &Path, secs: f64) -> String {
    let mut h = format!(
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>glemu conformance report</title>\n<style>{CSS}</style></head><body>\n\
         <h1>glemu conformance report</h1>\n<p>glemu {} · every conformance scene at {}×{} through glemu, Mesa llvmpipe and Mesa softpipe \
         (<code>glemu-report</code>, {secs:.1} s). The heat map is the largest channel difference (alpha included) of glemu against the scene's reference, per pixel:",
        env!("CARGO_PKG_VERSION"),
        o.size,
        o.size
    );
    for (label, d) in HEAT_LEGEND {
        let [r, g, b] = report::heat_colour(d);
        h += &format!(
            "<span class=\"sw\" style=\"background:rgb({r},{g},{b})\"></span>{}",
            esc(label)
        );
    }
    h += " (in 1/255).</p>\n<h2>Renderers</h2>\n<ul>\n";
    for imp in Impl::ALL {
        let seen: BTreeSet<String> = rows
            .iter()
            .flat_map(|r| &r.renders)
            .filter(|(i, _)| *i == imp)
            .filter_map(|(_, r)| {
                r.as_ref()
                    .ok()
                    .map(|r| format!("{} — GL_VERSION {}", r.renderer, r.version))
            })
            .collect();
        let seen: Vec<String> = seen.iter().map(|s| esc(s)).collect();
        h += &format!(
            "<li class=\"renderer\" data-impl=\"{}\">{}: {}</li>\n",
            imp.name(),
            imp.name(),
            seen.join("; ")
        );
    }
    h += "</ul>\n<h2>Conformance scenes</h2>\n<table class=\"scenes\">\n<thead><tr><th>scene</th><th>glemu</th><th>llvmpipe</th><th>softpipe</th><th>|glemu − reference|</th><th>figures</th></tr></thead>\n<tbody>\n";
    for r in rows {
        h += &scene_row(r, o.size);
    }
    h += "</tbody></table>\n<h2>Speed (glemu-bench, glemu-startup)</h2>\n";
    h += &bench_section(target, &o.out);
    h += "<h2>Speed against accuracy (glemu-chart)</h2>\n";
    h += &chart_section(target, &o.out);
    h += "<h2>Stability matrix</h2>\n<p>From tests/README.md; the cases are asserted by <code>cargo test -p glemu --test stability</code>.</p>\n";
    h += &report::markdown_section(TESTS_README, "## Stability matrix")
        .map(|md| report::markdown_to_html(&md))
        .unwrap_or_else(|| {
            "<p class=\"err\">tests/README.md has no “## Stability matrix” section.</p>".into()
        });
    h += "<h3 id=\"stability-pictures\">Stability pictures</h3>\n<p>Each case family of the matrix drawn \
          through the three implementations (<code>rig/src/scenes/stability.rs</code>). These are pictures, not \
          conformance assertions: most cases are undefined or unspecified and Mesa may legitimately differ \
          (the matrix says where); each must render without a GL error. The heat map is glemu against llvmpipe.</p>\n\
          <table class=\"stability\">\n<thead><tr><th>case</th><th>glemu</th><th>llvmpipe</th><th>softpipe</th>\
          <th>|glemu − llvmpipe|</th><th>figures</th></tr></thead>\n<tbody>\n";
    for r in stab {
        h += &scene_row(r, o.size);
    }
    h + "</tbody></table>\n</body></html>\n"
}

fn main() {
    let o = parse().unwrap_or_else(|e| {
        eprintln!("glemu-report: {e}");
        std::process::exit(2)
    });
    let exe = std::env::current_exe().expect("current exe");
    let bin = exe.with_file_name("glemu-render");
    if !bin.exists() {
        eprintln!(
            "glemu-report: {} is missing: cargo build -p glemu-osmesa -p glemu-rig (same profile)",
            bin.display()
        );
        std::process::exit(2);
    }
    let start = Instant::now();
    let all: Vec<(&'static str, u32)> = SCENES
        .iter()
        .map(|s| (s.name, 0))
        .chain(ACCUM_SCENES.iter().map(|s| (s.name, 16)))
        .chain(
            CASES
                .iter()
                .map(|c| (c.scene, stability::accum_bits(c.scene))),
        )
        .collect();
    let mut rows = Vec::new();
    for (k, &(scene, accum)) in all.iter().enumerate() {
        let t = Instant::now();
        let row = run_scene(scene, accum, &bin, &o);
        let fig = row.figures.0.map_or("no figures".into(), |d| {
            format!("{:.3}% ≤2 LSB, max {}", d.within2_pct, d.max)
        });
        eprintln!(
            "[{}/{}] {scene} {}² … {fig} ({:.1} s)",
            k + 1,
            all.len(),
            o.size,
            t.elapsed().as_secs_f64()
        );
        for e in &row.error {
            eprintln!("  error: {e}");
        }
        rows.push(row);
    }
    let stab = rows.split_off(rows.len() - CASES.len());
    let html = page(
        &rows,
        &stab,
        &o,
        &impls::target_dir(&exe),
        start.elapsed().as_secs_f64(),
    );
    let index = o.out.join("index.html");
    if let Err(e) = std::fs::create_dir_all(&o.out).and_then(|_| std::fs::write(&index, html)) {
        eprintln!("glemu-report: {}: {e}", index.display());
        std::process::exit(1);
    }
    eprintln!(
        "wrote {} ({:.1} s)",
        index.display(),
        start.elapsed().as_secs_f64()
    );
    if rows.iter().chain(&stab).any(|r| !r.error.is_empty()) {
        std::process::exit(1);
    }
}
