//! Weighted reservoir sampling with one slot (Chao 1982; the form of Bitterli et al. 2020,
//! *Spatiotemporal reservoir resampling for real-time ray tracing with dynamic direct
//! lighting*, Alg. 2–4, and of PBRT-v4's `WeightedReservoirSampler`, `util/sampling.h`),
//! and the unbiased contribution weight of resampled importance sampling (Talbot et al.
//! 2005, *Importance resampling for global illumination*).
//!
//! A stream of candidates `x₁ … x_M` with weights `w₁ … w_M` goes through
//! [`Reservoir::update`]; afterwards the kept candidate is `xᵢ` with probability
//! `wᵢ / Σw`, whatever the order of the stream. Two reservoirs over disjoint streams merge
//! ([`Reservoir::merge_same_target`]) into the reservoir of the concatenated stream, in
//! distribution, so a tree of merges in any order gives the same law as one stream.
//!
//! For RIS, candidate `xᵢ` is drawn from a source density `p` and weighted
//! `wᵢ = p̂(xᵢ) / p(xᵢ)` with a target function `p̂ ≥ 0` (unnormalised). The kept `Y` with
//! [`Reservoir::contribution_weight`] `W = Σw / (M · p̂(Y))` gives `E[f(Y) · W] = ∫ f`
//! for every `f` that is 0 wherever `p̂` is (and every such `p̂` whose support `p` covers).
//!
//! # Weights and `u`s out of range (every input is accepted)
//!
//! * A weight that is not a positive finite number — `0`, `-0`, negative, NaN, `±∞` — is
//!   taken as **0**: the candidate still counts in `M` (it was drawn; RIS needs it counted)
//!   and can never be selected, and `weight_sum` does not change. A NaN therefore never
//!   poisons the reservoir. An infinite weight is a caller's bug (a zero source density):
//!   it is dropped rather than allowed to make `W` infinite.
//! * Subnormal weights are ordinary positive weights.
//! * A sum of weights past `f32::MAX` is kept as `+∞`: from then on no candidate is
//!   taken (its probability `w/∞` is 0), [`weight_sum`](Reservoir::weight_sum) reports
//!   `f32::MAX` and the contribution weight is 0, so the estimate drops the sample rather
//!   than returning ∞. Weights that large mean a source density near 0 (a caller's bug);
//!   saturating the sum instead would put a second operation on the update's loop-carried
//!   chain and double its latency.
//! * `u` is clamped as everywhere in the crate ([`crate::fixed::clamp_unit`]): NaN and
//!   negatives become 0, `u ≥ 1` becomes [`crate::ONE_MINUS_EPSILON`]. So the first
//!   candidate of positive weight is always taken, for every `u`.
//! * `M` is a `u32` that saturates at `u32::MAX`.
//!
//! # Selection rule and the fixed-point twin
//!
//! [`update`](Reservoir::update) takes the candidate iff `u < w / Σw` (Σw including `w`, in
//! `f32`, correctly rounded, so bit-identical on every target). With `u` a multiple of
//! 2⁻²⁴ (every [`crate::fixed::to_f32`] value) the probability of taking is
//! `⌈2²⁴ w/Σw⌉ / 2²⁴`. [`update_bits`](Reservoir::update_bits) compares the 0.32 fraction
//! instead, `x < 2³² · w/Σw`, a resolution of 2⁻³²; for every `x`,
//! `update(c, w, to_f32(x))` and `update_bits(c, w, x & !0xFF)` decide the same.

use crate::ONE_MINUS_EPSILON;

use crate::fixed::TWO_POW_32_F32 as TWO_POW_32;

/// A weighted reservoir holding one candidate of a stream, its weight, the stream's weight
/// sum and its candidate count `M`.
///
/// ```
/// use vzorek::estimate::Reservoir;
/// // Resample three lights by weight; u's from the caller's sampler.
/// let mut r = Reservoir::new();
/// r.update(0u32, 1.0, 0.3);
/// r.update(1, 0.0, 0.9); // weight 0: counts in M, is never kept
/// r.update(2, 3.0, 0.6); // kept: 0.6 < 3 / 4
/// assert_eq!(r.selected(), Some(&2));
/// assert_eq!((r.weight_sum(), r.count()), (4.0, 3));
/// // RIS: W = Σw / (M · p̂(Y)), here with p̂(Y) = 2.
/// assert_eq!(r.contribution_weight(2.0), 4.0 / 6.0);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Reservoir<T> {
    selected: Option<T>,
    /// The kept candidate's weight, as `f32` bits: an integer select (`cmov`) in the update
    /// costs fewer instructions than a float blend.
    selected_weight: u32,
    weight_sum: f32,
    count: u32,
}

impl<T> Default for Reservoir<T> {
    fn default() -> Self {
        Self::new()
    }
}

/// The weight as the reservoir uses it: positive and finite, else 0. Written as two
/// selects (a `maxss` against 0, which also maps NaN to 0, then a compare-and-mask) so the
/// update stays branch-free.
#[inline]
fn sanitized(weight: f32) -> f32 {
    let w = if weight > 0.0 { weight } else { 0.0 };
    if w <= f32::MAX { w } else { 0.0 }
}

/// [`crate::fixed::clamp_unit`] as two flat selects (`maxss`, `minss`): NaN, ±0 and negatives give 0,
/// `u ≥ 1` gives [`ONE_MINUS_EPSILON`]; the same values as `clamp_unit`, without branches.
#[inline]
fn clamped(u: f32) -> f32 {
    let v = if u > 0.0 { u } else { 0.0 };
    if v < ONE_MINUS_EPSILON {
        v
    } else {
        ONE_MINUS_EPSILON
    }
}

/// `clamp_unit(u) < p`, for a probability `p ∈ [0, 1]` or NaN (`0/0`, never taken).
///
/// The common case, a rejection, costs two instructions and one predictable branch: `u`
/// limited above (NaN passes through) is not below `p` exactly when the clamped `u` is not,
/// for every `u ≥ 0`; NaN and negative `u`s go on to the exact test. In long streams takes
/// are rare (candidate `i` of similar weights is taken with probability about `1/i`), and
/// this is 0.9 × the time of PBRT-v4's branch-free `Add` (BENCHMARKS.md, #18).
#[inline]
#[allow(clippy::neg_cmp_op_on_partial_ord)] // the negation is the point: NaN goes on
fn accepts(u: f32, p: f32) -> bool {
    let v = if u > ONE_MINUS_EPSILON {
        ONE_MINUS_EPSILON
    } else {
        u
    };
    !(v >= p) && clamped(u) < p
}

/// `x < 2³² · p` exactly, with a quick rejection on the top 24 bits: `⌊x/2⁸⌋ ≥ 2²⁴ p`
/// implies `x ≥ 2³² p` (both products are exact in `f32`).
#[inline]
#[allow(clippy::neg_cmp_op_on_partial_ord)] // a NaN `p` (0/0) goes on, and is rejected there
fn accepts_bits(x: u32, p: f32) -> bool {
    let coarse = (x >> 8) as f32;
    !(coarse >= p * 16_777_216.0) && bits_below(x, p)
}

/// `x < 2³² · p` exactly, for `p ∈ [0, 1]` (the product is exact in `f32`).
#[inline]
fn bits_below(x: u32, p: f32) -> bool {
    let threshold = p * TWO_POW_32;
    if threshold >= TWO_POW_32 {
        return true;
    }
    // x < t for a real t ⇔ x < ⌈t⌉; t < 2³² here, so ⌈t⌉ ≤ 2³² fits u64.
    let floor = threshold as u64;
    let ceil = if (floor as f32) < threshold {
        floor + 1
    } else {
        floor
    };
    u64::from(x) < ceil
}

impl<T> Reservoir<T> {
    /// The empty reservoir: nothing selected, `weight_sum = 0`, `M = 0`.
    #[inline]
    pub const fn new() -> Self {
        Reservoir {
            selected: None,
            selected_weight: 0,
            weight_sum: 0.0,
            count: 0,
        }
    }

    /// A reservoir holding `selected` as the survivor of a stream of `count` candidates with
    /// weight sum `weight_sum`, the kept one weighing `selected_weight` (for restoring a
    /// reservoir from a G-buffer or a previous frame). Out-of-range weights are sanitised as
    /// in [`update`](Self::update); `selected_weight` is limited to `weight_sum`, and a
    /// reservoir whose `weight_sum` is 0 holds nothing.
    pub fn from_parts(selected: T, selected_weight: f32, weight_sum: f32, count: u32) -> Self {
        let weight_sum = sanitized(weight_sum);
        if weight_sum > 0.0 {
            Reservoir {
                selected: Some(selected),
                selected_weight: sanitized(selected_weight).min(weight_sum).to_bits(),
                weight_sum,
                count,
            }
        } else {
            Reservoir {
                count,
                ..Self::new()
            }
        }
    }

    /// Streams one candidate in: `M ← M + 1`, `Σw ← Σw + w`, and the candidate replaces the
    /// kept one iff `u < w / Σw`. Returns whether it was taken. See the module docs for
    /// weights and `u`s out of range.
    ///
    /// ```
    /// use vzorek::estimate::Reservoir;
    /// let mut r = Reservoir::new();
    /// assert!(r.update('a', 2.0, 0.999)); // the first positive weight is always taken
    /// assert!(!r.update('b', f32::NAN, 0.0)); // NaN weighs 0: counted, never taken
    /// assert!(!r.update('c', 2.0, 0.5)); // 0.5 < 2/4 is false
    /// assert_eq!((r.selected(), r.weight_sum(), r.count()), (Some(&'a'), 4.0, 3));
    /// ```
    #[inline]
    pub fn update(&mut self, candidate: T, weight: f32, u: f32) -> bool {
        let w = self.add_weight(weight);
        self.count = self.count.saturating_add(1);
        let take = accepts(u, w / self.weight_sum);
        if take {
            self.keep(candidate, w);
        }
        take
    }

    /// [`update`](Self::update) with a 0.32 fixed-point `u`: taken iff `u < 2³² · w / Σw`.
    ///
    /// ```
    /// use vzorek::estimate::Reservoir;
    /// let mut r = Reservoir::new();
    /// r.update_bits(0u8, 1.0, u32::MAX);
    /// assert!(r.update_bits(1, 1.0, 0x7FFF_FFFF)); // below 2³² · ½
    /// // 2³² · fl(1/3) = 0x5555_5580 (1/3 rounds up in f32): the threshold is exact.
    /// assert!(r.update_bits(2, 1.0, 0x5555_557F));
    /// assert!(!r.update_bits(3, 1.0, 0x4000_0000)); // not below 2³² · ¼
    /// assert_eq!(r.selected(), Some(&2));
    /// ```
    #[inline]
    pub fn update_bits(&mut self, candidate: T, weight: f32, u: u32) -> bool {
        let w = self.add_weight(weight);
        self.count = self.count.saturating_add(1);
        let take = accepts_bits(u, w / self.weight_sum);
        if take {
            self.keep(candidate, w);
        }
        take
    }

    /// Adds the sanitised `weight` to the sum and returns it.
    #[inline]
    fn add_weight(&mut self, weight: f32) -> f32 {
        let w = sanitized(weight);
        self.weight_sum += w;
        w
    }

    /// Keeps `candidate`.
    #[inline]
    fn keep(&mut self, candidate: T, weight: f32) {
        self.selected = Some(candidate);
        self.selected_weight = weight.to_bits();
    }

    /// Combines another reservoir into this one (Bitterli et al. 2020, Alg. 4): its
    /// selected sample is streamed in as one candidate of weight `weight_of_other` (taken
    /// iff `u < w / Σw`), and `M ← M + M_other` (the other's whole count, also when it holds
    /// nothing or `weight_of_other` is 0: those candidates were drawn).
    ///
    /// `weight_of_other` is the resampling weight of the other's sample for *this*
    /// reservoir's target: in generalised RIS `m(y) · p̂(y) · W_other` with an MIS weight
    /// `m` (see [`crate::estimate::balance_mis_weight`]), in the original ReSTIR
    /// `p̂(y) · W_other · M_other` with [`contribution_weight`](Self::contribution_weight)
    /// at the end. With the same target in both, that is the other's `weight_sum`
    /// ([`merge_same_target`](Self::merge_same_target)). An empty `other` adds weight 0.
    ///
    /// ```
    /// use vzorek::estimate::Reservoir;
    /// let mut a = Reservoir::new();
    /// a.update(1u32, 1.0, 0.5);
    /// let mut b = Reservoir::new();
    /// b.update(2u32, 3.0, 0.5);
    /// b.update(3u32, 0.0, 0.5);
    /// a.merge(&b, b.weight_sum(), 0.5); // 0.5 < 3/4: b's sample is taken
    /// assert_eq!((a.selected(), a.weight_sum(), a.count()), (Some(&2), 4.0, 3));
    /// ```
    #[inline]
    pub fn merge(&mut self, other: &Reservoir<T>, weight_of_other: f32, u: f32)
    where
        T: Clone,
    {
        self.merge_taking(other, weight_of_other, u);
    }

    /// [`merge`](Self::merge), returning whether the other's sample was taken.
    #[inline]
    fn merge_taking(&mut self, other: &Reservoir<T>, weight_of_other: f32, u: f32) -> bool
    where
        T: Clone,
    {
        let w = match other.selected {
            Some(_) => self.add_weight(weight_of_other),
            None => 0.0,
        };
        self.count = self.count.saturating_add(other.count);
        match &other.selected {
            Some(candidate) if accepts(u, w / self.weight_sum) => {
                self.keep(candidate.clone(), w);
                true
            }
            _ => false,
        }
    }

    /// [`merge`](Self::merge) with a 0.32 fixed-point `u`.
    #[inline]
    pub fn merge_bits(&mut self, other: &Reservoir<T>, weight_of_other: f32, u: u32)
    where
        T: Clone,
    {
        let w = match other.selected {
            Some(_) => self.add_weight(weight_of_other),
            None => 0.0,
        };
        self.count = self.count.saturating_add(other.count);
        if let Some(candidate) = &other.selected
            && accepts_bits(u, w / self.weight_sum)
        {
            self.keep(candidate.clone(), w);
        }
    }

    /// [`merge`](Self::merge) with `weight_of_other = other.weight_sum()`: for two
    /// reservoirs over disjoint parts of one stream (same target, same source), the result
    /// is distributed as the reservoir of the whole stream, so merges may be done in any
    /// order or tree shape (the ReSTIR combination with `p̂(y) · W · M = Σw` when both use
    /// the same target). The kept candidate keeps its own weight (as PBRT-v4's `Merge`
    /// does), so [`selection_probability`](Self::selection_probability) stays the chance
    /// that the whole stream kept it. (After [`merge`](Self::merge) the kept weight is the
    /// merge weight.)
    ///
    /// ```
    /// use vzorek::estimate::Reservoir;
    /// let (mut a, mut b) = (Reservoir::new(), Reservoir::new());
    /// a.update(0u32, 1.0, 0.0);
    /// b.update(1u32, 3.0, 0.0);
    /// a.merge_same_target(&b, 0.7); // 0.7 < 3/4
    /// assert_eq!(a.selected(), Some(&1));
    /// ```
    #[inline]
    pub fn merge_same_target(&mut self, other: &Reservoir<T>, u: f32)
    where
        T: Clone,
    {
        if self.merge_taking(other, other.weight_sum(), u) {
            self.selected_weight = other.selected_weight;
        }
    }

    /// The kept candidate, if any candidate had a positive weight.
    #[inline]
    pub fn selected(&self) -> Option<&T> {
        self.selected.as_ref()
    }

    /// The kept candidate, by value.
    #[inline]
    pub fn into_selected(self) -> Option<T> {
        self.selected
    }

    /// `Σw`, the sum of the (sanitised) weights streamed in; `f32::MAX` once it has
    /// overflowed (see the module docs).
    #[inline]
    pub fn weight_sum(&self) -> f32 {
        if self.weight_sum <= f32::MAX {
            self.weight_sum
        } else {
            f32::MAX
        }
    }

    /// `M`, the number of candidates streamed in (merges add the other's `M`).
    #[inline]
    pub fn count(&self) -> u32 {
        self.count
    }

    /// The weight the kept candidate entered with (0 when nothing is kept).
    #[inline]
    pub fn selected_weight(&self) -> f32 {
        f32::from_bits(self.selected_weight)
    }

    /// `w_Y / Σw`: the probability that this stream kept the candidate it kept, given the
    /// weights (PBRT-v4's `SampleProbability`); 0 when nothing is kept or the sum overflowed.
    #[inline]
    pub fn selection_probability(&self) -> f32 {
        if self.weight_sum > 0.0 {
            self.selected_weight() / self.weight_sum
        } else {
            0.0
        }
    }

    /// The RIS unbiased contribution weight `W = Σw / (M · p̂(Y))` for the caller's target
    /// `p̂` at the kept `Y` (Talbot et al. 2005; Bitterli et al. 2020): with weights
    /// `wᵢ = p̂(xᵢ)/p(xᵢ)` of `M` candidates from `p`, `f(Y) · W` estimates `∫ f` without
    /// bias for every `f` that vanishes where `p̂` does. The `1/M` is the uniform MIS weight
    /// of `M` identical techniques; weights that already hold an MIS weight (generalised
    /// RIS) use [`contribution_weight_premultiplied`](Self::contribution_weight_premultiplied).
    ///
    /// Computed in `f64`. Returns 0 when nothing is kept, when `M = 0`, when `target` is not
    /// positive and finite, and when `W` would overflow `f32` (a target below about
    /// `Σw / (M · 3.4·10³⁸)`, which a target consistent with the weights cannot be).
    ///
    /// ```
    /// use vzorek::estimate::Reservoir;
    /// let mut r = Reservoir::new();
    /// r.update((), 0.5, 0.0);
    /// r.update((), 1.5, 0.9);
    /// assert_eq!(r.contribution_weight(4.0), 2.0 / (2.0 * 4.0));
    /// assert_eq!(r.contribution_weight(0.0), 0.0);
    /// assert_eq!(r.contribution_weight(f32::NAN), 0.0);
    /// ```
    #[inline]
    pub fn contribution_weight(&self, target: f32) -> f32 {
        self.weight_over(target, self.count)
    }

    /// The generalised-RIS contribution weight `W = Σw / p̂(Y)` (Lin et al. 2022),
    /// for resampling weights `wᵢ = mᵢ(xᵢ) p̂(xᵢ) Wᵢ` whose MIS weights `mᵢ` already sum to 1
    /// (no `1/M`). The same conventions as [`contribution_weight`](Self::contribution_weight).
    ///
    /// ```
    /// use vzorek::estimate::Reservoir;
    /// let mut r = Reservoir::new();
    /// r.update((), 0.5 * 3.0, 0.0); // m = ½, p̂ / p = 3
    /// assert_eq!(r.contribution_weight_premultiplied(3.0), 0.5);
    /// ```
    #[inline]
    pub fn contribution_weight_premultiplied(&self, target: f32) -> f32 {
        self.weight_over(target, 1)
    }

    /// `Σw / (m · target)` in `f64`, or 0 as documented at `contribution_weight`.
    #[inline]
    fn weight_over(&self, target: f32, m: u32) -> f32 {
        if self.selected.is_none() || m == 0 || !(target > 0.0 && target <= f32::MAX) {
            return 0.0;
        }
        let w = f64::from(self.weight_sum) / (f64::from(m) * f64::from(target));
        if w <= f64::from(f32::MAX) {
            w as f32
        } else {
            0.0
        }
    }

    /// M-capping for temporal reuse (Bitterli et al. 2020: the previous frame's `M` is
    /// clamped, e.g. to 20 × the current one, so stale samples fade): `M ← min(M, cap)`, with
    /// `Σw` scaled by the same factor so the contribution weight `W = Σw/(M p̂)` of the kept
    /// sample is unchanged. Merging the capped reservoir with weight `p̂(y) · W · M_capped`
    /// and counting `M_capped` (which [`merge`](Self::merge) does) keeps the MIS weights
    /// `Mᵢ / ΣM` summing to 1, so the combination stays unbiased. Capping only `M` and
    /// keeping `Σw` (or counting the uncapped `M` in the total) is the biased mistake the
    /// tests show failing.
    ///
    /// ```
    /// use vzorek::estimate::Reservoir;
    /// let mut r = Reservoir::new();
    /// for i in 0..40u32 {
    ///     r.update(i, 1.0, 0.5);
    /// }
    /// let w = r.contribution_weight(2.0);
    /// r.cap_count(10);
    /// assert_eq!((r.count(), r.weight_sum()), (10, 10.0));
    /// assert_eq!(r.contribution_weight(2.0), w);
    /// ```
    pub fn cap_count(&mut self, cap: u32) {
        if self.count <= cap {
            return;
        }
        let scale = f64::from(cap) / f64::from(self.count);
        self.weight_sum = (f64::from(self.weight_sum) * scale) as f32;
        self.selected_weight = ((f64::from(self.selected_weight()) * scale) as f32).to_bits();
        self.count = cap;
        if self.weight_sum.is_nan() || self.weight_sum <= 0.0 {
            // The scaled sum underflowed, or cap = 0 (an overflowed ∞ sum times 0 is NaN):
            // nothing is left to keep.
            self.selected = None;
            self.selected_weight = 0;
            self.weight_sum = 0.0;
        }
    }
}
