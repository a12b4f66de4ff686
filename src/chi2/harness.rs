//! The χ² histogram harness: does a sampler's output follow its claimed pdf?
//!
//! The protocol follows Mitsuba 3's `ChiSquareTest` (written here from its description):
//! draw `N` samples, histogram them over a grid of cells of a [`Domain`], integrate the pdf
//! over every cell (4 × 4 Gauss–Legendre points per cell, on `subdivisions²` sub-cells) to
//! get the expected counts, pool cells expecting fewer than 5 samples, and run Pearson's
//! test ([`pearson_test`]); reject when the p-value is below the per-test level
//! [`sidak_alpha`]`(α, tests)`. Defaults: `N = 10⁶`, `α = 0.01`, one test, resolution 101
//! (51 × 101 on the sphere, through the domain's constructor).
//!
//! Before the statistic is even computed, the run fails on a sample outside the domain, a
//! pdf that is negative or not finite, a sample in a cell whose pdf integrates to 0, and a
//! pdf whose total integral is not within `integral_tolerance` (10⁻³) of 1.

use alloc::format;
use alloc::string::String;
use alloc::vec;
use alloc::vec::Vec;
use core::fmt;

use super::domain::Domain;
use super::stats::{Chi2Outcome, pearson_test, sidak_alpha};
use crate::rng::Pcg32;

/// Nodes and weights of the 4-point Gauss–Legendre rule on `[0, 1]`
/// (`(1 ± √(3/7 ∓ (2/7)√(6/5)))/2`, weights `(18 ± √30)/72`). Exact for polynomials of
/// degree ≤ 7.
const GAUSS_LEGENDRE_4: [(f64, f64); 4] = [
    (0.069_431_844_202_973_71, 0.173_927_422_568_726_93),
    (0.330_009_478_207_571_87, 0.326_072_577_431_273_07),
    (0.669_990_521_792_428_1, 0.326_072_577_431_273_07),
    (0.930_568_155_797_026_3, 0.173_927_422_568_726_93),
];

/// The settings of a χ² run. [`Chi2Test::default`] is the reference protocol.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Chi2Test {
    /// Number of samples drawn (default 10⁶).
    pub samples: usize,
    /// Seed of the [`Pcg32`] handed to the sampler (default 1).
    pub seed: u64,
    /// Overall significance level `α` (default 0.01).
    pub alpha: f64,
    /// How many tests share `α` (Šidák correction; default 1).
    pub tests: usize,
    /// Cells expecting fewer samples than this are pooled (default 5).
    pub min_expected: f64,
    /// Each cell is split into `subdivisions²` sub-cells for integration (default 1).
    pub subdivisions: usize,
    /// How far from 1 the pdf's integral may be (default 10⁻³).
    pub integral_tolerance: f64,
}

impl Default for Chi2Test {
    fn default() -> Chi2Test {
        Chi2Test {
            samples: 1_000_000,
            seed: 1,
            alpha: 0.01,
            tests: 1,
            min_expected: 5.0,
            subdivisions: 1,
            integral_tolerance: 1.0e-3,
        }
    }
}

/// Why a χ² run rejected the sampler.
#[derive(Debug, Clone, PartialEq)]
pub enum Chi2Failure {
    /// Sample number `index` (from 0) is outside the domain.
    OutsideDomain {
        /// Which sample.
        index: usize,
        /// The sample, formatted with `{:?}`.
        point: String,
    },
    /// The pdf is negative or not finite at an integration point of `cell`.
    InvalidPdf {
        /// Which cell (row-major: `row · columns + column`).
        cell: usize,
        /// The value returned.
        value: f64,
    },
    /// `observed` samples fell in `cell`, whose pdf integrates to 0.
    SampleInZeroPdfCell {
        /// Which cell.
        cell: usize,
        /// How many samples it got.
        observed: f64,
    },
    /// The pdf integrates to `integral` over the domain, not 1.
    PdfNotNormalized {
        /// `∫ pdf` over the domain.
        integral: f64,
    },
    /// Fewer than two cells remained after pooling.
    TooFewCells,
    /// The histogram does not follow the pdf: `p_value < alpha_per_test`.
    Rejected {
        /// The Pearson statistic, its degrees of freedom and the p-value.
        outcome: Chi2Outcome,
        /// The Šidák-corrected level the p-value was compared with.
        alpha_per_test: f64,
    },
}

impl fmt::Display for Chi2Failure {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Chi2Failure::OutsideDomain { index, point } => {
                write!(f, "sample {index} = {point} is outside the domain")
            }
            Chi2Failure::InvalidPdf { cell, value } => {
                write!(f, "pdf is {value} (negative or not finite) in cell {cell}")
            }
            Chi2Failure::SampleInZeroPdfCell { cell, observed } => {
                write!(f, "{observed} samples in cell {cell}, where the pdf is 0")
            }
            Chi2Failure::PdfNotNormalized { integral } => {
                write!(f, "the pdf integrates to {integral}, not 1")
            }
            Chi2Failure::TooFewCells => write!(f, "fewer than two cells after pooling"),
            Chi2Failure::Rejected {
                outcome,
                alpha_per_test,
            } => write!(
                f,
                "χ² = {:.1} with {} degrees of freedom: p = {:.3e} < {alpha_per_test:.3e}",
                outcome.statistic, outcome.degrees_of_freedom, outcome.p_value
            ),
        }
    }
}

/// What a χ² run measured: the histogram, the expected counts, and the verdict.
#[derive(Debug, Clone, PartialEq)]
pub struct Chi2Report {
    /// Samples per cell, row-major (`row · columns + column`).
    pub observed: Vec<f64>,
    /// `N · ∫_cell pdf` per cell.
    pub expected: Vec<f64>,
    /// `∫ pdf` over the whole domain.
    pub pdf_integral: f64,
    /// The Pearson test, when it got that far.
    pub outcome: Option<Chi2Outcome>,
    /// The Šidák-corrected per-test level.
    pub alpha_per_test: f64,
    /// `Ok` when the sampler follows its pdf.
    pub verdict: Result<(), Chi2Failure>,
}

impl Chi2Report {
    /// Whether the sampler passed.
    pub fn passed(&self) -> bool {
        self.verdict.is_ok()
    }
}

impl Chi2Test {
    /// Draws [`Chi2Test::samples`] points with `sampler`, and tests them against `pdf` over
    /// `domain`.
    ///
    /// `sampler` gets a [`Pcg32`] seeded with [`Chi2Test::seed`]; `pdf` is the claimed
    /// density in the domain's measure (area for [`super::Disk`], solid angle for
    /// [`super::SphericalZone`], …).
    ///
    /// ```
    /// use glam::Vec2;
    /// use vzorek::chi2::{Chi2Test, Disk};
    /// use vzorek::warp::{pdf_uniform_disk, sample_uniform_disk_concentric};
    ///
    /// let test = Chi2Test { samples: 100_000, ..Chi2Test::default() };
    /// let disk = Disk::new(31, 31).unwrap();
    /// let right = test.run(
    ///     &disk,
    ///     |rng| sample_uniform_disk_concentric(Vec2::new(rng.next_f32(), rng.next_f32())),
    ///     pdf_uniform_disk,
    /// );
    /// assert!(right.passed(), "{:?}", right.verdict);
    ///
    /// // The WRONG disk of Křivánek's notes, r = u₂, claims the same pdf but clusters at the centre.
    /// let wrong = test.run(
    ///     &disk,
    ///     |rng| {
    ///         let (r, phi) = (rng.next_f32(), core::f32::consts::TAU * rng.next_f32());
    ///         Vec2::new(r * phi.cos(), r * phi.sin())
    ///     },
    ///     pdf_uniform_disk,
    /// );
    /// assert!(!wrong.passed());
    /// ```
    pub fn run<D, S, F, P>(&self, domain: &D, sampler: S, pdf: F) -> Chi2Report
    where
        D: Domain,
        S: FnMut(&mut Pcg32) -> D::Point,
        F: Fn(D::Point) -> P,
        P: Into<f64>,
    {
        let (columns, rows) = domain.resolution();
        let alpha_per_test = sidak_alpha(self.alpha, self.tests);
        let mut report = Chi2Report {
            observed: vec![0.0; columns * rows],
            expected: vec![0.0; columns * rows],
            pdf_integral: 0.0,
            outcome: None,
            alpha_per_test,
            verdict: Ok(()),
        };
        report.verdict = self.fill_and_judge(domain, sampler, pdf, &mut report);
        report
    }

    fn fill_and_judge<D, S, F, P>(
        &self,
        domain: &D,
        sampler: S,
        pdf: F,
        report: &mut Chi2Report,
    ) -> Result<(), Chi2Failure>
    where
        D: Domain,
        S: FnMut(&mut Pcg32) -> D::Point,
        F: Fn(D::Point) -> P,
        P: Into<f64>,
    {
        histogram(
            domain,
            sampler,
            self.samples,
            self.seed,
            &mut report.observed,
        )?;
        let integral =
            integrate_cells(domain, &pdf, self.subdivisions.max(1), &mut report.expected)?;
        report.pdf_integral = integral;
        for (cell, (&observed, expected)) in
            report.observed.iter().zip(&mut report.expected).enumerate()
        {
            if *expected <= 0.0 && observed > 0.0 {
                return Err(Chi2Failure::SampleInZeroPdfCell { cell, observed });
            }
            *expected *= self.samples as f64;
        }
        if integral.is_nan() || (integral - 1.0).abs() > self.integral_tolerance {
            return Err(Chi2Failure::PdfNotNormalized { integral });
        }
        let mut scratch = vec![0usize; report.observed.len()];
        let outcome = pearson_test(
            &report.observed,
            &report.expected,
            self.min_expected,
            &mut scratch,
        )
        .ok_or(Chi2Failure::TooFewCells)?;
        report.outcome = Some(outcome);
        if outcome.p_value < report.alpha_per_test {
            return Err(Chi2Failure::Rejected {
                outcome,
                alpha_per_test: report.alpha_per_test,
            });
        }
        Ok(())
    }
}

/// The row-major cell of parameter `(s, t)` in a `columns × rows` grid.
fn cell_of(s: f64, t: f64, columns: usize, rows: usize) -> usize {
    let column = ((s * columns as f64) as usize).min(columns - 1);
    let row = ((t * rows as f64) as usize).min(rows - 1);
    row * columns + column
}

/// Counts `samples` draws of `sampler` per cell.
fn histogram<D, S>(
    domain: &D,
    mut sampler: S,
    samples: usize,
    seed: u64,
    counts: &mut [f64],
) -> Result<(), Chi2Failure>
where
    D: Domain,
    S: FnMut(&mut Pcg32) -> D::Point,
{
    let (columns, rows) = domain.resolution();
    let mut rng = Pcg32::new(seed, 0x5eed);
    for index in 0..samples {
        let point = sampler(&mut rng);
        let Some((s, t)) = domain.locate(point) else {
            return Err(Chi2Failure::OutsideDomain {
                index,
                point: format!("{point:?}"),
            });
        };
        counts[cell_of(s, t, columns, rows)] += 1.0;
    }
    Ok(())
}

/// Writes `∫_cell pdf` into `integrals` (row-major) and returns the total.
fn integrate_cells<D, F, P>(
    domain: &D,
    pdf: &F,
    subdivisions: usize,
    integrals: &mut [f64],
) -> Result<f64, Chi2Failure>
where
    D: Domain,
    F: Fn(D::Point) -> P,
    P: Into<f64>,
{
    let (columns, rows) = domain.resolution();
    let (ds, dt) = (
        1.0 / (columns * subdivisions) as f64,
        1.0 / (rows * subdivisions) as f64,
    );
    let mut total = 0.0;
    for row in 0..rows {
        for column in 0..columns {
            let cell = row * columns + column;
            let mut sum = 0.0;
            for sub in 0..subdivisions * subdivisions {
                let s0 = (column * subdivisions + sub % subdivisions) as f64 * ds;
                let t0 = (row * subdivisions + sub / subdivisions) as f64 * dt;
                for &(ns, ws) in &GAUSS_LEGENDRE_4 {
                    for &(nt, wt) in &GAUSS_LEGENDRE_4 {
                        let (point, jacobian) = domain.point_at(s0 + ns * ds, t0 + nt * dt);
                        let value: f64 = pdf(point).into();
                        if !(value.is_finite() && value >= 0.0) {
                            return Err(Chi2Failure::InvalidPdf { cell, value });
                        }
                        sum += ws * wt * value * jacobian;
                    }
                }
            }
            integrals[cell] = sum * ds * dt;
            total += integrals[cell];
        }
    }
    Ok(total)
}
