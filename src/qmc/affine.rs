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
