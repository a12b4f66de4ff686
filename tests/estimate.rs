//! Estimators: Welford statistics, stratified vs plain MC, control variates, MIS weights.

use proptest::prelude::*;
use vzorek::Error;
use vzorek::estimate::{
    ControlVariate, RunningStats, balance_heuristic, balance_heuristic_n, importance_weight,
    power_heuristic, power_heuristic_n, stratified, stratified_value,
};
use vzorek::rng::Pcg32;

fn two_pass(values: &[f64]) -> (f64, f64) {
    let n = values.len() as f64;
    let mean = values.iter().sum::<f64>() / n;
    let var = values.iter().map(|x| (x - mean) * (x - mean)).sum::<f64>() / (n - 1.0);
    (mean, var)
}

#[test]
fn running_stats_match_the_two_pass_mean_and_variance() {
    let mut rng = Pcg32::from_seed(1);
    // A large offset is where the naive Σx² formula loses every digit.
    let values: Vec<f64> = (0..10_000).map(|_| 1e6 + rng.next_f64()).collect();
    let stats: RunningStats = values.iter().copied().collect();
    let (mean, var) = two_pass(&values);
    assert!((stats.mean() - mean).abs() < 1e-8);
    assert!((stats.variance() - var).abs() / var < 1e-6);
    assert!((stats.variance() - 1.0 / 12.0).abs() < 0.005);
    assert!((stats.standard_error() - (var / 10_000.0).sqrt()).abs() < 1e-9);
}

#[test]
fn running_stats_of_few_values_have_zero_variance_not_nan() {
    let mut s = RunningStats::new();
    assert_eq!(
        (s.mean(), s.variance(), s.standard_error()),
        (0.0, 0.0, 0.0)
    );
    s.push(3.0);
    assert_eq!(
        (s.mean(), s.variance(), s.population_variance()),
        (3.0, 0.0, 0.0)
    );
}

proptest! {
    #[test]
    fn merging_two_running_stats_equals_pushing_everything_into_one(
        values in prop::collection::vec(-1e3f64..1e3, 2..200), split in 0usize..200
    ) {
        let split = split.min(values.len());
        let a: RunningStats = values[..split].iter().copied().collect();
        let b: RunningStats = values[split..].iter().copied().collect();
        let all: RunningStats = values.iter().copied().collect();
        let merged = a.merge(&b);
        prop_assert_eq!(merged.count(), all.count());
        prop_assert!((merged.mean() - all.mean()).abs() < 1e-9);
        prop_assert!((merged.variance() - all.variance()).abs() < 1e-7 * (1.0 + all.variance()));
    }

    #[test]
    fn mis_weights_of_two_techniques_sum_to_one_and_stay_in_the_unit_interval(
        p in 1e-30f32..1e30, q in 1e-30f32..1e30, nf in 1u32..64, ng in 1u32..64, beta in 0.5f32..8.0
    ) {
        let (b1, b2) = (balance_heuristic(p, q), balance_heuristic(q, p));
        let (w1, w2) = (power_heuristic(p, q), power_heuristic(q, p));
        let (g1, g2) = (power_heuristic_n(nf, p, ng, q, beta), power_heuristic_n(ng, q, nf, p, beta));
        for (x, y) in [(b1, b2), (w1, w2), (g1, g2)] {
            prop_assert!((0.0..=1.0).contains(&x) && (0.0..=1.0).contains(&y));
            prop_assert!((x + y - 1.0).abs() < 1e-5, "{} + {}", x, y);
        }
    }
}

/// Variance, over `replicates` seeds, of the plain MC and the stratified estimate of
/// `∫₀¹∫₀¹ f` with `n × n` samples (one per cell of an n × n grid).
fn mc_and_stratified_variance(
    f: impl Fn(f64, f64) -> f64,
    n: usize,
    replicates: u64,
) -> (f64, f64) {
    let (mut mc, mut strat) = (RunningStats::new(), RunningStats::new());
    for seed in 0..replicates {
        let mut rng = Pcg32::new(seed, 1);
        let plain: RunningStats = (0..n * n)
            .map(|_| f(rng.next_f64(), rng.next_f64()))
            .collect();
        let cells: Vec<(f64, RunningStats)> = (0..n * n)
            .map(|c| {
                let (x, y) = ((c % n) as f64, (c / n) as f64);
                let v = f(
                    (x + rng.next_f64()) / n as f64,
                    (y + rng.next_f64()) / n as f64,
                );
                (1.0 / (n * n) as f64, [v].into_iter().collect())
            })
            .collect();
        mc.push(plain.mean());
        strat.push(stratified_value(&cells).unwrap());
    }
    (mc.variance(), strat.variance())
}

#[test]
fn stratified_variance_is_at_most_mc_variance_on_smooth_and_discontinuous_integrands() {
    // 400 seeds per estimator (fixed), 256 samples each. The theory says Var_strat ≤ Var_MC
    // always; in expectation the ratio here is ~1/100 (smooth) and ~1/10 (disk), so the
    // sampled inequality has no realistic chance of failing by noise.
    let smooth = |x: f64, y: f64| (x * y).exp() * (1.0 + x);
    let disk = |x: f64, y: f64| {
        if (x - 0.5).powi(2) + (y - 0.5).powi(2) < 0.16 {
            1.0
        } else {
            0.0
        }
    };
    for (name, (mc, strat)) in [
        ("smooth", mc_and_stratified_variance(smooth, 16, 400)),
        ("disk", mc_and_stratified_variance(disk, 16, 400)),
    ] {
        assert!(strat <= mc, "{name}: stratified {strat} > MC {mc}");
        assert!(
            strat < 0.5 * mc,
            "{name}: stratification barely helped ({strat} vs {mc})"
        );
    }
}

#[test]
fn stratified_estimator_combines_strata_by_volume() {
    let a: RunningStats = [1.0, 3.0].into_iter().collect();
    let b: RunningStats = [10.0, 14.0].into_iter().collect();
    let est = stratified(&[(0.25, a), (0.75, b)]).unwrap();
    assert!((est.value - (0.25 * 2.0 + 0.75 * 12.0)).abs() < 1e-12);
    let var = 0.25f64.powi(2) * 2.0 / 2.0 + 0.75f64.powi(2) * 8.0 / 2.0;
    assert!((est.standard_error - var.sqrt()).abs() < 1e-12);
    assert_eq!(stratified(&[]), Err(Error::Empty { what: "strata" }));
    assert_eq!(
        stratified(&[(1.0, RunningStats::new())]),
        Err(Error::TooFewSamples {
            what: "stratum",
            index: 0,
            count: 0,
            needed: 2
        })
    );
}

#[test]
fn stratified_refuses_a_standard_error_when_a_stratum_holds_one_sample() {
    // Strata of one sample have no sample variance; summing them as 0 reported a standard
    // error too small. Here 15 strata of 4 samples and one stratum of 1: the naive error
    // leaves out the lone stratum's share (the review's case). It must be an error naming
    // stratum 15, while the value alone stays available.
    let mut rng = Pcg32::from_seed(77);
    let mut strata: Vec<(f64, RunningStats)> = (0..15)
        .map(|k| {
            let stats: RunningStats = (0..4)
                .map(|_| ((k as f64 + rng.next_f64()) / 16.0).powi(2))
                .collect();
            (1.0 / 16.0, stats)
        })
        .collect();
    strata.push((1.0 / 16.0, [0.9].into_iter().collect()));
    assert_eq!(
        stratified(&strata),
        Err(Error::TooFewSamples {
            what: "stratum",
            index: 15,
            count: 1,
            needed: 2
        })
    );
    let value = stratified_value(&strata).unwrap();
    assert!((value - 1.0 / 3.0).abs() < 0.02, "{value}");
    assert_eq!(
        stratified_value(&[(1.0, RunningStats::new())]),
        Err(Error::TooFewSamples {
            what: "stratum",
            index: 0,
            count: 0,
            needed: 1
        })
    );
}

#[test]
fn control_variates_reduce_variance_by_the_predicted_factor() {
    // f = g + noise with g(x) = 4x (∫g = 2) and independent noise of variance σ² = 1/12:
    // Var f = 16/12 + 1/12, Cov(f, g) = Var g = 16/12, so β* = 1, ρ² = 16/17 and the
    // control variate should divide the variance of the estimate by 17 (1 − ρ² = 1/17).
    // Estimated over 2 000 fixed-seed replicates of N = 256: the relative standard deviation
    // of each variance estimate is about √(2/2000) ≈ 3 %, so ±15 % is a > 3σ band; a wrong
    // estimator (e.g. without the + β∫g term, or with β = 0) misses it by far.
    let (mut plain, mut controlled, mut beta_one) = (
        RunningStats::new(),
        RunningStats::new(),
        RunningStats::new(),
    );
    let mut predicted = RunningStats::new();
    for seed in 0..2000 {
        let mut rng = Pcg32::new(seed, 7);
        let mut cv = ControlVariate::new();
        for _ in 0..256 {
            let x = rng.next_f64();
            let g = 4.0 * x;
            cv.push(g + rng.next_f64(), g);
        }
        plain.push(cv.estimate(2.0, 0.0).value);
        controlled.push(cv.estimate_optimal(2.0).value);
        beta_one.push(cv.estimate_difference(2.0).value);
        predicted.push(cv.variance_ratio(cv.optimal_coefficient()));
    }
    let expected_ratio = 1.0 / 17.0;
    for (name, stats) in [("optimal β", controlled), ("β = 1", beta_one)] {
        let ratio = stats.variance() / plain.variance();
        assert!(
            (ratio / expected_ratio - 1.0).abs() < 0.15,
            "{name}: ratio {ratio}"
        );
        assert!((stats.mean() - 2.5).abs() < 4.0 * stats.standard_error() + 1e-3);
    }
    assert!((predicted.mean() / expected_ratio - 1.0).abs() < 0.05);
}

#[test]
fn control_variate_standard_error_matches_the_spread_of_replicates() {
    let mut spread = RunningStats::new();
    let mut reported = RunningStats::new();
    for seed in 0..500 {
        let mut rng = Pcg32::new(seed, 9);
        let mut cv = ControlVariate::new();
        for _ in 0..200 {
            let x = rng.next_f64();
            cv.push(x.exp(), 1.0 + x);
        }
        let est = cv.estimate(1.5, 1.6);
        spread.push(est.value);
        reported.push(est.standard_error);
    }
    let actual = spread.variance().sqrt();
    assert!(
        (reported.mean() / actual - 1.0).abs() < 0.15,
        "{} vs {actual}",
        reported.mean()
    );
}

#[test]
fn merged_control_variates_equal_one_pass() {
    let mut rng = Pcg32::from_seed(3);
    let (mut a, mut b, mut all) = (
        ControlVariate::new(),
        ControlVariate::new(),
        ControlVariate::new(),
    );
    for i in 0..1000 {
        let x = rng.next_f64();
        let (f, g) = (x.sin() + x, x);
        if i % 3 == 0 {
            a.push(f, g)
        } else {
            b.push(f, g)
        }
        all.push(f, g);
    }
    let merged = a.merge(&b);
    assert_eq!(merged.count(), 1000);
    assert!((merged.covariance() - all.covariance()).abs() < 1e-12);
    assert!((merged.optimal_coefficient() - all.optimal_coefficient()).abs() < 1e-9);
    assert!((merged.estimate(0.5, 1.0).value - all.estimate(0.5, 1.0).value).abs() < 1e-12);
}

#[test]
fn power_heuristic_is_one_for_an_infinite_chosen_pdf_and_zero_for_a_zero_one() {
    for other in [0.0, 1.0, 1e38, f32::MAX] {
        assert_eq!(power_heuristic(f32::INFINITY, other), 1.0);
        assert_eq!(balance_heuristic(f32::INFINITY, other), 1.0);
        assert_eq!(power_heuristic(0.0, other), 0.0);
    }
    assert_eq!(power_heuristic(1.0, f32::INFINITY), 0.0);
    assert_eq!(power_heuristic(3.0, 1.0), 0.9);
    assert_eq!(power_heuristic(2.0, 0.0), 1.0);
    assert_eq!(balance_heuristic_n(3, 2.0, 1, 2.0), 0.75);
}

#[test]
fn mis_weights_never_return_nan_for_any_input() {
    let specials = [
        f32::NAN,
        f32::INFINITY,
        f32::NEG_INFINITY,
        -1.0,
        -0.0,
        0.0,
        f32::MIN_POSITIVE,
        f32::from_bits(1),
        1.0,
        f32::MAX,
    ];
    for &p in &specials {
        for &q in &specials {
            for w in [
                power_heuristic(p, q),
                balance_heuristic(p, q),
                power_heuristic_n(0, p, 3, q, f32::NAN),
            ] {
                assert!((0.0..=1.0).contains(&w), "w({p}, {q}) = {w}");
            }
        }
    }
}

/// `power_heuristic` is its own short body: bit for bit `power_heuristic_n(1, p, 1, q, 2)` at
/// the special values and 10⁵ random pairs of densities spanning `2^[-100, 100)`.
#[test]
fn power_heuristic_is_the_general_one_with_one_sample_each_and_beta_two() {
    let specials = [
        f32::NAN,
        f32::INFINITY,
        -1.0,
        0.0,
        f32::MIN_POSITIVE,
        f32::from_bits(1),
        0.5,
        1.0,
        3.0,
        f32::MAX,
    ];
    let mut rng = vzorek::rng::Pcg32::new(3, 17);
    let mut random = || libm::exp2f(200.0 * rng.next_f32() - 100.0);
    let pairs = specials
        .iter()
        .flat_map(|&p| specials.iter().map(move |&q| (p, q)))
        .collect::<Vec<_>>()
        .into_iter()
        .chain(
            (0..100_000)
                .map(|_| (random(), random()))
                .collect::<Vec<_>>(),
        );
    for (p, q) in pairs {
        assert_eq!(
            power_heuristic(p, q).to_bits(),
            power_heuristic_n(1, p, 1, q, 2.0).to_bits(),
            "w({p}, {q})"
        );
    }
}

/// `∫₀¹ w(x) f(x) dx` by Simpson's rule on 20 000 intervals (exact to ~1e-15 here).
fn simpson(g: impl Fn(f64) -> f64) -> f64 {
    let n = 20_000;
    let h = 1.0 / n as f64;
    let mut sum = g(0.0) + g(1.0);
    for i in 1..n {
        sum += g(i as f64 * h) * if i % 2 == 1 { 4.0 } else { 2.0 };
    }
    sum * h / 3.0
}

/// One-sample-each MIS of `∫₀¹ 3x² dx = 1` with a uniform technique (p_u = 1) and a linear
/// one (p_l = 2x, x = √u), weighted by `weight(p_chosen, p_other)`: the two techniques'
/// contributions, as running statistics over `n` fixed-seed samples.
fn mis_contributions(weight: impl Fn(f32, f32) -> f32, n: usize) -> (RunningStats, RunningStats) {
    let mut rng = Pcg32::from_seed(21);
    let f = |x: f64| 3.0 * x * x;
    let (pu, pl) = (|_x: f64| 1.0, |x: f64| 2.0 * x);
    let (mut uniform, mut linear) = (RunningStats::new(), RunningStats::new());
    for _ in 0..n {
        let xu = rng.next_f64();
        let xl = rng.next_f64().sqrt();
        let wu = weight(pu(xu) as f32, pl(xu) as f32) as f64;
        let wl = weight(pl(xl) as f32, pu(xl) as f32) as f64;
        uniform.push(wu * importance_weight(f(xu), pu(xu)));
        linear.push(wl * importance_weight(f(xl), pl(xl)));
    }
    (uniform, linear)
}

#[test]
fn mis_with_the_power_heuristic_splits_the_integral_as_its_weights_say() {
    // Any weights that sum to one give an unbiased total, so the total alone cannot tell the
    // power heuristic from another: the share of each technique can. With
    // w_u = p_u²/(p_u² + p_l²), the uniform technique's expected contribution is
    // ∫ 3x² /(1 + 4x²) dx = 3(¼ − atan(2)/8) = 0.33482 and the linear one's the rest
    // (balance weights would give 3(ln 3)/8 = 0.41198). 200 000 fixed-seed samples; each
    // share and the total within 4 standard errors (α ≈ 6·10⁻⁵ each).
    let f = |x: f64| 3.0 * x * x;
    let power_share = simpson(|x| f(x) / (1.0 + 4.0 * x * x));
    assert!((power_share - 3.0 * (0.25 - 2f64.atan() / 8.0)).abs() < 1e-12);
    let (uniform, linear) = mis_contributions(power_heuristic, 200_000);
    let total = uniform.mean() + linear.mean();
    let total_se = (uniform.standard_error().powi(2) + linear.standard_error().powi(2)).sqrt();
    assert!(
        (total - 1.0).abs() < 4.0 * total_se,
        "total {total} ± {total_se}"
    );
    for (name, stats, expected) in [
        ("uniform", &uniform, power_share),
        ("linear", &linear, 1.0 - power_share),
    ] {
        assert!(
            (stats.mean() - expected).abs() < 4.0 * stats.standard_error(),
            "{name}: {} ± {} vs {expected}",
            stats.mean(),
            stats.standard_error()
        );
    }
    // The check tells weights apart: the balance heuristic's uniform share sits hundreds of
    // standard errors away from the power heuristic's.
    let (balance_uniform, _) = mis_contributions(balance_heuristic, 200_000);
    let miss = (balance_uniform.mean() - power_share).abs() / balance_uniform.standard_error();
    assert!(
        miss > 50.0,
        "balance weights only {miss} standard errors off"
    );
}

#[test]
fn importance_weight_drops_impossible_and_non_finite_samples() {
    assert_eq!(importance_weight(3.0, 1.5), 2.0);
    for pdf in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        assert_eq!(importance_weight(1.0, pdf), 0.0);
    }
    assert_eq!(importance_weight(f64::INFINITY, 1.0), 0.0);
}

/// Mean over `replicates` fixed-seed runs of N-sample control-variate estimates of
/// `∫₀¹ x³ dx = 1/4` with `g(x) = x` (`∫g = 1/2`): the errors of the means with the
/// estimated β and with a fixed β = 1.5, and their standard errors.
fn control_variate_means(n: usize, replicates: u64) -> (f64, f64, f64, f64) {
    let (mut optimal, mut fixed) = (RunningStats::new(), RunningStats::new());
    for seed in 0..replicates {
        let mut rng = Pcg32::new(seed, 31);
        let mut cv = ControlVariate::new();
        for _ in 0..n {
            let x = rng.next_f64();
            cv.push(x * x * x, x);
        }
        optimal.push(cv.estimate_optimal(0.5).value);
        fixed.push(cv.estimate(0.5, 1.5).value);
    }
    let (se_optimal, se_fixed) = (optimal.standard_error(), fixed.standard_error());
    (
        optimal.mean() - 0.25,
        fixed.mean() - 0.25,
        se_optimal,
        se_fixed,
    )
}

#[test]
fn estimated_optimal_coefficient_is_biased_by_order_one_over_n() {
    // 400 000 fixed-seed replicates of N = 8 and N = 32. With β̂ from the same samples the
    // mean estimate misses 1/4 by many standard errors, and the miss shrinks about 4× when N
    // grows 4× (O(1/N)); a fixed β stays unbiased. (Measured: −0.0179 at N = 8, −0.0034 at N = 32, standard errors
    // 8e-5 and 3e-5.)
    let (bias_8, fixed_8, se_8, fixed_se_8) = control_variate_means(8, 400_000);
    let (bias_32, fixed_32, _, fixed_se_32) = control_variate_means(32, 400_000);
    assert!(
        bias_8.abs() > 6.0 * se_8,
        "N = 8: bias {bias_8} (se {se_8})"
    );
    assert!(
        fixed_8.abs() < 4.0 * fixed_se_8,
        "fixed β, N = 8: {fixed_8}"
    );
    assert!(
        fixed_32.abs() < 4.0 * fixed_se_32,
        "fixed β, N = 32: {fixed_32}"
    );
    let shrink = bias_8 / bias_32;
    assert!(
        (3.0..6.0).contains(&shrink),
        "bias {bias_8} → {bias_32}: ×{shrink}"
    );
}

/// `RunningStats3` is three `RunningStats` fed the widened channels: equal bit for bit, also
/// after merging partial results.
#[test]
fn running_stats3_is_running_stats_per_channel() {
    use glam::Vec3;
    use vzorek::estimate::RunningStats3;
    let mut rng = vzorek::rng::Pcg32::new(22, 3);
    let samples: Vec<Vec3> = (0..1000)
        .map(|_| Vec3::new(rng.next_f32(), 10.0 * rng.next_f32(), -rng.next_f32()))
        .collect();
    let all: RunningStats3 = samples.iter().copied().collect();
    let (head, tail) = samples.split_at(337);
    let merged = head
        .iter()
        .copied()
        .collect::<RunningStats3>()
        .merge(&tail.iter().copied().collect());
    for c in 0..3 {
        let single: vzorek::estimate::RunningStats =
            samples.iter().map(|v| f64::from(v[c])).collect();
        assert_eq!(all.channel(c), single);
        assert_eq!(all.mean()[c], single.mean());
        assert_eq!(all.variance()[c], single.variance());
        assert_eq!(all.standard_error()[c], single.standard_error());
        assert_eq!(all.estimates()[c], single.estimate());
        assert!((merged.mean()[c] - single.mean()).abs() < 1e-12);
        assert!((merged.variance()[c] - single.variance()).abs() < 1e-9);
    }
    assert_eq!((all.count(), merged.count()), (1000, 1000));
}
