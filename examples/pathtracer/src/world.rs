//! The renderable world built from a validated [`SceneDesc`]: primitives in a BVH, materials,
//! area lights with a discrete distribution over them, and the environment light.

use crate::bvh::Bvh;
use crate::env::EnvLight;
use crate::geometry::{
    Primitive, Shape, Sphere, load_obj_triangles, matrix_from_rows, transform_triangles, unit_cube,
    unit_rectangle,
};
use crate::image_io::read_linear_image;
use crate::material::{Material, phong_from_desc, rough_conductor_from_desc};
use crate::scene::{EnvironmentDesc, MaterialDesc, SceneDesc, SceneError, ShapeKind};
use glam::{Mat4, Vec3};
use std::collections::BTreeMap;
use std::path::Path;
use vzorek::distribution::Discrete1D;

/// Linear-RGB luminance (Rec. 709 weights).
pub fn luminance(c: Vec3) -> f32 {
    0.2126 * c.x + 0.7152 * c.y + 0.0722 * c.z
}

/// One emitting primitive.
#[derive(Debug, Clone, Copy)]
pub struct AreaLight {
    /// Index into the BVH's primitives.
    pub primitive: u32,
    /// Radiance from the front side.
    pub emission: Vec3,
    /// Its area.
    pub area: f32,
}

/// Everything the integrator reads.
pub struct World {
    /// Geometry.
    pub bvh: Bvh,
    /// Indexed by [`Primitive::material`].
    pub materials: Vec<Material>,
    /// Indexed by [`Primitive::light`].
    pub lights: Vec<AreaLight>,
    /// Chooses among `lights` ∝ area × luminance of the emission (power).
    pub light_distribution: Option<Discrete1D<Vec<u32>>>,
    /// Light from infinity.
    pub environment: Option<EnvLight>,
    /// The probability of choosing the environment (rather than an area light) for
    /// next-event estimation: 0 or 1 when only one kind exists, ½ when both do; 0 for a
    /// constant environment, which next-event estimation skips.
    pub environment_probability: f32,
    /// A length that scales ray offsets: the scene's bounding-box diagonal.
    pub scale: f32,
    /// How next-event estimation chooses among `lights` (power CDF unless set).
    pub light_selection: crate::many_lights::LightSelection,
}

fn invalid(path: &Path, location: String, message: String) -> SceneError {
    SceneError::Invalid {
        path: path.to_owned(),
        location,
        message,
    }
}

impl World {
    /// Builds the world; `path` is the scene file (OBJ and image paths are relative to it).
    pub fn build(scene: &SceneDesc, path: &Path) -> Result<World, SceneError> {
        let base = path.parent().unwrap_or(Path::new("."));
        let names: BTreeMap<&str, u32> = scene
            .materials
            .keys()
            .enumerate()
            .map(|(i, k)| (k.as_str(), i as u32))
            .collect();
        let materials = scene
            .materials
            .iter()
            .map(|(name, m)| {
                material_of(m).map_err(|e| invalid(path, format!("materials.{name}"), e))
            })
            .collect::<Result<Vec<_>, _>>()?;
        let mut primitives = Vec::new();
        let mut emissions = Vec::new();
        for (i, shape) in scene.shapes.iter().enumerate() {
            let material = names[shape.material.as_str()];
            let light = match shape.emission {
                Some(e) if Vec3::from_array(e).max_element() > 0.0 => {
                    emissions.push(Vec3::from_array(e));
                    (emissions.len() - 1) as u32
                }
                _ => u32::MAX,
            };
            let shapes = shapes_of(&shape.kind, base)
                .map_err(|e| invalid(path, format!("shapes[{i}]"), e))?;
            primitives.extend(shapes.into_iter().map(|shape| Primitive {
                shape,
                material,
                light,
            }));
        }
        let mut bvh = Bvh::build(primitives);
        // Number the emitting primitives in BVH order; `light` now indexes `lights`.
        let mut lights = Vec::new();
        for (index, prim) in bvh.primitives_mut().iter_mut().enumerate() {
            if prim.light != u32::MAX {
                let emission = emissions[prim.light as usize];
                prim.light = lights.len() as u32;
                lights.push(AreaLight {
                    primitive: index as u32,
                    emission,
                    area: prim.area(),
                });
            }
        }
        let light_distribution = if lights.is_empty() {
            None
        } else {
            let weights: Vec<f32> = lights
                .iter()
                .map(|l| l.area * luminance(l.emission).max(1e-6))
                .collect();
            Some(
                Discrete1D::from_weights(&weights)
                    .map_err(|e| invalid(path, "shapes".into(), e.to_string()))?,
            )
        };
        let environment = match &scene.environment {
            None => None,
            Some(env) => Some(
                environment_of(env, base).map_err(|e| invalid(path, "environment".into(), e))?,
            ),
        };
        // A constant environment is never light-sampled (see `integrator`): its escapes get
        // MIS weight 1 because the light-sampling density toward it is 0.
        let sampled_environment = environment.as_ref().is_some_and(|e| !e.is_constant());
        let environment_probability = match (sampled_environment, light_distribution.is_some()) {
            (true, true) => 0.5,
            (true, false) => 1.0,
            _ => 0.0,
        };
        let scale =
            bvh.primitives()
                .iter()
                .fold((Vec3::INFINITY, Vec3::NEG_INFINITY), |(lo, hi), p| {
                    let (a, b) = p.bounds();
                    (lo.min(a), hi.max(b))
                });
        let scale = if bvh.primitives().is_empty() {
            1.0
        } else {
            (scale.1 - scale.0).length().max(1e-3)
        };
        Ok(World {
            bvh,
            materials,
            lights,
            light_distribution,
            environment,
            environment_probability,
            scale,
            light_selection: Default::default(),
        })
    }
}

fn material_of(desc: &MaterialDesc) -> Result<Material, String> {
    match desc {
        MaterialDesc::Diffuse { reflectance } => Ok(Material::Diffuse {
            albedo: Vec3::from_array(*reflectance),
        }),
        MaterialDesc::Phong {
            diffuse,
            specular,
            exponent,
        } => phong_from_desc(*diffuse, *specular, *exponent)
            .map(Material::Phong)
            .map_err(|e| e.to_string()),
        MaterialDesc::RoughConductor { .. } => {
            rough_conductor_from_desc(desc).map(Material::RoughConductor)
        }
    }
}

fn shapes_of(kind: &ShapeKind, base: &Path) -> Result<Vec<Shape>, String> {
    let triangles = match kind {
        ShapeKind::Sphere { center, radius } => {
            return Ok(vec![Shape::Sphere(Sphere {
                center: Vec3::from_array(*center),
                radius: *radius,
            })]);
        }
        ShapeKind::Rectangle { to_world } => {
            transform_triangles(&matrix_from_rows(to_world), &unit_rectangle(), true)
        }
        ShapeKind::Cube { to_world } => {
            transform_triangles(&matrix_from_rows(to_world), &unit_cube(), true)
        }
        ShapeKind::Obj { filename, to_world } => {
            let file = base.join(filename);
            let local =
                load_obj_triangles(&file).map_err(|e| format!("{}: {e}", file.display()))?;
            let m = to_world
                .as_ref()
                .map(matrix_from_rows)
                .unwrap_or(Mat4::IDENTITY);
            transform_triangles(&m, &local, false)
        }
    };
    if triangles.is_empty() {
        return Err("to_world collapses the shape to zero area".into());
    }
    Ok(triangles.into_iter().map(Shape::Triangle).collect())
}

fn environment_of(desc: &EnvironmentDesc, base: &Path) -> Result<EnvLight, String> {
    let image = match desc {
        EnvironmentDesc::Constant { radiance } => {
            crate::env::constant_image(Vec3::from_array(*radiance))
        }
        EnvironmentDesc::Latlong { filename, scale } => {
            let mut image = read_linear_image(&base.join(filename))?;
            image.pixels.iter_mut().for_each(|p| *p *= *scale);
            image
        }
        EnvironmentDesc::Sky(params) => params.generate(),
    };
    EnvLight::new(image)
}
