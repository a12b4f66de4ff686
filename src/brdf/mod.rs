//! BRDFs: the physically plausible Phong model and its component-selection strategies.
