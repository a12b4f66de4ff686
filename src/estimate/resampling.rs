//! Generalised resampled importance sampling (GRIS; Lin et al. 2022, *Generalized
//! resampled importance sampling: foundations of ReSTIR*, SIGGRAPH): the resampling weight
//! and the MIS weights that combine samples from different techniques or domains.
//!
//! GRIS resamples one `Y` among samples `X₁ … X_k`, each with an unbiased contribution
//! weight `Wᵢ` (RIS: `1/p(Xᵢ)` for a plain sample; [`crate::estimate::Reservoir::contribution_weight`]
//! for a reservoir's), by the weights `wᵢ = mᵢ(Xᵢ) · p̂(Xᵢ) · Wᵢ` ([`resampling_weight`]), and
//! gives `Y` the contribution weight `W = Σw / p̂(Y)`
//! ([`crate::estimate::Reservoir::contribution_weight_premultiplied`]). The estimate
//! `f(Y) · W` of `∫ f` is **unbiased** when, at every `y` where `p̂(y) > 0`,
//!
//! 1. the MIS weights form a partition of unity, `Σᵢ mᵢ(y) = 1`, and
//! 2. `mᵢ(y) = 0` wherever technique `i` cannot produce `y`.
//!
//! For reservoirs of other pixels, `p̂ᵢ` is that pixel's target expressed at `y` (after the
//! shift map, with its Jacobian); a target that is 0 at `y` must give `mᵢ(y) = 0`.
//!
//! | combination | MIS weight `mᵢ(y)` | bias |
//! |---|---|---|
//! | candidates from source pdfs `pᵢ` (Talbot et al. 2005) | [`balance_mis_weight`] over the `pᵢ(y)` | unbiased |
//! | reservoirs, generalised balance heuristic (Lin et al. 2022) | [`balance_mis_weight`]: `cᵢ p̂ᵢ(y) / Σ cⱼ p̂ⱼ(y)`, confidences `cᵢ = Mᵢ` | unbiased, cost O(k²) target evaluations |
//! | reservoirs, pairwise MIS (Bitterli 2022, PhD thesis) | [`pairwise_mis_weight_canonical`], [`pairwise_mis_weight_neighbour`] | unbiased, O(k) |
//! | reservoirs, counts over the support (Bitterli et al. 2020, Alg. 6, `Z`) | [`support_mis_weight`]: `cᵢ [p̂ᵢ(y) > 0] / Σ cⱼ [p̂ⱼ(y) > 0]` | unbiased, more variance than balance |
//! | reservoirs, plain `1/M` (`Mᵢ / Σ Mⱼ`, Bitterli et al. 2020, Alg. 4) | `cᵢ / Σ cⱼ` with [`crate::estimate::Reservoir::contribution_weight`] | **biased** when the targets' supports differ: at a `y` that only some techniques reach, the weights sum to `Σ_{reach} Mⱼ / Σ Mⱼ < 1`, so the estimate loses that fraction of `∫ f` there (darkening at edges and shadows); unbiased when all supports agree |
//!
//! Conventions for every `f32` input: densities, targets and confidences that are NaN or
//! negative count as 0, `+∞` counts as `f32::MAX`; sums are taken in `f64`, so no finite
//! input overflows. A `chosen` index out of range gives weight 0, and so does a chosen
//! technique of zero density; missing confidences (a shorter slice) are 1.

/// `max(x, 0)` with NaN as 0 and `+∞` as `f32::MAX`, widened to `f64`.
#[inline]
fn nonnegative(x: f32) -> f64 {
    if x > 0.0 {
        f64::from(x.min(f32::MAX))
    } else {
        0.0
    }
}

/// The confidence of technique `i`: `confidences[i]`, or 1 beyond the slice.
#[inline]
fn confidence(confidences: &[f32], i: usize) -> f64 {
    confidences.get(i).map_or(1.0, |&c| nonnegative(c))
}

/// The GRIS resampling weight `w = m · p̂ / p` of a candidate with MIS weight `m`, target
/// `p̂` and source density `p` (for a sample carrying a contribution weight `W` instead of
/// a density, pass `1/W`, or multiply `m · p̂ · W` yourself). Returns 0 when `p` is not
/// positive, when `m` or `p̂` is not positive, and when the weight overflows; the
/// reservoir would drop such weights anyway.
///
/// ```
/// use vzorek::estimate::resampling_weight;
/// assert_eq!(resampling_weight(2.0, 0.5, 0.25), 1.0);
/// assert_eq!(resampling_weight(2.0, 0.0, 1.0), 0.0);
/// ```
#[inline]
pub fn resampling_weight(target: f32, source_pdf: f32, mis_weight: f32) -> f32 {
    if source_pdf.is_nan() || source_pdf <= 0.0 {
        return 0.0;
    }
    let w = nonnegative(mis_weight) * nonnegative(target) / f64::from(source_pdf.min(f32::MAX));
    if w <= f64::from(f32::MAX) {
        w as f32
    } else {
        0.0
    }
}

/// The (generalised) balance heuristic over `k` techniques:
/// `m_chosen = c_chosen d_chosen / Σⱼ cⱼ dⱼ`, with densities `dⱼ` of all techniques at the
/// chosen sample and confidences `cⱼ` (an empty slice: all 1).
///
/// For RIS candidates drawn from different source pdfs (one technique per candidate), the
/// `dⱼ` are the source pdfs `pⱼ(y)` (Talbot et al. 2005); for reservoirs of different pixels,
/// the targets `p̂ⱼ(y)` and `cⱼ = Mⱼ` (Lin et al. 2022). Unbiased: the weights sum to
/// 1 wherever some density is positive, and a technique of density 0 gets 0. Returns 0 when
/// every weighted density is 0.
///
/// ```
/// use vzorek::estimate::balance_mis_weight;
/// assert_eq!(balance_mis_weight(0, &[1.0, 3.0], &[]), 0.25);
/// assert_eq!(balance_mis_weight(1, &[1.0, 3.0], &[3.0, 1.0]), 0.5);
/// assert_eq!(balance_mis_weight(2, &[1.0, 3.0], &[]), 0.0); // out of range
/// ```
pub fn balance_mis_weight(chosen: usize, densities: &[f32], confidences: &[f32]) -> f32 {
    let Some(&d) = densities.get(chosen) else {
        return 0.0;
    };
    let numerator = confidence(confidences, chosen) * nonnegative(d);
    if numerator <= 0.0 {
        return 0.0;
    }
    let total: f64 = densities
        .iter()
        .enumerate()
        .map(|(j, &dj)| confidence(confidences, j) * nonnegative(dj))
        .sum();
    (numerator / total).min(1.0) as f32
}

/// The support-counting MIS weight `m_chosen = c_chosen / Σ_{j : p̂ⱼ(y) > 0} cⱼ`
/// (Bitterli et al. 2020, Alg. 6: `Z` counts only the reservoirs whose target reaches the
/// sample). Unbiased; 0 when the chosen target is 0 at `y`. With confidences `Mⱼ`, it is the
/// `1/Z` of that algorithm.
///
/// ```
/// use vzorek::estimate::support_mis_weight;
/// // Three reservoirs of M = 4, 4, 8; the second's target is 0 at y.
/// assert_eq!(support_mis_weight(0, &[0.3, 0.0, 2.0], &[4.0, 4.0, 8.0]), 4.0 / 12.0);
/// assert_eq!(support_mis_weight(1, &[0.3, 0.0, 2.0], &[4.0, 4.0, 8.0]), 0.0);
/// ```
pub fn support_mis_weight(chosen: usize, targets: &[f32], confidences: &[f32]) -> f32 {
    let Some(&t) = targets.get(chosen) else {
        return 0.0;
    };
    let numerator = confidence(confidences, chosen);
    if t.is_nan() || t <= 0.0 || numerator <= 0.0 {
        return 0.0;
    }
    let total: f64 = targets
        .iter()
        .enumerate()
        .filter(|&(_, &tj)| tj > 0.0)
        .map(|(j, _)| confidence(confidences, j))
        .sum();
    (numerator / total).min(1.0) as f32
}

/// Pairwise MIS, the canonical sample's weight (Bitterli 2022, PhD thesis, *Correlations
/// and reuse for fast and accurate physically based light transport*): with `k` neighbour
/// techniques, `m_c(y) = (1/k) Σⱼ (p̂_c(y)/k) / (p̂ⱼ(y) + p̂_c(y)/k)`, where
/// `canonical_target = p̂_c(y)` and `neighbour_targets[j] = p̂ⱼ(y)` at the canonical sample
/// `y`. `k = 0` gives 1. Together with [`pairwise_mis_weight_neighbour`] the weights sum to
/// 1 at every `y` (each pair `(c, j)` shares `1/k`), so the combination is unbiased, at
/// O(k) target evaluations instead of the balance heuristic's O(k²). A pair where both
/// targets are 0 gives its share to the canonical technique.
///
/// ```
/// use vzorek::estimate::{pairwise_mis_weight_canonical, pairwise_mis_weight_neighbour};
/// // Equal targets everywhere: 1/(k+1) each.
/// let c = pairwise_mis_weight_canonical(2.0, &[2.0, 2.0, 2.0]);
/// let n = pairwise_mis_weight_neighbour(3, 2.0, 2.0);
/// assert!((c - 0.25).abs() < 1e-7 && (n - 0.25).abs() < 1e-7);
/// ```
pub fn pairwise_mis_weight_canonical(canonical_target: f32, neighbour_targets: &[f32]) -> f32 {
    let k = neighbour_targets.len();
    if k == 0 {
        return 1.0;
    }
    let k = k as f64;
    let c = nonnegative(canonical_target) / k;
    let sum: f64 = neighbour_targets
        .iter()
        .map(|&t| {
            let denominator = nonnegative(t) + c;
            if denominator > 0.0 {
                c / denominator
            } else {
                1.0
            }
        })
        .sum();
    (sum / k).min(1.0) as f32
}

/// Pairwise MIS, a neighbour sample's weight (Bitterli 2022, PhD thesis): with `k`
/// neighbours, `mᵢ(y) = (1/k) · p̂ᵢ(y) / (p̂ᵢ(y) + p̂_c(y)/k)` at the neighbour's sample `y`
/// (`neighbour_target = p̂ᵢ(y)`, `canonical_target = p̂_c(y)`). 0 when `k = 0` or when
/// `p̂ᵢ(y) = 0`. See [`pairwise_mis_weight_canonical`].
///
/// ```
/// use vzorek::estimate::pairwise_mis_weight_neighbour;
/// // The canonical target is 0 at y: this pair's whole share 1/k goes to the neighbour.
/// assert_eq!(pairwise_mis_weight_neighbour(4, 1.0, 0.0), 0.25);
/// ```
pub fn pairwise_mis_weight_neighbour(
    neighbours: usize,
    neighbour_target: f32,
    canonical_target: f32,
) -> f32 {
    if neighbours == 0 {
        return 0.0;
    }
    let k = neighbours as f64;
    let t = nonnegative(neighbour_target);
    if t <= 0.0 {
        return 0.0;
    }
    (t / (t + nonnegative(canonical_target) / k) / k).min(1.0) as f32
}
