//! The domains the χ² harness histograms samples over.
//!
//! A [`Domain`] is parameterized by the unit square: [`Domain::point_at`] maps a parameter
//! `(s, t) ∈ [0, 1]²` to a point with the Jacobian (measure per unit parameter area), and
//! [`Domain::locate`] maps a point back, or says it is outside. The harness cuts the
//! parameter square into a grid of cells, counts samples per cell, and integrates the pdf
//! over each cell through `point_at`. The parameterizations are chosen so that the grid
//! cells have equal measure and the pdfs of the crate's warps are smooth inside them:
//!
//! | domain | point | parameter `(s, t)` | Jacobian |
//! |---|---|---|---|
//! | [`Interval`] `[a, b]` | `f32` | `s = (x − a)/(b − a)` | `b − a` |
//! | [`UnitSquare`] | `Vec2` | `(x, y)` | 1 |
//! | [`Disk`] | `Vec2` | `(r², φ/2π)` | π |
//! | [`SphericalZone`] | unit `Vec3` | `((z − z₀)/(z₁ − z₀), φ/2π)` | `2π(z₁ − z₀)` |
//! | [`Triangle`] | barycentric `Vec3` | `b₀ = 1 − √s, b₁ = t√s` | ½ |
//! | [`Lobe`] around an axis | unit `Vec3` | `(τ(1 + c)/(β² + τ), φ/2π)`, `τ = tan²(θ/2)` | `4π β²(1 + c) / ((1 + τ)² (1 + c − s)²)` |
//!
//! None of this allocates; the harness itself needs feature `alloc`.

use core::f64::consts::{PI, TAU};

use glam::{Vec2, Vec3};

use crate::Error;

/// How far outside a domain's boundary (in its own units) a point may fall and still count
/// as inside: room for the rounding of an `f32` sampler.
pub const BOUNDARY_TOLERANCE: f64 = 1.0e-6;

/// How far from 1 the length of a direction may be for a [`SphericalZone`] to accept it.
pub const UNIT_LENGTH_TOLERANCE: f64 = 1.0e-5;

/// A region parameterized by the unit square, which the χ² harness can histogram over.
pub trait Domain {
    /// A sample: `f32` on an interval, `Vec2` in the plane, `Vec3` for directions.
    type Point: Copy + core::fmt::Debug;

    /// The cell grid over the parameter square: `(columns along s, rows along t)`.
    fn resolution(&self) -> (usize, usize);

    /// The parameter `(s, t) ∈ [0, 1]²` of a point, or `None` if it is outside the domain
    /// (or not finite).
    fn locate(&self, point: Self::Point) -> Option<(f64, f64)>;

    /// The point at parameter `(s, t)` and the Jacobian of the parameterization there (the
    /// domain's measure per unit parameter area).
    fn point_at(&self, s: f64, t: f64) -> (Self::Point, f64);
}

/// Validates a grid resolution.
fn check_resolution(what: &'static str, columns: usize, rows: usize) -> Result<(), Error> {
    if columns == 0 || rows == 0 {
        return Err(Error::Empty { what });
    }
    Ok(())
}

/// `t` into `[0, 1]`, accepting [`BOUNDARY_TOLERANCE`] of overshoot on either side.
fn within_unit(t: f64) -> Option<f64> {
    if (-BOUNDARY_TOLERANCE..=1.0 + BOUNDARY_TOLERANCE).contains(&t) {
        Some(t.clamp(0.0, 1.0))
    } else {
        None
    }
}

/// `atan2(y, x)/2π` wrapped into `[0, 1)`.
fn turn_fraction(y: f64, x: f64) -> f64 {
    let t = libm::atan2(y, x) / TAU;
    if t < 0.0 { (t + 1.0).min(1.0) } else { t }
}

/// The interval `[min, max]` with `bins` equal bins; samples are `f32`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Interval {
    min: f64,
    max: f64,
    bins: usize,
}

impl Interval {
    /// `[min, max]` cut into `bins` bins. Fails if a bound is not finite, `min ≥ max`, or
    /// `bins = 0`.
    ///
    /// ```
    /// let unit = vzorek::chi2::Interval::new(0.0, 1.0, 101).unwrap();
    /// assert!(vzorek::chi2::Interval::new(1.0, 0.0, 101).is_err());
    /// # let _ = unit;
    /// ```
    pub fn new(min: f32, max: f32, bins: usize) -> Result<Interval, Error> {
        for (index, value) in [min, max].into_iter().enumerate() {
            if !value.is_finite() {
                return Err(Error::NonFinite {
                    what: "interval bound",
                    index,
                    value,
                });
            }
        }
        if min >= max {
            return Err(Error::Invalid {
                what: "interval",
                reason: "min must be below max",
            });
        }
        check_resolution("interval bins", bins, 1)?;
        Ok(Interval {
            min: min as f64,
            max: max as f64,
            bins,
        })
    }
}

impl Domain for Interval {
    type Point = f32;
    fn resolution(&self) -> (usize, usize) {
        (self.bins, 1)
    }
    fn locate(&self, x: f32) -> Option<(f64, f64)> {
        let width = self.max - self.min;
        within_unit((x as f64 - self.min) / width).map(|s| (s, 0.5))
    }
    fn point_at(&self, s: f64, _t: f64) -> (f32, f64) {
        let width = self.max - self.min;
        ((self.min + s * width) as f32, width)
    }
}

/// The unit square `[0, 1]²` with a `columns × rows` grid; samples are `Vec2`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct UnitSquare {
    columns: usize,
    rows: usize,
}

impl UnitSquare {
    /// A `columns × rows` grid over `[0, 1]²`. Fails if either is 0.
    pub fn new(columns: usize, rows: usize) -> Result<UnitSquare, Error> {
        check_resolution("square grid", columns, rows)?;
        Ok(UnitSquare { columns, rows })
    }
}

impl Domain for UnitSquare {
    type Point = Vec2;
    fn resolution(&self) -> (usize, usize) {
        (self.columns, self.rows)
    }
    fn locate(&self, p: Vec2) -> Option<(f64, f64)> {
        Some((within_unit(p.x as f64)?, within_unit(p.y as f64)?))
    }
    fn point_at(&self, s: f64, t: f64) -> (Vec2, f64) {
        (Vec2::new(s as f32, t as f32), 1.0)
    }
}

/// The unit disk, gridded in `(r², φ/2π)`: `radial × angular` cells of equal area π/cells.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Disk {
    radial: usize,
    angular: usize,
}

impl Disk {
    /// A grid of `radial` rings by `angular` wedges. Fails if either is 0.
    pub fn new(radial: usize, angular: usize) -> Result<Disk, Error> {
        check_resolution("disk grid", radial, angular)?;
        Ok(Disk { radial, angular })
    }
}

impl Domain for Disk {
    type Point = Vec2;
    fn resolution(&self) -> (usize, usize) {
        (self.radial, self.angular)
    }
    fn locate(&self, p: Vec2) -> Option<(f64, f64)> {
        let (x, y) = (p.x as f64, p.y as f64);
        let s = within_unit(x * x + y * y)?;
        Some((s, turn_fraction(y, x)))
    }
    fn point_at(&self, s: f64, t: f64) -> (Vec2, f64) {
        let r = libm::sqrt(s);
        let (sin, cos) = libm::sincos(TAU * t);
        (Vec2::new((r * cos) as f32, (r * sin) as f32), PI)
    }
}

/// The zone `z₀ ≤ z ≤ z₁` of the unit sphere, gridded in `(z, φ)` (cells of equal solid
/// angle, by Archimedes' hat-box theorem); samples are unit `Vec3`.
///
/// [`SphericalZone::sphere`], [`SphericalZone::hemisphere`] and [`SphericalZone::cap`] give the
/// usual ones. A sample whose length differs from 1 by more than [`UNIT_LENGTH_TOLERANCE`]
/// is outside the domain.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SphericalZone {
    z_min: f64,
    z_max: f64,
    z_bins: usize,
    phi_bins: usize,
}

impl SphericalZone {
    /// The zone `z_min ≤ z ≤ z_max` with `z_bins × phi_bins` cells. Fails unless
    /// `−1 ≤ z_min < z_max ≤ 1` and both counts are positive.
    pub fn new(
        z_min: f32,
        z_max: f32,
        z_bins: usize,
        phi_bins: usize,
    ) -> Result<SphericalZone, Error> {
        for (index, value) in [z_min, z_max].into_iter().enumerate() {
            if !(-1.0..=1.0).contains(&value) {
                return Err(Error::OutOfRange {
                    what: "spherical zone bound",
                    index,
                    value,
                    min: -1.0,
                    max: 1.0,
                });
            }
        }
        if z_min >= z_max {
            return Err(Error::Invalid {
                what: "spherical zone",
                reason: "z_min must be below z_max",
            });
        }
        check_resolution("spherical zone grid", z_bins, phi_bins)?;
        Ok(SphericalZone {
            z_min: z_min as f64,
            z_max: z_max as f64,
            z_bins,
            phi_bins,
        })
    }

    /// The whole sphere at Mitsuba 3's resolution, 51 (in z) × 101 (in φ).
    pub fn sphere() -> SphericalZone {
        SphericalZone {
            z_min: -1.0,
            z_max: 1.0,
            z_bins: 51,
            phi_bins: 101,
        }
    }

    /// The upper hemisphere `z ≥ 0`, 51 × 101 cells.
    pub fn hemisphere() -> SphericalZone {
        SphericalZone {
            z_min: 0.0,
            z_max: 1.0,
            z_bins: 51,
            phi_bins: 101,
        }
    }

    /// The cap `z ≥ cos_theta_max` around `+z`, 51 × 101 cells. Fails unless
    /// `−1 ≤ cos_theta_max < 1`.
    pub fn cap(cos_theta_max: f32) -> Result<SphericalZone, Error> {
        SphericalZone::new(cos_theta_max, 1.0, 51, 101)
    }
}

/// `z / length`, taken near the poles from `x² + y²` (where an `f32` `z` has lost digits):
/// `1 − z = (x² + y²)/(1 + z)` for unit vectors.
fn precise_z(x: f64, y: f64, z: f64, length: f64) -> f64 {
    let z = z / length;
    let ring = (x * x + y * y) / (length * length);
    if z > 0.5 {
        1.0 - ring / (1.0 + z)
    } else if z < -0.5 {
        ring / (1.0 - z) - 1.0
    } else {
        z
    }
}

impl Domain for SphericalZone {
    type Point = Vec3;
    fn resolution(&self) -> (usize, usize) {
        (self.z_bins, self.phi_bins)
    }
    fn locate(&self, w: Vec3) -> Option<(f64, f64)> {
        let (x, y, z) = (w.x as f64, w.y as f64, w.z as f64);
        let length = libm::sqrt(x * x + y * y + z * z);
        if length.is_nan() || (length - 1.0).abs() > UNIT_LENGTH_TOLERANCE {
            return None;
        }
        let s = within_unit((precise_z(x, y, z, length) - self.z_min) / (self.z_max - self.z_min))?;
        Some((s, turn_fraction(y, x)))
    }
    fn point_at(&self, s: f64, t: f64) -> (Vec3, f64) {
        let height = self.z_max - self.z_min;
        let z = (self.z_min + s * height).clamp(-1.0, 1.0);
        let r = libm::sqrt((1.0 - z) * (1.0 + z));
        let (sin, cos) = libm::sincos(TAU * t);
        (
            Vec3::new((r * cos) as f32, (r * sin) as f32, z as f32),
            TAU * height,
        )
    }
}

/// The reference triangle in barycentrics `(b₀, b₁, b₂)`, `bᵢ ≥ 0`, `Σ bᵢ = 1`, gridded
/// through the classic equal-area map `b₀ = 1 − √s`, `b₁ = t√s` (cells of area 1/(2·cells)).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Triangle {
    columns: usize,
    rows: usize,
}

impl Triangle {
    /// A `columns × rows` grid over the parameter square. Fails if either is 0.
    pub fn new(columns: usize, rows: usize) -> Result<Triangle, Error> {
        check_resolution("triangle grid", columns, rows)?;
        Ok(Triangle { columns, rows })
    }
}

impl Domain for Triangle {
    type Point = Vec3;
    fn resolution(&self) -> (usize, usize) {
        (self.columns, self.rows)
    }
    fn locate(&self, b: Vec3) -> Option<(f64, f64)> {
        let (b0, b1, b2) = (b.x as f64, b.y as f64, b.z as f64);
        let tolerant = -BOUNDARY_TOLERANCE;
        if !(b0 >= tolerant && b1 >= tolerant && b2 >= tolerant)
            || (b0 + b1 + b2 - 1.0).abs() > BOUNDARY_TOLERANCE
        {
            return None;
        }
        let root_s = (1.0 - b0).clamp(0.0, 1.0);
        let t = if root_s > 0.0 {
            within_unit(b1 / root_s)?
        } else {
            0.0
        };
        Some((root_s * root_s, t))
    }
    fn point_at(&self, s: f64, t: f64) -> (Vec3, f64) {
        let root_s = libm::sqrt(s);
        let (b0, b1) = (1.0 - root_s, t * root_s);
        (Vec3::new(b0 as f32, b1 as f32, (1.0 - b0 - b1) as f32), 0.5)
    }
}

/// The unit sphere, or a cap of it, gridded around an `axis` for a lobe of angular scale
/// `width`: with `θ` the angle from the axis, `τ = tan²(θ/2)`, `β = tan(width/2)` and
/// `τ_max = tan²(θ_max/2)` of the cap (∞ for the whole sphere), the parameter is
/// `s = τ (1 + c)/(β² + τ)` with `c = β²/τ_max`, and `t = φ/2π` around the axis. Cells are
/// fine near the axis and coarse far from it, so peaked densities (GGX at α = 0.01, a Phong
/// lobe of exponent 10⁴) are histogrammed at their own scale without losing their tails, and
/// the cap's rim (a hemisphere's horizon) is a cell boundary.
///
/// With `τ = β² s/(1 + c − s)` the Jacobian is
/// `dω/(ds dt) = 2π · 2/(1 + τ)² · β²(1 + c)/(1 + c − s)²`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Lobe {
    /// Rows: the tangents and the axis (`[x, y, z]`, each a unit vector in f64).
    frame: [[f64; 3]; 3],
    beta_squared: f64,
    /// `c = β²/τ_max`.
    cap: f64,
    radial_bins: usize,
    angular_bins: usize,
}

impl Lobe {
    /// The whole sphere around `axis` (normalised) at angular scale `width` in radians,
    /// `(0, π)`, with `radial_bins × angular_bins` cells. Fails for a zero or non-finite axis,
    /// a width outside `(0, π)`, or a zero count.
    ///
    /// ```
    /// use glam::Vec3;
    /// let lobe = vzorek::chi2::Lobe::new(Vec3::Z, 0.02, 51, 101).unwrap();
    /// assert!(vzorek::chi2::Lobe::new(Vec3::ZERO, 0.02, 51, 101).is_err());
    /// # let _ = lobe;
    /// ```
    pub fn new(
        axis: Vec3,
        width: f32,
        radial_bins: usize,
        angular_bins: usize,
    ) -> Result<Lobe, Error> {
        Lobe::cap(
            axis,
            width,
            core::f32::consts::PI,
            radial_bins,
            angular_bins,
        )
    }

    /// As [`Lobe::new`] over the cap `θ ≤ theta_max` only (`π/2`: the hemisphere around the
    /// axis). Fails, further, for `theta_max` outside `(0, π]`.
    pub fn cap(
        axis: Vec3,
        width: f32,
        theta_max: f32,
        radial_bins: usize,
        angular_bins: usize,
    ) -> Result<Lobe, Error> {
        let Some(z) = crate::frame::unit_direction(axis) else {
            return Err(Error::Invalid {
                what: "lobe axis",
                reason: "must be non-zero and finite",
            });
        };
        for (index, value) in [width, theta_max].into_iter().enumerate() {
            let pi = core::f32::consts::PI;
            let valid = value > 0.0 && (value < pi || (index == 1 && value == pi));
            if !valid {
                return Err(Error::OutOfRange {
                    what: "lobe width and cap angle",
                    index,
                    value,
                    min: 0.0,
                    max: pi,
                });
            }
        }
        check_resolution("lobe grid", radial_bins, angular_bins)?;
        // A frame in f64: Duff et al.'s tangents of the f64 axis.
        let (zx, zy, zz) = (z.x as f64, z.y as f64, z.z as f64);
        let length = libm::sqrt(zx * zx + zy * zy + zz * zz);
        let (zx, zy, zz) = (zx / length, zy / length, zz / length);
        let sign = if zz >= 0.0 { 1.0 } else { -1.0 };
        let a = -1.0 / (sign + zz);
        let b = zx * zy * a;
        let x = [1.0 + sign * zx * zx * a, sign * b, -sign * zx];
        let y = [b, sign + zy * zy * a, -zy];
        let beta = libm::tan(width as f64 / 2.0);
        let cap = if theta_max == core::f32::consts::PI {
            0.0
        } else {
            let t = libm::tan(theta_max as f64 / 2.0);
            beta * beta / (t * t)
        };
        Ok(Lobe {
            frame: [x, y, [zx, zy, zz]],
            beta_squared: beta * beta,
            cap,
            radial_bins,
            angular_bins,
        })
    }
}

impl Domain for Lobe {
    type Point = Vec3;
    fn resolution(&self) -> (usize, usize) {
        (self.radial_bins, self.angular_bins)
    }
    fn locate(&self, w: Vec3) -> Option<(f64, f64)> {
        let v = [w.x as f64, w.y as f64, w.z as f64];
        let length = libm::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
        if length.is_nan() || (length - 1.0).abs() > UNIT_LENGTH_TOLERANCE {
            return None;
        }
        let dot = |row: &[f64; 3]| (row[0] * v[0] + row[1] * v[1] + row[2] * v[2]) / length;
        let (x, y, z) = (
            dot(&self.frame[0]),
            dot(&self.frame[1]),
            dot(&self.frame[2]),
        );
        // τ = tan²(θ/2) = (x² + y²)/(1 + z)² = (1 − z)/(1 + z).
        let tau = if z > 0.0 {
            (x * x + y * y) / ((1.0 + z) * (1.0 + z))
        } else {
            (1.0 - z) / (1.0 + z)
        };
        let s = if tau.is_finite() {
            tau * (1.0 + self.cap) / (self.beta_squared + tau)
        } else if self.cap == 0.0 {
            1.0
        } else {
            return None;
        };
        Some((within_unit(s)?, turn_fraction(y, x)))
    }
    fn point_at(&self, s: f64, t: f64) -> (Vec3, f64) {
        let gap = 1.0 + self.cap - s;
        let tau = self.beta_squared * s / gap;
        let cos = (1.0 - tau) / (1.0 + tau);
        let sin = 2.0 * libm::sqrt(tau) / (1.0 + tau);
        let (sp, cp) = libm::sincos(TAU * t);
        let local = [sin * cp, sin * sp, cos];
        let f = &self.frame;
        let world = |i: usize| f[0][i] * local[0] + f[1][i] * local[1] + f[2][i] * local[2];
        let jacobian =
            TAU * 2.0 / ((1.0 + tau) * (1.0 + tau)) * self.beta_squared * (1.0 + self.cap)
                / (gap * gap);
        (
            Vec3::new(world(0) as f32, world(1) as f32, world(2) as f32),
            jacobian,
        )
    }
}
