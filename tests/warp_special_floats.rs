//! Every warp of the table (`tests/support/warps.rs`) fed special floats and arbitrary bit
//! patterns, as `u`, as every parameter and as the point given to a pdf or an inverse:
//! samples are finite and inside their region with a positive, finite pdf (so never NaN, and
//! never a sample the caller must divide by 0 for: pbrt-v4 issue #313); pdfs are finite and
//! `+0` or positive everywhere (never `−0`, whose reciprocal is −∞); inverses land in `[0, 1)`
//! (or `[0, 1)²`).

#[path = "support/warps.rs"]
mod warps;

use glam::{Vec2, Vec3};
use vzorek::ONE_MINUS_EPSILON;
use vzorek::rng::Pcg32;
use warps::{Map, Params, Region, Trio, Warp, interval_contains, plane_contains, space_contains};

/// ±0, subnormals, the smallest normal, tiny and huge values, 1 − ε, 1, 1 + ε, NaN (both signs,
/// and a signalling payload), ±inf, ±max, ordinary values outside and inside `[0, 1)`, and
/// the parameter values where the warps switch formulas or clamp (exponents, cone cosines
/// next to 1, small cap heights).
const SPECIAL: [f32; 31] = [
    0.0,
    -0.0,
    f32::from_bits(1),
    f32::from_bits(0x007f_ffff),
    f32::MIN_POSITIVE,
    1.0e-30,
    1.0e-12,
    ONE_MINUS_EPSILON,
    1.0,
    1.0 + f32::EPSILON,
    f32::NAN,
    -f32::NAN,
    f32::from_bits(0x7f80_0001),
    f32::INFINITY,
    f32::NEG_INFINITY,
    f32::MAX,
    -f32::MAX,
    -1.0,
    -0.5,
    0.25,
    0.5,
    0.9,
    0.999_999,
    2.0,
    2.5,
    -7.5,
    10.0,
    1.0e3,
    1.0e6,
    1.0e9,
    1.0e30,
];

/// A warp's argument or result type, with its special values and arbitrary bit patterns.
trait Value: Copy + core::fmt::Debug {
    fn specials() -> Vec<Self>;
    fn random(rng: &mut Pcg32) -> Self;
}

impl Value for f32 {
    fn specials() -> Vec<f32> {
        SPECIAL.to_vec()
    }
    fn random(rng: &mut Pcg32) -> f32 {
        f32::from_bits(rng.next_u32())
    }
}

impl Value for Vec2 {
    fn specials() -> Vec<Vec2> {
        SPECIAL
            .iter()
            .flat_map(|&x| SPECIAL.iter().map(move |&y| Vec2::new(x, y)))
            .collect()
    }
    fn random(rng: &mut Pcg32) -> Vec2 {
        Vec2::new(f32::random(rng), f32::random(rng))
    }
}

impl Value for Vec3 {
    fn specials() -> Vec<Vec3> {
        let mut all = Vec::new();
        for &x in &SPECIAL {
            for &y in &SPECIAL {
                for &z in &SPECIAL {
                    all.push(Vec3::new(x, y, z));
                }
            }
        }
        all
    }
    fn random(rng: &mut Pcg32) -> Vec3 {
        Vec3::new(f32::random(rng), f32::random(rng), f32::random(rng))
    }
}

/// A uniform argument: in `[0, 1)` per coordinate.
trait Unit: Value {
    fn is_unit(self) -> bool;
}

impl Unit for f32 {
    fn is_unit(self) -> bool {
        (0.0..1.0).contains(&self)
    }
}

impl Unit for Vec2 {
    fn is_unit(self) -> bool {
        self.x.is_unit() && self.y.is_unit()
    }
}

/// A warp's trio with the membership test of its result type.
struct Checked<'a, U, P> {
    warp: &'a Warp,
    trio: &'a Trio<U, P>,
    contains: fn(Region, P) -> bool,
    /// Finite (and unit length, for directions) whatever the parameters.
    sane: fn(Region, P) -> bool,
}

fn finite_f32(_: Region, x: f32) -> bool {
    x.is_finite()
}

fn finite_vec2(_: Region, x: Vec2) -> bool {
    x.is_finite()
}

/// Barycentrics are finite; directions are unit to 2·10⁻⁶.
fn sane_vec3(region: Region, w: Vec3) -> bool {
    match region {
        Region::Triangle => w.is_finite(),
        _ => w.is_finite() && (w.length() - 1.0).abs() < 2e-6,
    }
}

fn assert_density(pdf: f32, what: &dyn Fn() -> String) {
    assert!(
        pdf.is_finite() && pdf.is_sign_positive(),
        "{}: pdf {pdf} (bits {:#x})",
        what(),
        pdf.to_bits()
    );
}

/// The parameter vectors of the special sweep: every combination of special values when
/// there are few enough (at most 10⁶ calls with the special arguments), otherwise every pair
/// of parameters over all special values, the others from the first valid case.
fn special_parameters(warp: &Warp, arguments: usize) -> Vec<Params> {
    let k = warp.arity;
    if k == 0 {
        return vec![vec![]];
    }
    if (SPECIAL.len() as f64).powi(k as i32) * arguments as f64 <= 1.0e6 {
        let mut all: Vec<Params> = vec![vec![]];
        for _ in 0..k {
            all = all
                .into_iter()
                .flat_map(|p| {
                    SPECIAL.iter().map(move |&s| {
                        let mut q = p.clone();
                        q.push(s);
                        q
                    })
                })
                .collect();
        }
        return all;
    }
    let base = warp.valid_cases()[0].clone();
    let mut all = Vec::new();
    for i in 0..k {
        for j in i + 1..k {
            for &a in &SPECIAL {
                for &b in &SPECIAL {
                    let mut p = base.clone();
                    p[i] = a;
                    p[j] = b;
                    all.push(p);
                }
            }
        }
    }
    all
}

impl<U: Unit, P: Value> Checked<'_, U, P> {
    fn sample_checked(&self, p: &[f32], u: U, strict: bool) {
        let x = (self.trio.sample)(p, u);
        let region = (self.warp.region)(p);
        let what = || format!("{}: sample({u:?}) = {x:?}", self.warp.label(p));
        if strict {
            assert!(
                (self.contains)(region, x),
                "{} is outside {region:?}",
                what()
            );
        } else {
            assert!((self.sane)(region, x), "{}", what());
        }
        let pdf = (self.trio.pdf)(p, x);
        assert!(pdf > 0.0 && pdf.is_finite(), "{}: pdf {pdf}", what());
    }

    fn point_checked(&self, p: &[f32], x: P) {
        let pdf = (self.trio.pdf)(p, x);
        assert_density(pdf, &|| format!("{} at {x:?}", self.warp.label(p)));
        let u = (self.trio.invert)(p, x);
        assert!(
            u.is_unit(),
            "{}: invert({x:?}) = {u:?} is not in [0, 1)",
            self.warp.label(p)
        );
    }

    /// Valid parameters, special arguments: the sample lies in its region.
    fn valid_parameters(&self) {
        for p in self.warp.valid_cases() {
            for u in U::specials() {
                self.sample_checked(&p, u, true);
            }
        }
    }

    /// Special parameters: samples are sane (and in the region when the region does not
    /// depend on the parameters), pdfs finite and not −0, inverses in the unit square.
    fn special_parameters(&self) {
        let arguments = U::specials();
        let points = P::specials();
        let valid = self.warp.valid_cases();
        let region = |p: &[f32]| (self.warp.region)(p);
        let fixed = valid.iter().all(|q| region(q) == region(&valid[0]));
        for p in special_parameters(self.warp, arguments.len().max(points.len())) {
            let strict = fixed && region(&p) == region(&valid[0]);
            for &u in &arguments {
                self.sample_checked(&p, u, strict);
            }
            for &x in &points {
                self.point_checked(&p, x);
            }
        }
    }

    /// Arbitrary bit patterns as parameters, arguments and points.
    fn random_bits(&self, seed: u64, count: usize) {
        let mut rng = Pcg32::new(seed, 3);
        for _ in 0..count {
            let p: Params = (0..self.warp.arity)
                .map(|_| f32::random(&mut rng))
                .collect();
            self.sample_checked(&p, U::random(&mut rng), false);
            self.point_checked(&p, P::random(&mut rng));
        }
    }
}

/// Binds `$c` to the [`Checked`] trio of `$warp`, typed by its map, and runs `$body`.
macro_rules! checked {
    ($warp:expr, |$c:ident| $body:expr) => {
        match &$warp.map {
            Map::Line(trio) => {
                let $c = Checked {
                    warp: $warp,
                    trio,
                    contains: interval_contains,
                    sane: finite_f32,
                };
                $body
            }
            Map::Plane(trio) => {
                let $c = Checked {
                    warp: $warp,
                    trio,
                    contains: plane_contains,
                    sane: finite_vec2,
                };
                $body
            }
            Map::Space(trio) => {
                let $c = Checked {
                    warp: $warp,
                    trio,
                    contains: space_contains,
                    sane: sane_vec3,
                };
                $body
            }
        }
    };
}

#[test]
fn samples_lie_in_their_region_with_a_positive_pdf_for_special_u() {
    for warp in &warps::warps() {
        checked!(warp, |c| c.valid_parameters());
    }
}

#[test]
fn special_parameters_give_sane_samples_finite_pdfs_and_unit_inverses() {
    for warp in &warps::warps() {
        checked!(warp, |c| c.special_parameters());
    }
}

#[test]
fn arbitrary_bit_patterns_give_sane_samples_finite_pdfs_and_unit_inverses() {
    // 2·10⁴ random bit patterns per warp (NaNs with payloads, subnormals, huge values,
    // negatives) as parameters, as `u` and as points.
    for (row, warp) in warps::warps().iter().enumerate() {
        checked!(warp, |c| c.random_bits(99 + row as u64, 20_000));
    }
}
