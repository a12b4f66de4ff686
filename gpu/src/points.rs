//! The demo of `docs/gpu-points.png`: the first [`POINTS`] 2D samples (dimension 0) of
//! `Independent`, `Sobol` and `ZSobol` in a few pixels, drawn once by a compute shader over
//! `vzorek.wgsl` and once on the CPU by the crate, side by side.
//!
//! Both drawings place a point at `⌊x · PANEL / 2³²⌋` of its 0.32 bits (integer arithmetic
//! only) and run the same per-pixel test, so they are identical exactly when the samplers'
//! bits are: the parity test asserts it pixel for pixel.

use glam::UVec2;
use vzorek::sampler::{Independent, SampleKey, SamplePattern, Sobol, ZSobol};

use crate::Gpu;

/// Points per panel: the first 64 samples of a pixel.
pub const POINTS: u32 = 64;
/// The side of one panel, in image pixels.
pub const PANEL: u32 = 96;
/// The seed every sampler is built with.
pub const SEED: u64 = 2026;
/// The sample count the samplers are built for (ZSobol's round length).
pub const SAMPLES_PER_PIXEL: u32 = 64;
/// The image pixels whose samples are drawn: one panel column each.
pub const PIXELS: [UVec2; 4] = [
    UVec2::new(0, 0),
    UVec2::new(1, 0),
    UVec2::new(0, 1),
    UVec2::new(1, 1),
];
/// Panel rows: Independent, Sobol, ZSobol.
pub const SAMPLERS: u32 = 3;
/// The width of one drawing.
pub const WIDTH: u32 = PANEL * PIXELS.len() as u32;
/// The height of one drawing.
pub const HEIGHT: u32 = PANEL * SAMPLERS;

/// RGBA8 colours (little-endian words): background, panel border, and one per sampler.
const BACKGROUND: u32 = 0xff_20_20_20;
const BORDER: u32 = 0xff_60_60_60;
const COLOURS: [u32; 3] = [0xff_3c_8c_ff, 0xff_ff_c8_40, 0xff_60_e0_70];

/// The point of `bits` in a panel: `⌊x · PANEL / 2³²⌋`, `⌊y · PANEL / 2³²⌋`.
fn place(bits: UVec2) -> (u32, u32) {
    (
        vzorek::fixed::scale_to_range(bits.x, PANEL),
        vzorek::fixed::scale_to_range(bits.y, PANEL),
    )
}

/// The colour of image pixel `(x, y)` given the panel's points.
fn shade(x: u32, y: u32, points: impl Iterator<Item = (u32, u32)>, colour: u32) -> u32 {
    let (lx, ly) = (x % PANEL, y % PANEL);
    for (px, py) in points {
        if lx.abs_diff(px) <= 1 && ly.abs_diff(py) <= 1 {
            return colour;
        }
    }
    if lx == 0 || ly == 0 {
        BORDER
    } else {
        BACKGROUND
    }
}

/// The CPU drawing, `WIDTH × HEIGHT` RGBA8 words, row-major.
pub fn cpu_image() -> Vec<u32> {
    let independent = *Independent::new(SAMPLES_PER_PIXEL, SEED).unwrap().pattern();
    let sobol = *Sobol::new(SAMPLES_PER_PIXEL, SEED).unwrap().pattern();
    let zsobol = *ZSobol::new(SAMPLES_PER_PIXEL, SEED).unwrap().pattern();
    let points = |sampler: u32, pixel: UVec2| -> Vec<(u32, u32)> {
        (0..POINTS)
            .map(|k| {
                let key = SampleKey::new(pixel, k, 0);
                place(match sampler {
                    0 => independent.sample_2d_bits(key),
                    1 => sobol.sample_2d_bits(key),
                    _ => zsobol.sample_2d_bits(key),
                })
            })
            .collect()
    };
    let panels: Vec<Vec<Vec<(u32, u32)>>> = (0..SAMPLERS)
        .map(|s| PIXELS.iter().map(|&p| points(s, p)).collect())
        .collect();
    let mut image = Vec::with_capacity((WIDTH * HEIGHT) as usize);
    for y in 0..HEIGHT {
        for x in 0..WIDTH {
            let (column, row) = ((x / PANEL) as usize, y / PANEL);
            let panel = &panels[row as usize][column];
            image.push(shade(x, y, panel.iter().copied(), COLOURS[row as usize]));
        }
    }
    image
}

/// The GPU drawing: the same image from a compute shader over `vzorek.wgsl`, one invocation
/// per image pixel.
pub fn gpu_image(gpu: &Gpu) -> Vec<u32> {
    let pixels: Vec<u32> = PIXELS.iter().flat_map(|p| [p.x, p.y]).collect();
    let body = format!(
        "let x = i % {WIDTH}u;\nlet y = i / {WIDTH}u;\n\
         let column = x / {PANEL}u;\nlet row = y / {PANEL}u;\n\
         let lx = x % {PANEL}u;\nlet ly = y % {PANEL}u;\n\
         let pixel = vec2<u32>(input[2u * column], input[2u * column + 1u]);\n\
         let seed = vec2<u32>({seed_lo}u, {seed_hi}u);\n\
         let colours = array<u32, 3>({c0}u, {c1}u, {c2}u);\n\
         var colour = select({BACKGROUND}u, {BORDER}u, lx == 0u || ly == 0u);\n\
         let zsobol = vz_zsobol_default(seed, {SAMPLES_PER_PIXEL}u);\n\
         for (var k = 0u; k < {POINTS}u; k = k + 1u) {{\n\
             var bits: vec2<u32>;\n\
             if (row == 0u) {{ bits = vz_independent_2d_bits(seed, pixel, k, 0u); }}\n\
             else if (row == 1u) {{ bits = vz_sobol_2d_bits(seed, pixel, k, 0u); }}\n\
             else {{ bits = vz_zsobol_2d_bits(zsobol, pixel, k, 0u); }}\n\
             let px = vz_scale_to_range(bits.x, {PANEL}u);\n\
             let py = vz_scale_to_range(bits.y, {PANEL}u);\n\
             let dx = max(lx, px) - min(lx, px);\n\
             let dy = max(ly, py) - min(ly, py);\n\
             if (dx <= 1u && dy <= 1u) {{ colour = colours[row]; break; }}\n\
         }}\n\
         output[i] = colour;",
        seed_lo = SEED as u32,
        seed_hi = (SEED >> 32) as u32,
        c0 = COLOURS[0],
        c1 = COLOURS[1],
        c2 = COLOURS[2],
    );
    let count = WIDTH * HEIGHT;
    gpu.run(&body, count, &pixels, &[], count as usize)
}

/// The two drawings side by side (GPU left, CPU right, a gap of 8 pixels) as RGBA8 bytes:
/// `(width, height, bytes)`.
pub fn side_by_side(gpu: &[u32], cpu: &[u32]) -> (u32, u32, Vec<u8>) {
    const GAP: u32 = 8;
    let width = 2 * WIDTH + GAP;
    let mut bytes = Vec::with_capacity((width * HEIGHT * 4) as usize);
    for y in 0..HEIGHT {
        for x in 0..width {
            let word = if x < WIDTH {
                gpu[(y * WIDTH + x) as usize]
            } else if x < WIDTH + GAP {
                0xff_ff_ff_ff
            } else {
                cpu[(y * WIDTH + x - WIDTH - GAP) as usize]
            };
            bytes.extend_from_slice(&word.to_le_bytes());
        }
    }
    (width, HEIGHT, bytes)
}

/// Writes RGBA8 `bytes` of `width × height` as a PNG.
pub fn write_png(
    path: &std::path::Path,
    width: u32,
    height: u32,
    bytes: &[u8],
) -> std::io::Result<()> {
    let file = std::io::BufWriter::new(std::fs::File::create(path)?);
    let mut encoder = png::Encoder::new(file, width, height);
    encoder.set_color(png::ColorType::Rgba);
    encoder.set_depth(png::BitDepth::Eight);
    let mut writer = encoder.write_header().map_err(std::io::Error::other)?;
    writer
        .write_image_data(bytes)
        .map_err(std::io::Error::other)?;
    writer.finish().map_err(std::io::Error::other)
}

/// Reads a PNG written by [`write_png`]: `(width, height, RGBA8 bytes)`.
pub fn read_png(path: &std::path::Path) -> std::io::Result<(u32, u32, Vec<u8>)> {
    let decoder = png::Decoder::new(std::io::BufReader::new(std::fs::File::open(path)?));
    let mut reader = decoder.read_info().map_err(std::io::Error::other)?;
    let mut bytes = vec![0; reader.output_buffer_size().unwrap_or(0)];
    let info = reader
        .next_frame(&mut bytes)
        .map_err(std::io::Error::other)?;
    bytes.truncate(info.buffer_size());
    Ok((info.width, info.height, bytes))
}
