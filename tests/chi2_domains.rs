//! The χ² domains: constructors validate, `locate` rejects points outside (and NaN), and
//! `locate` inverts `point_at`.

use glam::{Vec2, Vec3};
use vzorek::chi2::{Disk, Domain, Interval, SphericalZone, Triangle, UnitSquare};

#[test]
fn domain_constructors_reject_invalid_arguments() {
    assert!(Interval::new(0.0, 0.0, 10).is_err());
    assert!(Interval::new(f32::NAN, 1.0, 10).is_err());
    assert!(Interval::new(0.0, 1.0, 0).is_err());
    assert!(UnitSquare::new(0, 5).is_err());
    assert!(Disk::new(5, 0).is_err());
    assert!(Triangle::new(0, 0).is_err());
    assert!(SphericalZone::new(-1.5, 1.0, 5, 5).is_err());
    assert!(SphericalZone::new(0.5, 0.5, 5, 5).is_err());
    assert!(SphericalZone::cap(1.0).is_err());
    assert!(SphericalZone::cap(f32::NAN).is_err());
}

#[test]
fn points_outside_a_domain_or_not_finite_are_not_located() {
    let interval = Interval::new(-1.0, 2.0, 10).unwrap();
    for x in [f32::NAN, -1.1, 2.1, f32::INFINITY] {
        assert_eq!(interval.locate(x), None, "{x}");
    }
    let square = UnitSquare::new(4, 4).unwrap();
    assert_eq!(square.locate(Vec2::new(0.5, 1.1)), None);
    assert_eq!(square.locate(Vec2::new(f32::NAN, 0.5)), None);
    let disk = Disk::new(4, 4).unwrap();
    assert_eq!(disk.locate(Vec2::new(0.8, 0.8)), None);
    assert_eq!(disk.locate(Vec2::splat(f32::NAN)), None);
    let hemisphere = SphericalZone::hemisphere();
    assert_eq!(hemisphere.locate(-Vec3::Z), None);
    assert_eq!(hemisphere.locate(Vec3::Z * 1.1), None);
    assert_eq!(hemisphere.locate(Vec3::splat(f32::NAN)), None);
    let triangle = Triangle::new(4, 4).unwrap();
    assert_eq!(triangle.locate(Vec3::new(0.6, 0.6, -0.2)), None);
    assert_eq!(triangle.locate(Vec3::new(0.2, 0.2, 0.2)), None);
}

fn check_locate_inverts_point_at<D: Domain>(domain: &D, name: &str) {
    for i in 0..50 {
        for j in 0..50 {
            let (s, t) = ((i as f64 + 0.5) / 50.0, (j as f64 + 0.5) / 50.0);
            let (point, jacobian) = domain.point_at(s, t);
            assert!(jacobian > 0.0);
            let (s2, t2) = domain
                .locate(point)
                .unwrap_or_else(|| panic!("{name}: {point:?}"));
            assert!((s - s2).abs() < 1e-5, "{name}: s {s} -> {s2}");
            // 1D domains report a fixed t.
            if domain.resolution().1 > 1 {
                assert!((t - t2).abs() < 1e-5, "{name}: t {t} -> {t2}");
            }
        }
    }
}

#[test]
fn locate_inverts_point_at_for_every_domain() {
    check_locate_inverts_point_at(&Interval::new(-2.0, 3.0, 10).unwrap(), "interval");
    check_locate_inverts_point_at(&UnitSquare::new(10, 10).unwrap(), "square");
    check_locate_inverts_point_at(&Disk::new(10, 10).unwrap(), "disk");
    check_locate_inverts_point_at(&SphericalZone::sphere(), "sphere");
    check_locate_inverts_point_at(&SphericalZone::cap(0.999).unwrap(), "cap");
    check_locate_inverts_point_at(&Triangle::new(10, 10).unwrap(), "triangle");
}
