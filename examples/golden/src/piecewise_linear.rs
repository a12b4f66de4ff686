//! Golden values of the piecewise-linear densities (`PiecewiseLinear1D`, `PiecewiseLinear2D`):
//! sample (bits and `f32`), pdf and invert, built in heapless storage from vertex values
//! with zero stretches, a tiny value and a wide dynamic range.

use crate::Out;
use crate::inputs::{UNIT_BITS, UNIT_F32, unit_pairs};

/// Indices into [`UNIT_F32`] and [`UNIT_BITS`] (the edges and a few interior values), and the
/// number of [`unit_pairs`]: kept small for the Cortex-M0's flash.
const INPUTS: [usize; 6] = [0, 2, 5, 8, 13, 15];
const PAIR_COUNT: usize = 10;
use glam::UVec2;
use vzorek::distribution::{
    PiecewiseLinear1D, PiecewiseLinear2D, storage_words_linear, storage_words_linear_2d,
};

/// Vertex values: a zero start, a zero stretch `[3/8, 4/8]`, a tiny value and a peak.
const VALUES_1D: [f32; 9] = [0.0, 1.0, 3.5, 0.0, 0.0, 1.0e-30, 2.0, 7.25, 0.5];
const COLUMNS: usize = 4;
const ROWS: usize = 3;
/// 4 × 3 vertex values, row-major; the middle row is zero.
const VALUES_2D: [f32; COLUMNS * ROWS] = [
    1.0, 0.0, 2.0, 0.5, //
    0.0, 0.0, 0.0, 0.0, //
    3.0, 1.0e-6, 0.0, 4.0,
];

pub(crate) fn emit(out: &mut Out<'_>) {
    let one = PiecewiseLinear1D::new_in(
        &VALUES_1D,
        heapless::Vec::<u32, { storage_words_linear(9) }>::new(),
    );
    let Ok(one) = one else {
        return out.u32("piecewise_linear_1d.build_failed", u32::MAX);
    };
    for u in INPUTS.map(|k| UNIT_F32[k]) {
        let (x, pdf) = one.sample(u);
        out.f32("piecewise_linear_1d.sample", x);
        out.f32("piecewise_linear_1d.pdf", pdf);
        out.f32("piecewise_linear_1d.invert", one.invert(x));
        out.f32("piecewise_linear_1d.pdf_at_u", one.pdf(u));
    }
    for bits in INPUTS.map(|k| UNIT_BITS[k % UNIT_BITS.len()]) {
        let (x, pdf) = one.sample_bits(bits);
        out.f32("piecewise_linear_1d.sample_bits", x);
        out.f32("piecewise_linear_1d.pdf", pdf);
    }
    let two = PiecewiseLinear2D::new_in(
        COLUMNS,
        ROWS,
        &VALUES_2D,
        heapless::Vec::<u32, { storage_words_linear_2d(COLUMNS, ROWS) }>::new(),
    );
    let Ok(two) = two else {
        return out.u32("piecewise_linear_2d.build_failed", u32::MAX);
    };
    for u in unit_pairs().take(PAIR_COUNT) {
        let (p, pdf) = two.sample(u);
        out.vec2("piecewise_linear_2d.sample", p);
        out.f32("piecewise_linear_2d.pdf", pdf);
        out.vec2("piecewise_linear_2d.invert", two.invert(p));
        out.f32("piecewise_linear_2d.pdf_at_u", two.pdf(u));
    }
    for (k, bits) in INPUTS
        .map(|k| UNIT_BITS[k % UNIT_BITS.len()])
        .into_iter()
        .enumerate()
    {
        let other = UNIT_BITS[(k * 7 + 3) % UNIT_BITS.len()];
        let (p, pdf) = two.sample_bits(UVec2::new(bits, other));
        out.vec2("piecewise_linear_2d.sample_bits", p);
        out.f32("piecewise_linear_2d.pdf", pdf);
    }
}
