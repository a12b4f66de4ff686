//! Prints the parity table of BENCHMARKS.md (`cargo run --release --bin gpu-parity`) and,
//! with `--write-png`, redraws `docs/gpu-points.png`.

fn main() {
    let gpu = vzorek_gpu::Gpu::new().unwrap_or_else(|e| {
        eprintln!("{e}");
        std::process::exit(1);
    });
    println!("adapter: {}\n", gpu.adapter_name());
    let families = vzorek_gpu::parity::all(&gpu);
    print!("{}", vzorek_gpu::parity::markdown(&families));
    for f in &families {
        if let Some((ratio, case)) = &f.worst {
            println!("worst {}: {ratio:.2e} of the tolerance at {case}", f.name);
        }
        if let Some(case) = &f.largest {
            println!("largest difference {}: {case}", f.name);
        }
    }
    let gpu_image = vzorek_gpu::points::gpu_image(&gpu);
    let cpu_image = vzorek_gpu::points::cpu_image();
    let differing = gpu_image
        .iter()
        .zip(&cpu_image)
        .filter(|(a, b)| a != b)
        .count();
    println!(
        "\ndemo image: {} pixels, {differing} differ",
        cpu_image.len()
    );
    if std::env::args().any(|a| a == "--write-png") {
        let (w, h, bytes) = vzorek_gpu::points::side_by_side(&gpu_image, &cpu_image);
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../docs/gpu-points.png");
        vzorek_gpu::points::write_png(&path, w, h, &bytes).expect("writing docs/gpu-points.png");
        println!("wrote {}", path.display());
    }
    let failed = families.iter().any(|f| f.mismatches > 0) || differing > 0;
    std::process::exit(i32::from(failed));
}
