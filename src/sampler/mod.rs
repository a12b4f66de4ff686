//! Per-pixel sample streams: the `Sampler` trait and its implementations.
