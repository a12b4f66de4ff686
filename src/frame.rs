//! Orthonormal frames built from one vector.
//!
//! A [`Frame`] holds three orthonormal axes; the warps of [`crate::warp`] return directions
//! in a local frame whose `z` is the normal (or the lobe axis), and [`Frame::to_world`] moves
//! them into the scene. [`Frame::from_normal`] completes a unit normal to a basis with
//! glam's [`Vec3::any_orthonormal_pair`], the branchless construction of Duff, Burgess,
//! Christensen, Hery, Kensler, Liani and Villemin, *Building an Orthonormal Basis, Revisited*
//! (JCGT 2017): with `s = sign(z)`, `a = −1/(s + z)`, `b = x·y·a`, the tangents are
//! `(1 + s·x²·a, s·b, −s·x)` and `(b, s + y²·a, −y)`. It is exact at `n = ±z` and has no
//! singularity anywhere (Frisvad's 2012 version loses precision near `−z`).
//!
//! Its properties (orthonormality, right-handedness, round trips) are tested in
//! `tests/frame.rs`.
//!
//! ```
//! use glam::Vec3;
//! use vzorek::frame::Frame;
//! let n = Vec3::new(1.0, 2.0, 2.0) / 3.0;
//! let frame = Frame::from_normal(n);
//! assert!((frame.to_world(Vec3::Z) - n).length() < 1e-6);
//! let v = Vec3::new(0.3, -0.4, 0.5);
//! assert!((frame.to_world(frame.to_local(v)) - v).length() < 1e-6);
//! ```

use glam::Vec3;

/// Three orthonormal axes `x`, `y`, `z`, right-handed (`x × y = z`).
///
/// Local coordinates `(a, b, c)` stand for the world vector `a·x + b·y + c·z`.
/// The fields are public for reading; a frame built by hand from non-orthonormal axes makes
/// [`Frame::to_local`] and [`Frame::to_world`] stop being inverses.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Frame {
    /// The first tangent.
    pub x: Vec3,
    /// The second tangent.
    pub y: Vec3,
    /// The normal.
    pub z: Vec3,
}

impl Frame {
    /// The frame whose `z` axis is `n` (normalized first), with tangents from
    /// [`Vec3::any_orthonormal_pair`] (Duff et al. 2017).
    ///
    /// A zero or non-finite `n` gives the identity frame, so this never panics and never
    /// returns NaN; any other `n`, however long or short (`10⁻³⁰ · x`, `f32::MAX · y`), gives
    /// the frame around its direction.
    ///
    /// ```
    /// use glam::Vec3;
    /// use vzorek::frame::Frame;
    /// let down = Frame::from_normal(-Vec3::Z);
    /// assert_eq!(down.z, -Vec3::Z);
    /// assert_eq!(down.x.cross(down.y), down.z);
    /// assert_eq!(Frame::from_normal(Vec3::ZERO), Frame::IDENTITY);
    /// ```
    #[inline]
    pub fn from_normal(n: Vec3) -> Frame {
        Frame::from_unit_normal(unit_direction(n).unwrap_or(Vec3::Z))
    }

    /// The frame whose `z` axis is `z` itself, which the caller has already normalised with
    /// [`unit_direction`] (the BRDFs bound at a normal keep it): `Frame::from_normal(n)` is
    /// `Frame::from_unit_normal(unit_direction(n)?)` bit for bit, without normalising twice.
    #[inline]
    pub(crate) fn from_unit_normal(z: Vec3) -> Frame {
        let (x, y) = z.any_orthonormal_pair();
        Frame { x, y, z }
    }

    /// The standard basis.
    pub const IDENTITY: Frame = Frame {
        x: Vec3::X,
        y: Vec3::Y,
        z: Vec3::Z,
    };

    /// The local coordinates of the world vector `v`: `(v·x, v·y, v·z)`.
    #[inline]
    pub fn to_local(&self, v: Vec3) -> Vec3 {
        Vec3::new(v.dot(self.x), v.dot(self.y), v.dot(self.z))
    }

    /// The world vector of local coordinates `v`: `v.x·x + v.y·y + v.z·z`.
    #[inline]
    pub fn to_world(&self, v: Vec3) -> Vec3 {
        self.x * v.x + self.y * v.y + self.z * v.z
    }
}

/// `n` turned toward `toward`: `−n` when `n · toward < 0`, else `n` (also for NaN). The
/// normal a one-sided BRDF of [`crate::brdf`] is bound at to make a surface two-sided: with
/// `n = face_forward(n, wo)`, `wo` is never below the surface.
///
/// ```
/// use glam::Vec3;
/// use vzorek::frame::face_forward;
/// assert_eq!(face_forward(Vec3::Z, Vec3::new(0.3, 0.0, -0.9)), -Vec3::Z);
/// assert_eq!(face_forward(Vec3::Z, Vec3::new(0.3, 0.0, 0.9)), Vec3::Z);
/// ```
#[inline]
pub fn face_forward(n: Vec3, toward: Vec3) -> Vec3 {
    if n.dot(toward) < 0.0 { -n } else { n }
}

/// 2¹⁰⁰, the rescaling [`unit_direction`] applies when `|v|²` leaves the normal range.
const TWO_POW_100: f32 = f32::from_bits((127 + 100) << 23);

/// `v / |v|`, or `None` for a zero or non-finite `v`.
///
/// Where `|v|²` is a normal `f32` this is bit for bit `v.normalize_or_zero()`. Elsewhere glam
/// gets it wrong for finite non-zero vectors: `|v|²` overflows to ∞ for components above
/// ≈ 1.8·10¹⁹ (glam then returns zero), underflows to 0 below ≈ 10⁻²³ (zero again), and in
/// between is subnormal, with so few digits that the result is up to a few % off unit length.
/// So `v` is first scaled by 2⁻¹⁰⁰ or 2¹⁰⁰ (exactly), which brings `|v|²` into the normal
/// range for every finite non-zero `v`.
///
/// The common case, `|v|²` normal, is `normalize_or_zero`'s arithmetic written out once
/// (`v · (1/√|v|²)`): the reciprocal is then finite and positive and the result not zero, so
/// glam's checks of both, and its second `|v|²`, are skipped.
#[inline]
pub(crate) fn unit_direction(v: Vec3) -> Option<Vec3> {
    let length_squared = v.length_squared();
    if length_squared.is_normal() {
        return Some(v * (1.0 / libm::sqrtf(length_squared)));
    }
    let v = if !v.is_finite() {
        return None;
    } else if length_squared == f32::INFINITY {
        v * (1.0 / TWO_POW_100)
    } else {
        v * TWO_POW_100
    };
    let unit = v.normalize_or_zero();
    if unit == Vec3::ZERO { None } else { Some(unit) }
}

impl Default for Frame {
    fn default() -> Frame {
        Frame::IDENTITY
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The fast path of [`unit_direction`] is `normalize_or_zero` bit for bit wherever `|v|²`
    /// is normal: 10⁶ vectors with components of random sign and magnitude `2^[-60, 60)`.
    #[test]
    fn unit_direction_is_glam_normalize_where_the_squared_length_is_normal() {
        let mut rng = crate::rng::Pcg32::new(7, 12);
        let mut component = || {
            let magnitude = libm::exp2f(120.0 * rng.next_f32() - 60.0);
            if rng.next_u32() & 1 == 0 {
                magnitude
            } else {
                -magnitude
            }
        };
        let mut checked = 0;
        for _ in 0..1_000_000 {
            let v = Vec3::new(component(), component(), component());
            if !v.length_squared().is_normal() {
                continue;
            }
            let unit = unit_direction(v).expect("a normal |v|² has a direction");
            let glam = v.normalize_or_zero();
            assert_eq!(
                unit.to_array().map(f32::to_bits),
                glam.to_array().map(f32::to_bits),
                "{v}"
            );
            checked += 1;
        }
        assert!(checked > 900_000, "{checked}");
    }

    #[test]
    fn from_unit_normal_is_from_normal_of_the_unnormalised_vector() {
        for n in [
            Vec3::new(0.2, -0.1, 2.0),
            Vec3::new(-3.0, 4.0, 1e-3),
            -Vec3::Z,
        ] {
            let unit = unit_direction(n).unwrap();
            assert_eq!(Frame::from_unit_normal(unit), Frame::from_normal(n));
        }
    }
}
