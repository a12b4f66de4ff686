//! `f32` logarithm and exponential kernels for arguments whose range the caller has already
//! established, so that the special-case tests of a general `logf`/`expf` (zero, negative,
//! subnormal, infinite and NaN arguments, overflow) are not paid per sample.
//!
//! `ln_positive_normal` and `exp_non_positive` use the reduction and the polynomial
//! coefficients of FreeBSD msun's `e_logf.c` and `e_expf.c` (Sun Microsystems' fdlibm, as the
//! `libm` crate ports them), in the same operations in the same order, so that on their
//! domains they return the same bits as `libm::logf` and `libm::expf`; the tests compare them
//! with `libm` bit for bit, and measure their error against `f64`. Plain `f32` operations only
//! (no `mul_add`, and Rust never contracts), so the results are the same on every target.
//! `ln_positive_normal_tabled` is a division-free, table-driven logarithm evaluated in `f64`
//! (plain operations too, so equally the same on every target), within 0.561 ulp.
//!
//! The section *sin and cos on [−π/4, π/4]* below adds a sine–cosine pair for the angles the
//! concentric disk map produces, where no range reduction is needed (its own polynomials, not
//! `libm`'s; same plain-`f32` rule).

/// `ln 2` split for the logarithm: the high part has trailing zero bits, so `k · LN2_HI` is
/// exact for the exponents `|k| ≤ 149` that occur (fdlibm's `e_logf.c` constants).
const LOG_LN2_HI: f32 = f32::from_bits(0x3f31_7180);
const LOG_LN2_LO: f32 = f32::from_bits(0x3717_f7d1);
/// fdlibm's minimax coefficients of `(ln(1 + s) − ln(1 − s))/s ≈ 2 + Σ LGₙ s²ⁿ` on
/// `s ∈ [0, 0.1716]` (error < 2⁻³⁴·²⁴).
const LG1: f32 = f32::from_bits(0x3f2a_aaaa); // 0xaaaaaa.0p-24
const LG2: f32 = f32::from_bits(0x3ecc_ce13); // 0xccce13.0p-25
const LG3: f32 = f32::from_bits(0x3e91_e9ee); // 0x91e9ee.0p-25
const LG4: f32 = f32::from_bits(0x3e78_9e26); // 0xf89e26.0p-26

/// `ln x` for a positive normal finite `x` (`f32::MIN_POSITIVE ≤ x ≤ f32::MAX`): the same bits
/// as `libm::logf(x)` there, within 0.84 ulp of the exact logarithm (0.835 ulp measured against
/// `f64` over every `f32` in `[2⁻²⁵, 2)`, and no more over a 10⁷-point sample of the rest).
/// Outside that domain the result is finite or ±∞ but meaningless, never a panic.
///
/// With `x = 2ᵏ · m`, `m ∈ [√½, √2)` and `f = m − 1` (exact), `s = f/(2 + f)`:
/// `ln x = k ln 2 + f − f²/2 + s(f²/2 + R(s²))` with `R` fdlibm's degree-4 fit.
#[inline]
pub(crate) fn ln_positive_normal(x: f32) -> f32 {
    // Shift the mantissa so that [√½, √2) shares one exponent, read k off it, and rebuild m.
    let shifted = x.to_bits().wrapping_add(0x3f80_0000 - 0x3f35_04f3);
    let k = (shifted >> 23) as i32 - 0x7f;
    let m = f32::from_bits((shifted & 0x007f_ffff) + 0x3f35_04f3);
    let f = m - 1.0;
    let s = f / (2.0 + f);
    let z = s * s;
    let w = z * z;
    let odd = w * (LG2 + w * LG4);
    let even = z * (LG1 + w * LG3);
    let r = even + odd;
    let half_f2 = 0.5 * f * f;
    let kf = k as f32;
    s * (half_f2 + r) + kf * LOG_LN2_LO - half_f2 + f + kf * LOG_LN2_HI
}

/// The table of [`ln_positive_normal_tabled`]: for each of the 16 subintervals `[z_i, z_{i+1})`
/// of `[0x3f33_0000, 0x3fb3_0000)` (as `f32` bits, about `[0.699, 1.398)`; spaced `2¹⁹` bits,
/// so `1/32` below 1 and `1/16` above), `(1/c, ln c)` in `f64` for the subinterval's midpoint
/// `c`, with `ln c` as `−ln(1/c)` of the stored `1/c` (so the pair is consistent to `f64`
/// rounding). The subinterval holding 1 has `c = 1` exactly, so that near `x = 1` the result is
/// `log1p` of the exact `x − 1`. Computed for this crate (a short script: `1/c` and `ln` in
/// `f64`).
const LN_TABLE: [(f64, f64); 16] = [
    (
        f64::from_bits(0x3ff661ec6a5122f9),
        f64::from_bits(0xbfd57bf753c8d1fb),
    ), // [0.69921875, 0.73046875)
    (
        f64::from_bits(0x3ff571ed3c506b3a),
        f64::from_bits(0xbfd2bef07cdc9355),
    ), // [0.73046875, 0.76171875)
    (
        f64::from_bits(0x3ff49539e3b2d067),
        f64::from_bits(0xbfd01eae5626c691),
    ), // [0.76171875, 0.79296875)
    (
        f64::from_bits(0x3ff3c995a47babe7),
        f64::from_bits(0xbfcb31d8575bce3b),
    ), // [0.79296875, 0.82421875)
    (
        f64::from_bits(0x3ff30d190130d190),
        f64::from_bits(0xbfc6574ebe8c1339),
    ), // [0.82421875, 0.85546875)
    (
        f64::from_bits(0x3ff25e22708092f1),
        f64::from_bits(0xbfc1aa2b7e23f729),
    ), // [0.85546875, 0.88671875)
    (
        f64::from_bits(0x3ff1bb4a4046ed29),
        f64::from_bits(0xbfba4e7640b1bc38),
    ), // [0.88671875, 0.91796875)
    (
        f64::from_bits(0x3ff12358e75d3033),
        f64::from_bits(0xbfb1973bd1465561),
    ), // [0.91796875, 0.94921875)
    (
        f64::from_bits(0x3ff0953f39010954),
        f64::from_bits(0xbfa252f32f8d1840),
    ), // [0.94921875, 0.98046875)
    (
        f64::from_bits(0x3ff0000000000000),
        f64::from_bits(0x0000000000000000),
    ), // [0.98046875, 1.0234375)
    (
        f64::from_bits(0x3fee573ac901e574),
        f64::from_bits(0x3fab42dd711971b9),
    ), // [1.0234375, 1.0859375)
    (
        f64::from_bits(0x3feca4b3055ee191),
        f64::from_bits(0x3fbc5e548f5bc743),
    ), // [1.0859375, 1.1484375)
    (
        f64::from_bits(0x3feb2036406c80d9),
        f64::from_bits(0x3fc526e5e3a1b438),
    ), // [1.1484375, 1.2109375)
    (
        f64::from_bits(0x3fe9c2d14ee4a102),
        f64::from_bits(0x3fcbc286742d8cd4),
    ), // [1.2109375, 1.2734375)
    (
        f64::from_bits(0x3fe886e5f0abb04a),
        f64::from_bits(0x3fd1058bf9ae4ad4),
    ), // [1.2734375, 1.3359375)
    (
        f64::from_bits(0x3fe767dce434a9b1),
        f64::from_bits(0x3fd404308686a7e4),
    ), // [1.3359375, 1.3984375)
];

/// The first `f32` bit pattern of [`LN_TABLE`]'s range.
const LN_TABLE_START: u32 = 0x3f33_0000;
/// `ln 2` rounded to `f64`.
const LN2_F64: f64 = core::f64::consts::LN_2;

/// `ln x` for a positive normal finite `x`, without a division: Tang's table-driven method
/// (P. T. P. Tang, "Table-driven implementation of the logarithm function in IEEE
/// floating-point arithmetic", ACM TOMS 16(4), 1990), in the arrangement of Arm's
/// optimized-routines `logf` (a 16-entry table and `f64` evaluation); the table and the
/// polynomial are this crate's own.
///
/// With `x = 2ᵏ z`, `z ∈ [0.699, 1.398)` (the bits shifted so that `[√½, √2)`-like
/// subintervals share an exponent), the table's `(1/c, ln c)` for `z`'s subinterval and
/// `r = z/c − 1` (`|r| < 0.030`, exact to `f64` rounding):
/// `ln x = k ln 2 + ln c + log1p(r)`, `log1p(r) ≈ r − r²/2 + r³/3 − r⁴/4 + r⁵/5` (Taylor: the
/// remainder is below `r⁶/6 ≤ 1.2·10⁻¹⁰`, `2⁻²⁷·⁵` of the smallest `|ln x|` off the central
/// subinterval and `2⁻²⁹·⁶` relative on it). All in `f64` and rounded to `f32` once:
/// within 0.561 ulp of the exact logarithm (0.5605 ulp measured against `f64` over every `f32`
/// of `[2⁻²⁵, 2)`, at `x = 1.0234778`, just off the central subinterval where the Taylor
/// remainder is largest; the tests assert 0.57 over every 7th `f32` there and a 10⁷-point
/// sample of the other positive normals), so not always the bits of `libm::logf` (fdlibm's
/// `ln_positive_normal` is within 0.835 ulp). Plain `f64`
/// operations (Cortex-M4F does them in software, correctly rounded like any IEEE `f64`), so
/// the results are the same on every target. Outside its domain the result is finite or
/// ±∞ but meaningless, never a panic.
#[inline]
pub(crate) fn ln_positive_normal_tabled(x: f32) -> f32 {
    let bits = x.to_bits();
    let shifted = bits.wrapping_sub(LN_TABLE_START);
    let i = ((shifted >> 19) & 15) as usize;
    let k = (shifted as i32) >> 23;
    let z = f32::from_bits(bits.wrapping_sub(shifted & 0xff80_0000)) as f64;
    let (inverse_c, ln_c) = LN_TABLE[i];
    let r = z * inverse_c - 1.0;
    let r2 = r * r;
    let tail = -0.5 + r * (1.0 / 3.0 + r * (-0.25 + r * 0.2));
    ((k as f64 * LN2_F64 + ln_c) + (r + r2 * tail)) as f32
}

/// `ln 2` split for the exponential's reduction (fdlibm's `e_expf.c` constants).
const EXP_LN2_HI: f32 = f32::from_bits(0x3f31_7200);
const EXP_LN2_LO: f32 = f32::from_bits(0x35bf_be8e);
const INV_LN2: f32 = f32::from_bits(0x3fb8_aa3b);
/// fdlibm's fit of `x (eˣ + 1)/(eˣ − 1) ≈ 2 + P1 x² + P2 x⁴` on `[−0.3457, 0.3457]`.
const P1: f32 = f32::from_bits(0x3e2a_aa8f); // 0xaaaa8f.0p-26
const P2: f32 = f32::from_bits(0xbb35_5215); // -0xb55215.0p-32

/// The most negative argument of [`exp_non_positive`], `−87`: `e⁻⁸⁷ ≈ 1.6 · 10⁻³⁸` is still a
/// normal `f32`.
pub(crate) const EXP_ARGUMENT_MIN: f32 = -87.0;

/// `eˣ` for `x ∈ [EXP_ARGUMENT_MIN, 0]` (the callers clamp): the same bits as
/// `libm::expf(x)` there, within 0.92 ulp of the exact exponential (0.910 ulp measured against
/// `f64` over every `f32` in `[−87, −2⁻¹⁴]`; closer to 0 it is `1 + x`, correctly rounded). A NaN or an `x` outside the range gives a
/// finite, meaningless value, never a panic.
///
/// With `k = round(x / ln 2)` and `r = x − k ln 2 ∈ [−½ ln 2, ½ ln 2]` (as `hi − lo`):
/// `eʳ = 1 + r + r·c/(2 − c)` with `c = r − r²(P1 + r² P2)`, then `eˣ = 2ᵏ eʳ`.
#[inline]
pub(crate) fn exp_non_positive(x: f32) -> f32 {
    let magnitude = x.to_bits() & 0x7fff_ffff;
    let (hi, lo, k) = if magnitude > 0x3eb1_7218 {
        // |x| > ½ ln 2: k = −1 up to 1.5 ln 2, else x/ln 2 − ½ truncated (fdlibm's choice).
        let k = if magnitude > 0x3f85_1592 {
            (INV_LN2 * x - 0.5) as i32
        } else {
            -1
        };
        let kf = k as f32;
        (x - kf * EXP_LN2_HI, kf * EXP_LN2_LO, k)
    } else if magnitude > 0x3900_0000 {
        (x, 0.0, 0)
    } else {
        // |x| ≤ 2⁻¹⁴: 1 + x is correctly rounded.
        return 1.0 + x;
    };
    let r = hi - lo;
    let rr = r * r;
    let c = r - rr * (P1 + rr * P2);
    let y = 1.0 + (r * c / (2.0 - c) - lo + hi);
    // 2ᵏ for k ∈ [−126, 0] is a normal f32, and y · 2ᵏ rounds once, as scalbnf does there.
    let k = k.clamp(-126, 0);
    y * f32::from_bits(((0x7f + k) as u32) << 23)
}

// ---------------------------------------------------------------------------------------------
// sin and cos on [-pi/4, pi/4]
// ---------------------------------------------------------------------------------------------

/// Coefficients of `sin x ≈ x + x z (S1 + z (S2 + z S3))`, `z = x²`: a near-minimax fit
/// (Chebyshev interpolation of `(sin √z/√z − 1)/z` on `z ∈ [0, (π/4)²]`, computed for this
/// crate with `mpmath.chebyfit` at 40 digits, then rounded to `f32`). Fit error
/// `|approx − sin x| / sin x < 1.4·10⁻⁸` (0.23 · 2⁻²⁴) before `f32` rounding.
const SIN_S1: f32 = f32::from_bits(0xbe2a_aaa9); // -0.16666664
const SIN_S2: f32 = f32::from_bits(0x3c08_8614); // 0.008332748
const SIN_S3: f32 = f32::from_bits(0xb94d_64d8); // -0.0001958789
/// Coefficients of `cos x ≈ 1 − z/2 + z² (C1 + z (C2 + z C3))`: the same fit of
/// `(cos √z − 1 + z/2)/z²`; fit error below `1.1·10⁻⁹` relative (0.02 · 2⁻²⁴).
const COS_C1: f32 = f32::from_bits(0x3d2a_aaaa); // 0.041666664
const COS_C2: f32 = f32::from_bits(0xbab6_0969); // -0.0013888302
const COS_C3: f32 = f32::from_bits(0x37cd_ec4e); // 2.4547942e-5

/// `(sin x, cos x)` for `x ∈ [−π/4, π/4]`, without range reduction: within 0.81 ulp (sine)
/// and 0.76 ulp (cosine) of the exact values, measured against `f64` over **every** `f32` in
/// `[0, π/4]` (a release-build sweep of all 1 061 752 796 bit patterns: 0.8067 ulp at
/// `x = 0.7849041`, 0.7562 ulp at `x = 0.73383594`), and odd/even exactly (but `sin(−0)` is `+0`), so the same holds on `[−π/4, 0]`.
///
/// Both are polynomials in `z = x²` of the classical form (Cody & Waite, *Software Manual for
/// the Elementary Functions*, 1980, ch. 8; the shape fdlibm's `__kernel_sin`/`__kernel_cos`
/// use): the sine as `x + x·z·P(z)`, whose correction term is below `x/6` so its rounding
/// hardly shows; the cosine as `w + (((1 − w) − z/2) + z²·Q(z))` with `w = 1 − z/2`, where
/// `(1 − w) − z/2` recovers exactly the rounding error of `w` (Sterbenz), which takes the
/// cosine's error from 1.25 ulp (plain `1 − z/2 + z²Q`, same sweep) to 0.76. Plain `f32` multiplies and
/// adds in a fixed order (no FMA, no intrinsics), so the bits are the same on every target.
///
/// Outside `[−π/4, π/4]` the result is not the sine and cosine (and overflows to ±∞ for large
/// `|x|`), never a panic; NaN gives NaN. The callers pass `(π/4)·q` with `|q| ≤ 1`, whose product
/// is at most `π/4` in magnitude (rounding cannot push `FRAC_PI_4 · 1.0` past `FRAC_PI_4`).
#[inline]
pub(crate) fn sin_cos_quarter_pi(x: f32) -> (f32, f32) {
    let z = x * x;
    let sin = x + x * z * (SIN_S1 + z * (SIN_S2 + z * SIN_S3));
    let half_z = 0.5 * z;
    let w = 1.0 - half_z;
    let cos = w + (((1.0 - w) - half_z) + z * z * (COS_C1 + z * (COS_C2 + z * COS_C3)));
    (sin, cos)
}

#[cfg(test)]
mod sin_cos_tests {
    use super::sin_cos_quarter_pi;
    use super::tests::ulps;
    use core::f32::consts::FRAC_PI_4;

    /// Every `STEP`-th `f32` of `[0, π/4]` (STEP = 1 is the exhaustive sweep behind the
    /// documented 0.8067 / 0.7562 ulp; 97 in release and 1009 in debug builds keep the test
    /// short), against `f64` sine and cosine, plus the sweep's worst cases. The bounds asserted
    /// are 0.81 and 0.76 ulp.
    const STEP: u32 = if cfg!(debug_assertions) { 1009 } else { 97 };

    #[test]
    fn sin_cos_are_within_0_81_ulp_on_the_eighth_turn() {
        let (mut worst_sin, mut worst_cos) = (0.0f64, 0.0f64);
        let mut check = |x: f32| {
            let (s, c) = sin_cos_quarter_pi(x);
            worst_sin = worst_sin.max(ulps(s, libm::sin(x as f64)));
            worst_cos = worst_cos.max(ulps(c, libm::cos(x as f64)));
            // Odd and even exactly (sin(−0) is +0): the negative half needs no sweep of its own.
            let (s_neg, c_neg) = sin_cos_quarter_pi(-x);
            assert_eq!(c_neg.to_bits(), c.to_bits());
            assert_eq!(s_neg, -s);
            if x != 0.0 {
                assert_eq!(s_neg.to_bits(), (-s).to_bits());
            }
        };
        for bits in (0..=FRAC_PI_4.to_bits()).step_by(STEP as usize) {
            check(f32::from_bits(bits));
        }
        // The worst cases the exhaustive sweep found, and the ends.
        for x in [
            7.849_041e-1,
            7.338_359_4e-1,
            FRAC_PI_4,
            0.0,
            f32::MIN_POSITIVE,
        ] {
            check(x);
        }
        assert!(worst_sin < 0.81, "sin: {worst_sin} ulp");
        assert!(worst_cos < 0.76, "cos: {worst_cos} ulp");
    }

    #[test]
    fn sin_cos_at_the_ends_and_on_the_unit_circle() {
        assert_eq!(sin_cos_quarter_pi(0.0), (0.0, 1.0));
        assert_eq!(sin_cos_quarter_pi(-0.0), (0.0, 1.0));
        let (s, c) = sin_cos_quarter_pi(FRAC_PI_4);
        assert!((s - core::f32::consts::FRAC_1_SQRT_2).abs() <= f32::EPSILON);
        assert!((c - core::f32::consts::FRAC_1_SQRT_2).abs() <= f32::EPSILON);
        // s² + c² stays within a few ulp of 1 (the disk maps cap the radius for the rest).
        for k in 0..=10_000 {
            let x = FRAC_PI_4 * (k as f32 / 5_000.0 - 1.0);
            let (s, c) = sin_cos_quarter_pi(x);
            assert!((s * s + c * c - 1.0).abs() <= 4.0 * f32::EPSILON, "{x}");
        }
        assert!(sin_cos_quarter_pi(f32::NAN).0.is_nan());
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Error of `approx` in units in the last place of `f32` at the exact `f64` value
    /// (the spacing of the binade holding it, `2⁻¹⁴⁹` below the normal range).
    pub(super) fn ulps(approx: f32, exact: f64) -> f64 {
        let exponent = ((exact.abs().to_bits() >> 52) & 0x7ff) as i32 - 1023;
        let ulp = libm::exp2((exponent.max(-126) - 23) as f64);
        (approx as f64 - exact).abs() / ulp
    }

    /// Every `STEP`-th bit pattern (7 in release builds, 211 in debug ones; with `STEP = 1`,
    /// every `f32` of the ranges, the bounds asserted below were measured: 0.835 ulp for
    /// `ln`, 0.910 ulp for `exp`).
    const STEP: u32 = if cfg!(debug_assertions) { 211 } else { 7 };

    /// Bit patterns: every f32 in `[lo, hi)` with step `step`.
    fn patterns(lo: f32, hi: f32, step: u32) -> impl Iterator<Item = f32> {
        (lo.to_bits()..hi.to_bits())
            .step_by(step as usize)
            .map(f32::from_bits)
    }

    #[test]
    fn ln_equals_libm_and_is_within_an_ulp() {
        let mut worst = 0.0f64;
        let mut check = |x: f32| {
            let ours = ln_positive_normal(x);
            assert_eq!(ours.to_bits(), libm::logf(x).to_bits(), "ln({x:e})");
            worst = worst.max(ulps(ours, libm::log(x as f64)));
        };
        // Every STEP-th f32 in [2⁻²⁵, 2): the range 1 − u takes in the exponential warps.
        for x in patterns(2.980_232_2e-8, 2.0, STEP) {
            check(x);
        }
        // A 10⁷-point sample of every other positive normal f32, and the ends.
        let mut state = 0x2545_f491_4f6c_dd1du64;
        for _ in 0..10_000_000 {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            let bits = f32::MIN_POSITIVE.to_bits()
                + (state % (f32::MAX.to_bits() - f32::MIN_POSITIVE.to_bits() + 1) as u64) as u32;
            check(f32::from_bits(bits));
        }
        check(f32::MIN_POSITIVE);
        check(f32::MAX);
        assert!(worst < 0.84, "ln: {worst} ulp");
    }

    #[test]
    fn tabled_ln_is_within_0_57_ulp() {
        let mut worst = (0.0f64, 0.0f32);
        let mut check = |x: f32| {
            let e = ulps(ln_positive_normal_tabled(x), libm::log(x as f64));
            if e > worst.0 {
                worst = (e, x);
            }
        };
        // Every STEP-th f32 in [2⁻²⁵, 2): the range 1 − u and u/(1 − u) take in the warps.
        for x in patterns(2.980_232_2e-8, 2.0, STEP) {
            check(x);
        }
        let mut state = 0x2545_f491_4f6c_dd1du64;
        for _ in 0..10_000_000 {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            let bits = f32::MIN_POSITIVE.to_bits()
                + (state % (f32::MAX.to_bits() - f32::MIN_POSITIVE.to_bits() + 1) as u64) as u32;
            check(f32::from_bits(bits));
        }
        for x in [f32::MIN_POSITIVE, f32::MAX, 1.0, ONE_BELOW_ONE, 2.0, 0.5] {
            check(x);
        }
        assert_eq!(ln_positive_normal_tabled(1.0), 0.0);
        assert!(
            worst.0 < 0.57,
            "tabled ln: {} ulp at {:e}",
            worst.0,
            worst.1
        );
    }

    const ONE_BELOW_ONE: f32 = 0.999_999_94;

    #[test]
    fn exp_equals_libm_and_is_within_an_ulp() {
        let mut worst = 0.0f64;
        let mut check = |x: f32| {
            let ours = exp_non_positive(x);
            assert_eq!(ours.to_bits(), libm::expf(x).to_bits(), "exp({x:e})");
            worst = worst.max(ulps(ours, libm::exp(x as f64)));
        };
        // Every STEP-th f32 in [−87, −2⁻¹⁴) (below 2⁻¹⁴ both return 1 + x: a 10⁶-point sample).
        for x in patterns(6.103_515_6e-5, 87.0, STEP) {
            check(-x);
        }
        for x in patterns(0.0, 6.103_515_6e-5, 1031) {
            check(-x);
        }
        check(EXP_ARGUMENT_MIN);
        check(0.0);
        assert!(worst < 0.92, "exp: {worst} ulp");
    }

    #[test]
    fn outside_their_domains_the_kernels_do_not_panic() {
        for x in [f32::NAN, f32::INFINITY, -1.0, 0.0, 1.0e-40, -f32::MAX] {
            let _ = ln_positive_normal(x);
            let _ = ln_positive_normal_tabled(x);
            let _ = exp_non_positive(x);
        }
        let _ = exp_non_positive(1.0e3);
    }
}
