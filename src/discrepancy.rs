//! Star discrepancy of point sets: exact in 1D and 2D, L2-star (Warnock) in any dimension.
//!
//! The star discrepancy of `z_1 … z_N` in `[0,1)^s` is
//! `D*(z) = sup_A |m(A)/N − V(A)|` over anchored boxes `A = [0,v_1) × … × [0,v_s)`, with
//! `m(A)` the number of points in `A` and `V(A) = Π v_j`; Koksma–Hlawka bounds the integration
//! error of the point set by `V_HK(f) · D*`. The supremum is attained (as a limit) at boxes
//! whose corners are point coordinates or 1, counting points either strictly inside (the
//! volume exceeds the count) or on the closed box (the count exceeds the volume).
//!
//! Nothing here allocates. Coordinates pass through [`crate::fixed::clamp_unit`] first (NaN
//! → 0, values ≥ 1 → `ONE_MINUS_EPSILON`); an empty set has discrepancy 1 (no point covers
//! the unit box). Arithmetic is in `f64`.
//!
//! ```
//! use glam::Vec2;
//! use vzorek::discrepancy::{star_discrepancy_1d, star_discrepancy_2d};
//! // The midpoints (2i+1)/(2N) are the best 1D set: D* = 1/(2N).
//! assert_eq!(star_discrepancy_1d(&[0.125, 0.375, 0.625, 0.875]), 0.125);
//! // One point at the origin: the closed box [0,0]² holds all of it and has no volume.
//! assert_eq!(star_discrepancy_2d(&[Vec2::ZERO]), 1.0);
//! ```

use crate::Error;
use crate::fixed::clamp_unit;

#[inline]
fn coordinate(x: f32) -> f64 {
    clamp_unit(x) as f64
}

/// The exact 1D star discrepancy, `sup_t |#{x_i < t}/N − t|`, in `O(N²)` time and no
/// memory: for every point `p`, `max(p − #{x < p}/N, #{x ≤ p}/N − p)`.
///
/// For large sets use [`star_discrepancy_1d_with_scratch`] (`O(N log N)`).
///
/// ```
/// use vzorek::discrepancy::star_discrepancy_1d;
/// assert_eq!(star_discrepancy_1d(&[0.0, 0.5]), 0.5); // [0, 1/2] holds both points
/// assert_eq!(star_discrepancy_1d(&[]), 1.0);
/// ```
pub fn star_discrepancy_1d(points: &[f32]) -> f64 {
    if points.is_empty() {
        return 1.0;
    }
    let inv_n = 1.0 / points.len() as f64;
    let mut worst = 0.0f64;
    for &p in points {
        let p = coordinate(p);
        let (mut below, mut at_or_below) = (0usize, 0usize);
        for &q in points {
            let q = coordinate(q);
            below += (q < p) as usize;
            at_or_below += (q <= p) as usize;
        }
        worst = worst.max(p - below as f64 * inv_n);
        worst = worst.max(at_or_below as f64 * inv_n - p);
    }
    worst
}

/// The exact 1D star discrepancy of points sorted in increasing order, in `O(N)`:
/// `D* = 1/(2N) + max_i |x_(i) − (2i − 1)/(2N)|` (Niederreiter, *Random Number Generation
/// and Quasi-Monte Carlo Methods*, 1992, Theorem 2.6).
///
/// Unsorted input gives a meaningless (but finite) value.
///
/// ```
/// use vzorek::discrepancy::star_discrepancy_1d_sorted;
/// assert_eq!(star_discrepancy_1d_sorted(&[0.25, 0.75]), 0.25);
/// ```
pub fn star_discrepancy_1d_sorted(sorted: &[f32]) -> f64 {
    if sorted.is_empty() {
        return 1.0;
    }
    let two_n = 2.0 * sorted.len() as f64;
    let deviation = sorted
        .iter()
        .enumerate()
        .map(|(i, &x)| (coordinate(x) - (2 * i + 1) as f64 / two_n).abs())
        .fold(0.0, f64::max);
    1.0 / two_n + deviation
}

/// The exact 1D star discrepancy in `O(N log N)`: copies `points` into `scratch`, sorts them
/// there (NaN as 0) and applies [`star_discrepancy_1d_sorted`].
///
/// # Errors
/// [`Error::CapacityExceeded`] when `scratch` holds fewer than `points.len()` values.
///
/// ```
/// use vzorek::discrepancy::star_discrepancy_1d_with_scratch;
/// let mut scratch = [0.0f32; 4];
/// let d = star_discrepancy_1d_with_scratch(&[0.875, 0.125, 0.625, 0.375], &mut scratch);
/// assert_eq!(d, Ok(0.125));
/// ```
pub fn star_discrepancy_1d_with_scratch(points: &[f32], scratch: &mut [f32]) -> Result<f64, Error> {
    let n = points.len();
    if scratch.len() < n {
        return Err(Error::CapacityExceeded {
            what: "star_discrepancy_1d_with_scratch scratch",
            needed: n,
            capacity: scratch.len(),
        });
    }
    let sorted = &mut scratch[..n];
    for (slot, &p) in sorted.iter_mut().zip(points) {
        *slot = clamp_unit(p);
    }
    sorted.sort_unstable_by(f32::total_cmp);
    Ok(star_discrepancy_1d_sorted(sorted))
}

/// How many y thresholds one sweep in [`star_discrepancy_2d`] handles (stack storage).
const THRESHOLDS_PER_SWEEP: usize = 128;

/// The exact 2D star discrepancy, over every critical box `[0,X) × [0,Y)` with `X, Y` point
/// coordinates or 1, counting open and closed boxes.
///
/// Allocation-free: the y thresholds are taken 128 at a time into stack arrays, and for each
/// batch one sweep visits the distinct x values in increasing order (selecting the next one
/// by a scan), keeping per threshold the counts of swept points below and at-or-below it.
/// `O(N³/128 + N²)` time: about 0.1 s for N = 4096 in release builds, fine up to a few
/// thousand points.
///
/// ```
/// use glam::Vec2;
/// use vzorek::discrepancy::star_discrepancy_2d;
/// // 2×2 grid of cell centres: the box [0, ¼]² has volume 1/16 and 1/4 of the points.
/// let grid = [(0.25, 0.25), (0.75, 0.25), (0.25, 0.75), (0.75, 0.75)]
///     .map(|(x, y)| Vec2::new(x, y));
/// assert_eq!(star_discrepancy_2d(&grid), 0.4375);
/// ```
pub fn star_discrepancy_2d(points: &[glam::Vec2]) -> f64 {
    if points.is_empty() {
        return 1.0;
    }
    let mut worst = 0.0f64;
    let mut thresholds = [0.0f64; THRESHOLDS_PER_SWEEP];
    // The threshold Y = 1 goes with the first batch.
    thresholds[0] = 1.0;
    let mut filled = 1;
    for p in points {
        thresholds[filled] = coordinate(p.y);
        filled += 1;
        if filled == THRESHOLDS_PER_SWEEP {
            worst = worst.max(sweep_x(points, &thresholds));
            filled = 0;
        }
    }
    if filled > 0 {
        worst = worst.max(sweep_x(points, &thresholds[..filled]));
    }
    worst
}

/// The largest local discrepancy over boxes `[0,X) × [0,Y)` and `[0,X] × [0,Y]` for every
/// critical `X` and the given `Y`s.
fn sweep_x(points: &[glam::Vec2], ys: &[f64]) -> f64 {
    let inv_n = 1.0 / points.len() as f64;
    let mut below = [0u32; THRESHOLDS_PER_SWEEP];
    let mut at_or_below = [0u32; THRESHOLDS_PER_SWEEP];
    let (below, at_or_below) = (&mut below[..ys.len()], &mut at_or_below[..ys.len()]);
    let mut worst = 0.0f64;
    let mut x = points.iter().map(|p| coordinate(p.x)).fold(1.0, f64::min);
    loop {
        // Open boxes: the swept points are exactly those with px < x.
        for (&y, &count) in ys.iter().zip(below.iter()) {
            worst = worst.max(x * y - count as f64 * inv_n);
        }
        if x >= 1.0 {
            break;
        }
        // Sweep the points at x, and find the next distinct x (or 1).
        let mut next = 1.0f64;
        for p in points {
            let px = coordinate(p.x);
            if px == x {
                let py = coordinate(p.y);
                for ((&y, b), a) in ys.iter().zip(below.iter_mut()).zip(at_or_below.iter_mut()) {
                    *b += (py < y) as u32;
                    *a += (py <= y) as u32;
                }
            } else if px > x && px < next {
                next = px;
            }
        }
        // Closed boxes: the swept points are exactly those with px ≤ x.
        for (&y, &count) in ys.iter().zip(at_or_below.iter()) {
            worst = worst.max(count as f64 * inv_n - x * y);
        }
        x = next;
    }
    // X = 1 closed: every point, with py ≤ Y.
    for (&y, &count) in ys.iter().zip(at_or_below.iter()) {
        worst = worst.max(count as f64 * inv_n - y);
    }
    worst
}

/// The L2-star discrepancy `T = (∫_{[0,1]^D} (m([0,t))/N − Π t_k)² dt)^{1/2}` by Warnock's
/// formula (T. T. Warnock, *Computational investigations of low-discrepancy point sets*,
/// 1972), exactly, in `O(N²·D)` time and no memory:
///
/// `T² = 3^-D − (2^(1−D)/N) Σ_i Π_k (1 − x_ik²) + (1/N²) Σ_i Σ_j Π_k (1 − max(x_ik, x_jk))`.
///
/// ```
/// use vzorek::discrepancy::l2_star_discrepancy;
/// // One point at 0 in 1D: T² = ∫ (1 − t)² dt = 1/3.
/// assert!((l2_star_discrepancy(&[[0.0f32]]) - (1.0f64 / 3.0).sqrt()).abs() < 1e-15);
/// ```
pub fn l2_star_discrepancy<const D: usize>(points: &[[f32; D]]) -> f64 {
    if points.is_empty() {
        // No points: ∫ (Π t)² dt.
        return libm::sqrt(libm::pow(3.0, -(D as f64)));
    }
    let n = points.len() as f64;
    let mut single = 0.0f64;
    let mut pairs = 0.0f64;
    for (i, p) in points.iter().enumerate() {
        single += p
            .iter()
            .map(|&x| 1.0 - coordinate(x) * coordinate(x))
            .product::<f64>();
        pairs += p.iter().map(|&x| 1.0 - coordinate(x)).product::<f64>();
        for q in &points[i + 1..] {
            let product: f64 = p
                .iter()
                .zip(q)
                .map(|(&a, &b)| 1.0 - coordinate(a).max(coordinate(b)))
                .product();
            pairs += 2.0 * product;
        }
    }
    let d = D as i32;
    let squared =
        libm::pow(3.0, -(d as f64)) - libm::pow(2.0, (1 - d) as f64) / n * single + pairs / (n * n);
    libm::sqrt(squared.max(0.0))
}

/// [`l2_star_discrepancy`] of 2D points given as `glam::Vec2`.
///
/// ```
/// use glam::Vec2;
/// use vzorek::discrepancy::{l2_star_discrepancy, l2_star_discrepancy_2d};
/// let points = [Vec2::new(0.1, 0.7), Vec2::new(0.6, 0.2)];
/// assert_eq!(l2_star_discrepancy_2d(&points), l2_star_discrepancy(&[[0.1, 0.7], [0.6, 0.2]]));
/// ```
pub fn l2_star_discrepancy_2d(points: &[glam::Vec2]) -> f64 {
    // Vec2 and [f32; 2] have the same layout, but without unsafe a copy per point is the
    // way: evaluate the formula directly.
    if points.is_empty() {
        return 1.0 / 3.0;
    }
    let n = points.len() as f64;
    let c = |v: glam::Vec2| (coordinate(v.x), coordinate(v.y));
    let (mut single, mut pairs) = (0.0f64, 0.0f64);
    for (i, &p) in points.iter().enumerate() {
        let (px, py) = c(p);
        single += (1.0 - px * px) * (1.0 - py * py);
        pairs += (1.0 - px) * (1.0 - py);
        for &q in &points[i + 1..] {
            let (qx, qy) = c(q);
            pairs += 2.0 * (1.0 - px.max(qx)) * (1.0 - py.max(qy));
        }
    }
    let squared = 1.0 / 9.0 - single / (2.0 * n) + pairs / (n * n);
    libm::sqrt(squared.max(0.0))
}
