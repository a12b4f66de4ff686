//! Discrete2D and PiecewiseConstant1D/2D: χ² of their samples against their pmf/pdf, and
//! the sample/pdf/invert trio agreeing to 1e-6.

mod distribution_support;

use distribution_support::{chi2_p_value, heavy_tailed_weights};
use glam::{UVec2, Vec2};
use vzorek::distribution::{Discrete2D, PiecewiseConstant1D, PiecewiseConstant2D};
use vzorek::rng::Pcg32;

/// Significance level of every χ² test in this file.
const ALPHA: f64 = 0.01;
/// Samples per χ² test.
const SAMPLES: usize = 1 << 20;

fn discrete_2d() -> Discrete2D<Vec<u32>> {
    Discrete2D::from_weights(16, 8, &heavy_tailed_weights(128, 16)).unwrap()
}

fn expected_2d(d: &Discrete2D<Vec<u32>>) -> Vec<f64> {
    let mut expected = Vec::new();
    for row in 0..d.rows() {
        for column in 0..d.columns() {
            let (r, c) = d.pmf_bits(column, row);
            expected.push(r as f64 * c as f64 * 2f64.powi(-64) * SAMPLES as f64);
        }
    }
    expected
}

/// χ² at α = 0.01, 2²⁰ samples (PCG32 seed 21), 16 × 8 heavy-tailed weights with zeros:
/// `sample` (row from u.y, column from u.x) and `sample_reusing` (one number).
#[test]
fn chi2_accepts_discrete_2d_samples_both_ways() {
    let d = discrete_2d();
    let expected = expected_2d(&d);
    let mut two_numbers = vec![0.0; 128];
    let mut one_number = vec![0.0; 128];
    let mut rng = Pcg32::new(21, 0);
    for _ in 0..SAMPLES {
        let s = d.sample_bits(UVec2::new(rng.next_u32(), rng.next_u32()));
        assert!((0.0..1.0).contains(&s.reused.x) && (0.0..1.0).contains(&s.reused.y));
        two_numbers[s.row * 16 + s.column] += 1.0;
        let s = d.sample_reusing_bits(rng.next_u32());
        one_number[s.row * 16 + s.column] += 1.0;
    }
    for (cell, &e) in expected.iter().enumerate() {
        assert!(
            e > 0.0 || two_numbers[cell] + one_number[cell] == 0.0,
            "cell {cell}"
        );
    }
    let p = chi2_p_value(&two_numbers, &expected);
    assert!(p > ALPHA, "sample: p = {p}");
    let p = chi2_p_value(&one_number, &expected);
    assert!(p > ALPHA, "sample_reusing: p = {p}");
    // Fixture: a permuted pmf (cells shuffled) is rejected.
    let mut permuted = vec![0.0; 128];
    for row in 0..8 {
        for column in 0..16 {
            permuted[row * 16 + column] = expected[(column % 8) * 16 + row * 2 + column / 8];
        }
    }
    let permuted: Vec<f64> = permuted.iter().map(|&e| e.max(1e-9)).collect();
    assert!(chi2_p_value(&two_numbers, &permuted) < ALPHA);
}

#[test]
fn discrete_2d_pmf_sums_to_exactly_one_and_invert_round_trips() {
    let d = discrete_2d();
    let mut total = 0u128;
    for row in 0..8 {
        for column in 0..16 {
            let (r, c) = d.pmf_bits(column, row);
            total += r as u128 * c as u128;
            if r * c > 0 {
                let within = Vec2::new(0.3, 0.7);
                let s = d.sample(d.invert(column, row, within));
                assert_eq!((s.column, s.row), (column, row));
                assert!((s.reused - within).abs().max_element() < 1e-4);
            }
        }
    }
    assert_eq!(total, 1 << 64);
    assert_eq!(d.pmf(99, 0), 0.0);
    for u in [f32::NAN, -1.0, 2.0, f32::INFINITY, 0.0] {
        let s = d.sample(Vec2::splat(u));
        assert!(s.pmf > 0.0);
        assert!(d.sample_reusing(u).pmf > 0.0);
    }
}

/// Exact mass of `[a, b)` under a density that is `pdf_of_bin(i)` on `[i/n, (i+1)/n)`.
fn mass(a: f64, b: f64, n: usize, pdf_of_bin: impl Fn(usize) -> f64) -> f64 {
    (0..n)
        .map(|i| {
            let (lo, hi) = (i as f64 / n as f64, (i + 1) as f64 / n as f64);
            (b.min(hi) - a.max(lo)).max(0.0) * pdf_of_bin(i)
        })
        .sum()
}

const VALUES_1D: [f32; 10] = [1.0, 5.0, 0.0, 2.0, 8.0, 0.5, 3.0, 0.0, 1.0, 4.0];

/// χ² at α = 0.01, 2²⁰ samples (seed 31) in 70 histogram cells (not aligned with the 10 bins
/// of the function, so the uniformity inside bins is tested too); expected = ∫ pdf per cell.
#[test]
fn chi2_accepts_piecewise_constant_1d_samples() {
    let p = PiecewiseConstant1D::from_values(&VALUES_1D).unwrap();
    let cells = 70;
    let mut observed = vec![0.0; cells];
    let mut rng = Pcg32::new(31, 0);
    for _ in 0..SAMPLES {
        let (x, pdf) = p.sample_bits(rng.next_u32());
        assert!((0.0..1.0).contains(&x) && pdf > 0.0);
        assert_eq!(pdf, p.pdf(x));
        observed[(x as f64 * cells as f64) as usize] += 1.0;
    }
    let pdf_of_bin = |i: usize| p.pdf((i as f32 + 0.5) / 10.0) as f64;
    let expected: Vec<f64> = (0..cells)
        .map(|k| {
            let (a, b) = (k as f64 / cells as f64, (k + 1) as f64 / cells as f64);
            mass(a, b, 10, pdf_of_bin) * SAMPLES as f64
        })
        .collect();
    let chi2 = chi2_p_value(&observed, &expected);
    assert!(chi2 > ALPHA, "p = {chi2}");
    // Fixture: the density shifted by one bin is rejected.
    let shifted: Vec<f64> = (0..cells)
        .map(|k| {
            let (a, b) = (k as f64 / cells as f64, (k + 1) as f64 / cells as f64);
            (mass(a, b, 10, |i| pdf_of_bin((i + 1) % 10)) * SAMPLES as f64).max(1e-9)
        })
        .collect();
    assert!(chi2_p_value(&observed, &shifted) < ALPHA);
}

#[test]
fn piecewise_constant_1d_sample_pdf_and_invert_agree_to_1e_6() {
    let p = PiecewiseConstant1D::from_values(&VALUES_1D).unwrap();
    assert!((p.integral() - 2.45).abs() < 1e-12);
    for k in 0..=10_000 {
        let u = (k as f32 / 10_000.0).min(vzorek::ONE_MINUS_EPSILON);
        let (x, pdf) = p.sample(u);
        assert!(
            (p.invert(x) - u).abs() < 1e-6,
            "u {u} -> x {x} -> {}",
            p.invert(x)
        );
        assert_eq!(pdf, p.pdf(x));
        // x where the density is positive maps back to itself.
        let y = k as f32 / 10_001.0;
        if p.pdf(y) > 0.0 {
            let (back, _) = p.sample(p.invert(y));
            assert!((back - y).abs() < 1e-6, "x {y} -> {back}");
        }
    }
    let analytic = |x: f64| mass(0.0, x, 10, |i| VALUES_1D[i] as f64 / 0.245 / 10.0);
    for x in [0.05f32, 0.31, 0.5, 0.77, 0.99] {
        assert!(
            (p.invert(x) as f64 - analytic(x as f64)).abs() < 1e-6,
            "F({x})"
        );
    }
    assert_eq!(p.pdf(-0.1), 0.0);
    assert_eq!(p.pdf(1.0), 0.0);
    assert_eq!(p.pdf(f32::NAN), 0.0);
    assert!(p.sample(f32::NAN).0 >= 0.0 && p.sample(1.0).0 < 1.0);
}

const COLUMNS: usize = 8;
const ROWS: usize = 4;

fn values_2d() -> Vec<f32> {
    let mut v = heavy_tailed_weights(COLUMNS * ROWS, 44);
    v.iter_mut().for_each(|w| *w = w.min(50.0));
    v
}

/// χ² at α = 0.01, 2²⁰ samples (seed 41) in a 12 × 10 histogram not aligned with the 8 × 4
/// cells; expected = ∫∫ pdf per histogram cell (exact overlaps).
#[test]
fn chi2_accepts_piecewise_constant_2d_samples() {
    let p = PiecewiseConstant2D::from_values(COLUMNS, ROWS, &values_2d()).unwrap();
    let (hx, hy) = (12, 10);
    let mut observed = vec![0.0; hx * hy];
    let mut rng = Pcg32::new(41, 0);
    for _ in 0..SAMPLES {
        let (q, pdf) = p.sample_bits(UVec2::new(rng.next_u32(), rng.next_u32()));
        assert!((0.0..1.0).contains(&q.x) && (0.0..1.0).contains(&q.y));
        assert_eq!(pdf, p.pdf(q));
        observed[(q.y as f64 * hy as f64) as usize * hx + (q.x as f64 * hx as f64) as usize] += 1.0;
    }
    let expected = |pdf: &dyn Fn(usize, usize) -> f64| -> Vec<f64> {
        let mut e = Vec::new();
        for j in 0..hy {
            for i in 0..hx {
                let (x0, x1) = (i as f64 / hx as f64, (i + 1) as f64 / hx as f64);
                let (y0, y1) = (j as f64 / hy as f64, (j + 1) as f64 / hy as f64);
                let mut m = 0.0;
                for r in 0..ROWS {
                    let wy = mass(y0, y1, ROWS, |k| (k == r) as u8 as f64);
                    m += wy * mass(x0, x1, COLUMNS, |c| pdf(c, r));
                }
                e.push((m * SAMPLES as f64).max(1e-9));
            }
        }
        e
    };
    let pdf = |c: usize, r: usize| {
        let centre = Vec2::new(
            (c as f32 + 0.5) / COLUMNS as f32,
            (r as f32 + 0.5) / ROWS as f32,
        );
        p.pdf(centre) as f64
    };
    let chi2 = chi2_p_value(&observed, &expected(&pdf));
    assert!(chi2 > ALPHA, "p = {chi2}");
    // Fixture: the density flipped upside down is rejected.
    let flipped = |c: usize, r: usize| pdf(c, ROWS - 1 - r);
    assert!(chi2_p_value(&observed, &expected(&flipped)) < ALPHA);
}

#[test]
fn piecewise_constant_2d_sample_pdf_and_invert_agree_to_1e_6() {
    let p = PiecewiseConstant2D::from_values(COLUMNS, ROWS, &values_2d()).unwrap();
    let total: f64 = values_2d().iter().map(|&v| v as f64).sum();
    assert!((p.integral() - total / 32.0).abs() < 1e-9);
    let mut rng = Pcg32::new(3, 3);
    for _ in 0..50_000 {
        let u = Vec2::new(rng.next_f32(), rng.next_f32());
        let (q, pdf) = p.sample(u);
        assert_eq!(pdf, p.pdf(q));
        let back = p.invert(q);
        assert!(
            (back - u).abs().max_element() < 1e-6,
            "{u} -> {q} -> {back}"
        );
        let (again, _) = p.sample(back);
        assert!((again - q).abs().max_element() < 1e-6, "{q} -> {again}");
    }
    assert_eq!(p.pdf(Vec2::new(1.0, 0.5)), 0.0);
    assert_eq!(p.pdf(Vec2::new(0.5, f32::NAN)), 0.0);
}
