//! The plain vector structs of the ABI and their conversions to glam.

use glam::{UVec2, UVec4, Vec2, Vec3, Vec4};

/// A 2D vector or a pair of sample values in [0, 1).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct vzorek_vec2 {
    /// First component.
    pub x: f32,
    /// Second component.
    pub y: f32,
}

/// A 3D vector (a direction, a colour, barycentric coordinates).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct vzorek_vec3 {
    /// First component.
    pub x: f32,
    /// Second component.
    pub y: f32,
    /// Third component.
    pub z: f32,
}

/// Four values: four sample values in [0, 1), or the corner weights of
/// `vzorek_sample_bilinear`.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct vzorek_vec4 {
    /// First component.
    pub x: f32,
    /// Second component.
    pub y: f32,
    /// Third component.
    pub z: f32,
    /// Fourth component.
    pub w: f32,
}

/// A pair of 0.32 fixed-point fractions (or of pixel coordinates).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct vzorek_uvec2 {
    /// First component.
    pub x: u32,
    /// Second component.
    pub y: u32,
}

impl From<vzorek_vec2> for Vec2 {
    #[inline(always)]
    fn from(v: vzorek_vec2) -> Vec2 {
        Vec2::new(v.x, v.y)
    }
}

impl From<Vec2> for vzorek_vec2 {
    #[inline(always)]
    fn from(v: Vec2) -> vzorek_vec2 {
        vzorek_vec2 { x: v.x, y: v.y }
    }
}

impl From<vzorek_vec3> for Vec3 {
    #[inline(always)]
    fn from(v: vzorek_vec3) -> Vec3 {
        Vec3::new(v.x, v.y, v.z)
    }
}

impl From<Vec3> for vzorek_vec3 {
    #[inline(always)]
    fn from(v: Vec3) -> vzorek_vec3 {
        vzorek_vec3 {
            x: v.x,
            y: v.y,
            z: v.z,
        }
    }
}

impl From<Vec4> for vzorek_vec4 {
    #[inline(always)]
    fn from(v: Vec4) -> vzorek_vec4 {
        vzorek_vec4 {
            x: v.x,
            y: v.y,
            z: v.z,
            w: v.w,
        }
    }
}

impl From<vzorek_uvec2> for UVec2 {
    #[inline(always)]
    fn from(v: vzorek_uvec2) -> UVec2 {
        UVec2::new(v.x, v.y)
    }
}

impl From<UVec2> for vzorek_uvec2 {
    #[inline(always)]
    fn from(v: UVec2) -> vzorek_uvec2 {
        vzorek_uvec2 { x: v.x, y: v.y }
    }
}

impl From<vzorek_vec4> for Vec4 {
    #[inline(always)]
    fn from(v: vzorek_vec4) -> Vec4 {
        Vec4::new(v.x, v.y, v.z, v.w)
    }
}

/// Four 0.32 fixed-point fractions.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct vzorek_uvec4 {
    /// First component.
    pub x: u32,
    /// Second component.
    pub y: u32,
    /// Third component.
    pub z: u32,
    /// Fourth component.
    pub w: u32,
}

impl From<UVec4> for vzorek_uvec4 {
    #[inline(always)]
    fn from(v: UVec4) -> vzorek_uvec4 {
        vzorek_uvec4 {
            x: v.x,
            y: v.y,
            z: v.z,
            w: v.w,
        }
    }
}
