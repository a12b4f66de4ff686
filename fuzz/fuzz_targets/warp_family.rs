//! The analytic warp family (linear, bilinear, tent, exponential and trimmed, normal,
//! logistic and trimmed, smoothstep, visible wavelengths, Henyey–Greenstein, von
//! Mises–Fisher), one shared target: for any parameters and any `u`, samples are finite with
//! a positive finite pdf (pdfs are 0 outside their domains), pdfs of any point are finite
//! and ≥ 0, inverses land in [0, 1); with sensible parameters and `u` away from the ends,
//! `invert(sample(u)) ≈ u` within 1e-5.
#![no_main]

use arbitrary::{Result, Unstructured};
use glam::{Vec2, Vec3};
use libfuzzer_sys::fuzz_target;
use vzorek::warp::*;
use vzorek_fuzz::{
    DirectionWarp, LINE_WARPS, WARP_ROUND_TRIP_TOLERANCE, any_direction, any_f32, any_vec2,
    assert_positive_density, assert_unit_interval, check_direction_warp, check_line_warp,
    unit_vec2,
};

fuzz_target!(|data: &[u8]| {
    let _ = run(&mut Unstructured::new(data));
});

/// A parameter: any float half the time (with `sensible = false`), otherwise one in
/// `[0.1, 10]` (positive scales, rates, weights, bounds).
fn parameter(u: &mut Unstructured) -> Result<(f32, bool)> {
    if u.arbitrary()? {
        Ok((any_f32(u)?, false))
    } else {
        Ok((0.1 + 9.9 * vzorek::fixed::to_f32(u.arbitrary()?), true))
    }
}

fn run(u: &mut Unstructured) -> Result<()> {
    let (a, a_ok) = parameter(u)?;
    let (b, b_ok) = parameter(u)?;
    let (c, c_ok) = parameter(u)?;
    let (any_u, unit_u, any_w) = (any_vec2(u)?, unit_vec2(u)?, any_direction(u)?);
    let any_x = any_f32(u)?;
    let ok = a_ok && b_ok && c_ok;
    match u.int_in_range(0u8..=11)? {
        line @ 0..=8 => check_line_warp(
            &LINE_WARPS[line as usize],
            &[a, b, c],
            ok,
            any_u.x,
            unit_u.x,
            any_x,
        ),
        9 => {
            let w = [a, b, c, any_x];
            let p = sample_bilinear(w, any_u);
            assert!(
                (0.0..1.0).contains(&p.x) && (0.0..1.0).contains(&p.y),
                "bilinear {w:?} {any_u} = {p}"
            );
            assert_positive_density(pdf_bilinear(w, p), "bilinear", &(w, any_u, p));
            let density = pdf_bilinear(w, any_u);
            assert!(
                density.is_finite() && density >= 0.0,
                "bilinear pdf {w:?} {any_u} = {density}"
            );
            let back = invert_bilinear(w, any_u);
            assert_unit_interval(back.x, "invert bilinear", &(w, any_u));
            assert_unit_interval(back.y, "invert bilinear", &(w, any_u));
            let w = [a, b, c, 1.0];
            if ok && (unit_u - Vec2::splat(0.5)).abs().max_element() <= 0.5 - 1.0e-4 {
                let back = invert_bilinear(w, sample_bilinear(w, unit_u));
                assert!(
                    (back - unit_u).abs().max_element() <= WARP_ROUND_TRIP_TOLERANCE,
                    "bilinear {w:?}: {unit_u} -> {back}"
                );
            }
        }
        10 => {
            // g in (−0.49, 0.49) from the sensible parameter; any float otherwise. Round trips
            // keep 10⁻² from the poles: there a direction moves √(K/(1 − u)) per unit of u
            // (K = (1 − cos θ)/(1 − u), up to ~9 for g = −0.49), so one f32 step of u near 1
            // moves it by more than the 10⁻⁵ the direction-space check allows.
            let g = if a_ok { a / 10.0 - 0.5 } else { a };
            check_direction_warp(
                &DirectionWarp {
                    name: "Henyey–Greenstein",
                    sample: &|v: Vec2| sample_henyey_greenstein(g, v),
                    pdf: &|w: Vec3| pdf_henyey_greenstein(g, w.z),
                    invert: &|w: Vec3| invert_henyey_greenstein(g, w),
                    in_domain: &|_| true,
                    invertible_at: &|v: Vec2| a_ok && (1.0e-2..=1.0 - 1.0e-2).contains(&v.x),
                    periodic: [false, true],
                },
                any_u,
                unit_u,
                any_w,
            );
        }
        _ => {
            // κ up to 10⁸ from the sensible parameter; any float otherwise.
            let kappa = if a_ok { libm::powf(10.0, a - 2.0) } else { a };
            check_direction_warp(
                &DirectionWarp {
                    name: "von Mises–Fisher",
                    sample: &|v: Vec2| sample_von_mises_fisher(kappa, v),
                    pdf: &|w: Vec3| pdf_von_mises_fisher(kappa, w),
                    invert: &|w: Vec3| invert_von_mises_fisher(kappa, w),
                    in_domain: &|_| true,
                    invertible_at: &|v: Vec2| a_ok && (1.0e-2..=1.0 - 1.0e-2).contains(&v.x),
                    periodic: [false, true],
                },
                any_u,
                unit_u,
                any_w,
            );
        }
    }
    Ok(())
}
