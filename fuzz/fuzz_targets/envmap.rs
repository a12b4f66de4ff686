//! `EnvMap` from fuzzer-made latitude–longitude maps (luminance or RGB, any values, any
//! shape): sampled directions are unit vectors from a bright pixel with a positive finite
//! pdf that `pdf(direction)` and `pixel(direction)` agree with; `invert` returns there.
#![no_main]

use arbitrary::{Result, Unstructured};
use glam::{UVec2, Vec2, Vec3};
use libfuzzer_sys::fuzz_target;
use vzorek::Error;
use vzorek::distribution::{Discrete2DBuilder, EnvMap, storage_words_2d};
use vzorek_fuzz::{
    WeightVerdict, any_direction, any_u32, any_vec2, any_weight, assert_error_matches,
    assert_unit_interval, assert_unit_length, weight_verdict,
};

fuzz_target!(|data: &[u8]| {
    let _ = run(&mut Unstructured::new(data));
});

fn run(u: &mut Unstructured) -> Result<()> {
    let (width, height): (usize, usize) = (u.int_in_range(0..=16)?, u.int_in_range(0..=16)?);
    let pixels = width * height;
    let (env, luminance) = if u.arbitrary::<bool>()? {
        let luminance: Vec<f32> = (0..pixels).map(|_| any_weight(u)).collect::<Result<_>>()?;
        let built = EnvMap::from_luminance(width, height, &luminance);
        let verdict = if pixels == 0 {
            WeightVerdict::Empty
        } else {
            weight_verdict(&luminance)
        };
        match built {
            Ok(env) => {
                assert_eq!(verdict, WeightVerdict::Valid);
                (env, luminance)
            }
            Err(error) => {
                assert_error_matches(&error, verdict, &luminance);
                return Ok(());
            }
        }
    } else {
        let rgb: Vec<[f32; 3]> = (0..pixels)
            .map(|_| Ok([any_weight(u)?, any_weight(u)?, any_weight(u)?]))
            .collect::<Result<_>>()?;
        match EnvMap::from_rgb(width, height, &rgb) {
            Ok(env) => {
                let luminance: Vec<f32> = rgb
                    .iter()
                    .map(|c| {
                        assert!(
                            c.iter().all(|v| v.is_finite() && *v >= 0.0),
                            "accepted {c:?}"
                        );
                        if c.iter().any(|&v| v > 0.0) { 1.0 } else { 0.0 }
                    })
                    .collect();
                // The fused RGB pass gives the table of the documented luminances, and so
                // does a row-by-row build.
                let documented: Vec<f32> = rgb
                    .iter()
                    .map(|&[r, g, b]| {
                        let y = 0.2126 * r as f64 + 0.7152 * g as f64 + 0.0722 * b as f64;
                        let l = y as f32;
                        if l == 0.0 && y > 0.0 { f32::from_bits(1) } else { l }
                    })
                    .collect();
                let from_luminance = EnvMap::from_luminance(width, height, &documented).unwrap();
                assert_eq!(from_luminance.table(), env.table());
                let storage = vec![0u32; storage_words_2d(width, height)];
                let mut builder = Discrete2DBuilder::new(width, height, storage).unwrap();
                let split = u.int_in_range(0..=height)?;
                let (mut top, mut bottom) = builder.rows_mut().split_at(split);
                bottom.build_rgb(&rgb).unwrap();
                top.build_rgb(&rgb).unwrap();
                assert_eq!(EnvMap::from_rows(builder).unwrap().table(), env.table());
                (env, luminance)
            }
            Err(error) => {
                check_rgb_error(&error, &rgb, pixels);
                return Ok(());
            }
        }
    };

    for _ in 0..u.int_in_range(1..=8)? {
        let bits = UVec2::new(any_u32(u)?, any_u32(u)?);
        let s = env.sample_bits(bits);
        check_sample(&env, &luminance, s.direction, s.pdf, s.pixel, &bits);
        let uf = any_vec2(u)?;
        let s = env.sample(uf);
        check_sample(&env, &luminance, s.direction, s.pdf, s.pixel, &uf);

        // Any direction: a finite pdf, an inverse in [0, 1)².
        let w = any_direction(u)?;
        let density = env.pdf(w);
        assert!(
            density.is_finite() && density >= 0.0,
            "pdf({w}) = {density}"
        );
        let back = env.invert(w);
        assert_unit_interval(back.x, "invert.x", &w);
        assert_unit_interval(back.y, "invert.y", &w);
    }
    Ok(())
}

fn check_sample(
    env: &EnvMap<Vec<u32>>,
    luminance: &[f32],
    direction: Vec3,
    pdf: f32,
    pixel: UVec2,
    input: &dyn core::fmt::Debug,
) {
    assert_unit_length(direction, 1.0e-6, "direction", input);
    assert!(pdf > 0.0 && pdf.is_finite(), "pdf {pdf} for {input:?}");
    let (column, row) = (pixel.x as usize, pixel.y as usize);
    assert!(
        column < env.width() && row < env.height(),
        "pixel {pixel} for {input:?}"
    );
    assert!(
        luminance[row * env.width() + column] > 0.0,
        "dark pixel {pixel} from {input:?}"
    );
    // The direction looks up the pixel it was drawn from, so pdf() agrees with the sample.
    // (tests/regressions.rs, envmap_sample_at_*: found here, fixed in ce40115.)
    assert_eq!(
        env.pixel(direction),
        Some(pixel),
        "{direction} drawn from {pixel}, {input:?}"
    );
    assert_eq!(env.pdf(direction), pdf, "pdf({direction}) for {input:?}");
    // And inverting it gives a u that samples the same pixel, whenever the pixel owns enough
    // code points for an f32 u to land in it (2⁸ per f32 step; documented).
    let back = env.invert(direction);
    assert_unit_interval(back.x, "invert.x", &direction);
    assert_unit_interval(back.y, "invert.y", &direction);
    let (row_width, column_width) = env.cells().pmf_bits(column, row);
    if row_width >= 1 << 9 && column_width >= 1 << 9 {
        let again = env.sample(back);
        assert_eq!(
            again.pixel, pixel,
            "sample(invert({direction})) left {pixel}, {input:?}"
        );
        // An f32 u step (2⁸ code points) moves φ by up to 2π · 2⁸ / (the column's code
        // points), and cos θ by up to 2 · 2⁸ / (the row's), which near a pole moves θ by the
        // square root of that.
        let (dx, dz) = (512.0 / column_width as f32, 1024.0 / row_width as f32);
        let tolerance = 1.0e-4 + core::f32::consts::TAU * dx + dz + libm::sqrtf(2.0 * dz);
        // A u whose direction would leave its texel (on the pole, or rounded across an
        // edge) is pulled towards the texel's centre by `sample` (so pdf() stays right), and
        // then lands off `direction` by a fraction of the texel: recognised by its inverse.
        // (The pull is 1/16 of the texel or more; a texel spans width / 2³² of u.)
        let moved = (env.invert(again.direction) - back).abs();
        let texel = Vec2::new(column_width as f32, row_width as f32) / 4_294_967_296.0;
        let pulled = moved.x > texel.x / 64.0 + 1.0e-7 || moved.y > texel.y / 64.0 + 1.0e-7;
        let distance = if pulled {
            0.0
        } else {
            (again.direction - direction).length()
        };
        assert!(
            distance <= tolerance,
            "sample(invert({direction})) = {again:?} (u = {back}), {input:?}, \
             {}×{} map, pixel widths {row_width}, {column_width}",
            env.width(),
            env.height()
        );
    }
}

fn check_rgb_error(error: &Error, rgb: &[[f32; 3]], pixels: usize) {
    match error {
        Error::Empty { .. } => assert_eq!(pixels, 0),
        Error::ZeroTotal { .. } => {
            assert!(
                rgb.iter().flatten().all(|&v| v == 0.0),
                "ZeroTotal for {rgb:?}"
            )
        }
        Error::NonFinite { index, value, .. } => {
            assert!(
                !value.is_finite() && rgb[*index].iter().any(|v| v.to_bits() == value.to_bits())
            );
            assert!(
                rgb[..*index]
                    .iter()
                    .flatten()
                    .all(|v| v.is_finite() && *v >= 0.0)
            );
        }
        Error::Negative { index, value, .. } => {
            assert!(*value < 0.0 && rgb[*index].iter().any(|v| v.to_bits() == value.to_bits()));
            assert!(
                rgb[..*index]
                    .iter()
                    .flatten()
                    .all(|v| v.is_finite() && *v >= 0.0)
            );
        }
        other => panic!("unexpected error {other:?}"),
    }
}
