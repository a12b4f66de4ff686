//! `Phong::new` for any reflectances and exponent (Err, never a panic, for bad ones), then
//! `sample` / `pdf` / `eval` for any wo, n, u_select, u and every selection strategy: a
//! returned sample has a unit wi above the surface, a finite positive pdf that `pdf()`
//! reproduces bit for bit (reflectance strategies), and value = `eval()`.
#![no_main]

use arbitrary::{Result, Unstructured};
use glam::Vec3;
use libfuzzer_sys::fuzz_target;
use vzorek::Error;
use vzorek::brdf::{Phong, Selection};
use vzorek_fuzz::{any_direction, any_f32, any_vec2, assert_unit_length};

const STRATEGIES: [Selection; 3] = [
    Selection::Reflectance,
    Selection::ReflectanceWithAbsorption,
    Selection::Value,
];

fuzz_target!(|data: &[u8]| {
    let _ = run(&mut Unstructured::new(data));
});

/// A reflectance channel: mostly in [0, 1] (with the ends exact), sometimes anything.
fn any_channel(u: &mut Unstructured) -> Result<f32> {
    Ok(match u.int_in_range(0u8..=5)? {
        0 => any_f32(u)?,
        1 => [0.0, 1.0, 0.5, -0.0][u.choose_index(4)?],
        _ => vzorek::fixed::to_f32(u.arbitrary()?),
    })
}

fn any_color(u: &mut Unstructured) -> Result<Vec3> {
    Ok(Vec3::new(any_channel(u)?, any_channel(u)?, any_channel(u)?))
}

fn run(u: &mut Unstructured) -> Result<()> {
    let (diffuse, specular) = (any_color(u)?, any_color(u)?);
    let exponent = match u.int_in_range(0u8..=3)? {
        0 => any_f32(u)?,
        1 => [0.0, 1.0, 10.0, 1.0e3, 1.0e6, 1.0e7][u.choose_index(6)?],
        _ => libm::exp2f(vzorek::fixed::to_f32(u.arbitrary()?) * 23.0) - 1.0,
    };
    let in_unit = |c: Vec3| c.to_array().iter().all(|v| (0.0..=1.0).contains(v));
    let conserves = (0..3).all(|k| diffuse[k] + specular[k] <= 1.0);
    let exponent_ok = (0.0..=1.0e7).contains(&exponent);
    let valid = in_unit(diffuse) && in_unit(specular) && conserves && exponent_ok;
    let phong = match Phong::new(diffuse, specular, exponent) {
        Ok(p) => {
            assert!(
                valid,
                "Phong::new({diffuse}, {specular}, {exponent}) accepted"
            );
            p
        }
        Err(error) => {
            assert!(
                !valid,
                "Phong::new({diffuse}, {specular}, {exponent}): {error:?}"
            );
            let first_check = match error {
                Error::OutOfRange {
                    what: "diffuse" | "specular",
                    ..
                } => !(in_unit(diffuse) && in_unit(specular)),
                Error::EnergyNotConserved { .. } => {
                    in_unit(diffuse) && in_unit(specular) && !conserves
                }
                Error::NonFinite { .. } | Error::Negative { .. } | Error::OutOfRange { .. } => {
                    in_unit(diffuse) && in_unit(specular) && conserves && !exponent_ok
                }
                _ => false,
            };
            assert!(
                first_check,
                "{error:?} for ({diffuse}, {specular}, {exponent})"
            );
            return Ok(());
        }
    };

    for _ in 0..u.int_in_range(1..=4)? {
        let (wo, n) = (any_direction(u)?, normal(u)?);
        let (u_select, uv) = (any_f32(u)?, any_vec2(u)?);
        let input = (wo, n, u_select, uv, diffuse, specular, exponent);
        for selection in STRATEGIES {
            let value = phong.eval(wo, any_direction(u)?, n);
            assert!(
                value.is_finite() && value.min_element() >= 0.0,
                "eval = {value}"
            );
            let density = phong.pdf(wo, any_direction(u)?, n, selection);
            assert!(density.is_finite() && density >= 0.0, "pdf = {density}");

            let Some(s) = phong.sample(wo, n, u_select, uv, selection) else {
                continue;
            };
            assert_unit_length(s.wi, 1.0e-5, "wi", &(input, selection));
            assert!(s.cos_theta > 0.0, "{s:?} for {input:?}, {selection:?}");
            // cos θ = wi · n̂, where n̂ can be computed plainly. (For |n|² below
            // f32::MIN_POSITIVE glam's normalisation loses precision and the library's cos θ
            // is off by ~1e-4: not checked there.)
            if (f32::MIN_POSITIVE..f32::MAX).contains(&n.length_squared()) {
                let unit_n = n.normalize();
                assert!(
                    (s.wi.dot(unit_n) - s.cos_theta).abs() <= 1.0e-5,
                    "{s:?} for {input:?}"
                );
            }
            assert!(
                s.pdf.is_finite() && s.pdf > 0.0,
                "{s:?} for {input:?}, {selection:?}"
            );
            assert!(
                s.value.is_finite() && s.value.min_element() >= 0.0,
                "{s:?} for {input:?}"
            );
            // (tests/regressions.rs, phong_sample_weight_is_finite_for_a_tiny_specular_
            // reflectance: found here, fixed in ce40115.)
            assert!(s.weight().is_finite(), "{s:?} for {input:?}, {selection:?}");
            let eval = phong.eval(wo, s.wi, n);
            assert!(
                (eval - s.value).abs().max_element() <= 1.0e-5 * eval.max_element().max(1.0),
                "value {} but eval {eval}, {input:?} {selection:?}",
                s.value
            );
            if selection != Selection::Value {
                let again = phong.pdf(wo, s.wi, n, selection);
                assert_eq!(
                    again, s.pdf,
                    "pdf() of the sampled wi, {input:?} {selection:?}"
                );
            }
        }
    }
    Ok(())
}

/// A shading normal: usually unit length (within the tolerance a renderer's interpolation
/// leaves), sometimes any vector.
fn normal(u: &mut Unstructured) -> Result<Vec3> {
    let n = any_direction(u)?;
    Ok(match u.int_in_range(0u8..=3)? {
        0 => n,
        1 => n.normalize_or(Vec3::Z) * (1.0 + (vzorek::fixed::to_f32(u.arbitrary()?) - 0.5) * 1e-3),
        _ => n.normalize_or(Vec3::Z),
    })
}
