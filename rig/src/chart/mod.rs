//! The speed-against-accuracy chart (`glemu-chart`): every setting of four families rendered
//! through glemu, llvmpipe and softpipe, timed, and scored against a ground truth computed
//! without the GL pipeline; x = milliseconds per frame, y = error; the Pareto front marked.
//!
//! Families (one module each, with its truth):
//! - `aa`: accumulation antialiasing of a flat 2D test card, 1…66 passes, four jitter
//!   patterns (`jitter`); truth = 1024-sample box-filtered coverage;
//! - `env`: a mirror sphere through a cube map (seamless off/on), a sphere map or a dual
//!   paraboloid, sizes 16…1024, NEAREST / LINEAR / LINEAR_MIPMAP_LINEAR; truth = the analytic
//!   environment looked up with the exact per-pixel reflection vector;
//! - tessellation (`env` again): the same sphere at 8…128 slices through a 512² cube map and
//!   sphere map, LINEAR — the cost of per-vertex texgen against the per-pixel truth;
//! - `irr`: irradiance maps, brute force against SH9 (CPU only: GL cannot express them, so no
//!   Mesa points); truth = the brute-force integral over a finer source.
//!
//! `metrics` gives RMSE, max and a perceptual error; `pareto` the front; `plot` draws it.

pub mod aa;
pub mod env;
pub mod irr;
pub mod jitter;
pub mod metrics;
pub mod pareto;
pub mod plot;

use metrics::Errors;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Family {
    Aa,
    Env,
    Tess,
    Irradiance,
}

impl Family {
    pub const ALL: [Family; 4] = [Family::Aa, Family::Env, Family::Tess, Family::Irradiance];

    pub fn key(self) -> &'static str {
        match self {
            Family::Aa => "aa",
            Family::Env => "env",
            Family::Tess => "tess",
            Family::Irradiance => "irradiance",
        }
    }

    pub fn title(self) -> &'static str {
        match self {
            Family::Aa => "Accumulation antialiasing (passes 1…66)",
            Family::Env => "Environment maps (sizes 16…1024)",
            Family::Tess => "Per-vertex texgen vs per-pixel truth (slices)",
            Family::Irradiance => "Irradiance: brute force vs SH9 (source size)",
        }
    }

    /// What the x axis times for this family.
    pub fn time_label(self) -> &'static str {
        match self {
            Family::Irradiance => "ms to compute the map (log)",
            _ => "ms per frame (log)",
        }
    }
}

/// One measured setting.
#[derive(Clone, Debug)]
pub struct Point {
    pub family: Family,
    /// The line it belongs to (pattern, map + filter, method).
    pub series: String,
    /// The parameter along the line (passes, map size, slices, source size).
    pub param: u32,
    /// The scene rendered (`chart_aa:r2:16`, …), or the computation for irradiance.
    pub setting: String,
    /// `glemu`, `llvmpipe` or `softpipe`.
    pub imp: String,
    /// Median milliseconds per frame (or per map).
    pub ms: f64,
    pub min_ms: f64,
    pub max_ms: f64,
    pub err: Errors,
}


/// All points as a JSON array.
pub fn to_json(points: &[Point]) -> String {
    let rows: Vec<String> = points
        .iter()
        .map(|p| {
            format!(
                "{{\"family\":{},\"series\":{},\"param\":{},\"setting\":{},\"impl\":{},\"ms\":{:.4},\"min_ms\":{:.4},\"max_ms\":{:.4},\"rmse\":{:.6},\"max_err\":{:.6},\"perceptual\":{:.6},\"pixels\":{}}}",
                crate::json::string(p.family.key()),
                crate::json::string(&p.series),
                p.param,
                crate::json::string(&p.setting),
                crate::json::string(&p.imp),
                p.ms,
                p.min_ms,
                p.max_ms,
                p.err.rmse,
                p.err.max,
                p.err.perceptual,
                p.err.pixels
            )
        })
        .collect();
    format!("[\n{}\n]\n", rows.join(",\n"))
}

/// The Markdown summary: per family its Pareto front, and how glemu's points stand against
/// each Mesa implementation's (dominance, and the speed ratio at an equal error budget).
pub fn to_markdown(points: &[Point]) -> String {
    let mut md = String::new();
    for fam in Family::ALL {
        let pts: Vec<&Point> = points.iter().filter(|p| p.family == fam).collect();
        if pts.is_empty() {
            continue;
        }
        md.push_str(&format!("### {}\n\nPareto front (RMSE against the truth, fastest first):\n\n", fam.title()));
        md.push_str("| setting | implementation | ms (median) | RMSE | max | 1 − SSIM |\n|---|---|---|---|---|---|\n");
        let xy: Vec<(f64, f64)> = pts.iter().map(|p| (p.ms, p.err.rmse)).collect();
        for i in pareto::front(&xy) {
            let p = pts[i];
            md.push_str(&format!(
                "| {} {} | {} | {:.3} | {:.5} | {:.4} | {:.5} |\n",
                p.series, p.param, p.imp, p.ms, p.err.rmse, p.err.max, p.err.perceptual
            ));
        }
        let glemu: Vec<&Point> = pts.iter().copied().filter(|p| p.imp == "glemu").collect();
        for mesa in ["llvmpipe", "softpipe"] {
            let theirs: Vec<&Point> = pts.iter().copied().filter(|p| p.imp == mesa).collect();
            if theirs.is_empty() || glemu.is_empty() {
                continue;
            }
            // For each Mesa point: the fastest glemu point at least as accurate.
            let mut dominated = 0;
            let mut ratios = Vec::new();
            for m in &theirs {
                let best = glemu.iter().filter(|g| g.err.rmse <= m.err.rmse).map(|g| g.ms).fold(f64::INFINITY, f64::min);
                if best.is_finite() {
                    ratios.push(m.ms / best);
                    if best <= m.ms {
                        dominated += 1;
                    }
                }
            }
            ratios.sort_by(f64::total_cmp);
            let median = ratios.get(ratios.len() / 2).copied();
            md.push_str(&format!(
                "\nAgainst {mesa}: {dominated} of {} {mesa} points are dominated by a glemu point (as fast or faster and at least as accurate); for {} of them some glemu setting is at least as accurate, and at the same error budget glemu is {} faster (median of {mesa} ms / fastest glemu ms; min {}, max {}).\n",
                theirs.len(),
                ratios.len(),
                median.map_or("—".into(), |m| format!("{m:.2}×")),
                ratios.first().map_or("—".into(), |m| format!("{m:.2}×")),
                ratios.last().map_or("—".into(), |m| format!("{m:.2}×")),
            ));
        }
        md.push('\n');
    }
    md
}
