//! Resampled importance sampling is unbiased, and the plausible mistakes are not.
//!
//! Every case estimates a known 1D integral `I = ∫₀¹ f` with [`RUNS`] independent
//! RIS estimates `f(Y) · W` (fixed seeds) and compares the mean with `I` in standard errors
//! (the sample standard deviation over √RUNS). Passing cases must lie within `z_critical`,
//! the two-sided normal quantile at the Šidák-corrected level for a family-wise α = 10⁻³
//! over all [`PASSING_CASES`]; the wrong variants must lie beyond it (they are biased by
//! 10 % or more, hundreds of standard errors).
//!
//! The source density is poor on purpose: `p(x) = 1.5 − x` puts most candidates where
//! `f(x) = 4x³` is small.

#[path = "support/quantile.rs"]
mod quantile;
use quantile::two_sided_z;
use vzorek::chi2::sidak_alpha;
use vzorek::estimate::{
    Reservoir, balance_mis_weight, pairwise_mis_weight_canonical, pairwise_mis_weight_neighbour,
    resampling_weight, support_mis_weight,
};
use vzorek::rng::Pcg32;

/// Independent RIS estimates per case.
const RUNS: usize = 200_000;
/// Cases that must pass: 3 candidate counts + 2 zero target + capping + 3 reuse MIS + the
/// named bias of `1/M` + Talbot.
const PASSING_CASES: usize = 11;

/// The integrand, `∫₀¹ 4x³ = 1`.
fn f(x: f32) -> f32 {
    4.0 * x * x * x
}

/// A target close to but not proportional to `f`.
fn target(x: f32) -> f32 {
    x * x + 0.05
}

/// The poor source density `1.5 − x` on [0, 1) and its inverse CDF.
fn source_pdf(x: f32) -> f32 {
    1.5 - x
}

fn sample_source(u: f32) -> f32 {
    (1.5 - (2.25 - 2.0 * u).sqrt()).clamp(0.0, vzorek::ONE_MINUS_EPSILON)
}

fn z_critical() -> f64 {
    two_sided_z(sidak_alpha(1e-3, PASSING_CASES))
}

/// `(mean − expected) / standard error` of `estimate` over [`RUNS`] runs.
fn z_score(seed: u64, expected: f64, mut estimate: impl FnMut(&mut Pcg32) -> f32) -> f64 {
    let mut rng = Pcg32::new(seed, 0x2e57);
    let (mut sum, mut sum_sq) = (0.0f64, 0.0f64);
    for _ in 0..RUNS {
        let e = f64::from(estimate(&mut rng));
        assert!(e.is_finite(), "an estimate was {e}");
        sum += e;
        sum_sq += e * e;
    }
    let n = RUNS as f64;
    let mean = sum / n;
    let variance = (sum_sq - sum * mean) / (n - 1.0);
    let z = (mean - expected) / (variance / n).sqrt();
    eprintln!("seed {seed}: mean {mean:.5} (expected {expected}), z = {z:.2}");
    z
}

/// A RIS reservoir over `m` candidates from the source density, for target `p̂`.
fn ris(m: u32, rng: &mut Pcg32, p_hat: impl Fn(f32) -> f32) -> Reservoir<f32> {
    let mut r = Reservoir::new();
    for _ in 0..m {
        let x = sample_source(rng.next_f32());
        r.update(x, p_hat(x) / source_pdf(x), rng.next_f32());
    }
    r
}

fn estimate(r: &Reservoir<f32>, f: impl Fn(f32) -> f32, p_hat: impl Fn(f32) -> f32) -> f32 {
    r.selected()
        .map_or(0.0, |&y| f(y) * r.contribution_weight(p_hat(y)))
}

#[test]
fn ris_with_1_4_and_32_candidates_from_a_poor_source_is_unbiased() {
    for (seed, m) in [(1, 1), (2, 4), (3, 32)] {
        let z = z_score(seed, 1.0, |rng| estimate(&ris(m, rng, target), f, target));
        assert!(z.abs() < z_critical(), "M = {m}: z = {z:.2}");
    }
}

#[test]
fn ris_without_the_one_over_m_is_biased() {
    for (seed, m) in [(11, 4), (12, 32)] {
        let z = z_score(seed, 1.0, |rng| {
            let r = ris(m, rng, target);
            // Wrong: W = Σw / p̂(Y), which estimates M · I.
            r.selected().map_or(0.0, |&y| {
                f(y) * r.contribution_weight_premultiplied(target(y))
            })
        });
        assert!(
            z.abs() > z_critical(),
            "M = {m}: the wrong W passed, z = {z:.2}"
        );
    }
}

/// RTXDI PR #42's edge case: candidates whose target is 0 still count in M. Here
/// `p̂ = f = 0` on [0, ½), where the source puts ¾ of its candidates.
#[test]
fn zero_target_candidates_count_in_m_and_the_estimate_stays_unbiased() {
    let half = |x: f32| if x < 0.5 { 0.0 } else { x * x };
    let g = |x: f32| if x < 0.5 { 0.0 } else { 8.0 * x * x * x };
    // ∫_{½}^1 8x³ = 2 (1 − 1/16) = 1.875.
    let expected = 1.875;
    let z = z_score(21, expected, |rng| estimate(&ris(4, rng, half), g, half));
    assert!(z.abs() < z_critical(), "counted: z = {z:.2}");
    // Wrong: M counts only the candidates of positive target.
    let z_wrong = z_score(22, expected, |rng| {
        let mut r = Reservoir::new();
        let mut positive = 0;
        for _ in 0..4 {
            let x = sample_source(rng.next_f32());
            positive += u32::from(half(x) > 0.0);
            r.update(x, half(x) / source_pdf(x), rng.next_f32());
        }
        let wrong = Reservoir::from_parts(
            r.selected().copied().unwrap_or(0.0),
            r.selected_weight(),
            r.weight_sum(),
            positive,
        );
        estimate(&wrong, g, half)
    });
    assert!(
        z_wrong.abs() > z_critical(),
        "uncounted passed: z = {z_wrong:.2}"
    );
    // Merged: two reservoirs of M = 2 over the same target; one that holds nothing (both
    // candidates in the zero region, 9/16 of the time) still adds its M.
    let z_merged = z_score(23, expected, |rng| {
        let mut a = ris(2, rng, half);
        a.merge_same_target(&ris(2, rng, half), rng.next_f32());
        assert_eq!(a.count(), 4);
        estimate(&a, g, half)
    });
    assert!(z_merged.abs() < z_critical(), "merged: z = {z_merged:.2}");
}

/// Temporal reuse with M-capping: a history reservoir of 64 candidates merged into a
/// current one of 2, the history capped to 20 × 2 = 40. [`Reservoir::cap_count`] keeps
/// `W` and scales `Σw`, so the MIS weights `Mᵢ / ΣM` sum to 1; capping only the count
/// (keeping the history's full `Σw` as its merge weight) inflates the result by 66/42.
#[test]
fn m_capping_keeps_temporal_reuse_unbiased_and_capping_only_the_count_does_not() {
    let combined = |rng: &mut Pcg32, right: bool| {
        let mut current = ris(2, rng, target);
        let mut history = ris(64, rng, target);
        if right {
            history.cap_count(40);
            current.merge_same_target(&history, rng.next_f32());
            estimate(&current, f, target)
        } else {
            // Wrong: the merge weight is the uncapped Σw, M is counted after capping.
            current.merge(&history, history.weight_sum(), rng.next_f32());
            let wrong = Reservoir::from_parts(
                current.selected().copied().unwrap_or(0.0),
                current.selected_weight(),
                current.weight_sum(),
                2 + 40,
            );
            estimate(&wrong, f, target)
        }
    };
    let z = z_score(31, 1.0, |rng| combined(rng, true));
    assert!(z.abs() < z_critical(), "capped: z = {z:.2}");
    let z_wrong = z_score(32, 1.0, |rng| combined(rng, false));
    assert!(
        z_wrong.abs() > z_critical(),
        "wrong cap passed: z = {z_wrong:.2}"
    );
}

/// The neighbour's target, 0 on [0, 0.6): its reservoir can never hold such a sample.
fn neighbour_target(x: f32) -> f32 {
    if x < 0.6 { 0.0 } else { 2.0 * x }
}

/// Spatial reuse of one neighbour whose target's support is smaller than the canonical
/// pixel's. The MIS weights see both targets at each sample.
#[derive(Clone, Copy, Debug)]
enum ReuseMis {
    Balance,
    Pairwise,
    Support,
    /// ReSTIR's original `Mᵢ / ΣM`: biased here (it darkens [0, 0.6)).
    UniformCount,
}

fn spatial_reuse(rng: &mut Pcg32, mis: ReuseMis) -> f32 {
    let (mc, mn) = (4u32, 4u32);
    let canonical = ris(mc, rng, target);
    let neighbour = ris(mn, rng, neighbour_target);
    let counts = [mc as f32, mn as f32];
    let mut combined = Reservoir::new();
    for (index, r, p_hat_own) in [
        (0usize, &canonical, target as fn(f32) -> f32),
        (1, &neighbour, neighbour_target),
    ] {
        let Some(&y) = r.selected() else {
            combined.merge(r, 0.0, 0.0); // counts its M, adds no weight
            continue;
        };
        let targets = [target(y), neighbour_target(y)];
        let w_own = r.contribution_weight(p_hat_own(y));
        let m = match mis {
            ReuseMis::Balance => balance_mis_weight(index, &targets, &counts),
            ReuseMis::Support => support_mis_weight(index, &targets, &counts),
            ReuseMis::Pairwise if index == 0 => {
                pairwise_mis_weight_canonical(targets[0], &targets[1..])
            }
            ReuseMis::Pairwise => pairwise_mis_weight_neighbour(1, targets[1], targets[0]),
            ReuseMis::UniformCount => counts[index] / (counts[0] + counts[1]),
        };
        combined.merge(r, m * target(y) * w_own, rng.next_f32());
    }
    combined.selected().map_or(0.0, |&y| {
        f(y) * combined.contribution_weight_premultiplied(target(y))
    })
}

#[test]
fn spatial_reuse_with_balance_pairwise_and_support_mis_is_unbiased() {
    for (seed, mis) in [
        (41, ReuseMis::Balance),
        (42, ReuseMis::Pairwise),
        (43, ReuseMis::Support),
    ] {
        let z = z_score(seed, 1.0, |rng| spatial_reuse(rng, mis));
        assert!(z.abs() < z_critical(), "{mis:?}: z = {z:.2}");
    }
}

#[test]
fn spatial_reuse_with_uniform_count_weights_is_biased_where_supports_differ() {
    // On [0, 0.6) only the canonical pixel's M = 4 of ΣM = 8 reaches y: ∫₀^0.6 4x³ = 0.1296
    // is weighted ½, so the mean is 1 − 0.0648, tens of standard errors below 1 — and
    // exactly that (the named bias) within the same tolerance.
    let z = z_score(44, 1.0, |rng| spatial_reuse(rng, ReuseMis::UniformCount));
    assert!(z < -z_critical(), "1/M passed: z = {z:.2}");
    let z_named = z_score(45, 1.0 - 0.0648, |rng| {
        spatial_reuse(rng, ReuseMis::UniformCount)
    });
    assert!(
        z_named.abs() < z_critical(),
        "bias not as named: z = {z_named:.2}"
    );
}

/// Multiple importance resampling (Talbot et al. 2005): candidates alternately from the
/// uniform density and the poor source, each weighted `m p̂ / p` with the balance heuristic
/// over the candidates' densities; then `W = Σw / p̂(Y)`.
#[test]
fn ris_from_two_source_pdfs_with_balance_weights_is_unbiased() {
    let z = z_score(51, 1.0, |rng| {
        const M: usize = 6;
        let mut r = Reservoir::new();
        for j in 0..M {
            let from_uniform = j % 2 == 0;
            let u = rng.next_f32();
            let x = if from_uniform { u } else { sample_source(u) };
            let densities: [f32; M] =
                core::array::from_fn(|k| if k % 2 == 0 { 1.0 } else { source_pdf(x) });
            let m = balance_mis_weight(j, &densities, &[]);
            let p = densities[j];
            r.update(x, resampling_weight(target(x), p, m), rng.next_f32());
        }
        r.selected().map_or(0.0, |&y| {
            f(y) * r.contribution_weight_premultiplied(target(y))
        })
    });
    assert!(z.abs() < z_critical(), "z = {z:.2}");
}
