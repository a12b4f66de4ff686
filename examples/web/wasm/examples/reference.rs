//! The native values the page's headless test compares against, straight from the library
//! (not through this crate's exports): the exact star discrepancy of the first 256 points of
//! `Halton::new(256, 0)` in pixel (0, 0), default scrambling, dimensions 0–1.
//!
//! `cargo run --release --example reference` (in examples/web/wasm) prints one JSON object.

use glam::UVec2;
use vzorek::discrepancy::star_discrepancy_2d;
use vzorek::sampler::{Halton, Sampler};

fn main() {
    let n = 256;
    let mut halton = Halton::new(n, 0).expect("256 samples per pixel is valid");
    let points: Vec<glam::Vec2> = (0..n)
        .map(|i| {
            halton.start_pixel_sample(UVec2::ZERO, i);
            halton.next_2d()
        })
        .collect();
    let d = star_discrepancy_2d(&points);
    // `{:?}` prints the shortest decimal that reads back as the same f64 (as JS does).
    println!("{{\"halton_256_seed_0_star_discrepancy\": {d:?}}}");
}
