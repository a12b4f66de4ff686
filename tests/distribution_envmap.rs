//! EnvMap: χ² over (φ, cos θ), the Monte Carlo integral of the map, ∫ pdf dω = 1, the
//! documented conventions (z up, φ from +x towards +y, rows from the north pole), inversion
//! and bad input.

mod distribution_support;

use std::f64::consts::PI;

use distribution_support::{chi2_p_value, log_normal_weights};
use glam::{UVec2, Vec2, Vec3};
use vzorek::Error;
use vzorek::distribution::EnvMap;
use vzorek::rng::Pcg32;

/// Significance level of the χ² tests.
const ALPHA: f64 = 0.01;

/// A direction's coordinates in `f64`.
struct Wide {
    x: f64,
    y: f64,
    z: f64,
}

impl Wide {
    fn of(v: Vec3) -> Self {
        Self {
            x: v.x as f64,
            y: v.y as f64,
            z: v.z as f64,
        }
    }
    fn length(&self) -> f64 {
        (self.x * self.x + self.y * self.y + self.z * self.z).sqrt()
    }
}

fn direction(phi: f64, z: f64) -> Vec3 {
    let s = (1.0 - z * z).max(0.0).sqrt();
    Vec3::new((s * phi.cos()) as f32, (s * phi.sin()) as f32, z as f32)
}

/// Expected counts per (φ, z) histogram cell: Σ over texels of density × overlap area in
/// (φ, z), where texel (c, r) spans φ ∈ [2πc/W, 2π(c+1)/W) and z ∈ [z(r+1), z(r)] given by
/// `row_z`, and its density is `pdf(c, r)`.
fn expected_counts(
    (width, height): (usize, usize),
    (cells_phi, cells_z): (usize, usize),
    samples: f64,
    row_z: &dyn Fn(usize) -> f64,
    pdf: &dyn Fn(usize, usize) -> f64,
) -> Vec<f64> {
    let overlap = |a0: f64, a1: f64, b0: f64, b1: f64| (a1.min(b1) - a0.max(b0)).max(0.0);
    let mut expected = vec![0.0; cells_phi * cells_z];
    for j in 0..cells_z {
        let (z0, z1) = (
            -1.0 + 2.0 * j as f64 / cells_z as f64,
            -1.0 + 2.0 * (j + 1) as f64 / cells_z as f64,
        );
        for i in 0..cells_phi {
            let (p0, p1) = (
                2.0 * PI * i as f64 / cells_phi as f64,
                2.0 * PI * (i + 1) as f64 / cells_phi as f64,
            );
            let mut mass = 0.0;
            for r in 0..height {
                let dz = overlap(z0, z1, row_z(r + 1), row_z(r));
                if dz == 0.0 {
                    continue;
                }
                for c in 0..width {
                    let (t0, t1) = (
                        2.0 * PI * c as f64 / width as f64,
                        2.0 * PI * (c + 1) as f64 / width as f64,
                    );
                    mass += pdf(c, r) * dz * overlap(p0, p1, t0, t1);
                }
            }
            expected[j * cells_phi + i] = (mass * samples).max(1e-9);
        }
    }
    expected
}

/// χ² at α = 0.01 over a 48 × 24 (φ, cos θ) histogram, 2²⁰ samples (seed 51), 32 × 16
/// log-normal map with one very bright texel at the north pole; expected counts from
/// `EnvMap::pdf` at each texel's centre.
#[test]
fn chi2_accepts_env_map_directions_binned_over_phi_and_cos_theta() {
    let (width, height) = (32, 16);
    let mut luminance = log_normal_weights(width * height, 5);
    luminance[7] = 5000.0; // row 0: the polar cap
    let env = EnvMap::from_luminance(width, height, &luminance).unwrap();
    let (cells_phi, cells_z) = (48, 24);
    let samples = 1 << 20;
    let mut observed = vec![0.0; cells_phi * cells_z];
    let mut rng = Pcg32::new(51, 0);
    for _ in 0..samples {
        let s = env.sample_bits(UVec2::new(rng.next_u32(), rng.next_u32()));
        let d = Wide::of(s.direction);
        assert!((d.length() - 1.0).abs() < 1e-5);
        let phi = d.y.atan2(d.x).rem_euclid(2.0 * PI);
        let i = ((phi / (2.0 * PI) * cells_phi as f64) as usize).min(cells_phi - 1);
        let j = (((d.z + 1.0) / 2.0 * cells_z as f64) as usize).min(cells_z - 1);
        observed[j * cells_phi + i] += 1.0;
    }
    let true_z = |r: usize| (PI * r as f64 / height as f64).cos();
    let pdf = |c: usize, r: usize| {
        let phi = 2.0 * PI * (c as f64 + 0.5) / width as f64;
        let z = (PI * (r as f64 + 0.5) / height as f64).cos();
        env.pdf(direction(phi, z)) as f64
    };
    let expected = expected_counts(
        (width, height),
        (cells_phi, cells_z),
        samples as f64,
        &true_z,
        &pdf,
    );
    let p = chi2_p_value(&observed, &expected);
    assert!(p > ALPHA, "p = {p}");
    // Fixture: a map sampled as if rows were equal in z (the forgotten sin θ) is rejected.
    let flat_z = |r: usize| 1.0 - 2.0 * r as f64 / height as f64;
    let flat_pdf = |c: usize, r: usize| {
        let omega = 2.0 * PI / width as f64 * (2.0 / height as f64);
        env.cells().pmf(c, r) as f64 / omega
    };
    let wrong = expected_counts(
        (width, height),
        (cells_phi, cells_z),
        samples as f64,
        &flat_z,
        &flat_pdf,
    );
    assert!(chi2_p_value(&observed, &wrong) < ALPHA);
}

/// `∫ h dω` over texel `(c, r)` of a `width × height` map for `h = 1 + a·x + b·z`, exactly:
/// `Ω + a [∫ √(1 − z²) dz][sin φ₁ − sin φ₀] + b Δφ (z_top² − z_bottom²)/2`.
fn texel_integral_of_linear(
    (width, height): (usize, usize),
    (c, r): (usize, usize),
    (a, b): (f64, f64),
) -> f64 {
    let (phi0, phi1) = (
        2.0 * PI * c as f64 / width as f64,
        2.0 * PI * (c + 1) as f64 / width as f64,
    );
    let z = |k: usize| (PI * k as f64 / height as f64).cos();
    let (top, bottom) = (z(r), z(r + 1));
    let ring = |z: f64| 0.5 * (z * (1.0 - z * z).max(0.0).sqrt() + z.asin());
    let omega = (phi1 - phi0) * (top - bottom);
    omega
        + a * (ring(top) - ring(bottom)) * (phi1.sin() - phi0.sin())
        + b * (phi1 - phi0) * (top * top - bottom * bottom) / 2.0
}

/// The Monte Carlo estimate `mean(L·h / pdf)` of `∫ L h dω` from `samples` directions drawn
/// by `draw`, with its standard error.
fn estimate_lh(
    samples: usize,
    mut draw: impl FnMut() -> (Vec3, UVec2, f32),
    luminance: &[f32],
    width: usize,
    (a, b): (f64, f64),
) -> (f64, f64) {
    let (mut sum, mut sum_sq) = (0.0, 0.0);
    for _ in 0..samples {
        let (direction, pixel, pdf) = draw();
        let l = luminance[pixel.y as usize * width + pixel.x as usize] as f64;
        let w = Wide::of(direction);
        let h = 1.0 + a * w.x / w.length() + b * w.z / w.length();
        let value = l * h / pdf as f64;
        sum += value;
        sum_sq += value * value;
    }
    let n = samples as f64;
    let mean = sum / n;
    (mean, ((sum_sq / n - mean * mean).max(0.0) / n).sqrt())
}

/// `∫ L·h dω` with `h = 1 + 0.6x + 0.3z` not proportional to the map, so `L·h/pdf` is not a
/// constant and the estimate is right only if the directions really follow `pdf`. (The
/// identity `∫ L dω`, which this replaces, is estimated exactly by *any* sampler whose
/// reported pdf ∝ L·Ω, uniform texel picking included.) 64 × 32 log-normal map brighter
/// toward +z, 2¹⁸ samples (seed 61), within 4 standard errors (α ≈ 6·10⁻⁵); the reference
/// is the exact texel-by-texel integral. A sampler that picks texels uniformly but reports
/// `EnvMap::pdf` is rejected by far more.
#[test]
fn monte_carlo_estimate_of_a_function_not_proportional_to_the_map_is_unbiased() {
    let (width, height) = (64, 32);
    let mut luminance = log_normal_weights(width * height, 77);
    for (i, l) in luminance.iter_mut().enumerate() {
        let theta = PI * ((i / width) as f64 + 0.5) / height as f64;
        *l *= (1.0 + 9.0 * theta.cos().max(0.0)) as f32;
    }
    let env = EnvMap::from_luminance(width, height, &luminance).unwrap();
    let h = (0.6, 0.3);
    let reference: f64 = (0..width * height)
        .map(|i| {
            let texel = (i % width, i / width);
            luminance[i] as f64 * texel_integral_of_linear((width, height), texel, h)
        })
        .sum();
    let samples = 1 << 18;
    let mut rng = Pcg32::new(61, 0);
    let (estimate, se) = estimate_lh(
        samples,
        || {
            let s = env.sample_bits(UVec2::new(rng.next_u32(), rng.next_u32()));
            (s.direction, s.pixel, s.pdf)
        },
        &luminance,
        width,
        h,
    );
    println!("EnvMap: {estimate} ± {se} vs {reference}");
    assert!(
        (estimate - reference).abs() < 4.0 * se,
        "estimate {estimate} ± {se}, reference {reference}"
    );
    // The impostor: a uniformly chosen texel, uniform in solid angle inside it, reporting
    // the map's pdf.
    let mut rng = Pcg32::new(62, 0);
    let (wrong, wrong_se) = estimate_lh(
        samples,
        || {
            let (c, r) = (
                rng.next_u32() as usize % width,
                rng.next_u32() as usize % height,
            );
            let phi = 2.0 * PI * (c as f64 + rng.next_f64()) / width as f64;
            let (top, bottom) = (
                (PI * r as f64 / height as f64).cos(),
                (PI * (r + 1) as f64 / height as f64).cos(),
            );
            let d = direction(phi, top + rng.next_f64() * (bottom - top));
            let pixel = env.pixel(d).unwrap();
            (d, pixel, env.pdf(d))
        },
        &luminance,
        width,
        h,
    );
    let miss = (wrong - reference).abs() / wrong_se;
    println!("uniform texels: {wrong} ± {wrong_se}: {miss} standard errors off");
    assert!(miss > 20.0, "uniform texel sampling passes: {miss} se");
}

/// ∫ pdf dω over the sphere by a 1024 × 1024 midpoint rule in (φ, z), and exactly as
/// Σ pdf · Ω over texels.
#[test]
fn pdf_integrates_to_one_over_the_sphere() {
    let (width, height) = (64, 32);
    let luminance = log_normal_weights(width * height, 8);
    let env = EnvMap::from_luminance(width, height, &luminance).unwrap();
    let n = 1024;
    let mut integral = 0.0;
    for j in 0..n {
        let z = -1.0 + 2.0 * (j as f64 + 0.5) / n as f64;
        for i in 0..n {
            let phi = 2.0 * PI * (i as f64 + 0.5) / n as f64;
            integral += env.pdf(direction(phi, z)) as f64;
        }
    }
    integral *= 2.0 * PI / n as f64 * 2.0 / n as f64;
    assert!((integral - 1.0).abs() < 2e-3, "{integral}");
    let exact: f64 = (0..width * height)
        .map(|i| {
            let (c, r) = (i % width, i / width);
            let phi = 2.0 * PI * (c as f64 + 0.5) / width as f64;
            let z = (PI * (r as f64 + 0.5) / height as f64).cos();
            env.pdf(direction(phi, z)) as f64 * env.pixel_solid_angle(r)
        })
        .sum();
    assert!((exact - 1.0).abs() < 1e-5, "{exact}");
}

#[test]
fn conventions_z_up_phi_from_x_towards_y_rows_from_the_north_pole() {
    let (width, height) = (8, 4);
    let mut luminance = vec![0.0; width * height];
    luminance[2] = 1.0; // column 2 of row 0: φ ∈ [π/2, 3π/4), θ ∈ [0, π/4]
    let env = EnvMap::from_luminance(width, height, &luminance).unwrap();
    let mut rng = Pcg32::new(9, 9);
    let omega = env.pixel_solid_angle(0);
    assert!((omega - PI / 4.0 * (1.0 - (PI / 4.0).cos())).abs() < 1e-12);
    for _ in 0..10_000 {
        let s = env.sample(Vec2::new(rng.next_f32(), rng.next_f32()));
        assert_eq!(s.pixel, UVec2::new(2, 0));
        let d = Wide::of(s.direction);
        let phi = d.y.atan2(d.x).rem_euclid(2.0 * PI);
        assert!(
            (PI / 2.0 - 1e-6..3.0 * PI / 4.0 + 1e-6).contains(&phi),
            "φ = {phi}"
        );
        assert!(d.z >= (PI / 4.0).cos() - 1e-6, "z = {}", d.z);
        assert!((s.pdf as f64 - 1.0 / omega).abs() < 1e-5 / omega);
    }
    assert_eq!(env.pixel(Vec3::Z), Some(UVec2::new(0, 0)));
    assert_eq!(env.pixel(-Vec3::Z), Some(UVec2::new(0, 3)));
    assert_eq!(env.pixel(Vec3::X), Some(UVec2::new(0, 2)));
    assert_eq!(env.pixel(Vec3::Y), Some(UVec2::new(2, 2)));
    assert_eq!(env.pixel(-Vec3::Y), Some(UVec2::new(6, 2)));
    assert_eq!(env.pixel(Vec3::new(0.0, 0.0, 0.0)), None);
    assert_eq!(env.pdf(-Vec3::Z), 0.0);
}

#[test]
fn invert_round_trips_samples_and_directions() {
    let (width, height) = (64, 32);
    let luminance = log_normal_weights(width * height, 10);
    let env = EnvMap::from_luminance(width, height, &luminance).unwrap();
    let mut rng = Pcg32::new(2, 2);
    for _ in 0..20_000 {
        let u = Vec2::new(rng.next_f32(), rng.next_f32());
        let s = env.sample(u);
        let back = env.invert(s.direction);
        assert!((back - u).abs().max_element() < 1e-4, "{u} -> {back}");
        let again = env.sample(back);
        assert!(again.direction.dot(s.direction) > 1.0 - 1e-6);
    }
    assert_eq!(env.invert(Vec3::new(f32::NAN, 0.0, 1.0)), Vec2::ZERO);
}

#[test]
fn env_map_accepts_every_input_without_panicking() {
    let env = EnvMap::from_rgb(4, 2, &[[1.0, 0.5, 0.0]; 8]).unwrap();
    let specials = [
        f32::NAN,
        f32::INFINITY,
        -f32::INFINITY,
        -0.0,
        0.0,
        1.0,
        2.0,
        1e-45,
        -1.0,
    ];
    for &a in &specials {
        for &b in &specials {
            let s = env.sample(Vec2::new(a, b));
            assert!(s.direction.is_finite() && s.pdf.is_finite() && s.pdf > 0.0);
            let d = Vec3::new(a, b, 0.5);
            let pdf = env.pdf(d);
            assert!(pdf.is_finite() && pdf >= 0.0);
            let u = env.invert(d);
            assert!((0.0..1.0).contains(&u.x) && (0.0..1.0).contains(&u.y));
        }
    }
}

#[test]
fn bad_pixels_are_errors_naming_index_and_value() {
    assert_eq!(
        EnvMap::from_luminance(4, 2, &[1.0; 7]).unwrap_err(),
        Error::SizeMismatch {
            what: "pixels",
            expected: 8,
            actual: 7
        }
    );
    let mut lum = [1.0f32; 8];
    lum[5] = -2.0;
    assert_eq!(
        EnvMap::from_luminance(4, 2, &lum).unwrap_err(),
        Error::Negative {
            what: "pixels",
            index: 5,
            value: -2.0
        }
    );
    let mut rgb = [[1.0f32; 3]; 8];
    rgb[6][1] = f32::INFINITY;
    assert_eq!(
        EnvMap::from_rgb(4, 2, &rgb).unwrap_err(),
        Error::NonFinite {
            what: "pixels",
            index: 6,
            value: f32::INFINITY
        }
    );
    assert_eq!(
        EnvMap::from_luminance(4, 2, &[0.0; 8]).unwrap_err(),
        Error::ZeroTotal { what: "pixels" }
    );
    assert_eq!(
        EnvMap::from_luminance(0, 2, &[]).unwrap_err(),
        Error::Empty { what: "pixels" }
    );
    let mut buffer = [0u32; 10];
    assert!(matches!(
        EnvMap::new_in(4, 2, &[1.0; 8], &mut buffer[..]).unwrap_err(),
        Error::CapacityExceeded {
            what: "cdf storage",
            capacity: 10,
            ..
        }
    ));
    let env = EnvMap::from_luminance(2, 1, &[f32::MAX, f32::MAX]).unwrap();
    assert!(env.sample(Vec2::new(0.7, 0.2)).pdf > 0.0);
}

/// An RGB map with no positive channel is rejected as a zero total, like a black luminance
/// map (kills `from_rgb_in` counting a zero channel as positive).
#[test]
fn an_all_black_rgb_map_is_a_zero_total_error() {
    assert_eq!(
        EnvMap::from_rgb(4, 2, &[[0.0f32; 3]; 8]).unwrap_err(),
        Error::ZeroTotal { what: "pixels" }
    );
    let mut rgb = [[0.0f32; 3]; 8];
    rgb[3][2] = 0.5;
    assert!(EnvMap::from_rgb(4, 2, &rgb).is_ok());
}

/// `latlong_texel_position` inverts `latlong_texel_direction` (to f32 rounding) over the whole
/// map, for maps with different widths and heights, so both texel coordinates are checked.
#[test]
fn latlong_texel_position_inverts_latlong_texel_direction() {
    use vzorek::distribution::{latlong_texel_direction, latlong_texel_position};
    for (width, height) in [(8usize, 4usize), (64, 32), (5, 3), (3, 7)] {
        let env = EnvMap::from_luminance(width, height, &vec![1.0; width * height]).unwrap();
        for i in 0..=20 {
            for j in 1..20 {
                let texel = Vec2::new(
                    width as f32 * i as f32 / 21.0,
                    height as f32 * j as f32 / 20.0,
                );
                let d = latlong_texel_direction(texel, width, height);
                let back = latlong_texel_position(d, width, height).unwrap();
                let tolerance = 1e-4 * width.max(height) as f32;
                assert!(
                    (back - texel).abs().max_element() < tolerance,
                    "{width}x{height}: {texel} -> {d} -> {back}"
                );
                assert_eq!(env.texel_direction(texel), d);
                assert_eq!(env.texel_position(d), Some(back));
            }
        }
    }
}

/// A sample drawn at a texel's corner (reused fraction 0 or 1 − 2⁻³² in either axis) lands,
/// once rounded to an `f32` direction, in the texel it reports, with that texel's density: the
/// pull towards the centre that `sample_bits` applies when rounding carries a point over an
/// edge (or onto a pole) must move it inwards, not across the centre.
#[test]
fn samples_at_texel_corners_stay_in_their_texel() {
    let (width, height) = (16usize, 8usize);
    let lum: Vec<f32> = (0..width * height).map(|i| 1.0 + (i % 7) as f32).collect();
    let env = EnvMap::from_luminance(width, height, &lum).unwrap();
    for row in 0..height {
        for column in 0..width {
            for within in [
                UVec2::new(0, 0),
                UVec2::new(u32::MAX, 0),
                UVec2::new(0, u32::MAX),
                UVec2::new(u32::MAX, u32::MAX),
            ] {
                let u = env.cells().invert_bits(column, row, within);
                let s = env.sample_bits(u);
                let texel = UVec2::new(column as u32, row as u32);
                assert_eq!(s.pixel, texel, "{u} within {within}");
                assert_eq!(env.pixel(s.direction), Some(texel), "{u}: {}", s.direction);
                assert_eq!(env.pdf(s.direction), s.pdf);
                // ... and near the corner asked for: the warp stays monotone in `u`, so
                // strata of `u` stay strata of directions (a pull through the centre would
                // send it to the opposite corner).
                let at = env.texel_position(s.direction).unwrap() - texel.as_vec2();
                let corner = Vec2::new(
                    if within.x == 0 { 0.0 } else { 1.0 },
                    if within.y == 0 { 0.0 } else { 1.0 },
                );
                // (On a pole the azimuth, so x, means nothing.)
                let off = (at - corner).abs();
                let pole = s.direction.z.abs() == 1.0;
                assert!(
                    off.y < 0.25 && (pole || off.x < 0.25),
                    "{u} within {within}: at {at} in the texel"
                );
            }
        }
    }
}

/// A rotation about a tilted axis and Mitsuba's mirrored frame, the orientations below.
fn orientations() -> [vzorek::frame::Frame; 3] {
    use vzorek::frame::Frame;
    let tilted = Frame::from_normal(Vec3::new(0.3, -0.5, 0.8));
    [
        tilted,
        vzorek::distribution::MITSUBA_TO_WORLD,
        Frame::from_normal(-Vec3::Y),
    ]
}

/// `frame.to_local(v)` in `f64`, independently of the library.
fn to_map_f64(frame: &vzorek::frame::Frame, v: Vec3) -> Wide {
    let d = Wide::of(v);
    let dot = |a: Vec3| d.x * a.x as f64 + d.y * a.y as f64 + d.z * a.z as f64;
    Wide {
        x: dot(frame.x),
        y: dot(frame.y),
        z: dot(frame.z),
    }
}

/// χ² at α = 0.01 over a 48 × 24 (φ, cos θ) histogram of the *map* coordinates of the world
/// directions an oriented map samples (2¹⁸ samples per orientation, seed 52; 32 × 16
/// log-normal map with a bright polar texel): expected counts from the unoriented map's pdf.
/// Binning the world directions without undoing the orientation is rejected, so the test
/// sees an orientation that sampling ignored.
#[test]
fn chi2_accepts_oriented_env_map_directions_in_map_coordinates() {
    let (width, height) = (32, 16);
    let mut luminance = log_normal_weights(width * height, 5);
    luminance[7] = 5000.0;
    let env = EnvMap::from_luminance(width, height, &luminance).unwrap();
    let (cells_phi, cells_z) = (48, 24);
    let samples = 1 << 18;
    let true_z = |r: usize| (PI * r as f64 / height as f64).cos();
    let pdf = |c: usize, r: usize| {
        let phi = 2.0 * PI * (c as f64 + 0.5) / width as f64;
        let z = (PI * (r as f64 + 0.5) / height as f64).cos();
        env.pdf(direction(phi, z)) as f64
    };
    let expected = expected_counts(
        (width, height),
        (cells_phi, cells_z),
        samples as f64,
        &true_z,
        &pdf,
    );
    let bin = |d: &Wide, observed: &mut [f64]| {
        let phi = d.y.atan2(d.x).rem_euclid(2.0 * PI);
        let i = ((phi / (2.0 * PI) * cells_phi as f64) as usize).min(cells_phi - 1);
        let j = (((d.z + 1.0) / 2.0 * cells_z as f64) as usize).min(cells_z - 1);
        observed[j * cells_phi + i] += 1.0;
    };
    for frame in orientations() {
        let oriented = env.clone().with_orientation(frame).unwrap();
        let mut in_map = vec![0.0; cells_phi * cells_z];
        let mut in_world = vec![0.0; cells_phi * cells_z];
        let mut rng = Pcg32::new(52, 0);
        for _ in 0..samples {
            let s = oriented.sample_bits(UVec2::new(rng.next_u32(), rng.next_u32()));
            assert_eq!(oriented.pdf(s.direction), s.pdf);
            bin(&to_map_f64(&frame, s.direction), &mut in_map);
            bin(&Wide::of(s.direction), &mut in_world);
        }
        let p = chi2_p_value(&in_map, &expected);
        assert!(p > ALPHA, "{frame:?}: p = {p}");
        assert!(chi2_p_value(&in_world, &expected) < ALPHA, "{frame:?}");
    }
}

#[test]
fn orientation_moves_directions_and_keeps_densities() {
    let (width, height) = (16, 8);
    let luminance = log_normal_weights(width * height, 9);
    let env = EnvMap::from_luminance(width, height, &luminance).unwrap();
    // The identity orientation is the unoriented map, bit for bit.
    let same = env
        .clone()
        .with_orientation(vzorek::frame::Frame::IDENTITY)
        .unwrap();
    let mut rng = Pcg32::new(53, 0);
    for _ in 0..2000 {
        let u = UVec2::new(rng.next_u32(), rng.next_u32());
        let s = env.sample_bits(u);
        assert_eq!(same.sample_bits(u), s);
        assert_eq!(
            same.pdf(s.direction).to_bits(),
            env.pdf(s.direction).to_bits()
        );
        assert_eq!(same.invert(s.direction), env.invert(s.direction));
    }
    for frame in orientations() {
        let oriented = env.clone().with_orientation(frame).unwrap();
        assert_eq!(oriented.orientation(), frame);
        for _ in 0..2000 {
            let u = UVec2::new(rng.next_u32(), rng.next_u32());
            let (s, r) = (env.sample_bits(u), oriented.sample_bits(u));
            // Same texel, same density; the direction is the map's, carried to the world.
            assert_eq!((r.pixel, r.pdf), (s.pixel, s.pdf));
            assert!((r.direction - frame.to_world(s.direction)).length() < 1e-5);
            assert_eq!(oriented.pixel(r.direction), Some(r.pixel));
            let back = oriented.invert(r.direction);
            assert!((oriented.sample(back).direction - r.direction).length() < 1e-4);
            // The radiance of a world direction is read at the texel the sample came from.
            let index = oriented.texel_index(oriented.pixel(r.direction).unwrap());
            assert_eq!(index, r.pixel.y as usize * width + r.pixel.x as usize);
        }
        // The texel centres: world directions through them look their texel up.
        for (c, row) in [(0, 0), (5, 3), (15, 7)] {
            let centre = Vec2::new(c as f32 + 0.5, row as f32 + 0.5);
            let d = oriented.texel_direction(centre);
            assert!((d - frame.to_world(env.texel_direction(centre))).length() < 1e-6);
            assert_eq!(oriented.pixel(d), Some(UVec2::new(c, row)));
            assert!((oriented.texel_position(d).unwrap() - centre).length() < 1e-4);
        }
        // Huge and tiny world directions are directions too.
        for scale in [f32::MAX, 1e-30] {
            let w = Vec3::new(0.3, -0.5, 0.8);
            assert_eq!(oriented.pdf(w * scale), oriented.pdf(w), "{scale}");
        }
        assert_eq!(oriented.pdf(Vec3::ZERO), 0.0);
        assert_eq!(oriented.pdf(Vec3::new(f32::NAN, 0.0, 1.0)), 0.0);
    }
}

#[test]
fn oriented_pdf_integrates_to_one_over_the_world_sphere() {
    let (width, height) = (64, 32);
    let luminance = log_normal_weights(width * height, 8);
    for frame in orientations() {
        let env = EnvMap::from_luminance(width, height, &luminance)
            .unwrap()
            .with_orientation(frame)
            .unwrap();
        let n = 512;
        let mut integral = 0.0;
        for j in 0..n {
            let z = -1.0 + 2.0 * (j as f64 + 0.5) / n as f64;
            for i in 0..n {
                let phi = 2.0 * PI * (i as f64 + 0.5) / n as f64;
                integral += env.pdf(direction(phi, z)) as f64;
            }
        }
        integral *= 2.0 * PI / n as f64 * 2.0 / n as f64;
        assert!((integral - 1.0).abs() < 5e-3, "{frame:?}: {integral}");
    }
}

#[test]
fn mitsuba_orientation_is_the_path_tracers_world_to_map() {
    // examples/pathtracer/src/env.rs: world (x, y, z) is the map's (−z, x, y).
    let world_to_map = |d: Vec3| Vec3::new(-d.z, d.x, d.y);
    let luminance = log_normal_weights(32, 10);
    let env = EnvMap::from_luminance(8, 4, &luminance).unwrap();
    let oriented = env
        .clone()
        .with_orientation(vzorek::distribution::MITSUBA_TO_WORLD)
        .unwrap();
    let mut rng = Pcg32::new(54, 0);
    for _ in 0..1000 {
        let d = Vec3::new(rng.next_f32(), rng.next_f32(), rng.next_f32()) * 2.0 - Vec3::ONE;
        assert_eq!(oriented.pixel(d), env.pixel(world_to_map(d)), "{d}");
        assert_eq!(oriented.pdf(d), env.pdf(world_to_map(d)), "{d}");
    }
}

#[test]
fn a_frame_that_is_not_orthonormal_is_an_error_naming_the_quantity() {
    use vzorek::frame::Frame;
    let env = EnvMap::from_luminance(4, 2, &[1.0; 8]).unwrap();
    let long_x = Frame {
        x: Vec3::X * 2.0,
        y: Vec3::Y,
        z: Vec3::Z,
    };
    assert!(matches!(
        env.clone().with_orientation(long_x),
        Err(Error::OutOfRange {
            what: "to_world",
            index: 0,
            value: 2.0,
            ..
        })
    ));
    let skew = Frame {
        x: Vec3::X,
        y: Vec3::new(0.6, 0.8, 0.0),
        z: Vec3::Z,
    };
    assert!(matches!(
        env.clone().with_orientation(skew),
        Err(Error::OutOfRange { index: 3, .. })
    ));
    let nan = Frame {
        x: Vec3::X,
        y: Vec3::Y,
        z: Vec3::new(0.0, 0.0, f32::NAN),
    };
    let mut kept = env.clone();
    assert!(kept.set_orientation(nan).is_err());
    assert_eq!(kept.orientation(), Frame::IDENTITY);
}
