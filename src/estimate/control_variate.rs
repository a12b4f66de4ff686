//! Control variates: estimate `∫ f` as `∫ g + ⟨f − β g⟩` for a `g` whose integral is known.

use super::running::Estimate;

/// Running statistics of sample pairs `(f(Xᵢ), g(Xᵢ))` for the control-variate estimator
///
/// `⟨I⟩_β = (1/N) Σ (f(Xᵢ) − β g(Xᵢ)) + β G`,  with `G = ∫ g` known in closed form.
///
/// It is unbiased for every fixed `β`, with per-sample variance
/// `Var f − 2β Cov(f, g) + β² Var g`. Křivánek's notes use `β = 1`
/// (`∫(f − g) + ∫g`, [`ControlVariate::estimate_difference`]); the variance-minimising
/// coefficient is `β* = Cov(f, g) / Var g`, which multiplies the variance by `1 − ρ²`, where
/// `ρ` is the correlation of `f` and `g`.
///
/// **Bias of the estimated optimum.** [`ControlVariate::estimate_optimal`] uses `β̂`, estimated
/// from the *same* samples. `β̂` is correlated with `ḡ − G`, so
/// `E[β̂ (ḡ − G)] ≠ β* E[ḡ − G] = 0`: the estimate is biased, with a bias of order `1/N`
/// (it vanishes as N grows, and is small against the `1/√N` noise, but it does not average
/// out over many independent runs; for `f = x³`, `g = x` the mean error is −0.018 at N = 8
/// and −0.0034 at N = 32, see `tests/estimate.rs`). To stay unbiased, estimate `β` from a pilot run (or from
/// the previous pass of a progressive render) and pass it to [`ControlVariate::estimate`].
///
/// Pairs are accumulated with the bivariate form of Welford's update, and partial results
/// [`merge`](ControlVariate::merge) exactly.
///
/// ```
/// use vzorek::{estimate::ControlVariate, rng::Pcg32};
/// let mut rng = Pcg32::from_seed(7);
/// let mut cv = ControlVariate::new();
/// // f(x) = eˣ on [0, 1), g(x) = 1 + x with ∫g = 3/2.
/// for _ in 0..10_000 {
///     let x = rng.next_f64();
///     cv.push(libm::exp(x), 1.0 + x);
/// }
/// let plain = cv.estimate(1.5, 0.0);
/// let controlled = cv.estimate(1.5, cv.optimal_coefficient());
/// assert!(controlled.standard_error < 0.2 * plain.standard_error);
/// assert!((controlled.value - (core::f64::consts::E - 1.0)).abs() < 1e-3);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ControlVariate {
    count: u64,
    mean_f: f64,
    mean_g: f64,
    m2_f: f64,
    m2_g: f64,
    comoment: f64,
}

impl ControlVariate {
    /// No pairs yet.
    pub const fn new() -> ControlVariate {
        ControlVariate {
            count: 0,
            mean_f: 0.0,
            mean_g: 0.0,
            m2_f: 0.0,
            m2_g: 0.0,
            comoment: 0.0,
        }
    }

    /// Adds one pair `(f(Xᵢ), g(Xᵢ))` (already divided by the pdf if `Xᵢ` is not uniform).
    pub fn push(&mut self, f: f64, g: f64) {
        self.count += 1;
        let n = self.count as f64;
        let delta_f = f - self.mean_f;
        let delta_g = g - self.mean_g;
        self.mean_f += delta_f / n;
        self.mean_g += delta_g / n;
        self.m2_f += delta_f * (f - self.mean_f);
        self.m2_g += delta_g * (g - self.mean_g);
        self.comoment += delta_f * (g - self.mean_g);
    }

    /// The statistics of both sets of pairs together (Chan et al.'s pairwise update, applied to
    /// both second moments and the co-moment).
    pub fn merge(&self, other: &ControlVariate) -> ControlVariate {
        if other.count == 0 {
            return *self;
        }
        if self.count == 0 {
            return *other;
        }
        let count = self.count + other.count;
        let (na, nb, n) = (self.count as f64, other.count as f64, count as f64);
        let (df, dg) = (other.mean_f - self.mean_f, other.mean_g - self.mean_g);
        let w = na * nb / n;
        ControlVariate {
            count,
            mean_f: self.mean_f + df * (nb / n),
            mean_g: self.mean_g + dg * (nb / n),
            m2_f: self.m2_f + other.m2_f + df * df * w,
            m2_g: self.m2_g + other.m2_g + dg * dg * w,
            comoment: self.comoment + other.comoment + df * dg * w,
        }
    }

    /// How many pairs were pushed.
    pub const fn count(&self) -> u64 {
        self.count
    }

    /// Sample variance of `f` (`n − 1` denominator; 0 below two pairs).
    pub fn variance_f(&self) -> f64 {
        self.per_sample(self.m2_f)
    }

    /// Sample variance of `g`.
    pub fn variance_g(&self) -> f64 {
        self.per_sample(self.m2_g)
    }

    /// Sample covariance of `f` and `g`.
    pub fn covariance(&self) -> f64 {
        self.per_sample(self.comoment)
    }

    fn per_sample(&self, moment: f64) -> f64 {
        if self.count < 2 {
            0.0
        } else {
            moment / (self.count - 1) as f64
        }
    }

    /// The correlation `ρ = Cov(f, g) / √(Var f · Var g)`, 0 when either variance is 0.
    pub fn correlation(&self) -> f64 {
        let denominator = libm::sqrt(self.m2_f * self.m2_g);
        if denominator > 0.0 {
            self.comoment / denominator
        } else {
            0.0
        }
    }

    /// The variance-minimising coefficient `β̂ = Cov(f, g) / Var g` estimated from the pairs
    /// (0 when `g` did not vary).
    ///
    /// ```
    /// use vzorek::estimate::ControlVariate;
    /// let mut cv = ControlVariate::new();
    /// for x in [0.0, 1.0, 2.0, 3.0] {
    ///     cv.push(2.0 * x + 1.0, x); // f = 2g + 1: β* = 2, all variance removed
    /// }
    /// assert_eq!(cv.optimal_coefficient(), 2.0);
    /// assert_eq!(cv.variance_ratio(2.0), 0.0);
    /// assert_eq!(cv.estimate(1.5, 2.0).value, 4.0); // f̄ − 2 (ḡ − 1.5) = 4 − 0
    /// ```
    pub fn optimal_coefficient(&self) -> f64 {
        if self.m2_g > 0.0 {
            self.comoment / self.m2_g
        } else {
            0.0
        }
    }

    /// The per-sample variance of `f − β g` divided by that of `f`:
    /// `(Var f − 2β Cov + β² Var g) / Var f`; at `β = β*` this is `1 − ρ²`.
    pub fn variance_ratio(&self, beta: f64) -> f64 {
        if self.m2_f > 0.0 {
            (self.m2_f - 2.0 * beta * self.comoment + beta * beta * self.m2_g) / self.m2_f
        } else {
            1.0
        }
    }

    /// The unbiased estimate `f̄ − β (ḡ − G)` for a fixed `beta`, with its standard error
    /// `√((Var f − 2β Cov + β² Var g) / N)`.
    pub fn estimate(&self, integral_g: f64, beta: f64) -> Estimate {
        let residual = self.m2_f - 2.0 * beta * self.comoment + beta * beta * self.m2_g;
        let variance = self.per_sample(residual.max(0.0));
        Estimate {
            value: self.mean_f - beta * (self.mean_g - integral_g),
            standard_error: if self.count < 2 {
                0.0
            } else {
                libm::sqrt(variance / self.count as f64)
            },
            count: self.count,
        }
    }

    /// The form of Křivánek's notes, `β = 1`: `G + (1/N) Σ (f(Xᵢ) − g(Xᵢ))`. Unbiased.
    pub fn estimate_difference(&self, integral_g: f64) -> Estimate {
        self.estimate(integral_g, 1.0)
    }

    /// The estimate with `β = β̂` from the same samples. Biased by `O(1/N)`: see the type's
    /// documentation.
    pub fn estimate_optimal(&self, integral_g: f64) -> Estimate {
        self.estimate(integral_g, self.optimal_coefficient())
    }
}
