//! Stratified jitter, N-rooks / Latin hypercube sets and the shuffles used for padding.
