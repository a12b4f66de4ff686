//! Estimators: running statistics, stratified and control-variate estimators, MIS weights.
