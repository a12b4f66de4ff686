//! χ² goodness of fit of GGX's visible normals and of its bounded reflected directions
//! against their densities, and of deliberately wrong densities that must be rejected.
//!
//! Protocol (Mitsuba 3's, as `tests/warp_chi2.rs`): 10⁶ samples from `Pcg32` with a fixed
//! seed per run, a 51 × 101 grid around the lobe's axis (`chi2::Lobe`, so that α = 0.01 is
//! resolved: the hemisphere for normals, the whole sphere for reflected directions), cells expecting < 5 samples pooled, overall
//! significance α = 0.01 Šidák-corrected over the `PASSING_TESTS` runs expected to pass.
//! Every passing run also checks `∫ pdf dω = 1` within 10⁻³ (16-point Gauss–Legendre per
//! cell, in 2 × 2 or 8 × 8 sub-cells), which is the VNDF's normalisation.
#![cfg(feature = "alloc")]

use core::f32::consts::FRAC_PI_2;

#[path = "support/chi2.rs"]
mod chi2_support;
use chi2_support::assert_chi2_passes;
use glam::{Vec2, Vec3};
use vzorek::chi2::{Chi2Failure, Chi2Test, Lobe};
use vzorek::microfacet::Ggx;
use vzorek::rng::Pcg32;

/// 5 roughnesses × 4 view angles for the VNDF, 4 roughnesses × 3 view angles for the bounded
/// reflection.
const PASSING_TESTS: usize = 20 + 12;

const ROUGHNESSES: [(f32, f32); 5] = [
    (0.01, 0.01),
    (0.1, 0.1),
    (0.3, 0.3),
    (1.0, 1.0),
    (0.05, 0.5),
];

/// θ_o in degrees: the normal, 45°, 80°, and the horizon itself (the VNDF's density
/// `2 max(0, wo·h) D(h)/(wo_z + |S wo|)` is defined there).
const VIEW_ANGLES: [f32; 4] = [0.0, 45.0, 80.0, 90.0];

fn protocol(seed: u64) -> Chi2Test {
    Chi2Test {
        seed,
        tests: PASSING_TESTS,
        // 2 × 2 sub-cells: the densities have kinks (max(0, wo·h), the bounded cap's rim)
        // that cross the cells.
        subdivisions: 2,
        ..Chi2Test::default()
    }
}

/// As `protocol`, with 8 × 8 sub-cells, where the support ends inside the lobe (the bounded
/// cap's rim; `wo·h = 0` at grazing view) and cuts cells: with fewer, a sample can land in a
/// sliver of a cell that no quadrature node sees, which the harness counts as a sample where
/// the pdf is 0.
fn rim_protocol(seed: u64) -> Chi2Test {
    Chi2Test {
        subdivisions: 8,
        ..protocol(seed)
    }
}

fn uniform_2d(rng: &mut Pcg32) -> Vec2 {
    Vec2::new(rng.next_f32(), rng.next_f32())
}

/// The unit direction at `theta_degrees` from +z, at azimuth 30° (so anisotropy matters).
fn view(theta_degrees: f32) -> Vec3 {
    let theta = theta_degrees.to_radians();
    let phi = 30f32.to_radians();
    let z = if theta_degrees == 90.0 {
        0.0
    } else {
        theta.cos()
    };
    Vec3::new(theta.sin() * phi.cos(), theta.sin() * phi.sin(), z)
}

/// The hemisphere around the normal at the lobe scale of GGX normals, `tan(θ/2) ≈ α/2`.
fn normal_lobe(ggx: &Ggx) -> Lobe {
    let alpha = (ggx.alpha_x() * ggx.alpha_y()).sqrt();
    Lobe::cap(Vec3::Z, 2.0 * (0.5 * alpha).atan(), FRAC_PI_2, 51, 101).unwrap()
}

/// The lobe of reflected directions: around the mirror direction, `tan(θ/2) ≈ α`.
fn reflection_lobe(ggx: &Ggx, wo: Vec3) -> Lobe {
    let alpha = (ggx.alpha_x() * ggx.alpha_y()).sqrt();
    let mirror = Vec3::new(-wo.x, -wo.y, wo.z);
    Lobe::new(mirror, 2.0 * alpha.min(1.0).atan(), 51, 101).unwrap()
}

#[test]
fn visible_normals_follow_pdf_visible_normal_from_alpha_0_01_to_1_and_normal_to_grazing() {
    let mut seed = 100;
    for &(ax, ay) in &ROUGHNESSES {
        let ggx = Ggx::new(ax, ay).unwrap();
        for &theta in &VIEW_ANGLES {
            let wo = view(theta);
            seed += 1;
            let what = format!("VNDF α = ({ax}, {ay}), θ_o = {theta}°");
            let report = if theta < 90.0 {
                let protocol = if theta >= 80.0 {
                    rim_protocol
                } else {
                    protocol
                };
                protocol(seed).run(
                    &normal_lobe(&ggx),
                    |rng| ggx.sample_visible_normal(wo, uniform_2d(rng)),
                    |h| ggx.pdf_visible_normal(wo, h),
                )
            } else {
                // At the horizon the kink wo·h = 0 is a great circle through the normal, i.e.
                // the meridians φ_o ± 90° = 120°, 300°, which 102 angular bins make cell
                // boundaries (34 and 85 bins of 360°/102); and the tail toward the horizon
                // carries most of the mass, so the lobe is 5× wider than α.
                let alpha = (ax * ay).sqrt();
                let width = 2.0 * (2.5 * alpha).min(1.0).atan();
                let lobe = Lobe::cap(Vec3::Z, width, FRAC_PI_2, 51, 102).unwrap();
                rim_protocol(seed).run(
                    &lobe,
                    |rng| ggx.sample_visible_normal(wo, uniform_2d(rng)),
                    |h| ggx.pdf_visible_normal(wo, h),
                )
            };
            assert_chi2_passes(&report, &what);
        }
    }
}

/// `wi = 2 (wo·h) h − wo`.
fn reflect(wo: Vec3, h: Vec3) -> Vec3 {
    (h * (2.0 * wo.dot(h)) - wo).normalize()
}

#[test]
fn bounded_reflections_follow_pdf_reflection_bounded_on_the_whole_sphere() {
    let mut seed = 200;
    for &(ax, ay) in &[(0.05, 0.05), (0.3, 0.3), (1.0, 1.0), (0.05, 0.5)] {
        let ggx = Ggx::new(ax, ay).unwrap();
        for &theta in &[0.0, 60.0, 85.0] {
            let wo = view(theta);
            seed += 1;
            let report = rim_protocol(seed).run(
                &reflection_lobe(&ggx, wo),
                |rng| reflect(wo, ggx.sample_visible_normal_bounded(wo, uniform_2d(rng))),
                |wi| ggx.pdf_reflection_bounded(wo, wi),
            );
            assert_chi2_passes(
                &report,
                &format!("bounded α = ({ax}, {ay}), θ_o = {theta}°"),
            );
        }
    }
}

// ---- Wrong densities: each must be rejected. ----

#[test]
fn visible_normals_tested_against_the_plain_ndf_density_are_rejected() {
    // D(h) cos θ_h is the density of sampling D itself (Walter et al. 2007), the visible
    // normals' only from wo = +z; at θ_o = 60° it is wrong though still normalised.
    let ggx = Ggx::new(0.5, 0.5).unwrap();
    let wo = view(60.0);
    let report = protocol(300).run(
        &normal_lobe(&ggx),
        |rng| ggx.sample_visible_normal(wo, uniform_2d(rng)),
        |h: Vec3| ggx.d(h) * h.z.max(0.0),
    );
    match report.verdict {
        Err(Chi2Failure::Rejected { outcome, .. }) => {
            assert!(outcome.p_value < 1e-12, "{outcome:?}")
        }
        other => panic!("the NDF density was not rejected: {other:?}"),
    }
}

#[test]
fn bounded_reflections_tested_against_the_unbounded_reflected_density_are_rejected() {
    let ggx = Ggx::new(0.3, 0.3).unwrap();
    let wo = view(85.0);
    let unbounded = |wi: Vec3| {
        let h = (wo + wi).normalize();
        let cos = wo.dot(h);
        if cos <= 0.0 {
            0.0
        } else {
            ggx.pdf_visible_normal(wo, h) / (4.0 * cos)
        }
    };
    let report = protocol(301).run(
        &reflection_lobe(&ggx, wo),
        |rng| reflect(wo, ggx.sample_visible_normal_bounded(wo, uniform_2d(rng))),
        unbounded,
    );
    assert!(
        matches!(report.verdict, Err(Chi2Failure::Rejected { .. })),
        "{:?}",
        report.verdict
    );
}

#[test]
fn the_bounded_formula_without_its_cap_test_is_not_a_density_below_the_horizon() {
    // Eto & Tokuyoshi's listing returns D/(2(k wo_z + |S wo|)) for every wi; below the
    // horizon that counts directions the bounded cap never produces, so it integrates to
    // more than one.
    let ggx = Ggx::new(0.3, 0.3).unwrap();
    let wo = view(85.0);
    let stretched = Vec3::new(0.3 * wo.x, 0.3 * wo.y, wo.z).length();
    let a = 0.3f32;
    let s = 1.0 + (wo.x * wo.x + wo.y * wo.y).sqrt();
    let k = (1.0 - a * a) * s * s / (s * s + a * a * wo.z * wo.z);
    let listing = |wi: Vec3| {
        let h = (wo + wi).normalize();
        if wo.dot(h) <= 0.0 {
            0.0
        } else {
            ggx.d(h) / (2.0 * (k * wo.z + stretched))
        }
    };
    let report = protocol(302).run(
        &reflection_lobe(&ggx, wo),
        |rng| reflect(wo, ggx.sample_visible_normal_bounded(wo, uniform_2d(rng))),
        listing,
    );
    match report.verdict {
        Err(Chi2Failure::PdfNotNormalized { integral }) => assert!(integral > 1.01, "{integral}"),
        other => panic!("expected PdfNotNormalized, got {other:?}"),
    }
}
