//! Every distribution's `from_table` over arbitrary `&[u32]` tables: raw fuzzer words, and
//! valid tables (built from fuzzer weights) with a few words overwritten. A table is either
//! an `Error` or a distribution whose every sample lies in a bin it gives positive
//! probability, with a finite positive density inside the domain, and the bins' code points
//! tiling [0, 2³²) exactly; never a panic.
#![no_main]

use arbitrary::{Result, Unstructured};
use glam::{UVec2, Vec2};
use libfuzzer_sys::fuzz_target;
use vzorek::distribution::{
    Discrete1D, Discrete2D, EnvMap, PiecewiseConstant1D, PiecewiseLinear1D, PiecewiseLinear2D,
};
use vzorek_fuzz::{any_u32, any_weights, assert_positive_density, assert_unit_interval};

fuzz_target!(|data: &[u8]| {
    let _ = run(&mut Unstructured::new(data));
});

/// The words of a table: either raw, or built from weights and then corrupted in a few words.
fn table(u: &mut Unstructured, build: impl Fn(&[f32]) -> Option<Vec<u32>>) -> Result<Vec<u32>> {
    let mut words = if u.ratio(1, 3)? {
        let len = u.int_in_range(0..=200)?;
        (0..len).map(|_| any_u32(u)).collect::<Result<Vec<u32>>>()?
    } else {
        let weights = any_weights(u, 48)?;
        match build(&weights) {
            Some(words) => words,
            None => return Ok(Vec::new()),
        }
    };
    for _ in 0..u.int_in_range(0..=3)? {
        if words.is_empty() {
            break;
        }
        let at = u.choose_index(words.len())?;
        words[at] = match u.int_in_range(0..=3)? {
            0 => words[at] ^ (1 << u.int_in_range(0..=31)?),
            1 => words[at].wrapping_add(1),
            2 => words[at].wrapping_sub(1),
            _ => any_u32(u)?,
        };
    }
    Ok(words)
}

fn run(u: &mut Unstructured) -> Result<()> {
    match u.int_in_range(0..=5)? {
        0 => discrete_1d(u),
        1 => discrete_2d(u),
        2 => envmap(u),
        3 => piecewise_constant(u),
        4 => piecewise_linear(u),
        _ => piecewise_linear_2d(u),
    }
}

fn discrete_1d(u: &mut Unstructured) -> Result<()> {
    let words = table(u, |w| {
        Discrete1D::from_weights(w).ok().map(|d| d.table().to_vec())
    })?;
    let Ok(d) = Discrete1D::from_table(&words[..]) else {
        return Ok(());
    };
    assert_eq!(d.table(), &words[..]);
    // The bins tile [0, 2³²): each starts where the previous ended.
    let mut end = 0u64;
    for i in 0..d.len() {
        let width = d.pmf_bits(i);
        assert_eq!(d.cdf_bits(i), end + width, "bin {i} of {words:?}");
        end += width;
    }
    assert_eq!(end, 1 << 32, "{words:?}");
    for _ in 0..u.int_in_range(1..=16)? {
        let bits = any_u32(u)?;
        let s = d.sample_bits(bits);
        let start = d.cdf_bits(s.index) - d.pmf_bits(s.index);
        assert!(
            d.pmf_bits(s.index) > 0 && start <= bits as u64 && (bits as u64) < d.cdf_bits(s.index),
            "u {bits:#x} gave bin {} of {words:?}",
            s.index
        );
        assert_eq!(d.sample_index_bits(bits), s.index);
        assert_unit_interval(s.reused, "reused", &bits);
        assert_eq!(d.sample_bits(d.invert_bits(s.index, 0)).index, s.index);
    }
    Ok(())
}

/// A grid shape of at most 6 × 6.
fn shape(u: &mut Unstructured) -> Result<(usize, usize)> {
    Ok((u.int_in_range(1..=6)?, u.int_in_range(1..=6)?))
}

fn discrete_2d(u: &mut Unstructured) -> Result<()> {
    let (columns, rows) = shape(u)?;
    let words = table(u, |w| {
        let w: Vec<f32> = w.iter().copied().cycle().take(columns * rows).collect();
        Discrete2D::from_weights(columns, rows, &w)
            .ok()
            .map(|d| d.table().to_vec())
    })?;
    let Ok(d) = Discrete2D::from_table(columns, rows, &words[..]) else {
        return Ok(());
    };
    let mut total = 0.0f64;
    for row in 0..rows {
        for column in 0..columns {
            total += d.pmf(column, row) as f64;
        }
    }
    assert!((total - 1.0).abs() < 1e-5, "pmf sums to {total}: {words:?}");
    for _ in 0..u.int_in_range(1..=16)? {
        let bits = UVec2::new(any_u32(u)?, any_u32(u)?);
        let s = d.sample_bits(bits);
        assert!(s.column < columns && s.row < rows);
        assert!(
            s.pmf > 0.0 && s.pmf == d.pmf(s.column, s.row),
            "{bits} in {words:?}"
        );
        assert_eq!(
            d.sample_index_bits(bits),
            UVec2::new(s.column as u32, s.row as u32)
        );
        let r = d.sample_reusing_bits(bits.x);
        assert!(r.pmf > 0.0, "{bits} in {words:?}");
    }
    Ok(())
}

fn envmap(u: &mut Unstructured) -> Result<()> {
    let (width, height) = shape(u)?;
    let words = table(u, |w| {
        let w: Vec<f32> = w.iter().copied().cycle().take(width * height).collect();
        EnvMap::from_luminance(width, height, &w)
            .ok()
            .map(|e| e.table().to_vec())
    })?;
    let Ok(env) = EnvMap::from_table(width, height, &words[..]) else {
        return Ok(());
    };
    for _ in 0..u.int_in_range(1..=8)? {
        let bits = UVec2::new(any_u32(u)?, any_u32(u)?);
        let s = env.sample_bits(bits);
        assert!((s.direction.length() - 1.0).abs() < 1e-5, "{s:?}");
        assert_positive_density(s.pdf, "envmap pdf", &s);
        assert_eq!(env.pdf(s.direction), s.pdf, "{s:?} in {words:?}");
    }
    Ok(())
}

fn piecewise_constant(u: &mut Unstructured) -> Result<()> {
    let words = table(u, |w| {
        PiecewiseConstant1D::from_values(w)
            .ok()
            .map(|p| p.table().to_vec())
    })?;
    let Ok(p) = PiecewiseConstant1D::from_table(&words[..]) else {
        return Ok(());
    };
    for _ in 0..u.int_in_range(1..=16)? {
        let bits = any_u32(u)?;
        let (x, pdf) = p.sample_bits(bits);
        assert_unit_interval(x, "x", &bits);
        assert_positive_density(pdf, "pdf", &bits);
        assert_eq!(p.pdf(x), pdf, "x {x} in {words:?}");
    }
    Ok(())
}

fn piecewise_linear(u: &mut Unstructured) -> Result<()> {
    let words = table(u, |w| {
        PiecewiseLinear1D::from_values(w)
            .ok()
            .map(|p| p.table().to_vec())
    })?;
    let Ok(p) = PiecewiseLinear1D::from_table(&words[..]) else {
        return Ok(());
    };
    assert!(p.integral().is_finite() && p.integral() > 0.0);
    for _ in 0..u.int_in_range(1..=16)? {
        let bits = any_u32(u)?;
        let (x, pdf) = p.sample_bits(bits);
        assert_unit_interval(x, "x", &bits);
        assert_positive_density(pdf, "pdf", &bits);
        assert_eq!(p.pdf(x), pdf, "x {x} in {words:?}");
    }
    Ok(())
}

fn piecewise_linear_2d(u: &mut Unstructured) -> Result<()> {
    let (columns, rows) = shape(u)?;
    let (columns, rows) = (columns + 1, rows + 1);
    let words = table(u, |w| {
        let w: Vec<f32> = w.iter().copied().cycle().take(columns * rows).collect();
        PiecewiseLinear2D::from_values(columns, rows, &w)
            .ok()
            .map(|p| p.table().to_vec())
    })?;
    let Ok(p) = PiecewiseLinear2D::from_table(columns, rows, &words[..]) else {
        return Ok(());
    };
    assert!(p.integral().is_finite() && p.integral() > 0.0);
    for _ in 0..u.int_in_range(1..=8)? {
        let bits = UVec2::new(any_u32(u)?, any_u32(u)?);
        let (point, pdf) = p.sample_bits(bits);
        assert!(
            (0.0..1.0).contains(&point.x) && (0.0..1.0).contains(&point.y),
            "{point} from {bits} in {words:?}"
        );
        assert_positive_density(pdf, "pdf", &point);
        assert_eq!(p.pdf(point), pdf, "{point} in {words:?}");
        let _ = p.invert(point);
        let _ = p.sample(Vec2::new(f32::NAN, 2.0));
    }
    Ok(())
}
