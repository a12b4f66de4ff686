//! Sampling a caller-supplied density: CDF inversion and rejection sampling.
