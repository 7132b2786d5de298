//! glemu-startup: whole-process time of a one-frame program, where Mesa's JIT start-up counts.
//!
//! usage: glemu-startup [--scene lit_smooth] [--size 256] [--runs 15]
//!                      [--impls glemu,llvmpipe2,llvmpipe0,softpipe] [--name startup]
//!
//! The one-frame program is `glemu-render` (beside this binary) with `--frames 1 --warmup 0`:
//! the process starts, loads the implementation's libOSMesa (glemu's by LD_LIBRARY_PATH, Mesa's
//! by absolute path with LD_LIBRARY_PATH removed, as `impls::command` does it), creates a
//! context, draws the scene once, glFinish, glReadPixels, writes raw RGBA (no PNG encoding),
//! destroys the context and exits. The wall time from spawn to exit is measured here; the
//! child's own timing of that frame (the scene + glFinish; the first draw is where llvmpipe
//! compiles its shaders) is reported beside it. `runs` rounds, each running every
//! implementation once, the order rotating from round to round so drift hits all alike.
//! A `baseline` row times `glemu-render --list` (same binary, no GL library loaded, no frame):
//! the cost of starting a process at all.
//!
//! Writes a Markdown table (median, min, max ms per process) to `target/bench/<name>.md` and
//! all the times to `target/bench/<name>.json` (`"kind":"process"`); progress on stderr.
//! Build first: cargo build --release -p glemu-osmesa -p glemu-rig

use glemu_rig::impls::{self, Impl};
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::Instant;

#[derive(Clone, Copy)]
struct Variant {
    key: &'static str,
    label: &'static str,
    /// `None`: the baseline process (no GL).
    imp: Option<Impl>,
    threads: Option<u32>,
}

const VARIANTS: [Variant; 5] = [
    Variant {
        key: "glemu",
        label: "glemu",
        imp: Some(Impl::Glemu),
        threads: None,
    },
    Variant {
        key: "llvmpipe2",
        label: "llvmpipe LP_NUM_THREADS=2",
        imp: Some(Impl::Llvmpipe),
        threads: Some(2),
    },
    Variant {
        key: "llvmpipe0",
        label: "llvmpipe LP_NUM_THREADS=0",
        imp: Some(Impl::Llvmpipe),
        threads: Some(0),
    },
    Variant {
        key: "softpipe",
        label: "softpipe",
        imp: Some(Impl::Softpipe),
        threads: None,
    },
    Variant {
        key: "baseline",
        label: "baseline: glemu-render --list (no GL)",
        imp: None,
        threads: None,
    },
];

struct Opts {
    scene: String,
    size: u32,
    runs: usize,
    variants: Vec<Variant>,
    name: String,
}

fn parse() -> Result<Opts, String> {
    let mut o = Opts {
        scene: "lit_smooth".into(),
        size: 256,
        runs: 15,
        variants: VARIANTS.to_vec(),
        name: "startup".into(),
    };
    let mut it = std::env::args().skip(1);
    while let Some(a) = it.next() {
        let mut val = || it.next().ok_or(format!("{a} needs a value"));
        match a.as_str() {
            "--scene" => o.scene = val()?,
            "--size" => {
                o.size = val()?
                    .parse()
                    .ok()
                    .filter(|&n| (1..=8192).contains(&n))
                    .ok_or("bad --size")?
            }
            "--runs" => o.runs = val()?.parse::<usize>().map_err(|_| "bad --runs")?.max(1),
            "--name" => o.name = val()?.replace('/', "_"),
            "--impls" => {
                o.variants = val()?
                    .split(',')
                    .filter(|k| !k.is_empty())
                    .map(|k| {
                        VARIANTS.iter().copied().find(|v| v.key == k).ok_or(format!(
                            "unknown impl {k} (glemu, llvmpipe2, llvmpipe0, softpipe, baseline)"
                        ))
                    })
                    .collect::<Result<_, _>>()?
            }
            other => return Err(format!("unknown argument {other}")),
        }
    }
    Ok(o)
}

struct Row {
    variant: Variant,
    renderer: String,
    process_ms: Vec<f64>,
    frame_ms: Vec<f64>,
    error: Option<String>,
}

/// (median, min, max).
fn stats(v: &[f64]) -> Option<(f64, f64, f64)> {
    if v.is_empty() {
        return None;
    }
    let mut v = v.to_vec();
    v.sort_by(|a, b| a.total_cmp(b));
    let n = v.len();
    let med = if n % 2 == 1 {
        v[n / 2]
    } else {
        (v[n / 2 - 1] + v[n / 2]) / 2.0
    };
    Some((med, v[0], v[n - 1]))
}

/// One process: its wall ms, GL_RENDERER and its own frame ms (None for the baseline).
fn run_once(
    v: Variant,
    bin: &Path,
    o: &Opts,
    out: &Path,
) -> Result<(f64, String, Option<f64>), String> {
    let mut cmd = match v.imp {
        Some(imp) => {
            let mut c = impls::command(imp, bin, v.threads)?;
            c.arg("--scene").arg(&o.scene);
            c.arg("--size")
                .arg(o.size.to_string())
                .arg(o.size.to_string());
            c.arg("--out").arg(out.join(format!("{}.rgba", v.key)));
            c.args(["--frames", "1", "--warmup", "0"]);
            c
        }
        None => {
            let mut c = Command::new(bin);
            c.env_remove("LD_LIBRARY_PATH").arg("--list");
            c
        }
    };
    cmd.stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped());
    let t0 = Instant::now();
    let res = cmd
        .output()
        .map_err(|e| format!("spawn {}: {e}", bin.display()))?;
    let ms = t0.elapsed().as_secs_f64() * 1e3;
    let stdout = String::from_utf8_lossy(&res.stdout);
    if !res.status.success() {
        return Err(format!(
            "{} exited {}: {stdout}{}",
            v.key,
            res.status,
            String::from_utf8_lossy(&res.stderr)
        ));
    }
    let Some(imp) = v.imp else {
        return Ok((ms, String::new(), None));
    };
    let renderer = stdout
        .lines()
        .find_map(|l| l.strip_prefix("renderer: "))
        .unwrap_or("")
        .to_string();
    if !renderer.contains(imp.renderer_tag()) {
        return Err(format!(
            "GL_RENDERER {renderer:?} does not name {}",
            imp.renderer_tag()
        ));
    }
    let frame = stdout
        .lines()
        .find_map(impls::parse_frames_ms)
        .and_then(|f| f.first().copied());
    Ok((ms, renderer, frame))
}

fn main() {
    let o = parse().unwrap_or_else(|e| {
        eprintln!("glemu-startup: {e}");
        std::process::exit(2)
    });
    let exe = std::env::current_exe().expect("current exe");
    let bin = exe.with_file_name("glemu-render");
    let dir = impls::target_dir(&exe).join("bench");
    let frames = dir.join("startup-frames");
    if let Err(e) = std::fs::create_dir_all(&frames) {
        eprintln!("glemu-startup: {}: {e}", frames.display());
        std::process::exit(1);
    }
    let mut rows: Vec<Row> = o
        .variants
        .iter()
        .map(|&variant| Row {
            variant,
            renderer: String::new(),
            process_ms: vec![],
            frame_ms: vec![],
            error: None,
        })
        .collect();
    let n = rows.len();
    for round in 0..o.runs {
        for k in 0..n {
            let row = &mut rows[(k + round) % n];
            if row.error.is_some() {
                continue;
            }
            match run_once(row.variant, &bin, &o, &frames) {
                Ok((ms, renderer, frame)) => {
                    eprintln!(
                        "[run {}/{}] {} {:.1} ms",
                        round + 1,
                        o.runs,
                        row.variant.label,
                        ms
                    );
                    row.process_ms.push(ms);
                    row.frame_ms.extend(frame);
                    row.renderer = renderer;
                }
                Err(e) => {
                    eprintln!(
                        "[run {}/{}] {} error: {e}",
                        round + 1,
                        o.runs,
                        row.variant.label
                    );
                    row.error = Some(e);
                }
            }
        }
    }
    let md = markdown(&rows, &o);
    println!("\n{md}");
    let written = [
        write(&dir.join(format!("{}.md", o.name)), &md),
        write(&dir.join(format!("{}.json", o.name)), &json(&rows, &o)),
    ];
    for w in written {
        match w {
            Ok(p) => eprintln!("wrote {}", p.display()),
            Err(e) => eprintln!("glemu-startup: {e}"),
        }
    }
    if rows.iter().any(|r| r.error.is_some()) {
        std::process::exit(1);
    }
}

fn write(path: &Path, text: &str) -> Result<PathBuf, String> {
    std::fs::write(path, text).map_err(|e| format!("{}: {e}", path.display()))?;
    Ok(path.to_path_buf())
}

fn markdown(rows: &[Row], o: &Opts) -> String {
    let glemu = rows
        .iter()
        .find(|r| r.variant.key == "glemu")
        .and_then(|r| stats(&r.process_ms));
    let mut md = String::from(
        "| implementation | whole process ms median | min | max | its one frame ms median (in process) | glemu / this |\n|---|---|---|---|---|---|\n",
    );
    for r in rows {
        let f = |x: Option<(f64, f64, f64)>, k: usize| {
            x.map_or("–".into(), |s| format!("{:.1}", [s.0, s.1, s.2][k]))
        };
        let p = stats(&r.process_ms);
        let ratio = match (glemu, p) {
            (Some(g), Some(t)) if r.variant.key != "glemu" && r.variant.imp.is_some() => {
                format!("{:.2}×", g.0 / t.0)
            }
            _ => "–".into(),
        };
        let label = match &r.error {
            Some(e) => format!(
                "{} (error: {})",
                r.variant.label,
                e.lines().next().unwrap_or("")
            ),
            None => r.variant.label.to_string(),
        };
        md += &format!(
            "| {label} | {} | {} | {} | {} | {ratio} |\n",
            f(p, 0),
            f(p, 1),
            f(p, 2),
            stats(&r.frame_ms).map_or("–".into(), |s| format!("{:.1}", s.0)),
        );
    }
    md += &format!(
        "\nOne `glemu-render` process per run drawing `{}` once at {}² (context creation, one frame + glFinish, glReadPixels, raw write, exit); {} runs per row, order rotating; ratio < 1 means glemu's process is faster.\n",
        o.scene, o.size, o.runs
    );
    md
}

fn json(rows: &[Row], o: &Opts) -> String {
    // The inside of a JSON string literal (the format strings below supply the quotes).
    let esc = |s: &str| {
        let q = glemu_rig::json::string(s);
        q[1..q.len() - 1].to_string()
    };
    let num = |x: Option<f64>| {
        x.filter(|x| x.is_finite())
            .map_or("null".into(), |x| format!("{x:.4}"))
    };
    let list = |v: &[f64]| {
        v.iter()
            .map(|&x| num(Some(x)))
            .collect::<Vec<_>>()
            .join(",")
    };
    let body: Vec<String> = rows
        .iter()
        .map(|r| {
            let p = stats(&r.process_ms);
            format!(
                "    {{\"impl\":\"{}\",\"label\":\"{}\",\"lp_num_threads\":{},\"renderer\":\"{}\",\"median_ms\":{},\"min_ms\":{},\"max_ms\":{},\"frame_median_ms\":{},\"error\":{},\"process_ms\":[{}],\"frame_ms\":[{}]}}",
                r.variant.key,
                esc(r.variant.label),
                r.variant.threads.map_or("null".into(), |t| t.to_string()),
                esc(&r.renderer),
                num(p.map(|s| s.0)),
                num(p.map(|s| s.1)),
                num(p.map(|s| s.2)),
                num(stats(&r.frame_ms).map(|s| s.0)),
                r.error.as_ref().map_or("null".into(), |e| format!("\"{}\"", esc(e))),
                list(&r.process_ms),
                list(&r.frame_ms),
            )
        })
        .collect();
    format!(
        "{{\n  \"kind\":\"process\",\"name\":\"{}\",\"scene\":\"{}\",\"size\":{},\"runs\":{},\n  \"results\":[\n{}\n  ]\n}}\n",
        esc(&o.name),
        esc(&o.scene),
        o.size,
        o.runs,
        body.join(",\n")
    )
}
