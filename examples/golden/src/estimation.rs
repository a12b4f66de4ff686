//! Golden values of the remaining modules: stratified and Latin-hypercube point sets,
//! shuffles, star discrepancies, the estimators, MIS weights, and continuous sampling (CDF
//! inversion, rejection). Most of these sum or iterate in `f64`, which Cortex-M does in
//! software: a different summation order or a platform `exp` would show here.

use crate::Out;
use crate::inputs::UNIT_F32;
use glam::{UVec2, Vec2};
use vzorek::continuous::{CdfInversion, RejectionSampler};
use vzorek::discrepancy::{l2_star_discrepancy_2d, star_discrepancy_1d, star_discrepancy_2d};
use vzorek::estimate::{ControlVariate, RunningStats, balance_heuristic, power_heuristic_n};
use vzorek::qmc::{halton_f32, hammersley_2d};
use vzorek::rng::Pcg32;
use vzorek::stratify;

pub(crate) fn emit(out: &mut Out<'_>) {
    emit_stratify(out);
    emit_discrepancy(out);
    emit_estimators(out);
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
