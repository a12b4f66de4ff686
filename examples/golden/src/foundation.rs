//! Golden values of the foundation: fixed point, PCG32, the χ² special functions, and the
//! `libm` functions the sampling routines are built on.

use crate::Out;
use crate::inputs::{UNIT_BITS, UNIT_F32, unit_pairs};
use vzorek::chi2::{chi2_survival, regularized_gamma_q, sidak_alpha};
use vzorek::fixed;
use vzorek::rng::{Pcg32, RandomBits};

pub(crate) fn emit(out: &mut Out<'_>) {
    emit_inputs(out);
    emit_fixed(out);
    emit_pcg32(out);
    emit_chi2(out);
    emit_libm(out);
}

/// The inputs themselves, so the stored file documents them and the wasm32 check can replay
/// the module's C-ABI exports over them (`examples/wasm/check-golden.mjs`).
fn emit_inputs(out: &mut Out<'_>) {
    for &u in &UNIT_F32 {
        // NaN is stored canonicalised: its payload is not what is being pinned.
        out.u32(
            "inputs.unit_f32",
            if u.is_nan() { 0x7fc0_0000 } else { u.to_bits() },
        );
    }
    for u in unit_pairs() {
        for c in [u.x, u.y] {
            out.u32(
                "inputs.unit_pair",
                if c.is_nan() { 0x7fc0_0000 } else { c.to_bits() },
            );
        }
    }
}

fn emit_fixed(out: &mut Out<'_>) {
    for &x in &UNIT_BITS {
        out.f32("fixed.to_f32", fixed::to_f32(x));
        out.f64("fixed.to_f64", fixed::to_f64(x));
        for n in [1, 3, 1000, u32::MAX] {
            out.u32("fixed.scale_to_range", fixed::scale_to_range(x, n));
        }
    }
    for &u in &UNIT_F32 {
        out.u32("fixed.from_f32", fixed::from_f32(u));
        out.f32("fixed.clamp_unit", fixed::clamp_unit(u));
        out.u32("fixed.from_f64", fixed::from_f64(f64::from(u)));
    }
    for u in unit_pairs() {
        out.vec2("fixed.clamp_unit_vec2", fixed::clamp_unit_vec2(u));
    }
}

fn emit_pcg32(out: &mut Out<'_>) {
    let mut rng = Pcg32::new(42, 54);
    for _ in 0..8 {
        out.u32("pcg32.next_u32", rng.next_u32());
    }
    for _ in 0..4 {
        out.u64("pcg32.next_u64", rng.next_u64());
        out.f32("pcg32.next_f32", rng.next_f32());
        out.f64("pcg32.next_f64", rng.next_f64());
    }
    rng.advance(1_000_003);
    out.u32("pcg32.advance", rng.next_u32());
    let mut seeded = Pcg32::from_seed(0xDEAD_BEEF_CAFE_F00D);
    let mut default = Pcg32::default();
    for n in [1, 2, 3, 7, 1000, 0x8000_0001, u32::MAX] {
        out.u32("pcg32.next_below", seeded.next_below(n));
        out.u32("pcg32.default", default.next_bits());
    }
}

fn emit_chi2(out: &mut Out<'_>) {
    // Shapes and arguments cover both branches of Q(a, x) (series for x < a + 1, continued
    // fraction otherwise) and the far tails, where libm's exp/log/lgamma differences would
    // show first.
    for a in [0.5, 1.0, 2.5, 7.0, 40.0, 250.0] {
        for x in [1.0e-3, 0.5, 1.0, 3.0, 10.0, 60.0, 300.0] {
            out.f64("chi2.regularized_gamma_q", regularized_gamma_q(a, x));
        }
    }
    for (statistic, dof) in [
        (3.841_458_820_694_124, 1),
        (20.0, 10),
        (130.5, 99),
        (1.0e4, 9999),
    ] {
        out.f64("chi2.chi2_survival", chi2_survival(statistic, dof));
    }
    for tests in [1, 7, 1000] {
        out.f64("chi2.sidak_alpha", sidak_alpha(0.01, tests));
    }
}

/// The `libm` functions the library uses, at the sample inputs mapped onto their domains.
/// These pin `libm` itself: if a platform substituted its own `sinf`, this block would show it.
fn emit_libm(out: &mut Out<'_>) {
    use core::f32::consts::PI;
    for &x in &UNIT_BITS {
        let u = fixed::to_f32(x);
        let angle = 2.0 * PI * u;
        out.f32("libm.sinf", libm::sinf(angle));
        out.f32("libm.cosf", libm::cosf(angle));
        out.f32("libm.sqrtf", libm::sqrtf(u));
        out.f32("libm.acosf", libm::acosf(1.0 - 2.0 * u));
        out.f32("libm.atan2f", libm::atan2f(u - 0.5, 0.25 - u));
        out.f32("libm.powf", libm::powf(u, 1.0 / 33.0));
        out.f32("libm.logf", libm::logf(1.0 - u));
        out.f32("libm.expf", libm::expf(-40.0 * u));
        out.f64("libm.log", libm::log(fixed::to_f64(x) + 1.0e-300));
        out.f64("libm.lgamma", libm::lgamma(1.0 + 300.0 * fixed::to_f64(x)));
        out.f64("libm.erfc", libm::erfc(8.0 * fixed::to_f64(x) - 2.0));
    }
    // glam's normalisation (a libm sqrt and a division), which every warp's callers use.
    for u in unit_pairs() {
        let v = glam::Vec3::new(u.x - 0.5, u.y - 0.25, 0.125);
        out.vec3("glam.Vec3.normalize_or_zero", v.normalize_or_zero());
    }
}
