//! Golden values of the analytic warp family (linear, bilinear, tent, exponential, normal,
//! logistic, smoothstep, visible wavelengths, Henyey–Greenstein, von Mises–Fisher): each
//! trio over the 1D inputs (or the 2D pairs) at a sensible parameter set and at one that the
//! functions clamp (NaN, ±∞, zero widths), so the clamps are pinned too.

use crate::Out;
use crate::inputs::{UNIT_F32, unit_pairs};
use vzorek::warp;

/// `(a, b)` pairs: a sensible one and one the functions clamp.
const PAIRS: [(f32, f32); 2] = [(0.7, 2.5), (f32::NAN, f32::INFINITY)];

pub(crate) fn emit(out: &mut Out<'_>) {
    for (a, b) in PAIRS {
        for u in UNIT_F32 {
            emit_bounded(out, a, b, u);
            emit_unbounded(out, a, b, u);
        }
    }
    for u in UNIT_F32 {
        let x = warp::sample_visible_wavelength(u);
        out.f32("warp.sample_visible_wavelength", x);
        out.f32(
            "warp.pdf_visible_wavelength",
            warp::pdf_visible_wavelength(x),
        );
        out.f32(
            "warp.invert_visible_wavelength",
            warp::invert_visible_wavelength(x),
        );
    }
    for u in unit_pairs() {
        for w in [[1.0, 2.0, 0.0, 4.0], [f32::NAN, -1.0, 0.0, f32::INFINITY]] {
            let p = warp::sample_bilinear(w, u);
            out.vec2("warp.sample_bilinear", p);
            out.f32("warp.pdf_bilinear", warp::pdf_bilinear(w, p));
            out.vec2("warp.invert_bilinear", warp::invert_bilinear(w, p));
        }
        for g in [0.7, -0.999] {
            let w = warp::sample_henyey_greenstein(g, u);
            out.vec3("warp.sample_henyey_greenstein", w);
            out.f32(
                "warp.pdf_henyey_greenstein",
                warp::pdf_henyey_greenstein(g, w.z),
            );
            out.vec2(
                "warp.invert_henyey_greenstein",
                warp::invert_henyey_greenstein(g, w),
            );
        }
        for kappa in [3.0, 1.0e8, 0.0] {
            let w = warp::sample_von_mises_fisher(kappa, u);
            out.vec3("warp.sample_von_mises_fisher", w);
            out.f32(
                "warp.pdf_von_mises_fisher",
                warp::pdf_von_mises_fisher(kappa, w),
            );
            out.vec2(
                "warp.invert_von_mises_fisher",
                warp::invert_von_mises_fisher(kappa, w),
            );
        }
    }
}

/// The warps on a bounded domain: linear, tent, trimmed exponential, trimmed logistic,
/// smoothstep.
fn emit_bounded(out: &mut Out<'_>, a: f32, b: f32, u: f32) {
    let x = warp::sample_linear(a, b, u);
    out.f32("warp.sample_linear", x);
    out.f32("warp.pdf_linear", warp::pdf_linear(a, b, x));
    out.f32("warp.invert_linear", warp::invert_linear(a, b, x));
    let x = warp::sample_tent(b, u);
    out.f32("warp.sample_tent", x);
    out.f32("warp.pdf_tent", warp::pdf_tent(b, x));
    out.f32("warp.invert_tent", warp::invert_tent(b, x));
    let x = warp::sample_trimmed_exponential(a, b, u);
    out.f32("warp.sample_trimmed_exponential", x);
    out.f32(
        "warp.pdf_trimmed_exponential",
        warp::pdf_trimmed_exponential(a, b, x),
    );
    out.f32(
        "warp.invert_trimmed_exponential",
        warp::invert_trimmed_exponential(a, b, x),
    );
    let (lo, hi) = (-b, 3.0 * a);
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
    let x = warp::sample_smoothstep(a, b, u);
    out.f32("warp.sample_smoothstep", x);
    out.f32("warp.pdf_smoothstep", warp::pdf_smoothstep(a, b, x));
    out.f32("warp.invert_smoothstep", warp::invert_smoothstep(a, b, x));
}

/// The warps on the half line or the line: exponential, normal, logistic.
fn emit_unbounded(out: &mut Out<'_>, a: f32, b: f32, u: f32) {
    let x = warp::sample_exponential(a, u);
    out.f32("warp.sample_exponential", x);
    out.f32("warp.pdf_exponential", warp::pdf_exponential(a, x));
    out.f32("warp.invert_exponential", warp::invert_exponential(a, x));
    let x = warp::sample_normal(b, a, u);
    out.f32("warp.sample_normal", x);
    out.f32("warp.pdf_normal", warp::pdf_normal(b, a, x));
    out.f32("warp.invert_normal", warp::invert_normal(b, a, x));
    let x = warp::sample_logistic(a, u);
    out.f32("warp.sample_logistic", x);
    out.f32("warp.pdf_logistic", warp::pdf_logistic(a, x));
    out.f32("warp.invert_logistic", warp::invert_logistic(a, x));
}
