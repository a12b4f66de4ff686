//! The command line: both output formats at once, and a time budget that stops early and
//! reports the samples per pixel actually taken.

use std::process::Command;

#[test]
fn time_budget_stops_early_writes_both_outputs_and_reports_the_spp_taken() {
    let dir = std::env::temp_dir().join(format!("pt-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let (png, exr) = (dir.join("out.png"), dir.join("out.exr"));
    let output = Command::new(env!("CARGO_BIN_EXE_pathtracer"))
        .args([
            "--quiet",
            "--width",
            "16",
            "--height",
            "16",
            "--spp",
            "1000000",
            "--time-budget",
            "0.5",
        ])
        .arg("--output")
        .arg(&png)
        .arg(&exr)
        .output()
        .unwrap();
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    let summary = String::from_utf8_lossy(&output.stdout).into_owned();
    // "16×16, N spp, sampler sobol, …": N is a power of two below the million asked for.
    let spp: u32 = summary
        .split(", ")
        .nth(1)
        .and_then(|s| s.strip_suffix(" spp"))
        .unwrap()
        .parse()
        .unwrap();
    assert!(spp < 1_000_000 && spp.is_power_of_two(), "{summary}");
    assert!(
        summary.contains("sampler sobol") && summary.contains("mean RGB"),
        "{summary}"
    );
    let image = pathtracer::image_io::read_linear_image(&exr).unwrap();
    assert_eq!((image.width, image.height), (16, 16));
    assert!(std::fs::metadata(&png).unwrap().len() > 0);
    std::fs::remove_dir_all(&dir).ok();
}
