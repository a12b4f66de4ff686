//! Warps from the unit square to disks, hemispheres, spheres, cones, triangles and lobes.
