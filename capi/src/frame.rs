//! The shading frame: `vzorek::frame::Frame`.

use crate::types::vzorek_vec3;
use glam::Vec3;
use vzorek::frame::Frame;

/// An orthonormal frame: `z` is the normal, `x` and `y` span the tangent plane.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct vzorek_frame {
    /// First tangent.
    pub x: vzorek_vec3,
    /// Second tangent, `z × x`.
    pub y: vzorek_vec3,
    /// The normal.
    pub z: vzorek_vec3,
}

impl From<vzorek_frame> for Frame {
    #[inline(always)]
    fn from(f: vzorek_frame) -> Frame {
        Frame {
            x: f.x.into(),
            y: f.y.into(),
            z: f.z.into(),
        }
    }
}

impl From<Frame> for vzorek_frame {
    #[inline(always)]
    fn from(f: Frame) -> vzorek_frame {
        vzorek_frame {
            x: f.x.into(),
            y: f.y.into(),
            z: f.z.into(),
        }
    }
}

/// The frame around `n` (normalised first; a zero or non-finite `n` gives the identity
/// frame), with the tangents of Duff et al., "Building an Orthonormal Basis, Revisited"
/// (JCGT 2017), as glam's `any_orthonormal_pair` computes them.
#[no_mangle]
pub extern "C" fn vzorek_frame_from_normal(n: vzorek_vec3) -> vzorek_frame {
    Frame::from_normal(Vec3::from(n)).into()
}

/// `v` in the frame's coordinates: `(v·x, v·y, v·z)`.
#[no_mangle]
pub extern "C" fn vzorek_frame_to_local(frame: vzorek_frame, v: vzorek_vec3) -> vzorek_vec3 {
    Frame::from(frame).to_local(v.into()).into()
}

/// `v` given in the frame's coordinates, back in world space: `x·v.x + y·v.y + z·v.z`.
#[no_mangle]
pub extern "C" fn vzorek_frame_to_world(frame: vzorek_frame, v: vzorek_vec3) -> vzorek_vec3 {
    Frame::from(frame).to_world(v.into()).into()
}
