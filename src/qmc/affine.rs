//! Block-affine scrambling of the radical inverse: the randomisation of
//! [`crate::sampler::Halton`] whose cost does not grow with one hash per digit.
//!
//! Owen's scramble ([`super::radical_inverse_owen`]) and random digit permutations
//! ([`super::radical_inverse_permuted`]) pay a hash and a permutation for every digit. Here the
//! `K` leading digits (`b^K ≤ 2³¹`) are taken from the index `g` at a time, as one block
//! `v < B = b^g` (`g` the largest with `b^g ≤ 256` for `b ≤ 13`, else 1), and each block gets
//! one b-adic affine map
//!
//! `v ↦ (M·v + c_t) mod B`, `M ≡ m₀ (mod b)`, `m₀ ∈ 1..b`,
//!
//! then its `g` digits are reversed by a constant table. Because `(M·v + c) mod b^k` depends
//! only on `v mod b^k`, the `k` lowest digits of every block (so the `k` leading digits of the
//! result) depend on the `k` lowest digits of the index only, and the map is a bijection at
//! every level: every elementary interval `[a/b^k, (a+1)/b^k)` keeps exactly its points, as
//! with a digit permutation. The shift `c_t` is uniform per block, so each point is uniform.
//! The multiplier is shared by the blocks of one seed, as H. Faure and C. Lemieux's
//! generalised Halton sequences (*ACM TOMACS* 19(4), 2009) share one digit multiplier per
//! dimension; the block shifts are the random-start idea of X. Wang and F. Hickernell
//! (*Randomized Halton sequences*, 2000), without carries between blocks.
//!
//! Costs: one multiply-add, one modulo by a constant and one table read per block, where
//! the digit-wise scrambles pay a hash, a permutation and a division per digit.

use super::scramble::scrambled_digits;

/// The LCG of PCG32's 32-bit variant (M. O'Neill, *PCG*, 2014): advances the per-block shift.
const LCG_MULTIPLIER: u32 = 747_796_405;
/// The LCG increment of PCG32's 32-bit variant.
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

/// The radical inverse of `index` in base `base` with the block-affine scramble of `seed`
/// (see the module docs), as a 0.32 fraction.
///
/// Exactly: with `K = max{k : b^k ≤ 2³¹}`, the `K` lowest base-`b` digits of `index` are cut
/// into blocks of `g` digits from the lowest (the last block may be shorter, `g'` digits,
/// `B' = b^g'`); with `m₀ = 1 + ⌊seed·(b−1)/2³²⌋`,
/// `M = m₀ + b·⌊rotl(seed, 16)·(B/b)/2³²⌋` and the LCG `t₀ = seed`,
/// `t_{j+1} = 747796405·t_j + 2891336453 (mod 2³²)`, block `j` (value `v_j`) becomes
/// `w_j = (M·v_j + ⌊u_j·B'/2³²⌋) mod B'` with `u_j = t_{j+1} ⊕ (t_{j+1} >> 16)`; the
/// scrambled digit string is the digit reversal of each `w_j`, blocks in order, read as the
/// integer `N < b^K`; the result is the midpoint of its cell, `⌊(2N + 1)·2³¹ / b^K⌋`, which
/// lies strictly inside `[N/b^K, (N+1)/b^K)` when cells hold at least two fractions
/// (`b^K ≤ 2³¹`, every base up to 2³¹); for a base above 2³¹ (`K = 1`, cells of one or two
/// fractions) it is the middle one of the fractions `⌈N·2³²/b⌉ … ⌈(N+1)·2³²/b⌉ − 1`. Digits past
/// the `K`-th do not change the value. Base 2 is `x ↦ x ⊕ hash` of the bit reversal, bases 0 and
/// 1 give 0.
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

/// Bases without a table: blocks of one digit, with the base a literal for the primes up to
/// 53 so that divisions become multiplications.
#[inline(always)]
fn with_digit_base(base: u32, index: u64, seed: u32) -> u32 {
    // Blocks of one digit give the same values by either path (a unit test checks), so
    // 32-bit targets keep only the runtime one, for code size.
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

/// [`radical_inverse_affine`] for `base ≥ 3`, `digits = K`, blocks of `block` digits
/// reversed by `table` (`block = 1`: no table). Inlined with literal arguments, the block
/// loop unrolls and every division is by a constant. Only the `K` lowest digits matter, so
/// after one reduction modulo `b^K < 2³¹` everything is 32-bit.
#[inline(always)]
fn affine_in_base(base: u32, digits: u32, block: u32, table: &[u8], index: u64, seed: u32) -> u32 {
    let cell_count = (base as u64).pow(digits);
    let mut low = (index % cell_count) as u32;
    let block_power = base.pow(block);
    let multiplier = block_multiplier(base, block_power, seed) as u64;
    let (mut state, mut numerator) = (seed, 0u32);
    let mut step = |low: &mut u32, power: u32, shorter_by: u32| {
        let value = *low % power;
        *low /= power;
        state = state
            .wrapping_mul(LCG_MULTIPLIER)
            .wrapping_add(LCG_INCREMENT);
        let shift = scale(state ^ (state >> 16), power);
        // M < B + b and v < B, so for b < 2¹⁶ the affine map fits 32 bits.
        let scrambled = if base < 1 << 16 {
            (multiplier as u32 * value + shift) % power
        } else {
            ((multiplier * value as u64 + shift as u64) % power as u64) as u32
        };
        let reversed = if block == 1 {
            scrambled
        } else {
            // A shorter block's reversal is the full block's, divided by b^(block − width).
            table[scrambled as usize] as u32 / base.pow(shorter_by)
        };
        numerator = numerator * power + reversed;
    };
    for _ in 0..digits / block {
        step(&mut low, block_power, 0);
    }
    let rest = digits % block;
    if rest != 0 {
        step(&mut low, base.pow(rest), block - rest);
    }
    place_in_cell(numerator as u64, cell_count)
}

/// [`affine_in_base`] with blocks of one digit for a base only known at run time: the same
/// values, with the divisions by `b` done by D. Lemire's direct remainder (*Faster remainder
/// by direct computation*, 2019): with `c = ⌊(2⁶⁴ − 1)/b⌋ + 1`, `n / b = ⌊c·n / 2⁶⁴⌋` and
/// `n mod b = ⌊((c·n) mod 2⁶⁴)·b / 2⁶⁴⌋` for every 32-bit `n`. So a value costs two 64-bit
/// divisions (the constant and the final placement), not two per digit.
#[inline(never)]
fn affine_in_runtime_base(base: u32, index: u64, seed: u32) -> u32 {
    let digits = scrambled_digits(base);
    let cell_count = (base as u64).pow(digits);
    let magic = u64::MAX / base as u64 + 1;
    let divide = |n: u32| ((magic as u128 * n as u128) >> 64) as u32;
    let remainder = |n: u32| {
        let low = magic.wrapping_mul(n as u64);
        ((low as u128 * base as u128) >> 64) as u32
    };
    let mut low = if index < cell_count {
        index as u32
    } else {
        (index % cell_count) as u32
    };
    let multiplier = block_multiplier(base, base, seed) as u64;
    let (mut state, mut numerator) = (seed, 0u64);
    for _ in 0..digits {
        let value = remainder(low);
        low = divide(low);
        state = state
            .wrapping_mul(LCG_MULTIPLIER)
            .wrapping_add(LCG_INCREMENT);
        let shift = scale(state ^ (state >> 16), base);
        let affine = multiplier * value as u64 + shift as u64;
        // M < b and v < b, so the sum is below 2⁶⁴ but may exceed 2³²: reduce it in two steps.
        let scrambled = if affine <= u32::MAX as u64 {
            remainder(affine as u32)
        } else {
            (affine % base as u64) as u32
        };
        numerator = numerator * base as u64 + scrambled as u64;
    }
    place_in_cell(numerator, cell_count)
}

/// Primes with a precomputed [`PrimeConstants`] entry: `PRIMES[..TABULATED_PRIMES]`
/// (bases up to 1619; 6 KiB), enough for paths of 36 bounces at 7 dimensions each.
const TABULATED_PRIMES: usize = 256;

/// What [`radical_inverse_affine_prime`] needs of a prime base `b`, computed at compile time:
/// the divisions of [`affine_in_runtime_base`] become multiplications.
#[derive(Clone, Copy)]
struct PrimeConstants {
    /// `⌈2⁶⁴ / b⌉`: `n / b = ⌊c·n / 2⁶⁴⌋` for every 32-bit `n` (D. Lemire, *Faster remainder
    /// by direct computation*, 2019, theorem 1 with F = 64, N = 32).
    divisor: u64,
    /// `⌈2^(63 + L) / b^K⌉` with `L = ⌈log₂ b^K⌉`: the cell midpoint
    /// `⌊x·2³¹ / b^K⌋ = ⌊placement·x / 2^(32 + L)⌋` for every `x < 2³²` (the same theorem
    /// for the 63-bit dividend `x·2³¹`, F = 63 + L: `placement·b^K − 2^F < b^K ≤ 2^(F − 63)`).
    placement: u64,
    /// `b^K`.
    cells: u32,
    /// `b`.
    base: u32,
    /// `K`.
    digits: u8,
    /// `32 + L`.
    placement_shift: u8,
}

const fn prime_constants(base: u32) -> PrimeConstants {
    let digits = scrambled_digits(base);
    let cells = (base as u64).pow(digits);
    let log2 = 64 - (cells - 1).leading_zeros();
    // b^K is odd, so 2^(63 + L) / b^K is never an integer: ⌈·⌉ = ⌊·⌋ + 1.
    PrimeConstants {
        divisor: u64::MAX / base as u64 + 1,
        placement: ((1u128 << (63 + log2)) / cells as u128 + 1) as u64,
        cells: cells as u32,
        base,
        digits: digits as u8,
        placement_shift: (32 + log2) as u8,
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
/// table: per digit two multiply-high steps (digit and affine map, each `n − b·⌊c·n/2⁶⁴⌋`),
/// the LCG and the scaled shift, and one multiplication for the cell midpoint, where the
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
/// [`is_tabulated`] (panics otherwise: a table index out of bounds). Not inlined, so that
/// the sampler's dispatch stays small enough for the block-table bases to inline.
#[inline(never)]
pub(crate) fn radical_inverse_affine_tabulated(prime: usize, index: u64, seed: u32) -> u32 {
    affine_in_tabulated_base(&PRIME_CONSTANTS[prime], index, seed)
}

/// [`affine_in_runtime_base`] for a tabulated prime (so `M = m₀`, always a unit, and
/// `b < 2¹⁶`: every intermediate fits 32 bits).
#[inline(always)]
fn affine_in_tabulated_base(constants: &PrimeConstants, index: u64, seed: u32) -> u32 {
    let PrimeConstants {
        divisor,
        placement,
        cells,
        base,
        digits,
        placement_shift,
    } = *constants;
    let quotient = |n: u32| ((divisor as u128 * n as u128) >> 64) as u32;
    let mut low = if index < cells as u64 {
        index as u32
    } else {
        (index % cells as u64) as u32
    };
    // The block multiplier of a one-digit block: M = 1 + ⌊seed·(b−1)/2³²⌋ (< b, prime b).
    let multiplier = 1 + scale(seed, base - 1);
    let (mut state, mut numerator) = (seed, 0u32);
    for _ in 0..digits {
        let next = quotient(low);
        let value = low - next * base;
        low = next;
        state = state
            .wrapping_mul(LCG_MULTIPLIER)
            .wrapping_add(LCG_INCREMENT);
        let affine = multiplier * value + scale(state ^ (state >> 16), base);
        let scrambled = affine - quotient(affine) * base;
        numerator = numerator * base + scrambled;
    }
    ((placement as u128 * (2 * numerator as u64 + 1) as u128) >> placement_shift) as u32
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
                    let mut state = seed
                        .wrapping_mul(LCG_MULTIPLIER)
                        .wrapping_add(LCG_INCREMENT);
                    state ^= state >> 16;
                    let expected = (multiplier * (index % base as u64) + scale(state, base) as u64)
                        % base as u64;
                    assert_eq!(cell, expected, "base {base} index {index} seed {seed}");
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
    fn the_placement_reciprocal_is_exact_at_every_numerator_edge() {
        // ⌊x·2³¹ / b^K⌋ by the table's multiply-shift, at the ends of every cell range and
        // for x near multiples of b^K (where the quotient steps), for every tabulated prime.
        for constants in &PRIME_CONSTANTS[1..] {
            let cells = constants.cells as u64;
            let ends = [1u64, 2, 3, 2 * cells - 1, 2 * cells - 3, u32::MAX as u64];
            // The smallest x whose quotient reaches q = k·2²⁴, and its neighbours.
            let steps = (0..256u64).flat_map(|k| {
                let x = ((k << 24) * cells).div_ceil(1 << 31);
                [x.saturating_sub(1), x, x + 1]
            });
            for x in ends.into_iter().chain(steps).filter(|&x| x < 1 << 32) {
                let expected = (x << 31) / cells;
                let got = (constants.placement as u128 * x as u128) >> constants.placement_shift;
                assert_eq!(got as u64, expected, "base {} x {x}", constants.base);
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
