//! `Discrete2D` from fuzzer-made grids (any shape, including 0 × n and mismatched lengths,
//! any weights), then `sample`, `sample_bits`, `sample_reusing`, `pmf`, `row_pmf`, `invert`;
//! the same table built row by row through `Discrete2DBuilder`.
#![no_main]

use arbitrary::{Result, Unstructured};
use glam::{UVec2, Vec2};
use libfuzzer_sys::fuzz_target;
use vzorek::Error;
use vzorek::distribution::{Discrete2D, Discrete2DBuilder, Discrete2DOwned, storage_words_2d};
use vzorek::fixed::to_f32;
use vzorek_fuzz::{
    WeightVerdict, any_f32, any_u32, any_vec2, any_weight, assert_error_matches,
    assert_unit_interval, weight_verdict,
};

const OWNED_WORDS: usize = storage_words_2d(8, 8);

fuzz_target!(|data: &[u8]| {
    let _ = run(&mut Unstructured::new(data));
});

fn run(u: &mut Unstructured) -> Result<()> {
    let columns: usize = u.int_in_range(0..=12)?;
    let rows: usize = u.int_in_range(0..=12)?;
    // Usually columns × rows weights; sometimes one more or one fewer.
    let len = match u.int_in_range(0u8..=7)? {
        0 => (columns * rows).saturating_sub(1),
        1 => columns * rows + 1,
        _ => columns * rows,
    };
    let weights: Vec<f32> = (0..len).map(|_| any_weight(u)).collect::<Result<_>>()?;

    let built = Discrete2D::from_weights(columns, rows, &weights);
    let owned = Discrete2DOwned::<OWNED_WORDS>::new_owned(columns, rows, &weights);
    let verdict = if columns == 0 || rows == 0 {
        WeightVerdict::Empty
    } else if len != columns * rows {
        match &built {
            Err(Error::SizeMismatch {
                expected, actual, ..
            }) => {
                assert_eq!((*expected, *actual), (columns * rows, len));
            }
            other => panic!("{columns} × {rows} from {len} weights: {other:?}"),
        }
        return Ok(());
    } else {
        weight_verdict(&weights)
    };
    match (&built, verdict) {
        (Ok(_), WeightVerdict::Valid) => {}
        (Err(error), verdict) if verdict != WeightVerdict::Valid => {
            assert_error_matches(error, verdict, &weights)
        }
        (other, verdict) => panic!("{verdict:?} but {other:?}"),
    }
    match (&owned, &built) {
        (Ok(o), Ok(b)) => {
            for row in 0..rows {
                for column in 0..columns {
                    assert_eq!(o.pmf_bits(column, row), b.pmf_bits(column, row));
                }
            }
        }
        (Err(Error::CapacityExceeded { needed, .. }), Ok(_)) => {
            assert!(*needed > OWNED_WORDS && *needed == storage_words_2d(columns, rows))
        }
        (Err(_), Err(_)) => {}
        (o, b) => panic!("owned {o:?} but vec {b:?}"),
    }
    let Ok(d) = built else { return Ok(()) };

    // Row by row through the builder, in runs of a fuzzer-chosen length: the same table.
    let per_chunk = u.int_in_range(1..=rows)?;
    let storage = vec![u32::MAX; storage_words_2d(columns, rows)];
    let mut builder = Discrete2DBuilder::new(columns, rows, storage).unwrap();
    for mut chunk in builder.rows_mut().chunks(per_chunk) {
        chunk.build(&weights).unwrap();
    }
    assert_eq!(Discrete2D::from_rows(builder).unwrap().table(), d.table());

    // The pmfs: positive exactly on the positive cells, summing to 1 in fixed point.
    let mut total = 0u128;
    for row in 0..rows {
        let mut row_total = 0u64;
        for column in 0..columns {
            let w = weights[row * columns + column];
            let (p_row, p_column) = d.pmf_bits(column, row);
            assert_eq!(
                p_row > 0 && p_column > 0,
                w > 0.0,
                "cell ({column}, {row}) of weight {w}"
            );
            total += u128::from(p_row) * u128::from(p_column);
            row_total += p_column;
            assert!(d.pmf(column, row) >= 0.0 && d.pmf(column, row) <= 1.0);
        }
        assert_eq!(
            row_total,
            1 << 32,
            "row {row}'s conditional does not sum to 1"
        );
        assert!(d.row_pmf(row).is_finite());
    }
    assert_eq!(
        total,
        1u128 << 64,
        "the cells' probabilities do not sum to 1"
    );
    assert_eq!(d.pmf(columns, 0), 0.0);
    assert_eq!(d.pmf(0, rows), 0.0);

    for _ in 0..u.int_in_range(1..=8)? {
        let bits = UVec2::new(any_u32(u)?, any_u32(u)?);
        let s = d.sample_bits(bits);
        check_cell(
            &d, &weights, columns, s.column, s.row, s.pmf, s.reused, &bits,
        );
        let (cell, reused) = d.sample_index_and_reused_bits(bits);
        assert_eq!(cell, UVec2::new(s.column as u32, s.row as u32));
        assert_eq!(Vec2::new(to_f32(reused.x), to_f32(reused.y)), s.reused);
        // Inverting the sampled cell with its fractions returns a u that samples it.
        let back = d.invert_bits(s.column, s.row, reused);
        let again = d.sample_bits(back);
        assert_eq!(
            (again.column, again.row),
            (s.column, s.row),
            "invert_bits {bits} -> {back}"
        );

        let uf = any_vec2(u)?;
        let s = d.sample(uf);
        check_cell(&d, &weights, columns, s.column, s.row, s.pmf, s.reused, &uf);
        let r = any_f32(u)?;
        let s = d.sample_reusing(r);
        check_cell(&d, &weights, columns, s.column, s.row, s.pmf, s.reused, &r);

        // Invert any positive cell.
        let (column, row) = (any_u32(u)? as usize % columns, any_u32(u)? as usize % rows);
        let within = vzorek_fuzz::unit_vec2(u)?;
        let back = d.invert(column, row, within);
        assert_unit_interval(back.x, "invert.x", &(column, row, within));
        assert_unit_interval(back.y, "invert.y", &(column, row, within));
        if weights[row * columns + column] > 0.0 {
            let wide = d.invert_bits(
                column,
                row,
                vzorek::fixed::from_f32(within.x) * UVec2::X
                    + vzorek::fixed::from_f32(within.y) * UVec2::Y,
            );
            let s = d.sample_bits(wide);
            assert_eq!(
                (s.column, s.row),
                (column, row),
                "invert_bits({column}, {row}, {within})"
            );
        }
    }
    Ok(())
}

#[allow(clippy::too_many_arguments)]
fn check_cell(
    d: &Discrete2D<Vec<u32>>,
    weights: &[f32],
    columns: usize,
    column: usize,
    row: usize,
    pmf: f32,
    reused: Vec2,
    input: &dyn core::fmt::Debug,
) {
    assert!(
        column < columns && row * columns + column < weights.len(),
        "{input:?}"
    );
    assert!(
        weights[row * columns + column] > 0.0,
        "zero cell ({column}, {row}) from {input:?}"
    );
    assert!(
        pmf > 0.0 && pmf == d.pmf(column, row),
        "pmf {pmf} for {input:?}"
    );
    assert_unit_interval(reused.x, "reused.x", input);
    assert_unit_interval(reused.y, "reused.y", input);
}
