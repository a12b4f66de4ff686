//! The checks the scene file's parts share ([`crate::scene`] and [`crate::sky`]): each returns
//! a [`Problem`], the location in the file (`camera.to_world[3][0]`, `environment.zenith[1]`)
//! and what is wrong, which `scene` turns into a `SceneError::Invalid`. Also the bounds that
//! keep every accepted scene renderable in bounded time and memory ([`MAX_IMAGE_SIDE`],
//! [`MAX_IMAGE_PIXELS`], [`MAX_DEPTH`]).

/// A row-major 4×4 matrix as written in the file.
pub type Matrix = [[f32; 4]; 4];
/// An RGB triple as written in the file.
pub type Rgb = [f32; 3];

/// Where in the file, and what is wrong.
pub type Problem = (String, String);

/// The longest image side accepted, 16 384 pixels (the CLI's `--width`/`--height` bound too).
pub const MAX_IMAGE_SIDE: u32 = 16_384;

/// The most pixels an image may have, 2²⁵ = 33 554 432 (8192 × 4096): the film is 12 bytes a
/// pixel (linear RGB `f32`), so at most 384 MiB, plus the encoded output.
pub const MAX_IMAGE_PIXELS: u64 = 1 << 25;

/// The longest path accepted, in vertices after the camera (`integrator.max_depth`, and
/// `--max-depth`): a closed white box never ends a path by itself, so this bounds the work
/// per sample.
pub const MAX_DEPTH: u32 = 1024;

/// `Err` naming `at` if `value` is NaN or infinite.
pub fn finite(at: &str, value: f32) -> Result<(), Problem> {
    if value.is_finite() {
        Ok(())
    } else {
        Err((
            at.to_owned(),
            format!(
                "{value} is not finite (an f32 holds at most {:e})",
                f32::MAX
            ),
        ))
    }
}

/// Every entry finite, each named `at[row][column]`.
pub fn finite_matrix(at: &str, m: &Matrix) -> Result<(), Problem> {
    for (r, row) in m.iter().enumerate() {
        for (c, v) in row.iter().enumerate() {
            finite(&format!("{at}[{r}][{c}]"), *v)?;
        }
    }
    Ok(())
}

/// Every channel finite and ≥ 0.
pub fn non_negative_rgb(at: &str, rgb: &Rgb) -> Result<(), Problem> {
    for (k, v) in rgb.iter().enumerate() {
        finite(&format!("{at}[{k}]"), *v)?;
        if *v < 0.0 {
            return Err((format!("{at}[{k}]"), format!("{v} is negative")));
        }
    }
    Ok(())
}

/// Every channel in `[0, 1]` (a reflectance).
pub fn unit_rgb(at: &str, rgb: &Rgb) -> Result<(), Problem> {
    non_negative_rgb(at, rgb)?;
    for (k, v) in rgb.iter().enumerate() {
        if *v > 1.0 {
            return Err((
                format!("{at}[{k}]"),
                format!("{v} exceeds 1 (a reflectance)"),
            ));
        }
    }
    Ok(())
}

/// An image size the renderer accepts: each side in `1..=`[`MAX_IMAGE_SIDE`] and at most
/// [`MAX_IMAGE_PIXELS`] pixels in all.
pub fn image_size(at: &str, width: u32, height: u32) -> Result<(), Problem> {
    if width == 0 || height == 0 {
        return Err((at.to_owned(), "width and height must be at least 1".into()));
    }
    if width > MAX_IMAGE_SIDE || height > MAX_IMAGE_SIDE {
        return Err((
            at.to_owned(),
            format!("{width} × {height} pixels: a side exceeds {MAX_IMAGE_SIDE}"),
        ));
    }
    let pixels = u64::from(width) * u64::from(height);
    if pixels > MAX_IMAGE_PIXELS {
        return Err((
            at.to_owned(),
            format!(
                "{width} × {height} = {pixels} pixels exceeds {MAX_IMAGE_PIXELS} (2^25; the film \
                 takes 12 bytes a pixel)"
            ),
        ));
    }
    Ok(())
}

/// A camera-to-world matrix the pinhole camera can use: finite, affine (last row
/// `0 0 0 1`) and a similarity: its 3×3 part `A` has `AᵀA = s² I` with `s > 0` (a rotation,
/// optionally a reflection, times a uniform scale), to a relative tolerance of 10⁻³. A
/// singular matrix (all zeros, a collapsed axis) would send every ray the same way, and a
/// shear or non-uniform scale would distort the field of view the file states.
pub fn similarity(at: &str, m: &Matrix) -> Result<(), Problem> {
    finite_matrix(at, m)?;
    if m[3] != [0.0, 0.0, 0.0, 1.0] {
        return Err((
            format!("{at}[3]"),
            format!(
                "{:?} is not [0, 0, 0, 1]: the camera transform must be affine",
                m[3]
            ),
        ));
    }
    let column = |c: usize| [m[0][c] as f64, m[1][c] as f64, m[2][c] as f64];
    let dot = |a: [f64; 3], b: [f64; 3]| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    let columns = [column(0), column(1), column(2)];
    let scale2 = columns.iter().map(|c| dot(*c, *c)).sum::<f64>() / 3.0;
    // f32 entries squared: below ~1e-30 or above ~1e30 the test itself is not meaningful.
    if !(scale2 > 1e-30 && scale2 < 1e30) {
        return Err((
            at.to_owned(),
            "is singular (its 3×3 part maps every direction to zero); the camera needs a \
             rotation (times a uniform scale) and a translation"
                .into(),
        ));
    }
    for i in 0..3 {
        for j in i..3 {
            let expected = if i == j { scale2 } else { 0.0 };
            let gram = dot(columns[i], columns[j]);
            if (gram - expected).abs() > 1e-3 * scale2 {
                let what = if i == j {
                    format!(
                        "column {i} has length {:.6}, the others' mean is {:.6}: a non-uniform \
                         scale",
                        gram.sqrt(),
                        scale2.sqrt()
                    )
                } else {
                    format!(
                        "columns {i} and {j} are not orthogonal (cosine {:.6}): a shear \
                             or a singular matrix",
                        gram / scale2
                    )
                };
                return Err((
                    at.to_owned(),
                    format!(
                        "is not a similarity transform ({what}); the camera needs a rotation \
                         (times a uniform scale) and a translation"
                    ),
                ));
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    const IDENTITY: Matrix = [
        [1.0, 0.0, 0.0, 0.0],
        [0.0, 1.0, 0.0, 0.0],
        [0.0, 0.0, 1.0, 0.0],
        [0.0, 0.0, 0.0, 1.0],
    ];

    #[test]
    fn similarity_accepts_rotations_scales_and_mirrors() {
        assert!(similarity("m", &IDENTITY).is_ok());
        // Mitsuba's Cornell camera: a mirror (x flipped) and a translation.
        let mut m = IDENTITY;
        m[0][0] = -1.0;
        m[2][2] = -1.0;
        m[0][3] = 278.0;
        assert!(similarity("m", &m).is_ok());
        // A rotation by 30° about y, scaled by 1000.
        let (s, c) = (0.5f32 * 1000.0, 0.866_025_4 * 1000.0);
        let r = [
            [c, 0.0, s, 1.0],
            [0.0, 1000.0, 0.0, 2.0],
            [-s, 0.0, c, 3.0],
            [0.0, 0.0, 0.0, 1.0],
        ];
        assert!(similarity("m", &r).is_ok());
    }

    #[test]
    fn similarity_rejects_singular_sheared_and_projective_matrices() {
        let zero = [[0.0; 4]; 4];
        let e = similarity("camera.to_world", &zero).unwrap_err();
        assert_eq!(e.0, "camera.to_world[3]");
        let mut singular = [[0.0; 4]; 4];
        singular[3][3] = 1.0;
        let e = similarity("camera.to_world", &singular).unwrap_err();
        assert!(e.1.contains("singular"), "{e:?}");
        let mut flat = IDENTITY;
        flat[2][2] = 0.0;
        let e = similarity("camera.to_world", &flat).unwrap_err();
        assert!(e.1.contains("not a similarity"), "{e:?}");
        let mut shear = IDENTITY;
        shear[0][1] = 0.5;
        assert!(similarity("m", &shear).is_err());
        let mut stretch = IDENTITY;
        stretch[1][1] = 2.0;
        assert!(
            similarity("m", &stretch)
                .unwrap_err()
                .1
                .contains("non-uniform")
        );
        let mut projective = IDENTITY;
        projective[3][2] = 1.0;
        assert!(similarity("m", &projective).is_err());
    }

    #[test]
    fn image_size_bounds_pixels_and_sides() {
        assert!(image_size("camera", 8192, 4096).is_ok());
        assert!(image_size("camera", 1, MAX_IMAGE_SIDE).is_ok());
        assert!(image_size("camera", 0, 10).is_err());
        assert!(image_size("camera", MAX_IMAGE_SIDE + 1, 1).is_err());
        let e = image_size("camera", 2_000_000_000, 2_000_000_000).unwrap_err();
        assert!(e.1.contains("exceeds 16384"), "{e:?}");
        let e = image_size("camera", 8192, 8192).unwrap_err();
        assert!(e.1.contains("67108864 pixels exceeds 33554432"), "{e:?}");
    }
}
