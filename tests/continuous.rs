//! CDF inversion and rejection sampling: accuracy, bounds, efficiency, and χ² fits.

use vzorek::continuous::{CdfInversion, RejectionSampler, RejectionTally};
use vzorek::rng::{Pcg32, RandomBits};

fn exponential_cdf(x: f64) -> f64 {
    1.0 - libm::exp(-x)
}

fn exponential_pdf(x: f64) -> f64 {
    libm::exp(-x)
}

#[test]
fn inversion_of_a_truncated_exponential_matches_the_closed_form_inverse() {
    let inversion = CdfInversion::new(0.0, 8.0).unwrap();
    let total = exponential_cdf(8.0);
    let mut worst_iterations = 0;
    for k in 0..10_000 {
        let u = k as f64 / 10_000.0;
        let s = inversion.sample(u, exponential_cdf, exponential_pdf);
        let exact = -libm::log(1.0 - u * total);
        assert!(s.converged, "u = {u}: {s:?}");
        assert!((s.x - exact).abs() <= 1e-9, "u = {u}: {} vs {exact}", s.x);
        worst_iterations = worst_iterations.max(s.iterations);
    }
    assert!(
        worst_iterations <= 12,
        "Newton should converge fast here: {worst_iterations}"
    );
}

#[test]
fn inversion_falls_back_to_bisection_when_the_pdf_is_useless() {
    // A CDF with a flat stretch (zero density on [1, 2]), and a "pdf" that is always 0.
    let cdf = |x: f64| {
        if x < 1.0 {
            0.5 * x
        } else if x < 2.0 {
            0.5
        } else {
            0.5 + 0.5 * (x - 2.0)
        }
    };
    let inversion = CdfInversion::new(0.0, 3.0).unwrap();
    for &(u, expected) in &[(0.25, 0.5), (0.75, 2.5), (0.1, 0.2), (0.9, 2.8)] {
        let s = inversion.sample(u, cdf, |_| 0.0);
        assert!(
            s.converged && (s.x - expected).abs() < 1e-9,
            "u = {u}: {s:?}"
        );
        let nan_pdf = inversion.sample(u, cdf, |_| f64::NAN);
        assert!(nan_pdf.converged && (nan_pdf.x - expected).abs() < 1e-9);
    }
}

#[test]
fn inversion_respects_its_iteration_bound_and_stays_in_the_interval() {
    let inversion = CdfInversion::new(-1.0, 1.0).unwrap().with_max_iterations(2);
    let cdf = |x: f64| x * x * x; // p = 3x², zero at 0: slow for Newton
    for &u in &[
        0.0,
        0.3,
        0.5,
        0.51,
        0.999,
        1.0,
        7.0,
        -3.0,
        f64::NAN,
        f64::INFINITY,
    ] {
        let s = inversion.sample(u, cdf, |x| 3.0 * x * x);
        assert!(
            s.iterations <= 2 && (-1.0..=1.0).contains(&s.x),
            "u = {u}: {s:?}"
        );
    }
}

#[test]
fn inversion_of_a_degenerate_cdf_is_finite_and_reported_unconverged() {
    let inversion = CdfInversion::new(0.0, 1.0).unwrap();
    for cdf in [|_: f64| 0.0, |_: f64| f64::NAN, |x: f64| -x] {
        let s = inversion.sample(0.5, cdf, |_| 1.0);
        assert!(!s.converged && s.x == 0.5, "{s:?}");
    }
    assert!(CdfInversion::new(1.0, 1.0).is_err());
    assert!(CdfInversion::new(f64::NAN, 1.0).is_err());
    assert!(
        CdfInversion::new(0.0, 1.0)
            .unwrap()
            .with_tolerance(-1.0)
            .is_err()
    );
}

/// Replays fixed words, then zeros: a source whose 24-bit heights can be exactly 0.
struct Words(Vec<u32>, usize);

impl RandomBits for Words {
    fn next_bits(&mut self) -> u32 {
        let word = self.0.get(self.1).copied().unwrap_or(0);
        self.1 += 1;
        word
    }
}

#[test]
fn rejection_never_accepts_where_the_density_is_zero() {
    // The review's witness: Pcg32::new(75_848_062, 0) gave a height of exactly 0 on the first
    // proposal, and `0 <= p(x) = 0` accepted x ≈ 0.1127 for p ≡ 0.
    let sampler = RejectionSampler::new(0.0, 1.0, 1.0, 1).unwrap();
    assert_eq!(
        sampler.sample(&mut Pcg32::new(75_848_062, 0), |_| 0.0),
        None
    );
    // Every word 0: the proposal is x = 0 and every height bit is 0, where p is 0.
    let many = RejectionSampler::new(0.0, 1.0, 1.0, 1_000).unwrap();
    let zero = |x: f32| if x < 0.5 { 0.0 } else { 1.0 };
    assert_eq!(many.sample(&mut Words(vec![], 0), zero), None);
    // With a real generator every accepted sample lies where p > 0.
    let mut rng = Pcg32::new(11, 0);
    for _ in 0..10_000 {
        let s = many.sample(&mut rng, zero).unwrap();
        assert!(s.x >= 0.5 && s.tries >= 1);
    }
}

#[test]
fn rejection_accepts_with_probability_exactly_p_over_bound() {
    // p / bound = 1/3 = 0.0101…₂: the first 32 bits of U decide unless they equal
    // ⌊2³²/3⌋ = 0x5555_5555; then the next 32 bits are compared with 0x5555_5555 again.
    let sampler = RejectionSampler::new(0.0, 1.0, 3.0, 1).unwrap();
    let accepts = |words: &[u32]| {
        // Word 0 is the proposal; the rest are the bits of the height U.
        let mut all = vec![0u32];
        all.extend_from_slice(words);
        sampler.sample(&mut Words(all, 0), |_| 1.0).is_some()
    };
    assert!(accepts(&[0x5555_5554]));
    assert!(!accepts(&[0x5555_5556]));
    assert!(accepts(&[0x5555_5555, 0x5555_5554]));
    assert!(!accepts(&[0x5555_5555, 0x5555_5556]));
    assert!(accepts(&[0x5555_5555, 0x5555_5555, 0x0000_0000]));
    // A density 2⁻³⁰ of the bound is accepted for exactly the heights below 2⁻³⁰: the first
    // word 0, 1 or 2 (and 3 never), however the following bits fall.
    let tiny = RejectionSampler::new(0.0, 1.0, 1.0, 1).unwrap();
    let tiny_accepts = |first: u32| {
        let words = vec![0, first, u32::MAX];
        tiny.sample(&mut Words(words, 0), |_| 1.0 / 1_073_741_824.0)
            .is_some()
    };
    assert!(tiny_accepts(0) && tiny_accepts(3) && !tiny_accepts(4));
    // A density below 2⁻³² of the bound needs more than the first word: accepted only when
    // the first word is 0 and the second is below 2³²·(p/bound·2³²).
    let tinier = |words: Vec<u32>| {
        tiny.sample(&mut Words(words, 0), |_| 2f32.powi(-40))
            .is_some()
    };
    assert!(tinier(vec![0, 0, 0x00FF_FFFF]));
    assert!(!tinier(vec![0, 0, 0x0100_0000]));
    assert!(!tinier(vec![0, 1, 0]));
    // Over 10⁶ proposals of a real generator, the acceptance rate of p/bound = 1/3 is 1/3
    // within 5 standard errors (α ≈ 6·10⁻⁷).
    let mut rng = Pcg32::new(19, 0);
    let n = 1_000_000u32;
    let hits = (0..n)
        .filter(|_| sampler.sample(&mut rng, |_| 1.0).is_some())
        .count() as f64;
    let sigma = (n as f64 * (1.0 / 3.0) * (2.0 / 3.0)).sqrt();
    assert!((hits - n as f64 / 3.0).abs() < 5.0 * sigma, "{hits}");
}

#[test]
fn rejection_gives_up_after_the_caller_set_number_of_tries() {
    let sampler = RejectionSampler::new(-2.0, 3.0, 1.0, 17).unwrap();
    let mut rng = Pcg32::new(12, 0);
    assert_eq!(sampler.sample(&mut rng, |_| 0.0), None);
    assert_eq!(sampler.sample(&mut rng, |_| f32::NAN), None);
    let mut tally = RejectionTally::default();
    tally.record(&sampler, None);
    assert_eq!(
        tally,
        RejectionTally {
            accepted: 0,
            tries: 17
        }
    );
    assert!(RejectionSampler::new(0.0, 1.0, 1.0, 0).is_err());
    assert!(RejectionSampler::new(0.0, 1.0, 0.0, 5).is_err());
    assert!(RejectionSampler::new(1.0, 0.0, 1.0, 5).is_err());
    assert!(RejectionSampler::new(0.0, f32::INFINITY, 1.0, 5).is_err());
}

#[test]
fn measured_rejection_efficiency_matches_area_over_box_within_four_sigma() {
    // p(x) = 3x²/2 on [−1, 1] (area 1) under MAX = 3/2 (box area 3): efficiency 1/3.
    // 2·10⁵ accepted samples, fixed seed; 4σ of the binomial proportion.
    let sampler = RejectionSampler::new(-1.0, 1.0, 1.5, 10_000).unwrap();
    let mut rng = Pcg32::new(13, 0);
    let mut tally = RejectionTally::default();
    for _ in 0..200_000 {
        let sample = sampler.sample(&mut rng, |x| 1.5 * x * x);
        tally.record(&sampler, sample);
    }
    let expected = sampler.expected_efficiency(1.0) as f64;
    let sigma = (expected * (1.0 - expected) / tally.tries as f64).sqrt();
    assert!((expected - 1.0 / 3.0).abs() < 1e-7);
    assert!(
        (tally.efficiency() - expected).abs() < 4.0 * sigma,
        "measured {} vs {expected} (σ = {sigma})",
        tally.efficiency()
    );
}

#[cfg(feature = "alloc")]
mod chi2 {
    //! χ² over 101 bins of [a, b], 10⁶ samples, α = 0.01 Šidák-corrected over the 2 tests
    //! expected to pass here; fixed seeds.
    use super::*;
    use vzorek::chi2::{Chi2Failure, Chi2Test, Interval};

    fn protocol(seed: u64) -> Chi2Test {
        Chi2Test {
            seed,
            tests: 2,
            ..Chi2Test::default()
        }
    }

    fn density(x: f32) -> f32 {
        1.5 * x * x
    }

    #[test]
    fn inversion_samples_follow_the_truncated_exponential() {
        let inversion = CdfInversion::new(0.0, 4.0).unwrap();
        let total = exponential_cdf(4.0) as f32;
        let report = protocol(1).run(
            &Interval::new(0.0, 4.0, 101).unwrap(),
            |rng| {
                inversion
                    .sample(rng.next_f64(), exponential_cdf, exponential_pdf)
                    .x as f32
            },
            |x: f32| libm::expf(-x) / total,
        );
        assert!(report.passed(), "{:?}", report.verdict);
    }

    #[test]
    fn rejection_samples_follow_the_density() {
        let sampler = RejectionSampler::new(-1.0, 1.0, 1.5, 1_000).unwrap();
        let report = protocol(2).run(
            &Interval::new(-1.0, 1.0, 101).unwrap(),
            |rng| sampler.sample(rng, density).map_or(0.0, |s| s.x),
            density,
        );
        assert!(report.passed(), "{:?}", report.verdict);
    }

    #[test]
    fn the_notes_reversed_comparison_is_rejected() {
        // Fixture: accept when u₂ · MAX ≥ p(u₁), as Křivánek's notes print it. Its samples follow
        // MAX − p, not p.
        let reversed = |rng: &mut Pcg32| loop {
            let x = -1.0 + 2.0 * rng.next_f32();
            if rng.next_f32() * 1.5 >= density(x) {
                break x;
            }
        };
        let report = protocol(3).run(&Interval::new(-1.0, 1.0, 101).unwrap(), reversed, density);
        assert!(
            matches!(report.verdict, Err(Chi2Failure::Rejected { .. })),
            "{:?}",
            report.verdict
        );
    }
}
