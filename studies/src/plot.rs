//! PNG line plots (plotters, bitmap backend). Text needs a TrueType font: DejaVu Sans from the
//! system (Debian: fonts-dejavu-core), or the file named by SPINDRIFT_FONT.

use plotters::prelude::*;
use std::path::Path;
use std::sync::OnceLock;

const FONT_PATHS: &[&str] = &[
    "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
    "/usr/share/fonts/dejavu/DejaVuSans.ttf",
    "/usr/share/fonts/TTF/DejaVuSans.ttf",
];

fn register_font() -> Result<(), String> {
    static DONE: OnceLock<Result<(), String>> = OnceLock::new();
    DONE.get_or_init(|| {
        let env = std::env::var("SPINDRIFT_FONT").ok();
        let candidates = env.iter().map(String::as_str).chain(FONT_PATHS.iter().copied());
        for p in candidates {
            if let Ok(bytes) = std::fs::read(p) {
                let bytes: &'static [u8] = Box::leak(bytes.into_boxed_slice());
                return plotters::style::register_font("sans-serif", FontStyle::Normal, bytes)
                    .map_err(|_| format!("font {p} is not a usable TrueType font"));
            }
        }
        Err("no TrueType font found for plot labels: install fonts-dejavu-core or set SPINDRIFT_FONT".into())
    })
    .clone()
}

pub struct Series<'a> {
    pub label: &'a str,
    pub points: &'a [(f64, f64)],
    /// Draw as dots (measurements) instead of a line.
    pub dots: bool,
}

impl<'a> Series<'a> {
    /// A curve (theory, or a dense record).
    pub fn line(label: &'a str, points: &'a [(f64, f64)]) -> Self {
        Series {
            label,
            points,
            dots: false,
        }
    }

    /// Dots (measurements, or a few runs).
    pub fn dots(label: &'a str, points: &'a [(f64, f64)]) -> Self {
        Series {
            label,
            points,
            dots: true,
        }
    }
}

const COLOURS: [RGBColor; 6] = [
    RGBColor(0, 0, 0),
    RGBColor(214, 39, 40),
    RGBColor(31, 119, 180),
    RGBColor(44, 160, 44),
    RGBColor(148, 103, 189),
    RGBColor(255, 127, 14),
];

/// One chart with several series, written as a PNG.
pub fn lines(
    path: &Path,
    title: &str,
    xlabel: &str,
    ylabel: &str,
    series: &[Series],
) -> Result<(), String> {
    register_font()?;
    let all = series.iter().flat_map(|s| s.points.iter());
    let (mut x0, mut x1, mut y0, mut y1) = (
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::INFINITY,
        f64::NEG_INFINITY,
    );
    for &(x, y) in all {
        if x.is_finite() && y.is_finite() {
            x0 = x0.min(x);
            x1 = x1.max(x);
            y0 = y0.min(y);
            y1 = y1.max(y);
        }
    }
    if x1.partial_cmp(&x0) != Some(std::cmp::Ordering::Greater) {
        x1 = x0 + 1.0;
    }
    if y1.partial_cmp(&y0) != Some(std::cmp::Ordering::Greater) {
        y1 = y0 + 1.0;
    }
    let pad = 0.05 * (y1 - y0);
    // Dots at the ends of the x range would sit on the axes.
    let xpad = if series.iter().any(|s| s.dots) {
        0.05 * (x1 - x0)
    } else {
        0.0
    };
    let corner = emptiest_corner(series, (x0, x1), (y0, y1));
    let (x0, x1) = (x0 - xpad, x1 + xpad);
    let e = |e: &dyn std::fmt::Display| format!("plot {}: {e}", path.display());
    let root = BitMapBackend::new(path, (1000, 600)).into_drawing_area();
    root.fill(&WHITE).map_err(|x| e(&x))?;
    let mut chart = ChartBuilder::on(&root)
        .caption(title, ("sans-serif", 22))
        .margin(12)
        .x_label_area_size(45)
        .y_label_area_size(70)
        .build_cartesian_2d(x0..x1, (y0 - pad)..(y1 + pad))
        .map_err(|x| e(&x))?;
    chart
        .configure_mesh()
        .x_desc(xlabel)
        .y_desc(ylabel)
        .label_style(("sans-serif", 15))
        .draw()
        .map_err(|x| e(&x))?;
    for (i, s) in series.iter().enumerate() {
        let c = COLOURS[i % COLOURS.len()];
        let pts = s
            .points
            .iter()
            .copied()
            .filter(|p| p.0.is_finite() && p.1.is_finite());
        if s.dots {
            chart
                .draw_series(pts.map(|p| Circle::new(p, 3, c.filled())))
                .map_err(|x| e(&x))?
                .label(s.label)
                .legend(move |(x, y)| Circle::new((x + 10, y), 3, c.filled()));
        } else {
            chart
                .draw_series(LineSeries::new(pts, c.stroke_width(2)))
                .map_err(|x| e(&x))?
                .label(s.label)
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(2))
                });
        }
    }
    chart
        .configure_series_labels()
        .position(corner)
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .label_font(("sans-serif", 15))
        .draw()
        .map_err(|x| e(&x))?;
    root.present().map_err(|x| e(&x))?;
    Ok(())
}

/// The chart corner holding the fewest points, for the legend: a fixed corner hides data on
/// some chart or other (a peak, a dot).
fn emptiest_corner(
    series: &[Series],
    (x0, x1): (f64, f64),
    (y0, y1): (f64, f64),
) -> SeriesLabelPosition {
    let mut count = [0usize; 4];
    for &(x, y) in series.iter().flat_map(|s| s.points.iter()) {
        let (u, v) = ((x - x0) / (x1 - x0), (y - y0) / (y1 - y0));
        // The legend covers about the outer 40% of the width and 30% of the height.
        let (left, right, top, bottom) = (u < 0.4, u > 0.6, v > 0.7, v < 0.3);
        for (k, hit) in [left && top, right && top, left && bottom, right && bottom]
            .into_iter()
            .enumerate()
        {
            count[k] += hit as usize;
        }
    }
    match (0..4).min_by_key(|&k| count[k]) {
        Some(0) => SeriesLabelPosition::UpperLeft,
        Some(2) => SeriesLabelPosition::LowerLeft,
        Some(3) => SeriesLabelPosition::LowerRight,
        _ => SeriesLabelPosition::UpperRight,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A rising series leaves the upper-left and lower-right corners empty; the legend
    /// takes the first of those in the order tried.
    #[test]
    fn legend_goes_where_no_points_are() {
        let pts: Vec<(f64, f64)> = (0..=100).map(|i| (i as f64, i as f64)).collect();
        let s = [Series::dots("rising", &pts)];
        let c = emptiest_corner(&s, (0.0, 100.0), (0.0, 100.0));
        assert!(matches!(c, SeriesLabelPosition::UpperLeft), "{c:?}");
        let falling: Vec<(f64, f64)> = pts.iter().map(|p| (p.0, 100.0 - p.1)).collect();
        let s = [Series::line("falling", &falling)];
        let c = emptiest_corner(&s, (0.0, 100.0), (0.0, 100.0));
        assert!(matches!(c, SeriesLabelPosition::UpperRight), "{c:?}");
    }
}
