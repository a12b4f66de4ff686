//! [`EnvMap`]: importance sampling of directions by a latitude–longitude environment map.
//!
//! See [`EnvMap`] for the conventions and the frames.

use core::f64::consts::PI;

use glam::{UVec2, Vec2, Vec3};

use super::discrete2d::Discrete2D;
use super::grid::{F32Grid, RgbGrid};
use super::storage::{CdfStorage, CdfStorageMut};
use super::validate::{check_shape, offset_index, pixel_of_channel, validate_f32, validate_pixels};
use crate::Error;
use crate::fixed::{INV_2_POW_32, from_f32};
use crate::frame::{Frame, unit_direction};

/// What [`EnvMap::sample`] returns.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EnvMapSample {
    /// The unit direction sampled, in the world frame (pointing away from the origin, towards
    /// the environment).
    pub direction: Vec3,
    /// Density of `direction` per steradian.
    pub pdf: f32,
    /// The pixel `(column, row)` it came from: look the radiance up there, at
    /// [`EnvMap::texel_index`]`(pixel)` of a row-major image.
    pub pixel: UVec2,
}

/// Importance sampling of directions by a `width × height` latitude–longitude map, stored in
/// `S`, oriented in the world by a [`Frame`].
///
/// # Frames
///
/// Three frames meet at an environment map; each function works in one of them:
///
/// | frame | what it is | functions |
/// |---|---|---|
/// | **world** | the renderer's scene frame | every method taking or returning a direction: [`sample`](Self::sample), [`sample_bits`](Self::sample_bits), [`pdf`](Self::pdf), [`invert`](Self::invert), [`pixel`](Self::pixel), [`texel_direction`](Self::texel_direction), [`texel_position`](Self::texel_position) |
/// | **map** | the lat-long convention below (+z up, φ from +x toward +y) | the free functions [`latlong_texel_direction`] / [`latlong_texel_position`] (no map, no orientation yet) |
/// | **shading** | a surface's local frame, z = normal | none: the map knows no surface. A caller with a BRDF sample in local coordinates moves it to the world first (`frame.to_world(wi)`), then asks [`pdf`](Self::pdf) |
///
/// The map's orientation ([`with_orientation`](Self::with_orientation), identity by
/// default) is Mitsuba 3's `to_world` / PBRT-v4's `renderFromLight` for the map: it takes
/// map directions to world ones (`world = x·m.x + y·m.y + z·m.z` with the frame's axes), and
/// any orthonormal frame is allowed, mirrored ones included. A rotation or mirror keeps solid
/// angle, so the pdf per steradian of a world direction is the map's pdf of the map direction
/// it comes from: `pdf(to_world(m)) = pdf_map(m)`. [`MITSUBA_TO_WORLD`] is the orientation
/// that reads a lat-long image as Mitsuba 3's `envmap` (and Blender) do, with y up.
///
/// # Conventions (in the map frame)
///
/// * **Up is +z.** `θ ∈ [0, π]` is the polar angle from +z, `z = cos θ`.
/// * **φ** `= atan2(y, x)` wrapped into `[0, 2π)`: φ = 0 on +x, increasing towards +y
///   (counter-clockwise seen from above).
/// * **Handedness.** Seen from inside the sphere (from the origin), with +z up, φ grows to
///   the viewer's *left* (this is pbrt-v3's frame). Mitsuba 3's `envmap` (and Blender's
///   equirectangular lookup) grow u to the right: its frame is this one mirrored, with its
///   direction `(x, y, z)` (y up, u = 0 toward −z, u = ¼ toward +x) at this map's
///   `(−z, x, y)`: the orientation [`MITSUBA_TO_WORLD`]. Any orthogonal world ↔ map
///   transform, proper or not, keeps densities per steradian, so a renderer gives the map its
///   orientation rather than restating the angles.
/// * **Pixel `(column, row)`** of a `width × height` map, row-major with row 0 at the top,
///   covers `φ ∈ [2π·column/W, 2π·(column+1)/W)` and `θ ∈ [π·row/H, π·(row+1)/H]`. Its centre
///   is at `((column + ½)/W, (row + ½)/H)` in `(φ/2π, θ/π)`: texel *centres* sit half a texel
///   in from the edges, and a direction is looked up by `⌊φ/2π · W⌋, ⌊θ/π · H⌋` (nearest,
///   no filtering), the same cell the sampler drew it from. (pbrt-v3 issues #62 and #63 were
///   a half-texel shift between lookup and sampling, and density leaking at the poles.)
/// * **Solid angle.** Pixel `(c, r)` subtends exactly `Ω_r = (2π/W)(cos θ_r − cos θ_{r+1}) =
///   (4π/W) sin(π/2H) · sin θ_centre(r)`, so the weights `L · sin θ_centre(r)` are
///   proportional to `L · Ω`: the **rows at the poles** are small, positive-area caps cut
///   into wedges, neither dropped nor inflated. A direction exactly on the axis (x = y = 0,
///   either sign of zero) looks up column 0.
/// * **Inside a pixel** the direction is uniform in solid angle (φ linear, `cos θ` linear), so
///   the density per steradian is constant over the pixel, `pdf = pmf(c, r) / Ω_r`, finite at
///   the poles (no `1/sin θ`), and `L / pdf` is the same for every sample of one map:
///   sampling a piecewise-constant map this way integrates it with zero variance.
///
/// The weights are `luminance × sin θ_centre(row)` (∝ the pixel's solid angle), sampled as a
/// [`Discrete2D`](super::Discrete2D) (row by the marginal, column by the conditional), then
/// uniformly in solid angle inside the pixel. Storage:
/// [`storage_words_2d`](super::storage_words_2d)`(width, height)` words.
///
/// # Storage
///
/// `S:` [`CdfStorage`] is where the words live: `&mut [u32]` ([`new_in`](Self::new_in),
/// [`from_rgb_in`](Self::from_rgb_in)), owned const-capacity [`EnvMapOwned<N>`]
/// ([`new_owned`](Self::new_owned), seen unsized as [`EnvMapView`]), `Vec<u32>` with
/// feature `alloc` ([`from_luminance`](Self::from_luminance), [`from_rgb`](Self::from_rgb)),
/// or a read-only `&[u32]` / `&'static [u32]` table written by an earlier build
/// ([`from_table`](Self::from_table)).
///
/// ```
/// use glam::Vec2;
/// use vzorek::distribution::{EnvMap, storage_words_2d};
/// // 4 × 2: a bright sky (row 0) over a dark ground.
/// let luminance = [4.0, 4.0, 4.0, 4.0, 1.0, 1.0, 1.0, 1.0];
/// let mut buffer = [0u32; storage_words_2d(4, 2)];
/// let env = EnvMap::new_in(4, 2, &luminance, &mut buffer[..]).unwrap();
/// let s = env.sample(Vec2::new(0.3, 0.5));
/// assert!(s.direction.z > 0.0 && s.pixel.y == 0);
/// assert!((s.pdf - env.pdf(s.direction)).abs() < 1e-5);
/// // L / pdf = ∫ L dω = 2π (4 + 1) for every sample.
/// let estimate = 4.0 / s.pdf;
/// assert!((estimate - 10.0 * core::f32::consts::PI).abs() < 1e-3);
/// ```
#[derive(Clone, Debug)]
pub struct EnvMap<S: ?Sized> {
    /// Map → world; `None` for the identity, which then costs nothing and keeps every
    /// direction's bits.
    to_world: Option<Frame>,
    cells: Discrete2D<S>,
}

/// The orientation (map → world, for [`EnvMap::with_orientation`]) that reads a lat-long
/// image as Mitsuba 3's `envmap` plugin and Blender's equirectangular lookup do, with world
/// +y up: the map's +z (up) is world +y, its φ = 0 (+x) is world −z, and its φ = π/2 (+y) is
/// world +x. A mirror (`x × y = −z`): Mitsuba's u grows to the right seen from inside, this
/// map's φ to the left.
///
/// ```
/// use glam::{Vec2, Vec3};
/// use vzorek::distribution::{EnvMap, MITSUBA_TO_WORLD, storage_words_2d};
/// let mut buffer = [0u32; storage_words_2d(8, 4)];
/// let env = EnvMap::new_in(8, 4, &[1.0; 32], &mut buffer[..]).unwrap()
///     .with_orientation(MITSUBA_TO_WORLD).unwrap();
/// // The top edge of the image is up (+y); its left edge, at mid height, is −z; a quarter of
/// // the way across is +x (Mitsuba's u = ¼).
/// assert!((env.texel_direction(Vec2::new(3.0, 0.0)) - Vec3::Y).length() < 1e-6);
/// assert!((env.texel_direction(Vec2::new(0.0, 2.0)) + Vec3::Z).length() < 1e-6);
/// assert!((env.texel_direction(Vec2::new(2.0, 2.0)) - Vec3::X).length() < 1e-6);
/// ```
pub const MITSUBA_TO_WORLD: Frame = Frame {
    x: Vec3::NEG_Z,
    y: Vec3::X,
    z: Vec3::Y,
};

/// Checks that `frame` is orthonormal (unit axes, pairwise orthogonal, within 10⁻⁵), naming
/// the first bad quantity: `to_world[0..3]` the axes' lengths, `to_world[3..6]` the dot
/// products `x·y`, `x·z`, `y·z`.
fn check_orientation(frame: &Frame) -> Result<(), Error> {
    const TOLERANCE: f32 = 1e-5;
    let (x, y, z) = (frame.x, frame.y, frame.z);
    let lengths = [x.length(), y.length(), z.length()];
    let dots = [x.dot(y), x.dot(z), y.dot(z)];
    for (index, &value) in lengths.iter().chain(dots.iter()).enumerate() {
        let target = if index < 3 { 1.0 } else { 0.0 };
        // NaN fails `is_some_and`, as an axis that is not finite must.
        let close = (value - target).abs();
        if !close.partial_cmp(&TOLERANCE).is_some_and(|o| o.is_le()) {
            return Err(Error::OutOfRange {
                what: "to_world",
                index,
                value,
                min: target - TOLERANCE,
                max: target + TOLERANCE,
            });
        }
    }
    Ok(())
}

/// An [`EnvMap`] in owned, const-capacity storage of `N` words
/// ([`storage_words_2d`](super::storage_words_2d)`(width, height)`).
pub type EnvMapOwned<const N: usize> = EnvMap<heapless::Vec<u32, N>>;

/// The unsized view of an [`EnvMapOwned`], independent of `N`: `let view: &EnvMapView =
/// &owned;` (or [`EnvMap::as_view`]).
pub type EnvMapView = EnvMap<heapless::VecView<u32>>;

/// `cos(π · k / height)`, exact at the poles.
fn boundary_cos(k: usize, height: usize) -> f64 {
    if k == 0 {
        1.0
    } else if k >= height {
        -1.0
    } else {
        libm::cos(PI * k as f64 / height as f64)
    }
}

/// `(φ / 2π · W, cos θ)` of a direction, or `None` if it is zero or not finite.
fn spherical(direction: Vec3, width: usize) -> Option<(f64, f64)> {
    let (x, y, z) = (direction.x as f64, direction.y as f64, direction.z as f64);
    let length = libm::sqrt(x * x + y * y + z * z);
    if !(length > 0.0 && length.is_finite()) {
        return None;
    }
    // `+ 0.0` turns -0 into +0, so the poles (x = y = ±0) get φ = 0, column 0.
    let mut phi = libm::atan2(y + 0.0, x + 0.0);
    if phi < 0.0 {
        phi += 2.0 * PI;
    }
    let column = phi / (2.0 * PI) * width as f64;
    Some((column, (z / length).clamp(-1.0, 1.0)))
}

/// The unit direction through continuous texel coordinates `texel` of a `width × height`
/// lat-long map in [`EnvMap`]'s frame, before any map exists (to generate one, say);
/// [`EnvMap::texel_direction`] documents it. `(0, 0)` is the top-left corner:
/// `φ = 2π·texel.x/W`, `θ = π·texel.y/H` (clamped to `[0, π]`), direction
/// `(sin θ cos φ, sin θ sin φ, cos θ)`; a non-finite coordinate counts as 0, a zero width or
/// height as 1.
pub fn latlong_texel_direction(texel: Vec2, width: usize, height: usize) -> Vec3 {
    let finite = |v: f32| if v.is_finite() { v as f64 } else { 0.0 };
    let (width, height) = (width.max(1) as f64, height.max(1) as f64);
    let phi = 2.0 * PI * finite(texel.x) / width;
    let theta = (PI * finite(texel.y) / height).clamp(0.0, PI);
    let (sin_theta, cos_theta) = libm::sincos(theta);
    let (sin_phi, cos_phi) = libm::sincos(phi);
    Vec3::new(
        (sin_theta * cos_phi) as f32,
        (sin_theta * sin_phi) as f32,
        cos_theta as f32,
    )
}

/// The inverse of [`latlong_texel_direction`]: `(φ/2π · W, θ/π · H)` of `direction` (any
/// length), `x ∈ [0, W)`, `y ∈ [0, H]`; `None` for a zero or non-finite direction (or a
/// zero width or height).
pub fn latlong_texel_position(direction: Vec3, width: usize, height: usize) -> Option<Vec2> {
    if width == 0 || height == 0 {
        return None;
    }
    let (column, cos_theta) = spherical(direction, width)?;
    let row = libm::acos(cos_theta) / PI * height as f64;
    // φ just below 2π can round up to W in f32; keep x inside [0, W).
    let below_width = f32::from_bits((width as f32).to_bits() - 1);
    Some(Vec2::new((column as f32).min(below_width), row as f32))
}

/// `sin θ_centre(row)`, the row factor that makes luminance × it ∝ luminance × solid angle.
fn row_factor(height: usize) -> impl Fn(usize) -> f64 {
    move |row| libm::sin(PI * (row as f64 + 0.5) / height as f64)
}

impl<S: CdfStorageMut> EnvMap<S> {
    /// Builds from the luminance of each pixel (row-major, `width × height`).
    ///
    /// # Errors
    ///
    /// - [`Error::Empty`]: a zero width or height.
    /// - [`Error::SizeMismatch`]: `luminance.len() ≠ width · height`.
    /// - [`Error::NonFinite`] / [`Error::Negative`]: naming the first bad `pixels[index]`.
    /// - [`Error::ZeroTotal`]: every pixel is black.
    /// - [`Error::CapacityExceeded`]: `storage` holds fewer than
    ///   [`storage_words_2d`](super::storage_words_2d)`(width, height)` words.
    ///
    /// Each row is checked as it is built, so a borrowed `storage` may hold the rows before
    /// a bad value when this fails.
    pub fn new_in(
        width: usize,
        height: usize,
        luminance: &[f32],
        storage: S,
    ) -> Result<Self, Error> {
        // Each row is checked as it is built, while it is in cache.
        let grid = F32Grid::new("pixels", width, height, luminance, false)?;
        let cells = Discrete2D::from_grid(width, height, storage, &grid, row_factor(height))?;
        Ok(Self {
            to_world: None,
            cells,
        })
    }

    /// Builds from linear RGB pixels (row-major); the weight is the Rec. 709 luminance
    /// `0.2126 R + 0.7152 G + 0.0722 B`, computed in `f64` and rounded to `f32` (a positive
    /// luminance below the smallest `f32` becomes it, so every lit pixel stays reachable). A
    /// bad channel is reported as `pixels[index]` with its value.
    ///
    /// **Cost.** Two passes per row while it is in cache: one computes the luminances into the
    /// row's start words, checks the channels (an OR of their bit patterns) and sums the
    /// luminances; the other writes the starts over the luminances with the guide. Then the
    /// marginal, over the rows' sums. To build rows on several threads, see
    /// [`Discrete2DBuilder`](super::Discrete2DBuilder).
    ///
    /// # Errors
    ///
    /// - As [`new_in`](Self::new_in).
    pub fn from_rgb_in(
        width: usize,
        height: usize,
        rgb: &[[f32; 3]],
        storage: S,
    ) -> Result<Self, Error> {
        check_shape("pixels", width, height, rgb.len())?;
        // Each row's channels are checked in the pass that computes its luminances.
        let grid = RgbGrid {
            pixels: rgb,
            columns: width,
            validated: false,
        };
        let cells = Discrete2D::from_grid(width, height, storage, &grid, row_factor(height))?;
        Ok(Self {
            to_world: None,
            cells,
        })
    }
}

impl<S: CdfStorage> EnvMap<S> {
    /// The map oriented in the world by `to_world` (map → world: the map's `x`, `y`, `z`
    /// axes go to the frame's), as Mitsuba 3's `to_world` or PBRT-v4's `renderFromLight`:
    /// from then on every direction the map takes or returns is a world direction (see
    /// [Frames](Self#frames)). The densities per steradian do not change; the identity frame
    /// gives back the unrotated map, bit for bit.
    ///
    /// # Errors
    ///
    /// - [`Error::OutOfRange`]: the frame is not orthonormal within 10⁻⁵ (`to_world[0..3]`
    ///   the axes' lengths, `to_world[3..6]` their dot products `x·y`, `x·z`, `y·z`); the map
    ///   is dropped then.
    ///
    /// ```
    /// use glam::{Vec2, Vec3};
    /// use vzorek::distribution::{EnvMap, storage_words_2d};
    /// use vzorek::frame::Frame;
    /// // A sky brighter above than below, in a y-up world: the map's +z goes to world +y.
    /// let y_up = Frame { x: Vec3::X, y: Vec3::NEG_Z, z: Vec3::Y };
    /// let mut buffer = [0u32; storage_words_2d(4, 2)];
    /// let sky = EnvMap::new_in(4, 2, &[4.0, 4.0, 4.0, 4.0, 1.0, 1.0, 1.0, 1.0], &mut buffer[..])
    ///     .unwrap()
    ///     .with_orientation(y_up)
    ///     .unwrap();
    /// let s = sky.sample(Vec2::new(0.3, 0.1)); // the bright upper half
    /// assert!(s.direction.y > 0.0);
    /// assert_eq!(sky.pdf(s.direction), s.pdf);
    /// assert!(sky.pdf(Vec3::Y) > sky.pdf(Vec3::NEG_Y));
    /// ```
    pub fn with_orientation(mut self, to_world: Frame) -> Result<Self, Error> {
        self.set_orientation(to_world)?;
        Ok(self)
    }

    /// Loads the `width × height` map whose table another build wrote: the
    /// [`table`](Self::table) words (exactly
    /// [`storage_words_2d`](super::storage_words_2d)`(width, height)`), in any storage, a
    /// read-only `&[u32]` or `&'static [u32]` included, checked as
    /// [`Discrete2D::from_table`] checks a table (with the rows weighted by their solid
    /// angle, as the map builds them). Nothing is written.
    ///
    /// # Errors
    ///
    /// - As [`Discrete2D::from_table`].
    ///
    /// ```
    /// use glam::Vec2;
    /// use vzorek::distribution::{EnvMap, storage_words_2d};
    /// let mut buffer = [0u32; storage_words_2d(4, 2)];
    /// let built = EnvMap::new_in(4, 2, &[4.0, 4.0, 4.0, 4.0, 1.0, 1.0, 1.0, 1.0], &mut buffer[..]).unwrap();
    /// let loaded = EnvMap::from_table(4, 2, built.table()).unwrap();
    /// let u = Vec2::new(0.3, 0.6);
    /// assert_eq!(loaded.sample(u), built.sample(u));
    /// ```
    pub fn from_table(width: usize, height: usize, table: S) -> Result<Self, Error> {
        let cells = Discrete2D::from_table_with(width, height, table, row_factor(height))?;
        Ok(Self {
            to_world: None,
            cells,
        })
    }

    /// The storage back.
    pub fn into_storage(self) -> S {
        self.cells.into_storage()
    }
}

impl<S: CdfStorageMut> EnvMap<S> {
    /// The `width × height` map (`builder`'s columns and rows) whose rows `builder` holds,
    /// built with [`RowsMut::build_rgb`](super::RowsMut::build_rgb) (or
    /// [`RowsMut::build`](super::RowsMut::build) from luminances), possibly on several
    /// threads: checks that every row was built (`O(height)`), then builds the marginal with
    /// the rows weighted by their solid angle. The same table as
    /// [`from_rgb_in`](Self::from_rgb_in) (or [`new_in`](Self::new_in)); see
    /// [`Discrete2DBuilder`](super::Discrete2DBuilder).
    ///
    /// # Errors
    ///
    /// - As [`Discrete2D::from_rows`], [`Error::ZeroTotal`] naming `"pixels"`.
    ///
    /// ```
    /// use vzorek::distribution::{Discrete2DBuilder, EnvMap, storage_words_2d};
    /// let (width, height) = (32, 16);
    /// let sky: Vec<[f32; 3]> = (0..width * height).map(|i| [1.0, (i % 5) as f32, 0.5]).collect();
    /// let mut buffer = vec![0u32; storage_words_2d(width, height)];
    /// let mut builder = Discrete2DBuilder::new(width, height, &mut buffer[..]).unwrap();
    /// let (mut top, mut bottom) = builder.rows_mut().split_at(height / 2);
    /// std::thread::scope(|scope| {
    ///     scope.spawn(|| top.build_rgb(&sky).unwrap());
    ///     scope.spawn(|| bottom.build_rgb(&sky).unwrap());
    /// });
    /// let threaded = EnvMap::from_rows(builder).unwrap();
    /// let mut other = vec![0u32; storage_words_2d(width, height)];
    /// let sequential = EnvMap::from_rgb_in(width, height, &sky, &mut other[..]).unwrap();
    /// assert_eq!(threaded.table(), sequential.table());
    /// ```
    pub fn from_rows(builder: super::Discrete2DBuilder<S>) -> Result<Self, Error> {
        let height = builder.rows();
        let cells = builder.finish(row_factor(height), "pixels")?;
        Ok(Self {
            to_world: None,
            cells,
        })
    }
}

#[cfg(feature = "alloc")]
impl EnvMap<alloc::vec::Vec<u32>> {
    /// Builds from luminance in a new `Vec` (feature `alloc`).
    ///
    /// # Errors
    ///
    /// - As [`new_in`](Self::new_in).
    pub fn from_luminance(width: usize, height: usize, luminance: &[f32]) -> Result<Self, Error> {
        let grid = F32Grid::new("pixels", width, height, luminance, false)?;
        let cells = Discrete2D::push_grid(width, height, &grid, row_factor(height))?;
        Ok(Self {
            to_world: None,
            cells,
        })
    }

    /// Builds from linear RGB in a new `Vec` (feature `alloc`).
    ///
    /// # Errors
    ///
    /// - As [`new_in`](Self::new_in).
    pub fn from_rgb(width: usize, height: usize, rgb: &[[f32; 3]]) -> Result<Self, Error> {
        check_shape("pixels", width, height, rgb.len())?;
        let grid = RgbGrid {
            pixels: rgb,
            columns: width,
            validated: false,
        };
        let cells = Discrete2D::push_grid(width, height, &grid, row_factor(height))?;
        Ok(Self {
            to_world: None,
            cells,
        })
    }
}

impl<S: CdfStorageMut + ?Sized> EnvMap<S> {
    /// Rebuilds from new luminances (and possibly a new shape) in the same storage, without
    /// reallocating when it is large enough; on error the map is left as it was.
    ///
    /// # Errors
    ///
    /// - As [`new_in`](Self::new_in).
    pub fn rebuild(&mut self, width: usize, height: usize, luminance: &[f32]) -> Result<(), Error> {
        validate_pixels(width, height, luminance.len(), luminance, 1)?;
        let grid = F32Grid::new("pixels", width, height, luminance, true)?;
        self.cells
            .rebuild_grid(width, height, &grid, row_factor(height))
    }

    /// Rebuilds from new linear RGB pixels.
    ///
    /// # Errors
    ///
    /// - As [`new_in`](Self::new_in).
    pub fn rebuild_from_rgb(
        &mut self,
        width: usize,
        height: usize,
        rgb: &[[f32; 3]],
    ) -> Result<(), Error> {
        validate_pixels(width, height, rgb.len(), rgb.as_flattened(), 3)?;
        let grid = RgbGrid {
            pixels: rgb,
            columns: width,
            validated: true,
        };
        self.cells
            .rebuild_grid(width, height, &grid, row_factor(height))
    }

    /// Rebuilds only the rows listed in `changed` (strictly increasing) from the full
    /// row-major `luminance` of the same shape, then the marginal: the other rows are not
    /// touched (see [`Discrete2D::rebuild_rows`]). The result is the map
    /// [`rebuild`](Self::rebuild) would give.
    ///
    /// # Errors
    ///
    /// - As [`Discrete2D::rebuild_rows`] (nothing is written on error), with a bad value
    ///   named `pixels[index]`.
    ///
    /// ```
    /// # #[cfg(feature = "alloc")] { // the Vec-backed constructor needs `alloc`
    /// use vzorek::distribution::EnvMap;
    /// let mut sky = vec![1.0f32; 8 * 4];
    /// let mut env = EnvMap::from_luminance(8, 4, &sky).unwrap();
    /// sky[8..16].fill(5.0); // the sun rises into row 1
    /// env.rebuild_rows(&sky, [1]).unwrap();
    /// let full = EnvMap::from_luminance(8, 4, &sky).unwrap();
    /// assert_eq!(env.cells().pmf(3, 1), full.cells().pmf(3, 1));
    /// # }
    /// ```
    pub fn rebuild_rows(
        &mut self,
        luminance: &[f32],
        changed: impl IntoIterator<Item = usize> + Clone,
    ) -> Result<(), Error> {
        let (width, height) = (self.width(), self.height());
        let grid = F32Grid::new("pixels", width, height, luminance, true)?;
        self.cells
            .rebuild_grid_rows(&grid, changed, row_factor(height), |row| {
                validate_f32("pixels", grid.row(row)).map_err(|e| offset_index(e, row * width))
            })
    }

    /// [`rebuild_rows`](Self::rebuild_rows) from linear RGB pixels.
    ///
    /// # Errors
    ///
    /// - As [`rebuild_rows`](Self::rebuild_rows).
    pub fn rebuild_rows_rgb(
        &mut self,
        rgb: &[[f32; 3]],
        changed: impl IntoIterator<Item = usize> + Clone,
    ) -> Result<(), Error> {
        let (width, height) = (self.width(), self.height());
        check_shape("pixels", width, height, rgb.len())?;
        let grid = RgbGrid {
            pixels: rgb,
            columns: width,
            validated: true,
        };
        self.cells
            .rebuild_grid_rows(&grid, changed, row_factor(height), |row| {
                let pixels = &rgb[row * width..(row + 1) * width];
                validate_f32("pixels", pixels.as_flattened())
                    .map_err(|e| offset_index(pixel_of_channel(e, 3), row * width))
            })
    }
}

impl<S: CdfStorage + ?Sized> EnvMap<S> {
    /// Sets the orientation (map → world) in place; see
    /// [`with_orientation`](Self::with_orientation).
    ///
    /// # Errors
    ///
    /// - As [`with_orientation`](Self::with_orientation); the orientation is left as it was.
    pub fn set_orientation(&mut self, to_world: Frame) -> Result<(), Error> {
        check_orientation(&to_world)?;
        self.to_world = (to_world != Frame::IDENTITY).then_some(to_world);
        Ok(())
    }

    /// The orientation, map → world ([`Frame::IDENTITY`] unless set).
    pub fn orientation(&self) -> Frame {
        self.to_world.unwrap_or(Frame::IDENTITY)
    }

    /// A world direction in the map frame.
    #[inline]
    fn to_map(&self, direction: Vec3) -> Vec3 {
        match &self.to_world {
            // Unit length first: the dot products of a direction near `f32::MAX` would
            // overflow (the unrotated path measures lengths in f64).
            Some(frame) => frame.to_local(unit_direction(direction).unwrap_or(direction)),
            None => direction,
        }
    }

    /// A map direction in the world frame.
    #[inline]
    fn to_world(&self, direction: Vec3) -> Vec3 {
        match &self.to_world {
            Some(frame) => frame.to_world(direction),
            None => direction,
        }
    }

    /// The flat index `row · W + column` of `pixel` in a row-major `W × H` image, with the
    /// pixel clamped into the map (so indexing a `W · H` slice never panics): keep the
    /// radiance beside the distribution and read it there.
    ///
    /// ```
    /// # #[cfg(feature = "alloc")] { // the Vec-backed constructor needs `alloc`
    /// use glam::{Vec2, Vec3};
    /// use vzorek::distribution::EnvMap;
    /// /// An environment light: the RGB radiance, and the distribution built from it.
    /// struct Sky {
    ///     radiance: Vec<[f32; 3]>,
    ///     map: EnvMap<Vec<u32>>,
    /// }
    /// impl Sky {
    ///     fn new(width: usize, height: usize, radiance: Vec<[f32; 3]>) -> Sky {
    ///         let map = EnvMap::from_rgb(width, height, &radiance).unwrap();
    ///         Sky { radiance, map }
    ///     }
    ///     /// Radiance arriving from the world direction `d` (the texel the sampler uses).
    ///     fn radiance(&self, d: Vec3) -> [f32; 3] {
    ///         self.map.pixel(d).map_or([0.0; 3], |p| self.radiance[self.map.texel_index(p)])
    ///     }
    /// }
    /// let mut texels = vec![[0.5f32; 3]; 8 * 4];
    /// texels[9] = [20.0, 18.0, 15.0]; // a sun in pixel (1, 1)
    /// let sky = Sky::new(8, 4, texels);
    /// let s = sky.map.sample(Vec2::new(0.3, 0.4));
    /// let weight = sky.radiance[sky.map.texel_index(s.pixel)][0] / s.pdf; // L / pdf
    /// assert_eq!(sky.radiance(s.direction)[0] / s.pdf, weight);
    /// assert_eq!(sky.map.texel_index(glam::UVec2::new(1, 1)), 9);
    /// # }
    /// ```
    #[inline]
    pub fn texel_index(&self, pixel: UVec2) -> usize {
        let (width, height) = (self.width(), self.height());
        (pixel.y as usize).min(height - 1) * width + (pixel.x as usize).min(width - 1)
    }

    /// Width `W` (columns, along φ).
    pub fn width(&self) -> usize {
        self.cells.columns()
    }

    /// Height `H` (rows, along θ).
    pub fn height(&self) -> usize {
        self.cells.rows()
    }

    /// The words of the table, exactly
    /// [`storage_words_2d`](super::storage_words_2d)`(width, height)` of them: what
    /// [`from_table`](Self::from_table) loads back.
    pub fn table(&self) -> &[u32] {
        self.cells.table()
    }

    /// The pixel distribution underneath (weights ∝ luminance × solid angle).
    pub fn cells(&self) -> &Discrete2D<S> {
        &self.cells
    }

    /// Solid angle of one pixel of row `row`: `(2π/W)(cos θ_row − cos θ_{row+1})`.
    pub fn pixel_solid_angle(&self, row: usize) -> f64 {
        let height = self.height();
        let band = boundary_cos(row, height) - boundary_cos(row + 1, height);
        2.0 * PI / self.width() as f64 * band
    }

    /// Samples a direction from `u ∈ [0, 1)²` (each coordinate clamped by
    /// [`clamp_unit`](crate::fixed::clamp_unit)): `sample_bits` of their 0.32 fractions, the
    /// pixel's row from `u.y` and column from `u.x`, then uniformly in solid angle inside it.
    ///
    /// ```
    /// # #[cfg(feature = "alloc")] { // the Vec-backed constructor needs `alloc`
    /// use glam::Vec2;
    /// use vzorek::distribution::EnvMap;
    /// // Only the bottom row (θ ∈ [π/2, π]) is lit: every sample points down (u.y = 0 gives
    /// // the equator, up to the rounding of cos(π/2) = 6·10⁻¹⁷ in f64).
    /// let env = EnvMap::from_luminance(2, 2, &[0.0, 0.0, 1.0, 1.0]).unwrap();
    /// for u in [Vec2::ZERO, Vec2::splat(0.5), Vec2::ONE] {
    ///     let s = env.sample(u);
    ///     assert!(s.direction.z < 1e-16 && s.pixel.y == 1);
    ///     assert_eq!(env.pixel(s.direction), Some(s.pixel));
    ///     assert!((s.pdf - 0.5 / core::f32::consts::PI).abs() < 1e-6); // 1 / (2π sr)
    /// }
    /// # }
    /// ```
    #[inline]
    pub fn sample(&self, u: Vec2) -> EnvMapSample {
        self.sample_bits(UVec2::new(from_f32(u.x), from_f32(u.y)))
    }

    /// Samples a direction from the 0.32 fractions `u`: the pixel `(c, r)` by
    /// [`Discrete2D::sample_bits`], then `φ = 2π (c + ξₓ)/W`, `cos θ = cos θ_r + ξ_y (cos
    /// θ_{r+1} − cos θ_r)`, with `ξ` the reused fractions of the column and row choices;
    /// `pdf = pmf(c, r) / Ω_r`.
    pub fn sample_bits(&self, u: UVec2) -> EnvMapSample {
        let (pixel, reused) = self.cells.sample_index_and_reused_bits(u);
        let (column, row) = (pixel.x as usize, pixel.y as usize);
        let within = (
            reused.x as f64 * INV_2_POW_32,
            reused.y as f64 * INV_2_POW_32,
        );
        let mut direction = self.to_world(self.direction_in_texel(column, row, within));
        // Rounding the direction to f32 can carry a point at a texel's edge into the
        // neighbour, and a point exactly on a pole has no azimuth; then `pdf(direction)`
        // would read another texel. Pull such points towards the texel centre (the pdf is
        // constant over the texel, so the returned density stays exact).
        for shrink in [1.0 / 16.0, 1.0 / 4.0, 0.5] {
            if self.pixel(direction) == Some(pixel) {
                break;
            }
            let pull = |w: f64| 0.5 + (w - 0.5) * (1.0 - 2.0 * shrink);
            let pulled = self.direction_in_texel(column, row, (pull(within.0), pull(within.1)));
            direction = self.to_world(pulled);
        }
        EnvMapSample {
            direction,
            pdf: self.pixel_pdf(column, row),
            pixel,
        }
    }

    /// Only the pixel `(column, row)` [`sample_bits`](Self::sample_bits)`(u)` draws its
    /// direction from, without the direction and its pdf: the cheap path (to look the
    /// radiance up first, say).
    ///
    /// ```
    /// use glam::UVec2;
    /// use vzorek::distribution::{EnvMap, storage_words_2d};
    /// let mut buffer = [0u32; storage_words_2d(4, 2)];
    /// let env = EnvMap::new_in(4, 2, &[1.0; 8], &mut buffer[..]).unwrap();
    /// let u = UVec2::new(0x9000_0000, 0x2000_0000);
    /// assert_eq!(env.sample_index_bits(u), env.sample_bits(u).pixel);
    /// ```
    #[inline]
    pub fn sample_index_bits(&self, u: UVec2) -> UVec2 {
        self.cells.sample_index_bits(u)
    }

    /// The pixel `(column, row)` [`sample_bits`](Self::sample_bits)`(u)` draws its direction
    /// from and the reused fractions inside it as 0.32 fractions (`x` along φ, `y` along
    /// `cos θ`): `(pixel, reused)`, as [`Discrete2D::sample_index_and_reused_bits`].
    ///
    /// ```
    /// use glam::UVec2;
    /// use vzorek::distribution::{EnvMap, storage_words_2d};
    /// let mut buffer = [0u32; storage_words_2d(2, 1)];
    /// let env = EnvMap::new_in(2, 1, &[1.0; 2], &mut buffer[..]).unwrap();
    /// let (pixel, reused) = env.sample_index_and_reused_bits(UVec2::new(0xC000_0000, 0));
    /// assert_eq!((pixel, reused.x), (UVec2::new(1, 0), 0x8000_0000));
    /// ```
    #[inline]
    pub fn sample_index_and_reused_bits(&self, u: UVec2) -> (UVec2, UVec2) {
        self.cells.sample_index_and_reused_bits(u)
    }

    /// The direction at fractions `within = (along φ, along cos θ)` of texel `(column, row)`,
    /// uniform in solid angle over the texel as `within` is uniform over [0, 1)².
    fn direction_in_texel(&self, column: usize, row: usize, within: (f64, f64)) -> Vec3 {
        let (width, height) = (self.width(), self.height());
        let phi = 2.0 * PI * (column as f64 + within.0) / width as f64;
        let (z_top, z_bottom) = (boundary_cos(row, height), boundary_cos(row + 1, height));
        let z = z_top + within.1 * (z_bottom - z_top);
        let sin_theta = libm::sqrt(((1.0 - z) * (1.0 + z)).max(0.0));
        let (sin_phi, cos_phi) = libm::sincos(phi);
        Vec3::new(
            (sin_theta * cos_phi) as f32,
            (sin_theta * sin_phi) as f32,
            z as f32,
        )
    }

    /// Density per steradian over pixel `(column, row)`: `pmf / Ω_row`.
    fn pixel_pdf(&self, column: usize, row: usize) -> f32 {
        let (row_width, column_width) = self.cells.pmf_bits(column, row);
        let pmf = row_width as f64 * INV_2_POW_32 * (column_width as f64 * INV_2_POW_32);
        (pmf / self.pixel_solid_angle(row)) as f32
    }

    /// `(φ / 2π · W, cos θ)` of a world direction, or `None` if it is zero or not finite.
    fn spherical(&self, direction: Vec3) -> Option<(f64, f64)> {
        spherical(self.to_map(direction), self.width())
    }

    fn pixel_of(&self, column: f64, cos_theta: f64) -> UVec2 {
        let (width, height) = (self.width(), self.height());
        let row = libm::acos(cos_theta) / PI * height as f64;
        UVec2::new(
            (column as usize).min(width - 1) as u32,
            (row as usize).min(height - 1) as u32,
        )
    }

    /// The unit direction, in the world frame (the map's
    /// [orientation](Self::with_orientation) applied), through the point `texel` of the map in
    /// continuous texel coordinates: `(0, 0)` is the top-left corner of pixel (0, 0),
    /// `(W, H)` the bottom-right corner of the last one, so pixel `(c, r)`'s centre is
    /// `(c + ½, r + ½)`. `φ = 2π·texel.x/W`, `θ = π·texel.y/H` (clamped to `[0, π]`):
    /// `(sin θ cos φ, sin θ sin φ, cos θ)`. A non-finite coordinate counts as 0.
    ///
    /// This is the map's convention in one place: a renderer whose world is not the map frame
    /// (y up, say, or Mitsuba's `envmap`, which is this frame mirrored) gives the map its
    /// orientation instead of writing the angles out again.
    ///
    /// ```
    /// # #[cfg(feature = "alloc")] { // the Vec-backed constructor needs `alloc`
    /// use glam::{Vec2, Vec3};
    /// use vzorek::distribution::EnvMap;
    /// let env = EnvMap::from_luminance(8, 4, &[1.0; 32]).unwrap();
    /// // The top edge is the +z pole; the left edge of the middle row's centre is +x.
    /// assert!((env.texel_direction(Vec2::new(3.0, 0.0)) - Vec3::Z).length() < 1e-6);
    /// assert!((env.texel_direction(Vec2::new(0.0, 2.0)) - Vec3::X).length() < 1e-6);
    /// assert!((env.texel_direction(Vec2::new(2.0, 2.0)) - Vec3::Y).length() < 1e-6);
    /// let d = env.texel_direction(Vec2::new(5.5, 1.5)); // pixel (5, 1)'s centre
    /// assert_eq!(env.pixel(d), Some(glam::UVec2::new(5, 1)));
    /// # }
    /// ```
    pub fn texel_direction(&self, texel: Vec2) -> Vec3 {
        self.to_world(latlong_texel_direction(texel, self.width(), self.height()))
    }

    /// The inverse of [`texel_direction`](Self::texel_direction): the continuous texel
    /// coordinates `(φ/2π · W, θ/π · H)` of the world `direction` (any length), with `x ∈ [0, W)`
    /// and `y ∈ [0, H]`; `None` for a zero or non-finite direction. Its floor is
    /// [`pixel`](Self::pixel) (up to the last row and column, which include their far edge).
    ///
    /// ```
    /// # #[cfg(feature = "alloc")] { // the Vec-backed constructor needs `alloc`
    /// use glam::{Vec2, Vec3};
    /// use vzorek::distribution::EnvMap;
    /// let env = EnvMap::from_luminance(8, 4, &[1.0; 32]).unwrap();
    /// let t = Vec2::new(6.25, 2.75);
    /// let back = env.texel_position(env.texel_direction(t)).unwrap();
    /// assert!((back - t).length() < 1e-5);
    /// assert_eq!(env.texel_position(Vec3::ZERO), None);
    /// # }
    /// ```
    pub fn texel_position(&self, direction: Vec3) -> Option<Vec2> {
        latlong_texel_position(self.to_map(direction), self.width(), self.height())
    }

    /// The pixel `(column, row)` a world direction looks up (any length; `None` for zero or
    /// non-finite directions): `⌊φ/2π · W⌋, ⌊θ/π · H⌋`.
    pub fn pixel(&self, direction: Vec3) -> Option<UVec2> {
        let (column, cos_theta) = self.spherical(direction)?;
        Some(self.pixel_of(column, cos_theta))
    }

    /// The density per steradian with which [`sample`](Self::sample) picks the world `direction`
    /// (any length; 0 for zero or non-finite directions).
    ///
    /// ```
    /// # #[cfg(feature = "alloc")] { // the Vec-backed constructor needs `alloc`
    /// use glam::Vec3;
    /// use vzorek::distribution::EnvMap;
    /// // A uniform map is the uniform sphere, 1/(4π) everywhere.
    /// let env = EnvMap::from_luminance(8, 4, &[1.0; 32]).unwrap();
    /// for w in [Vec3::Z, -Vec3::Z, Vec3::new(1.0, 2.0, -0.5)] {
    ///     assert!((env.pdf(w) - 0.25 / core::f32::consts::PI).abs() < 1e-6);
    /// }
    /// assert_eq!(env.pdf(Vec3::ZERO), 0.0);
    /// # }
    /// ```
    pub fn pdf(&self, direction: Vec3) -> f32 {
        match self.pixel(direction) {
            Some(pixel) => self.pixel_pdf(pixel.x as usize, pixel.y as usize),
            None => 0.0,
        }
    }

    /// The `u` with `sample(u) ≈ direction`, a world direction (`(0, 0)` for a zero or
    /// non-finite direction).
    ///
    /// ```
    /// # #[cfg(feature = "alloc")] { // the Vec-backed constructor needs `alloc`
    /// use glam::Vec2;
    /// use vzorek::distribution::EnvMap;
    /// let env = EnvMap::from_luminance(4, 2, &[1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0]).unwrap();
    /// let u = Vec2::new(0.3, 0.7);
    /// assert!((env.invert(env.sample(u).direction) - u).length() < 1e-5);
    /// # }
    /// ```
    pub fn invert(&self, direction: Vec3) -> Vec2 {
        let Some((column_f, cos_theta)) = self.spherical(direction) else {
            return Vec2::ZERO;
        };
        let pixel = self.pixel_of(column_f, cos_theta);
        let (column, row) = (pixel.x as usize, pixel.y as usize);
        let height = self.height();
        let (z_top, z_bottom) = (boundary_cos(row, height), boundary_cos(row + 1, height));
        let within_x = (column_f - column as f64).clamp(0.0, 1.0);
        let within_y = ((z_top - cos_theta) / (z_top - z_bottom)).clamp(0.0, 1.0);
        self.cells
            .invert(column, row, Vec2::new(within_x as f32, within_y as f32))
    }
}

impl<const N: usize> EnvMap<heapless::Vec<u32, N>> {
    /// Builds from luminance in owned storage of `N` words (at least
    /// [`storage_words_2d`](super::storage_words_2d)`(width, height)`).
    ///
    /// # Errors
    ///
    /// - As [`new_in`](Self::new_in).
    ///
    /// ```
    /// use vzorek::distribution::{EnvMapOwned, EnvMapView, storage_words_2d};
    /// const WORDS: usize = storage_words_2d(4, 2);
    /// let env = EnvMapOwned::<WORDS>::new_owned(4, 2, &[1.0; 8]).unwrap();
    /// fn width(env: &EnvMapView) -> usize { env.width() }
    /// assert_eq!(width(&env), 4);
    /// ```
    pub fn new_owned(width: usize, height: usize, luminance: &[f32]) -> Result<Self, Error> {
        Self::new_in(width, height, luminance, heapless::Vec::new())
    }

    /// The unsized view, independent of `N`.
    pub fn as_view(&self) -> &EnvMapView {
        self
    }
}
