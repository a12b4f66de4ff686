//! Affine scrambling of the radical inverse: the randomisation of
//! [`crate::sampler::Halton`] whose cost does not grow with one hash per digit.
//!
//! Owen's scramble ([`super::radical_inverse_owen`]) and random digit permutations
//! ([`super::radical_inverse_permuted`]) pay a hash and a permutation for every digit. Here the
//! `K` leading digits (`B = b^K ≤ 2³¹`) of the index `i` are one integer `n = i mod B`, which
//! gets one b-adic affine map
//!
//! `n ↦ w = (M·n + c) mod B`, `M ≡ m₀ (mod b)`, `m₀ ∈ 1..b`,
//!
//! and the result is the radical inverse of `w`'s `K` digits. Because `(M·n + c) mod b^k`
//! depends only on `n mod b^k`, the `k` lowest digits of `w` (so the `k` leading digits of the
//! result) depend on the `k` lowest digits of the index only, and the map is a bijection at
//! every level (`M` is a unit): every elementary interval `[a/b^k, (a+1)/b^k)` keeps exactly
//! its points, as with a nested digit permutation. The shift `c` is uniform on `0..B`, so each
//! point is uniform. The shift is the random start of X. Wang and F. Hickernell
//! (*Randomized Halton sequences*, Math. Comput. Modelling 32, 2000), whose carries run
//! through all `K` digits; the random multiplier (a random unit of `ℤ/b^K`) plays the part of
//! the digit multipliers of H. Faure and C. Lemieux's generalised Halton sequences (*ACM
//! TOMACS* 19(4), 2009), which break the linear correlations between high Halton dimensions.
//!
//! Costs: one 64-bit multiply-add and one modulo by the constant `B` per value, then the
//! digit reversal of `w` (a constant-division per digit, or per block of digits with a
//! reversal table for bases 3–13), where the digit-wise scrambles pay a hash, a permutation
//! and a division per digit.

use super::scramble::scrambled_digits;

/// The first multiplier of C. Wellons' `lowbias32` (see `mix32`): one xorshift-multiply step
/// of the seed gives the shift, apart from the seed bits that give the multiplier.
const SHIFT_MULTIPLIER: u32 = 0x7feb_352d;
/// The LCG of PCG32's 32-bit variant (M. O'Neill, *PCG*, 2014): the tests' seed sequence.
#[cfg(test)]
const LCG_MULTIPLIER: u32 = 747_796_405;
/// The LCG increment of PCG32's 32-bit variant.
#[cfg(test)]
const LCG_INCREMENT: u32 = 2_891_336_453;

/// `table[v]` = the `digits`-digit reversal of `v < base^digits` (as `u8`, `base^digits ≤ 256`).
const fn reversal_table<const N: usize>(base: u32, digits: u32) -> [u8; N] {
    let mut table = [0u8; N];
    let mut v = 0;
    while v < N {
        let (mut rest, mut reversed, mut k) = (v as u32, 0u32, 0);
        while k < digits {
            reversed = reversed * base + rest % base;
            rest /= base;
            k += 1;
        }
        table[v] = reversed as u8;
        v += 1;
    }
    table
}

const REVERSED_3: [u8; 243] = reversal_table(3, 5);
const REVERSED_5: [u8; 125] = reversal_table(5, 3);
const REVERSED_7: [u8; 49] = reversal_table(7, 2);
const REVERSED_11: [u8; 121] = reversal_table(11, 2);
const REVERSED_13: [u8; 169] = reversal_table(13, 2);

/// `⌊(x · n) / 2³²⌋`: a 32-bit hash scaled onto `0..n`.
#[inline(always)]
const fn scale(x: u32, n: u32) -> u32 {
    ((x as u64 * n as u64) >> 32) as u32
}

/// The radical inverse of `index` in base `base` with the affine scramble of `seed` (see the
/// module docs), as a 0.32 fraction.
///
/// Exactly: with `K = max{k : b^k ≤ 2³¹}` (`K = 1` for a base above 2³¹) and `B = b^K`, let
/// `n = index mod B`, `m₀ = 1 + ⌊seed·(b−1)/2³²⌋` (for a composite base whose `m₀` shares a
/// factor with it, `m₀ = 1`), `M = m₀ + b·⌊rotl(seed, 16)·(B/b)/2³²⌋` (a unit modulo `B`,
/// `M < B`), `t = (seed ⊕ (seed >> 16))·0x7feb352d (mod 2³²)`, `c = ⌊t·B/2³²⌋` and
/// `w = (M·n + c) mod B`. The scrambled digit string is
/// the `K`-digit reversal of `w`, read as the integer `N < B`; the result is the midpoint of
/// its cell, `⌊(2N + 1)·2³¹ / B⌋`, which lies strictly inside `[N/B, (N+1)/B)` when cells hold
/// at least two fractions (`B ≤ 2³¹`, every base up to 2³¹); for a base above 2³¹ (cells of
/// one or two fractions) it is the middle one of the fractions `⌈N·2³²/b⌉ … ⌈(N+1)·2³²/b⌉ − 1`.
/// Digits past the `K`-th do not change the value. Base 2 is `x ↦ x ⊕ mix32(seed)` of the bit
/// reversal, bases 0 and 1 give 0.
///
/// ```
/// use vzorek::qmc::radical_inverse_affine;
/// // The first digit of i = 0, 1, 2 in base 3 takes each value once, for any seed.
/// for seed in [0, 1, 0xdead_beef] {
///     let mut first: Vec<u64> = (0..3)
///         .map(|i| radical_inverse_affine(3, i, seed) as u64 * 3 >> 32)
///         .collect();
///     first.sort();
///     assert_eq!(first, [0, 1, 2]);
/// }
/// ```
#[inline]
pub fn radical_inverse_affine(base: u32, index: u64, seed: u32) -> u32 {
    radical_inverse_affine_inline(base, index, seed)
}

/// [`radical_inverse_affine`], inlined on 64-bit targets (for the Halton sampler's first
/// dimensions, where the base is a constant after inlining); elsewhere one out-of-line
/// copy, for code size.
#[cfg_attr(target_pointer_width = "64", inline(always))]
#[cfg_attr(not(target_pointer_width = "64"), inline(never))]
pub(crate) fn radical_inverse_affine_inline(base: u32, index: u64, seed: u32) -> u32 {
    match base {
        0 | 1 => 0,
        2 => (index as u32).reverse_bits() ^ super::scramble::mix32(seed),
        3 => affine_in_base(
            3,
            const { scrambled_digits(3) },
            5,
            &REVERSED_3,
            index,
            seed,
        ),
        5 => affine_in_base(
            5,
            const { scrambled_digits(5) },
            3,
            &REVERSED_5,
            index,
            seed,
        ),
        7 => affine_in_base(
            7,
            const { scrambled_digits(7) },
            2,
            &REVERSED_7,
            index,
            seed,
        ),
        11 => affine_in_base(
            11,
            const { scrambled_digits(11) },
            2,
            &REVERSED_11,
            index,
            seed,
        ),
        13 => affine_in_base(
            13,
            const { scrambled_digits(13) },
            2,
            &REVERSED_13,
            index,
            seed,
        ),
        _ => with_digit_base(base, index, seed),
    }
}

/// Bases without a reversal table: digits one at a time, with the base a literal for the
/// primes up to 53 so that divisions become multiplications.
#[inline(always)]
fn with_digit_base(base: u32, index: u64, seed: u32) -> u32 {
    // Both paths give the same values (a unit test checks), so 32-bit targets keep only the
    // runtime one, for code size.
    #[cfg(not(target_pointer_width = "64"))]
    macro_rules! arms {
        ($($b:literal)*) => {
            affine_in_runtime_base(base, index, seed)
        };
    }
    #[cfg(target_pointer_width = "64")]
    macro_rules! arms {
        ($($b:literal)*) => {
            match base {
                $($b => affine_in_base($b, const { scrambled_digits($b) }, 1, &[], index, seed),)*
                other => affine_in_runtime_base(other, index, seed),
            }
        };
    }
    arms!(17 19 23 29 31 37 41 43 47 53)
}

/// The shift `c = ⌊t·B/2³²⌋`, `t = (seed ⊕ (seed >> 16))·0x7feb352d mod 2³²`, of `seed`
/// (see [`radical_inverse_affine`]).
#[inline(always)]
const fn affine_shift(seed: u32, cells: u32) -> u32 {
    scale((seed ^ (seed >> 16)).wrapping_mul(SHIFT_MULTIPLIER), cells)
}

/// [`radical_inverse_affine`] for `base ≥ 3`, `digits = K`, the digit reversal done in
/// blocks of `block` digits by `table` (`block = 1`: no table). Inlined with literal
/// arguments, the reversal loop unrolls and every division is by a constant.
#[inline(always)]
fn affine_in_base(base: u32, digits: u32, block: u32, table: &[u8], index: u64, seed: u32) -> u32 {
    let cells = (base as u64).pow(digits);
    let low = if index < cells { index } else { index % cells };
    let multiplier = block_multiplier(base, cells as u32, seed) as u64;
    // M < B ≤ 2³² and n, c < B, so the affine map fits 64 bits.
    let mut rest = ((multiplier * low + affine_shift(seed, cells as u32) as u64) % cells) as u32;
    let block_power = base.pow(block);
    let mut numerator = 0u64;
    for _ in 0..digits / block {
        let value = rest % block_power;
        rest /= block_power;
        let reversed = if block == 1 {
            value
        } else {
            table[value as usize] as u32
        };
        numerator = numerator * block_power as u64 + reversed as u64;
    }
    let tail = digits % block;
    if tail != 0 {
        // `rest < b^tail` now; its reversal is the full block's, divided by b^(block − tail).
        numerator = numerator * base.pow(tail) as u64
            + (table[rest as usize] as u32 / base.pow(block - tail)) as u64;
    }
    place_in_cell(numerator, cells)
}

/// [`affine_in_base`] with the digits one at a time for a base only known at run time: the
/// same values, with the divisions by `b` done by D. Lemire's direct remainder (*Faster
/// remainder by direct computation*, 2019): with `c = ⌊(2⁶⁴ − 1)/b⌋ + 1`,
/// `n / b = ⌊c·n / 2⁶⁴⌋` for every 32-bit `n`. So a value costs three 64-bit divisions (the
/// constant, the affine map's modulo and the final placement), not one per digit.
#[inline(never)]
fn affine_in_runtime_base(base: u32, index: u64, seed: u32) -> u32 {
    let digits = scrambled_digits(base);
    let cells = (base as u64).pow(digits);
    let magic = u64::MAX / base as u64 + 1;
    let low = if index < cells { index } else { index % cells };
    let multiplier = block_multiplier(base, cells as u32, seed) as u64;
    let mut rest = ((multiplier * low + affine_shift(seed, cells as u32) as u64) % cells) as u32;
    let mut numerator = 0u64;
    for _ in 0..digits {
        let next = ((magic as u128 * rest as u128) >> 64) as u32;
        numerator = numerator * base as u64 + (rest - next * base) as u64;
        rest = next;
    }
    place_in_cell(numerator, cells)
}

/// Primes with a precomputed [`PrimeConstants`] entry: `PRIMES[..TABULATED_PRIMES]`
/// (bases up to 1619; 6 KiB), enough for paths of 36 bounces at 7 dimensions each.
const TABULATED_PRIMES: usize = 256;

/// What [`radical_inverse_affine_prime`] needs of a prime base `b`, computed at compile time:
/// the divisions of [`affine_in_runtime_base`] become multiplications. (32 bytes an entry.)
#[derive(Clone, Copy)]
struct PrimeConstants {
    /// `⌈2⁶⁴ / b⌉`: `n / b = ⌊c·n / 2⁶⁴⌋` for every 32-bit `n` (D. Lemire, *Faster remainder
    /// by direct computation*, 2019, theorem 1 with F = 64, N = 32).
    divisor: u64,
    /// `m' = ⌈2^(64 + L) / b^K⌉ − 2⁶⁴` with `L = ⌈log₂ b^K⌉` (`2^(L−1) < b^K < 2^L`, so
    /// `0 < m' < 2⁶⁴`). With `m = 2⁶⁴ + m'`, `m·b^K − 2^(64+L) < b^K ≤ 2^L`, so
    /// (T. Granlund and P. Montgomery, *Division by invariant integers using multiplication*,
    /// 1994, theorem 4.2) `⌊y / b^K⌋ = ⌊(y + ⌊m'·y / 2⁶⁴⌋) / 2^L⌋` for every `y < 2⁶⁴`, and the
    /// cell midpoint `⌊x·2³¹ / b^K⌋ = x' + ⌊m'·x' / 2⁶⁴⌋` for `x < 2·b^K < 2^(L+1)`,
    /// `x' = x·2^(31−L) < 2³²` (the error term stays below `x'·2^L / (b^K·2⁶⁴) < 2⁻³²`, less
    /// than the distance `1/b^K` of `x'·2^L/b^K` to the next integer).
    reciprocal: u64,
    /// `b^K`.
    cells: u32,
    /// `b^(K−1)`: the range of the multiplier's high part.
    leading: u32,
    /// `b`.
    base: u16,
    /// `K`.
    digits: u8,
    /// `L`.
    log2: u8,
}

const fn prime_constants(base: u32) -> PrimeConstants {
    let digits = scrambled_digits(base);
    let cells = (base as u64).pow(digits);
    let log2 = 64 - (cells - 1).leading_zeros();
    // b^K is odd, so 2^(64 + L) / b^K is never an integer: ⌈·⌉ = ⌊·⌋ + 1.
    PrimeConstants {
        divisor: u64::MAX / base as u64 + 1,
        reciprocal: ((1u128 << (64 + log2)) / cells as u128 + 1 - (1u128 << 64)) as u64,
        cells: cells as u32,
        leading: (cells / base as u64) as u32,
        base: base as u16,
        digits: digits as u8,
        log2: log2 as u8,
    }
}

static PRIME_CONSTANTS: [PrimeConstants; TABULATED_PRIMES] = {
    let mut table = [prime_constants(3); TABULATED_PRIMES];
    let mut k = 1;
    while k < TABULATED_PRIMES {
        table[k] = prime_constants(crate::qmc::PRIMES[k]);
        k += 1;
    }
    table
};

/// `radical_inverse_affine(PRIMES[prime], index, seed)`, bit for bit (a unit test compares
/// every prime), with the division constants of the first [`TABULATED_PRIMES`] primes from a
/// table: the affine map's modulo and the cell midpoint are one multiply-high each by the
/// reciprocal of `b^K`, and each digit one multiply-high by that of `b`, where the
/// runtime-base path divides three times and tests the multiplier's GCD. Bases 3–13 keep
/// their block tables. `prime` must be in `1..PRIME_COUNT`. (The sampler calls the two
/// halves itself, so that the block-table bases inline as before.)
#[cfg(test)]
fn radical_inverse_affine_prime(prime: usize, index: u64, seed: u32) -> u32 {
    if is_tabulated(prime) {
        radical_inverse_affine_tabulated(prime, index, seed)
    } else {
        radical_inverse_affine(crate::qmc::PRIMES[prime], index, seed)
    }
}

/// Whether `PRIMES[prime]` has a table entry for [`radical_inverse_affine_tabulated`]
/// (bases 3–13 keep their block tables in [`radical_inverse_affine`]).
#[inline(always)]
pub(crate) const fn is_tabulated(prime: usize) -> bool {
    prime >= 6 && prime < TABULATED_PRIMES
}

/// `radical_inverse_affine(PRIMES[prime], index, seed)` for a prime with
/// [`is_tabulated`] (panics otherwise: a table index out of bounds). Inlined into the
/// sampler on 64-bit targets; out of line elsewhere, for code size (a micro:bit's flash).
#[cfg_attr(target_pointer_width = "64", inline(always))]
#[cfg_attr(not(target_pointer_width = "64"), inline(never))]
pub(crate) fn radical_inverse_affine_tabulated(prime: usize, index: u64, seed: u32) -> u32 {
    affine_in_tabulated_base(&PRIME_CONSTANTS[prime], index, seed)
}

/// [`affine_in_runtime_base`] for a tabulated prime, with every division a multiplication
/// by a table constant (`b < 2¹⁶`, so the digit loop is 32-bit).
#[inline(always)]
fn affine_in_tabulated_base(constants: &PrimeConstants, index: u64, seed: u32) -> u32 {
    let (base, cells) = (constants.base as u32, constants.cells);
    let low = if index < cells as u64 {
        index
    } else if index < 1 << 63 {
        constants.reduce(index)
    } else {
        index % cells as u64
    };
    // M = m₀ + b·⌊rotl(seed, 16)·b^(K−1)/2³²⌋ with m₀ = 1 + ⌊seed·(b−1)/2³²⌋ (a unit: b prime).
    let multiplier =
        1 + scale(seed, base - 1) + base * scale(seed.rotate_left(16), constants.leading);
    // M, n, c < B ≤ 2³¹: the affine map is below 2⁶².
    let rest = constants.reduce(multiplier as u64 * low + affine_shift(seed, cells) as u64) as u32;
    // K is 2 to 7 for the tabulated primes 17–1619: an unrolled reversal per count.
    let divisor = constants.divisor;
    let numerator = match constants.digits {
        7 => reverse_digits::<7>(rest, base, divisor),
        6 => reverse_digits::<6>(rest, base, divisor),
        5 => reverse_digits::<5>(rest, base, divisor),
        4 => reverse_digits::<4>(rest, base, divisor),
        3 => reverse_digits::<3>(rest, base, divisor),
        _ => reverse_digits::<2>(rest, base, divisor),
    };
    // 2N + 1 < 2B ≤ 2^(L+1).
    constants.midpoint(2 * numerator + 1)
}

impl PrimeConstants {
    /// `y mod b^K` for `y < 2⁶³` (see [`PrimeConstants::reciprocal`]).
    #[inline(always)]
    fn reduce(&self, y: u64) -> u64 {
        let high = ((self.reciprocal as u128 * y as u128) >> 64) as u64;
        // high ≤ y, so the sum stays below 2⁶⁴.
        let quotient = (y + high) >> self.log2;
        y - quotient * self.cells as u64
    }

    /// `⌊x·2³¹ / b^K⌋` for `x < 2·b^K` (see [`PrimeConstants::reciprocal`]).
    #[inline(always)]
    fn midpoint(&self, x: u32) -> u32 {
        let scaled = x << (31 - self.log2 as u32);
        scaled + ((self.reciprocal as u128 * scaled as u128) >> 64) as u32
    }
}

/// The `K`-digit base-`base` reversal of `rest < base^K`, with `divisor = ⌈2⁶⁴ / base⌉`.
#[inline(always)]
fn reverse_digits<const K: u32>(mut rest: u32, base: u32, divisor: u64) -> u32 {
    let mut numerator = 0u32;
    for _ in 0..K {
        let next = ((divisor as u128 * rest as u128) >> 64) as u32;
        numerator = numerator * base + (rest - next * base);
        rest = next;
    }
    numerator
}

/// The midpoint of cell `n` of `cells` in 0.32 fixed point (see [`radical_inverse_affine`]).
#[inline(always)]
fn place_in_cell(n: u64, cells: u64) -> u32 {
    if cells <= 1 << 31 {
        (((2 * n + 1) << 31) / cells) as u32
    } else {
        // Fewer than two fractions per cell: the midpoint could round below the cell.
        let first = (n << 32).div_ceil(cells);
        let end = ((n + 1) << 32).div_ceil(cells);
        (first + (end - first - 1) / 2) as u32
    }
}

/// `M = m₀ + b·⌊rotl(seed, 16)·(B/b)/2³²⌋` with `m₀ = 1 + ⌊seed·(b−1)/2³²⌋`; for a composite
/// base whose `m₀` shares a factor with it, `m₀ = 1`, so `M` is always a unit modulo `B`.
#[inline(always)]
fn block_multiplier(base: u32, block_power: u32, seed: u32) -> u32 {
    let mut low = 1 + scale(seed, base - 1);
    // 1 ≤ low < b, so for the literal prime bases the test folds away.
    if !is_small_prime(base) && greatest_common_divisor(low, base) != 1 {
        low = 1;
    }
    low + base * scale(seed.rotate_left(16), block_power / base)
}

/// Whether `base` is one of the primes up to 53 that have literal dispatch arms.
#[inline(always)]
const fn is_small_prime(base: u32) -> bool {
    matches!(
        base,
        3 | 5 | 7 | 11 | 13 | 17 | 19 | 23 | 29 | 31 | 37 | 41 | 43 | 47 | 53
    )
}

/// Binary GCD (Stein).
#[inline(always)]
const fn greatest_common_divisor(mut a: u32, mut b: u32) -> u32 {
    if a == 0 || b == 0 {
        return a | b;
    }
    let shift = (a | b).trailing_zeros();
    a >>= a.trailing_zeros();
    while b != 0 {
        b >>= b.trailing_zeros();
        if a > b {
            core::mem::swap(&mut a, &mut b);
        }
        b -= a;
    }
    a << shift
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn values_stay_in_their_cell_for_bases_above_two_to_the_31() {
        // Fuzzer finding: with b = 3593077564 (K = 1, 1.2 fractions per cell) the midpoint
        // formula put index 14123287388461749773 into the cell of its neighbour.
        for base in [3_593_077_564u32, (1 << 31) + 1, u32::MAX] {
            for index in [
                0u64,
                1,
                14_123_287_388_461_749_772,
                14_123_287_388_461_749_773,
            ] {
                for seed in [0u32, u32::MAX] {
                    let x = radical_inverse_affine(base, index, seed);
                    let cell = (x as u64 * base as u64) >> 32;
                    let multiplier = block_multiplier(base, base, seed) as u64;
                    let expected = (multiplier * (index % base as u64)
                        + affine_shift(seed, base) as u64)
                        % base as u64;
                    assert_eq!(cell, expected, "base {base} index {index} seed {seed}");
                }
            }
        }
    }

    /// The documented definition, step by step in 128-bit arithmetic and with a digit loop
    /// (no tables, no reciprocals).
    fn affine_by_definition(base: u32, index: u64, seed: u32) -> u32 {
        let b = base as u128;
        let digits = scrambled_digits(base);
        let cells = b.pow(digits);
        let n = index as u128 % cells;
        let mut m0 = 1 + ((seed as u128 * (b - 1)) >> 32);
        if greatest_common_divisor(m0 as u32, base) != 1 {
            m0 = 1;
        }
        let multiplier = m0 + b * ((seed.rotate_left(16) as u128 * (cells / b)) >> 32);
        let t = (seed ^ (seed >> 16)).wrapping_mul(0x7feb_352d);
        let shift = (t as u128 * cells) >> 32;
        let mut w = (multiplier * n + shift) % cells;
        let mut reversed = 0u128;
        for _ in 0..digits {
            reversed = reversed * b + w % b;
            w /= b;
        }
        if cells <= 1 << 31 {
            (((2 * reversed + 1) << 31) / cells) as u32
        } else {
            let first = (reversed << 32).div_ceil(cells);
            let end = ((reversed + 1) << 32).div_ceil(cells);
            (first + (end - first - 1) / 2) as u32
        }
    }

    #[test]
    fn every_path_computes_the_documented_definition() {
        let bases = (3u32..60).chain([
            59,
            61,
            271,
            1619,
            1621,
            8161,
            65_521,
            65_537,
            1 << 20,
            (1 << 31) - 1,
            1 << 31,
            (1 << 31) + 1,
            3_593_077_564,
            u32::MAX,
        ]);
        let mut seed = 0x9e37_79b9u32;
        for base in bases {
            let cells = (base as u64).pow(scrambled_digits(base));
            for index in [
                0u64,
                1,
                2,
                base as u64 - 1,
                base as u64,
                4_321,
                cells - 1,
                cells,
            ]
            .into_iter()
            .chain([cells + 17, 1 << 40, (1 << 63) - 1, 1 << 63, u64::MAX])
            {
                seed = seed
                    .wrapping_mul(LCG_MULTIPLIER)
                    .wrapping_add(LCG_INCREMENT);
                for s in [seed, 0, u32::MAX] {
                    assert_eq!(
                        radical_inverse_affine(base, index, s),
                        affine_by_definition(base, index, s),
                        "base {base} index {index} seed {s:#x}"
                    );
                }
            }
        }
    }

    #[test]
    fn leading_digits_are_a_bijection_of_the_lowest_index_digits() {
        // For b^k consecutive indices from any start, the k leading digits of the results
        // take every value once (each elementary interval of volume b^-k holds one point),
        // for every k up to three and several seeds.
        for base in [3u32, 5, 7, 13, 17, 19, 53, 59, 271, 1619, 8161] {
            for k in 1..=3u32 {
                let cells = (base as u64).pow(k);
                if cells > 200_000 {
                    continue;
                }
                for (seed, start) in [(0u32, 0u64), (0xdead_beef, 12_345), (u32::MAX, 1 << 33)] {
                    let mut seen = [0u64; 200_000 / 64 + 1];
                    for i in start..start + cells {
                        let x = radical_inverse_affine(base, i, seed) as u128;
                        let cell = ((x * cells as u128) >> 32) as usize;
                        let bit = 1 << (cell % 64);
                        assert!(
                            seen[cell / 64] & bit == 0,
                            "base {base} k {k} seed {seed:#x}: cell {cell} twice"
                        );
                        seen[cell / 64] |= bit;
                    }
                }
            }
        }
    }

    #[test]
    fn the_runtime_base_path_equals_the_literal_one() {
        for base in [17u32, 19, 53, 59, 8161, 65_521, 65_537, 1 << 20, u32::MAX] {
            for index in [0u64, 1, 12_345, u32::MAX as u64, u64::MAX] {
                for seed in [0u32, 7, u32::MAX] {
                    assert_eq!(
                        affine_in_runtime_base(base, index, seed),
                        affine_in_base(base, scrambled_digits(base), 1, &[], index, seed),
                        "base {base} index {index} seed {seed}"
                    );
                }
            }
        }
    }

    #[test]
    fn the_tabulated_prime_path_equals_the_general_one() {
        // Every prime, indices around the cell counts and the 32-bit limits, seeds from an
        // LCG: the table-driven path is the same function, bit for bit.
        let mut seed = 0x2545_f491u32;
        for prime in 1..crate::qmc::PRIME_COUNT {
            let base = crate::qmc::PRIMES[prime];
            let cells = (base as u64).pow(scrambled_digits(base));
            let indices = [
                0u64,
                1,
                base as u64 - 1,
                base as u64,
                31_104 * 64 + 12_345,
                cells - 1,
                cells,
                cells + 1,
                u32::MAX as u64,
                u64::MAX,
            ];
            for (k, index) in indices.into_iter().enumerate() {
                seed = seed
                    .wrapping_mul(LCG_MULTIPLIER)
                    .wrapping_add(LCG_INCREMENT);
                for s in [seed, 0, u32::MAX] {
                    assert_eq!(
                        radical_inverse_affine_prime(prime, index, s),
                        radical_inverse_affine(base, index, s),
                        "prime {prime} (base {base}) index {index} seed {s:#x} (case {k})"
                    );
                }
            }
            for index in 0..200u64 {
                let index = index.wrapping_mul(0x9e37_79b9_7f4a_7c15) >> (index % 40);
                assert_eq!(
                    radical_inverse_affine_prime(prime, index, seed ^ index as u32),
                    radical_inverse_affine(base, index, seed ^ index as u32),
                    "prime {prime} index {index}"
                );
            }
        }
    }

    #[test]
    fn the_reciprocal_divides_exactly_at_every_edge() {
        // For every tabulated prime: the cell midpoint ⌊x·2³¹ / b^K⌋ at the ends of its range
        // and on both sides of 256 quotient steps, and y mod b^K near multiples of b^K and at
        // the ends of the affine map's range (below 2⁶²) and of the reduction's (2⁶³).
        for constants in &PRIME_CONSTANTS[1..] {
            let cells = constants.cells as u64;
            let limit = 2 * cells;
            let ends = [1u64, 2, 3, limit - 1, limit - 3];
            // The smallest x whose quotient reaches q = k·2²⁴, and its neighbours.
            let steps = (0..256u64).flat_map(|k| {
                let x = ((k << 24) * cells).div_ceil(1 << 31);
                [x.saturating_sub(1), x, x + 1]
            });
            for x in ends.into_iter().chain(steps).filter(|&x| x < limit) {
                let expected = (x << 31) / cells;
                let got = constants.midpoint(x as u32);
                assert_eq!(got as u64, expected, "base {} x {x}", constants.base);
            }
            let multiples = (0..64u64).flat_map(|k| {
                let y = (cells * cells - 1) / 64 * k / cells * cells;
                [y.saturating_sub(1), y, y + 1]
            });
            let tops = [cells * cells - 1, (1 << 62) - 1, (1 << 63) - 1];
            for y in multiples
                .chain(tops)
                .chain([((1 << 63) - 1) / cells * cells])
            {
                assert_eq!(
                    constants.reduce(y),
                    y % cells,
                    "base {} y {y}",
                    constants.base
                );
            }
        }
    }

    #[test]
    fn reversal_tables_reverse_their_digits() {
        assert_eq!(REVERSED_3[1], 81); // 00001₃ → 10000₃
        assert_eq!(REVERSED_3[5], 2 * 81 + 27); // 00012₃ → 21000₃
        assert_eq!(REVERSED_7[1], 7);
        assert_eq!(REVERSED_13[13 * 2 + 5], 5 * 13 + 2);
    }

    #[test]
    fn block_multipliers_are_units_modulo_the_block() {
        for base in [3u32, 5, 7, 11, 13, 17, 53, 8161, 4, 6, 9, 1 << 20] {
            for seed in [0u32, 1, u32::MAX, 0x8000_0000, 0x1234_5678] {
                assert_eq!(
                    greatest_common_divisor(block_multiplier(base, base, seed), base),
                    1
                );
                let block = match base {
                    3 => 5,
                    5 => 3,
                    7 | 11 | 13 => 2,
                    _ => 1,
                };
                let m = block_multiplier(base, base.pow(block), seed);
                assert_ne!(m % base, 0, "base {base} seed {seed:#x}");
            }
        }
    }
}
