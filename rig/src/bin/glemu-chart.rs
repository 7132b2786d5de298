//! glemu-chart: the speed-against-accuracy chart of issue 5.
//!
//! usage: glemu-chart [--quick] [--out DIR] [--impls glemu,llvmpipe,softpipe]
//!                    [--families aa,env,tess,irradiance]
//!
//! Every setting of the four families (`glemu_rig::chart`) is rendered through each
//! implementation in a child `glemu-render` (1 warm-up and 5 timed frames; the order of the
//! implementations rotates from setting to setting so drift of the shared machine hits all
//! alike; llvmpipe with LP_NUM_THREADS=2), its GL_RENDERER checked, its last frame scored
//! against the family's ground truth. Irradiance maps are computed in this process. Writes
//! DIR/chart.png, chart.svg, chart.json (every point), chart.md (Pareto fronts and the
//! glemu-vs-Mesa summary) and the truth pictures; DIR defaults to target/chart/. Progress on
//! stderr. Full run: 256² frames; --quick: 64² and a few settings (what the tests run).
//!
//! Build first: cargo build --release -p glemu-osmesa -p glemu-rig

use glemu_rig::chart::{self, aa, env, irr, jitter::Pattern, metrics, Family, Point};
use glemu_rig::impls::{self, Impl, RenderJob};
use std::path::PathBuf;
use std::time::Instant;

struct Opts {
    quick: bool,
    out: Option<PathBuf>,
    impls: Vec<Impl>,
    families: Vec<Family>,
}

fn parse() -> Result<Opts, String> {
    let mut o = Opts { quick: false, out: None, impls: Impl::ALL.to_vec(), families: Family::ALL.to_vec() };
    let mut it = std::env::args().skip(1);
    while let Some(a) = it.next() {
        match a.as_str() {
            "--quick" => o.quick = true,
            "--out" => o.out = Some(it.next().ok_or("--out DIR")?.into()),
            "--impls" => {
                o.impls = it
                    .next()
                    .ok_or("--impls LIST")?
                    .split(',')
                    .map(|s| Impl::parse(s).ok_or(format!("unknown implementation {s}")))
                    .collect::<Result<_, _>>()?
            }
            "--families" => {
                o.families = it
                    .next()
                    .ok_or("--families LIST")?
                    .split(',')
                    .map(|s| Family::ALL.into_iter().find(|f| f.key() == s).ok_or(format!("unknown family {s}")))
                    .collect::<Result<_, _>>()?
            }
            "-h" | "--help" => {
                println!("usage: glemu-chart [--quick] [--out DIR] [--impls glemu,llvmpipe,softpipe] [--families aa,env,tess,irradiance]");
                std::process::exit(0);
            }
            other => return Err(format!("unknown argument {other}")),
        }
    }
    Ok(o)
}

/// One GL setting to render: family, series, parameter, scene name.
struct Setting {
    family: Family,
    series: String,
    param: u32,
    scene: String,
}

fn settings(o: &Opts) -> Vec<Setting> {
    let mut v = Vec::new();
    let want = |f: Family| o.families.contains(&f);
    if want(Family::Aa) {
        let counts: &[usize] = if o.quick { &[1, 4, 16] } else { &[1, 2, 3, 4, 6, 8, 9, 12, 16, 24, 25, 32, 36, 48, 49, 64, 66] };
        let patterns: &[Pattern] = if o.quick { &[Pattern::Grid, Pattern::R2] } else { &Pattern::ALL };
        for &p in patterns {
            for &n in counts.iter().filter(|&&n| p.supports(n)) {
                v.push(Setting { family: Family::Aa, series: format!("{} jitter", p.name()), param: n as u32, scene: format!("chart_aa:{}:{n}", p.name()) });
            }
        }
    }
    if want(Family::Env) {
        use env::{Filter as F, MapKind as M};
        let sizes: &[u32] = if o.quick { &[16, 64] } else { &[16, 32, 64, 128, 256, 512, 1024] };
        let combos: Vec<(M, F)> = if o.quick {
            vec![(M::Cube, F::Linear), (M::CubeSeamless, F::Linear), (M::Sphere, F::Linear), (M::Paraboloid, F::Linear)]
        } else {
            vec![
                (M::Cube, F::Nearest),
                (M::Cube, F::Linear),
                (M::Cube, F::Mipmap),
                (M::CubeSeamless, F::Linear),
                (M::CubeSeamless, F::Mipmap),
                (M::Sphere, F::Nearest),
                (M::Sphere, F::Linear),
                (M::Sphere, F::Mipmap),
                (M::Paraboloid, F::Nearest),
                (M::Paraboloid, F::Linear),
                (M::Paraboloid, F::Mipmap),
            ]
        };
        for (m, f) in combos {
            for &s in sizes {
                v.push(Setting {
                    family: Family::Env,
                    series: format!("{} {}", m.label(), f.label()),
                    param: s,
                    scene: format!("chart_env:{}:{s}:{}:{ENV_SLICES}", m.name(), f.name()),
                });
            }
        }
    }
    if want(Family::Tess) {
        let slices: &[u32] = if o.quick { &[8, 32] } else { &[8, 12, 16, 24, 32, 48, 64, 96, 128] };
        let maps: &[env::MapKind] = if o.quick { &[env::MapKind::Cube] } else { &[env::MapKind::Cube, env::MapKind::Sphere] };
        for &m in maps {
            for &n in slices {
                v.push(Setting {
                    family: Family::Tess,
                    series: format!("{} 512² LINEAR", m.label()),
                    param: n,
                    scene: format!("chart_env:{}:512:linear:{n}", m.name()),
                });
            }
        }
    }
    v
}

/// The sphere's tessellation in the map family: fine enough that per-vertex texgen costs
/// little next to the maps' own error (the tessellation family measures that part).
const ENV_SLICES: u32 = 64;

fn median_min_max(v: &[f64]) -> (f64, f64, f64) {
    let mut s = v.to_vec();
    s.sort_by(f64::total_cmp);
    (s[s.len() / 2], s[0], s[s.len() - 1])
}

fn run() -> Result<(), String> {
    let o = parse()?;
    let exe = std::env::current_exe().map_err(|e| e.to_string())?;
    let render_bin = exe.with_file_name("glemu-render");
    let out = o.out.clone().unwrap_or_else(|| impls::target_dir(&exe).join("chart"));
    std::fs::create_dir_all(out.join("frames")).map_err(|e| format!("{}: {e}", out.display()))?;
    let size: u32 = if o.quick { 64 } else { 256 };
    let t_start = Instant::now();

    eprintln!("glemu-chart: truths at {size}² …");
    let aa_truth = metrics::Truth::from_bottom_up(size, size, aa::truth(size, size, aa::TRUTH_SIDE), None);
    // The truth's own error, estimated: the RMSE between half and full sample density.
    let coarse = aa::truth(size, size, aa::TRUTH_SIDE / 2);
    let truth_err = {
        let fine = aa::truth(size, size, aa::TRUTH_SIDE);
        let sum: f64 = fine.iter().zip(&coarse).flat_map(|(a, b)| (0..3).map(move |k| (a[k] as f64 - b[k] as f64).powi(2))).sum();
        (sum / (3 * fine.len()) as f64).sqrt()
    };
    eprintln!("glemu-chart: antialiasing truth {0}² samples per pixel; RMSE({1}², {0}²) = {truth_err:.6}", aa::TRUTH_SIDE, aa::TRUTH_SIDE / 2);
    let (env_rgb, env_mask) = env::truth(size, size);
    let env_truth = metrics::Truth::from_bottom_up(size, size, env_rgb, Some(env_mask));
    aa_truth.picture().save(&out.join("truth-aa.png"))?;
    env_truth.picture().save(&out.join("truth-env.png"))?;

    let list = settings(&o);
    let total = list.len() * o.impls.len();
    let mut points: Vec<Point> = Vec::new();
    let mut failures = Vec::new();
    let mut done = 0;
    for (k, s) in list.iter().enumerate() {
        let truth = if s.family == Family::Aa { &aa_truth } else { &env_truth };
        for r in 0..o.impls.len() {
            let imp = o.impls[(k + r) % o.impls.len()];
            done += 1;
            let file = out.join("frames").join(format!("{}-{}.png", s.scene.replace(':', "_"), imp.name()));
            let mut job = RenderJob::new(&s.scene, size, size, file);
            job.frames = Some((5, 1));
            job.accum_bits = if s.family == Family::Aa { 16 } else { 0 };
            job.lp_threads = (imp == Impl::Llvmpipe).then_some(2);
            let got = impls::render(imp, &render_bin, &job).and_then(|r| {
                if !r.renderer.contains(imp.renderer_tag()) {
                    return Err(format!("GL_RENDERER {:?} does not name {}", r.renderer, imp.name()));
                }
                if imp != Impl::Glemu && r.renderer.contains("glemu") {
                    return Err(format!("GL_RENDERER {:?}: glemu loaded in place of Mesa", r.renderer));
                }
                if r.frames_ms.is_empty() {
                    return Err("no frame times".into());
                }
                let err = metrics::errors(&r.picture, truth)?;
                Ok((r, err))
            });
            match got {
                Ok((r, err)) => {
                    let (ms, min_ms, max_ms) = median_min_max(&r.frames_ms);
                    eprintln!(
                        "[{done}/{total}] {} {:<8} {:>9.3} ms  RMSE {:.5}  max {:.3}  1-SSIM {:.4}",
                        s.scene, imp.name(), ms, err.rmse, err.max, err.perceptual
                    );
                    points.push(Point { family: s.family, series: s.series.clone(), param: s.param, setting: s.scene.clone(), imp: imp.name().into(), ms, min_ms, max_ms, err });
                }
                Err(e) => {
                    eprintln!("[{done}/{total}] {} {}: FAILED: {e}", s.scene, imp.name());
                    failures.push(format!("{} {}: {e}", s.scene, imp.name()));
                }
            }
        }
    }

    if o.families.contains(&Family::Irradiance) {
        let (sources, truth_src): (&[u32], u32) = if o.quick { (&[4, 8], 16) } else { (&[4, 8, 16, 32, 64], 128) };
        let pts = irr::sweep(sources, truth_src, &mut |i, n, what| eprintln!("[irradiance {i}/{n}] {what}"))?;
        for p in pts {
            eprintln!("  {} from {}²: {:.3} ms  RMSE {:.5}  max {:.4}", p.method.label(), p.source, p.ms, p.err.rmse, p.err.max);
            points.push(Point {
                family: Family::Irradiance,
                series: p.method.label().into(),
                param: p.source,
                setting: format!("{} from a {}² source, {}² out", p.method.label(), p.source, irr::OUT),
                imp: "glemu".into(),
                ms: p.ms,
                min_ms: p.ms,
                max_ms: p.ms,
                err: p.err,
            });
        }
    }

    let write = |name: &str, text: &str| std::fs::write(out.join(name), text).map_err(|e| format!("{name}: {e}"));
    write("chart.json", &chart::to_json(&points))?;
    let mut md = format!(
        "Measured by `glemu-chart{}` ({size}² frames; median of 5 timed frames after 1 warm-up; llvmpipe LP_NUM_THREADS=2; {} points, {:.0} s).\n\n",
        if o.quick { " --quick" } else { "" },
        points.len(),
        t_start.elapsed().as_secs_f64()
    );
    md.push_str(&format!(
        "The antialiasing truth takes {0}² stratified samples per pixel; the RMSE between the {1}² and the {0}² estimates is AA_TRUTH_RMSE {truth_err:.6} (the {0}² truth's own error is about half that).\n\n",
        aa::TRUTH_SIDE,
        aa::TRUTH_SIDE / 2
    ));
    md.push_str(&chart::to_markdown(&points));
    write("chart.md", &md)?;
    chart::plot::write(&points, &out.join("chart.png"), &out.join("chart.svg"))?;
    eprintln!("glemu-chart: {} points in {:.0} s → {}", points.len(), t_start.elapsed().as_secs_f64(), out.display());
    if !failures.is_empty() {
        return Err(format!("{} renders failed:\n{}", failures.len(), failures.join("\n")));
    }
    Ok(())
}

fn main() {
    if let Err(e) = run() {
        eprintln!("glemu-chart: {e}");
        std::process::exit(1);
    }
}
