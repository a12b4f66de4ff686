//! The host (x86_64 or whatever runs `cargo test`) half of the cross-target check: the
//! values computed here must equal the stored golden vectors bit for bit.
//!
//! The wasm32 half is `examples/wasm/check-golden.mjs`, the Cortex-M half
//! `examples/cortex-m`; `.ci/targets.sh` runs all of them.

const STORED: &str = include_str!("../../../tests/golden/vectors.txt");

#[test]
fn every_golden_value_matches_the_stored_bits() {
    match vzorek_golden::check(STORED) {
        Ok(count) => assert_eq!(count, vzorek_golden::value_count()),
        Err(error) => panic!(
            "{error}\n(if the change is intended, regenerate with \
             `cargo run -p vzorek-golden --example write` and explain it in the commit)"
        ),
    }
}

#[test]
fn golden_stream_is_the_same_on_every_run() {
    let mut first = Vec::new();
    vzorek_golden::for_each_value(|name, bits| first.push((name, bits)));
    let mut second = Vec::new();
    vzorek_golden::for_each_value(|name, bits| second.push((name, bits)));
    assert_eq!(first, second);
}

fn render(values: &[(&str, u32)]) -> String {
    values
        .iter()
        .map(|(name, bits)| format!("{name} {bits:#010x}\n"))
        .collect()
}

#[test]
fn check_reports_a_single_flipped_bit_with_its_line() {
    let mut values = Vec::new();
    vzorek_golden::for_each_value(|name, bits| values.push((name, bits)));
    let mut broken = values.clone();
    broken[4].1 ^= 1;
    // A comment line shifts the line number but not the index.
    let text = format!("# header\n{}", render(&broken));
    match vzorek_golden::check(&text) {
        Err(vzorek_golden::CheckError::Mismatch { index, line, .. }) => {
            assert_eq!((index, line), (4, 6));
        }
        other => panic!("expected a mismatch at value 4 / line 6, got {other:?}"),
    }
    assert!(matches!(
        vzorek_golden::check(&render(&values[..10])),
        Err(vzorek_golden::CheckError::Missing { index: 10, .. })
    ));
    let extended = format!("{}extra 0x00000000\n", render(&values));
    assert!(matches!(
        vzorek_golden::check(&extended),
        Err(vzorek_golden::CheckError::Extra { .. })
    ));
    assert!(matches!(
        vzorek_golden::check("fixed.to_f32 0x123\n"),
        Err(vzorek_golden::CheckError::Malformed { line: 1, .. })
    ));
}

/// `examples/wasm` computes Halton coordinates as `to_f32(radical_inverse_u64(b, i) >> 32)`
/// (smaller code than `radical_inverse`'s constant-base dispatch); both are exact floors of
/// `Φ_b(i)`, so the bits must agree.
#[test]
fn high_word_of_radical_inverse_u64_is_radical_inverse_for_the_wasm_halton_bases() {
    let mut rng = vzorek::rng::Pcg32::new(9, 9);
    for &base in &vzorek::qmc::PRIMES[..64] {
        for index in (0..2000u64).chain((0..2000).map(|_| u64::from(rng.next_u32()))) {
            let high = (vzorek::qmc::radical_inverse_u64(base, index) >> 32) as u32;
            assert_eq!(
                high,
                vzorek::qmc::radical_inverse(base, index),
                "base {base}, index {index}"
            );
        }
    }
}
