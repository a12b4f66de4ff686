//! `Discrete1D` from fuzzer-made weights (NaN, ±inf, negative, huge, subnormal, all zero,
//! empty, more than the storage holds) in all three storages, then `sample`, `sample_bits`,
//! `pmf`, `cdf` and `invert` against the documented contract, and `rebuild`.
#![no_main]

use arbitrary::{Result, Unstructured};
use libfuzzer_sys::fuzz_target;
use vzorek::Error;
use vzorek::distribution::{Discrete1D, Discrete1DOwned, Discrete1DView, storage_words};
use vzorek::fixed::{from_f32, to_f32};
use vzorek_fuzz::{
    WeightVerdict, any_f32, any_u32, any_weights, assert_error_matches, assert_unit_interval,
    weight_verdict,
};

/// Owned storage for up to 40 bins.
const OWNED_WORDS: usize = storage_words(40);

fuzz_target!(|data: &[u8]| {
    let _ = run(&mut Unstructured::new(data));
});

fn run(u: &mut Unstructured) -> Result<()> {
    let weights = any_weights(u, 96)?;
    let verdict = weight_verdict(&weights);
    let needed = storage_words(weights.len());

    // Vec storage: only the weights decide.
    let vec_built = Discrete1D::from_weights(&weights);
    check_verdict(&vec_built, verdict, &weights, usize::MAX);

    // Owned const-capacity storage, and a caller's buffer of fuzzer-chosen length.
    let owned = Discrete1DOwned::<OWNED_WORDS>::new_owned(&weights);
    check_verdict(&owned, verdict, &weights, OWNED_WORDS);
    let mut buffer = vec![0u32; u.int_in_range(0..=2 * needed + 2)?];
    let buffer_len = buffer.len();
    let borrowed = Discrete1D::new_in(&weights, &mut buffer[..]);
    check_verdict(&borrowed, verdict, &weights, buffer_len);

    let Ok(mut d) = vec_built else { return Ok(()) };
    check_table(&d, &weights);
    if let Ok(owned) = &owned {
        let view: &Discrete1DView = owned.as_view();
        assert_same_table(view, &d);
    }
    if let Ok(borrowed) = &borrowed {
        assert_same_table(borrowed, &d);
    }
    for _ in 0..u.int_in_range(1..=16)? {
        check_sample(&d, &weights, any_u32(u)?, any_f32(u)?, any_u32(u)?)?;
    }

    // Rebuild: new weights replace the table; on error it is left as it was.
    let new_weights = any_weights(u, 96)?;
    let before: Vec<u64> = (0..d.len()).map(|i| d.pmf_bits(i)).collect();
    match d.rebuild(&new_weights) {
        Ok(()) => {
            assert_eq!(weight_verdict(&new_weights), WeightVerdict::Valid);
            check_table(&d, &new_weights);
            check_sample(&d, &new_weights, any_u32(u)?, any_f32(u)?, any_u32(u)?)?;
        }
        Err(error) => {
            assert_error_matches(&error, weight_verdict(&new_weights), &new_weights);
            let after: Vec<u64> = (0..d.len()).map(|i| d.pmf_bits(i)).collect();
            assert_eq!(before, after, "a failed rebuild changed the table");
        }
    }
    Ok(())
}

/// The constructor's result matches the documented errors, capacity included.
fn check_verdict<S: vzorek::distribution::CdfStorage>(
    built: &core::result::Result<Discrete1D<S>, Error>,
    verdict: WeightVerdict,
    weights: &[f32],
    capacity: usize,
) {
    match (built, verdict) {
        (Ok(d), WeightVerdict::Valid) => {
            assert!(storage_words(weights.len()) <= capacity);
            assert_eq!(d.len(), weights.len());
        }
        (
            Err(Error::CapacityExceeded {
                needed,
                capacity: c,
                ..
            }),
            WeightVerdict::Valid,
        ) => {
            assert!(
                *needed > capacity && *c == capacity,
                "{needed} words, capacity {c}"
            );
            assert_eq!(*needed, storage_words(weights.len()));
        }
        (Err(error), verdict) => assert_error_matches(error, verdict, weights),
        (Ok(_), verdict) => panic!("built from invalid weights ({verdict:?}): {weights:?}"),
    }
}

/// Every bin: positive weight ⇔ positive pmf, the code points tile [0, 2³²) exactly, each
/// bin's first and last code point sample it, and the pmf tracks weight / sum.
fn check_table<S: vzorek::distribution::CdfStorage + ?Sized>(d: &Discrete1D<S>, weights: &[f32]) {
    // `weight_sum` is the f64 sum over eight interleaved lanes (weight i in lane i mod 8),
    // the lanes added pairwise.
    let mut lanes = [0.0f64; 8];
    for (i, &w) in weights.iter().enumerate() {
        lanes[i % 8] += f64::from(w);
    }
    let sum = ((lanes[0] + lanes[1]) + (lanes[2] + lanes[3]))
        + ((lanes[4] + lanes[5]) + (lanes[6] + lanes[7]));
    assert_eq!(d.weight_sum(), sum);
    let positives = weights.iter().filter(|&&w| w > 0.0).count() as f64;
    let mut start = 0u64;
    for (i, &w) in weights.iter().enumerate() {
        let width = d.pmf_bits(i);
        assert_eq!(
            width > 0,
            w > 0.0,
            "bin {i} of weight {w} owns {width} code points"
        );
        assert_eq!(d.cdf_bits(i), start + width, "cdf_bits({i})");
        assert_eq!(
            d.pmf(i),
            (width as f64 / 4_294_967_296.0) as f32,
            "pmf({i})"
        );
        if width > 0 {
            let (first, last) = (start as u32, (start + width - 1) as u32);
            assert_eq!(d.sample_bits(first).index, i, "first code point of bin {i}");
            assert_eq!(d.sample_bits(last).index, i, "last code point of bin {i}");
            assert_eq!(d.invert_bits(i, 0), first, "invert_bits({i}, 0)");
            // The fixed-point CDF may move a bin by one code point per positive bin (each
            // keeps at least one), and rounds the ideal starts down.
            let ideal = f64::from(w) / sum * 4_294_967_296.0;
            assert!(
                (width as f64 - ideal).abs() <= 2.0 * positives + 2.0,
                "bin {i}: {width} code points for an ideal {ideal}"
            );
        }
        start += width;
    }
    assert_eq!(start, 1 << 32, "the bins' widths do not sum to 2^32");
    assert_eq!(d.pmf(weights.len()), 0.0);
    assert_eq!(d.pmf(usize::MAX), 0.0);
}

/// One sample: a positive bin, its exact pmf, a reused fraction in [0, 1), and invert
/// reproducing the bin (and, up to the bin's resolution, the fraction).
fn check_sample<S: vzorek::distribution::CdfStorage + ?Sized>(
    d: &Discrete1D<S>,
    weights: &[f32],
    bits: u32,
    f: f32,
    within: u32,
) -> Result<()> {
    let s = d.sample_bits(bits);
    assert!(
        s.index < weights.len() && weights[s.index] > 0.0,
        "{s:?} for {bits:#x}"
    );
    assert!(s.pmf > 0.0 && s.pmf == d.pmf(s.index), "{s:?}");
    assert_unit_interval(s.reused, "reused", &bits);
    let (index, reused_bits) = d.sample_index_and_reused_bits(bits);
    assert_eq!(index, s.index);
    assert_eq!(to_f32(reused_bits), s.reused);
    // Both directions truncate, so the round trip may land one code point below `bits`.
    let back = d.invert_bits(index, reused_bits);
    assert!(
        back <= bits && bits - back <= 1,
        "invert_bits(sample_bits({bits:#x})) = {back:#x}"
    );
    assert_eq!(d.sample_bits(back).index, index);

    // The f32 path is the bits path of from_f32.
    let sf = d.sample(f);
    assert_eq!(sf, d.sample_bits(from_f32(f)), "sample({f})");

    // Invert any (bin, fraction): lands in that bin when it is positive, else the next one.
    let target = (within as usize) % weights.len();
    let code = d.invert_bits(target, within);
    let hit = d.sample_bits(code);
    if weights[target] > 0.0 {
        assert_eq!(
            hit.index, target,
            "invert_bits({target}, {within:#x}) = {code:#x}"
        );
        let width = d.pmf_bits(target);
        let exact = (within as u64 * width) >> 32;
        let got = (hit.reused as f64 * width as f64) as u64;
        assert!(
            exact.abs_diff(got) <= 1 + width / (1 << 24),
            "reused fraction lost"
        );
        // The f32 inverse stays in the bin whenever an f32 lies inside it.
        let uf = d.invert(target, to_f32(within));
        assert_unit_interval(uf, "invert", &(target, within));
        if width >= 1 << 9 {
            assert_eq!(
                d.sample(uf).index,
                target,
                "sample(invert({target}, ..)) = {uf}"
            );
        }
    } else {
        assert!(weights[hit.index] > 0.0);
    }
    Ok(())
}

fn assert_same_table<S, T>(a: &Discrete1D<S>, b: &Discrete1D<T>)
where
    S: vzorek::distribution::CdfStorage + ?Sized,
    T: vzorek::distribution::CdfStorage + ?Sized,
{
    assert_eq!(a.len(), b.len());
    for i in 0..a.len() {
        assert_eq!(a.pmf_bits(i), b.pmf_bits(i), "storages disagree on bin {i}");
    }
    for code in [0u32, 1, 0x8000_0000, u32::MAX] {
        assert_eq!(a.sample_bits(code), b.sample_bits(code));
    }
}
