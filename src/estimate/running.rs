//! Running mean and variance (Welford), and the plain Monte Carlo estimate built on them.

/// Streaming mean and variance of a sequence of `f64` values, by Welford's update
/// (B. P. Welford, *Technometrics* 4(3), 1962):
///
/// `n ← n + 1`, `δ = x − m`, `m ← m + δ / n`, `M₂ ← M₂ + δ · (x − m)`,
///
/// so the sample variance is `M₂ / (n − 1)` without the cancellation of `Σx² − (Σx)²/n`.
/// Two partial results combine exactly with [`RunningStats::merge`] (Chan, Golub and
/// LeVeque, 1979), so a render split across threads or machines can pool its statistics.
///
/// ```
/// use vzorek::estimate::RunningStats;
/// let mut s = RunningStats::new();
/// for x in [2.0, 4.0, 4.0, 4.0, 5.0, 5.0, 7.0, 9.0] {
///     s.push(x);
/// }
/// assert_eq!(s.mean(), 5.0);
/// assert_eq!(s.population_variance(), 4.0);
/// assert!((s.variance() - 32.0 / 7.0).abs() < 1e-12);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct RunningStats {
    count: u64,
    mean: f64,
    m2: f64,
}

impl RunningStats {
    /// No values yet.
    pub const fn new() -> RunningStats {
        RunningStats {
            count: 0,
            mean: 0.0,
            m2: 0.0,
        }
    }

    /// Adds one value (Welford's update). Non-finite values are added as they are, so a NaN
    /// in the data shows up in the mean rather than being hidden.
    #[inline]
    pub fn push(&mut self, x: f64) {
        self.count += 1;
        let delta = x - self.mean;
        self.mean += delta / self.count as f64;
        self.m2 += delta * (x - self.mean);
    }

    /// The statistics of both sequences together:
    /// `n = n_a + n_b`, `δ = m_b − m_a`, `m = m_a + δ · n_b / n`,
    /// `M₂ = M₂_a + M₂_b + δ² · n_a · n_b / n`.
    ///
    /// ```
    /// use vzorek::estimate::RunningStats;
    /// let (mut a, mut b, mut all) = (RunningStats::new(), RunningStats::new(), RunningStats::new());
    /// for i in 0..10 { a.push(i as f64); all.push(i as f64); }
    /// for i in 10..25 { b.push(i as f64); all.push(i as f64); }
    /// let merged = a.merge(&b);
    /// assert_eq!(merged.count(), 25);
    /// assert!((merged.mean() - all.mean()).abs() < 1e-12);
    /// assert!((merged.variance() - all.variance()).abs() < 1e-9);
    /// ```
    pub fn merge(&self, other: &RunningStats) -> RunningStats {
        if other.count == 0 {
            return *self;
        }
        if self.count == 0 {
            return *other;
        }
        let count = self.count + other.count;
        let (na, nb, n) = (self.count as f64, other.count as f64, count as f64);
        let delta = other.mean - self.mean;
        RunningStats {
            count,
            mean: self.mean + delta * (nb / n),
            m2: self.m2 + other.m2 + delta * delta * (na * nb / n),
        }
    }

    /// How many values were pushed.
    pub const fn count(&self) -> u64 {
        self.count
    }

    /// The mean `m` (0 before any value): the plain Monte Carlo estimate when the values are
    /// `f(Xᵢ) / p(Xᵢ)`.
    pub const fn mean(&self) -> f64 {
        self.mean
    }

    /// The unbiased sample variance `M₂ / (n − 1)`; 0 for fewer than two values.
    pub fn variance(&self) -> f64 {
        if self.count < 2 {
            0.0
        } else {
            self.m2 / (self.count - 1) as f64
        }
    }

    /// The population variance `M₂ / n` (the second central moment); 0 when empty.
    pub fn population_variance(&self) -> f64 {
        if self.count == 0 {
            0.0
        } else {
            self.m2 / self.count as f64
        }
    }

    /// The standard error of the mean, `√(variance / n)`: the standard deviation of the
    /// Monte Carlo estimate [`RunningStats::mean`]. 0 for fewer than two values.
    pub fn standard_error(&self) -> f64 {
        if self.count < 2 {
            0.0
        } else {
            libm::sqrt(self.variance() / self.count as f64)
        }
    }

    /// The estimate with its standard error: `value` = the mean `m`, `standard_error` =
    /// `√(M₂ / ((n − 1) n))`, `count` = `n`.
    ///
    /// ```
    /// use vzorek::estimate::RunningStats;
    /// let stats: RunningStats = [1.0, 2.0, 3.0, 4.0].into_iter().collect();
    /// let e = stats.estimate();
    /// assert_eq!((e.value, e.count), (2.5, 4));
    /// assert!((e.standard_error - (5.0f64 / 12.0).sqrt()).abs() < 1e-15); // √((5/3) / 4)
    /// assert_eq!(RunningStats::new().estimate().standard_error, 0.0);
    /// ```
    pub fn estimate(&self) -> Estimate {
        Estimate {
            value: self.mean(),
            standard_error: self.standard_error(),
            count: self.count,
        }
    }
}

impl Extend<f64> for RunningStats {
    fn extend<I: IntoIterator<Item = f64>>(&mut self, values: I) {
        for x in values {
            self.push(x);
        }
    }
}

impl FromIterator<f64> for RunningStats {
    fn from_iter<I: IntoIterator<Item = f64>>(values: I) -> RunningStats {
        let mut stats = RunningStats::new();
        stats.extend(values);
        stats
    }
}

/// An estimate of an integral with its estimated standard error.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Estimate {
    /// The estimated value of the integral.
    pub value: f64,
    /// The estimated standard deviation of `value`.
    pub standard_error: f64,
    /// How many samples went into it.
    pub count: u64,
}

/// The plain Monte Carlo estimate `⟨I⟩ = (1/N) Σ f(Xᵢ) / p(Xᵢ)` of `∫ f`, from the weighted
/// values `f(Xᵢ) / p(Xᵢ)` (use [`crate::estimate::importance_weight`] to form them safely);
/// for uniform samples on a domain of volume V the weights are `V · f(Xᵢ)`.
///
/// ```
/// use vzorek::{estimate::monte_carlo, rng::Pcg32};
/// let mut rng = Pcg32::from_seed(1);
/// // ∫₀¹ 3x² dx = 1.
/// let est = monte_carlo((0..100_000).map(|_| { let x = rng.next_f64(); 3.0 * x * x }));
/// assert!((est.value - 1.0).abs() < 4.0 * est.standard_error);
/// ```
pub fn monte_carlo<I: IntoIterator<Item = f64>>(weighted_values: I) -> Estimate {
    weighted_values
        .into_iter()
        .collect::<RunningStats>()
        .estimate()
}

/// The importance-sampling weight `f(x) / p(x)` of one sample, with the conventions a
/// renderer needs: a sample with `p(x) ≤ 0`, or a non-finite `f` or `p`, contributes 0
/// (it cannot have been drawn, or is a numerical failure that must not poison the pixel).
///
/// ```
/// use vzorek::estimate::importance_weight;
/// assert_eq!(importance_weight(2.0, 0.5), 4.0);
/// assert_eq!(importance_weight(1.0, 0.0), 0.0);
/// assert_eq!(importance_weight(f64::NAN, 1.0), 0.0);
/// ```
#[inline]
pub fn importance_weight(f: f64, pdf: f64) -> f64 {
    if pdf > 0.0 && pdf.is_finite() && f.is_finite() {
        f / pdf
    } else {
        0.0
    }
}
