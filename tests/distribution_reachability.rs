//! Every positive bin of a 2048 × 1024 HDR-like table (log-normal over six decades) can be
//! sampled, by `Discrete1D` (flattened) and `Discrete2D`; `rand_distr::WeightedIndex<f32>`
//! on the same weights cannot reach all of them.

mod distribution_support;

use std::convert::Infallible;

use distribution_support::log_normal_weights;
use glam::UVec2;
use rand::distr::Distribution;
use rand_distr::weighted::WeightedIndex;
use vzorek::distribution::{Discrete1D, Discrete2D};

const WIDTH: usize = 2048;
const HEIGHT: usize = 1024;

/// Positive bins of `d` no code point selects (a bin is reachable exactly when it owns one:
/// its first code point then selects it).
fn unreachable_bins_1d(weights: &[f32], d: &Discrete1D<Vec<u32>>) -> usize {
    let mut start = 0u64;
    let mut unreachable = 0;
    for (i, &w) in weights.iter().enumerate() {
        let end = d.cdf_bits(i);
        let reachable = end > start && d.sample_bits(start as u32).index == i;
        if w > 0.0 && !reachable {
            unreachable += 1;
        }
        start = end;
    }
    unreachable
}

#[test]
fn every_positive_bin_of_a_2048_by_1024_hdr_table_is_reachable() {
    let weights = log_normal_weights(WIDTH * HEIGHT, 42);
    let d = Discrete1D::from_weights(&weights).unwrap();
    assert_eq!(unreachable_bins_1d(&weights, &d), 0);

    let d2 = Discrete2D::from_weights(WIDTH, HEIGHT, &weights).unwrap();
    let mut unreachable = 0;
    for row in 0..HEIGHT {
        for column in 0..WIDTH {
            let u = d2.invert_bits(column, row, UVec2::ZERO);
            let s = d2.sample_bits(u);
            if (s.column, s.row) != (column, row) || s.pmf <= 0.0 {
                unreachable += 1;
            }
        }
    }
    assert_eq!(unreachable, 0);
}

/// Feeds `WeightedIndex` every one of the 2²³ values its `f32` uniform can take
/// (`next_u32() >> 9` is all it keeps), so the bins it reaches are exactly those it can ever
/// reach.
struct Sweep(u32);

impl rand::TryRng for Sweep {
    type Error = Infallible;
    fn try_next_u32(&mut self) -> Result<u32, Infallible> {
        let bits = self.0 << 9;
        self.0 = self.0.wrapping_add(1);
        Ok(bits)
    }
    fn try_next_u64(&mut self) -> Result<u64, Infallible> {
        let low = self.try_next_u32()? as u64;
        Ok(low | (self.try_next_u32()? as u64) << 32)
    }
    fn try_fill_bytes(&mut self, dst: &mut [u8]) -> Result<(), Infallible> {
        for chunk in dst.chunks_mut(4) {
            chunk.copy_from_slice(&self.try_next_u32()?.to_le_bytes()[..chunk.len()]);
        }
        Ok(())
    }
}

fn unreachable_bins_weighted_index(weights: &[f32]) -> usize {
    let index = WeightedIndex::new(weights).unwrap();
    let mut reached = vec![false; weights.len()];
    let mut sweep = Sweep(0);
    for _ in 0..1u32 << 23 {
        reached[index.sample(&mut sweep)] = true;
    }
    weights
        .iter()
        .zip(&reached)
        .filter(|&(&w, &hit)| w > 0.0 && !hit)
        .count()
}

#[test]
fn weighted_index_f32_leaves_bins_of_the_same_table_unreachable() {
    let weights = log_normal_weights(WIDTH * HEIGHT, 42);
    let unreachable = unreachable_bins_weighted_index(&weights);
    println!(
        "WeightedIndex<f32>: {unreachable} of {} positive bins unreachable",
        weights.len()
    );
    assert!(unreachable > 100_000, "{unreachable}");
    let d = Discrete1D::from_weights(&weights).unwrap();
    assert_eq!(unreachable_bins_1d(&weights, &d), 0);
}

#[test]
fn weighted_index_f32_leaves_bins_unreachable_with_uniform_weights_too() {
    let mut rng = vzorek::rng::Pcg32::new(6, 6);
    let weights: Vec<f32> = (0..WIDTH * HEIGHT).map(|_| rng.next_f32()).collect();
    let unreachable = unreachable_bins_weighted_index(&weights);
    println!("WeightedIndex<f32>, uniform weights: {unreachable} unreachable");
    assert!(unreachable > 10_000, "{unreachable}");
    let d = Discrete1D::from_weights(&weights).unwrap();
    assert_eq!(unreachable_bins_1d(&weights, &d), 0);
}

/// Positive bins that `Discrete1D::sample(f32)` cannot reach: its `u` has 24 significant
/// bits, i.e. selects the code points `k · 2⁸`, so a bin is reachable from an `f32` exactly
/// when its interval of code points holds a multiple of 256.
fn unreachable_bins_from_f32(weights: &[f32], d: &Discrete1D<Vec<u32>>) -> usize {
    let mut start = 0u64;
    let mut unreachable = 0;
    for (i, &w) in weights.iter().enumerate() {
        let end = d.cdf_bits(i);
        let first_grid_point = start.div_ceil(256) * 256;
        if w > 0.0 && first_grid_point >= end {
            unreachable += 1;
        }
        start = end;
    }
    unreachable
}

/// `count` weights `10^(6u)`, u uniform: six decades of light power.
fn six_decades(count: usize, seed: u64) -> Vec<f32> {
    let mut rng = vzorek::rng::Pcg32::new(seed, 0);
    (0..count)
        .map(|_| 10f32.powf(6.0 * rng.next_f32()))
        .collect()
}

#[test]
fn sample_f32_loses_lights_over_six_decades_that_sample_bits_reaches() {
    // The figures quoted in `Discrete1D::sample`'s documentation (seed 2026).
    for (count, documented) in [(100_000usize, 36_659usize), (1_000_000, 533_600)] {
        let weights = six_decades(count, 2026);
        let d = Discrete1D::from_weights(&weights).unwrap();
        assert_eq!(unreachable_bins_1d(&weights, &d), 0, "{count}: bits");
        let lost = unreachable_bins_from_f32(&weights, &d);
        eprintln!("{count} lights: {lost} unreachable from an f32");
        assert_eq!(lost, documented, "{count} lights");
    }
}
