//! Golden values of the remaining modules: stratified and Latin-hypercube point sets,
//! shuffles, star discrepancies, the estimators, MIS weights, and continuous sampling (CDF
//! inversion, rejection). Most of these sum or iterate in `f64`, which Cortex-M does in
//! software: a different summation order or a platform `exp` would show here.

use crate::Out;
use crate::inputs::{UNIT_BITS, UNIT_F32};
use glam::{UVec2, Vec2};
use vzorek::continuous::{CdfInversion, RejectionSampler};
use vzorek::discrepancy::{l2_star_discrepancy_2d, star_discrepancy_1d, star_discrepancy_2d};
use vzorek::estimate::{
    ControlVariate, Reservoir, RunningStats, balance_heuristic, balance_mis_weight,
    pairwise_mis_weight_canonical, pairwise_mis_weight_neighbour, power_heuristic_n,
    resampling_weight, support_mis_weight,
};
use vzorek::qmc::{halton_f32, hammersley_2d};
use vzorek::rng::Pcg32;
use vzorek::stratify;

pub(crate) fn emit(out: &mut Out<'_>) {
    emit_stratify(out);
    emit_discrepancy(out);
    emit_estimators(out);
    emit_reservoir(out);
    emit_continuous(out);
}

fn emit_stratify(out: &mut Out<'_>) {
    for (stratum, count, jitter) in [
        (0, 1, 0),
        (3, 8, 0x8000_0000),
        (7, 8, u32::MAX),
        (2, 3, 12_345),
    ] {
        out.u32(
            "stratify.jittered",
            stratify::jittered(stratum, count, jitter),
        );
    }
    let mut rng = Pcg32::new(11, 3);
    let mut line = [0u32; 8];
    stratify::stratified_1d(&mut line, &mut rng, true);
    line.iter()
        .for_each(|&x| out.u32("stratify.stratified_1d", x));
    let mut grid = [UVec2::ZERO; 6];
    let status = stratify::stratified_2d(&mut grid, 3, 2, &mut rng, true);
    out.u32("stratify.stratified_2d.ok", u32::from(status.is_ok()));
    grid.iter()
        .for_each(|p| out.u32("stratify.stratified_2d", p.x ^ p.y.rotate_left(16)));
    let mut cube = [0u32; 3 * 5];
    let status = stratify::latin_hypercube(&mut cube, 3, &mut rng, true);
    out.u32("stratify.latin_hypercube.ok", u32::from(status.is_ok()));
    cube.iter()
        .for_each(|&x| out.u32("stratify.latin_hypercube", x));
    let mut rooks = [UVec2::ZERO; 5];
    let status = stratify::latin_hypercube_2d(&mut rooks, &mut rng, false);
    out.u32("stratify.latin_hypercube_2d.ok", u32::from(status.is_ok()));
    rooks
        .iter()
        .for_each(|p| out.u32("stratify.latin_hypercube_2d", p.x ^ p.y.rotate_left(16)));
    let mut deck = [0u32, 1, 2, 3, 4, 5, 6, 7, 8, 9];
    stratify::shuffle(&mut deck, &mut rng);
    deck.iter().for_each(|&x| out.u32("stratify.shuffle", x));
}

fn emit_discrepancy(out: &mut Out<'_>) {
    let mut halton = [Vec2::ZERO; 64];
    let mut hammersley = [Vec2::ZERO; 64];
    let mut line = [0.0f32; 64];
    for (i, ((h, m), x)) in halton
        .iter_mut()
        .zip(&mut hammersley)
        .zip(&mut line)
        .enumerate()
    {
        *h = Vec2::new(halton_f32(0, i as u64), halton_f32(1, i as u64));
        *m = hammersley_2d(i as u32, 64);
        *x = halton_f32(2, i as u64);
    }
    out.f64("discrepancy.star_1d", star_discrepancy_1d(&line));
    out.f64("discrepancy.star_2d.halton", star_discrepancy_2d(&halton));
    out.f64(
        "discrepancy.star_2d.hammersley",
        star_discrepancy_2d(&hammersley),
    );
    out.f64(
        "discrepancy.l2_star_2d.halton",
        l2_star_discrepancy_2d(&halton),
    );
}

fn emit_estimators(out: &mut Out<'_>) {
    let (mut stats, mut other, mut control) = (
        RunningStats::new(),
        RunningStats::new(),
        ControlVariate::new(),
    );
    let mut rng = Pcg32::new(5, 5);
    for i in 0..200 {
        let x = rng.next_f64();
        let (f, g) = (libm::exp(x), 1.0 + x);
        if i % 3 == 0 {
            other.push(f)
        } else {
            stats.push(f)
        }
        control.push(f, g);
    }
    let merged = stats.merge(&other);
    out.f64("estimate.running.mean", merged.mean());
    out.f64("estimate.running.variance", merged.variance());
    out.f64("estimate.running.standard_error", merged.standard_error());
    let estimate = control.estimate_optimal(1.5);
    out.f64("estimate.control_variate.value", estimate.value);
    out.f64(
        "estimate.control_variate.standard_error",
        estimate.standard_error,
    );
    out.f64(
        "estimate.control_variate.optimal_coefficient",
        control.optimal_coefficient(),
    );
    for &u in &UNIT_F32[..14] {
        out.f32("estimate.balance_heuristic", balance_heuristic(u, 0.3));
        out.f32(
            "estimate.power_heuristic_n",
            power_heuristic_n(2, u, 3, 0.7, 2.0),
        );
    }
}

/// Weights of the golden reservoir stream: ordinary, zero, subnormal, huge and the ones the
/// reservoir must drop (NaN, ±inf, negative).
const RESERVOIR_WEIGHTS: [f32; 16] = [
    1.0,
    0.0,
    3.5,
    f32::NAN,
    0.25,
    f32::from_bits(1),
    1.0e30,
    f32::INFINITY,
    7.0,
    -2.0,
    0.5,
    1.0e-3,
    f32::NEG_INFINITY,
    2.5e30,
    12.0,
    0.75,
];

fn emit_reservoir_state(out: &mut Out<'_>, name: &'static str, r: &Reservoir<u32>) {
    out.u32(name, r.selected().copied().unwrap_or(u32::MAX));
    out.f32(name, r.weight_sum());
    out.u32(name, r.count());
    out.f32(name, r.selected_weight());
}

/// A fixed stream with fixed `u`s (f32 and 0.32 fixed point), merges, the contribution
/// weights, M-capping and the resampling MIS weights.
fn emit_reservoir(out: &mut Out<'_>) {
    let (mut a, mut b) = (Reservoir::new(), Reservoir::new());
    for (i, &w) in RESERVOIR_WEIGHTS.iter().enumerate() {
        let taken = a.update(i as u32, w, UNIT_F32[i % UNIT_F32.len()]);
        out.u32("estimate.reservoir.update.taken", u32::from(taken));
        let taken = b.update_bits(i as u32, w, UNIT_BITS[i]);
        out.u32("estimate.reservoir.update_bits.taken", u32::from(taken));
    }
    emit_reservoir_state(out, "estimate.reservoir.update", &a);
    emit_reservoir_state(out, "estimate.reservoir.update_bits", &b);
    let mut c = Reservoir::new();
    for (i, &u) in UNIT_F32.iter().enumerate() {
        c.update(100 + i as u32, 0.5 + i as f32, u);
    }
    let mut merged = c;
    merged.merge_same_target(&a, 0.375);
    emit_reservoir_state(out, "estimate.reservoir.merge_same_target", &merged);
    merged.merge(&b, 0.125, UNIT_F32[12]);
    merged.merge_bits(&Reservoir::new(), 1.0, 0);
    emit_reservoir_state(out, "estimate.reservoir.merge", &merged);
    for &t in &[1.0f32, 0.3, 1.0e-30, 0.0, f32::NAN] {
        out.f32(
            "estimate.reservoir.contribution_weight",
            c.contribution_weight(t),
        );
        out.f32(
            "estimate.reservoir.contribution_weight_premultiplied",
            c.contribution_weight_premultiplied(t),
        );
    }
    let mut overflowed = Reservoir::new();
    overflowed.update(0, f32::MAX, 0.5);
    overflowed.update(1, f32::MAX, 0.75);
    overflowed.update_bits(2, 1.0e38, 0x4000_0000);
    emit_reservoir_state(out, "estimate.reservoir.overflowed", &overflowed);
    c.cap_count(7);
    emit_reservoir_state(out, "estimate.reservoir.cap_count", &c);
    out.f32(
        "estimate.reservoir.selection_probability",
        c.selection_probability(),
    );
    let densities = [0.5f32, 0.0, 2.0, f32::NAN, 1.0e30];
    let confidences = [4.0f32, 4.0, 1.0, 2.0];
    for i in 0..densities.len() {
        out.f32(
            "estimate.resampling.balance_mis_weight",
            balance_mis_weight(i, &densities, &confidences),
        );
        out.f32(
            "estimate.resampling.support_mis_weight",
            support_mis_weight(i, &densities, &confidences),
        );
        out.f32(
            "estimate.resampling.pairwise_mis_weight_neighbour",
            pairwise_mis_weight_neighbour(densities.len(), densities[i], 0.7),
        );
    }
    out.f32(
        "estimate.resampling.pairwise_mis_weight_canonical",
        pairwise_mis_weight_canonical(0.7, &densities),
    );
    out.f32(
        "estimate.resampling.resampling_weight",
        resampling_weight(0.3, 0.7, 0.4),
    );
}

fn emit_continuous(out: &mut Out<'_>) {
    // F(x) = x³ on [0, 2], f(x) = 3x²: inverted by bracketed Newton.
    if let Ok(inversion) = CdfInversion::new(0.0, 2.0) {
        for &u in &UNIT_F32 {
            let s = inversion.sample(f64::from(u), |x| x * x * x, |x| 3.0 * x * x);
            out.f64("continuous.cdf_inversion.x", s.x);
            out.u32("continuous.cdf_inversion.iterations", s.iterations);
            out.u32("continuous.cdf_inversion.converged", u32::from(s.converged));
        }
    }
    // p(x) = sin(x) on [0, π] under the box of height 1.
    if let Ok(rejection) = RejectionSampler::new(0.0, core::f32::consts::PI, 1.0, 64) {
        let mut rng = Pcg32::new(77, 1);
        for _ in 0..16 {
            match rejection.sample(&mut rng, libm::sinf) {
                Some(s) => {
                    out.f32("continuous.rejection.x", s.x);
                    out.u32("continuous.rejection.tries", s.tries);
                }
                None => out.u32("continuous.rejection.none", 0),
            }
        }
    }
}
