//! The pinhole camera of the scene conventions: at the origin of its local frame, looking along
//! local +z, local +y up, local +x toward the image's LEFT edge (so Mitsuba's Cornell box shows
//! its red wall on the left); `fov_degrees` spans the axis named by `fov_axis` (by default the
//! smaller image axis).

use crate::geometry::{Ray, matrix_from_rows, transform_point};
use crate::scene::{CameraDesc, FovAxis};
use glam::{Mat3, Vec2, Vec3};

/// A pinhole camera for a `width × height` image.
#[derive(Debug, Clone, Copy)]
pub struct Camera {
    origin: Vec3,
    rotation: Mat3,
    /// Half the image plane's extent at distance 1, in local x and y.
    half_extent: Vec2,
    width: u32,
    height: u32,
}

impl Camera {
    /// The camera of `desc`, rendering at `width × height` (which may override the file's).
    pub fn new(desc: &CameraDesc, width: u32, height: u32) -> Camera {
        let m = matrix_from_rows(&desc.to_world);
        let tan_half = (desc.fov_degrees.to_radians() * 0.5).tan();
        let aspect = width as f32 / height as f32;
        let along_x = match desc.fov_axis {
            FovAxis::X => true,
            FovAxis::Y => false,
            FovAxis::Smaller => width <= height,
        };
        let half_extent = if along_x {
            Vec2::new(tan_half, tan_half / aspect)
        } else {
            Vec2::new(tan_half * aspect, tan_half)
        };
        Camera {
            origin: transform_point(&m, Vec3::ZERO),
            rotation: Mat3::from_mat4(m),
            half_extent,
            width,
            height,
        }
    }

    /// Image size in pixels.
    pub fn resolution(&self) -> (u32, u32) {
        (self.width, self.height)
    }

    /// The ray through film position `(x, y)` in pixels (0,0 = the image's top-left corner;
    /// x grows to the right, y downward).
    pub fn ray(&self, film: Vec2) -> Ray {
        let s = film.x / self.width as f32;
        let t = film.y / self.height as f32;
        // Left edge (s = 0) is local +x; top edge (t = 0) is local +y.
        let local = Vec3::new(
            (1.0 - 2.0 * s) * self.half_extent.x,
            (1.0 - 2.0 * t) * self.half_extent.y,
            1.0,
        );
        Ray::new(self.origin, (self.rotation * local).normalize())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn identity_camera(width: u32, height: u32) -> Camera {
        let desc = CameraDesc {
            to_world: [
                [1.0, 0.0, 0.0, 0.0],
                [0.0, 1.0, 0.0, 0.0],
                [0.0, 0.0, 1.0, 0.0],
                [0.0, 0.0, 0.0, 1.0],
            ],
            fov_degrees: 90.0,
            fov_axis: FovAxis::Smaller,
            width,
            height,
        };
        Camera::new(&desc, width, height)
    }

    #[test]
    fn image_left_edge_looks_toward_local_plus_x() {
        let cam = identity_camera(100, 50);
        let left = cam.ray(Vec2::new(0.0, 25.0)).direction;
        let top = cam.ray(Vec2::new(50.0, 0.0)).direction;
        assert!(left.x > 0.0 && left.y.abs() < 1e-6);
        assert!(top.y > 0.0 && top.x.abs() < 1e-6);
    }

    #[test]
    fn fov_spans_the_smaller_axis() {
        // 90° over the height (the smaller axis): the top edge is 45° up.
        let cam = identity_camera(100, 50);
        let top = cam.ray(Vec2::new(50.0, 0.0)).direction;
        assert!((top.y - top.z).abs() < 1e-6);
        let tall = identity_camera(50, 100);
        let left = tall.ray(Vec2::new(0.0, 50.0)).direction;
        assert!((left.x - left.z).abs() < 1e-6);
    }
}
