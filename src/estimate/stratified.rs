//! The stratified estimator.

use super::running::{Estimate, RunningStats};
use crate::Error;

/// The stratified estimate `⟨I⟩ = Σₖ Vₖ · m̄ₖ` of `∫ f` over a domain split into strata of
/// volumes `Vₖ`, from the statistics of `f` at uniform samples inside each stratum, with
/// variance `Σₖ Vₖ² · s²ₖ / nₖ` (`s²ₖ` the unbiased sample variance of stratum k).
///
/// Every stratum needs at least **two** samples: with one, `s²ₖ` cannot be estimated, and
/// counting it as 0 (as a naive sum does) reports a standard error too small by the whole
/// contribution of those strata. So:
///
/// * no strata: [`Error::Empty`];
/// * a stratum with fewer than two samples: [`Error::TooFewSamples`] naming it (`index`,
///   `count`, `needed: 2`), never a standard error that leaves it out.
///
/// With one sample per stratum (the jittered sampling of Křivánek's notes), take the value from
/// [`stratified_value`] and the error bar from independent replicates (e.g. re-randomized
/// strata or scrambles, one [`RunningStats`] over the replicates' values). For equal strata
/// `Vₖ = V / K` and `nₖ = N / K` the variance is never larger than plain Monte Carlo's with
/// N samples (it drops the between-strata part of the variance).
///
/// ```
/// use vzorek::{Error, estimate::{stratified, RunningStats}};
/// // ∫₀¹ x dx with two strata [0, ½) and [½, 1).
/// let low: RunningStats = [0.1, 0.2, 0.3, 0.4].into_iter().collect();
/// let high: RunningStats = [0.6, 0.7, 0.8, 0.9].into_iter().collect();
/// let est = stratified(&[(0.5, low), (0.5, high)]).unwrap();
/// assert!((est.value - 0.5).abs() < 1e-12);
/// // One sample in a stratum: no standard error can be given.
/// let single: RunningStats = [0.7].into_iter().collect();
/// assert_eq!(
///     stratified(&[(0.5, low), (0.5, single)]).unwrap_err(),
///     Error::TooFewSamples { what: "stratum", index: 1, count: 1, needed: 2 }
/// );
/// ```
pub fn stratified(strata: &[(f64, RunningStats)]) -> Result<Estimate, Error> {
    check_strata(strata, 2)?;
    let (mut value, mut variance, mut count) = (0.0, 0.0, 0u64);
    for (volume, stats) in strata {
        value += volume * stats.mean();
        variance += volume * volume * stats.variance() / stats.count() as f64;
        count += stats.count();
    }
    Ok(Estimate {
        value,
        standard_error: libm::sqrt(variance),
        count,
    })
}

/// The value `Σₖ Vₖ · m̄ₖ` of [`stratified`] alone, which one sample per stratum suffices
/// for. Errors: [`Error::Empty`] for no strata, [`Error::TooFewSamples`] for an empty stratum.
///
/// ```
/// use vzorek::estimate::{stratified_value, RunningStats};
/// let strata: Vec<(f64, RunningStats)> =
///     [0.1, 0.35, 0.6, 0.85].iter().map(|&x| (0.25, [x].into_iter().collect())).collect();
/// assert!((stratified_value(&strata).unwrap() - 0.475).abs() < 1e-12);
/// ```
pub fn stratified_value(strata: &[(f64, RunningStats)]) -> Result<f64, Error> {
    check_strata(strata, 1)?;
    Ok(strata
        .iter()
        .map(|(volume, stats)| volume * stats.mean())
        .sum())
}

fn check_strata(strata: &[(f64, RunningStats)], needed: u64) -> Result<(), Error> {
    if strata.is_empty() {
        return Err(Error::Empty { what: "strata" });
    }
    match strata.iter().position(|(_, stats)| stats.count() < needed) {
        Some(index) => Err(Error::TooFewSamples {
            what: "stratum",
            index,
            count: strata[index].1.count(),
            needed,
        }),
        None => Ok(()),
    }
}
