//! The stratified estimator.

use super::running::{Estimate, RunningStats};

/// The stratified estimate `⟨I⟩ = Σₖ Vₖ · m̄ₖ` of `∫ f` over a domain split into strata of
/// volumes `Vₖ`, from the statistics of `f` at uniform samples inside each stratum, with
/// variance `Σₖ Vₖ² · σₖ² / nₖ`.
///
/// With one sample per stratum (`nₖ = 1`) the per-stratum variances cannot be estimated; the
/// returned standard error is then 0 and only `value` is meaningful. For equal strata
/// `Vₖ = V / K` and `nₖ = N / K` the variance is never larger than plain Monte Carlo's with
/// N samples (it drops the between-strata part of the variance).
///
/// Returns `None` for no strata or a stratum without samples.
///
/// ```
/// use vzorek::estimate::{stratified, RunningStats};
/// // ∫₀¹ x dx with two strata [0, ½) and [½, 1).
/// let low: RunningStats = [0.1, 0.2, 0.3, 0.4].into_iter().collect();
/// let high: RunningStats = [0.6, 0.7, 0.8, 0.9].into_iter().collect();
/// let est = stratified(&[(0.5, low), (0.5, high)]).unwrap();
/// assert!((est.value - 0.5).abs() < 1e-12);
/// ```
pub fn stratified(strata: &[(f64, RunningStats)]) -> Option<Estimate> {
    if strata.is_empty() {
        return None;
    }
    let (mut value, mut variance, mut count) = (0.0, 0.0, 0u64);
    for (volume, stats) in strata {
        if stats.count() == 0 {
            return None;
        }
        value += volume * stats.mean();
        variance += volume * volume * stats.variance() / stats.count() as f64;
        count += stats.count();
    }
    Some(Estimate {
        value,
        standard_error: libm::sqrt(variance),
        count,
    })
}
