//! Golden vectors: the exact output bits of every sampling warp at three inputs.
//!
//! The crate promises bit-identical results on x86_64, wasm32 and Cortex-M (all
//! transcendental functions go through `libm`, no FMA); these bits were recorded on x86_64
//! and any target whose output differs breaks that promise.

use glam::Vec2;
use vzorek::warp::*;

/// The outputs of every warp at `u`, concatenated, as bits: polar disk (2), concentric disk
/// (2), cosine concentric (3), cosine polar (3), uniform hemisphere (3), sphere (3),
/// Phong n = 20 (3), cone cos θ_max = 0.9 (3), triangle (3).
fn warp_bits(u: Vec2) -> Vec<u32> {
    [
        sample_uniform_disk_polar(u).to_array().to_vec(),
        sample_uniform_disk_concentric(u).to_array().to_vec(),
        sample_cosine_hemisphere(u).to_array().to_vec(),
        sample_cosine_hemisphere_polar(u).to_array().to_vec(),
        sample_uniform_hemisphere(u).to_array().to_vec(),
        sample_uniform_sphere(u).to_array().to_vec(),
        sample_phong_lobe(u, 20.0).to_array().to_vec(),
        sample_uniform_cone(u, 0.9).to_array().to_vec(),
        sample_uniform_triangle(u).to_array().to_vec(),
    ]
    .concat()
    .iter()
    .map(|x| x.to_bits())
    .collect()
}

const GOLDEN: [(Vec2, [u32; 25]); 3] = [
    (
        Vec2::new(0.1, 0.7),
        [
            0x3f2d477f, 0x3efbca1e, 0xbf3d35e6, 0x3e9cbf44, 0xbf3d35e6, 0x3e9cbf44, 0x3f199999,
            0xbe9618fb, 0xbf66f9f2, 0x3ea1e89b, 0xbe09ee1f, 0xbed440ac, 0x3f666666, 0xbe3ddc2f,
            0xbf12150f, 0x3f4ccccd, 0xbe0c6ade, 0xbed81485, 0x3f656a1e, 0xbd328dc5, 0xbe09620a,
            0x3f7d70a4, 0x3d4ccccd, 0x3f266666, 0x3e99999a,
        ],
    ),
    (
        Vec2::new(0.93, 0.21),
        [
            0x3ed44c32, 0xbe47cca4, 0x3f3dfd8c, 0xbede7a43, 0x3f3dfd8c, 0xbede7a43, 0x3f02a2a1,
            0x3d86c0ab, 0x3e8334e8, 0x3f76e0a1, 0x3e7e08a9, 0x3f77595b, 0x3d8f5c28, 0x3e01f362,
            0x3efd0fef, 0xbf5c28f6, 0x3ca913ad, 0x3da4a0b0, 0x3f7f1dea, 0x3dd67d30, 0x3ed0d847,
            0x3f683126, 0x3f533333, 0x3dd70a3d, 0x3d8f5c28,
        ],
    ),
    (
        Vec2::new(0.5, 0.0),
        [
            0x80000000, 0x80000000, 0x80000000, 0xbf7ffff8, 0x80000000, 0xbf7ffff8, 0x3a7ffffe,
            0x3f3504f3, 0x00000000, 0x3f3504f3, 0x3f5db3d7, 0x00000000, 0x3f000000, 0x3f800000,
            0x00000000, 0x00000000, 0x3e81685f, 0x00000000, 0x3f77b02a, 0x3e9fdf39, 0x00000000,
            0x3f733333, 0x3f000000, 0x00000000, 0x3f000000,
        ],
    ),
];

#[test]
fn every_warp_reproduces_its_golden_output_bits() {
    for (u, expected) in GOLDEN {
        assert_eq!(warp_bits(u), expected.to_vec(), "u = {u}");
    }
}
