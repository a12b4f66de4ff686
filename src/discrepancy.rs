//! Star discrepancy of point sets: exact in 1D and 2D, L2-star (Warnock) in any dimension.
