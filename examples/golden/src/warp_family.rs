//! Golden values of the analytic warp family (linear, bilinear, tent, exponential, normal,
//! logistic, smoothstep, visible wavelengths, Henyey–Greenstein, von Mises–Fisher): each
//! trio at a few 1D inputs (or 2D pairs) and parameter sets, one of which the functions clamp
//! (NaN, ±∞), so the clamps are pinned too. Kept small: the Cortex-M0 image carries every
//! value in 256 KiB of flash, and each function has one call site here.

use crate::Out;
use crate::inputs::{UNIT_F32, unit_pairs};
use vzorek::warp;

/// Indices into [`UNIT_F32`]: 0, 10⁻⁷, 0.25, 0.5, 0.9, 1 − 10⁻⁶, NaN.
const INPUTS: [usize; 7] = [0, 4, 6, 8, 11, 12, 19];
/// `(a, b)`: a sensible pair, and one that every function clamps.
const PAIRS: [(f32, f32); 2] = [(0.7, 2.5), (f32::NAN, f32::INFINITY)];
/// How many of [`unit_pairs`] the 2D warps take (the edge pairs and a few random ones).
const PAIR_COUNT: usize = 10;

pub(crate) fn emit(out: &mut Out<'_>) {
    for (a, b) in PAIRS {
        for u in INPUTS.map(|k| UNIT_F32[k]) {
            emit_1d(out, a, b, u);
        }
    }
    for u in unit_pairs().take(PAIR_COUNT) {
        for (g, kappa, w) in [
            (0.7, 3.0, [1.0, 2.0, 0.0, 4.0]),
            (-0.999, 1.0e8, [f32::NAN, -1.0, 0.0, f32::INFINITY]),
        ] {
            let p = warp::sample_bilinear(w, u);
            out.vec2("warp.sample_bilinear", p);
            out.f32("warp.pdf_bilinear", warp::pdf_bilinear(w, p));
            out.vec2("warp.invert_bilinear", warp::invert_bilinear(w, p));
            let d = warp::sample_henyey_greenstein(g, u);
            out.vec3("warp.sample_henyey_greenstein", d);
            out.f32(
                "warp.pdf_henyey_greenstein",
                warp::pdf_henyey_greenstein(g, d.z),
            );
            out.vec2(
                "warp.invert_henyey_greenstein",
                warp::invert_henyey_greenstein(g, d),
            );
            let d = warp::sample_von_mises_fisher(kappa, u);
            out.vec3("warp.sample_von_mises_fisher", d);
            out.f32(
                "warp.pdf_von_mises_fisher",
                warp::pdf_von_mises_fisher(kappa, d),
            );
            out.vec2(
                "warp.invert_von_mises_fisher",
                warp::invert_von_mises_fisher(kappa, d),
            );
        }
    }
}

/// Every 1D trio at `u` with parameters from `(a, b)`.
fn emit_1d(out: &mut Out<'_>, a: f32, b: f32, u: f32) {
    let (lo, hi) = (-b, 3.0 * a);
    type Trio = (
        &'static str,
        &'static str,
        &'static str,
        fn(f32, f32, f32) -> f32,
        fn(f32, f32, f32) -> f32,
        fn(f32, f32, f32) -> f32,
    );
    // (a, b, x or u) for every family, through one call site each.
    let trios: [Trio; 8] = [
        (
            "warp.sample_linear",
            "warp.pdf_linear",
            "warp.invert_linear",
            warp::sample_linear,
            warp::pdf_linear,
            warp::invert_linear,
        ),
        (
            "warp.sample_tent",
            "warp.pdf_tent",
            "warp.invert_tent",
            |_, b, u| warp::sample_tent(b, u),
            |_, b, x| warp::pdf_tent(b, x),
            |_, b, x| warp::invert_tent(b, x),
        ),
        (
            "warp.sample_exponential",
            "warp.pdf_exponential",
            "warp.invert_exponential",
            |a, _, u| warp::sample_exponential(a, u),
            |a, _, x| warp::pdf_exponential(a, x),
            |a, _, x| warp::invert_exponential(a, x),
        ),
        (
            "warp.sample_trimmed_exponential",
            "warp.pdf_trimmed_exponential",
            "warp.invert_trimmed_exponential",
            warp::sample_trimmed_exponential,
            warp::pdf_trimmed_exponential,
            warp::invert_trimmed_exponential,
        ),
        (
            "warp.sample_normal",
            "warp.pdf_normal",
            "warp.invert_normal",
            |a, b, u| warp::sample_normal(b, a, u),
            |a, b, x| warp::pdf_normal(b, a, x),
            |a, b, x| warp::invert_normal(b, a, x),
        ),
        (
            "warp.sample_logistic",
            "warp.pdf_logistic",
            "warp.invert_logistic",
            |a, _, u| warp::sample_logistic(a, u),
            |a, _, x| warp::pdf_logistic(a, x),
            |a, _, x| warp::invert_logistic(a, x),
        ),
        (
            "warp.sample_smoothstep",
            "warp.pdf_smoothstep",
            "warp.invert_smoothstep",
            warp::sample_smoothstep,
            warp::pdf_smoothstep,
            warp::invert_smoothstep,
        ),
        (
            "warp.sample_visible_wavelength",
            "warp.pdf_visible_wavelength",
            "warp.invert_visible_wavelength",
            |_, _, u| warp::sample_visible_wavelength(u),
            |_, _, x| warp::pdf_visible_wavelength(x),
            |_, _, x| warp::invert_visible_wavelength(x),
        ),
    ];
    for (sample_name, pdf_name, invert_name, sample, pdf, invert) in trios {
        let x = sample(a, b, u);
        out.f32(sample_name, x);
        out.f32(pdf_name, pdf(a, b, x));
        out.f32(invert_name, invert(a, b, x));
    }
    let x = warp::sample_trimmed_logistic(a, lo, hi, u);
    out.f32("warp.sample_trimmed_logistic", x);
    out.f32(
        "warp.pdf_trimmed_logistic",
        warp::pdf_trimmed_logistic(a, lo, hi, x),
    );
    out.f32(
        "warp.invert_trimmed_logistic",
        warp::invert_trimmed_logistic(a, lo, hi, x),
    );
}
