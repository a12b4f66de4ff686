//! Rebuilding 2D distributions and environment maps in place, whole or only the rows that
//! changed, gives word for word the tables a fresh build of the same weights gives, and
//! leaves everything as it was on an error.

use vzorek::Error;
use vzorek::distribution::{Discrete2D, EnvMap};
use vzorek::rng::Pcg32;

fn weights(n: usize, seed: u64) -> Vec<f32> {
    let mut rng = Pcg32::new(seed, 3);
    (0..n)
        .map(|_| match rng.next_u32() % 5 {
            0 => 0.0,
            1 => rng.next_f32().powi(30),
            _ => (8.0 * (rng.next_f32() - 0.5)).exp(),
        })
        .collect()
}

const COLUMNS: usize = 37;
const ROWS: usize = 23;

#[test]
fn rebuilding_changed_rows_gives_the_table_of_a_fresh_build() {
    let mut w = weights(COLUMNS * ROWS, 1);
    let mut d = Discrete2D::from_weights(COLUMNS, ROWS, &w).unwrap();
    let changed = [0usize, 5, 6, 22];
    let fresh = weights(COLUMNS * ROWS, 2);
    for &row in &changed {
        let range = row * COLUMNS..(row + 1) * COLUMNS;
        w[range.clone()].copy_from_slice(&fresh[range]);
    }
    // Row 6 becomes all zero: never sampled afterwards.
    w[6 * COLUMNS..7 * COLUMNS].fill(0.0);
    d.rebuild_rows(&w, changed).unwrap();
    let full = Discrete2D::from_weights(COLUMNS, ROWS, &w).unwrap();
    assert_eq!(d.weight_sum(), full.weight_sum());
    assert_eq!(d.row_pmf(6), 0.0);
    assert_eq!(d.into_storage(), full.into_storage());
}

#[test]
fn rebuilding_every_row_in_place_gives_the_table_of_a_fresh_build() {
    let w = weights(COLUMNS * ROWS, 3);
    let mut d = Discrete2D::from_weights(ROWS, COLUMNS, &weights(COLUMNS * ROWS, 4)).unwrap();
    d.rebuild(COLUMNS, ROWS, &w).unwrap();
    let full = Discrete2D::from_weights(COLUMNS, ROWS, &w).unwrap();
    let words = d.into_storage();
    let full_words = full.into_storage();
    assert_eq!(words[..full_words.len()], full_words[..]);
}

#[test]
fn environment_map_rows_rebuilt_from_rgb_match_a_fresh_map() {
    let (width, height) = (64, 32);
    let mut rng = Pcg32::new(9, 9);
    let mut rgb: Vec<[f32; 3]> = (0..width * height)
        .map(|_| [rng.next_f32(), rng.next_f32(), rng.next_f32()])
        .collect();
    let mut env = EnvMap::from_rgb(width, height, &rgb).unwrap();
    for pixel in &mut rgb[3 * width..5 * width] {
        *pixel = [40.0, 30.0, 1.0];
    }
    env.rebuild_rows_rgb(&rgb, 3..5).unwrap();
    let full = EnvMap::from_rgb(width, height, &rgb).unwrap();
    assert_eq!(env.into_storage(), full.into_storage());

    let luminance: Vec<f32> = rgb.iter().map(|p| p[1]).collect();
    let mut env = EnvMap::from_luminance(width, height, &weights(width * height, 5)).unwrap();
    env.rebuild(width, height, &luminance).unwrap();
    let full = EnvMap::from_luminance(width, height, &luminance).unwrap();
    assert_eq!(env.into_storage(), full.into_storage());
}

#[test]
fn a_bad_row_rebuild_is_an_error_and_changes_nothing() {
    let w = weights(COLUMNS * ROWS, 6);
    let mut d = Discrete2D::from_weights(COLUMNS, ROWS, &w).unwrap();
    let before = d.clone().into_storage();
    let mut bad = w.clone();
    bad[7 * COLUMNS + 3] = f32::NAN;
    assert!(matches!(
        d.rebuild_rows(&bad, [2, 7]),
        Err(Error::NonFinite { index, .. }) if index == 7 * COLUMNS + 3
    ));
    // The bad value sits in a row not listed: it is not read.
    d.rebuild_rows(&bad, [2]).unwrap();
    assert!(matches!(
        d.rebuild_rows(&w, [3, 3]),
        Err(Error::OutOfRange { index: 1, .. })
    ));
    assert!(matches!(
        d.rebuild_rows(&w, [ROWS]),
        Err(Error::OutOfRange { index: 0, .. })
    ));
    assert!(matches!(
        d.rebuild_rows(&w[1..], [0]),
        Err(Error::SizeMismatch { .. })
    ));
    let zero = vec![0.0; COLUMNS * ROWS];
    assert!(matches!(
        d.rebuild_rows(&zero, 0..ROWS),
        Err(Error::ZeroTotal { .. })
    ));
    assert_eq!(d.into_storage(), before);
}

/// A fuzzer finding: a pixel lit only by the smallest subnormal red (its luminance, 3·10⁻⁴⁶,
/// rounds to 0 in f32) must still make a map, and be the pixel sampled.
#[test]
fn a_pixel_with_a_luminance_below_the_smallest_f32_stays_reachable() {
    let mut rgb = vec![[0.0f32; 3]; 6 * 4];
    rgb[0] = [f32::from_bits(1), 0.0, 0.0];
    let env = EnvMap::from_rgb(6, 4, &rgb).unwrap();
    let s = env.sample_bits(glam::UVec2::new(0x1234_5678, 0x9ABC_DEF0));
    assert_eq!(s.pixel, glam::UVec2::ZERO);
    assert!(s.pdf > 0.0);
}
