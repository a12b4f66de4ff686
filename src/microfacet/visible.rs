//! Sampling the visible normals of GGX: the spherical-cap form of Dupuy & Benyoub 2023
//! (*Sampling Visible GGX Normals with Spherical Caps*, HPG 2023), the same distribution as
//! Heitz 2018 (*Sampling the GGX Distribution of Visible Normals*, JCGT 7(4)), and its bounded
//! variant for reflection by Eto & Tokuyoshi 2023 (*Bounded VNDF Sampling for Smith–GGX
//! Reflections*, SIGGRAPH Asia 2023 Technical Communications).
//!
//! In the stretched configuration (`S⁻¹` applied, where GGX becomes the hemisphere of
//! normals, α = 1) the visible normals seen from the unit `v = S wo/|S wo|` are
//! `n = normalize(v + c)` with `c` uniform on the unit sphere, restricted to `n_z > 0`, i.e.
//! to the spherical cap `c_z > −v_z`. Sampling that cap (height `1 + v_z`) by Archimedes'
//! hat-box theorem and stretching `n` back by `S` gives the VNDF. Conversely `c` is the mirror
//! image of `v` about `n`, `c = 2 (n·v) n − v`, which makes the map exactly invertible.
//!
//! Eto & Tokuyoshi observe that the normals whose cap point `c` lies low on the sphere
//! reflect `wo` below the horizon, and lower the cap to `c_z ≥ −b` with
//! `b = k·v_z ≤ v_z`, where, with `a = min(αx, αy, 1)` and `s = 1 + |wo_xy|` (unit `wo`),
//!
//! ```text
//! k = (1 − a²) s² / (s² + a² wo_z²)                          (their eq. 5)
//! ```
//!
//! The cap is then smaller by the factor `(1 + b)/(1 + v_z)`, so the density of the normals
//! it produces is larger by the inverse factor inside it, 0 outside.

use glam::{Vec2, Vec3};

use super::Ggx;
use crate::fixed::{clamp_unit, clamp_unit_vec2};
use crate::warp::{one_minus_z, turn_fraction, unit_circle_point};

/// How visible (`wo·h`) a sampled normal must be to be returned: a margin that the density's
/// own recomputation of `wo·h` cannot round away.
const VISIBILITY_MARGIN: f32 = 1.0e-6;

/// The relative tolerance of the bounded cap's rim test: room for the rounding of the
/// sample → normal → rim test round trip, so every normal the bounded sampler returns has a
/// positive density.
const CAP_RIM_TOLERANCE: f32 = 1.0e-5;

/// The viewing direction as the VNDF uses it: `wo` with a negative `z` raised to 0 (directions
/// below the horizon see the surface from the horizon) and then normalised; `+z` for a zero
/// or non-finite `wo`.
#[inline]
fn view_direction(wo: Vec3) -> Vec3 {
    crate::frame::unit_direction(Vec3::new(wo.x, wo.y, wo.z.max(0.0))).unwrap_or(Vec3::Z)
}

/// One viewing direction's quantities, shared by sampling, density and inversion.
#[derive(Debug, Clone, Copy)]
struct View {
    /// The unit viewing direction (see [`view_direction`]).
    wo: Vec3,
    /// `|S wo|`.
    stretched_length: f32,
    /// `v = S wo / |S wo|`, the view in the stretched (hemisphere) configuration.
    stretched: Vec3,
    /// The cap's lower bound: cap points have `c_z ≥ −bound`; `v_z` for the full VNDF.
    bound: f32,
    /// `k` of the bound (1 for the full VNDF, where `bound = v_z`).
    k: f32,
}

impl Ggx {
    /// The view quantities; `bounded` selects Eto & Tokuyoshi's cap.
    #[inline]
    fn view(&self, wo: Vec3, bounded: bool) -> View {
        let wo = view_direction(wo);
        let stretched = Vec3::new(self.alpha_x * wo.x, self.alpha_y * wo.y, wo.z);
        let stretched_length = stretched.length();
        let stretched = stretched / stretched_length;
        let k = if bounded && wo.z > 0.0 {
            let a = self.alpha_x.min(self.alpha_y).min(1.0);
            let s = 1.0 + libm::sqrtf(wo.x * wo.x + wo.y * wo.y);
            let (a2, s2) = (a * a, s * s);
            (1.0 - a2) * s2 / (s2 + a2 * wo.z * wo.z)
        } else {
            1.0
        };
        View {
            wo,
            stretched_length,
            stretched,
            bound: k * stretched.z,
            k,
        }
    }

    /// A normal of the cap `c_z ≥ −bound` around the view, stretched back.
    #[inline]
    fn sample_cap(&self, view: &View, u: Vec2) -> Vec3 {
        let u = clamp_unit_vec2(u);
        // Hat box: c_z uniform in [−bound, 1]; 1 − c_z = u₂ (1 + bound) without cancellation.
        let height = 1.0 + view.bound;
        let t = u.y * height;
        let sin_theta = libm::sqrtf((t * (2.0 - t)).max(0.0));
        let ring = unit_circle_point(u.x) * sin_theta;
        // n_z = c_z + v_z = (1 − u₂)(1 + bound) + (v_z − bound) > 0, computed so.
        let nz = (height - t) + (view.stretched.z - view.bound);
        let n = Vec3::new(
            ring.x + view.stretched.x,
            ring.y + view.stretched.y,
            nz.max(0.0),
        );
        let h = Vec3::new(self.alpha_x * n.x, self.alpha_y * n.y, n.z);
        let accept = |h: Vec3| {
            let cos = view.wo.dot(h);
            h.z > 0.0
                && cos > VISIBILITY_MARGIN
                && (view.k >= 1.0 || self.inside_bounded_cap(view, h, cos))
        };
        match crate::frame::unit_direction(h) {
            Some(h) if accept(h) => h,
            // Only where `c` is within rounding of the antipode of `v` does `v + c` cancel to
            // noise, giving a normal at or past the edge of visibility (or, for the bounded
            // cap with `k ≈ 1`, whose rim passes there, past the rim); there the normal of the
            // cap's top `c = +z` stands in, which is visible and inside every cap:
            // `wo·S(v + z) = wo·S²wo/|S wo| + wo_z > 0`. The normals so replaced have
            // `n·v = |v + c|/2` at the rounding level, a probability `(n·v)²` of order 10⁻¹⁰.
            _ => self.stretch_back(view.stretched + Vec3::Z),
        }
    }

    /// `normalize(S n)`, or `+z` if that fails.
    #[inline]
    fn stretch_back(&self, n: Vec3) -> Vec3 {
        let h = Vec3::new(self.alpha_x * n.x, self.alpha_y * n.y, n.z);
        crate::frame::unit_direction(h).unwrap_or(Vec3::Z)
    }

    /// The cap point `c = 2 (n·v) n − v` of a unit normal `h` (`n = S⁻¹h / |S⁻¹h|`), or
    /// `None` when `h` is not above the surface.
    #[inline]
    fn cap_point(&self, view: &View, h: Vec3) -> Option<Vec3> {
        if h.z.is_nan() || h.z <= 0.0 {
            return None;
        }
        let n = crate::frame::unit_direction(Vec3::new(
            h.x * self.inverse_alpha_x,
            h.y * self.inverse_alpha_y,
            h.z,
        ))?;
        let v = view.stretched;
        Some(n * (2.0 * n.dot(v)) - v)
    }

    /// Whether the unit normal `h` (with `cos = wo·h > 0`) has its cap point on or above the
    /// bounded rim, `c_z ≥ −k v_z`. With `n·v = (h·wo)/(|S⁻¹h| |S wo|)`, `n_z = h_z/|S⁻¹h|`
    /// and `v_z = wo_z/|S wo|`, that is `2 (h·wo) h_z / |S⁻¹h|² ≥ (1 − k) wo_z`: every term
    /// unstretched, so the test keeps its precision for tiny α (where `S⁻¹h` would amplify the
    /// rounding of `h` by `1/α`). The relative tolerance [`CAP_RIM_TOLERANCE`] gives the
    /// normals the sampler returns at the rim itself a positive density.
    #[inline]
    fn inside_bounded_cap(&self, view: &View, h: Vec3, cos: f32) -> bool {
        if view.k >= 1.0 {
            return true;
        }
        let (x, y) = (h.x * self.inverse_alpha_x, h.y * self.inverse_alpha_y);
        let inverse_length_squared = x * x + y * y + h.z * h.z;
        let lhs = 2.0 * cos * h.z / inverse_length_squared;
        let rhs = (1.0 - view.k) * view.wo.z;
        // A non-finite |S⁻¹h|² (h almost tangent, α tiny) leaves lhs = 0: outside unless rhs = 0.
        lhs * (1.0 + CAP_RIM_TOLERANCE) >= rhs || inverse_length_squared.is_infinite() && rhs == 0.0
    }

    /// The density of the cap sampler's normal `h` per steradian:
    /// `2 max(0, wo·h) D(h) / (k wo_z + |S wo|)` inside the cap, 0 outside.
    #[inline]
    fn pdf_cap(&self, view: &View, h: Vec3, check_rim: bool) -> f32 {
        let Some(h) = crate::frame::unit_direction(h) else {
            return 0.0;
        };
        let cos = view.wo.dot(h);
        if cos.is_nan() || cos <= 0.0 || h.z <= 0.0 {
            return 0.0;
        }
        // The rim test gets `cos` widened by the margin the sampler keeps from the horizon:
        // this `cos` is recomputed from a renormalised `h` (a few ulps off the sampler's), and
        // at a grazing rim normal `cos` is small enough that those ulps exceed
        // CAP_RIM_TOLERANCE (fuzz input: α = (4.76, 0.149), u = (0, 1 − 2⁻²⁴)).
        if check_rim && !self.inside_bounded_cap(view, h, cos + VISIBILITY_MARGIN) {
            return 0.0;
        }
        let value = 2.0 * cos * self.d(h) / (view.k * view.wo.z + view.stretched_length);
        if value.is_finite() { value } else { 0.0 }
    }

    /// The `u` that [`Ggx::sample_cap`] maps to `h`.
    #[inline]
    fn invert_cap(&self, view: &View, h: Vec3) -> Vec2 {
        let Some(c) = self.cap_point(view, h) else {
            return Vec2::ZERO;
        };
        let c = c.normalize_or_zero();
        Vec2::new(
            turn_fraction(c.y, c.x),
            clamp_unit(one_minus_z(c) / (1.0 + view.bound)),
        )
    }

    /// A microfacet normal distributed as the visible normals seen from `wo`,
    ///
    /// ```text
    /// D_wo(h) = G1(wo) max(0, wo·h) D(h) / wo_z  =  2 max(0, wo·h) D(h) / (wo_z + |S wo|)
    /// ```
    ///
    /// per steradian (Heitz 2014 eq. 17; the right-hand form is defined at the horizon too),
    /// by Dupuy & Benyoub's spherical cap (see the module source): `φ = 2π u₁`,
    /// `c_z = 1 − u₂ (1 + v_z)`, `n = v + c`, `h = normalize(S n)`.
    ///
    /// `wo` need not be unit; a `wo` below the horizon is raised to it (`wo_z = 0`), a zero or
    /// non-finite one counts as `+z`. The result is a unit vector with `h_z > 0`.
    ///
    /// ```
    /// use glam::{Vec2, Vec3};
    /// use vzorek::microfacet::Ggx;
    /// let ggx = Ggx::new(0.5, 0.5)?;
    /// // Seen from the normal, u₂ = 0 is the normal itself.
    /// assert!((ggx.sample_visible_normal(Vec3::Z, Vec2::ZERO) - Vec3::Z).length() < 1e-6);
    /// # Ok::<(), vzorek::Error>(())
    /// ```
    #[inline]
    pub fn sample_visible_normal(&self, wo: Vec3, u: Vec2) -> Vec3 {
        self.sample_cap(&self.view(wo, false), u)
    }

    /// The density of [`Ggx::sample_visible_normal`] per steradian of `h`:
    /// `2 max(0, wo·h) D(h) / (wo_z + |S wo|)` (`= G1(wo) max(0, wo·h) D(h) / wo_z`).
    ///
    /// `h` is used by direction; 0 for `h_z ≤ 0`, for normals facing away from `wo`, and for
    /// zero or non-finite input. `wo` as in [`Ggx::sample_visible_normal`].
    ///
    /// ```
    /// use glam::Vec3;
    /// use vzorek::microfacet::Ggx;
    /// let ggx = Ggx::new(0.3, 0.3)?;
    /// // From the normal, D_wo(h) = D(h) h_z.
    /// let h = Vec3::new(0.1, 0.2, 0.97).normalize();
    /// assert!((ggx.pdf_visible_normal(Vec3::Z, h) - ggx.d(h) * h.z).abs() < 1e-4);
    /// # Ok::<(), vzorek::Error>(())
    /// ```
    #[inline]
    pub fn pdf_visible_normal(&self, wo: Vec3, h: Vec3) -> f32 {
        // The density is homogeneous of degree 0 in wo, so an ordinary wo needs no
        // normalisation: 2 max(0, w·ĥ) D(h) / (w_z + |S w|) with w = wo raised to the horizon.
        let w = Vec3::new(wo.x, wo.y, wo.z.max(0.0));
        let denominator = w.z + self.stretched_length(w);
        // Outside [10⁻⁸, 10¹⁸] the product `2 (w·h) D(h)` could underflow (a tiny `wo`) or
        // overflow; there the normalised view takes over.
        if !(1.0e-8..1.0e18).contains(&denominator) {
            return self.pdf_cap(&self.view(wo, false), h, false);
        }
        let length_squared = h.length_squared();
        let h = if (length_squared - 1.0).abs() <= 1.0e-5 {
            h
        } else {
            match crate::frame::unit_direction(h) {
                Some(h) => h,
                None => return 0.0,
            }
        };
        let cos = w.dot(h);
        if cos.is_nan() || cos <= 0.0 || h.z <= 0.0 {
            return 0.0;
        }
        let value = 2.0 * cos * self.d(h) / denominator;
        if value.is_finite() { value } else { 0.0 }
    }

    /// The inverse of [`Ggx::sample_visible_normal`]: with `n = S⁻¹h/|S⁻¹h|` and the cap point
    /// `c = 2 (n·v) n − v`, `u = (atan2(c_y, c_x)/2π, (1 − c_z)/(1 + v_z))`.
    ///
    /// Exact (up to rounding) for every `h` with a positive density; other `h` give the clamped
    /// `u` of their cap point, and `h_z ≤ 0` or non-finite input gives `(0, 0)`.
    #[inline]
    pub fn invert_visible_normal(&self, wo: Vec3, h: Vec3) -> Vec2 {
        self.invert_cap(&self.view(wo, false), h)
    }

    /// A normal from Eto & Tokuyoshi's bounded cap: as [`Ggx::sample_visible_normal`] with the
    /// cap lowered to `c_z ≥ −k v_z` (see the module source for `k`), which removes normals
    /// that would reflect `wo` below the horizon. Reflect `wo` about it for a direction whose
    /// density is [`Ggx::pdf_reflection_bounded`].
    ///
    /// For `wo_z = 0` or `min(αx, αy) ≥ 1`, `k` is 1 or the bound is at the equator; the
    /// result is always a unit vector with `h_z > 0`.
    ///
    /// ```
    /// use glam::{Vec2, Vec3};
    /// use vzorek::microfacet::Ggx;
    /// let ggx = Ggx::new(0.2, 0.2)?;
    /// let wo = Vec3::new(0.9, 0.0, 0.1).normalize(); // grazing
    /// let h = ggx.sample_visible_normal_bounded(wo, Vec2::new(0.3, 0.99));
    /// let wi = 2.0 * wo.dot(h) * h - wo;
    /// assert!(ggx.pdf_reflection_bounded(wo, wi) > ggx.pdf_visible_normal(wo, h) / (4.0 * wo.dot(h)));
    /// # Ok::<(), vzorek::Error>(())
    /// ```
    #[inline]
    pub fn sample_visible_normal_bounded(&self, wo: Vec3, u: Vec2) -> Vec3 {
        self.sample_cap(&self.view(wo, true), u)
    }

    /// The density of [`Ggx::sample_visible_normal_bounded`] per steradian of `h`:
    /// `2 max(0, wo·h) D(h) / (k wo_z + |S wo|)` for normals inside the bounded cap, 0 outside
    /// (and as [`Ggx::pdf_visible_normal`] for degenerate input). `wo` is normalised.
    #[inline]
    pub fn pdf_visible_normal_bounded(&self, wo: Vec3, h: Vec3) -> f32 {
        self.pdf_cap(&self.view(wo, true), h, true)
    }

    /// The inverse of [`Ggx::sample_visible_normal_bounded`]:
    /// `u = (atan2(c_y, c_x)/2π, (1 − c_z)/(1 + k v_z))`.
    #[inline]
    pub fn invert_visible_normal_bounded(&self, wo: Vec3, h: Vec3) -> Vec2 {
        self.invert_cap(&self.view(wo, true), h)
    }

    /// The density per steradian of the reflected direction `wi = 2 (wo·h) h − wo` when `h`
    /// comes from [`Ggx::sample_visible_normal_bounded`]: with `h = normalize(wo + wi)` and
    /// the Jacobian `dω_h/dω_i = 1/(4 wo·h)`,
    ///
    /// ```text
    /// p(wi) = D(h) / (2 (k wo_z + |S wo|))          (Eto & Tokuyoshi 2023, eq. 8 · ‖dh/dwi‖)
    /// ```
    ///
    /// for `h` inside the bounded cap, 0 outside — so it is the exact density on the whole
    /// sphere, also for the `wi` below the horizon the bounded sampler still produces (the
    /// paper's listing returns the formula there too, which integrates to more than one).
    /// `wo` and `wi` are used by direction; `wo` as in [`Ggx::sample_visible_normal`].
    ///
    /// ```
    /// use glam::Vec3;
    /// use vzorek::microfacet::Ggx;
    /// let ggx = Ggx::new(0.5, 0.5)?;
    /// let wo = Vec3::new(0.6, 0.0, 0.8);
    /// let mirror = Vec3::new(-0.6, 0.0, 0.8);
    /// assert!(ggx.pdf_reflection_bounded(wo, mirror) > ggx.pdf_reflection_bounded(wo, Vec3::Z));
    /// # Ok::<(), vzorek::Error>(())
    /// ```
    #[inline]
    pub fn pdf_reflection_bounded(&self, wo: Vec3, wi: Vec3) -> f32 {
        let view = self.view(wo, true);
        let Some(wi) = crate::frame::unit_direction(wi) else {
            return 0.0;
        };
        let Some(h) = crate::frame::unit_direction(view.wo + wi) else {
            return 0.0;
        };
        let cos = view.wo.dot(h);
        if cos.is_nan() || cos <= 0.0 {
            return 0.0;
        }
        let pdf_h = self.pdf_cap(&view, h, true);
        let value = pdf_h / (4.0 * cos);
        if value.is_finite() { value } else { 0.0 }
    }
}
