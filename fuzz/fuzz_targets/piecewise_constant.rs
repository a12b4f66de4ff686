//! `PiecewiseConstant1D` and `PiecewiseConstant2D` from fuzzer-made tables: the sample is in
//! [0, 1)^d with a positive pdf equal to `pdf(x)`, and `invert` is its inverse (1e-6 in x).
#![no_main]

use arbitrary::{Result, Unstructured};
use glam::{UVec2, Vec2};
use libfuzzer_sys::fuzz_target;
use vzorek::distribution::{PiecewiseConstant1D, PiecewiseConstant2D};
use vzorek_fuzz::{
    WeightVerdict, any_f32, any_u32, any_vec2, any_weight, any_weights, assert_error_matches,
    assert_unit_interval, weight_verdict,
};

/// The documented round-trip tolerance of the piecewise-constant inverses, in x.
const TOLERANCE: f32 = 1.0e-6;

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

fn one_dimension(u: &mut Unstructured) -> Result<()> {
    let values = any_weights(u, 64)?;
    let p = match PiecewiseConstant1D::from_values(&values) {
        Ok(p) => {
            assert_eq!(weight_verdict(&values), WeightVerdict::Valid);
            p
        }
        Err(error) => {
            assert_error_matches(&error, weight_verdict(&values), &values);
            return Ok(());
        }
    };
    let n = values.len();
    for _ in 0..u.int_in_range(1..=8)? {
        let (uf, bits, x_any) = (any_f32(u)?, any_u32(u)?, any_f32(u)?);
        for (x, pdf) in [p.sample(uf), p.sample_bits(bits)] {
            assert_unit_interval(x, "x", &(uf, bits));
            assert!(pdf > 0.0 && pdf.is_finite(), "pdf {pdf} at {x}");
            assert_eq!(pdf, p.pdf(x), "sample's pdf differs from pdf({x})");
            let bin = ((x as f64 * n as f64) as usize).min(n - 1);
            assert!(values[bin] > 0.0, "x = {x} in the zero bin {bin}");
            // x → u → x.
            let back = p.invert(x);
            assert_unit_interval(back, "invert", &x);
            let (again, _) = p.sample_bits(p.invert_bits(x));
            let width = p.bins().pmf_bits(bin) as f32;
            // A bin of w code points resolves x to (1/n)/w.
            let tolerance = TOLERANCE + 2.0 / (n as f32 * width);
            assert!(
                (again - x).abs() <= tolerance,
                "sample(invert({x})) = {again}"
            );
        }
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
    let (columns, rows): (usize, usize) = (u.int_in_range(1..=10)?, u.int_in_range(1..=10)?);
    let values: Vec<f32> = (0..columns * rows)
        .map(|_| any_weight(u))
        .collect::<Result<_>>()?;
    let p = match PiecewiseConstant2D::from_values(columns, rows, &values) {
        Ok(p) => {
            assert_eq!(weight_verdict(&values), WeightVerdict::Valid);
            p
        }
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
            let column = ((x.x as f64 * columns as f64) as usize).min(columns - 1);
            let row = ((x.y as f64 * rows as f64) as usize).min(rows - 1);
            assert!(values[row * columns + column] > 0.0, "{x} in a zero cell");
            let back = p.invert(x);
            assert_unit_interval(back.x, "invert.x", &x);
            assert_unit_interval(back.y, "invert.y", &x);
            let (again, _) = p.sample(back);
            let (p_row, p_column) = p.cells().pmf_bits(column, row);
            // An f32 u resolves 2⁻²⁴ = 2⁸ code points, and a bin of w code points spans
            // 1/n in x: x is reproduced to about (2⁸ + 2) / (n·w), plus the tolerance.
            let resolution = |n: usize, width: u64| TOLERANCE + 260.0 / (n as f32 * width as f32);
            let tolerance = Vec2::new(resolution(columns, p_column), resolution(rows, p_row));
            let error = (again - x).abs();
            // A cell narrower than the f32 spacing of u (2⁸ code points) holds no f32 u at
            // all (documented): then the round trip lands in a neighbour, in x as in y.
            let resolvable = p_row >= 1 << 9 && p_column >= 1 << 9;
            assert!(
                !resolvable || (error.x <= tolerance.x && error.y <= tolerance.y),
                "sample(invert({x})) = {again} (u = {back}), tolerance {tolerance}, \
                 {columns} × {rows} values {values:?}"
            );
        }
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
