//! Multiple importance sampling weights (Veach and Guibas, *Optimally Combining Sampling
//! Techniques for Monte Carlo Rendering*, SIGGRAPH 1995).
//!
//! A sample `x` drawn from technique `f` (density `p_f`) while technique `g` (density `p_g`)
//! could also have produced it is weighted by `w_f(x)`; the weights of all techniques sum to
//! 1 wherever any density is positive, which keeps the combined estimator unbiased.
//!
//! Conventions, for every `f32` input: an infinite chosen density (a delta lobe, a point
//! light) gives weight 1; an infinite other density gives 0; a chosen density that is 0,
//! negative or NaN gives 0; an other density that is negative or NaN counts as 0.

/// Sanitised density: NaN and negatives are 0.
#[inline]
fn density(pdf: f32) -> f32 {
    if pdf > 0.0 { pdf } else { 0.0 }
}

/// The balance heuristic for one sample from each of two techniques:
/// `w = p_chosen / (p_chosen + p_other)`.
///
/// ```
/// use vzorek::estimate::balance_heuristic;
/// assert_eq!(balance_heuristic(3.0, 1.0), 0.75);
/// assert_eq!(balance_heuristic(f32::INFINITY, 5.0), 1.0);
/// assert_eq!(balance_heuristic(0.0, 0.0), 0.0);
/// ```
#[inline]
pub fn balance_heuristic(pdf_chosen: f32, pdf_other: f32) -> f32 {
    balance_heuristic_n(1, pdf_chosen, 1, pdf_other)
}

/// The balance heuristic with sample counts: `w = n_f p_f / (n_f p_f + n_g p_g)`.
///
/// ```
/// use vzorek::estimate::balance_heuristic_n;
/// assert_eq!(balance_heuristic_n(1, 1.0, 3, 1.0), 0.25);
/// ```
pub fn balance_heuristic_n(n_chosen: u32, pdf_chosen: f32, n_other: u32, pdf_other: f32) -> f32 {
    power_heuristic_n(n_chosen, pdf_chosen, n_other, pdf_other, 1.0)
}

/// The power heuristic with exponent β = 2 for one sample from each technique:
/// `w = p_chosen² / (p_chosen² + p_other²)`. Returns 1 when `p_chosen` is infinite (as
/// PBRT's `PowerHeuristic` does), 0 when it is zero.
///
/// ```
/// use vzorek::estimate::power_heuristic;
/// assert_eq!(power_heuristic(3.0, 1.0), 0.9);
/// assert_eq!(power_heuristic(f32::INFINITY, 1.0), 1.0);
/// assert_eq!(power_heuristic(1.0, f32::INFINITY), 0.0);
/// // Densities whose squares overflow f32 still give the right weight.
/// assert_eq!(power_heuristic(1e30, 1e30), 0.5);
/// ```
#[inline]
pub fn power_heuristic(pdf_chosen: f32, pdf_other: f32) -> f32 {
    // `power_heuristic_n(1, p_f, 1, p_g, 2.0)` with the counts and β folded in (bit for bit the
    // same: `1 · p` is exact), short enough to inline into a renderer's MIS weights.
    let (chosen, other) = (density(pdf_chosen) as f64, density(pdf_other) as f64);
    if chosen == f64::INFINITY {
        return 1.0;
    }
    if chosen == 0.0 || other == f64::INFINITY {
        return 0.0;
    }
    let ratio = other / chosen;
    (1.0 / (1.0 + ratio * ratio)) as f32
}

/// The general power heuristic `w = (n_f p_f)^β / ((n_f p_f)^β + (n_g p_g)^β)` for `β > 0`
/// (β = 1 is the balance heuristic; a `beta` that is not positive and finite is taken as 2).
///
/// Computed as `1 / (1 + r^β)` with `r = n_g p_g / (n_f p_f)`, in `f64`, so neither large
/// densities nor large β overflow. The conventions of the module docs apply (an infinite
/// chosen density gives 1).
///
/// ```
/// use vzorek::estimate::power_heuristic_n;
/// assert_eq!(power_heuristic_n(1, 1.0, 1, 1.0, 3.0), 0.5);
/// assert!((power_heuristic_n(2, 1.0, 1, 1.0, 2.0) - 0.8).abs() < 1e-7);
/// ```
pub fn power_heuristic_n(
    n_chosen: u32,
    pdf_chosen: f32,
    n_other: u32,
    pdf_other: f32,
    beta: f32,
) -> f32 {
    let beta = if beta > 0.0 && beta.is_finite() {
        beta as f64
    } else {
        2.0
    };
    // A technique with no samples contributes nothing (and 0 · ∞ must not become NaN).
    let weighted = |n: u32, pdf: f32| {
        if n == 0 {
            0.0
        } else {
            n as f64 * density(pdf) as f64
        }
    };
    let (chosen, other) = (weighted(n_chosen, pdf_chosen), weighted(n_other, pdf_other));
    if chosen == f64::INFINITY {
        return 1.0;
    }
    if chosen == 0.0 || other == f64::INFINITY {
        return 0.0;
    }
    let ratio = other / chosen;
    // β = 2 (the power heuristic proper) squares by one multiplication, which is correctly
    // rounded and much cheaper than `pow`.
    let powered = if beta == 2.0 {
        ratio * ratio
    } else {
        libm::pow(ratio, beta)
    };
    let weight = 1.0 / (1.0 + powered);
    weight as f32
}
