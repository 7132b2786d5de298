//! glemu-bench: side-by-side speed of glemu, llvmpipe and softpipe on the core scenes.
//!
//! usage: glemu-bench [--scenes lit_smooth,lit_flat] [--sizes 512,1024] [--rounds 3]
//!                    [--frames 10] [--warmup 3] [--impls glemu,llvmpipe2,llvmpipe0,softpipe]
//!                    [--name core]
//!
//! Implementations (`--impls`, default all four): glemu; Mesa llvmpipe with LP_NUM_THREADS=2
//! (`llvmpipe2`) and =0 (`llvmpipe0`, rasterising on the calling thread); Mesa softpipe
//! (`softpipe`, GALLIUM_DRIVER=softpipe).
//!
//! For every scene and size, each round runs every implementation once (the order rotates from
//! round to round, so slow drift of the shared machine hits all of them alike): a child
//! `glemu-render` renders `warmup` untimed and `frames` timed frames, each ending in glFinish.
//! Rounds × frames timed frames per cell (default 30). Prints a Markdown table of median/min/max
//! milliseconds per frame and the glemu/other ratios, and writes it to `target/bench/<name>.md`;
//! writes all frame times to `target/bench/<name>.json` (name `core` unless `--name`). Progress
//! goes to stderr. The last frames are kept as raw RGBA under
//! target/bench/frames/, and the table shows how close glemu's picture is to llvmpipe's, so a
//! fast but wrong renderer is visible.
//!
//! Scenes of `ACCUM_SCENES` (the antialiasing frames `aa8`, `aa32`) get a 16-bit accumulation
//! buffer: `glemu-bench --scenes aa8,aa32 --impls glemu,llvmpipe2`.
//!
//! MuJoCo's own renderer is a scene too: `--scenes mujoco:shadows,mujoco:bodies` (any of
//! `glemu_rig::mujoco::SCENES`, each at its own size; `--sizes` does not apply) renders through
//! MuJoCo's Python bindings with MUJOCO_GL=osmesa on each implementation (rig/src/mujoco.rs):
//! one Python process per cell and round making `warmup` (at least 1: llvmpipe compiles its
//! shaders in the first frame) + `frames` frames, 60 physics steps apart, each timed from
//! mjr_render to the end of mjr_readPixels; the pinned PyPI packages go into
//! target/mujoco-venv on first use. Its picture agreement is over the last frame:
//! `glemu-bench --scenes mujoco:ground,mujoco:skybox,mujoco:shadows,mujoco:reflection,mujoco:fog,mujoco:text,mujoco:bodies --impls glemu,llvmpipe2 --rounds 5 --frames 5`.
//!
//! Whole-process time of a one-frame program (where Mesa's JIT start-up counts) is
//! `glemu-startup`'s, not this program's.
//!
//! Build glemu's library in the same profile first: cargo build --release -p glemu-osmesa -p glemu-rig

use glemu_rig::compare::compare;
use glemu_rig::impls::{self, Impl, RenderJob, Rendered};
use glemu_rig::{mujoco, scenes};
use std::path::{Path, PathBuf};

#[derive(Clone, Copy)]
struct Variant {
    key: &'static str,
    label: &'static str,
    imp: Impl,
    threads: Option<u32>,
}

const VARIANTS: [Variant; 4] = [
    Variant {
        key: "glemu",
        label: "glemu",
        imp: Impl::Glemu,
        threads: None,
    },
    Variant {
        key: "llvmpipe2",
        label: "llvmpipe LP_NUM_THREADS=2",
        imp: Impl::Llvmpipe,
        threads: Some(2),
    },
    Variant {
        key: "llvmpipe0",
        label: "llvmpipe LP_NUM_THREADS=0",
        imp: Impl::Llvmpipe,
        threads: Some(0),
    },
    Variant {
        key: "softpipe",
        label: "softpipe",
        imp: Impl::Softpipe,
        threads: None,
    },
];

struct Opts {
    scenes: Vec<String>,
    sizes: Vec<u32>,
    rounds: usize,
    frames: usize,
    warmup: usize,
    variants: Vec<Variant>,
    name: String,
}

fn list(v: Option<String>) -> Vec<String> {
    v.unwrap_or_default()
        .split(',')
        .filter(|s| !s.is_empty())
        .map(String::from)
        .collect()
}

fn parse() -> Result<Opts, String> {
    let mut o = Opts {
        scenes: vec!["lit_smooth".into(), "lit_flat".into()],
        sizes: vec![512, 1024],
        rounds: 3,
        frames: 10,
        warmup: 3,
        variants: VARIANTS.to_vec(),
        name: "core".into(),
    };
    let mut it = std::env::args().skip(1);
    let num = |v: Option<String>| {
        v.and_then(|s| s.parse::<usize>().ok())
            .ok_or("expected a number")
    };
    while let Some(a) = it.next() {
        match a.as_str() {
            "--scenes" => o.scenes = list(it.next()),
            "--sizes" => {
                o.sizes = list(it.next())
                    .iter()
                    .map(|s| s.parse().map_err(|_| format!("bad size {s}")))
                    .collect::<Result<_, _>>()?
            }
            "--rounds" => o.rounds = num(it.next())?.max(1),
            "--frames" => o.frames = num(it.next())?.max(1),
            "--warmup" => o.warmup = num(it.next())?,
            "--impls" => {
                o.variants = list(it.next())
                    .iter()
                    .map(|k| {
                        VARIANTS.iter().copied().find(|v| v.key == k).ok_or(format!(
                            "unknown impl {k} (glemu, llvmpipe2, llvmpipe0, softpipe)"
                        ))
                    })
                    .collect::<Result<_, _>>()?
            }
            "--name" => {
                o.name = it
                    .next()
                    .filter(|n| !n.is_empty() && !n.contains('/'))
                    .ok_or("--name needs a file name")?
            }
            other => return Err(format!("unknown argument {other}")),
        }
    }
    if o.rounds * o.frames < 20 {
        eprintln!(
            "glemu-bench: note: only {} timed frames per cell",
            o.rounds * o.frames
        );
    }
    Ok(o)
}

struct Cell {
    scene: String,
    size: u32,
    /// Height, when it is not `size` (MuJoCo's scenes).
    height: u32,
    variant: Variant,
    renderer: String,
    frames_ms: Vec<f64>,
    last: Option<Rendered>,
    error: Option<String>,
}

impl Cell {
    fn stats(&self) -> Option<(f64, f64, f64)> {
        if self.frames_ms.is_empty() {
            return None;
        }
        let mut v = self.frames_ms.clone();
        v.sort_by(|a, b| a.total_cmp(b));
        let n = v.len();
        let median = if n % 2 == 1 {
            v[n / 2]
        } else {
            (v[n / 2 - 1] + v[n / 2]) / 2.0
        };
        Some((median, v[0], v[n - 1]))
    }
}

fn main() {
    let opts = match parse() {
        Ok(o) => o,
        Err(e) => {
            eprintln!("glemu-bench: {e}");
            std::process::exit(2);
        }
    };
    let exe = std::env::current_exe().expect("current exe");
    let render_bin = exe.with_file_name("glemu-render");
    let bench_dir = impls::target_dir(&exe).join("bench");
    let mut cells: Vec<Cell> = Vec::new();
    for scene in &opts.scenes {
        let client = scene.strip_prefix("mujoco:").map(|n| mujoco::scene(n).ok_or(n));
        let sizes: Vec<(u32, u32)> = match client {
            Some(Ok(m)) => vec![(m.width, m.height)],
            Some(Err(n)) => {
                let known: Vec<&str> = mujoco::SCENES.iter().map(|s| s.name).collect();
                eprintln!("glemu-bench: no MuJoCo scene {n} ({})", known.join(", "));
                std::process::exit(2);
            }
            None => opts.sizes.iter().map(|&s| (s, s)).collect(),
        };
        for (size, height) in sizes {
            let base = cells.len();
            for &variant in &opts.variants {
                let c = Cell {
                    scene: scene.clone(),
                    size,
                    height,
                    variant,
                    renderer: String::new(),
                    frames_ms: vec![],
                    last: None,
                    error: None,
                };
                cells.push(c);
            }
            let nv = opts.variants.len();
            for round in 0..opts.rounds {
                for k in 0..nv {
                    let cell = &mut cells[base + (k + round) % nv];
                    if cell.error.is_some() {
                        continue;
                    }
                    let v = cell.variant;
                    eprintln!(
                        "[round {}/{}] {scene} {size}² {} ...",
                        round + 1,
                        opts.rounds,
                        v.label
                    );
                    let rendered = match client {
                        Some(Ok(m)) => mujoco_cell(m, v, &opts, &render_bin, &bench_dir),
                        _ => {
                            let out = bench_dir
                                .join("frames")
                                .join(format!("{scene}-{size}-{}.rgba", v.key));
                            let mut job = RenderJob::new(scene, size, size, out);
                            job.frames = Some((opts.frames, opts.warmup));
                            job.lp_threads = v.threads;
                            if scenes::ACCUM_SCENES
                                .iter()
                                .any(|s| s.name == scene.as_str())
                            {
                                job.accum_bits = 16;
                            }
                            impls::render(v.imp, &render_bin, &job)
                        }
                    };
                    match rendered {
                        Ok(r) if !r.renderer.contains(v.imp.renderer_tag()) => {
                            cell.error = Some(format!(
                                "GL_RENDERER {:?} does not name {}",
                                r.renderer,
                                v.imp.renderer_tag()
                            ))
                        }
                        Ok(r) => {
                            cell.renderer = r.renderer.clone();
                            cell.frames_ms.extend_from_slice(&r.frames_ms);
                            cell.last = Some(r);
                        }
                        Err(e) => cell.error = Some(e),
                    }
                    if let Some(e) = &cell.error {
                        eprintln!("  error: {e}");
                    }
                }
            }
        }
    }
    let md = markdown_table(&cells, &opts);
    println!("\n{md}");
    for written in [
        write_markdown(&md, &opts, &bench_dir),
        write_json(&cells, &opts, &bench_dir),
    ] {
        match written {
            Ok(p) => eprintln!("wrote {}", p.display()),
            Err(e) => eprintln!("glemu-bench: {e}"),
        }
    }
    if cells.iter().any(|c| c.error.is_some()) {
        std::process::exit(1);
    }
}

/// One round of a MuJoCo scene on `v`: the timed frames (after at least one untimed) and
/// the last frame's picture.
fn mujoco_cell(m: &mujoco::Scene, v: Variant, opts: &Opts, render_bin: &Path, bench_dir: &Path) -> Result<Rendered, String> {
    let py = mujoco::venv_python(&mujoco::venv_of(&impls::target_dir(render_bin)))?;
    let side = match v.imp {
        Impl::Glemu => mujoco::Side::Glemu(impls::glemu_lib_dir(&impls::profile_dir(render_bin))?),
        Impl::Llvmpipe => mujoco::Side::Mesa { driver: "llvmpipe", lp_threads: v.threads },
        Impl::Softpipe => mujoco::Side::Mesa { driver: "softpipe", lp_threads: None },
    };
    let warmup = opts.warmup.max(1);
    let dir = bench_dir.join("frames").join(format!("mujoco-{}-{}", m.name, v.key));
    let run = mujoco::render(&py, &side, &[m], warmup + opts.frames, &dir, false)?;
    let key = |f: usize| (m.name.to_string(), f);
    Ok(Rendered {
        renderer: run.renderers[0].clone(),
        version: String::new(),
        picture: run.frames[&key(warmup + opts.frames - 1)].clone(),
        frames_ms: (warmup..warmup + opts.frames).map(|f| 1e3 * run.times[&key(f)]).collect(),
        gl_error: None,
    })
}

/// "512²", or "W×H" for a scene of its own size.
fn size_label(c: &Cell) -> String {
    if c.height == c.size {
        format!("{}²", c.size)
    } else {
        format!("{}×{}", c.size, c.height)
    }
}

fn fmt_stats(c: &Cell) -> String {
    match (c.stats(), &c.error) {
        (_, Some(_)) => "error".into(),
        (Some((med, min, max)), _) => format!("{med:.2} ({min:.2}–{max:.2})"),
        (None, _) => "–".into(),
    }
}

/// glemu's picture against the first llvmpipe variant's: % of pixels within 2 LSB.
fn agreement(group: &[Cell], opts: &Opts) -> Option<Result<f64, String>> {
    let gi = opts.variants.iter().position(|v| v.imp == Impl::Glemu)?;
    let li = opts.variants.iter().position(|v| v.imp == Impl::Llvmpipe)?;
    let (g, l) = (group[gi].last.as_ref()?, group[li].last.as_ref()?);
    Some(compare(&g.picture, &l.picture).map(|d| d.within2_pct))
}

/// The Markdown table: one row per scene and size, a column per implementation, then
/// glemu's median over every other implementation's, then the picture agreement.
fn markdown_table(cells: &[Cell], opts: &Opts) -> String {
    let nv = opts.variants.len();
    let mut head = String::from("| scene | size |");
    for v in &opts.variants {
        head += &format!(" {} ms median (min–max) |", v.label);
    }
    let glemu_idx = opts.variants.iter().position(|v| v.imp == Impl::Glemu);
    let others: Vec<usize> = (0..nv)
        .filter(|&i| opts.variants[i].imp != Impl::Glemu)
        .collect();
    let has_llvm = opts.variants.iter().any(|v| v.imp == Impl::Llvmpipe);
    if glemu_idx.is_some() {
        for &i in &others {
            head += &format!(" glemu / {} |", opts.variants[i].key);
        }
        if has_llvm {
            head += " glemu vs llvmpipe ≤2 LSB |";
        }
    }
    let mut md = format!(
        "{head}\n|{}\n",
        "---|".repeat(head.matches('|').count() - 1)
    );
    for group in cells.chunks(nv) {
        let mut line = format!("| {} | {} |", group[0].scene, size_label(&group[0]));
        for c in group {
            line += &format!(" {} |", fmt_stats(c));
        }
        if let Some(gi) = glemu_idx {
            let g = &group[gi];
            for &i in &others {
                match (g.stats(), group[i].stats()) {
                    (Some((gm, ..)), Some((om, ..))) => line += &format!(" {:.2}× |", gm / om),
                    _ => line += " – |",
                }
            }
            match agreement(group, opts) {
                Some(Ok(p)) => line += &format!(" {p:.3}% |"),
                Some(Err(e)) => line += &format!(" {e} |"),
                None if has_llvm => line += " – |",
                None => {}
            }
        }
        md += &line;
        md.push('\n');
    }
    md += &format!(
        "\n{} rounds × {} timed frames (+{} warm-up per round) per cell; ratio < 1 means glemu is faster.\n",
        opts.rounds, opts.frames, opts.warmup
    );
    md
}

fn write_markdown(md: &str, opts: &Opts, dir: &Path) -> Result<PathBuf, String> {
    std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let path = dir.join(format!("{}.md", opts.name));
    std::fs::write(&path, md).map_err(|e| format!("{}: {e}", path.display()))?;
    Ok(path)
}

fn write_json(cells: &[Cell], opts: &Opts, dir: &Path) -> Result<PathBuf, String> {
    // The inside of a JSON string literal (the format strings below supply the quotes).
    let esc = |s: &str| {
        let q = glemu_rig::json::string(s);
        q[1..q.len() - 1].to_string()
    };
    let mut rows = Vec::new();
    let nv = opts.variants.len();
    for (k, c) in cells.iter().enumerate() {
        let group = &cells[k - k % nv..k - k % nv + nv];
        let within2 = match (c.variant.imp, agreement(group, opts)) {
            (Impl::Glemu, Some(Ok(p))) => format!("{p:.4}"),
            _ => "null".into(),
        };
        let (med, min, max) = c.stats().unwrap_or((f64::NAN, f64::NAN, f64::NAN));
        let num = |x: f64| {
            if x.is_finite() {
                format!("{x:.4}")
            } else {
                "null".into()
            }
        };
        let frames: Vec<String> = c.frames_ms.iter().map(|&x| num(x)).collect();
        rows.push(format!(
            "    {{\"scene\":\"{}\",\"size\":{},\"height\":{},\"impl\":\"{}\",\"lp_num_threads\":{},\"renderer\":\"{}\",\"median_ms\":{},\"min_ms\":{},\"max_ms\":{},\"error\":{},\"label\":\"{}\",\"glemu_vs_llvmpipe_within2_pct\":{},\"frames_ms\":[{}]}}",
            esc(&c.scene),
            c.size,
            c.height,
            c.variant.key,
            c.variant.threads.map_or("null".into(), |t| t.to_string()),
            esc(&c.renderer),
            num(med),
            num(min),
            num(max),
            c.error.as_ref().map_or("null".into(), |e| format!("\"{}\"", esc(e))),
            esc(c.variant.label),
            within2,
            frames.join(",")
        ));
    }
    let json = format!(
        "{{\n  \"kind\":\"frames\",\"name\":\"{}\",\"rounds\":{},\"frames_per_round\":{},\"warmup_per_round\":{},\n  \"results\":[\n{}\n  ]\n}}\n",
        esc(&opts.name),
        opts.rounds,
        opts.frames,
        opts.warmup,
        rows.join(",\n")
    );
    std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let path = dir.join(format!("{}.json", opts.name));
    std::fs::write(&path, json).map_err(|e| format!("{}: {e}", path.display()))?;
    Ok(path)
}
