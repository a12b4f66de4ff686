//! The report's plots, drawn with `plotters` (the plotting stack of the crate's own examples,
//! `examples/convergence.rs`): a log-log line plot (RMSE against samples per pixel, one line
//! per sampler; error spectra) into an RGB buffer, and text labels for composed pictures.

use plotters::element::DashedPathElement;
use plotters::prelude::*;

/// One line of the plot.
pub struct Series {
    /// Legend text.
    pub label: String,
    /// Line colour.
    pub color: [u8; 3],
    /// (x, y) points; those with x ≤ 0 or y ≤ 0 are left out (log axes).
    pub points: Vec<(f64, f64)>,
    /// Dashed, without point marks (for reference slopes and second series).
    pub dashed: bool,
}

/// A plotters error as the report's `String` errors.
fn drawing<E: std::error::Error + Send + Sync>(e: DrawingAreaErrorKind<E>) -> String {
    format!("drawing the plot: {e}")
}

/// Tick labels: integers at 1 and above (spp), two decimals below (cycles per pixel).
fn x_tick(x: &f64) -> String {
    if *x >= 1.0 {
        format!("{x:.0}")
    } else {
        format!("{x:.2}")
    }
}

/// Draws the plot on log axes spanning the data (x to whole powers of two, y to whole
/// decades) and returns `width × height` RGB bytes, row-major from the top.
///
/// # Errors
///
/// A message if plotters fails to draw (for example, no `sans-serif` font is installed).
pub fn log_log_plot(
    width: u32,
    height: u32,
    title: &str,
    x_label: &str,
    y_label: &str,
    series: &[Series],
) -> Result<Vec<u8>, String> {
    let positive = |s: &Series| -> Vec<(f64, f64)> {
        s.points
            .iter()
            .copied()
            .filter(|p| p.0 > 0.0 && p.1 > 0.0)
            .collect()
    };
    let all: Vec<(f64, f64)> = series.iter().flat_map(positive).collect();
    let (x0, x1, y0, y1) = all.iter().fold(
        (f64::INFINITY, 0.0f64, f64::INFINITY, 0.0f64),
        |(a, b, c, d), &(x, y)| (a.min(x), b.max(x), c.min(y), d.max(y)),
    );
    if all.is_empty() {
        return Err(format!("{title}: no positive points to plot"));
    }
    let x_range =
        2f64.powf(x0.log2().floor())..2f64.powf(x1.log2().ceil().max(x0.log2().floor() + 1.0));
    let y_range =
        10f64.powf(y0.log10().floor())..10f64.powf(y1.log10().ceil().max(y0.log10().floor() + 1.0));
    let mut rgb = vec![255u8; (width * height * 3) as usize];
    {
        let root = BitMapBackend::with_buffer(&mut rgb, (width, height)).into_drawing_area();
        root.fill(&WHITE).map_err(drawing)?;
        let mut chart = ChartBuilder::on(&root)
            .caption(title, ("sans-serif", 22))
            .margin(14)
            .x_label_area_size(44)
            .y_label_area_size(70)
            .build_cartesian_2d(x_range.log_scale(), y_range.log_scale())
            .map_err(drawing)?;
        chart
            .configure_mesh()
            .x_desc(x_label)
            .y_desc(y_label)
            .x_label_formatter(&x_tick)
            .y_label_formatter(&|y| format!("{y:.0e}"))
            .label_style(("sans-serif", 15))
            .draw()
            .map_err(drawing)?;
        for s in series {
            let color = RGBColor(s.color[0], s.color[1], s.color[2]);
            let style = color.stroke_width(2);
            let points = positive(s);
            if s.dashed {
                chart
                    .draw_series(DashedLineSeries::new(points, 8, 5, style))
                    .map_err(drawing)?
                    .label(&s.label)
                    .legend(move |(x, y)| {
                        DashedPathElement::new([(x, y), (x + 24, y)], 8, 5, style)
                    });
            } else {
                let legend =
                    move |(x, y): (i32, i32)| PathElement::new([(x, y), (x + 24, y)], style);
                chart
                    .draw_series(LineSeries::new(points.iter().copied(), style))
                    .map_err(drawing)?
                    .label(&s.label)
                    .legend(legend);
                chart
                    .draw_series(points.iter().map(|&p| Circle::new(p, 3, color.filled())))
                    .map_err(drawing)?;
            }
        }
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::UpperRight)
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .label_font(("sans-serif", 15))
            .draw()
            .map_err(drawing)?;
        root.present().map_err(drawing)?;
    }
    Ok(rgb)
}

/// The ink coverage of `text` (black `sans-serif` of `size` pixels, anti-aliased) on a
/// `width × height` strip, top-left at `(x, y)`: one value per pixel, 0 = paper, 1 = ink.
/// Multiplying an image by `1 − coverage` writes the label into it.
///
/// # Errors
///
/// A message if plotters fails to draw (for example, no `sans-serif` font is installed).
pub fn text_coverage(
    width: u32,
    height: u32,
    (x, y): (i32, i32),
    text: &str,
    size: u32,
) -> Result<Vec<f32>, String> {
    let mut rgb = vec![255u8; (width * height * 3) as usize];
    {
        let root = BitMapBackend::with_buffer(&mut rgb, (width, height)).into_drawing_area();
        root.draw_text(
            text,
            &("sans-serif", size).into_font().color(&BLACK),
            (x, y),
        )
        .map_err(drawing)?;
        root.present().map_err(drawing)?;
    }
    Ok(rgb
        .chunks_exact(3)
        .map(|p| 1.0 - f32::from(p[0]) / 255.0)
        .collect())
}
