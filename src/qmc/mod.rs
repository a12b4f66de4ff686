//! Quasi-Monte Carlo: exact radical inverses, Halton and Hammersley points, scrambling.
