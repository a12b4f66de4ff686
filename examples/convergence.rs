//! RMSE against sample count for every sampler on three integrands, as a log-log plot.
//!
//! Integrands on [0, 1)² (the first 2D value of each sample of one pixel):
//! * smooth: `f(x, y) = x · e^{xy}`, `∫ = e − 2`;
//! * disk: the indicator of the disk of radius 0.4 around (½, ½), `∫ = 0.16 π`;
//! * hemisphere: `∫ L(ω) cos θ / π dω` for `L(ω) = (1 + ω_x)² + ω_y² ω_z`, estimated as
//!   the mean of `L` over directions from `warp::sample_cosine_hemisphere`, `∫ = 83/60`.
//!
//! RMSE is over 32 scrambles (seeds) at each N = 2⁴ … 2¹⁶. "sobol_burley (reference)" is
//! that crate's Owen-scrambled Sobol sequence, the peer the `Sobol` sampler was measured
//! against when deciding whether vzorek needs one. Writes `docs/convergence.png` (or the first argument) and
//! prints a Markdown table of RMSEs and fitted slopes.
//!
//! Run: `cargo run --release --example convergence`

use glam::{UVec2, Vec2};
use plotters::prelude::*;
use vzorek::sampler::{
    Halton, Hammersley, Independent, LatinHypercube, Sampler, Sobol, Stratified,
};
use vzorek::warp::sample_cosine_hemisphere;

const SCRAMBLES: u64 = 32;
const PIXEL: UVec2 = UVec2::new(5, 7);
const LOG2_N: core::ops::RangeInclusive<u32> = 4..=16;

/// `sobol_burley::sample` behind the `Sampler` trait (index = sample index, seed per pixel).
struct SobolReference {
    seed: u32,
    index: u32,
    dimension: u32,
}

impl Sampler for SobolReference {
    fn samples_per_pixel(&self) -> u32 {
        u32::MAX
    }
    fn start_pixel_sample(&mut self, _pixel: UVec2, index: u32) {
        (self.index, self.dimension) = (index, 0);
    }
    fn next_bits(&mut self) -> u32 {
        let x = sobol_burley::sample(self.index, self.dimension, self.seed);
        self.dimension += 1;
        vzorek::fixed::from_f32(x)
    }
    fn next_2d_bits(&mut self) -> UVec2 {
        let x = self.next_bits();
        UVec2::new(x, self.next_bits())
    }
}

type MakeSampler = fn(u32, u64) -> Box<dyn Sampler>;

fn samplers() -> Vec<(&'static str, RGBColor, MakeSampler)> {
    vec![
        ("Independent", RGBColor(150, 110, 60), |n, s| {
            Box::new(Independent::new(n, s).unwrap())
        }),
        ("Stratified", RGBColor(230, 120, 0), |n, s| {
            Box::new(Stratified::new(n, s).unwrap())
        }),
        ("LatinHypercube", RGBColor(160, 60, 200), |n, s| {
            Box::new(LatinHypercube::new(n, s).unwrap())
        }),
        ("Halton (block-affine)", RGBColor(20, 90, 200), |n, s| {
            Box::new(Halton::new(n, s).unwrap())
        }),
        ("Hammersley (padded)", RGBColor(20, 160, 60), |n, s| {
            Box::new(Hammersley::new(n, s).unwrap())
        }),
        ("Sobol (Owen, padded)", RGBColor(0, 170, 190), |n, s| {
            Box::new(Sobol::new(n, s).unwrap())
        }),
        ("sobol_burley (reference)", RGBColor(200, 30, 60), |_, s| {
            Box::new(SobolReference {
                seed: s as u32,
                index: 0,
                dimension: 0,
            })
        }),
    ]
}

struct Integrand {
    name: &'static str,
    exact: f64,
    f: fn(Vec2) -> f64,
}

fn integrands() -> [Integrand; 3] {
    [
        Integrand {
            name: "smooth: x exp(xy)",
            exact: core::f64::consts::E - 2.0,
            f: |p| {
                let (x, y) = (p.x as f64, p.y as f64);
                x * (x * y).exp()
            },
        },
        Integrand {
            name: "disk indicator, r = 0.4",
            exact: 0.16 * core::f64::consts::PI,
            f: |p| f64::from(u8::from((p - Vec2::splat(0.5)).length_squared() < 0.16)),
        },
        Integrand {
            name: "cosine hemisphere, L = (1+x)^2 + y^2 z",
            exact: 83.0 / 60.0,
            f: |p| {
                let w = sample_cosine_hemisphere(p);
                let (x, y, z) = (w.x as f64, w.y as f64, w.z as f64);
                (1.0 + x) * (1.0 + x) + y * y * z
            },
        },
    ]
}

fn rmse(make: MakeSampler, integrand: &Integrand, n: u32) -> f64 {
    let mean_square: f64 = (0..SCRAMBLES)
        .map(|seed| {
            let mut sampler = make(n, seed);
            let sum: f64 = (0..n)
                .map(|i| {
                    sampler.start_pixel_sample(PIXEL, i);
                    (integrand.f)(sampler.next_2d())
                })
                .sum();
            (sum / n as f64 - integrand.exact).powi(2)
        })
        .sum::<f64>()
        / SCRAMBLES as f64;
    mean_square.sqrt()
}

fn slope(points: &[(f64, f64)]) -> f64 {
    let logs: Vec<(f64, f64)> = points.iter().map(|&(n, e)| (n.ln(), e.ln())).collect();
    let k = logs.len() as f64;
    let (mx, my) = logs
        .iter()
        .fold((0.0, 0.0), |(a, b), &(x, y)| (a + x / k, b + y / k));
    let sxy: f64 = logs.iter().map(|&(x, y)| (x - mx) * (y - my)).sum();
    let sxx: f64 = logs.iter().map(|&(x, _)| (x - mx) * (x - mx)).sum();
    sxy / sxx
}

type Curves = Vec<(&'static str, RGBColor, Vec<(f64, f64)>)>;

fn draw_panel(
    area: &DrawingArea<BitMapBackend, plotters::coord::Shift>,
    title: &str,
    curves: &Curves,
) -> Result<(), Box<dyn std::error::Error>> {
    let all = curves.iter().flat_map(|c| c.2.iter().map(|p| p.1));
    let (lo, hi) = all.fold((f64::MAX, 0.0f64), |(lo, hi), e| (lo.min(e), hi.max(e)));
    let n_range = (1u64 << LOG2_N.start()) as f64..(1u64 << LOG2_N.end()) as f64;
    let mut chart = ChartBuilder::on(area)
        .caption(title, ("sans-serif", 20))
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(60)
        .build_cartesian_2d(
            n_range.clone().log_scale(),
            (lo * 0.5..hi * 2.0).log_scale(),
        )?;
    chart
        .configure_mesh()
        .x_desc("N (samples)")
        .y_desc("RMSE")
        .x_label_formatter(&|n| format!("2^{}", n.log2().round()))
        .y_label_formatter(&|e| format!("{e:.0e}"))
        .draw()?;
    // Ideal rates through the Independent curve's first point.
    let (n0, e0) = curves[0].2[0];
    for (rate, label, dash) in [(0.5, "ideal N^-1/2", 10), (1.0, "ideal N^-1", 3)] {
        // Densely sampled so the dashes are even on the log axis.
        let line = (0..=64).map(|k| {
            let n = n_range.start * (n_range.end / n_range.start).powf(k as f64 / 64.0);
            (n, e0 * (n / n0).powf(-rate))
        });
        let line = line.take_while(|&(_, e)| e >= lo * 0.5);
        chart
            .draw_series(DashedLineSeries::new(line, dash, 5, BLACK.stroke_width(2)))?
            .label(label)
            .legend(move |(x, y)| {
                PathElement::new([(x, y), (x + 20 * dash / 10, y)], BLACK.stroke_width(2))
            });
    }
    for (name, colour, points) in curves {
        let style = colour.stroke_width(2);
        chart
            .draw_series(LineSeries::new(points.iter().copied(), style))?
            .label(*name)
            .legend(move |(x, y)| PathElement::new([(x, y), (x + 20, y)], style));
        chart.draw_series(points.iter().map(|&p| Circle::new(p, 3, colour.filled())))?;
    }
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::LowerLeft)
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .label_font(("sans-serif", 14))
        .draw()?;
    Ok(())
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let path = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "docs/convergence.png".into());
    let root = BitMapBackend::new(&path, (1920, 640)).into_drawing_area();
    root.fill(&WHITE)?;
    let panels = root.split_evenly((1, 3));
    println!("| integrand | sampler | RMSE N=2^10 | RMSE N=2^16 | slope 2^6..2^16 |");
    println!("|---|---|---|---|---|");
    for (panel, integrand) in panels.iter().zip(integrands()) {
        let curves: Curves = samplers()
            .into_iter()
            .map(|(name, colour, make)| {
                let points = LOG2_N
                    .map(|k| (f64::from(1u32 << k), rmse(make, &integrand, 1 << k)))
                    .collect();
                (name, colour, points)
            })
            .collect();
        for (name, _, points) in &curves {
            let at = |k: u32| points[(k - LOG2_N.start()) as usize].1;
            let fitted = slope(&points[(6 - LOG2_N.start()) as usize..]);
            println!(
                "| {} | {name} | {:.2e} | {:.2e} | {fitted:.2} |",
                integrand.name,
                at(10),
                at(16)
            );
        }
        draw_panel(panel, integrand.name, &curves)?;
    }
    root.present()?;
    println!("\nwrote {path}");
    Ok(())
}
