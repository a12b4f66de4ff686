//! The scrambled radical inverses and their building blocks, for any base, index and seed:
//! `permute` is a bijection of `0..len`; `radical_inverse_permuted` scrambles digit j by a
//! function of digit j alone, `radical_inverse_owen` by a function of the digits before it
//! (so two indices agree in their first k scrambled digits exactly when they agree in their
//! first k digits); `owen_scramble_base2` keeps common leading bits; all stay below 2³².
#![no_main]

use arbitrary::{Result, Unstructured};
use libfuzzer_sys::fuzz_target;
use vzorek::qmc::{
    PRIMES, cranley_patterson, owen_scramble_base2, owen_scramble_reversed, permute,
    radical_inverse_affine, radical_inverse_owen, radical_inverse_permuted,
};

fuzz_target!(|data: &[u8]| {
    let _ = run(&mut Unstructured::new(data));
});

/// `K`, the number of scrambled leading digits: the largest K ≥ 1 with base^K ≤ 2³¹.
fn scrambled_digits(base: u32) -> u32 {
    let mut k = 1;
    let mut power = u64::from(base) * u64::from(base);
    while power <= 1 << 31 {
        power *= u64::from(base);
        k += 1;
    }
    k
}

/// The leading `k` base-`b` digits of a 0.32 fraction that lies strictly inside its k-digit
/// cell (as the scrambles promise): ⌊x · b^k / 2³²⌋, most significant first.
fn leading_digits(x: u32, base: u32, k: u32) -> Vec<u32> {
    let b = u128::from(base);
    let cell = (u128::from(x) * b.pow(k)) >> 32;
    (0..k)
        .rev()
        .map(|j| ((cell / b.pow(j)) % b) as u32)
        .collect()
}

/// The base-`b` digits of `index`, least significant first (the radical inverse's order).
fn index_digits(mut index: u64, base: u32, k: u32) -> Vec<u32> {
    (0..k)
        .map(|_| {
            let d = (index % u64::from(base)) as u32;
            index /= u64::from(base);
            d
        })
        .collect()
}

fn run(u: &mut Unstructured) -> Result<()> {
    let base = match u.int_in_range(0u8..=3)? {
        0 | 1 => PRIMES[u.choose_index(64)?],
        2 => u.int_in_range(0..=40)?,
        _ => u.arbitrary()?,
    };
    let (i, j, seed): (u64, u64, u32) = (u.arbitrary()?, u.arbitrary()?, u.arbitrary()?);
    // Often let j share a prefix of digits with i.
    let j = if u.arbitrary()? && base >= 2 {
        let shared = u64::from(base).saturating_pow(u.int_in_range(0..=40)?);
        (i % shared.max(1)).wrapping_add((j / shared.max(1)).wrapping_mul(shared))
    } else {
        j
    };

    // permute: a bijection of 0..len (checked in full for small len), always below len.
    let len: u32 = match u.int_in_range(0u8..=2)? {
        0 => u.int_in_range(0..=300)?,
        _ => u.arbitrary()?,
    };
    let p = permute(i as u32, len, seed);
    assert!(p < len.max(1), "permute({i}, {len}, {seed}) = {p}");
    if (1..=300).contains(&len) {
        let mut seen = vec![false; len as usize];
        for x in 0..len {
            let y = permute(x, len, seed) as usize;
            assert!(!seen[y], "permute(·, {len}, {seed}) maps two values to {y}");
            seen[y] = true;
        }
    }

    let (pi, pj) = (
        radical_inverse_permuted(base, i, seed),
        radical_inverse_permuted(base, j, seed),
    );
    let (oi, oj) = (
        radical_inverse_owen(base, i, seed),
        radical_inverse_owen(base, j, seed),
    );
    let (ai, aj) = (
        radical_inverse_affine(base, i, seed),
        radical_inverse_affine(base, j, seed),
    );
    if base < 2 {
        assert_eq!((pi, oi, ai), (0, 0, 0));
        return Ok(());
    }
    let k = scrambled_digits(base);
    let (di, dj) = (index_digits(i, base, k), index_digits(j, base, k));
    let (spi, spj) = (leading_digits(pi, base, k), leading_digits(pj, base, k));
    let (soi, soj) = (leading_digits(oi, base, k), leading_digits(oj, base, k));
    let (sai, saj) = (leading_digits(ai, base, k), leading_digits(aj, base, k));
    let mut same_prefix = true;
    for position in 0..k as usize {
        // Random digit permutation: digit j of the result is π_j(a_j).
        assert_eq!(
            di[position] == dj[position],
            spi[position] == spj[position],
            "permuted base {base}, seed {seed}: indices {i}, {j} at digit {position}"
        );
        // Owen: digit j depends on a_0 … a_j, bijectively in a_j.
        if same_prefix {
            assert_eq!(
                di[position] == dj[position],
                soi[position] == soj[position],
                "Owen base {base}, seed {seed}: indices {i}, {j} at digit {position}"
            );
            // Block-affine: the k leading digits are a bijection of the k lowest index
            // digits at every k, so a shared prefix is kept exactly (in base 2 a shift).
            assert_eq!(
                di[position] == dj[position],
                sai[position] == saj[position],
                "affine base {base}, seed {seed}: indices {i}, {j} at digit {position}"
            );
        }
        same_prefix &= di[position] == dj[position];
    }
    // owen_scramble_base2 keeps exactly the common leading bits.
    let (x, y) = (u.arbitrary::<u32>()?, u.arbitrary::<u32>()?);
    let (sx, sy) = (owen_scramble_base2(x, seed), owen_scramble_base2(y, seed));
    // The Laine–Karras form: bits below k decide bit k, so common low bits stay common.
    let (rx, ry) = (owen_scramble_reversed(x, seed), owen_scramble_reversed(y, seed));
    assert_eq!((x ^ y).trailing_zeros(), (rx ^ ry).trailing_zeros(), "{x:#x} {y:#x} {seed}");
    assert_eq!(
        (x ^ y).leading_zeros(),
        (sx ^ sy).leading_zeros(),
        "owen_scramble_base2({x:#x}, {y:#x}, seed {seed})"
    );
    assert_eq!(cranley_patterson(x, y), x.wrapping_add(y));
    Ok(())
}
