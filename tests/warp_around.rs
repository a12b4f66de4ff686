//! The world-space warps of `warp::around`: each is its local primitive moved by
//! `Frame::from_normal(n)` (bit for bit for the samples, to rounding for the pdfs), inverts
//! its samples, and follows its own pdf on the whole sphere by χ² for tilted axes, while
//! the local pdf read in world coordinates (the mistake the helpers exist to prevent) is
//! rejected by the same χ² test.
//!
//! χ² protocol: that of `tests/warp_chi2.rs` (Mitsuba 3's): 10⁶ samples from `Pcg32` with a
//! fixed seed per run, 51 × 101 cells of `chi2::Lobe` over the hemisphere around the axis, cells expecting < 5 samples pooled,
//! significance α = 0.01 Šidák-corrected over the `PASSING_TESTS` runs expected to pass.
#![cfg(feature = "alloc")]

use glam::{Vec2, Vec3};
use vzorek::chi2::{Chi2Test, Lobe};
use vzorek::frame::Frame;
use vzorek::rng::Pcg32;
use vzorek::warp::*;

/// The χ² runs of this file expected to pass (the Šidák test count).
const PASSING_TESTS: usize = 4;

/// Unit and non-unit normals and axes, including ±z and a degenerate one (→ +z).
fn axes() -> [Vec3; 7] {
    [
        Vec3::Z,
        -Vec3::Z,
        Vec3::new(0.0, 1.0, 0.0),
        Vec3::new(-0.36, 0.48, 0.8),
        Vec3::new(3.0, -4.0, 0.5),
        Vec3::new(1e-3, 1.0, -1e-3),
        Vec3::ZERO,
    ]
}

fn grid() -> impl Iterator<Item = Vec2> {
    (0..23).flat_map(|i| {
        (0..19).map(move |j| Vec2::new((i as f32 + 0.5) / 23.0, (j as f32 + 0.5) / 19.0))
    })
}

#[test]
fn samples_are_the_local_ones_moved_by_the_frame_and_pdfs_agree() {
    for n in axes() {
        let frame = Frame::from_normal(n);
        for u in grid() {
            let w = sample_cosine_hemisphere_around(n, u);
            assert_eq!(w, frame.to_world(sample_cosine_hemisphere(u)));
            let local = pdf_cosine_hemisphere(frame.to_local(w));
            assert!(
                (pdf_cosine_hemisphere_around(n, w) - local).abs() <= 1e-6,
                "{n} {u}"
            );
            assert!(w.dot(frame.z) > 0.0);

            let w = sample_uniform_hemisphere_around(n, u);
            assert_eq!(w, frame.to_world(sample_uniform_hemisphere(u)));
            assert_eq!(
                pdf_uniform_hemisphere_around(n, w),
                pdf_uniform_hemisphere(frame.to_local(w))
            );

            for exponent in [0.0, 1.0, 30.0, 1e4] {
                let w = sample_phong_lobe_around(n, u, exponent);
                assert_eq!(w, frame.to_world(sample_phong_lobe(u, exponent)));
                let (world, local) = (
                    pdf_phong_lobe_around(n, w, exponent),
                    pdf_phong_lobe(frame.to_local(w), exponent),
                );
                assert_eq!(world, local, "{n} {u} {exponent}");
                assert!(world > 0.0, "{n} {u} {exponent}: {w}");
            }
        }
    }
}

#[test]
fn inverses_recover_u() {
    for n in axes() {
        for u in grid() {
            let w = sample_cosine_hemisphere_around(n, u);
            assert!(
                (invert_cosine_hemisphere_around(n, w) - u).length() < 1e-4,
                "{n} {u}"
            );
            let w = sample_uniform_hemisphere_around(n, u);
            assert!(
                (invert_uniform_hemisphere_around(n, w) - u).length() < 1e-4,
                "{n} {u}"
            );
            let w = sample_phong_lobe_around(n, u, 20.0);
            assert!(
                (invert_phong_lobe_around(n, w, 20.0) - u).length() < 1e-3,
                "{n} {u}"
            );
        }
    }
}

#[test]
fn special_inputs_give_finite_results() {
    let specials = [
        Vec3::NAN,
        Vec3::INFINITY,
        Vec3::new(f32::MAX, 0.0, 0.0),
        Vec3::splat(1e-30),
        Vec3::ZERO,
    ];
    for n in specials.into_iter().chain(axes()) {
        for u in [
            Vec2::NAN,
            Vec2::splat(-1.0),
            Vec2::splat(2.0),
            Vec2::splat(0.5),
        ] {
            for w in [
                sample_cosine_hemisphere_around(n, u),
                sample_uniform_hemisphere_around(n, u),
                sample_phong_lobe_around(n, u, 50.0),
            ] {
                assert!(
                    w.is_finite() && (w.length() - 1.0).abs() < 1e-5,
                    "{n} {u}: {w}"
                );
            }
        }
        for w in specials {
            for p in [
                pdf_cosine_hemisphere_around(n, w),
                pdf_uniform_hemisphere_around(n, w),
                pdf_phong_lobe_around(n, w, 50.0),
            ] {
                assert!(p.is_finite() && p >= 0.0, "{n} {w}: {p}");
            }
            for u in [
                invert_cosine_hemisphere_around(n, w),
                invert_uniform_hemisphere_around(n, w),
                invert_phong_lobe_around(n, w, 50.0),
            ] {
                assert!(u.is_finite() && u.min_element() >= 0.0 && u.max_element() < 1.0);
            }
        }
    }
}

/// The χ² run over the hemisphere around `n` (cells aligned with it, 51 × 101, angular scale
/// `width`).
fn chi2(
    seed: u64,
    n: Vec3,
    width: f32,
    warp: impl Fn(Vec2) -> Vec3,
    pdf: impl Fn(Vec3) -> f32,
) -> bool {
    let zone = Lobe::cap(n, width, core::f32::consts::FRAC_PI_2, 51, 101).unwrap();
    let report = Chi2Test {
        seed,
        tests: PASSING_TESTS,
        ..Chi2Test::default()
    }
    .run(
        &zone,
        |rng: &mut Pcg32| warp(Vec2::new(rng.next_f32(), rng.next_f32())),
        pdf,
    );
    if std::env::var_os("CHI2_VERBOSE").is_some() {
        eprintln!(
            "{:?} {:?}, ∫pdf = {}",
            report.outcome, report.verdict, report.pdf_integral
        );
    }
    report.passed() && (report.pdf_integral - 1.0).abs() <= 1e-3
}

#[test]
fn world_forms_follow_their_pdfs_on_the_sphere() {
    let n = Vec3::new(0.6, -0.48, 0.64);
    assert!(chi2(
        1,
        n,
        1.0,
        |u| sample_cosine_hemisphere_around(n, u),
        |w| pdf_cosine_hemisphere_around(n, w)
    ));
    assert!(chi2(
        2,
        n,
        1.0,
        |u| sample_uniform_hemisphere_around(n, u),
        |w| pdf_uniform_hemisphere_around(n, w)
    ));
    let down = Vec3::new(0.1, 0.2, -1.0);
    assert!(chi2(
        3,
        down,
        1.0,
        |u| sample_cosine_hemisphere_around(down, u),
        |w| pdf_cosine_hemisphere_around(down, w)
    ));
    assert!(chi2(
        4,
        n,
        0.5,
        |u| sample_phong_lobe_around(n, u, 8.0),
        |w| pdf_phong_lobe_around(n, w, 8.0)
    ));
}

/// Negative control: the local pdf of world directions (no frame) is rejected.
#[test]
fn local_pdf_of_world_directions_is_rejected() {
    let n = Vec3::new(0.6, -0.48, 0.64);
    assert!(!chi2(
        5,
        n,
        1.0,
        |u| sample_cosine_hemisphere_around(n, u),
        pdf_cosine_hemisphere
    ));
}
