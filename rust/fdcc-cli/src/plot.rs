//! Figures as PNG and SVG (plotters, with an embedded DejaVu Sans so no
//! system font is needed).

use std::path::Path;
use std::sync::Once;

use plotters::coord::Shift;
use plotters::prelude::*;

use crate::experiments::{Figure, Table};

const WIDTH: u32 = 1200;
const PANEL_HEIGHT: u32 = 380;
const COLORS: [RGBColor; 8] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(255, 127, 14),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(23, 190, 207),
];

pub(crate) fn register_font() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        // The font is embedded; registering it cannot fail for a valid TTF.
        let _ = plotters::style::register_font(
            "sans-serif",
            FontStyle::Normal,
            dejavu::sans::regular(),
        );
    });
}

fn draw<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    figure: &Figure,
    tables: &[(String, Table)],
) -> Result<(), String>
where
    DB::ErrorType: 'static,
{
    let err = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
    root.fill(&WHITE).map_err(err)?;
    let (title_area, body) = root.split_vertically(50);
    title_area
        .draw_text(
            &figure.title,
            &("sans-serif", 26).into_font().color(&BLACK),
            (20, 12),
        )
        .map_err(err)?;
    let areas = body.split_evenly((figure.panels.len(), 1));
    for (panel, area) in figure.panels.iter().zip(areas) {
        let curves: Vec<(Vec<(f64, f64)>, &str)> = panel
            .series
            .iter()
            .map(|(t, column, label)| {
                let table = &tables[*t].1;
                let x = table.column("t [s]");
                let y = table.column(column);
                (x.into_iter().zip(y).collect(), label.as_str())
            })
            .collect();
        let (mut x0, mut x1, mut y0, mut y1) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
        for (pts, _) in &curves {
            for (x, y) in pts {
                x0 = x0.min(*x);
                x1 = x1.max(*x);
                y0 = y0.min(*y);
                y1 = y1.max(*y);
            }
        }
        if x0.partial_cmp(&x1) != Some(std::cmp::Ordering::Less) {
            (x0, x1) = (0.0, 1.0);
        }
        let pad = ((y1 - y0) * 0.08).max(1e-3);
        let (y0, y1) = if y0 <= y1 {
            (y0 - pad, y1 + pad)
        } else {
            (-1.0, 1.0)
        };
        let mut chart = ChartBuilder::on(&area)
            .caption(&panel.title, ("sans-serif", 22))
            .margin(12)
            .x_label_area_size(45)
            .y_label_area_size(80)
            .build_cartesian_2d(x0..x1, y0..y1)
            .map_err(err)?;
        chart
            .configure_mesh()
            .x_desc("time [s]")
            .y_desc(&panel.y_label)
            .label_style(("sans-serif", 16))
            .axis_desc_style(("sans-serif", 18))
            .draw()
            .map_err(err)?;
        for (i, (pts, label)) in curves.into_iter().enumerate() {
            let color = COLORS[i % COLORS.len()];
            chart
                .draw_series(LineSeries::new(pts, color.stroke_width(2)))
                .map_err(err)?
                .label(label)
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 20, y)], color.stroke_width(3))
                });
        }
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .label_font(("sans-serif", 16))
            .position(SeriesLabelPosition::UpperRight)
            .draw()
            .map_err(err)?;
    }
    root.present().map_err(err)
}

/// Writes `<dir>/<figure.file>.png` and `.svg`; returns both paths.
pub fn write(
    dir: &Path,
    figure: &Figure,
    tables: &[(String, Table)],
) -> Result<Vec<std::path::PathBuf>, String> {
    register_font();
    let height = 50 + PANEL_HEIGHT * figure.panels.len() as u32;
    let png = dir.join(format!("{}.png", figure.file));
    let svg = dir.join(format!("{}.svg", figure.file));
    {
        let root = BitMapBackend::new(&png, (WIDTH, height)).into_drawing_area();
        draw(&root, figure, tables)?;
    }
    {
        let root = SVGBackend::new(&svg, (WIDTH, height)).into_drawing_area();
        draw(&root, figure, tables)?;
    }
    Ok(vec![png, svg])
}
