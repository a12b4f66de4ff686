//! Bad input gives a clear message and a non-zero exit, never a panic.

use std::process::Command;

fn run_with_scene(text: Option<&str>, name: &str) -> (i32, String) {
    let dir = std::env::temp_dir().join(format!("pt-errors-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let scene = dir.join(format!("{name}.json"));
    if let Some(text) = text {
        std::fs::write(&scene, text).unwrap();
    }
    let output = Command::new(env!("CARGO_BIN_EXE_pathtracer"))
        .args(["--quiet", "--spp", "1", "--scene"])
        .arg(&scene)
        .arg("--output")
        .arg(dir.join("out.png"))
        .output()
        .unwrap();
    std::fs::remove_dir_all(&dir).ok();
    let stderr = String::from_utf8_lossy(&output.stderr).into_owned();
    assert!(
        !stderr.contains("panicked"),
        "{name}: the program panicked: {stderr}"
    );
    (output.status.code().unwrap_or(-1), stderr)
}

fn cornell_with(from: &str, to: &str) -> String {
    let text = std::fs::read_to_string(pathtracer::scenes_dir().join("cornell-box.json")).unwrap();
    assert!(text.contains(from), "fixture: {from} not in the scene");
    text.replacen(from, to, 1)
}

#[test]
fn missing_scene_file_is_an_error_naming_the_file() {
    let (code, stderr) = run_with_scene(None, "missing");
    assert_ne!(code, 0);
    assert!(
        stderr.contains("cannot read") && stderr.contains("missing.json"),
        "{stderr}"
    );
}

#[test]
fn malformed_json_reports_line_and_column() {
    let text = cornell_with("\"fov_degrees\": 39.3077,", "\"fov_degrees\": 39.3077,,");
    let (code, stderr) = run_with_scene(Some(&text), "malformed");
    assert_ne!(code, 0);
    // The stray comma is on line 17 of the shipped file.
    assert!(stderr.contains("malformed.json:17:"), "{stderr}");
}

#[test]
fn unknown_material_name_is_reported_with_the_shape() {
    let text = cornell_with("\"material\": \"red\"", "\"material\": \"crimson\"");
    let (code, stderr) = run_with_scene(Some(&text), "material");
    assert_ne!(code, 0);
    assert!(
        stderr.contains("unknown material \"crimson\"") && stderr.contains("shapes[4].material"),
        "{stderr}"
    );
}

#[test]
fn non_finite_number_is_reported_with_its_path() {
    let text = cornell_with("[18.387, 13.9873, 6.75357]", "[18.387, 1e39, 6.75357]");
    let (code, stderr) = run_with_scene(Some(&text), "nonfinite");
    assert_ne!(code, 0);
    assert!(
        stderr.contains("emission[1]") && stderr.contains("not finite"),
        "{stderr}"
    );
}

#[test]
fn unknown_field_is_rejected() {
    let text = cornell_with("\"fov_degrees\"", "\"fov_degree\"");
    let (code, stderr) = run_with_scene(Some(&text), "field");
    assert_ne!(code, 0);
    assert!(stderr.contains("fov_degree"), "{stderr}");
}

#[test]
fn phong_that_violates_energy_conservation_is_rejected() {
    let text = cornell_with(
        "\"type\": \"diffuse\",\n      \"reflectance\": [0.570068, 0.0430135, 0.0443706]",
        "\"type\": \"phong\", \"diffuse\": [0.6, 0.1, 0.1], \"specular\": [0.6, 0.1, 0.1], \"exponent\": 10",
    );
    let (code, stderr) = run_with_scene(Some(&text), "phong");
    assert_ne!(code, 0);
    assert!(stderr.contains("materials.red"), "{stderr}");
}

/// Issue #22: a 2·10⁹ × 2·10⁹ camera used to hang (still running after 20 s); now it is an
/// error naming the bound, at once.
#[test]
fn huge_camera_is_rejected_with_the_pixel_bound() {
    let text = cornell_with(
        "\"width\": 256,\n    \"height\": 256",
        "\"width\": 2000000000,\n    \"height\": 2000000000",
    );
    let started = std::time::Instant::now();
    let (code, stderr) = run_with_scene(Some(&text), "huge");
    assert_ne!(code, 0);
    assert!(
        stderr.contains("camera") && stderr.contains("exceeds 16384"),
        "{stderr}"
    );
    assert!(started.elapsed().as_secs() < 20, "{:?}", started.elapsed());
    // 8192 × 8192: each side is allowed, the pixel count is not.
    let text = cornell_with(
        "\"width\": 256,\n    \"height\": 256",
        "\"width\": 8192,\n    \"height\": 8192",
    );
    let (code, stderr) = run_with_scene(Some(&text), "many-pixels");
    assert_ne!(code, 0);
    assert!(stderr.contains("exceeds 33554432"), "{stderr}");
}

/// Issue #22: an all-zero `camera.to_world` used to render a black image with exit code 0.
#[test]
fn singular_or_sheared_camera_matrix_is_rejected() {
    let camera = "[-1.0, 0.0, 0.0, 0.0],\n      [0.0, 1.0, 0.0, 0.0],\n      [0.0, 0.0, -1.0, 3.9],\n      [0.0, 0.0, 0.0, 1.0]";
    let zeros = "[0.0, 0.0, 0.0, 0.0],\n      [0.0, 0.0, 0.0, 0.0],\n      [0.0, 0.0, 0.0, 0.0],\n      [0.0, 0.0, 0.0, 1.0]";
    let (code, stderr) = run_with_scene(Some(&cornell_with(camera, zeros)), "singular");
    assert_ne!(code, 0);
    assert!(
        stderr.contains("camera.to_world") && stderr.contains("singular"),
        "{stderr}"
    );
    let all_zero = zeros.replace("1.0]", "0.0]");
    let (code, stderr) = run_with_scene(Some(&cornell_with(camera, &all_zero)), "zero");
    assert_ne!(code, 0);
    assert!(stderr.contains("camera.to_world[3]"), "{stderr}");
    let sheared = camera.replacen("[0.0, 1.0, 0.0, 0.0]", "[0.5, 1.0, 0.0, 0.0]", 1);
    let (code, stderr) = run_with_scene(Some(&cornell_with(camera, &sheared)), "sheared");
    assert_ne!(code, 0);
    assert!(stderr.contains("not a similarity"), "{stderr}");
}
