//! Golden values of the distributions: Discrete1D, Discrete2D, the piecewise-constant
//! densities and the environment map, each built from fixed weights in heapless storage.

use crate::Out;
use crate::inputs::{UNIT_BITS, UNIT_F32, unit_pairs};
use glam::{UVec2, Vec3};
use vzorek::distribution::{
    Discrete1DOwned, Discrete2DOwned, EnvMap, PiecewiseConstant1D, PiecewiseConstant2D,
    storage_words, storage_words_2d,
};

/// Weights with zero bins at both ends and inside, a tiny positive weight (which must stay
/// reachable), and a wide dynamic range.
const WEIGHTS_1D: [f32; 9] = [0.0, 1.0, 3.5, 0.0, 1.0e-30, 2.0, 0.0, 7.25, 0.0];
const COLUMNS: usize = 5;
const ROWS: usize = 3;
/// 5 × 3, row-major; row 1 is all zero (never sampled).
const WEIGHTS_2D: [f32; COLUMNS * ROWS] = [
    1.0, 0.0, 2.0, 0.5, 0.25, //
    0.0, 0.0, 0.0, 0.0, 0.0, //
    3.0, 1.0e-6, 0.0, 4.0, 1.0,
];
const ENV_WIDTH: usize = 8;
const ENV_HEIGHT: usize = 4;

pub(crate) fn emit(out: &mut Out<'_>) {
    emit_discrete_1d(out);
    emit_discrete_2d(out);
    emit_piecewise(out);
    emit_envmap(out);
}

fn emit_discrete_1d(out: &mut Out<'_>) {
    for w in WEIGHTS_1D {
        out.f32("inputs.weights_1d", w);
    }
    // Capacity from the public formula; a failed build would be a golden change, so it is
    // recorded (as index u32::MAX) rather than hidden.
    let Ok(d) = Discrete1DOwned::<{ storage_words(9) }>::new_owned(&WEIGHTS_1D) else {
        return out.u32("discrete1d.build_failed", u32::MAX);
    };
    for index in 0..WEIGHTS_1D.len() {
        out.f32("discrete1d.pmf", d.pmf(index));
        out.u64("discrete1d.cdf_bits", d.cdf_bits(index));
        out.u32("discrete1d.invert_bits", d.invert_bits(index, 0x8000_0000));
    }
    for &u in &UNIT_BITS {
        let s = d.sample_bits(u);
        out.usize("discrete1d.sample_bits.index", s.index);
        out.f32("discrete1d.sample_bits.pmf", s.pmf);
        out.f32("discrete1d.sample_bits.reused", s.reused);
        let (index, reused) = d.sample_index_and_reused_bits(u);
        out.usize("discrete1d.sample_index_and_reused_bits", index);
        out.u32("discrete1d.sample_index_and_reused_bits", reused);
    }
    for &u in &UNIT_F32 {
        let s = d.sample(u);
        out.usize("discrete1d.sample.index", s.index);
        out.f32("discrete1d.sample.reused", s.reused);
        out.f32("discrete1d.invert", d.invert(s.index, s.reused));
    }
}

fn emit_discrete_2d(out: &mut Out<'_>) {
    const WORDS: usize = storage_words_2d(COLUMNS, ROWS);
    let Ok(d) = Discrete2DOwned::<WORDS>::new_owned(COLUMNS, ROWS, &WEIGHTS_2D) else {
        return out.u32("discrete2d.build_failed", u32::MAX);
    };
    for row in 0..ROWS {
        out.f32("discrete2d.row_pmf", d.row_pmf(row));
        for column in 0..COLUMNS {
            out.f32("discrete2d.pmf", d.pmf(column, row));
        }
    }
    for u in unit_pairs() {
        let s = d.sample(u);
        out.usize("discrete2d.sample.column", s.column);
        out.usize("discrete2d.sample.row", s.row);
        out.f32("discrete2d.sample.pmf", s.pmf);
        out.vec2("discrete2d.sample.reused", s.reused);
        out.vec2("discrete2d.invert", d.invert(s.column, s.row, s.reused));
        let s = d.sample_reusing(u.x);
        out.usize("discrete2d.sample_reusing.column", s.column);
        out.usize("discrete2d.sample_reusing.row", s.row);
        out.vec2("discrete2d.sample_reusing.reused", s.reused);
    }
    for &x in &UNIT_BITS {
        let s = d.sample_bits(UVec2::new(x, x.rotate_left(13)));
        out.usize("discrete2d.sample_bits.column", s.column);
        out.usize("discrete2d.sample_bits.row", s.row);
    }
}

fn emit_piecewise(out: &mut Out<'_>) {
    let mut words_1d = [0u32; storage_words(9)];
    if let Ok(p) = PiecewiseConstant1D::new_in(&WEIGHTS_1D, &mut words_1d[..]) {
        out.f64("piecewise1d.integral", p.integral());
        for &u in &UNIT_F32 {
            let (x, pdf) = p.sample(u);
            out.f32("piecewise1d.sample.x", x);
            out.f32("piecewise1d.sample.pdf", pdf);
            out.f32("piecewise1d.pdf", p.pdf(x));
            out.f32("piecewise1d.invert", p.invert(x));
        }
    }
    let mut words_2d = [0u32; storage_words_2d(COLUMNS, ROWS)];
    if let Ok(p) = PiecewiseConstant2D::new_in(COLUMNS, ROWS, &WEIGHTS_2D, &mut words_2d[..]) {
        out.f64("piecewise2d.integral", p.integral());
        for u in unit_pairs() {
            let (point, pdf) = p.sample(u);
            out.vec2("piecewise2d.sample.point", point);
            out.f32("piecewise2d.sample.pdf", pdf);
            out.f32("piecewise2d.pdf", p.pdf(point));
            out.vec2("piecewise2d.invert", p.invert(point));
        }
    }
}

/// An 8 × 4 map: a bright sun pixel, a sky gradient, a black row at the bottom pole.
fn emit_envmap(out: &mut Out<'_>) {
    let mut luminance = [0.0f32; ENV_WIDTH * ENV_HEIGHT];
    for (i, value) in luminance.iter_mut().enumerate() {
        let (column, row) = (i % ENV_WIDTH, i / ENV_WIDTH);
        *value = if row == ENV_HEIGHT - 1 {
            0.0
        } else {
            0.5 + column as f32 * 0.125
        };
    }
    luminance[ENV_WIDTH + 2] = 500.0;
    let mut words = [0u32; storage_words_2d(ENV_WIDTH, ENV_HEIGHT)];
    let Ok(env) = EnvMap::new_in(ENV_WIDTH, ENV_HEIGHT, &luminance, &mut words[..]) else {
        return out.u32("envmap.build_failed", u32::MAX);
    };
    for row in 0..ENV_HEIGHT {
        out.f64("envmap.pixel_solid_angle", env.pixel_solid_angle(row));
    }
    for u in unit_pairs() {
        let s = env.sample(u);
        out.vec3("envmap.sample.direction", s.direction);
        out.f32("envmap.sample.pdf", s.pdf);
        out.u32("envmap.sample.pixel", s.pixel.x);
        out.u32("envmap.sample.pixel", s.pixel.y);
        out.f32("envmap.pdf", env.pdf(s.direction));
        out.vec2("envmap.invert", env.invert(s.direction));
    }
    for direction in [
        Vec3::Z,
        -Vec3::Z,
        Vec3::X,
        Vec3::new(0.3, -0.4, 0.2),
        Vec3::ZERO,
    ] {
        out.f32("envmap.pdf.fixed_direction", env.pdf(direction));
        let pixel = env.pixel(direction).unwrap_or(UVec2::MAX);
        out.u32("envmap.pixel", pixel.x);
        out.u32("envmap.pixel", pixel.y);
        out.vec2("envmap.invert.fixed_direction", env.invert(direction));
    }
}
