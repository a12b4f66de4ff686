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
use vzorek::brdf::Lambertian;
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
    /// What next-event estimation samples, in one table: entry `i < lights.len()` is area
    /// light `i`, chosen ∝ area × luminance of its emission (power); when the environment is
    /// light-sampled, one more entry, [`World::environment_entry`], with probability
    /// [`World::environment_probability`]. The integrator samples it with the sampler's 32
    /// bits (`Discrete1D::sample_bits`), so no light of positive power is unreachable, and
    /// every density uses the table's own pmf. `None` when nothing is light-sampled.
    pub light_distribution: Option<Discrete1D<Vec<u32>>>,
    /// Light from infinity.
    pub environment: Option<EnvLight>,
    /// The probability of choosing the environment (rather than an area light) for
    /// next-event estimation, as the table holds it: 0 or 1 when only one kind exists, ½ (to
    /// 2⁻³²) when both do; 0 for a constant environment, which next-event estimation skips.
    /// Change it with [`World::set_environment_probability`], which rebuilds the table.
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
        let environment = match &scene.environment {
            None => None,
            Some(env) => Some(
                environment_of(env, base).map_err(|e| invalid(path, "environment".into(), e))?,
            ),
        };
        // A constant environment is never light-sampled (see `integrator`): its escapes get
        // MIS weight 1 because the light-sampling density toward it is 0.
        let sampled_environment = environment.as_ref().is_some_and(|e| !e.is_constant());
        let environment_probability = match (sampled_environment, !lights.is_empty()) {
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
        let mut world = World {
            bvh,
            materials,
            lights,
            light_distribution: None,
            environment,
            environment_probability: 0.0,
            scale,
            light_selection: Default::default(),
        };
        world
            .set_environment_probability(environment_probability)
            .map_err(|e| invalid(path, "shapes".into(), e))?;
        Ok(world)
    }

    /// The index of the environment's entry in [`World::light_distribution`] (after the
    /// area lights).
    pub fn environment_entry(&self) -> usize {
        self.lights.len()
    }

    /// Rebuilds [`World::light_distribution`] so that next-event estimation picks the
    /// environment with probability `p` (clamped into [0, 1]; 0 without an environment) and
    /// the area lights ∝ power with the rest (all of it without an environment). The table's
    /// weights are the lights' powers `Wᵢ` and, for the environment, `p/(1 − p) · Σ Wᵢ`
    /// (just 1, with the lights' weights 0, when `p = 1` or there are no lights).
    pub fn set_environment_probability(&mut self, p: f32) -> Result<(), String> {
        let p = if self.environment.is_some() {
            p.clamp(0.0, 1.0)
        } else {
            0.0
        };
        let mut weights: Vec<f32> = self
            .lights
            .iter()
            .map(|l| l.area * luminance(l.emission).max(1e-6))
            .collect();
        if p > 0.0 {
            let total: f64 = weights.iter().map(|&w| w as f64).sum();
            if p >= 1.0 || total <= 0.0 {
                weights.iter_mut().for_each(|w| *w = 0.0);
                weights.push(1.0);
            } else {
                weights.push((total * p as f64 / (1.0 - p as f64)) as f32);
            }
        }
        self.light_distribution = if weights.is_empty() {
            None
        } else {
            Some(Discrete1D::from_weights(&weights).map_err(|e| e.to_string())?)
        };
        self.environment_probability = match &self.light_distribution {
            Some(d) if p > 0.0 => d.pmf(self.environment_entry()),
            _ => 0.0,
        };
        Ok(())
    }
}

fn material_of(desc: &MaterialDesc) -> Result<Material, String> {
    match desc {
        MaterialDesc::Diffuse { reflectance } => Lambertian::new(Vec3::from_array(*reflectance))
            .map(Material::Diffuse)
            .map_err(|e| e.to_string()),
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
