//! Sampling a caller-supplied density: CDF inversion and rejection sampling.
//!
//! * [`CdfInversion`] draws `x = F⁻¹(u)` from a monotone CDF `F` on `[a, b]` by bracketed
//!   Newton iteration: Newton steps `x ← x − (F(x) − target)/p(x)` while they stay inside the
//!   bracket that is known to hold the root, bisection otherwise. It keeps the stratification
//!   of its input (it is monotone) and never leaves `[a, b]`.
//! * [`RejectionSampler`] draws from a density `p ≤ MAX` on `[a, b]`: propose
//!   `x = a + (b − a)u₁`, accept when `u₂ · MAX ≤ p(x)` (Křivánek's notes print the
//!   comparison reversed), with a caller-set bound on the number of tries. Its efficiency,
//!   the accepted fraction, is `∫p / ((b − a) · MAX)`; [`RejectionTally`] measures it.
//!
//! Inversion is always the more efficient of the two, but needs the CDF; rejection needs
//! only a bound. For tabulated densities use [`crate::distribution`] instead; a new
//! strategy for analytic densities belongs in this file, with its tests in
//! `tests/continuous.rs`.
//!
//! ```
//! use vzorek::continuous::{CdfInversion, RejectionSampler, RejectionTally};
//! use vzorek::rng::Pcg32;
//!
//! // Exponential density truncated to [0, 5]: F(x) = 1 − e^{−x} (unnormalized is fine).
//! let inversion = CdfInversion::new(0.0, 5.0).unwrap();
//! let s = inversion.sample(0.5, |x| 1.0 - libm::exp(-x), |x| libm::exp(-x));
//! let expected = -libm::log(1.0 - 0.5 * (1.0 - libm::exp(-5.0)));
//! assert!(s.converged && (s.x - expected).abs() < 1e-12);
//!
//! // p(x) = 3x²/2 on [−1, 1], bounded by 3/2: efficiency 1/3.
//! let rejection = RejectionSampler::new(-1.0, 1.0, 1.5, 1000).unwrap();
//! let mut rng = Pcg32::new(7, 0);
//! let mut tally = RejectionTally::default();
//! for _ in 0..10_000 {
//!     let sample = rejection.sample(&mut rng, |x| 1.5 * x * x);
//!     tally.record(&rejection, sample);
//! }
//! assert!((tally.efficiency() - 1.0 / 3.0).abs() < 0.02);
//! ```

use crate::Error;
use crate::fixed::clamp_unit_f64;
use crate::rng::RandomBits;

/// Inverse-transform sampling of a caller's monotone CDF on `[a, b]`.
///
/// Tolerance: iteration stops when `|F(x) − target| ≤ tolerance · (F(b) − F(a))` (default
/// `tolerance = 10⁻¹²`), or when the bracket has shrunk to a few units in the last place of
/// `x`, or after `max_iterations` (default 100) evaluations of `F`; each iteration costs one
/// call of `F` and one of `p`. Nothing allocates.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CdfInversion {
    a: f64,
    b: f64,
    tolerance: f64,
    max_iterations: u32,
}

/// The result of [`CdfInversion::sample`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct InversionSample {
    /// The sample, always in `[a, b]`.
    pub x: f64,
    /// How many times the CDF was evaluated inside the loop.
    pub iterations: u32,
    /// Whether the tolerance was met (false: iteration limit, or a degenerate CDF).
    pub converged: bool,
}

impl CdfInversion {
    /// Inversion on `[a, b]`. Fails if a bound is not finite, `a ≥ b`, or `b − a` overflows.
    ///
    /// ```
    /// use vzorek::{Error, continuous::CdfInversion};
    /// assert!(CdfInversion::new(0.0, 1.0).is_ok());
    /// assert!(matches!(CdfInversion::new(0.0, f64::NAN), Err(Error::NonFinite { index: 1, .. })));
    /// assert!(matches!(CdfInversion::new(1.0, 1.0), Err(Error::Invalid { .. })));
    /// assert!(matches!(CdfInversion::new(-f64::MAX, f64::MAX), Err(Error::Invalid { .. })));
    /// ```
    pub fn new(a: f64, b: f64) -> Result<CdfInversion, Error> {
        for (index, value) in [a, b].into_iter().enumerate() {
            if !value.is_finite() {
                return Err(Error::NonFinite {
                    what: "inversion interval bound",
                    index,
                    value: value as f32,
                });
            }
        }
        // b − a must be finite too: the first guess a + u (b − a) would overflow otherwise.
        if a >= b || !(b - a).is_finite() {
            return Err(Error::Invalid {
                what: "inversion interval",
                reason: "a must be below b, with b − a finite",
            });
        }
        Ok(CdfInversion {
            a,
            b,
            tolerance: 1.0e-12,
            max_iterations: 100,
        })
    }

    /// Sets the relative tolerance on `F(x)`. Fails unless `0 ≤ tolerance < 1` (0 means:
    /// iterate until the bracket collapses).
    pub fn with_tolerance(self, tolerance: f64) -> Result<CdfInversion, Error> {
        if !(0.0..1.0).contains(&tolerance) {
            return Err(Error::OutOfRange {
                what: "inversion tolerance",
                index: 0,
                value: tolerance as f32,
                min: 0.0,
                max: 1.0,
            });
        }
        Ok(CdfInversion { tolerance, ..self })
    }

    /// Sets the bound on iterations (at least 1).
    pub fn with_max_iterations(self, max_iterations: u32) -> CdfInversion {
        CdfInversion {
            max_iterations: max_iterations.max(1),
            ..self
        }
    }

    /// `x` with `F(x) = F(a) + u (F(b) − F(a))`, by bracketed Newton iteration.
    ///
    /// `cdf` must be non-decreasing on `[a, b]` (it need not be normalized) and `pdf` its
    /// derivative; a `pdf` that is wrong, zero or NaN only slows convergence down to
    /// bisection. `u` is clamped into `[0, 1)` (NaN → 0). If `F(b) ≤ F(a)` or either is not
    /// finite, the result is `a + u (b − a)` with `converged = false`.
    ///
    /// ```
    /// use vzorek::continuous::CdfInversion;
    /// // p(x) = 2x on [0, 1]: F(x) = x², so F⁻¹(u) = √u.
    /// let inversion = CdfInversion::new(0.0, 1.0).unwrap();
    /// let s = inversion.sample(0.25, |x| x * x, |x| 2.0 * x);
    /// assert!(s.converged && (s.x - 0.5).abs() < 1e-12);
    /// // A constant "CDF" cannot be inverted: the linear guess, not converged.
    /// let flat = inversion.sample(0.25, |_| 1.0, |_| 0.0);
    /// assert_eq!((flat.x, flat.converged), (0.25, false));
    /// ```
    pub fn sample<C, P>(&self, u: f64, cdf: C, pdf: P) -> InversionSample
    where
        C: Fn(f64) -> f64,
        P: Fn(f64) -> f64,
    {
        let u = clamp_unit_f64(u);
        let (fa, fb) = (cdf(self.a), cdf(self.b));
        let linear_guess = (self.a + u * (self.b - self.a)).min(self.b);
        if !(fa.is_finite() && fb.is_finite() && fb > fa) {
            return InversionSample {
                x: linear_guess,
                iterations: 0,
                converged: false,
            };
        }
        let target = fa + u * (fb - fa);
        let allowed_error = self.tolerance * (fb - fa);
        let (mut lo, mut hi, mut x) = (self.a, self.b, linear_guess);
        for iteration in 1..=self.max_iterations {
            let error = cdf(x) - target;
            if error.abs() <= allowed_error {
                return InversionSample {
                    x,
                    iterations: iteration,
                    converged: true,
                };
            }
            // A NaN error leaves the bracket alone and falls through to bisection.
            if error < 0.0 {
                lo = x;
            } else if error > 0.0 {
                hi = x;
            }
            if bracket_collapsed(lo, hi) {
                return InversionSample {
                    x: f64::midpoint(lo, hi),
                    iterations: iteration,
                    converged: true,
                };
            }
            let newton = x - error / pdf(x);
            x = if newton > lo && newton < hi {
                newton
            } else {
                f64::midpoint(lo, hi)
            };
        }
        InversionSample {
            x,
            iterations: self.max_iterations,
            converged: false,
        }
    }
}

/// Whether `[lo, hi]` is down to about four units in the last place.
fn bracket_collapsed(lo: f64, hi: f64) -> bool {
    let scale = lo.abs().max(hi.abs()).max(f64::MIN_POSITIVE);
    hi - lo <= 4.0 * f64::EPSILON * scale
}

/// Rejection sampling of a density `p ≤ bound` on `[a, b]`, with a bound on tries.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RejectionSampler {
    a: f32,
    b: f32,
    bound: f32,
    max_tries: u32,
}

/// An accepted sample of [`RejectionSampler::sample`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RejectionSample {
    /// The accepted point, in `[a, b]`.
    pub x: f32,
    /// How many proposals it took, including the accepted one (≥ 1).
    pub tries: u32,
}

impl RejectionSampler {
    /// Sampling on `[a, b]` under the box of height `bound` (the MAX of Křivánek's notes), giving up
    /// after `max_tries` proposals. Fails if a value is not finite, `a ≥ b`, `bound ≤ 0` or
    /// `max_tries = 0`.
    ///
    /// ```
    /// use vzorek::continuous::RejectionSampler;
    /// assert!(RejectionSampler::new(0.0, 1.0, 2.0, 64).is_ok());
    /// assert!(RejectionSampler::new(0.0, 1.0, 0.0, 64).is_err()); // bound must be positive
    /// assert!(RejectionSampler::new(0.0, 1.0, 2.0, 0).is_err());
    /// assert!(RejectionSampler::new(-f32::MAX, f32::MAX, 1.0, 8).is_err()); // b − a overflows
    /// ```
    pub fn new(a: f32, b: f32, bound: f32, max_tries: u32) -> Result<RejectionSampler, Error> {
        for (index, value) in [a, b, bound].into_iter().enumerate() {
            if !value.is_finite() {
                return Err(Error::NonFinite {
                    what: "rejection sampler (a, b, bound)",
                    index,
                    value,
                });
            }
        }
        if a >= b || !(b - a).is_finite() {
            return Err(Error::Invalid {
                what: "rejection interval",
                reason: "a must be below b, with b − a finite",
            });
        }
        if bound <= 0.0 {
            return Err(Error::Invalid {
                what: "rejection bound",
                reason: "must be positive",
            });
        }
        if max_tries == 0 {
            return Err(Error::Invalid {
                what: "rejection max_tries",
                reason: "must be at least 1",
            });
        }
        Ok(RejectionSampler {
            a,
            b,
            bound,
            max_tries,
        })
    }

    /// Proposes `x = a + (b − a)u₁` and accepts it with probability exactly
    /// `min(p(x) / bound, 1)`, at most `max_tries` times; `None` if none was accepted.
    ///
    /// The acceptance test is `u₂ < p(x) / bound` with `u₂` a uniform real in [0, 1) whose
    /// binary digits are drawn 32 at a time only as far as the comparison needs them, and
    /// `p / bound` compared exactly as the rational `m_p·2^(e_p) / (m_b·2^(e_b))` of the two
    /// `f32`s' integer mantissas (no division is rounded). The first 32 bits decide unless
    /// they equal those of `p / bound` (probability 2⁻³²); a proposal still undecided after
    /// 8 rounds (probability 2⁻²⁵⁶) is rejected. So `p(x) = 0` is never accepted and
    /// `p = bound/3` is accepted with probability 1/3 (a comparison `u₂ · bound ≤ p` with a
    /// 24-bit `u₂` accepts with probability `(⌊2²⁴ p/bound⌋ + 1)/2²⁴`: 2⁻²⁴ where p = 0).
    /// Each round takes one [`RandomBits::next_bits`].
    ///
    /// A `density` above `bound` somewhere makes the samples follow `min(p, bound)` instead
    /// of `p`; a NaN or negative density rejects.
    ///
    /// ```
    /// use vzorek::{continuous::RejectionSampler, rng::Pcg32};
    /// // p(x) = 2x on [0, 1], bounded by 2: every accepted x is in [0, 1].
    /// let sampler = RejectionSampler::new(0.0, 1.0, 2.0, 100).unwrap();
    /// let mut rng = Pcg32::new(3, 0);
    /// let s = sampler.sample(&mut rng, |x| 2.0 * x).unwrap();
    /// assert!((0.0..=1.0).contains(&s.x) && s.tries >= 1);
    /// // A density that is 0 everywhere never accepts.
    /// assert!(sampler.sample(&mut rng, |_| 0.0).is_none());
    /// ```
    pub fn sample<R, D>(&self, rng: &mut R, density: D) -> Option<RejectionSample>
    where
        R: RandomBits + ?Sized,
        D: Fn(f32) -> f32,
    {
        let width = self.b - self.a;
        for tries in 1..=self.max_tries {
            let x = (self.a + width * rng.next_unit_f32()).min(self.b);
            if accept_below_ratio(rng, density(x), self.bound) {
                return Some(RejectionSample { x, tries });
            }
        }
        None
    }

    /// The area of the proposal box, `(b − a) · bound`.
    pub fn box_area(&self) -> f32 {
        (self.b - self.a) * self.bound
    }

    /// The efficiency to expect for a density with total mass `area_under_density`:
    /// `area / box_area` (the probability that one proposal is accepted). When the `f32`
    /// box area underflows to 0 or overflows to ∞, the quotient is taken in `f64`, so it is
    /// NaN only for a NaN `area_under_density`.
    pub fn expected_efficiency(&self, area_under_density: f32) -> f32 {
        let box_area = self.box_area();
        if box_area > 0.0 && box_area.is_finite() {
            area_under_density / box_area
        } else {
            let wide_box = (self.b - self.a) as f64 * self.bound as f64;
            (area_under_density as f64 / wide_box) as f32
        }
    }

    /// The bound on tries.
    pub fn max_tries(&self) -> u32 {
        self.max_tries
    }
}

/// The integer mantissa and exponent of a positive finite `f32`: `v = m · 2^e`, `m < 2²⁴`.
fn mantissa_exponent(v: f32) -> (u64, i32) {
    let bits = v.to_bits();
    let exponent = ((bits >> 23) & 0xFF) as i32;
    let fraction = (bits & 0x7F_FFFF) as u64;
    if exponent == 0 {
        (fraction, -126 - 23)
    } else {
        (fraction | 0x80_0000, exponent - 127 - 23)
    }
}

/// Whether a uniform real `U ∈ [0, 1)`, drawn 32 bits at a time from `rng`, is below
/// `p / bound` (`bound` positive and finite), decided exactly: with `p / bound = N / (D·2^k)`
/// in integers, each round compares the next 32 bits of `U` with the integer part of
/// `2³² · N / (D·2^k)` and goes on with the fractional part only on a tie.
///
/// All in `u64`: `D < 2²⁴` and `N < 2²⁴` throughout (`N` starts as a mantissa, or below `D`,
/// and is afterwards a remainder), so `N · 2³²⁻ᵏ < 2⁵⁶` and `D · 2ᵏ < 2⁴⁸` for `k < 24`.
fn accept_below_ratio<R: RandomBits + ?Sized>(rng: &mut R, p: f32, bound: f32) -> bool {
    if p.is_nan() || p <= 0.0 {
        return false;
    }
    if p >= bound {
        return true;
    }
    let (mp, ep) = mantissa_exponent(p);
    let (denominator, eb) = mantissa_exponent(bound);
    // p / bound = mp · 2^(ep − eb) / denominator < 1, so the shifted numerator stays below
    // denominator < 2²⁴ when ep ≥ eb.
    let shift = ep - eb;
    let (mut numerator, mut k) = if shift >= 0 {
        (mp << shift, 0u32)
    } else {
        (mp, shift.unsigned_abs())
    };
    for _ in 0..8 {
        let bits = rng.next_bits() as u64;
        // 2³² · N / (D · 2^k): its integer part, and the remainder that is the next N.
        let (whole, rest) = if k >= 32 {
            k -= 32;
            if k >= 24 {
                // D · 2^k ≥ 2²⁴ > N: the integer part is 0.
                (0, numerator)
            } else {
                let scaled = denominator << k;
                (numerator / scaled, numerator % scaled)
            }
        } else {
            let scaled = numerator << (32 - k);
            k = 0;
            (scaled / denominator, scaled % denominator)
        };
        if bits != whole {
            return bits < whole;
        }
        numerator = rest;
        if numerator == 0 {
            // U's remaining digits are ≥ 0 = the ratio's: U ≥ p / bound.
            return false;
        }
    }
    false
}

/// Counts accepted samples and proposals, to measure a [`RejectionSampler`]'s efficiency.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct RejectionTally {
    /// Accepted samples.
    pub accepted: u64,
    /// Proposals made (a `None` result counts `max_tries`).
    pub tries: u64,
}

impl RejectionTally {
    /// Adds the outcome of one [`RejectionSampler::sample`] call.
    pub fn record(&mut self, sampler: &RejectionSampler, outcome: Option<RejectionSample>) {
        match outcome {
            Some(sample) => {
                self.accepted += 1;
                self.tries += sample.tries as u64;
            }
            None => self.tries += sampler.max_tries as u64,
        }
    }

    /// The measured efficiency `accepted / tries` (0 before any try).
    pub fn efficiency(&self) -> f64 {
        if self.tries == 0 {
            0.0
        } else {
            self.accepted as f64 / self.tries as f64
        }
    }
}
