//! Every way of building a table gives the same words: `Vec` constructors (words pushed as
//! they are produced) and `&mut [u32]` ones, rebuilds in place, the environment map's fused
//! RGB pass against its luminances given as `f32`, and rows built on several threads
//! against a sequential build. Errors of the fused validation name the same value as a
//! separate validation pass would.

use vzorek::Error;
use vzorek::distribution::{
    Discrete1D, Discrete2D, Discrete2DBuilder, EnvMap, storage_words, storage_words_2d,
};
use vzorek::rng::Pcg32;

/// Weight families: uniform, with zeros, heavy-tailed (many below one code point of their
/// row, so the clamped paths run), and subnormal among normal ones.
fn weights(n: usize, kind: u32, seed: u64) -> Vec<f32> {
    let mut rng = Pcg32::new(seed, 11);
    (0..n)
        .map(|_| {
            let u = rng.next_f32();
            match kind % 4 {
                0 => u + 1e-3,
                1 if rng.next_u32().is_multiple_of(3) => 0.0,
                1 => u,
                2 => (40.0 * (u - 0.9)).exp() * u.powi(20),
                _ if rng.next_u32().is_multiple_of(5) => f32::from_bits(1 + rng.next_u32() % 1000),
                _ => u,
            }
        })
        .collect()
}

fn rgb(n: usize, kind: u32, seed: u64) -> Vec<[f32; 3]> {
    let channels = weights(3 * n, kind, seed);
    let mut pixels: Vec<[f32; 3]> = channels
        .chunks_exact(3)
        .map(|c| [c[0], c[1], c[2]])
        .collect();
    // Negative zeros are zeros.
    for pixel in pixels.iter_mut().step_by(17) {
        pixel[1] = -0.0;
    }
    pixels
}

/// The luminance `EnvMap::from_rgb_in` documents: Rec. 709 in `f64`, rounded to `f32`, a
/// positive value below the smallest `f32` raised to it.
fn luminance(rgb: &[[f32; 3]]) -> Vec<f32> {
    rgb.iter()
        .map(|&[r, g, b]| {
            let y = 0.2126 * r as f64 + 0.7152 * g as f64 + 0.0722 * b as f64;
            let l = y as f32;
            if l == 0.0 && y > 0.0 {
                f32::from_bits(1)
            } else {
                l
            }
        })
        .collect()
}

#[test]
fn one_dimensional_tables_are_the_same_pushed_or_written_in_place() {
    for (round, n) in [1usize, 2, 7, 63, 64, 65, 1000, 4099, 70_000]
        .into_iter()
        .enumerate()
    {
        for kind in 0..4 {
            let w = weights(n, kind, round as u64);
            if w.iter().all(|&x| x == 0.0) {
                continue;
            }
            let pushed = Discrete1D::from_weights(&w).unwrap();
            let mut buffer = vec![0xDEAD_BEEFu32; storage_words(n) + 3];
            let written = Discrete1D::new_in(&w, &mut buffer[..]).unwrap();
            assert_eq!(pushed.table(), written.table(), "n {n} kind {kind}");
            assert_eq!(pushed.table().len(), storage_words(n));
            assert_eq!(pushed.weight_sum(), written.weight_sum());
            let mut rebuilt = Discrete1D::from_weights(&weights(n + 5, 0, 99)).unwrap();
            rebuilt.rebuild(&w).unwrap();
            assert_eq!(rebuilt.table(), written.table());
        }
    }
}

#[test]
fn grids_and_maps_are_the_same_from_every_constructor() {
    for (columns, rows) in [(1usize, 1usize), (3, 5), (64, 4), (65, 3), (200, 9)] {
        for kind in 0..4 {
            let seed = (columns * 31 + rows) as u64;
            let w = weights(columns * rows, kind, seed);
            if w.iter().all(|&x| x == 0.0) {
                continue;
            }
            let words = storage_words_2d(columns, rows);
            let pushed = Discrete2D::from_weights(columns, rows, &w).unwrap();
            let mut buffer = vec![7u32; words];
            let written = Discrete2D::new_in(columns, rows, &w, &mut buffer[..]).unwrap();
            assert_eq!(
                pushed.table(),
                written.table(),
                "{columns}×{rows} kind {kind}"
            );

            let pixels = rgb(columns * rows, kind, seed);
            let from_rgb = EnvMap::from_rgb(columns, rows, &pixels).unwrap();
            let mut buffer = vec![9u32; words];
            let from_rgb_in = EnvMap::from_rgb_in(columns, rows, &pixels, &mut buffer[..]).unwrap();
            let from_luminance =
                EnvMap::from_luminance(columns, rows, &luminance(&pixels)).unwrap();
            assert_eq!(from_rgb.table(), from_rgb_in.table(), "{columns}×{rows}");
            assert_eq!(from_rgb.table(), from_luminance.table(), "{columns}×{rows}");
            let mut rebuilt = EnvMap::from_luminance(rows, columns, &w).unwrap();
            rebuilt.rebuild_from_rgb(columns, rows, &pixels).unwrap();
            assert_eq!(rebuilt.table(), from_rgb.table());
            let mut buffer = vec![3u32; words];
            let luminance_in =
                EnvMap::new_in(columns, rows, &luminance(&pixels), &mut buffer[..]).unwrap();
            assert_eq!(luminance_in.table(), from_rgb.table());
        }
    }
}

#[test]
fn the_fused_validation_names_the_first_bad_value() {
    let (columns, rows) = (70, 6);
    let good = rgb(columns * rows, 0, 5);
    let words = storage_words_2d(columns, rows);
    for (pixel, channel, value) in [
        (0usize, 0usize, f32::NAN),
        (3 * columns + 69, 2, -1.0),
        (5 * columns, 1, f32::INFINITY),
        (2 * columns + 1, 0, -f32::MIN_POSITIVE),
    ] {
        let mut bad = good.clone();
        bad[pixel][channel] = value;
        // A later bad value, which must not be the one named.
        bad[columns * rows - 1][0] = f32::NAN;
        let mut buffer = vec![0u32; words];
        for e in [
            EnvMap::from_rgb(columns, rows, &bad).unwrap_err(),
            EnvMap::from_rgb_in(columns, rows, &bad, &mut buffer[..]).unwrap_err(),
        ] {
            assert!(
                matches!(
                    e,
                    Error::NonFinite { what: "pixels", index, .. }
                        | Error::Negative { what: "pixels", index, .. } if index == pixel
                ),
                "{e:?}"
            );
        }
        let mut flat = luminance(&good);
        flat[pixel] = value;
        flat[columns * rows - 1] = f32::NAN;
        for e in [
            EnvMap::from_luminance(columns, rows, &flat).unwrap_err(),
            Discrete2D::from_weights(columns, rows, &flat).unwrap_err(),
        ] {
            assert!(
                matches!(
                    e,
                    Error::NonFinite { index, .. } | Error::Negative { index, .. } if index == pixel
                ),
                "{e:?}"
            );
        }
    }
    let black = vec![[0.0f32, -0.0, 0.0]; columns * rows];
    assert!(matches!(
        EnvMap::from_rgb(columns, rows, &black),
        Err(Error::ZeroTotal { what: "pixels" })
    ));
    assert!(matches!(
        Discrete2D::from_weights(columns, rows, &vec![0.0; columns * rows]),
        Err(Error::ZeroTotal { what: "weights" })
    ));
    assert!(matches!(
        EnvMap::from_rgb(columns, rows, &good[1..]),
        Err(Error::SizeMismatch { .. })
    ));
}

#[test]
fn rows_built_on_threads_give_the_sequential_table_word_for_word() {
    let (columns, rows) = (301, 37);
    for kind in 0..4 {
        let w = weights(columns * rows, kind, 40 + kind as u64);
        let pixels = rgb(columns * rows, kind, 50 + kind as u64);
        for per_chunk in [1usize, 5, 37, 100] {
            let mut builder = Discrete2DBuilder::new(
                columns,
                rows,
                vec![0xFFFF_FFFFu32; storage_words_2d(columns, rows)],
            )
            .unwrap();
            std::thread::scope(|scope| {
                for mut chunk in builder.rows_mut().chunks(per_chunk) {
                    let w = &w;
                    scope.spawn(move || chunk.build(w).unwrap());
                }
            });
            let threaded = Discrete2D::from_rows(builder).unwrap();
            let sequential = Discrete2D::from_weights(columns, rows, &w).unwrap();
            assert_eq!(threaded.table(), sequential.table(), "kind {kind}");
            assert_eq!(threaded.weight_sum(), sequential.weight_sum());

            // The map, reusing the storage, built from the middle out.
            let mut builder =
                Discrete2DBuilder::new(columns, rows, threaded.into_storage()).unwrap();
            let (top, bottom) = builder.rows_mut().split_at(rows / 2);
            std::thread::scope(|scope| {
                for mut chunk in bottom.chunks(per_chunk).chain(top.chunks(per_chunk)) {
                    let pixels = &pixels;
                    scope.spawn(move || chunk.build_rgb(pixels).unwrap());
                }
            });
            let threaded = EnvMap::from_rows(builder).unwrap();
            let sequential = EnvMap::from_rgb(columns, rows, &pixels).unwrap();
            assert_eq!(threaded.table(), sequential.table(), "kind {kind}");
        }
    }
}

#[test]
fn a_row_left_unbuilt_or_failed_is_an_error() {
    let (columns, rows) = (8, 4);
    let w = weights(columns * rows, 0, 1);
    let stride = 2 * columns + 4;
    let mut buffer = vec![0u32; storage_words_2d(columns, rows)];
    // A previous, valid table in the buffer does not count as built rows.
    Discrete2D::new_in(columns, rows, &w, &mut buffer[..]).unwrap();
    let mut builder = Discrete2DBuilder::new(columns, rows, &mut buffer[..]).unwrap();
    {
        let (mut head, tail) = builder.rows_mut().split_at(2);
        assert_eq!((head.range(), tail.range()), (0..2, 2..4));
        head.build(&w).unwrap();
        let (_, mut last) = tail.split_at(3);
        last.build(&w).unwrap();
    }
    let sum_of_row_2 = (2 * rows + 2) + 2 * stride + stride - 2;
    assert!(matches!(
        Discrete2D::from_rows(builder),
        Err(Error::BadTable { what: "rows", index, .. }) if index == sum_of_row_2
    ));

    let mut bad = w.clone();
    bad[3 * columns + 5] = -2.0;
    let mut builder = Discrete2DBuilder::new(columns, rows, &mut buffer[..]).unwrap();
    let e = builder.rows_mut().build(&bad).unwrap_err();
    assert!(matches!(e, Error::Negative { index, .. } if index == 3 * columns + 5));
    assert!(matches!(
        builder.rows_mut().build(&w[1..]),
        Err(Error::SizeMismatch { .. })
    ));
    assert!(matches!(
        Discrete2D::from_rows(builder),
        Err(Error::BadTable { what: "rows", .. })
    ));

    let mut builder = Discrete2DBuilder::new(columns, rows, &mut buffer[..]).unwrap();
    builder
        .rows_mut()
        .build(&vec![0.0; columns * rows])
        .unwrap();
    assert!(matches!(
        EnvMap::from_rows(builder),
        Err(Error::ZeroTotal { what: "pixels" })
    ));
    assert!(matches!(
        Discrete2DBuilder::new(columns, rows, &mut buffer[..10]),
        Err(Error::CapacityExceeded { .. })
    ));
    assert!(matches!(
        Discrete2DBuilder::new(0, rows, &mut buffer[..]),
        Err(Error::Empty { .. })
    ));
}
