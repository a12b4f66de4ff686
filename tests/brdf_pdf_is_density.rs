//! Issue #22: under `Selection::Value` a `BrdfSample`'s `pdf` is a reciprocal contribution
//! weight, not the density of `wi`, and MIS with it is biased. The sample says so
//! (`pdf_is_density`, `density() == None`), and MIS done the documented way (the bound BRDF's
//! `pdf(wi, selection)` in both weights, the sample's `pdf` only as its contribution weight)
//! equals the unbiased answer; so does MIS with `density()` under the reflectance strategies.
//!
//! The integral: `I = ∫_cap f_r(ω_o, ω) cos θ dω`, the light reflected from a uniform spherical
//! cap of radiance 1 (half-angle 15°, 10° off the mirror direction, wholly above the horizon),
//! for a grey Phong material (ρ_d = 0.3, ρ_s = 0.6, n = 20, θ_o = 30°). Its reference is a
//! 1 000 × 1 000 midpoint quadrature over the cap in f64 (smooth integrand; its error is far
//! below the tests' tolerance). Each estimate is one-sample MIS of BRDF sampling and uniform
//! cap sampling with the power heuristic, `SAMPLES = 400 000` estimates, fixed seeds.
//!
//! Statistics: the mean must lie within `Z` standard errors of `I` (plus 1e-6 for f32
//! rounding), `Z` = the two-sided normal quantile of the Šidák-corrected family-wise level
//! 1 % over the test's comparisons, at least 3. The negative control (MIS with `Value`'s
//! `pdf`, what a PBRT or Mitsuba user would write) must land outside `Z` standard errors:
//! it is measured biased here, which is why the flag exists.

use core::f32::consts::TAU;

use glam::{Vec2, Vec3};
use vzorek::brdf::{Phong, PhongAt, Selection};
#[path = "support/quantile.rs"]
mod quantile;
use quantile::two_sided_z;
use vzorek::chi2::sidak_alpha;
use vzorek::estimate::power_heuristic;
use vzorek::frame::Frame;
use vzorek::rng::Pcg32;
use vzorek::warp::sample_uniform_cone;

const SAMPLES: usize = 400_000;
const CAP_HALF_ANGLE_DEGREES: f32 = 15.0;

struct Setup {
    at: PhongAt,
    cap: Frame,
    cos_max: f32,
}

fn setup() -> Setup {
    let phong = Phong::new(Vec3::splat(0.3), Vec3::splat(0.6), 20.0).unwrap();
    let theta_o = 30f32.to_radians();
    let wo = Vec3::new(theta_o.sin(), 0.0, theta_o.cos());
    let at = phong.at(wo, Vec3::Z).unwrap();
    // The mirror direction is at −30° in the xz-plane; the cap's axis 10° further out.
    let axis_angle = -40f32.to_radians();
    let axis = Vec3::new(axis_angle.sin(), 0.0, axis_angle.cos());
    Setup {
        at,
        cap: Frame::from_normal(axis),
        cos_max: CAP_HALF_ANGLE_DEGREES.to_radians().cos(),
    }
}

impl Setup {
    fn in_cap(&self, w: Vec3) -> bool {
        w.dot(self.cap.z) >= self.cos_max
    }

    fn light_pdf(&self, w: Vec3) -> f32 {
        if self.in_cap(w) {
            1.0 / (TAU * (1.0 - self.cos_max))
        } else {
            0.0
        }
    }

    /// `∫_cap f cos dω` by the midpoint rule in the cap's (α, φ), in f64.
    fn reference(&self) -> f64 {
        let (na, nphi) = (1000, 1000);
        let alpha_max = (self.cos_max as f64).acos();
        let (da, dphi) = (alpha_max / na as f64, std::f64::consts::TAU / nphi as f64);
        let mut sum = 0.0;
        for i in 0..na {
            let alpha = (i as f64 + 0.5) * da;
            for j in 0..nphi {
                let phi = (j as f64 + 0.5) * dphi;
                let local = Vec3::new(
                    (alpha.sin() * phi.cos()) as f32,
                    (alpha.sin() * phi.sin()) as f32,
                    alpha.cos() as f32,
                );
                let w = self.cap.to_world(local);
                let f = self.at.eval(w).x as f64;
                sum += f * w.z.max(0.0) as f64 * alpha.sin() * da * dphi;
            }
        }
        sum
    }

    /// One MIS estimate. `brdf_weight_pdf` is the BRDF density the BRDF-side MIS weight is
    /// computed from (given the sample's `pdf` and `wi`); the light side always uses
    /// `at.pdf(wi, selection)`.
    fn mis(
        &self,
        rng: &mut Pcg32,
        selection: Selection,
        brdf_weight_pdf: impl Fn(&vzorek::brdf::BrdfSample) -> f32,
    ) -> f64 {
        let mut estimate = 0.0f64;
        let (u_select, u) = (rng.next_f32(), Vec2::new(rng.next_f32(), rng.next_f32()));
        if let Some(s) = self.at.sample(u_select, u, selection)
            && self.in_cap(s.wi)
        {
            let weight = power_heuristic(brdf_weight_pdf(&s), self.light_pdf(s.wi));
            estimate += (s.weight().x * weight) as f64;
        }
        let u = Vec2::new(rng.next_f32(), rng.next_f32());
        let w = self.cap.to_world(sample_uniform_cone(u, self.cos_max));
        let p_light = self.light_pdf(w);
        if p_light > 0.0 && w.z > 0.0 {
            let weight = power_heuristic(p_light, self.at.pdf(w, selection));
            estimate += (self.at.eval(w).x * w.z * weight / p_light) as f64;
        }
        estimate
    }
}

fn mean_and_standard_error(seed: u64, mut estimate: impl FnMut(&mut Pcg32) -> f64) -> (f64, f64) {
    let mut rng = Pcg32::new(seed, 0x1d);
    let (mut sum, mut sum_sq) = (0.0, 0.0);
    for _ in 0..SAMPLES {
        let x = estimate(&mut rng);
        assert!(x.is_finite() && x >= 0.0, "estimate {x}");
        sum += x;
        sum_sq += x * x;
    }
    let n = SAMPLES as f64;
    let mean = sum / n;
    (
        mean,
        ((sum_sq / n - mean * mean).max(0.0) / (n - 1.0)).sqrt(),
    )
}

/// Comparisons in this file: 3 unbiased estimators and 1 negative control.
const COMPARISONS: usize = 4;

fn z_critical() -> f64 {
    two_sided_z(sidak_alpha(0.01, COMPARISONS)).max(3.0)
}

#[test]
fn value_samples_say_their_pdf_is_not_a_density() {
    let s = setup();
    let mut rng = Pcg32::new(7, 7);
    let mut seen = 0;
    for _ in 0..10_000 {
        let (u_select, u) = (rng.next_f32(), Vec2::new(rng.next_f32(), rng.next_f32()));
        for selection in [Selection::Reflectance, Selection::ReflectanceWithAbsorption] {
            if let Some(b) = s.at.sample(u_select, u, selection) {
                assert!(b.pdf_is_density);
                assert_eq!(b.density(), Some(s.at.pdf(b.wi, selection)));
            }
        }
        if let Some(b) = s.at.sample(u_select, u, Selection::Value) {
            assert!(!b.pdf_is_density);
            assert_eq!(b.density(), None, "MIS with Value's pdf must be refused");
            seen += 1;
        }
    }
    assert!(seen > 9_000, "{seen}");
}

#[test]
fn mis_the_documented_way_equals_the_reference() {
    let s = setup();
    let reference = s.reference();
    let z = z_critical();
    for (seed, selection) in [
        (1, Selection::Reflectance),
        (2, Selection::ReflectanceWithAbsorption),
        (3, Selection::Value),
    ] {
        let (mean, se) = mean_and_standard_error(seed, |rng| {
            s.mis(rng, selection, |b| {
                b.density().unwrap_or_else(|| s.at.pdf(b.wi, selection))
            })
        });
        eprintln!("{selection:?}: {mean:.6} ± {se:.6}, reference {reference:.6}");
        assert!(
            (mean - reference).abs() <= z * se + 1e-6,
            "{selection:?}: mean {mean} ± {se}, reference {reference} ({:.1} SE, limit {z:.2})",
            (mean - reference) / se
        );
    }
}

/// Negative control: MIS with the `Value` sample's own `pdf` in its weight is biased by more
/// than the test can miss, so the flag is needed.
#[test]
fn mis_with_the_value_samples_pdf_is_biased() {
    let s = setup();
    let reference = s.reference();
    let z = z_critical();
    let (mean, se) = mean_and_standard_error(4, |rng| s.mis(rng, Selection::Value, |b| b.pdf));
    eprintln!("Value with the sample's pdf: {mean:.6} ± {se:.6}, reference {reference:.6}");
    assert!(
        (mean - reference).abs() > z * se + 1e-6,
        "mean {mean} ± {se} is within {z:.2} SE of {reference}: the control found no bias"
    );
}
