//! `radical_inverse` (and its u64, f32 and f64 views) against an exact u128 reference, for
//! any base and index; `inverse_radical_inverse` and `reverse_digits` as its inverse for any
//! base, fraction and digit count.
#![no_main]

use arbitrary::{Result, Unstructured};
use libfuzzer_sys::fuzz_target;
use vzorek::qmc::{
    PRIMES, inverse_radical_inverse, radical_inverse, radical_inverse_f32, radical_inverse_f64,
    radical_inverse_u64, resolvable_digits, reverse_digits,
};

fuzz_target!(|data: &[u8]| {
    let _ = run(&mut Unstructured::new(data));
});

/// A base: a prime from the table half the time, otherwise any u32 (0 and 1 included).
fn any_base(u: &mut Unstructured) -> Result<u32> {
    Ok(match u.int_in_range(0u8..=3)? {
        0 | 1 => PRIMES[u.choose_index(PRIMES.len())?],
        2 => u.int_in_range(0..=70)?,
        _ => u.arbitrary()?,
    })
}

/// `(Σ aⱼ b^(m−1−j), b^m)`: the reversed digits of `index` and the power below which they
/// lie, exactly (b^m ≤ b · 2⁶⁴ < 2⁹⁶).
fn reversed_digits(base: u32, mut index: u64) -> (u128, u128) {
    let b = u128::from(base);
    let (mut reversed, mut power) = (0u128, 1u128);
    while index > 0 {
        reversed = reversed * b + u128::from(index % u64::from(base));
        index /= u64::from(base);
        power *= b;
    }
    (reversed, power)
}

fn run(u: &mut Unstructured) -> Result<()> {
    let base = any_base(u)?;
    let index: u64 = match u.int_in_range(0u8..=3)? {
        0 => u.int_in_range(0..=1000)?,
        1 => [u64::MAX, u64::MAX - 1, 1 << 63, u64::from(u32::MAX)][u.choose_index(4)?],
        _ => u.arbitrary()?,
    };
    let r = radical_inverse(base, index);
    let wide = radical_inverse_u64(base, index);
    assert!(radical_inverse_f32(base, index) < 1.0);
    assert_eq!(radical_inverse_f32(base, index), vzorek::fixed::to_f32(r));
    let f64_view = radical_inverse_f64(base, index);
    assert!(
        (0.0..1.0).contains(&f64_view),
        "radical_inverse_f64({base}, {index}) = {f64_view}"
    );

    if base < 2 {
        assert_eq!((r, wide), (0, 0), "base {base}");
        assert_eq!(
            inverse_radical_inverse(base, u.arbitrary()?, u.arbitrary()?),
            0
        );
        return Ok(());
    }
    // ⌊Φ · 2³²⌋ and ⌊Φ · 2⁶⁴⌋ by long division of the exact rational Φ = reversed / b^m.
    let (reversed, power) = reversed_digits(base, index);
    let high = (reversed << 32) / power;
    let low = (((reversed << 32) % power) << 32) / power;
    assert_eq!(u128::from(r), high, "radical_inverse({base}, {index})");
    assert_eq!(
        u128::from(wide),
        (high << 32) | low,
        "radical_inverse_u64({base}, {index})"
    );
    assert_eq!((wide >> 32) as u32, r);
    assert_eq!(
        f64_view,
        ((wide >> 11) as f64) * (1.0 / 9_007_199_254_740_992.0)
    );

    // inverse_radical_inverse: the index below b^m with these m leading digits.
    let max_digits = resolvable_digits(base);
    let digits: u32 = match u.int_in_range(0u8..=3)? {
        0 => u.arbitrary()?,
        _ => u.int_in_range(0..=max_digits)?,
    };
    let m = digits.min(max_digits);
    let cells = u64::from(base).pow(m); // b^m ≤ 2³² by resolvable_digits
    let found = inverse_radical_inverse(base, r, digits);
    if m == 0 {
        assert_eq!(found, 0);
    } else {
        assert!(
            found < cells,
            "inverse_radical_inverse({base}, {r:#x}, {digits}) = {found}"
        );
        if index < cells {
            assert_eq!(
                found, index,
                "inverse_radical_inverse({base}, {r:#x}, {digits})"
            );
        }
        // Any fraction: the index's radical inverse lies in the cell read from the top of
        // the fraction's truncation interval, ⌊((f + 1)·b^m − 1) / 2³²⌋.
        let fraction: u32 = u.arbitrary()?;
        let index_of = inverse_radical_inverse(base, fraction, digits);
        assert!(index_of < cells);
        let cell = ((u128::from(fraction) + 1) * u128::from(cells) - 1) >> 32;
        assert_eq!(
            u128::from(reverse_digits(base, index_of, m)),
            cell,
            "inverse_radical_inverse({base}, {fraction:#x}, {digits}) = {index_of}"
        );
        let (rev, pow) = reversed_digits(base, index_of);
        // Φ(index_of) = rev / pow = cell / b^m exactly.
        assert_eq!(rev * u128::from(cells), cell * pow);
    }

    // reverse_digits is an involution on m-digit values.
    let m = u.int_in_range(0..=max_digits)?;
    let value = u.arbitrary::<u64>()? % u64::from(base).pow(m);
    let once = reverse_digits(base, value, m);
    assert!(once < u64::from(base).pow(m));
    assert_eq!(
        reverse_digits(base, once, m),
        value,
        "reverse_digits({base}, ·, {m})"
    );
    Ok(())
}
