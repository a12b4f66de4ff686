//! The wrong and right disk mappings of Křivánek's notes side by side, and the concentric one.
//!
//! 4 096 independent uniform points through `r = u₂` (WRONG: the density piles up at the
//! centre, since the area of a ring grows with r), `r = √u₂` (RIGHT: equal-area polar map)
//! and Shirley–Chiu's concentric map (equal-area and low-distortion). Writes
//! `docs/disk.png`, or the path given as the first argument.
//!
//! Run: `cargo run --release --example disk`

use glam::Vec2;
use plotters::prelude::*;
use vzorek::rng::Pcg32;
use vzorek::warp::{sample_uniform_disk_concentric, sample_uniform_disk_polar};

const POINTS: usize = 4096;

/// The WRONG mapping of Křivánek's notes: `θ = 2π u₁`, `r = u₂`.
fn wrong_polar(u: Vec2) -> Vec2 {
    let (sin, cos) = libm::sincosf(core::f32::consts::TAU * u.x);
    Vec2::new(cos, sin) * u.y
}

fn draw_panel(
    area: &DrawingArea<BitMapBackend, plotters::coord::Shift>,
    title: &str,
    points: &[Vec2],
    colour: RGBColor,
) -> Result<(), Box<dyn std::error::Error>> {
    let mut chart = ChartBuilder::on(area)
        .caption(title, ("sans-serif", 22))
        .margin(10)
        .x_label_area_size(24)
        .y_label_area_size(32)
        .build_cartesian_2d(-1.05f32..1.05, -1.05f32..1.05)?;
    chart
        .configure_mesh()
        .disable_mesh()
        .x_labels(5)
        .y_labels(5)
        .draw()?;
    let circle = (0..=256).map(|i| {
        let (s, c) = libm::sincosf(core::f32::consts::TAU * i as f32 / 256.0);
        (c, s)
    });
    chart.draw_series(LineSeries::new(circle, BLACK.stroke_width(1)))?;
    chart.draw_series(
        points
            .iter()
            .map(|p| Circle::new((p.x, p.y), 1.6, colour.filled())),
    )?;
    Ok(())
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let path = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "docs/disk.png".into());
    let mut rng = Pcg32::from_seed(2026);
    let uniform: Vec<Vec2> = (0..POINTS)
        .map(|_| Vec2::new(rng.next_f32(), rng.next_f32()))
        .collect();
    let map = |f: fn(Vec2) -> Vec2| uniform.iter().map(|&u| f(u)).collect::<Vec<_>>();
    let root = BitMapBackend::new(&path, (1500, 540)).into_drawing_area();
    root.fill(&WHITE)?;
    let panels = root.split_evenly((1, 3));
    let captions = [
        (
            "WRONG: r = u (clusters at the centre)",
            RGBColor(200, 40, 40),
        ),
        ("RIGHT: r = sqrt(u) (equal area)", RGBColor(30, 110, 40)),
        ("concentric (Shirley-Chiu)", RGBColor(30, 70, 170)),
    ];
    let mappings: [fn(Vec2) -> Vec2; 3] = [
        wrong_polar,
        sample_uniform_disk_polar,
        sample_uniform_disk_concentric,
    ];
    for ((panel, (title, colour)), mapping) in panels.iter().zip(captions).zip(mappings) {
        draw_panel(panel, title, &map(mapping), colour)?;
    }
    root.present()?;
    // How uneven each mapping is: the share of points inside r < 1/2 (1/4 of the area).
    for ((title, _), mapping) in captions.iter().zip(mappings) {
        let inner = map(mapping).iter().filter(|p| p.length() < 0.5).count();
        println!(
            "{title}: {:.3} of the points in r < 1/2 (uniform: 0.25)",
            inner as f64 / POINTS as f64
        );
    }
    println!("wrote {path}");
    Ok(())
}
