//! `PiecewiseLinear1D` and `PiecewiseLinear2D`: χ² against their own pdfs and against the
//! analytic interpolated densities `f / ∫f` (with a deliberately wrong pdf, the staircase of
//! the same values, that must fail), 10⁶-point round trips, ∫pdf = 1, special inputs, the
//! three kinds of storage giving the same bits, and the typed errors.
//!
//! χ² protocol (Mitsuba 3's, as `tests/warp_chi2.rs`): 10⁶ samples from `Pcg32` with a fixed
//! seed per run, 101 bins on [0, 1] and 101 × 101 cells on [0, 1]², cells expecting < 5
//! pooled, α = 0.01 Šidák-corrected over the `PASSING_TESTS` runs expected to pass.
#![cfg(feature = "alloc")]

#[path = "support/chi2.rs"]
mod chi2_support;
use chi2_support::assert_chi2_verdict;

use glam::{UVec2, Vec2};
use vzorek::Error;
use vzorek::chi2::{Chi2Failure, Chi2Report, Chi2Test, Interval, UnitSquare};
use vzorek::distribution::{
    PiecewiseConstant1D, PiecewiseConstant2D, PiecewiseLinear1D, PiecewiseLinear2D,
    storage_words_linear, storage_words_linear_2d,
};
use vzorek::rng::Pcg32;

const PASSING_TESTS: usize = 8;

const VALUES_1D: [f32; 7] = [0.0, 1.0, 3.0, 0.5, 0.0, 0.0, 2.0];
/// A 4 × 3 grid of vertex values, with a zero corner and a zero row segment.
const GRID: [f32; 12] = [0.0, 1.0, 2.0, 0.5, 3.0, 0.0, 0.0, 1.0, 1.0, 2.0, 4.0, 0.25];

fn protocol(seed: u64) -> Chi2Test {
    Chi2Test {
        seed,
        tests: PASSING_TESTS,
        ..Chi2Test::default()
    }
}

fn assert_rejected(report: &Chi2Report, what: &str) {
    if std::env::var_os("CHI2_VERBOSE").is_some() {
        eprintln!("{what} (wrong): {:?}", report.outcome);
    }
    assert!(
        matches!(report.verdict, Err(Chi2Failure::Rejected { .. })),
        "{what}: {:?}",
        report.verdict
    );
}

/// `f(x)`: the linear interpolation of `values` at `x ∈ [0, 1]`.
fn interpolate(values: &[f32], x: f64) -> f64 {
    let n = values.len() - 1;
    let k = ((x * n as f64) as usize).min(n - 1);
    let t = x * n as f64 - k as f64;
    (1.0 - t) * values[k] as f64 + t * values[k + 1] as f64
}

/// The bilinear interpolation of the grid at `p`.
fn interpolate_2d(columns: usize, rows: usize, values: &[f32], p: Vec2) -> f64 {
    let (x, y) = (p.x as f64, p.y as f64);
    let j = ((y * (rows - 1) as f64) as usize).min(rows - 2);
    let ty = y * (rows - 1) as f64 - j as f64;
    let row = |r: usize| &values[r * columns..(r + 1) * columns];
    (1.0 - ty) * interpolate(row(j), x) + ty * interpolate(row(j + 1), x)
}

#[test]
fn piecewise_linear_1d_follows_its_pdf_and_the_interpolated_density() {
    let p = PiecewiseLinear1D::from_values(&VALUES_1D).unwrap();
    let unit = Interval::new(0.0, 1.0, 101).unwrap();
    let report = protocol(1).run(&unit, |rng| p.sample(rng.next_f32()).0, |x| p.pdf(x));
    assert_chi2_verdict(&report, "1D against its pdf");
    let integral = p.integral();
    let exact = |x: f32| (interpolate(&VALUES_1D, x as f64) / integral) as f32;
    let report = protocol(2).run(&unit, |rng| p.sample(rng.next_f32()).0, exact);
    assert_chi2_verdict(&report, "1D against f/∫f");
    // Full 32-bit inputs reach the same density.
    let report = protocol(3).run(&unit, |rng| p.sample_bits(rng.next_u32()).0, exact);
    assert_chi2_verdict(&report, "1D sample_bits against f/∫f");
}

#[test]
fn piecewise_linear_1d_against_the_staircase_of_its_values_is_rejected() {
    let p = PiecewiseLinear1D::from_values(&VALUES_1D).unwrap();
    // The piecewise-constant density of the interval averages: same mass per interval,
    // flat inside.
    let averages: Vec<f32> = VALUES_1D.windows(2).map(|w| 0.5 * (w[0] + w[1])).collect();
    let staircase = PiecewiseConstant1D::from_values(&averages).unwrap();
    let unit = Interval::new(0.0, 1.0, 101).unwrap();
    let report = protocol(4).run(
        &unit,
        |rng| p.sample(rng.next_f32()).0,
        |x| staircase.pdf(x),
    );
    assert_rejected(&report, "1D against the staircase");
}

#[test]
fn piecewise_linear_2d_follows_its_pdf_and_the_bilinear_density() {
    let p = PiecewiseLinear2D::from_values(4, 3, &GRID).unwrap();
    let square = UnitSquare::new(101, 101).unwrap();
    let uniform = |rng: &mut Pcg32| Vec2::new(rng.next_f32(), rng.next_f32());
    let report = protocol(5).run(&square, |rng| p.sample(uniform(rng)).0, |q| p.pdf(q));
    assert_chi2_verdict(&report, "2D against its pdf");
    let integral = p.integral();
    let exact = |q: Vec2| (interpolate_2d(4, 3, &GRID, q) / integral) as f32;
    let report = protocol(6).run(&square, |rng| p.sample(uniform(rng)).0, exact);
    assert_chi2_verdict(&report, "2D against f/∫f");
    let bits = |rng: &mut Pcg32| UVec2::new(rng.next_u32(), rng.next_u32());
    let report = protocol(7).run(&square, |rng| p.sample_bits(bits(rng)).0, exact);
    assert_chi2_verdict(&report, "2D sample_bits against f/∫f");
    // A larger, smooth grid: f = 1 + sin²(3x) cos²(2y) on 17 × 9 vertices.
    let (columns, rows) = (17, 9);
    let smooth: Vec<f32> = (0..rows)
        .flat_map(|j| {
            (0..columns).map(move |i| {
                let (x, y) = (i as f32 / 16.0, j as f32 / 8.0);
                1.0 + (3.0 * x).sin().powi(2) * (2.0 * y).cos().powi(2)
            })
        })
        .collect();
    let q = PiecewiseLinear2D::from_values(columns, rows, &smooth).unwrap();
    let exact = |p: Vec2| (interpolate_2d(columns, rows, &smooth, p) / q.integral()) as f32;
    let report = protocol(8).run(&square, |rng| q.sample(uniform(rng)).0, exact);
    assert_chi2_verdict(&report, "2D smooth grid against f/∫f");
}

#[test]
fn piecewise_linear_2d_against_the_staircase_of_its_cells_is_rejected() {
    let p = PiecewiseLinear2D::from_values(4, 3, &GRID).unwrap();
    let cells: Vec<f32> = (0..2)
        .flat_map(|j| {
            (0..3).map(move |i| {
                let at = |c: usize, r: usize| GRID[r * 4 + c];
                0.25 * (at(i, j) + at(i + 1, j) + at(i, j + 1) + at(i + 1, j + 1))
            })
        })
        .collect();
    let staircase = PiecewiseConstant2D::from_values(3, 2, &cells).unwrap();
    let square = UnitSquare::new(101, 101).unwrap();
    let report = protocol(9).run(
        &square,
        |rng| p.sample(Vec2::new(rng.next_f32(), rng.next_f32())).0,
        |q| staircase.pdf(q),
    );
    assert_rejected(&report, "2D against the staircase");
}

#[test]
fn pdfs_integrate_to_one() {
    let p = PiecewiseLinear1D::from_values(&VALUES_1D).unwrap();
    let n = 1_000_000;
    let sum: f64 = (0..n)
        .map(|i| p.pdf(((i as f64 + 0.5) / n as f64) as f32) as f64)
        .sum();
    assert!(
        (sum / n as f64 - 1.0).abs() < 1e-4,
        "1D ∫pdf = {}",
        sum / n as f64
    );
    let q = PiecewiseLinear2D::from_values(4, 3, &GRID).unwrap();
    let m = 2000;
    let mut sum = 0.0;
    for i in 0..m {
        for j in 0..m {
            let point = Vec2::new(
                ((i as f64 + 0.5) / m as f64) as f32,
                ((j as f64 + 0.5) / m as f64) as f32,
            );
            sum += q.pdf(point) as f64;
        }
    }
    let integral = sum / (m * m) as f64;
    assert!((integral - 1.0).abs() < 1e-4, "2D ∫pdf = {integral}");
}

#[test]
fn samples_invert_back_to_their_u_over_a_million_points() {
    let p = PiecewiseLinear1D::from_values(&VALUES_1D).unwrap();
    let q = PiecewiseLinear2D::from_values(4, 3, &GRID).unwrap();
    let mut rng = Pcg32::new(11, 12);
    let (mut worst_1d, mut worst_2d) = (0.0f32, 0.0f32);
    for _ in 0..1_000_000 {
        let u = Vec2::new(rng.next_f32(), rng.next_f32());
        let (x, _) = p.sample(u.x);
        worst_1d = worst_1d.max((p.invert(x) - u.x).abs());
        let (point, _) = q.sample(u);
        worst_2d = worst_2d.max((q.invert(point) - u).abs().max_element());
    }
    assert!(
        worst_1d <= 1e-5,
        "1D worst |invert(sample(u)) − u| = {worst_1d}"
    );
    assert!(
        worst_2d <= 1e-5,
        "2D worst |invert(sample(u)) − u| = {worst_2d}"
    );
}

#[test]
fn zero_area_intervals_and_cells_are_never_sampled() {
    // VALUES_1D is zero on [4/6, 5/6]; the grid below is zero for x ≤ 1/3 in every row.
    // Neither is ever sampled, and every sample has a positive pdf.
    let p = PiecewiseLinear1D::from_values(&VALUES_1D).unwrap();
    let q = PiecewiseLinear2D::from_values(
        4,
        3,
        &[0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 1.0, 1.0],
    )
    .unwrap();
    let mut rng = Pcg32::new(13, 14);
    for _ in 0..200_000 {
        let (x, pdf) = p.sample_bits(rng.next_u32());
        assert!(
            !(4.0 / 6.0..=5.0 / 6.0).contains(&x) && pdf > 0.0,
            "{x} {pdf}"
        );
        let (point, pdf) = q.sample_bits(UVec2::new(rng.next_u32(), rng.next_u32()));
        assert!(point.x > 1.0 / 3.0 && pdf > 0.0, "{point} {pdf}");
    }
}

#[test]
fn special_inputs_give_points_inside_with_positive_pdf() {
    let specials = [
        0.0,
        -0.0,
        f32::from_bits(1),
        1.0e-30,
        0.5,
        vzorek::ONE_MINUS_EPSILON,
        1.0,
        2.0,
        -1.0,
        f32::NAN,
        f32::INFINITY,
        f32::NEG_INFINITY,
        f32::MAX,
    ];
    let bits = [0u32, 1, 0x8000_0000, 0xffff_ff00, u32::MAX - 1, u32::MAX];
    let p = PiecewiseLinear1D::from_values(&VALUES_1D).unwrap();
    let q = PiecewiseLinear2D::from_values(4, 3, &GRID).unwrap();
    for &a in &specials {
        let (x, pdf) = p.sample(a);
        assert!(
            (0.0..1.0).contains(&x) && pdf > 0.0 && pdf.is_finite(),
            "1D {a}: {x} {pdf}"
        );
        assert!((0.0..1.0).contains(&p.invert(a)));
        assert!(p.pdf(a).is_finite() && p.pdf(a) >= 0.0);
        for &b in &specials {
            let u = Vec2::new(a, b);
            let (point, pdf) = q.sample(u);
            assert!(
                (0.0..1.0).contains(&point.x) && (0.0..1.0).contains(&point.y),
                "2D {u}: {point}"
            );
            assert!(pdf > 0.0 && pdf.is_finite(), "2D {u}: {point} pdf {pdf}");
            let back = q.invert(u);
            assert!(
                (0.0..1.0).contains(&back.x) && (0.0..1.0).contains(&back.y),
                "{u} -> {back}"
            );
            assert!(q.pdf(u).is_finite() && q.pdf(u) >= 0.0);
        }
    }
    for &a in &bits {
        let (x, pdf) = p.sample_bits(a);
        assert!(
            (0.0..1.0).contains(&x) && pdf > 0.0,
            "1D bits {a:#x}: {x} {pdf}"
        );
        for &b in &bits {
            let (point, pdf) = q.sample_bits(UVec2::new(a, b));
            assert!(
                point.x < 1.0 && point.y < 1.0 && pdf > 0.0,
                "2D bits: {point} {pdf}"
            );
        }
    }
}

#[test]
fn heapless_borrowed_and_vec_storage_give_the_same_bits_and_samples_carry_their_pdf() {
    const WORDS_1D: usize = storage_words_linear(7);
    const WORDS_2D: usize = storage_words_linear_2d(4, 3);
    let vec = PiecewiseLinear1D::from_values(&VALUES_1D).unwrap();
    let owned =
        PiecewiseLinear1D::new_in(&VALUES_1D, heapless::Vec::<u32, WORDS_1D>::new()).unwrap();
    let mut buffer = [0u32; WORDS_1D];
    let borrowed = PiecewiseLinear1D::new_in(&VALUES_1D, &mut buffer[..]).unwrap();
    let vec_2d = PiecewiseLinear2D::from_values(4, 3, &GRID).unwrap();
    let owned_2d =
        PiecewiseLinear2D::new_in(4, 3, &GRID, heapless::Vec::<u32, WORDS_2D>::new()).unwrap();
    let mut buffer_2d = [0u32; WORDS_2D];
    let borrowed_2d = PiecewiseLinear2D::new_in(4, 3, &GRID, &mut buffer_2d[..]).unwrap();
    let mut rng = Pcg32::new(15, 16);
    for _ in 0..10_000 {
        let u = rng.next_u32();
        let a = vec.sample_bits(u);
        assert_eq!(a.1, vec.pdf(a.0), "the sample's pdf is pdf(x)");
        assert_eq!(a, owned.sample_bits(u));
        assert_eq!(a, borrowed.sample_bits(u));
        let u = UVec2::new(rng.next_u32(), rng.next_u32());
        let a = vec_2d.sample_bits(u);
        assert_eq!(a.1, vec_2d.pdf(a.0), "the sample's pdf is pdf(p)");
        assert_eq!(a, owned_2d.sample_bits(u));
        assert_eq!(a, borrowed_2d.sample_bits(u));
    }
}

#[test]
fn bad_input_gets_typed_errors_naming_what_is_wrong() {
    let e = PiecewiseLinear1D::from_values(&[]).unwrap_err();
    assert!(matches!(e, Error::Invalid { what: "values", .. }), "{e:?}");
    let e = PiecewiseLinear1D::from_values(&[1.0, f32::INFINITY]).unwrap_err();
    assert!(
        matches!(
            e,
            Error::NonFinite {
                what: "values",
                index: 1,
                ..
            }
        ),
        "{e:?}"
    );
    let e = PiecewiseLinear1D::from_values(&[0.0, 0.0, 0.0]).unwrap_err();
    assert!(matches!(e, Error::ZeroTotal { .. }), "{e:?}");
    let mut small = [0u32; 5];
    let e = PiecewiseLinear1D::new_in(&[1.0, 2.0, 3.0], &mut small[..]).unwrap_err();
    assert!(
        matches!(
            e,
            Error::CapacityExceeded {
                needed: 9,
                capacity: 5,
                ..
            }
        ),
        "{e:?}"
    );

    let e = PiecewiseLinear2D::from_values(3, 0, &[]).unwrap_err();
    assert!(matches!(e, Error::Invalid { .. }), "zero rows: {e:?}");
    let e = PiecewiseLinear2D::from_values(1, 4, &[1.0; 4]).unwrap_err();
    assert!(matches!(e, Error::Invalid { .. }), "one column: {e:?}");
    let e = PiecewiseLinear2D::from_values(2, 2, &[1.0; 3]).unwrap_err();
    assert!(
        matches!(
            e,
            Error::SizeMismatch {
                expected: 4,
                actual: 3,
                ..
            }
        ),
        "{e:?}"
    );
    let e = PiecewiseLinear2D::from_values(2, 3, &[1.0, 1.0, 1.0, -1.0, 1.0, 1.0]).unwrap_err();
    assert!(
        matches!(
            e,
            Error::Negative {
                what: "values",
                index: 3,
                ..
            }
        ),
        "{e:?}"
    );
    let e = PiecewiseLinear2D::from_values(2, 2, &[0.0; 4]).unwrap_err();
    assert!(matches!(e, Error::ZeroTotal { .. }), "{e:?}");
    let mut small = [0u32; 8];
    let e = PiecewiseLinear2D::new_in(2, 2, &[1.0; 4], &mut small[..]).unwrap_err();
    assert!(
        matches!(e, Error::CapacityExceeded { needed: 12, .. }),
        "{e:?}"
    );
}
