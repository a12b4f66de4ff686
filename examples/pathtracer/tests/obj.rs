//! Triangle meshes from OBJ files: faces are triangulated, mapped by `to_world`, and usable as
//! area lights; a missing mesh file is a clear error.

use pathtracer::scene::parse_scene;
use pathtracer::world::World;

const CUBE_OBJ: &str = "v -1 -1 -1\nv 1 -1 -1\nv 1 1 -1\nv -1 1 -1\nv -1 -1 1\nv 1 -1 1\nv 1 1 1\nv -1 1 1\n\
f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 4 8 7 3\nf 1 5 8 4\nf 2 3 7 6\n";

fn scene_with_obj(filename: &str) -> String {
    format!(
        r#"{{
  "camera": {{ "to_world": [[1,0,0,0],[0,1,0,0],[0,0,1,-5],[0,0,0,1]], "fov_degrees": 40, "width": 8, "height": 8 }},
  "materials": {{ "white": {{ "type": "diffuse", "reflectance": [0.5, 0.5, 0.5] }} }},
  "shapes": [ {{ "type": "obj", "filename": "{filename}", "material": "white", "emission": [1, 1, 1],
                "to_world": [[2,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]] }} ]
}}"#
    )
}

#[test]
fn obj_cube_becomes_twelve_emitting_triangles_with_the_transformed_area() {
    let dir = std::env::temp_dir().join(format!("pt-obj-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("cube.obj"), CUBE_OBJ).unwrap();
    let path = dir.join("scene.json");
    let desc = parse_scene(&scene_with_obj("cube.obj"), &path).unwrap();
    let world = World::build(&desc, &path).unwrap();
    std::fs::remove_dir_all(&dir).ok();
    assert_eq!(world.bvh.primitives().len(), 12);
    assert_eq!(world.lights.len(), 12);
    // The cube [-1,1]³ stretched to x ∈ [-2, 2]: faces 2 × (4·2) + 2 × (4·2) + 2 × (2·2) = 40.
    let area: f32 = world.lights.iter().map(|l| l.area).sum();
    assert!((area - 40.0).abs() < 1e-4, "total area {area}");
    // Counter-clockwise faces seen from outside: every normal points away from the centre.
    for prim in world.bvh.primitives() {
        let (lo, hi) = prim.bounds();
        let centre = (lo + hi) * 0.5;
        assert!(prim.normal_at(centre).dot(centre) > 0.0);
    }
}

#[test]
fn missing_obj_file_is_an_error_naming_the_shape_and_file() {
    let path = std::env::temp_dir().join("pt-obj-missing/scene.json");
    let desc = parse_scene(&scene_with_obj("nowhere.obj"), &path).unwrap();
    let message = World::build(&desc, &path)
        .err()
        .expect("the mesh is missing")
        .to_string();
    assert!(
        message.contains("shapes[0]") && message.contains("nowhere.obj"),
        "{message}"
    );
}
