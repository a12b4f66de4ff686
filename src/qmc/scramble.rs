//! Randomized QMC: random digit permutations, Owen scrambling and Cranley–Patterson rotation.
//!
//! Scrambling keeps a point set's stratification (every elementary interval still holds its
//! share of points) while replacing the visible lattice structure by noise, and independent
//! seeds give independent, unbiased estimates.
//!
//! * [`radical_inverse_permuted`]: one random permutation of the digits `0..b` per base and
//!   digit position (the idea of PBRT-v4's `DigitPermutation`, with the tables replaced by
//!   [`permute`], so nothing is stored).
//! * [`radical_inverse_owen`]: Owen's nested uniform scramble (A. B. Owen, *Randomly permuted
//!   (t,m,s)-nets and (t,s)-sequences*, 1995): the permutation of digit `j` depends on the
//!   seed, `j` and the `j` digits before it, hashed instead of stored. In base 2 it is
//!   [`owen_scramble_base2`] (Laine and Karras, *Stratified sampling for stochastic
//!   transparency*, 2011; B. Burley, *Practical Hash-based Owen Scrambling*, JCGT 2020).
//! * [`cranley_patterson`]: a random rotation of the torus (Cranley and Patterson, 1976).
//!
//! Scrambled digits beyond the index's own are permuted zeros, which are not zero: the digit
//! expansion never ends, and summing it in floating point can round to 1.0 (pbrt-v2 issue
//! #52). Here the first `K` scrambled digits (`b^K ≤ 2³¹`) are exact integers, and the
//! endless rest, uniform within the `K`-digit cell, is a hashed position strictly inside that
//! cell. So the result is always `< 2³²`, and every elementary interval of width `≥ b^-K`
//! keeps exactly its points even though its edges are not 0.32 fractions.

use super::radical_inverse::radical_inverse;

/// A 32-bit integer hash with good avalanche (C. Wellons' `lowbias32`, found with his
/// hash-prospector, 2018): xorshift–multiply rounds.
#[inline]
pub(crate) const fn mix32(mut x: u32) -> u32 {
    x ^= x >> 16;
    x = x.wrapping_mul(0x7feb_352d);
    x ^= x >> 15;
    x = x.wrapping_mul(0x846c_a68b);
    x ^= x >> 16;
    x
}

/// Folds a `u64` into 32 bits for hashing (injective on `u32` values).
#[inline]
const fn fold_u64(x: u64) -> u32 {
    (x as u32) ^ mix32((x >> 32) as u32)
}

/// Combines a running hash with one more word.
#[inline]
pub(crate) const fn mix32_with(hash: u32, value: u32) -> u32 {
    mix32(hash ^ mix32(value.wrapping_add(0x9e37_79b9)))
}

/// The keys of one round of the table-free permutation of `bits`-bit values: the added
/// constant, the odd multiplier, and the rotation amount in `0..bits` (by multiply-shift).
#[inline(always)]
const fn round_key(key: u32, bits: u32) -> (u32, u32, u32) {
    (key, (key >> 8) | 1, ((key >> 24) * bits) >> 8)
}

/// One round of the table-free permutation: a keyed bijection of the `bits` low bits selected
/// by `mask` (`bits ≥ 1`; the result is masked), with `(add, multiply, rotate)` from
/// [`round_key`].
///
/// Each step is invertible on the low bits: adding a constant and multiplying by an odd
/// number (the low bits of a sum or product depend only on the low bits of the operands, so
/// one mask serves both), `x ^= x >> s` (feeds high bits into low ones), and a rotation by
/// `r ∈ 0..bits` within `bits`, `x << r | x >> (bits − r)`, taken from `x` written twice
/// side by side in a `u64` (so `r = 0` needs no branch).
#[inline(always)]
fn permutation_round(
    x: u32,
    mask: u32,
    bits: u32,
    (add, multiply, rotate): (u32, u32, u32),
) -> u32 {
    let mut x = x.wrapping_add(add).wrapping_mul(multiply) & mask;
    x ^= x >> bits.div_ceil(2);
    x = x.wrapping_mul(0x2c9277b5) & mask;
    let twice = (x as u64) << bits | x as u64;
    (twice >> (bits - rotate)) as u32 & mask
}

/// Lengths up to this are permuted by [`small_permutation`] (`16! < 2⁶⁴`).
const SMALL_PERMUTATION: u32 = 16;

/// The 64-bit finalizer of SplitMix64 (G. Steele, D. Lea and C. Flood, *Fast splittable
/// pseudorandom number generators*, 2014; constants of D. Stafford's "Mix13").
#[inline]
const fn mix64(mut z: u64) -> u64 {
    z = z.wrapping_add(0x9e37_79b9_7f4a_7c15);
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^ (z >> 31)
}

/// The value at position `index` of the permutation of `0..len` (`len ≤ 16`, `index < len`)
/// whose Lehmer code is read from the 64-bit hash of `key`.
///
/// The hash is a fraction `u ∈ [0, 1)`; step `k` takes the digit `d = ⌊u·(len − k)⌋`, keeps
/// `u ← frac(u·(len − k))`, and places the `d`-th smallest value not yet placed. Any `u`
/// gives a permutation, and a uniform `u` a uniform one up to `len!/2⁶⁴ < 2⁻¹⁹`. The values
/// not yet placed are kept in ascending order as the nibbles of a `u64`, so placing one is a
/// shift and a mask: `index + 1` steps of constant cost, no table.
#[inline(always)]
fn small_permutation(index: u32, len: u32, key: u32) -> u32 {
    let mut code = mix64(key as u64);
    if index == 0 {
        // The first digit is the first value (nothing is placed yet).
        return ((code as u128 * len as u128) >> 64) as u32;
    }
    let mut unplaced = 0xfedc_ba98_7654_3210u64;
    let mut left = len;
    for _ in 0..index {
        let product = code as u128 * left as u128;
        code = product as u64;
        // Remove nibble d (d < left ≤ 16, so the shift is at most 60).
        let shift = 4 * (product >> 64) as u32;
        let below = unplaced & ((1u64 << shift) - 1);
        unplaced = below | (unplaced >> shift >> 4) << shift;
        left -= 1;
    }
    let digit = ((code as u128 * left as u128) >> 64) as u32;
    ((unplaced >> (4 * digit)) & 0xf) as u32
}

/// The permutation of [`permute`] for `len > 16` at `x < len`: cycle walking over four
/// keyed rounds on the smallest power of two `≥ len`, then a seeded rotation modulo `len`.
#[inline(always)]
fn large_permutation(mut x: u32, len: u32, seed: u32) -> u32 {
    let bits = 32 - (len - 1).leading_zeros();
    let mask = u32::MAX >> (32 - bits);
    let (a, b) = (mix64(seed as u64), mix64(!(seed as u64)));
    let keys = [a as u32, (a >> 32) as u32, b as u32, (b >> 32) as u32].map(|k| round_key(k, bits));
    loop {
        for key in keys {
            x = permutation_round(x, mask, bits, key);
        }
        if x < len {
            break;
        }
    }
    // Rotate by a seeded offset: (x + r) mod len, without overflow.
    let r = crate::fixed::scale_to_range(mix32(seed ^ 0x6a09_e667), len);
    if x >= len - r { x - (len - r) } else { x + r }
}

/// [`permute`] for `digit < base`: the permutation of one scrambled digit.
#[inline(always)]
fn permute_digit(digit: u32, base: u32, key: u32) -> u32 {
    if base <= SMALL_PERMUTATION {
        small_permutation(digit, base, key)
    } else {
        large_permutation(digit, base, key)
    }
}

/// A pseudo-random permutation of `0..len`, chosen by `seed`, evaluated at `index` without
/// tables: the image of `index mod len`.
///
/// A. Kensler, *Correlated Multi-Jittered Sampling* (Pixar technical memo 13-01, 2013): a
/// hash that is a bijection on `[0, 2^k)`, `2^k` the smallest power of two `≥ len`, is
/// iterated ("cycle walking") until the value falls below `len`; the restriction of a
/// permutation's cycles to `0..len` is again a permutation, and fewer than two rounds are
/// needed on average. The bijection is four keyed rounds of add, odd multiply, xorshift and
/// rotation (this crate's own, not Kensler's constants), then a seeded rotation modulo `len`.
/// Lengths up to 16, which few cheap rounds reach unevenly, decode a Lehmer code read from a
/// 64-bit hash of the seed instead. It is a bijection of `0..len` for every `len ≥ 1`;
/// `len = 0` returns 0.
///
/// ```
/// use vzorek::qmc::permute;
/// let mut seen = [false; 10];
/// for i in 0..10 {
///     seen[permute(i, 10, 1234) as usize] = true;
/// }
/// assert!(seen.iter().all(|&s| s));
/// assert_eq!(permute(5, 0, 7), 0);
/// ```
#[inline(always)]
pub fn permute(index: u32, len: u32, seed: u32) -> u32 {
    if len <= 1 {
        return 0;
    }
    let x = if index < len { index } else { index % len };
    if len <= SMALL_PERMUTATION {
        small_permutation(x, len, seed)
    } else {
        large_permutation(x, len, seed)
    }
}

/// The number of base-`base` digits the scrambles compute: the largest `K ≥ 1` with
/// `base^K ≤ 2³¹`, so every cell of width `base^-K` holds at least two 0.32 fractions.
#[inline]
pub(crate) const fn scrambled_digits(base: u32) -> u32 {
    let mut digits = 1;
    let mut power = base as u64 * base as u64;
    while power <= 1 << 31 {
        power *= base as u64;
        digits += 1;
    }
    digits
}

/// `base^digits` (for `digits = scrambled_digits(base)`, at most 2³¹).
const fn power_of(base: u32, digits: u32) -> u64 {
    (base as u64).pow(digits)
}

/// Runs `$step(position, digit)` for the `$digits` lowest base-`$base` digits of `$index`
/// (a `u64` variable, left holding the digits past them), in three loops so that each has a
/// simple body: 64-bit division while the index needs it, 32-bit division while digits are
/// left, and the constant digit 0 once the index is exhausted (every digit past the index's
/// own is 0). A macro rather than a function taking a closure, so the step is always inlined.
macro_rules! for_each_digit {
    ($base:expr, $digits:expr, $index:ident, |$position:ident, $digit:ident| $step:expr) => {{
        let (base, digits) = ($base, $digits);
        let mut $position = 0u32;
        while $position < digits && $index > u32::MAX as u64 {
            let $digit = ($index % base as u64) as u32;
            $index /= base as u64;
            $step;
            $position += 1;
        }
        if $position < digits {
            let mut small = $index as u32;
            while $position < digits && small != 0 {
                let $digit = small % base;
                small /= base;
                $step;
                $position += 1;
            }
            $index = small as u64;
            while $position < digits {
                let $digit = 0u32;
                $step;
                $position += 1;
            }
        }
    }};
}

/// Calls `$f(base, K, b^K, …)` with `base` a literal for the first 16 primes, and `K`
/// ([`scrambled_digits`]) and `b^K` constants, so that the inlined digit loop and the final
/// placement divide by multiplication; with the runtime values otherwise.
/// On targets with 32-bit pointers (wasm32, Cortex-M) the base stays a runtime value: the same
/// results, without fifteen inlined copies of the digit loop in the image (about 30 KB on
/// Cortex-M0, whose 256 KiB also hold the golden vectors).
#[cfg(target_pointer_width = "64")]
macro_rules! with_constant_base {
    ($f:ident($base:expr, $index:expr, $seed:expr)) => {
        with_constant_base!(@arms $f($base, $index, $seed); 3 5 7 11 13 17 19 23 29 31 37 41 43 47 53)
    };
    (@arms $f:ident($base:expr, $index:expr, $seed:expr); $($b:literal)*) => {
        match $base {
            $($b => $f(
                $b,
                const { scrambled_digits($b) },
                const { power_of($b, scrambled_digits($b)) },
                $index,
                $seed,
            ),)*
            other => {
                let digits = scrambled_digits(other);
                $f(other, digits, power_of(other, digits), $index, $seed)
            }
        }
    };
}

#[cfg(not(target_pointer_width = "64"))]
macro_rules! with_constant_base {
    ($f:ident($base:expr, $index:expr, $seed:expr)) => {{
        let (base, digits) = ($base, scrambled_digits($base));
        $f(base, digits, power_of(base, digits), $index, $seed)
    }};
}

/// The 0.32 fraction at a hashed position strictly inside the cell `[r/d, (r+1)/d)`.
///
/// The scrambled digits after the first `K` are as random as the rest, so the point is
/// uniform within its `K`-digit cell: `tail` picks one of the fractions
/// `⌈r·2³²/d⌉ … ⌈(r+1)·2³²/d⌉ − 1`, all of which lie inside the cell. Rounding the exact digit
/// sum down instead would move a point that sits on a cell's (non-dyadic) lower edge into
/// the cell below, breaking the stratification. Always `< 2³²`.
#[inline(always)]
fn place_in_cell(r: u64, d: u64, tail: u32) -> u32 {
    let first = (r << 32).div_ceil(d);
    let end = ((r + 1) << 32).div_ceil(d);
    (first + (((end - first) * tail as u64) >> 32)) as u32
}

/// The radical inverse with a random permutation of the digits for every digit position:
/// `Σ_j π_j(a_j) b^(-j-1)` as a 0.32 fraction, `π_j = permute(·, base, hash(seed, base, j))`.
///
/// The first `K` digits (`b^K ≤ 2³¹`, 19 in base 3) are exact, including the permuted zeros
/// `π_j(0)` past the index's own digits; the rest of the expansion is a seeded position
/// inside the `K`-digit cell (see the module docs), so the result is `< 2³²` and keeps the
/// elementary intervals exactly. In base 2 a permutation of `{0, 1}` either flips the bit or not, so the
/// result is `radical_inverse(2, index) ^ hash(seed)`. Bases 0 and 1 return 0.
///
/// ```
/// use vzorek::qmc::radical_inverse_permuted;
/// // The first digit of i = 0, 1, 2 in base 3 takes each value once.
/// let mut first_digits: Vec<u64> = (0..3)
///     .map(|i| radical_inverse_permuted(3, i, 9) as u64 * 3 >> 32)
///     .collect();
/// first_digits.sort();
/// assert_eq!(first_digits, [0, 1, 2]);
/// ```
pub fn radical_inverse_permuted(base: u32, index: u64, seed: u32) -> u32 {
    let base_seed = mix32_with(seed, base);
    match base {
        0 | 1 => 0,
        2 => radical_inverse(2, index) ^ base_seed,
        _ => with_constant_base!(permuted_in_base(base, index, base_seed)),
    }
}

/// `mix32(value + 0x9e37_79b9)` for `value < 32`: the per-position half of
/// [`mix32_with`]`(seed, position)`, computed at compile time.
const POSITION_HASHES: [u32; 32] = {
    let mut table = [0; 32];
    let mut position = 0;
    while position < 32 {
        table[position] = mix32((position as u32).wrapping_add(0x9e37_79b9));
        position += 1;
    }
    table
};

/// [`radical_inverse_permuted`] for a base `≥ 3` with `digits = K` and `power = b^K`,
/// inlined so a constant base divides by multiplication.
#[inline(always)]
fn permuted_in_base(base: u32, digits: u32, power: u64, mut index: u64, base_seed: u32) -> u32 {
    // The K scrambled leading digits as the integer Σ π_j(a_j) b^(K-1-j).
    let mut numerator = 0u64;
    for_each_digit!(base, digits, index, |position, digit| {
        // mix32_with(base_seed, position), the position's half from the table (K ≤ 19).
        let key = mix32(base_seed ^ POSITION_HASHES[(position & 31) as usize]);
        numerator = numerator * base as u64 + permute_digit(digit, base, key) as u64
    });
    // `index` now holds the digits past the first K.
    let tail = mix32_with(mix32_with(base_seed, u32::MAX), fold_u64(index));
    place_in_cell(numerator, power, tail)
}

/// The radical inverse with Owen's nested uniform scramble: digit `j` is permuted by
/// `permute(·, base, h_j)`, where `h_j` hashes the seed, the base and the digits
/// `a_0 … a_{j-1}` before it, so points that share a prefix share its scramble.
///
/// Every elementary interval of a `(t, m, s)`-net keeps exactly its points. Base 2 uses
/// [`owen_scramble_base2`] of the bit reversal; bases 0 and 1 return 0. The result is `< 2³²`.
///
/// ```
/// use vzorek::qmc::radical_inverse_owen;
/// let a = radical_inverse_owen(5, 7, 1);
/// assert_ne!(a, radical_inverse_owen(5, 7, 2));
/// assert_eq!(a, radical_inverse_owen(5, 7, 1));
/// ```
pub fn radical_inverse_owen(base: u32, index: u64, seed: u32) -> u32 {
    let base_seed = mix32_with(seed, base);
    match base {
        0 | 1 => 0,
        2 => owen_scramble_base2(radical_inverse(2, index), base_seed),
        _ => with_constant_base!(owen_in_base(base, index, base_seed)),
    }
}

/// [`radical_inverse_owen`] for a base `≥ 3` with `digits = K` and `power = b^K`, inlined
/// so a constant base divides by multiplication.
#[inline(always)]
fn owen_in_base(base: u32, digits: u32, power: u64, mut index: u64, base_seed: u32) -> u32 {
    let (mut numerator, mut prefix_hash) = (0u64, base_seed);
    for_each_digit!(base, digits, index, |_position, digit| {
        numerator = numerator * base as u64 + permute_digit(digit, base, prefix_hash) as u64;
        prefix_hash = mix32(prefix_hash ^ (digit + 1).wrapping_mul(0x9e37_79b9))
    });
    place_in_cell(numerator, power, mix32_with(prefix_hash, fold_u64(index)))
}

/// The even multipliers of [`owen_scramble_reversed`]: this crate's own, the best of a small
/// random search by the nesting statistic of `tests/qmc_scramble.rs` (pairwise flip agreement
/// of distinct prefixes across seeds, at every depth below 28).
pub(crate) const LAINE_KARRAS_MULTIPLIERS: [u32; 3] = [0x745e_f2ac, 0x4d4f_172c, 0xa919_0b34];

/// The Laine–Karras permutation: a bijection of `u32` in which bit `k` of the result is bit
/// `k` of `v` flipped by a function of the seed and bits `0 … k−1` of `v` only.
///
/// `v ^= v·e₁; v += seed; v ·= (seed >> 16) | 1; v ^= v·e₂; v ^= v·e₃` with even `eᵢ`
/// (`LAINE_KARRAS_MULTIPLIERS`): adding, multiplying by an odd number and `v ^= v · even` each
/// change bit `k` only by a function of the bits below it (S. Laine and T. Karras,
/// *Stratified sampling for stochastic transparency*, 2011). Four multiply steps, the cost of
/// B. Burley's hash (*Practical Hash-based Owen Scrambling*, JCGT 9(4), 2020); the seed also
/// chooses the odd multiplier, as in N. Vegdahl's "Building a better LK hash" (2021).
///
/// Applied to a *reversed* fraction (bit 0 = the leading binary digit) this is Owen's nested
/// scramble: digit `k` is flipped by a function of the `k` digits before it. `seed` should be
/// well mixed (a hash output); [`owen_scramble_base2`] hashes it first. Only 32-bit integer
/// operations, so a shader can reproduce it.
///
/// ```
/// use vzorek::qmc::owen_scramble_reversed;
/// // Bits below k decide bit k: values sharing their low 8 bits keep sharing them.
/// let (a, b) = (0x1234_5678u32, 0xabcd_ef78u32);
/// let s = 0x9e37_79b9;
/// assert_eq!(owen_scramble_reversed(a, s) & 0xff, owen_scramble_reversed(b, s) & 0xff);
/// ```
#[inline(always)]
pub const fn owen_scramble_reversed(mut v: u32, seed: u32) -> u32 {
    let [e1, e2, e3] = LAINE_KARRAS_MULTIPLIERS;
    v ^= v.wrapping_mul(e1);
    v = v.wrapping_add(seed);
    v = v.wrapping_mul((seed >> 16) | 1);
    v ^= v.wrapping_mul(e2);
    v ^= v.wrapping_mul(e3);
    v
}

/// Owen-scrambles a 0.32 fraction in base 2: each bit is flipped by a hash of the seed and
/// all the bits above it.
///
/// `reverse(owen_scramble_reversed(reverse(x), mix32(seed)))`, where `mix32` is C. Wellons'
/// `lowbias32` (see [`owen_scramble_reversed`]). A bijection of `u32`, and `x`, `y` share
/// their leading `k` bits exactly when their scrambles do.
///
/// ```
/// use vzorek::qmc::owen_scramble_base2;
/// let (a, b) = (0x8000_0000u32, 0x8000_0001u32);
/// // Same leading 31 bits in, same leading 31 bits out.
/// assert_eq!(owen_scramble_base2(a, 3) >> 1, owen_scramble_base2(b, 3) >> 1);
/// ```
#[inline]
pub const fn owen_scramble_base2(x: u32, seed: u32) -> u32 {
    owen_scramble_reversed(x.reverse_bits(), mix32(seed)).reverse_bits()
}

/// Cranley–Patterson rotation: `(x + offset) mod 1` on 0.32 fractions, a wrapping add.
///
/// A random offset makes any point set an unbiased estimator while keeping its spacing on
/// the torus (but not its elementary intervals).
///
/// ```
/// use vzorek::qmc::cranley_patterson;
/// assert_eq!(cranley_patterson(0xC000_0000, 0x8000_0000), 0x4000_0000); // 0.75 + 0.5 = 0.25
/// ```
#[inline]
pub const fn cranley_patterson(x: u32, offset: u32) -> u32 {
    x.wrapping_add(offset)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn scrambled_digit_counts_cover_two_pow_32() {
        assert_eq!(scrambled_digits(3), 19); // 3¹⁹ ≤ 2³¹ < 3²⁰
        assert_eq!(scrambled_digits(8161), 2);
        assert_eq!(scrambled_digits(46_340), 2);
        assert_eq!(scrambled_digits(46_341), 1);
        assert_eq!(scrambled_digits(u32::MAX), 1);
    }

    #[test]
    fn place_in_cell_stays_strictly_inside_the_cell() {
        for (r, d) in [
            (0u64, 3u64),
            (2, 3),
            (1, 1 << 31),
            (1_162_261_466, 1_162_261_467),
        ] {
            for tail in [0, 1, u32::MAX / 2, u32::MAX] {
                let x = place_in_cell(r, d, tail) as u128;
                assert!(x >= ((r as u128) << 32).div_ceil(d as u128));
                assert!(x * (d as u128) < ((r as u128 + 1) << 32));
            }
        }
    }
}
