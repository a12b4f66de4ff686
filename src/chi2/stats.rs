//! The statistics under the χ² harness: Pearson's statistic with pooling of sparse cells,
//! the χ² survival function through the regularised incomplete gamma function, and the
//! Šidák correction for running many tests at one overall significance level.
//!
//! The incomplete gamma function follows the classic split (series for `x < a + 1`,
//! Lentz's continued fraction otherwise) described in Press et al., *Numerical Recipes*, §6.2;
//! written here from the formulas:
//!
//! * series: `P(a, x) = e^{-x} x^a / Γ(a) · Σₙ xⁿ / (a (a+1) ⋯ (a+n))`
//! * continued fraction: `Q(a, x) = e^{-x} x^a / Γ(a) · 1/(x+1-a- 1·(1-a)/(x+3-a- 2·(2-a)/(x+5-a- ⋯)))`

/// Pearson's χ² statistic of observed against expected cell counts, with sparse cells pooled.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Chi2Outcome {
    /// `Σ (O − E)² / E` over the pooled cells.
    pub statistic: f64,
    /// Degrees of freedom: the number of pooled cells minus one.
    pub degrees_of_freedom: usize,
    /// `P(χ²_dof ≥ statistic)`: small values mean the samples do not follow the density.
    pub p_value: f64,
}

/// The regularised upper incomplete gamma function `Q(a, x) = Γ(a, x) / Γ(a)` for `a > 0`,
/// `x ≥ 0`, to about 1e-14 relative accuracy.
///
/// Returns 1 for `x ≤ 0` and NaN for `a ≤ 0` or NaN input.
///
/// ```
/// use vzorek::chi2::regularized_gamma_q;
/// // Q(1, x) = e^{-x}
/// assert!((regularized_gamma_q(1.0, 2.0) - (-2.0f64).exp()).abs() < 1e-14);
/// ```
pub fn regularized_gamma_q(a: f64, x: f64) -> f64 {
    if a.is_nan() || x.is_nan() || a <= 0.0 {
        return f64::NAN;
    }
    if x <= 0.0 {
        return 1.0;
    }
    if x.is_infinite() {
        return 0.0;
    }
    // log of the common prefactor e^{-x} x^a / Γ(a)
    let log_prefactor = -x + a * libm::log(x) - libm::lgamma(a);
    if x < a + 1.0 {
        1.0 - libm::exp(log_prefactor) * lower_series(a, x)
    } else {
        libm::exp(log_prefactor) * upper_continued_fraction(a, x)
    }
}

/// `Σₙ xⁿ / (a (a+1) ⋯ (a+n))`, converging fast for `x < a + 1`.
fn lower_series(a: f64, x: f64) -> f64 {
    let mut term = 1.0 / a;
    let mut sum = term;
    let mut denominator = a;
    for _ in 0..10_000 {
        denominator += 1.0;
        term *= x / denominator;
        sum += term;
        if term.abs() < sum.abs() * 1e-16 {
            break;
        }
    }
    sum
}

/// The continued fraction for `Γ(a, x) e^{x} x^{-a}`, evaluated by the modified Lentz method.
fn upper_continued_fraction(a: f64, x: f64) -> f64 {
    const TINY: f64 = 1e-300;
    let mut b = x + 1.0 - a;
    let mut c = 1.0 / TINY;
    let mut d = 1.0 / b;
    let mut h = d;
    for i in 1..10_000 {
        let an = -(i as f64) * (i as f64 - a);
        b += 2.0;
        d = an * d + b;
        if d.abs() < TINY {
            d = TINY;
        }
        c = b + an / c;
        if c.abs() < TINY {
            c = TINY;
        }
        d = 1.0 / d;
        let delta = d * c;
        h *= delta;
        if (delta - 1.0).abs() < 1e-16 {
            break;
        }
    }
    h
}

/// The χ² survival function: `P(χ²_k ≥ statistic) = Q(k/2, statistic/2)`.
///
/// ```
/// use vzorek::chi2::chi2_survival;
/// // For one degree of freedom, the 95 % quantile is 3.841458820694124.
/// assert!((chi2_survival(3.841458820694124, 1) - 0.05).abs() < 1e-12);
/// ```
pub fn chi2_survival(statistic: f64, degrees_of_freedom: usize) -> f64 {
    if degrees_of_freedom == 0 {
        return 1.0;
    }
    regularized_gamma_q(degrees_of_freedom as f64 / 2.0, statistic / 2.0)
}

/// The per-test significance level that keeps the chance of *any* false rejection among
/// `tests` independent tests at `alpha`: `1 − (1 − α)^{1/tests}` (Šidák, 1967).
///
/// ```
/// let a = vzorek::chi2::sidak_alpha(0.01, 10);
/// assert!((1.0 - (1.0 - a).powi(10) - 0.01).abs() < 1e-15);
/// ```
pub fn sidak_alpha(alpha: f64, tests: usize) -> f64 {
    let tests = tests.max(1) as f64;
    1.0 - libm::pow(1.0 - alpha, 1.0 / tests)
}

/// Pearson's χ² test of `observed` counts against `expected` counts, cell by cell.
///
/// Cells are visited in order of increasing expected count and merged until each pooled
/// cell expects at least `min_expected` samples (5 is the usual rule); a trailing remainder
/// is merged into the last pooled cell. The statistic `Σ (O − E)² / E` over the pooled cells
/// has `cells − 1` degrees of freedom (a pooled cell always expects more than 0, whatever
/// `min_expected`). Cells with zero expected count must also have zero
/// observed count; the caller checks that (a sample in a zero-pdf cell is a failure by
/// itself, whatever the statistic says).
///
/// `scratch` must hold `observed.len()` indices; it is used to sort the cells without
/// allocating. Returns `None` when the lengths disagree or fewer than two pooled cells remain.
///
/// ```
/// use vzorek::chi2::pearson_test;
/// let observed = [98.0, 102.0, 100.0, 100.0];
/// let expected = [100.0; 4];
/// let mut scratch = [0usize; 4];
/// let outcome = pearson_test(&observed, &expected, 5.0, &mut scratch).unwrap();
/// assert_eq!(outcome.degrees_of_freedom, 3);
/// assert!(outcome.p_value > 0.9);
/// ```
pub fn pearson_test(
    observed: &[f64],
    expected: &[f64],
    min_expected: f64,
    scratch: &mut [usize],
) -> Option<Chi2Outcome> {
    let n = observed.len();
    if expected.len() != n || scratch.len() < n {
        return None;
    }
    let order = &mut scratch[..n];
    for (i, slot) in order.iter_mut().enumerate() {
        *slot = i;
    }
    order.sort_unstable_by(|&i, &j| expected[i].total_cmp(&expected[j]));
    let (statistic, cells) = pooled_statistic(order, observed, expected, min_expected)?;
    if cells < 2 {
        return None;
    }
    let degrees_of_freedom = cells - 1;
    Some(Chi2Outcome {
        statistic,
        degrees_of_freedom,
        p_value: chi2_survival(statistic, degrees_of_freedom),
    })
}

/// Pearson's statistic `Σ (O − E)² / E` and the number of pooled cells, visiting the cells
/// in `order` and closing a pooled cell once it expects at least `min_expected` (and more
/// than 0); a remainder is folded into the last closed cell. `None` if no cell closes
/// although some count remains.
fn pooled_statistic(
    order: &[usize],
    observed: &[f64],
    expected: &[f64],
    min_expected: f64,
) -> Option<(f64, usize)> {
    let mut statistic = 0.0;
    let mut cells = 0usize;
    let (mut pooled_observed, mut pooled_expected) = (0.0, 0.0);
    // The last closed cell, so a small remainder can be folded back into it.
    let (mut last_observed, mut last_expected) = (0.0, 0.0);
    for &i in order.iter() {
        pooled_observed += observed[i];
        pooled_expected += expected[i];
        // `> 0` too: with `min_expected ≤ 0`, a cell expecting nothing must not close on its
        // own (its term would be 0/0); it merges into the next one instead.
        if pooled_expected > 0.0 && pooled_expected >= min_expected {
            statistic += pearson_term(pooled_observed, pooled_expected);
            cells += 1;
            last_observed = pooled_observed;
            last_expected = pooled_expected;
            pooled_observed = 0.0;
            pooled_expected = 0.0;
        }
    }
    if pooled_expected > 0.0 || pooled_observed > 0.0 {
        if cells == 0 {
            return None;
        }
        statistic -= pearson_term(last_observed, last_expected);
        statistic += pearson_term(
            last_observed + pooled_observed,
            last_expected + pooled_expected,
        );
    }
    Some((statistic, cells))
}

fn pearson_term(observed: f64, expected: f64) -> f64 {
    let d = observed - expected;
    d * d / expected
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gamma_q_matches_closed_forms() {
        for &x in &[0.0, 0.1, 0.5, 1.0, 2.5, 7.0, 30.0, 200.0] {
            // Q(1, x) = e^{-x}
            let q1 = regularized_gamma_q(1.0, x);
            assert!((q1 - libm::exp(-x)).abs() < 1e-13, "Q(1,{x}) = {q1}");
            // Q(1/2, x) = erfc(√x)
            let qh = regularized_gamma_q(0.5, x);
            assert!(
                (qh - libm::erfc(libm::sqrt(x))).abs() < 1e-13,
                "Q(1/2,{x}) = {qh}"
            );
            // Q(2, x) = (1 + x) e^{-x}
            let q2 = regularized_gamma_q(2.0, x);
            assert!((q2 - (1.0 + x) * libm::exp(-x)).abs() < 1e-13);
        }
    }

    #[test]
    fn chi2_survival_matches_tabulated_quantiles() {
        // (dof, 99 % quantile) from standard χ² tables.
        for &(k, q) in &[
            (1, 6.634896601021214),
            (10, 23.209251158954356),
            (100, 135.80672317102676),
            (1000, 1106.969),
        ] {
            let p = chi2_survival(q, k);
            assert!((p - 0.01).abs() < 2e-5, "dof {k}: p = {p}");
        }
    }

    #[test]
    fn pooling_merges_sparse_cells_and_rejects_a_wrong_distribution() {
        let expected = [1.0, 1.0, 1.0, 1.0, 1.0, 1000.0, 1000.0];
        let good = [1.0, 0.0, 2.0, 1.0, 1.0, 1010.0, 990.0];
        let bad = [1.0, 0.0, 2.0, 1.0, 1.0, 1200.0, 800.0];
        let mut scratch = [0usize; 7];
        let g = pearson_test(&good, &expected, 5.0, &mut scratch).unwrap();
        assert_eq!(g.degrees_of_freedom, 2);
        assert!(g.p_value > 0.1, "{g:?}");
        let b = pearson_test(&bad, &expected, 5.0, &mut scratch).unwrap();
        assert!(b.p_value < 1e-6, "{b:?}");
        assert!(pearson_test(&good, &expected[..3], 5.0, &mut scratch).is_none());
    }

    #[test]
    fn sidak_alpha_is_below_the_overall_alpha() {
        assert!((sidak_alpha(0.01, 1) - 0.01).abs() < 1e-15);
        let a = sidak_alpha(0.01, 50);
        assert!(a < 0.01 / 49.0 && a > 0.01 / 51.0);
    }
}
