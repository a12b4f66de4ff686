//! The fast paths of the radical inverse, the scrambles and the Halton sampler return
//! bit-identical results to the straightforward implementations they replaced.
//!
//! `reference` below is the code as it was before the fast paths (a u128 rational for the
//! radical inverse; one hashed permutation per digit for the scrambles), kept here verbatim
//! in behaviour as the slow oracle. Golden digests pin every Halton sampler stream.

use glam::UVec2;
use vzorek::qmc::{
    PRIMES, permute, radical_inverse, radical_inverse_base, radical_inverse_f32,
    radical_inverse_owen, radical_inverse_permuted,
};
use vzorek::rng::Pcg32;
use vzorek::sampler::{Halton, HaltonScramble, SampleKey, Sampler};

mod reference {
    //! The scrambles and the radical inverse as first written: slow, obviously right.

    pub const fn mix32(mut x: u32) -> u32 {
        x ^= x >> 16;
        x = x.wrapping_mul(0x7feb_352d);
        x ^= x >> 15;
        x = x.wrapping_mul(0x846c_a68b);
        x ^= x >> 16;
        x
    }

    const fn fold_u64(x: u64) -> u32 {
        (x as u32) ^ mix32((x >> 32) as u32)
    }

    pub const fn mix32_with(hash: u32, value: u32) -> u32 {
        mix32(hash ^ mix32(value.wrapping_add(0x9e37_79b9)))
    }

    fn permutation_round(mut x: u32, mask: u32, bits: u32, key: u32) -> u32 {
        x = x.wrapping_add(key) & mask;
        x = x.wrapping_mul((key >> 8) | 1) & mask;
        x ^= x >> bits.div_ceil(2);
        x = x.wrapping_mul(0x2c9277b5) & mask;
        let r = ((key >> 24) * bits) >> 8;
        if r == 0 {
            x
        } else {
            (x << r | x >> (bits - r)) & mask
        }
    }

    const fn mix64(mut z: u64) -> u64 {
        z = z.wrapping_add(0x9e37_79b9_7f4a_7c15);
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }

    fn small_permutation(index: u32, len: u32, key: u32) -> u32 {
        let mut code = mix64(key as u64);
        let mut free = (1u32 << len) - 1;
        let mut value = 0;
        for k in 0..=index {
            let product = code as u128 * (len - k) as u128;
            let mut digit = (product >> 64) as u32;
            code = product as u64;
            let mut remaining = free;
            while digit > 0 {
                remaining &= remaining - 1;
                digit -= 1;
            }
            value = remaining.trailing_zeros();
            free &= !(1 << value);
        }
        value
    }

    pub fn permute(index: u32, len: u32, seed: u32) -> u32 {
        if len <= 1 {
            return 0;
        }
        let mut x = if index < len { index } else { index % len };
        if len <= 16 {
            return small_permutation(x, len, seed);
        }
        let bits = 32 - (len - 1).leading_zeros();
        let mask = u32::MAX >> (32 - bits);
        let (a, b) = (mix64(seed as u64), mix64(!(seed as u64)));
        let keys = [a as u32, (a >> 32) as u32, b as u32, (b >> 32) as u32];
        loop {
            for key in keys {
                x = permutation_round(x, mask, bits, key);
            }
            if x < len {
                break;
            }
        }
        let r = ((mix32(seed ^ 0x6a09_e667) as u64 * len as u64) >> 32) as u32;
        if x >= len - r { x - (len - r) } else { x + r }
    }

    fn scrambled_digits(base: u32) -> u32 {
        let mut digits = 1;
        let mut power = base as u64 * base as u64;
        while power <= 1 << 31 {
            power *= base as u64;
            digits += 1;
        }
        digits
    }

    fn scrambled_digits_of(
        base: u32,
        mut index: u64,
        mut next_digit: impl FnMut(u32, u32) -> u32,
    ) -> (u64, u64, u64) {
        let b = base as u64;
        let (mut numerator, mut power) = (0u64, 1u64);
        for position in 0..scrambled_digits(base) {
            let digit = (index % b) as u32;
            index /= b;
            numerator = numerator * b + next_digit(position, digit) as u64;
            power *= b;
        }
        (numerator, power, index)
    }

    fn place_in_cell(r: u64, d: u64, tail: u32) -> u32 {
        let first = (r << 32).div_ceil(d);
        let end = ((r + 1) << 32).div_ceil(d);
        (first + (((end - first) * tail as u64) >> 32)) as u32
    }

    pub fn radical_inverse(base: u32, mut index: u64) -> u32 {
        if base < 2 {
            return 0;
        }
        let b = base as u128;
        let (mut reversed, mut power) = (0u128, 1u128);
        while index != 0 {
            reversed = reversed * b + (index % base as u64) as u128;
            power *= b;
            index /= base as u64;
        }
        ((reversed << 32) / power) as u32
    }

    pub fn radical_inverse_permuted(base: u32, index: u64, seed: u32) -> u32 {
        let base_seed = mix32_with(seed, base);
        match base {
            0 | 1 => 0,
            2 => radical_inverse(2, index) ^ base_seed,
            _ => {
                let (numerator, power, rest) =
                    scrambled_digits_of(base, index, |position, digit| {
                        permute(digit, base, mix32_with(base_seed, position))
                    });
                let tail = mix32_with(mix32_with(base_seed, u32::MAX), fold_u64(rest));
                place_in_cell(numerator, power, tail)
            }
        }
    }

    pub fn radical_inverse_owen(base: u32, index: u64, seed: u32) -> u32 {
        let base_seed = mix32_with(seed, base);
        match base {
            0 | 1 => 0,
            2 => vzorek::qmc::owen_scramble_base2(radical_inverse(2, index), base_seed),
            _ => {
                let mut prefix_hash = base_seed;
                let (numerator, power, rest) = scrambled_digits_of(base, index, |_, digit| {
                    let permuted = permute(digit, base, prefix_hash);
                    prefix_hash = mix32(prefix_hash ^ (digit + 1).wrapping_mul(0x9e37_79b9));
                    permuted
                });
                place_in_cell(numerator, power, mix32_with(prefix_hash, fold_u64(rest)))
            }
        }
    }
}

/// Bases under test: the first 64 primes, a few large and composite ones, and the edges.
fn bases() -> impl Iterator<Item = u32> {
    PRIMES[..64]
        .iter()
        .copied()
        .chain([
            0, 1, 4, 6, 9, 10, 16, 243, 256, 8161, 46_340, 46_341, 65_537,
        ])
        .chain([1 << 31, u32::MAX - 1, u32::MAX])
}

/// Indices: small ones, every digit-count boundary region of the 32/64-bit ranges, and
/// random ones of every bit length.
fn indices(rng: &mut Pcg32, count: usize) -> Vec<u64> {
    let mut out: Vec<u64> = (0..200).collect();
    out.extend([
        u32::MAX as u64 - 1,
        u32::MAX as u64,
        u32::MAX as u64 + 1,
        u64::MAX - 1,
        u64::MAX,
        1 << 20,
        3u64.pow(20),
        3u64.pow(20) - 1,
        3u64.pow(21),
        3u64.pow(21) - 1,
    ]);
    for _ in 0..count {
        let bits = rng.next_u32() % 65;
        let value = rng.next_u64();
        out.push(if bits == 64 {
            value
        } else {
            value & ((1u64 << bits) - 1)
        });
    }
    out
}

const SEEDS: [u32; 5] = [0, 1, 7, 0xdead_beef, u32::MAX];

#[test]
fn radical_inverse_matches_the_u128_reference_for_every_base() {
    let mut rng = Pcg32::new(11, 3);
    for base in bases() {
        for index in indices(&mut rng, 4000) {
            assert_eq!(
                radical_inverse(base, index),
                reference::radical_inverse(base, index),
                "base {base}, index {index}"
            );
        }
    }
}

/// Every u32 index below 3¹⁴ and a stride through the rest, in base 3's table path.
#[test]
fn base3_radical_inverse_matches_the_reference_densely() {
    let check = |index: u64| {
        let expected = reference::radical_inverse(3, index);
        assert_eq!(radical_inverse_base::<3>(index), expected, "index {index}");
        assert_eq!(radical_inverse(3, index), expected, "index {index}");
        assert_eq!(
            radical_inverse_f32(3, index),
            vzorek::fixed::to_f32(expected)
        );
    };
    (0..3u64.pow(14)).for_each(check);
    (0..=u32::MAX as u64).step_by(9973).for_each(check);
}

macro_rules! check_constant_bases {
    ($index:expr; $($b:literal)*) => {
        $(assert_eq!(
            radical_inverse_base::<$b>($index),
            reference::radical_inverse($b, $index),
            "base {}, index {}", $b, $index
        );)*
    };
}

#[test]
fn constant_base_radical_inverse_matches_the_reference() {
    let mut rng = Pcg32::new(5, 8);
    for index in indices(&mut rng, 20_000) {
        check_constant_bases!(index; 2 3 5 7 11 13 17 19 23 29 31 37 41 43 47 53 59 61 97 8161);
    }
}

#[test]
fn permute_matches_the_reference_for_every_length() {
    let mut rng = Pcg32::new(17, 2);
    for len in (0..=70).chain([127, 128, 129, 243, 1000, 65_537, u32::MAX]) {
        for _ in 0..300 {
            let (index, seed) = (rng.next_u32(), rng.next_u32());
            let index = if rng.next_u32() & 1 == 0 {
                index % len.max(1)
            } else {
                index
            };
            assert_eq!(
                permute(index, len, seed),
                reference::permute(index, len, seed),
                "len {len}, index {index}, seed {seed}"
            );
        }
    }
}

#[test]
fn scrambled_radical_inverses_match_the_reference() {
    let mut rng = Pcg32::new(23, 4);
    for base in bases() {
        let count = if base > 64 { 150 } else { 600 };
        for seed in SEEDS.into_iter().chain([rng.next_u32(), rng.next_u32()]) {
            for index in indices(&mut rng, count) {
                assert_eq!(
                    radical_inverse_owen(base, index, seed),
                    reference::radical_inverse_owen(base, index, seed),
                    "Owen: base {base}, index {index}, seed {seed}"
                );
                assert_eq!(
                    radical_inverse_permuted(base, index, seed),
                    reference::radical_inverse_permuted(base, index, seed),
                    "permuted: base {base}, index {index}, seed {seed}"
                );
            }
        }
    }
}

/// FNV-1a over a sampler's stream: `next_bits`, `next_2d_bits` and the pattern's keyed
/// values, for pixels inside and outside the tile and dimensions past the prime table.
fn stream_digest(sampler: &mut Halton) -> u64 {
    let mut digest = 0xcbf2_9ce4_8422_2325u64;
    let mut eat = |x: u32| {
        digest = (digest ^ x as u64).wrapping_mul(0x0100_0000_01b3);
    };
    let pixels = [
        (0, 0),
        (1, 2),
        (63, 17),
        (127, 242),
        (128, 243),
        (1000, 5),
        (u32::MAX, 7),
    ];
    for (px, py) in pixels {
        let pixel = UVec2::new(px, py);
        for index in [0, 1, 5, 63, 64, 1000, u32::MAX] {
            sampler.start_pixel_sample(pixel, index);
            for _ in 0..6 {
                let bits = sampler.next_2d_bits();
                eat(bits.x);
                eat(bits.y);
                eat(sampler.next_bits());
            }
            for dimension in [
                0,
                1,
                2,
                7,
                63,
                1023,
                1024,
                1025,
                5000,
                u32::MAX - 1,
                u32::MAX,
            ] {
                let key = SampleKey::new(pixel, index, dimension);
                eat(sampler.sample_1d_bits(key));
                let pair = sampler.sample_2d_bits(key);
                eat(pair.x);
                eat(pair.y);
            }
        }
    }
    digest
}

#[test]
fn halton_sampler_streams_match_their_golden_digests() {
    let mut digests = Vec::new();
    for scramble in [
        HaltonScramble::Owen,
        HaltonScramble::DigitPermutation,
        HaltonScramble::None,
        HaltonScramble::BlockAffine,
    ] {
        for (seed, resolution) in [(0u64, 128u32), (1, 128), (0xfeed, 16), (u64::MAX, 1)] {
            let mut sampler = Halton::with_resolution(8, seed, UVec2::new(resolution, resolution))
                .unwrap()
                .with_scramble(scramble);
            digests.push(stream_digest(&mut sampler));
        }
    }
    assert_eq!(digests, GOLDEN_DIGESTS, "{digests:#x?}");
}

/// Digests of the streams (Owen, digit permutation, unscrambled, block-affine; each for the
/// four (seed, resolution) pairs above). The unscrambled ones are those from before the fast
/// paths; the scrambled ones were re-pinned when the samplers moved to 32-bit keys (#12), and
/// the block-affine ones again when its map became one affine map of all `K` digits (#12).
const GOLDEN_DIGESTS: [u64; 16] = [
    0xc2a3_ea72_21d8_8925,
    0x6d96_8117_9bef_cdae,
    0x8fe7_7115_81c8_5bf0,
    0x4706_5db5_2086_2f07,
    0x1128_4a5d_50fe_f30f,
    0xf15d_858d_88c6_49be,
    0xd23c_d8f3_20c7_f5cd,
    0xa578_76f6_bc9e_93d2,
    0x258d_c82f_5de9_f538,
    0x258d_c82f_5de9_f538,
    0xed4a_0d59_ef1d_2bda,
    0x2e75_e4cc_5d01_1dd3,
    0x23f1_8152_3845_c0ef,
    0xd7e4_66ec_5028_aebb,
    0x9be7_1e2e_7bbd_3bb1,
    0x62cd_8139_d4ea_5db4,
];
