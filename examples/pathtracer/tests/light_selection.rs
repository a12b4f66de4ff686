//! Next-event estimation reaches every light: the light choice takes the sampler's 32 bits
//! (`Discrete1D::sample_bits`) from one table of the area lights and the environment.
//!
//! The review's finding: the integrator chose the environment with `u < p_env`, stretched
//! the rest back with `(u − p_env)/(1 − p_env)` in `f32` and called `Discrete1D::sample(f32)`:
//! 23 bits, so lights owning less than 2⁻²³ of the table could never be chosen.

use pathtracer::integrator::choose_light;
use pathtracer::scene::parse_scene;
use pathtracer::world::World;
use std::path::Path;
use vzorek::rng::Pcg32;

/// 20 000 small emitting spheres with powers log-uniform over six decades, under the
/// procedural sky (so the environment is light-sampled with probability ½).
fn many_lights_scene(count: usize) -> String {
    let mut rng = Pcg32::new(606, 0);
    let shapes: Vec<String> = (0..count)
        .map(|i| {
            let power = 10f32.powf(6.0 * rng.next_f32());
            let (x, z) = ((i % 200) as f32 * 0.1, (i / 200) as f32 * 0.1);
            format!(
                r#"{{"type": "sphere", "center": [{x}, 0, {z}], "radius": 0.01, "material": "grey", "emission": [{power}, {power}, {power}]}}"#
            )
        })
        .collect();
    format!(
        r#"{{
  "camera": {{ "to_world": [[1,0,0,0],[0,1,0,0],[0,0,1,-5],[0,0,0,1]], "fov_degrees": 40, "width": 8, "height": 8 }},
  "materials": {{ "grey": {{ "type": "diffuse", "reflectance": [0.5, 0.5, 0.5] }} }},
  "shapes": [{}],
  "environment": {{ "type": "sky", "width": 32, "height": 16 }}
}}"#,
        shapes.join(",\n")
    )
}

#[test]
fn every_light_of_positive_power_is_reachable_through_the_sampler_bits() {
    let count = 20_000;
    let path = Path::new("inline-many-lights.json");
    let desc = parse_scene(&many_lights_scene(count), path).unwrap();
    let world = World::build(&desc, path).unwrap();
    assert_eq!(world.lights.len(), count);
    assert!((world.environment_probability - 0.5).abs() < 1e-6);
    let table = world.light_distribution.as_ref().unwrap();
    // Entry i is chosen by the bits of its own interval, whose first code is invert_bits(i, 0).
    for entry in 0..=count {
        let start = table.invert_bits(entry, 0);
        let chosen = choose_light(&world, start).unwrap();
        assert_eq!(
            chosen.index, entry,
            "entry {entry} not reached from its first code"
        );
        assert!(chosen.pmf > 0.0 && chosen.pmf == table.pmf(entry));
    }
    // The old path, for the record: u = to_f32(bits), env if u < ½, else
    // sample((u − ½)/½). Count the area lights no u can reach: a light is reachable iff
    // its interval holds a value of the 2⁻²³ grid the stretched u lands on.
    let p_env = world.environment_probability;
    let mut reachable = vec![false; count];
    for k in 0..(1u32 << 23) {
        let u = p_env + k as f32 * 2f32.powi(-24);
        let stretched = ((u - p_env) / (1.0 - p_env)).clamp(0.0, vzorek::ONE_MINUS_EPSILON);
        let index = table.sample(stretched).index;
        if index < count {
            reachable[index] = true;
        }
    }
    let unreachable = reachable.iter().filter(|r| !**r).count();
    eprintln!("old path: {unreachable} of {count} lights unreachable");
    assert!(unreachable > 1000, "{unreachable}");
}
