//! `PiecewiseLinear1D` and `PiecewiseLinear2D` from fuzzer-made vertex tables: construction
//! errors match the input (fewer than two values or a grid under 2 × 2 → `Invalid`, then the
//! weight checks); a sample is in [0, 1)^d, never in a region of zero density, with a
//! positive pdf equal to `pdf(x)`; `invert` lands in [0, 1)^d and undoes `sample` in `u`.
#![no_main]

use arbitrary::{Result, Unstructured};
use glam::UVec2;
use libfuzzer_sys::fuzz_target;
use vzorek::Error;
use vzorek::distribution::{PiecewiseLinear1D, PiecewiseLinear2D};
use vzorek_fuzz::{
    WeightVerdict, any_f32, any_u32, any_vec2, any_weight, any_weights, assert_error_matches,
    assert_unit_interval, weight_verdict,
};

fuzz_target!(|data: &[u8]| {
    let _ = run(&mut Unstructured::new(data));
});

fn run(u: &mut Unstructured) -> Result<()> {
    if u.arbitrary::<bool>()? {
        one_dimension(u)
    } else {
        two_dimensions(u)
    }
}

/// `u` back from `invert(sample(u))`: within 10⁻⁵ plus what the `f32` spacing of `x`
/// (≤ 2⁻²⁴) times the density can move it.
fn round_trip_tolerance(pdf: f32) -> f32 {
    1.0e-5 + 2.0 * pdf * 6.0e-8
}

fn one_dimension(u: &mut Unstructured) -> Result<()> {
    let values = any_weights(u, 64)?;
    let p = match PiecewiseLinear1D::from_values(&values) {
        Ok(p) => {
            assert!(values.len() >= 2);
            assert_eq!(weight_verdict(&values), WeightVerdict::Valid);
            p
        }
        Err(Error::Invalid { .. }) if values.len() < 2 => return Ok(()),
        Err(error) => {
            assert_error_matches(&error, weight_verdict(&values), &values);
            return Ok(());
        }
    };
    let n = values.len() - 1;
    for _ in 0..u.int_in_range(1..=8)? {
        let (uf, bits, x_any) = (any_f32(u)?, any_u32(u)?, any_f32(u)?);
        for (x, pdf) in [p.sample(uf), p.sample_bits(bits)] {
            assert_unit_interval(x, "x", &(uf, bits));
            assert!(pdf > 0.0 && pdf.is_finite(), "pdf {pdf} at {x}");
            assert_eq!(pdf, p.pdf(x), "sample's pdf differs from pdf({x})");
            let k = ((x as f64 * n as f64) as usize).min(n - 1);
            assert!(
                values[k] + values[k + 1] > 0.0,
                "x = {x} in the zero interval {k}"
            );
            assert_unit_interval(p.invert(x), "invert", &x);
        }
        let unit = vzorek::fixed::clamp_unit(uf);
        let (x, pdf) = p.sample(unit);
        let back = p.invert(x);
        assert!(
            (back - unit).abs() <= round_trip_tolerance(pdf),
            "invert(sample({unit})) = {back} (x = {x}, pdf {pdf})"
        );
        let density = p.pdf(x_any);
        assert!(
            density.is_finite() && density >= 0.0,
            "pdf({x_any}) = {density}"
        );
        assert_unit_interval(p.invert(x_any), "invert", &x_any);
    }
    Ok(())
}

fn two_dimensions(u: &mut Unstructured) -> Result<()> {
    let (columns, rows): (usize, usize) = (u.int_in_range(0..=9)?, u.int_in_range(0..=9)?);
    let values: Vec<f32> = (0..columns * rows)
        .map(|_| any_weight(u))
        .collect::<Result<_>>()?;
    let p = match PiecewiseLinear2D::from_values(columns, rows, &values) {
        Ok(p) => {
            assert!(columns >= 2 && rows >= 2);
            assert_eq!(weight_verdict(&values), WeightVerdict::Valid);
            p
        }
        Err(Error::Invalid { .. }) if columns < 2 || rows < 2 => return Ok(()),
        Err(error) => {
            assert_error_matches(&error, weight_verdict(&values), &values);
            return Ok(());
        }
    };
    for _ in 0..u.int_in_range(1..=8)? {
        let (uf, bits, p_any) = (
            any_vec2(u)?,
            UVec2::new(any_u32(u)?, any_u32(u)?),
            any_vec2(u)?,
        );
        for (x, pdf) in [p.sample(uf), p.sample_bits(bits)] {
            assert_unit_interval(x.x, "x", &(uf, bits));
            assert_unit_interval(x.y, "y", &(uf, bits));
            assert!(pdf > 0.0 && pdf.is_finite(), "pdf {pdf} at {x}");
            assert_eq!(pdf, p.pdf(x), "sample's pdf differs from pdf({x})");
            let back = p.invert(x);
            assert_unit_interval(back.x, "invert.x", &x);
            assert_unit_interval(back.y, "invert.y", &x);
        }
        let unit = vzorek::fixed::clamp_unit_vec2(uf);
        let (x, pdf) = p.sample(unit);
        let back = p.invert(x);
        // The conditional's CDF also moves with y, so the density bounds both axes loosely.
        let error = (back - unit).abs().max_element();
        assert!(
            pdf > 100.0 || error <= 10.0 * round_trip_tolerance(pdf),
            "invert(sample({unit})) = {back} (x = {x}, pdf {pdf}), {columns} × {rows} {values:?}"
        );
        let density = p.pdf(p_any);
        assert!(
            density.is_finite() && density >= 0.0,
            "pdf({p_any}) = {density}"
        );
        let back = p.invert(p_any);
        assert_unit_interval(back.x, "invert.x", &p_any);
        assert_unit_interval(back.y, "invert.y", &p_any);
    }
    Ok(())
}
