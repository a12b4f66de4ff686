//! Every sampler of the library behind one enum, chosen by number from JS.

use glam::{UVec2, Vec2, Vec4};
use vzorek::sampler::{
    Halton, HaltonScramble, Hammersley, Independent, LatinHypercube, Lattice, Sampler, Sobol,
    Stratified, ZSobol,
};

/// The samplers' names, in the order of their numbers.
pub const NAMES: [&str; 8] = [
    "Independent",
    "Stratified",
    "LatinHypercube",
    "Halton",
    "Hammersley",
    "Sobol",
    "ZSobol",
    "Lattice",
];

/// One of the library's samplers.
///
/// With `scramble` off: Halton uses [`HaltonScramble::None`], Stratified puts every point at
/// its stratum centre, and Sobol and Hammersley draw the plain (0, 2)-sequence / net of
/// [`vzorek::sampler::sobol_2d`] and [`vzorek::qmc::hammersley_2d`] in their first two
/// dimensions; the other samplers have no unscrambled form and ignore the flag.
#[allow(clippy::large_enum_variant)]
pub enum AnySampler {
    /// Independent uniform numbers.
    Independent(Independent),
    /// Jittered (or centred) strata.
    Stratified(Stratified),
    /// N-rooks.
    LatinHypercube(LatinHypercube),
    /// Pixel-indexed global Halton.
    Halton(Halton),
    /// Padded, shuffled, scrambled Hammersley.
    Hammersley(Hammersley),
    /// Shuffled, Owen-scrambled Sobol.
    Sobol(Sobol),
    /// Blue-noise Z-ordered Sobol.
    ZSobol(ZSobol),
    /// Rank-1 lattice.
    Lattice(Lattice),
    /// Unscrambled Sobol (0, 2)-sequence: `(spp, index, dimension)`.
    PlainSobol(u32, u32, u32),
    /// Unscrambled Hammersley net of `spp` points: `(spp, index, dimension)`.
    PlainHammersley(u32, u32, u32),
}

macro_rules! each {
    ($self:expr, $s:ident => $e:expr, { $($rest:tt)* }) => {
        match $self {
            AnySampler::Independent($s) => $e,
            AnySampler::Stratified($s) => $e,
            AnySampler::LatinHypercube($s) => $e,
            AnySampler::Halton($s) => $e,
            AnySampler::Hammersley($s) => $e,
            AnySampler::Sobol($s) => $e,
            AnySampler::ZSobol($s) => $e,
            AnySampler::Lattice($s) => $e,
            $($rest)*
        }
    };
}

impl AnySampler {
    /// Sampler number `kind` (see [`NAMES`]) for `spp` samples per pixel; `None` for an
    /// unknown number or a rejected `spp`.
    pub fn new(kind: u32, spp: u32, seed: u64, scramble: bool) -> Option<AnySampler> {
        let spp = spp.max(1);
        Some(match kind {
            0 => AnySampler::Independent(Independent::new(spp, seed).ok()?),
            1 => AnySampler::Stratified(Stratified::new(spp, seed).ok()?.with_jitter(scramble)),
            2 => AnySampler::LatinHypercube(LatinHypercube::new(spp, seed).ok()?),
            3 => {
                let h = Halton::new(spp, seed).ok()?;
                AnySampler::Halton(if scramble {
                    h
                } else {
                    h.with_scramble(HaltonScramble::None)
                })
            }
            4 if !scramble => AnySampler::PlainHammersley(spp, 0, 0),
            4 => AnySampler::Hammersley(Hammersley::new(spp, seed).ok()?),
            5 if !scramble => AnySampler::PlainSobol(spp, 0, 0),
            5 => AnySampler::Sobol(Sobol::new(spp, seed).ok()?),
            6 => AnySampler::ZSobol(ZSobol::new(spp, seed).ok()?),
            7 => AnySampler::Lattice(Lattice::new(spp, seed).ok()?),
            _ => return None,
        })
    }

    /// Starts sample `index` of `pixel`.
    pub fn start(&mut self, pixel: UVec2, index: u32) {
        each!(self, s => s.start_pixel_sample(pixel, index), {
            AnySampler::PlainSobol(_, i, d) | AnySampler::PlainHammersley(_, i, d) => {
                *i = index;
                *d = 0;
            }
        })
    }

    /// The next 2D value. The plain sets give their points in dimensions 0–1 and
    /// independent-looking hashed values after that (never used for the point panels).
    pub fn next_2d(&mut self) -> Vec2 {
        each!(self, s => s.next_2d(), {
            AnySampler::PlainSobol(_, i, d) => {
                let v = if *d == 0 {
                    let b = vzorek::sampler::sobol_2d(*i);
                    Vec2::new(vzorek::fixed::to_f32(b.x), vzorek::fixed::to_f32(b.y))
                } else {
                    fallback(*i, *d)
                };
                *d += 2;
                v
            }
            AnySampler::PlainHammersley(n, i, d) => {
                let v = if *d == 0 {
                    vzorek::qmc::hammersley_2d(*i % *n, *n)
                } else {
                    fallback(*i, *d)
                };
                *d += 2;
                v
            }
        })
    }

    /// The next 4D value.
    pub fn next_4d(&mut self) -> Vec4 {
        match self {
            AnySampler::PlainSobol(..) | AnySampler::PlainHammersley(..) => {
                let (a, b) = (self.next_2d(), self.next_2d());
                Vec4::new(a.x, a.y, b.x, b.y)
            }
            _ => each!(self, s => s.next_4d(), { _ => Vec4::ZERO }),
        }
    }

    /// The next 1D value.
    pub fn next_1d(&mut self) -> f32 {
        match self {
            AnySampler::PlainSobol(..) | AnySampler::PlainHammersley(..) => self.next_2d().x,
            _ => each!(self, s => s.next_1d(), { _ => 0.0 }),
        }
    }
}

/// Hashed values for the dimensions past the plain sets' first two.
fn fallback(index: u32, dimension: u32) -> Vec2 {
    let mut r = vzorek::rng::Pcg32::new(u64::from(index), u64::from(dimension));
    Vec2::new(r.next_f32(), r.next_f32())
}
