//! The scene file: JSON in the format of `scenes/cornell-box.json`, parsed with serde and then
//! validated, so every mistake becomes a [`SceneError`] that says what and where.
//!
//! # Format
//!
//! The `conventions` block of `scenes/cornell-box.json` is the specification; the fields below
//! extend it. Unknown fields are rejected (a typo is an error, not a silent default).
//!
//! * `camera`: `to_world` (row-major 4×4; points are column vectors), `fov_degrees`,
//!   `fov_axis` (`"smaller"`, the default, `"x"` or `"y"`), `width`, `height`. A pinhole at
//!   the local origin looking along local +z, local +y up, local +x toward the image's left.
//!   `to_world` must be affine (last row `0 0 0 1`) and a similarity (a rotation, possibly
//!   mirrored, times a uniform scale, plus a translation): a singular, sheared or
//!   non-uniformly scaled matrix is an error, not a black or distorted image. Each side is at
//!   most 16 384 pixels and the image at most 2²⁵ pixels (8192 × 4096; the film takes 12 bytes
//!   a pixel, 384 MiB), also when `--width`/`--height` override the file's size
//!   ([`crate::validate`]).
//! * `integrator`: `max_depth` (longest path in vertices counted from the camera, as in
//!   Mitsuba: 1 = emitters seen directly, 2 = plus direct light, …; at most 1024) and optional `rr_depth`
//!   (the vertex from which Russian roulette may end a path; default 5, as in Mitsuba).
//! * `materials`: a map from name to
//!   * `{"type": "diffuse", "reflectance": [r, g, b]}`, or
//!   * `{"type": "phong", "diffuse": [r, g, b], "specular": [r, g, b], "exponent": n}` — the
//!     physically plausible Phong BRDF of `vzorek::brdf::Phong` (ρd + ρs ≤ 1 per channel), or
//!   * `{"type": "roughconductor", "alpha": α, "specular_reflectance": [r, g, b], "material":
//!     "none"}` — the GGX rough conductor of `vzorek::brdf::RoughConductor` with separable Smith
//!     masking, as Mitsuba 3's `roughconductor` (`distribution: ggx`); `material` is `"none"`
//!     (the default: Fresnel off), `"schlick"` with `"f0": [r, g, b]`, or `"conductor"` with
//!     `"eta"` and `"k"` (each `[r, g, b]`).
//! * `shapes`: each with `type`, `material` (a name from `materials`), optional `name`,
//!   optional `emission` (linear RGB radiance leaving the front side) and:
//!   * `"rectangle"`: the square [-1,1]² in z = 0, normal +z, mapped by `to_world`;
//!   * `"cube"`: the cube [-1,1]³, outward normals, mapped by `to_world`;
//!   * `"sphere"`: `center` and `radius` (outward normal);
//!   * `"obj"`: a triangle mesh from `filename` (relative to the scene file), mapped by
//!     `to_world`; faces are triangulated and shaded with their geometric normals, whose
//!     front side follows the counter-clockwise winding.
//! * `environment` (optional), the radiance arriving from infinitely far away:
//!   * `{"type": "constant", "radiance": [r, g, b]}`;
//!   * `{"type": "latlong", "filename": "sky.exr", "scale": 1.0}`: a latitude–longitude
//!     `.exr` or `.hdr` image in linear RGB, shown exactly as Mitsuba 3's `envmap` emitter
//!     (with no `to_world`) shows it, checked against Mitsuba in CI (`.ci/mitsuba.sh`,
//!     check `envmap-orientation`). With u = x/W across the image (left to right) and
//!     v = y/H down it: **v = 0 is up (+y)**, v = 1 down (−y); **u = 0 looks along −z** and
//!     **u grows toward +x**: u = ¼ is +x, u = ½ is +z, u = ¾ is −x. So the direction of (u, v)
//!     is (sin θ sin φ, cos θ, −sin θ cos φ) with φ = 2πu, θ = πv, and seen from inside the
//!     sphere the image reads left to right as in a viewer. Each texel is constant over its
//!     cell (nearest lookup; Mitsuba filters bilinearly, which differs only on a texel's
//!     edge). `env.rs` gives `vzorek::distribution::EnvMap` this orientation
//!     (`MITSUBA_TO_WORLD`, the library's);
//!   * `{"type": "sky", "width": 512, "height": 256, "sun_direction": [x, y, z],
//!     "sun_angular_radius_degrees": 1.5, "sun_radiance": [r, g, b], "zenith": [r, g, b],
//!     "horizon": [r, g, b], "ground": [r, g, b]}`: the procedural HDR sky with a small bright
//!     sun that the crate generates itself (see `sky.rs`; `--generate-sky` writes it to a file);
//!     at most 4096 × 2048 texels.
//!
//! Every number must be finite: JSON has no NaN, but `1e39` overflows an `f32` to infinity and
//! is reported with its path, e.g. `shapes[2].emission[0] is not finite (inf)`.

use serde::Deserialize;
use std::collections::BTreeMap;
use std::fmt;
use std::path::{Path, PathBuf};

use crate::validate::{
    MAX_DEPTH, Problem, finite, finite_matrix, image_size, non_negative_rgb, similarity, unit_rgb,
};
pub use crate::validate::{Matrix, Rgb};

/// The whole file.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SceneDesc {
    /// Free text.
    #[serde(default)]
    pub description: Option<String>,
    /// The format's specification, kept in the file for readers; ignored.
    #[serde(default)]
    pub conventions: Option<serde_json::Value>,
    /// The pinhole camera.
    pub camera: CameraDesc,
    /// Path-length settings.
    #[serde(default)]
    pub integrator: IntegratorDesc,
    /// Named materials.
    pub materials: BTreeMap<String, MaterialDesc>,
    /// The geometry, in file order.
    pub shapes: Vec<ShapeDesc>,
    /// Light from infinitely far away.
    #[serde(default)]
    pub environment: Option<EnvironmentDesc>,
}

/// The camera block.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CameraDesc {
    /// Camera to world, row-major.
    pub to_world: Matrix,
    /// Full field of view along `fov_axis`, degrees.
    pub fov_degrees: f32,
    /// `"smaller"` (default), `"x"` or `"y"`.
    #[serde(default = "default_fov_axis")]
    pub fov_axis: FovAxis,
    /// Image width in pixels.
    pub width: u32,
    /// Image height in pixels.
    pub height: u32,
}

fn default_fov_axis() -> FovAxis {
    FovAxis::Smaller
}

/// Which image axis `fov_degrees` spans.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum FovAxis {
    /// The smaller of width and height.
    Smaller,
    /// The horizontal axis.
    X,
    /// The vertical axis.
    Y,
}

/// The integrator block.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct IntegratorDesc {
    /// Longest path in vertices counted from the camera (Mitsuba's `max_depth`).
    #[serde(default = "default_max_depth")]
    pub max_depth: u32,
    /// First vertex at which Russian roulette may end a path.
    #[serde(default = "default_rr_depth")]
    pub rr_depth: u32,
}

impl Default for IntegratorDesc {
    fn default() -> Self {
        IntegratorDesc {
            max_depth: default_max_depth(),
            rr_depth: default_rr_depth(),
        }
    }
}

fn default_max_depth() -> u32 {
    8
}
fn default_rr_depth() -> u32 {
    5
}

/// A material entry.
#[derive(Debug, Clone, Deserialize)]
#[serde(tag = "type", rename_all = "lowercase", deny_unknown_fields)]
pub enum MaterialDesc {
    /// Lambertian.
    Diffuse {
        /// Albedo per channel, in [0, 1].
        reflectance: Rgb,
    },
    /// Physically plausible Phong.
    Phong {
        /// ρd per channel.
        diffuse: Rgb,
        /// ρs per channel.
        specular: Rgb,
        /// Lobe exponent n ≥ 0.
        exponent: f32,
    },
    /// GGX rough conductor (`vzorek::brdf::RoughConductor`), as Mitsuba 3's `roughconductor`
    /// with `distribution: ggx`.
    #[serde(rename = "roughconductor")]
    RoughConductor {
        /// GGX roughness α (Mitsuba's `alpha`), in [10⁻⁴, 100].
        alpha: f32,
        /// Colour per channel, in [0, 1] (Mitsuba's `specular_reflectance`).
        specular_reflectance: Rgb,
        /// `"none"` (the default: Fresnel off, Mitsuba's `material: none`), `"schlick"`
        /// (with `f0`) or `"conductor"` (with `eta` and `k`).
        #[serde(default = "default_conductor_material")]
        material: String,
        /// Schlick's reflectance at normal incidence (with `material: schlick`).
        #[serde(default)]
        f0: Option<Rgb>,
        /// Real part of the complex index of refraction (with `material: conductor`).
        #[serde(default)]
        eta: Option<Rgb>,
        /// Extinction coefficient (with `material: conductor`).
        #[serde(default)]
        k: Option<Rgb>,
    },
}

fn default_conductor_material() -> String {
    "none".into()
}

/// A shape entry. (serde cannot combine `deny_unknown_fields` with `flatten`, so a shape's
/// unknown fields are caught by [`ShapeKind`]'s own check.)
#[derive(Debug, Clone, Deserialize)]
pub struct ShapeDesc {
    /// For messages.
    #[serde(default)]
    pub name: Option<String>,
    /// What the shape is, with its own parameters.
    #[serde(flatten)]
    pub kind: ShapeKind,
    /// A key of `materials`.
    pub material: String,
    /// Radiance leaving the front side.
    #[serde(default)]
    pub emission: Option<Rgb>,
}

/// The shape types.
#[derive(Debug, Clone, Deserialize)]
#[serde(tag = "type", rename_all = "lowercase", deny_unknown_fields)]
pub enum ShapeKind {
    /// [-1,1]² in z = 0 mapped by `to_world`.
    Rectangle {
        /// Object to world.
        to_world: Matrix,
    },
    /// [-1,1]³ mapped by `to_world`.
    Cube {
        /// Object to world.
        to_world: Matrix,
    },
    /// A sphere.
    Sphere {
        /// Centre in world space.
        center: [f32; 3],
        /// Radius > 0.
        radius: f32,
    },
    /// A Wavefront OBJ triangle mesh.
    Obj {
        /// Path relative to the scene file.
        filename: String,
        /// Object to world (identity if absent).
        #[serde(default)]
        to_world: Option<Matrix>,
    },
}

/// The environment entry.
#[derive(Debug, Clone, Deserialize)]
#[serde(tag = "type", rename_all = "lowercase", deny_unknown_fields)]
pub enum EnvironmentDesc {
    /// The same radiance from every direction.
    Constant {
        /// Linear RGB radiance.
        radiance: Rgb,
    },
    /// A latitude–longitude image file.
    Latlong {
        /// `.exr` or `.hdr`, relative to the scene file.
        filename: String,
        /// Multiplies every texel.
        #[serde(default = "one")]
        scale: f32,
    },
    /// The procedural sky of `sky.rs`.
    Sky(crate::sky::SkyParams),
}

fn one() -> f32 {
    1.0
}

/// What can go wrong while loading a scene.
#[derive(Debug)]
pub enum SceneError {
    /// The file could not be read.
    Io {
        /// The file.
        path: PathBuf,
        /// Why.
        source: std::io::Error,
    },
    /// The JSON is malformed or does not match the format (serde's message names the field).
    Json {
        /// The file.
        path: PathBuf,
        /// 1-based line.
        line: usize,
        /// 1-based column.
        column: usize,
        /// serde_json's description.
        message: String,
    },
    /// The JSON is well-formed but a value is not acceptable.
    Invalid {
        /// The file.
        path: PathBuf,
        /// Where in the file, e.g. `shapes[3].material`.
        location: String,
        /// What is wrong.
        message: String,
    },
}

impl fmt::Display for SceneError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SceneError::Io { path, source } => {
                write!(f, "cannot read {}: {source}", path.display())
            }
            SceneError::Json {
                path,
                line,
                column,
                message,
            } => {
                write!(f, "{}:{line}:{column}: {message}", path.display())
            }
            SceneError::Invalid {
                path,
                location,
                message,
            } => {
                write!(f, "{}: {location}: {message}", path.display())
            }
        }
    }
}

impl std::error::Error for SceneError {}

/// Reads and validates a scene file.
pub fn load_scene(path: &Path) -> Result<SceneDesc, SceneError> {
    let text = std::fs::read_to_string(path).map_err(|source| SceneError::Io {
        path: path.to_owned(),
        source,
    })?;
    parse_scene(&text, path)
}

/// Parses and validates scene text; `path` is only used in messages.
pub fn parse_scene(text: &str, path: &Path) -> Result<SceneDesc, SceneError> {
    let scene: SceneDesc = serde_json::from_str(text).map_err(|e| SceneError::Json {
        path: path.to_owned(),
        line: e.line(),
        column: e.column(),
        message: strip_position(&e.to_string()),
    })?;
    validate(&scene).map_err(|(location, message)| SceneError::Invalid {
        path: path.to_owned(),
        location,
        message,
    })?;
    Ok(scene)
}

/// serde_json appends " at line L column C"; the message carries them separately.
fn strip_position(message: &str) -> String {
    match message.rfind(" at line ") {
        Some(at) => message[..at].to_owned(),
        None => message.to_owned(),
    }
}

fn validate(scene: &SceneDesc) -> Result<(), Problem> {
    validate_camera(&scene.camera)?;
    let depth = scene.integrator.max_depth;
    if !(1..=MAX_DEPTH).contains(&depth) {
        return Err((
            "integrator.max_depth".into(),
            format!("{depth} is not in 1..={MAX_DEPTH}"),
        ));
    }
    for (name, material) in &scene.materials {
        validate_material(&format!("materials.{name}"), material)?;
    }
    for (i, shape) in scene.shapes.iter().enumerate() {
        validate_shape(&format!("shapes[{i}]"), shape, &scene.materials)?;
    }
    if let Some(env) = &scene.environment {
        validate_environment(env)?;
    }
    if scene.shapes.is_empty() && scene.environment.is_none() {
        return Err((
            "shapes".into(),
            "the scene has neither shapes nor an environment".into(),
        ));
    }
    Ok(())
}

fn validate_camera(camera: &CameraDesc) -> Result<(), Problem> {
    similarity("camera.to_world", &camera.to_world)?;
    finite("camera.fov_degrees", camera.fov_degrees)?;
    if !(camera.fov_degrees > 0.0 && camera.fov_degrees < 180.0) {
        return Err((
            "camera.fov_degrees".into(),
            format!("{} is not in (0, 180)", camera.fov_degrees),
        ));
    }
    image_size("camera", camera.width, camera.height)
}

fn validate_material(at: &str, material: &MaterialDesc) -> Result<(), Problem> {
    match material {
        MaterialDesc::Diffuse { reflectance } => {
            unit_rgb(&format!("{at}.reflectance"), reflectance)
        }
        MaterialDesc::Phong {
            diffuse,
            specular,
            exponent,
        } => {
            unit_rgb(&format!("{at}.diffuse"), diffuse)?;
            unit_rgb(&format!("{at}.specular"), specular)?;
            finite(&format!("{at}.exponent"), *exponent)?;
            // The library validates energy conservation and the exponent's range; its error
            // names the channel and the sum.
            crate::material::phong_from_desc(*diffuse, *specular, *exponent)
                .map(|_| ())
                .map_err(|e| (at.to_owned(), e.to_string()))
        }
        MaterialDesc::RoughConductor { .. } => crate::material::rough_conductor_from_desc(material)
            .map(|_| ())
            .map_err(|e| (at.to_owned(), e)),
    }
}

fn validate_shape(
    at: &str,
    shape: &ShapeDesc,
    materials: &BTreeMap<String, MaterialDesc>,
) -> Result<(), Problem> {
    if !materials.contains_key(&shape.material) {
        let known: Vec<&str> = materials.keys().map(String::as_str).collect();
        return Err((
            format!("{at}.material"),
            format!(
                "unknown material \"{}\" (defined: {})",
                shape.material,
                known.join(", ")
            ),
        ));
    }
    if let Some(emission) = &shape.emission {
        non_negative_rgb(&format!("{at}.emission"), emission)?;
    }
    match &shape.kind {
        ShapeKind::Rectangle { to_world } | ShapeKind::Cube { to_world } => {
            finite_matrix(&format!("{at}.to_world"), to_world)
        }
        ShapeKind::Obj { to_world, .. } => match to_world {
            Some(m) => finite_matrix(&format!("{at}.to_world"), m),
            None => Ok(()),
        },
        ShapeKind::Sphere { center, radius } => {
            for (k, c) in center.iter().enumerate() {
                finite(&format!("{at}.center[{k}]"), *c)?;
            }
            finite(&format!("{at}.radius"), *radius)?;
            if *radius > 0.0 {
                Ok(())
            } else {
                Err((format!("{at}.radius"), format!("{radius} is not positive")))
            }
        }
    }
}

fn validate_environment(env: &EnvironmentDesc) -> Result<(), Problem> {
    match env {
        EnvironmentDesc::Constant { radiance } => {
            non_negative_rgb("environment.radiance", radiance)
        }
        EnvironmentDesc::Latlong { scale, .. } => {
            finite("environment.scale", *scale)?;
            if *scale >= 0.0 {
                Ok(())
            } else {
                Err(("environment.scale".into(), format!("{scale} is negative")))
            }
        }
        EnvironmentDesc::Sky(params) => params.validate(),
    }
}
