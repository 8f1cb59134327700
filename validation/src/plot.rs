//! SVG plots (plotters' SVG backend). Axes carry units; log axes where the physics is
//! a power law (the HDC).

use plotters::prelude::*;

/// One named series of (x, y) points.
#[derive(Debug, Clone)]
pub struct Series {
    pub name: String,
    pub points: Vec<(f64, f64)>,
    /// Draw markers instead of a line.
    pub markers: bool,
}

/// Axis scaling.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Scale {
    Linear,
    Log,
}

fn range(v: impl Iterator<Item = f64>, scale: Scale) -> (f64, f64) {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for x in v.filter(|x| x.is_finite() && (scale == Scale::Linear || *x > 0.0)) {
        lo = lo.min(x);
        hi = hi.max(x);
    }
    if !lo.is_finite() {
        return (0.0, 1.0);
    }
    match scale {
        Scale::Log => (lo / 1.2, hi * 1.2),
        Scale::Linear => {
            let pad = if hi > lo {
                0.05 * (hi - lo)
            } else {
                0.5 * lo.abs().max(1.0)
            };
            (lo - pad, hi + pad)
        }
    }
}

const COLORS: [RGBColor; 6] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(148, 103, 189),
    RGBColor(255, 127, 14),
    RGBColor(23, 190, 207),
];

/// The corner of the plot whose box (the outer 35 % of the width, 25 % of the height) holds
/// the fewest data points, for the legend — a fixed corner hid the first point of a falling
/// curve (Fig. 3.13a). Ties keep the order upper left, upper right, lower right, lower left.
fn legend_corner(
    series: &[Series],
    (x0, x1, xs): (f64, f64, Scale),
    (y0, y1, ys): (f64, f64, Scale),
) -> SeriesLabelPosition {
    let unit = |v: f64, lo: f64, hi: f64, s: Scale| match s {
        Scale::Log => (v.ln() - lo.ln()) / (hi.ln() - lo.ln()),
        Scale::Linear => (v - lo) / (hi - lo),
    };
    let pts: Vec<(f64, f64)> = series
        .iter()
        .flat_map(|s| s.points.iter())
        .filter(|p| p.0.is_finite() && p.1.is_finite())
        .map(|p| (unit(p.0, x0, x1, xs), unit(p.1, y0, y1, ys)))
        .collect();
    let corners = [
        (SeriesLabelPosition::UpperLeft, false, true),
        (SeriesLabelPosition::UpperRight, true, true),
        (SeriesLabelPosition::LowerRight, true, false),
        (SeriesLabelPosition::LowerLeft, false, false),
    ];
    let count = |right: bool, upper: bool| {
        pts.iter()
            .filter(|(u, v)| {
                (if right { *u >= 0.65 } else { *u <= 0.35 })
                    && (if upper { *v >= 0.75 } else { *v <= 0.25 })
            })
            .count()
    };
    corners
        .into_iter()
        .min_by_key(|&(_, right, upper)| count(right, upper))
        .map(|(pos, _, _)| pos)
        .expect("four corners")
}

/// Render a plot to SVG text.
pub fn svg(
    title: &str,
    x_label: &str,
    y_label: &str,
    series: &[Series],
    xs: Scale,
    ys: Scale,
) -> String {
    let mut out = String::new();
    {
        let root = SVGBackend::with_string(&mut out, (720, 480)).into_drawing_area();
        root.fill(&WHITE).ok();
        let (x0, x1) = range(series.iter().flat_map(|s| s.points.iter().map(|p| p.0)), xs);
        let (y0, y1) = range(series.iter().flat_map(|s| s.points.iter().map(|p| p.1)), ys);
        let mut b = ChartBuilder::on(&root);
        b.caption(title, ("sans-serif", 18))
            .margin(12)
            .x_label_area_size(44)
            .y_label_area_size(70);
        macro_rules! draw {
            ($chart:expr) => {{
                let mut chart = $chart;
                chart
                    .configure_mesh()
                    .x_desc(x_label)
                    .y_desc(y_label)
                    .draw()
                    .ok();
                for (i, s) in series.iter().enumerate() {
                    let c = COLORS[i % COLORS.len()];
                    let pts: Vec<(f64, f64)> = s
                        .points
                        .iter()
                        .copied()
                        .filter(|p| p.0.is_finite() && p.1.is_finite())
                        .collect();
                    if s.markers {
                        chart
                            .draw_series(pts.iter().map(|&p| Circle::new(p, 3, c.filled())))
                            .map(|a| {
                                a.label(s.name.clone())
                                    .legend(move |(x, y)| Circle::new((x + 10, y), 3, c.filled()))
                            })
                            .ok();
                    } else {
                        chart
                            .draw_series(LineSeries::new(pts, c.stroke_width(2)))
                            .map(|a| {
                                a.label(s.name.clone()).legend(move |(x, y)| {
                                    PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(2))
                                })
                            })
                            .ok();
                    }
                }
                let pos = legend_corner(series, (x0, x1, xs), (y0, y1, ys));
                chart
                    .configure_series_labels()
                    .position(pos)
                    .border_style(BLACK)
                    .background_style(WHITE.mix(0.8))
                    .draw()
                    .ok();
            }};
        }
        match (xs, ys) {
            (Scale::Log, Scale::Log) => draw!(b
                .build_cartesian_2d((x0..x1).log_scale(), (y0..y1).log_scale())
                .expect("ranges")),
            (Scale::Log, Scale::Linear) => draw!(b
                .build_cartesian_2d((x0..x1).log_scale(), y0..y1)
                .expect("ranges")),
            (Scale::Linear, Scale::Log) => draw!(b
                .build_cartesian_2d(x0..x1, (y0..y1).log_scale())
                .expect("ranges")),
            (Scale::Linear, Scale::Linear) => {
                draw!(b.build_cartesian_2d(x0..x1, y0..y1).expect("ranges"))
            }
        }
        root.present().ok();
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The legend avoids the data: a falling curve starts in the upper left, so the legend
    /// goes to the upper right; a rising one keeps the upper left; a curve filling both upper
    /// corners sends it down.
    #[test]
    fn legend_takes_the_emptiest_corner() {
        let series = |points: Vec<(f64, f64)>| {
            vec![Series {
                name: "s".into(),
                points,
                markers: true,
            }]
        };
        let corner = |pts: Vec<(f64, f64)>| {
            let s = series(pts);
            let x = range(s[0].points.iter().map(|p| p.0), Scale::Linear);
            let y = range(s[0].points.iter().map(|p| p.1), Scale::Linear);
            legend_corner(&s, (x.0, x.1, Scale::Linear), (y.0, y.1, Scale::Linear))
        };
        let falling: Vec<(f64, f64)> = (0..10).map(|i| (i as f64, 10.0 - i as f64)).collect();
        let rising: Vec<(f64, f64)> = (0..10).map(|i| (i as f64, i as f64)).collect();
        let arch = vec![
            (0.0, 10.0),
            (1.0, 10.0),
            (5.0, 0.0),
            (9.0, 10.0),
            (10.0, 10.0),
        ];
        assert!(matches!(corner(falling), SeriesLabelPosition::UpperRight));
        assert!(matches!(corner(rising), SeriesLabelPosition::UpperLeft));
        assert!(matches!(corner(arch), SeriesLabelPosition::LowerRight));
    }

    #[test]
    fn renders_text_and_paths() {
        let s = svg(
            "HDC",
            "lambda (mm)",
            "C_z (mm^2)",
            &[Series {
                name: "data".into(),
                points: vec![(0.1, 1e-3), (1.0, 1e-2), (10.0, 0.05)],
                markers: true,
            }],
            Scale::Log,
            Scale::Log,
        );
        assert!(s.starts_with("<svg") && s.contains("lambda (mm)") && s.contains("<circle"));
    }
}
