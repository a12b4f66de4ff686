//! Discrete and piecewise-constant distributions and environment maps, by CDF inversion.
