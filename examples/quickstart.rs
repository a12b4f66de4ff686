//! Quick start: Halton points, and how evenly they cover the square compared with random ones.
//!
//! `cargo run --release --example quickstart`

use glam::Vec2;
use vzorek::discrepancy::{l2_star_discrepancy_2d, star_discrepancy_2d};
use vzorek::qmc::{halton, hammersley_2d};
use vzorek::rng::Pcg32;

fn main() {
    println!("The first 8 points of the 2D Halton sequence (bases 2 and 3):");
    for i in 0..8 {
        let [x, y] = halton::<2>(i);
        println!("  {i}: ({x:.6}, {y:.6})");
    }

    println!();
    println!("Star discrepancy D* (lower is more even; exact, over all anchored boxes):");
    println!(
        "{:>6}  {:>10}  {:>10}  {:>10}",
        "N", "Halton", "Hammersley", "PCG32"
    );
    let mut rng = Pcg32::new(42, 54);
    for n in [16usize, 64, 256, 1024, 4096] {
        let halton_points: Vec<Vec2> = (0..n as u64).map(|i| Vec2::from(halton::<2>(i))).collect();
        let hammersley_points: Vec<Vec2> =
            (0..n as u32).map(|i| hammersley_2d(i, n as u32)).collect();
        let random_points: Vec<Vec2> = (0..n)
            .map(|_| Vec2::new(rng.next_f32(), rng.next_f32()))
            .collect();
        println!(
            "{n:>6}  {:>10.6}  {:>10.6}  {:>10.6}",
            star_discrepancy_2d(&halton_points),
            star_discrepancy_2d(&hammersley_points),
            star_discrepancy_2d(&random_points),
        );
        if n == 4096 {
            println!();
            println!(
                "L2-star discrepancy at N = {n}: Halton {:.3e}, Hammersley {:.3e}, PCG32 {:.3e}",
                l2_star_discrepancy_2d(&halton_points),
                l2_star_discrepancy_2d(&hammersley_points),
                l2_star_discrepancy_2d(&random_points),
            );
        }
    }
}
