//! A minimal raster log-log line plot for the convergence report (RMSE against samples per
//! pixel, one line per sampler), drawn into an RGB buffer and written as PNG.

use crate::font::glyph;

/// One line of the plot.
pub struct Series {
    /// Legend text.
    pub label: String,
    /// Line colour.
    pub color: [u8; 3],
    /// (x, y) points, both > 0.
    pub points: Vec<(f64, f64)>,
    /// Dashed (for reference slopes).
    pub dashed: bool,
}

struct Canvas {
    width: u32,
    height: u32,
    rgb: Vec<u8>,
}

impl Canvas {
    fn put(&mut self, x: i64, y: i64, color: [u8; 3]) {
        if x >= 0 && y >= 0 && (x as u32) < self.width && (y as u32) < self.height {
            let i = 3 * (y as usize * self.width as usize + x as usize);
            self.rgb[i..i + 3].copy_from_slice(&color);
        }
    }

    /// A line `thickness` pixels wide (a square brush), optionally dashed.
    fn line(&mut self, a: (f64, f64), b: (f64, f64), color: [u8; 3], thickness: i64, dashed: bool) {
        let steps = ((b.0 - a.0).abs().max((b.1 - a.1).abs()).ceil() as i64).max(1);
        for s in 0..=steps {
            if dashed && (s / 6) % 2 == 1 {
                continue;
            }
            let t = s as f64 / steps as f64;
            let (x, y) = (a.0 + (b.0 - a.0) * t, a.1 + (b.1 - a.1) * t);
            for dy in 0..thickness {
                for dx in 0..thickness {
                    self.put(
                        x.round() as i64 + dx - thickness / 2,
                        y.round() as i64 + dy - thickness / 2,
                        color,
                    );
                }
            }
        }
    }

    /// Text with its top-left corner at (x, y), `scale` pixels per font pixel.
    fn text(&mut self, x: i64, y: i64, text: &str, scale: i64, color: [u8; 3]) {
        for (k, c) in text.chars().enumerate() {
            for (row, bits) in glyph(c).iter().enumerate() {
                for (col, bit) in bits.chars().enumerate() {
                    if bit == '#' {
                        for dy in 0..scale {
                            for dx in 0..scale {
                                let px = x + (k as i64 * 6 + col as i64) * scale + dx;
                                self.put(px, y + row as i64 * scale + dy, color);
                            }
                        }
                    }
                }
            }
        }
    }
}

fn text_width(text: &str, scale: i64) -> i64 {
    text.chars().count() as i64 * 6 * scale
}

/// Draws the plot (log10 axes spanning the data's decades) and returns RGB bytes.
pub fn log_log_plot(
    width: u32,
    height: u32,
    title: &str,
    x_label: &str,
    y_label: &str,
    series: &[Series],
) -> Vec<u8> {
    let mut canvas = Canvas {
        width,
        height,
        rgb: vec![255; (width * height * 3) as usize],
    };
    let all = series.iter().flat_map(|s| s.points.iter());
    let (mut x0, mut x1, mut y0, mut y1) = (
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::INFINITY,
        f64::NEG_INFINITY,
    );
    for &(x, y) in all.filter(|p| p.0 > 0.0 && p.1 > 0.0) {
        (x0, x1, y0, y1) = (x0.min(x), x1.max(x), y0.min(y), y1.max(y));
    }
    let (lx0, lx1) = (
        x0.log2().floor(),
        x1.log2().ceil().max(x0.log2().floor() + 1.0),
    );
    let (ly0, ly1) = (
        y0.log10().floor(),
        y1.log10().ceil().max(y0.log10().floor() + 1.0),
    );
    let (left, right, top, bottom) = (110.0, width as f64 - 30.0, 60.0, height as f64 - 80.0);
    let map = |x: f64, y: f64| {
        let sx = left + (x.log2() - lx0) / (lx1 - lx0) * (right - left);
        let sy = bottom - (y.log10() - ly0) / (ly1 - ly0) * (bottom - top);
        (sx, sy)
    };
    let grey = [215, 215, 215];
    let black = [0, 0, 0];
    for e in lx0 as i64..=lx1 as i64 {
        let (x, _) = map(2f64.powi(e as i32), 10f64.powf(ly0));
        canvas.line((x, top), (x, bottom), grey, 1, false);
        let label = format!("{}", 1u64 << e.max(0));
        canvas.text(
            x as i64 - text_width(&label, 2) / 2,
            bottom as i64 + 10,
            &label,
            2,
            black,
        );
    }
    for e in ly0 as i64..=ly1 as i64 {
        let (_, y) = map(2f64.powf(lx0), 10f64.powi(e as i32));
        canvas.line((left, y), (right, y), grey, 1, false);
        let label = format!("1E{e}");
        canvas.text(
            left as i64 - text_width(&label, 2) - 8,
            y as i64 - 7,
            &label,
            2,
            black,
        );
    }
    canvas.line((left, bottom), (right, bottom), black, 2, false);
    canvas.line((left, top), (left, bottom), black, 2, false);
    canvas.text(
        (width as i64 - text_width(title, 2)) / 2,
        20,
        title,
        2,
        black,
    );
    canvas.text(
        (left + right) as i64 / 2 - text_width(x_label, 2) / 2,
        bottom as i64 + 40,
        x_label,
        2,
        black,
    );
    canvas.text(10, top as i64 - 30, y_label, 2, black);
    for (k, s) in series.iter().enumerate() {
        let pts: Vec<(f64, f64)> = s
            .points
            .iter()
            .filter(|p| p.0 > 0.0 && p.1 > 0.0)
            .map(|p| map(p.0, p.1))
            .collect();
        for w in pts.windows(2) {
            canvas.line(w[0], w[1], s.color, 3, s.dashed);
        }
        for p in &pts {
            if !s.dashed {
                canvas.line((p.0 - 3.0, p.1), (p.0 + 3.0, p.1), s.color, 5, false);
            }
        }
        let ly = top as i64 + 15 + 24 * k as i64;
        let lx = right as i64 - 330;
        canvas.line(
            (lx as f64, ly as f64 + 6.0),
            (lx as f64 + 40.0, ly as f64 + 6.0),
            s.color,
            3,
            s.dashed,
        );
        canvas.text(lx + 50, ly, &s.label, 2, black);
    }
    canvas.rgb
}
