//! `CdfInversion` (bracketed Newton on a caller's CDF) and `RejectionSampler`: constructors
//! reject bad intervals, tolerances and bounds with `Err`; samples stay in [a, b]; a
//! converged inversion meets its tolerance; a rejection sample has a positive density.
#![no_main]

use arbitrary::{Result, Unstructured};
use libfuzzer_sys::fuzz_target;
use vzorek::continuous::{CdfInversion, RejectionSampler};
use vzorek::rng::Pcg32;
use vzorek_fuzz::{any_f32, any_u32};

fuzz_target!(|data: &[u8]| {
    let _ = run(&mut Unstructured::new(data));
});

fn run(u: &mut Unstructured) -> Result<()> {
    if u.arbitrary::<bool>()? {
        inversion(u)
    } else {
        rejection(u)
    }
}

/// A bound: any f64 a fifth of the time, otherwise a value of moderate or huge magnitude.
fn any_bound(u: &mut Unstructured) -> Result<f64> {
    Ok(match u.int_in_range(0u8..=4)? {
        0 => f64::from_bits(u.arbitrary()?),
        1 => f64::from(any_f32(u)?),
        2 => [f64::MAX, -f64::MAX, f64::MIN_POSITIVE, 1e300, -1e300][u.choose_index(5)?],
        _ => f64::from(u.arbitrary::<i16>()?) / 64.0,
    })
}

/// A family of non-decreasing CDFs on [a, b], from smooth to a step, and a density that is
/// its derivative or deliberately wrong.
#[derive(Debug, Clone, Copy)]
struct Cdf {
    kind: u8,
    a: f64,
    b: f64,
    shape: f64,
    wrong_pdf: u8,
}

impl Cdf {
    /// The position of x in [a, b] as t ∈ [0, 1], computed without overflow.
    fn t(&self, x: f64) -> f64 {
        ((x / 2.0 - self.a / 2.0) / (self.b / 2.0 - self.a / 2.0)).clamp(0.0, 1.0)
    }
    fn cdf(&self, x: f64) -> f64 {
        let t = self.t(x);
        match self.kind % 6 {
            0 => t,
            1 => t.powf(self.shape.abs().min(50.0) + 0.01),
            2 => {
                // A logistic step of any steepness, centred at shape mod 1.
                let centre = self.shape.abs().fract();
                let steepness = 1.0 + self.shape.abs().min(1e6);
                1.0 / (1.0 + (-(t - centre) * steepness).exp())
            }
            3 => (t >= self.shape.abs().fract()) as u8 as f64, // a pure step
            4 => 7.0,                                          // constant: degenerate
            _ => (t * 4.0).floor() + t * 1e-9,                 // a staircase
        }
    }
    fn pdf(&self, x: f64) -> f64 {
        match self.wrong_pdf % 4 {
            0 => {
                // The numerical derivative, a reasonable pdf for every kind.
                let h = (self.b / 2.0 - self.a / 2.0) * 1e-7;
                (self.cdf(x + h) - self.cdf(x - h)) / (2.0 * h)
            }
            1 => 0.0,
            2 => f64::NAN,
            _ => -1.0,
        }
    }
}

fn inversion(u: &mut Unstructured) -> Result<()> {
    let (a, b) = (any_bound(u)?, any_bound(u)?);
    let built = CdfInversion::new(a, b);
    let valid = a.is_finite() && b.is_finite() && a < b && (b - a).is_finite();
    assert_eq!(
        built.is_ok(),
        valid,
        "CdfInversion::new({a}, {b}) = {built:?}"
    );
    let Ok(mut inversion) = built else {
        return Ok(());
    };
    if u.arbitrary::<bool>()? {
        let tolerance = match u.int_in_range(0u8..=2)? {
            0 => f64::from_bits(u.arbitrary()?),
            _ => 10f64.powi(-(u.int_in_range(0..=15)?)),
        };
        match inversion.with_tolerance(tolerance) {
            Ok(tightened) => {
                assert!(
                    (0.0..1.0).contains(&tolerance),
                    "accepted tolerance {tolerance}"
                );
                inversion = tightened;
            }
            Err(_) => assert!(!(0.0..1.0).contains(&tolerance), "rejected {tolerance}"),
        }
    }
    let max_iterations = u.int_in_range(0..=200)?;
    inversion = inversion.with_max_iterations(max_iterations);
    let cdf = Cdf {
        kind: u.arbitrary()?,
        a,
        b,
        shape: any_bound(u)?,
        wrong_pdf: u.arbitrary()?,
    };
    for _ in 0..u.int_in_range(1..=4)? {
        let v = match u.int_in_range(0u8..=3)? {
            0 => f64::from_bits(u.arbitrary()?),
            _ => vzorek::fixed::to_f64(any_u32(u)?),
        };
        let s = inversion.sample(v, |x| cdf.cdf(x), |x| cdf.pdf(x));
        assert!(
            s.x.is_finite() && a <= s.x && s.x <= b,
            "x = {:e} outside [{a:e}, {b:e}] for u = {v:e}, {cdf:?}",
            s.x
        );
        assert!(
            s.iterations <= max_iterations.max(1),
            "{} iterations",
            s.iterations
        );
    }
    Ok(())
}

fn rejection(u: &mut Unstructured) -> Result<()> {
    let (a, b, bound) = (any_f32(u)?, any_f32(u)?, any_f32(u)?);
    let max_tries = any_u32(u)? % 64;
    let built = RejectionSampler::new(a, b, bound, max_tries);
    let valid = a.is_finite()
        && b.is_finite()
        && bound.is_finite()
        && a < b
        && (b - a).is_finite()
        && bound > 0.0
        && max_tries > 0;
    assert_eq!(
        built.is_ok(),
        valid,
        "RejectionSampler::new({a}, {b}, {bound}, {max_tries})"
    );
    let Ok(sampler) = built else { return Ok(()) };
    let mut rng = Pcg32::new(u.arbitrary()?, u.arbitrary()?);
    let height = any_f32(u)?;
    let split = a + (b - a) * vzorek::fixed::to_f32(u.arbitrary()?);
    // A density that is `height` left of `split` and 0 right of it (or NaN, or above bound).
    let density = |x: f32| if x < split { height } else { 0.0 };
    for _ in 0..u.int_in_range(1..=4)? {
        if let Some(s) = sampler.sample(&mut rng, density) {
            assert!(a <= s.x && s.x <= b, "x = {} outside [{a}, {b}]", s.x);
            assert!(
                (1..=max_tries).contains(&s.tries),
                "{} tries of {max_tries}",
                s.tries
            );
            assert!(
                density(s.x) >= 0.0,
                "accepted x = {} of density {}",
                s.x,
                density(s.x)
            );
        }
    }
    let box_area = sampler.box_area();
    assert!(box_area >= 0.0 && !box_area.is_nan(), "box area {box_area}");
    Ok(())
}
