//! Draws the chart with plotters: one panel per family, x = time (log), y = RMSE against the
//! truth (log); a colour per series, a marker per implementation (● glemu, ▲ llvmpipe,
//! ✕ softpipe), lines joining a series' settings in parameter order (thick for glemu, thin
//! for Mesa), the Pareto front over all implementations as a dashed black line with rings.
//! Text goes through ab_glyph with a TrueType font read at run time (`FONT`), so neither
//! fontconfig nor freetype is needed to build.

use super::{pareto, Family, Point};
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::FontStyle;
use std::path::Path;

/// Debian's fonts-dejavu-core.
pub const FONT: &str = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

const PALETTE: [RGBColor; 12] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(127, 127, 127),
    RGBColor(188, 189, 34),
    RGBColor(23, 190, 207),
    RGBColor(0, 0, 128),
    RGBColor(128, 0, 0),
];

/// Registers the font once per process.
pub fn load_font() -> Result<(), String> {
    static DONE: std::sync::OnceLock<Result<(), String>> = std::sync::OnceLock::new();
    DONE.get_or_init(|| {
        let bytes = std::fs::read(FONT).map_err(|e| format!("{FONT}: {e} (apt-get install fonts-dejavu-core)"))?;
        let bytes: &'static [u8] = Box::leak(bytes.into_boxed_slice());
        plotters::style::register_font("sans-serif", FontStyle::Normal, bytes).map_err(|_| format!("{FONT}: not a usable font"))
    })
    .clone()
}

const Y_FLOOR: f64 = 1e-4;

fn panel<DB: DrawingBackend>(area: &DrawingArea<DB, Shift>, fam: Family, pts: &[&Point]) -> Result<(), String> {
    let err = |e: DrawingAreaErrorKind<DB::ErrorType>| format!("{e:?}");
    let y = |p: &Point| p.err.rmse.max(Y_FLOOR);
    let (mut x0, mut x1, mut y0, mut y1) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
    for p in pts {
        (x0, x1, y0, y1) = (x0.min(p.ms), x1.max(p.ms), y0.min(y(p)), y1.max(y(p)));
    }
    if pts.is_empty() {
        (x0, x1, y0, y1) = (0.1, 10.0, 1e-3, 1e-1);
    }
    let (x0, x1, y0, y1) = (x0.max(1e-3) / 1.5, x1.max(1e-3) * 1.5, y0 / 1.5, y1 * 1.5);
    let mut chart = ChartBuilder::on(area)
        .caption(fam.title(), ("sans-serif", 22))
        .margin(14)
        .x_label_area_size(44)
        .y_label_area_size(64)
        .build_cartesian_2d((x0..x1).log_scale(), (y0..y1).log_scale())
        .map_err(err)?;
    chart
        .configure_mesh()
        .x_desc(fam.time_label())
        .y_desc("RMSE vs truth (linear 0–1, log)")
        .label_style(("sans-serif", 13))
        .axis_desc_style(("sans-serif", 15))
        .draw()
        .map_err(err)?;

    let mut series: Vec<&str> = Vec::new();
    for p in pts {
        if !series.contains(&p.series.as_str()) {
            series.push(&p.series);
        }
    }
    for (k, s) in series.iter().enumerate() {
        let colour = PALETTE[k % PALETTE.len()];
        for imp in ["glemu", "llvmpipe", "softpipe"] {
            let mut line: Vec<&Point> = pts.iter().copied().filter(|p| p.series == *s && p.imp == imp).collect();
            if line.is_empty() {
                continue;
            }
            line.sort_by_key(|p| p.param);
            let xy: Vec<(f64, f64)> = line.iter().map(|p| (p.ms, y(p))).collect();
            let style = if imp == "glemu" { colour.stroke_width(2) } else { colour.mix(0.6).stroke_width(1) };
            let drawn = chart.draw_series(LineSeries::new(xy.clone(), style)).map_err(err)?;
            if imp == "glemu" || !pts.iter().any(|p| p.series == *s && p.imp == "glemu") {
                let label = s.to_string();
                drawn.label(label).legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], colour.stroke_width(2)));
            }
            match imp {
                "glemu" => chart.draw_series(xy.iter().map(|&c| Circle::new(c, 4, colour.filled()))).map_err(err)?,
                "llvmpipe" => chart.draw_series(xy.iter().map(|&c| TriangleMarker::new(c, 5, colour.stroke_width(1)))).map_err(err)?,
                _ => chart.draw_series(xy.iter().map(|&c| Cross::new(c, 4, colour.stroke_width(1)))).map_err(err)?,
            };
        }
    }
    let xy: Vec<(f64, f64)> = pts.iter().map(|p| (p.ms, y(p))).collect();
    let front: Vec<(f64, f64)> = pareto::front(&xy).into_iter().map(|i| xy[i]).collect();
    chart.draw_series(DashedLineSeries::new(front.clone(), 6, 4, BLACK.stroke_width(1))).map_err(err)?;
    chart.draw_series(front.iter().map(|&c| Circle::new(c, 8, BLACK.stroke_width(1)))).map_err(err)?;
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperRight)
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .label_font(("sans-serif", 12))
        .draw()
        .map_err(err)?;
    Ok(())
}

fn draw<DB: DrawingBackend>(root: DrawingArea<DB, Shift>, points: &[Point]) -> Result<(), String> {
    let err = |e: DrawingAreaErrorKind<DB::ErrorType>| format!("{e:?}");
    root.fill(&WHITE).map_err(err)?;
    let (title, body) = root.split_vertically(46);
    title
        .titled(
            "glemu: speed against accuracy — ● glemu  ▲ llvmpipe  ✕ softpipe  (dashed, ringed: Pareto front)",
            ("sans-serif", 22),
        )
        .map_err(err)?;
    let areas = body.split_evenly((2, 2));
    for (area, fam) in areas.iter().zip(Family::ALL) {
        let pts: Vec<&Point> = points.iter().filter(|p| p.family == fam).collect();
        panel(area, fam, &pts)?;
    }
    root.present().map_err(err)
}

pub const SIZE: (u32, u32) = (1800, 1400);

/// Writes the chart as PNG and SVG.
pub fn write(points: &[Point], png: &Path, svg: &Path) -> Result<(), String> {
    load_font()?;
    draw(BitMapBackend::new(png, SIZE).into_drawing_area(), points)?;
    draw(SVGBackend::new(svg, SIZE).into_drawing_area(), points)
}
