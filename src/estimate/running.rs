//! Running mean and variance (Welford), one channel or three, and the plain Monte Carlo
//! estimate built on them.

use glam::Vec3;

/// Streaming mean and variance of a sequence of `f64` values, by Welford's update
/// (B. P. Welford, *Technometrics* 4(3), 1962):
///
/// `n ← n + 1`, `δ = x − m`, `m ← m + δ / n`, `M₂ ← M₂ + δ · (x − m)`,
///
/// so the sample variance is `M₂ / (n − 1)` without the cancellation of `Σx² − (Σx)²/n`.
/// Values are `f64` (widen an `f32` sample with `f64::from`; see the module's "f32 and f64");
/// for RGB use [`RunningStats3`]. Two partial results combine exactly with [`RunningStats::merge`] (Chan, Golub and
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

/// [`RunningStats`] per colour channel: streaming mean and variance of RGB samples, pushed as
/// the renderer's `Vec3` (each channel widened to `f64` exactly) or as `[f64; 3]`; results are
/// `[f64; 3]` (red, green, blue). Every channel sees the same samples, so there is one count.
///
/// ```
/// use glam::Vec3;
/// use vzorek::estimate::RunningStats3;
/// let mut pixel = RunningStats3::new();
/// for rgb in [Vec3::new(1.0, 0.0, 2.0), Vec3::new(3.0, 0.0, 2.0)] {
///     pixel.push(rgb);
/// }
/// assert_eq!(pixel.count(), 2);
/// assert_eq!(pixel.mean(), [2.0, 0.0, 2.0]);
/// assert_eq!(pixel.variance(), [2.0, 0.0, 0.0]);
/// assert_eq!(pixel.channel(0).mean(), 2.0);
/// let halves: RunningStats3 = [Vec3::ONE, Vec3::ZERO].into_iter().collect();
/// assert_eq!(pixel.merge(&halves).count(), 4);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct RunningStats3 {
    channels: [RunningStats; 3],
}

impl RunningStats3 {
    /// No values yet.
    pub const fn new() -> RunningStats3 {
        RunningStats3 {
            channels: [RunningStats::new(); 3],
        }
    }

    /// Adds one RGB sample, each channel widened to `f64` (exactly) and pushed with Welford's
    /// update. Non-finite channels are added as they are, as in [`RunningStats::push`].
    #[inline]
    pub fn push(&mut self, rgb: Vec3) {
        self.push_f64(rgb.to_array().map(f64::from));
    }

    /// Adds one RGB sample already in `f64`.
    #[inline]
    pub fn push_f64(&mut self, rgb: [f64; 3]) {
        for (stats, x) in self.channels.iter_mut().zip(rgb) {
            stats.push(x);
        }
    }

    /// Both sequences together, channel by channel ([`RunningStats::merge`]).
    pub fn merge(&self, other: &RunningStats3) -> RunningStats3 {
        let [r, g, b] = &self.channels;
        let [or, og, ob] = &other.channels;
        RunningStats3 {
            channels: [r.merge(or), g.merge(og), b.merge(ob)],
        }
    }

    /// The statistics of channel `index` (0 = red, 1 = green, 2 = blue; larger indices are
    /// clamped to 2).
    pub fn channel(&self, index: usize) -> RunningStats {
        self.channels[index.min(2)]
    }

    /// How many samples were pushed.
    pub const fn count(&self) -> u64 {
        self.channels[0].count()
    }

    fn map(&self, f: impl Fn(&RunningStats) -> f64) -> [f64; 3] {
        self.channels.map(|c| f(&c))
    }

    /// The mean per channel (0 before any sample).
    pub fn mean(&self) -> [f64; 3] {
        self.map(RunningStats::mean)
    }

    /// The unbiased sample variance per channel; 0 for fewer than two samples.
    pub fn variance(&self) -> [f64; 3] {
        self.map(RunningStats::variance)
    }

    /// The standard error of the mean per channel, `√(variance / n)`.
    pub fn standard_error(&self) -> [f64; 3] {
        self.map(RunningStats::standard_error)
    }

    /// The three channels' [`Estimate`]s.
    pub fn estimates(&self) -> [Estimate; 3] {
        self.channels.map(|c| c.estimate())
    }
}

impl Extend<Vec3> for RunningStats3 {
    fn extend<I: IntoIterator<Item = Vec3>>(&mut self, values: I) {
        for rgb in values {
            self.push(rgb);
        }
    }
}

impl FromIterator<Vec3> for RunningStats3 {
    fn from_iter<I: IntoIterator<Item = Vec3>>(values: I) -> RunningStats3 {
        let mut stats = RunningStats3::new();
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
