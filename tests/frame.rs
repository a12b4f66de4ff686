//! Orthonormality and round trips of `Frame::from_normal`.

use glam::Vec3;
use vzorek::frame::Frame;
use vzorek::rng::Pcg32;
use vzorek::warp::sample_uniform_sphere;

fn orthonormality_error(f: &Frame) -> f32 {
    let dots = [f.x.dot(f.y), f.y.dot(f.z), f.z.dot(f.x)];
    let lengths = [f.x.length() - 1.0, f.y.length() - 1.0, f.z.length() - 1.0];
    let handed = (f.x.cross(f.y) - f.z).length();
    dots.iter()
        .chain(lengths.iter())
        .map(|e| e.abs())
        .fold(handed, f32::max)
}

#[test]
fn frames_are_orthonormal_and_right_handed_for_a_million_normals_including_near_the_poles() {
    let mut rng = Pcg32::new(3, 1);
    let mut worst = 0.0f32;
    for i in 0..1_000_000u32 {
        let u = glam::Vec2::new(rng.next_f32(), rng.next_f32());
        let mut n = sample_uniform_sphere(u);
        if i % 4 == 0 {
            // Near ±z: tilt by at most ~1e-3 .. 1e-7.
            let tilt = 10f32.powi(-(3 + (i / 4 % 5) as i32));
            let sign = if i % 8 == 0 { 1.0 } else { -1.0 };
            n = Vec3::new(n.x * tilt, n.y * tilt, sign).normalize();
        }
        let f = Frame::from_normal(n);
        worst = worst.max(orthonormality_error(&f));
        assert!((f.z - n).length() < 1e-6);
    }
    assert!(worst <= 1e-6, "worst orthonormality error {worst}");
}

#[test]
fn frames_are_exact_at_plus_and_minus_z() {
    for n in [Vec3::Z, -Vec3::Z, Vec3::new(0.0, 0.0, -0.0) - Vec3::Z] {
        let f = Frame::from_normal(n);
        assert_eq!(orthonormality_error(&f), 0.0, "{n}");
        assert_eq!(f.z, n.normalize());
    }
}

#[test]
fn to_local_and_to_world_are_inverse_and_local_z_is_the_normal() {
    let mut rng = Pcg32::new(4, 2);
    for _ in 0..10_000 {
        let n = sample_uniform_sphere(glam::Vec2::new(rng.next_f32(), rng.next_f32()));
        let v = Vec3::new(
            rng.next_f32() - 0.5,
            rng.next_f32() - 0.5,
            rng.next_f32() - 0.5,
        );
        let f = Frame::from_normal(n);
        assert!((f.to_world(f.to_local(v)) - v).length() < 1e-6);
        assert!((f.to_local(f.to_world(v)) - v).length() < 1e-6);
        assert!((f.to_local(n) - Vec3::Z).length() < 1e-6);
    }
}

#[test]
fn zero_nan_infinite_tiny_and_huge_normals_give_a_finite_orthonormal_frame() {
    for n in [
        Vec3::ZERO,
        Vec3::splat(f32::NAN),
        Vec3::new(f32::INFINITY, 0.0, 0.0),
        Vec3::new(1e-30, 0.0, 0.0),
        Vec3::new(f32::MAX, f32::MAX, 0.0),
        Vec3::new(0.0, 0.0, -3.0),
    ] {
        let f = Frame::from_normal(n);
        assert!(f.x.is_finite() && f.y.is_finite() && f.z.is_finite(), "{n}");
        assert!(orthonormality_error(&f) <= 1e-6, "{n}: {f:?}");
    }
}
