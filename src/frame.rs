//! Orthonormal frames built from one vector.
