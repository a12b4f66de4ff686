//! Tables kept in read-only storage: every distribution's `from_table` loads back what its
//! build wrote (the same samples, bit for bit), accepts a `static` table, and turns a
//! corrupted table into an `Error::BadTable` naming the word, never into a sample outside a
//! positive bin.

use glam::{UVec2, Vec2, Vec3};
use vzorek::Error;
use vzorek::distribution::{
    CdfStorage, Discrete1D, Discrete2D, EnvMap, PiecewiseConstant1D, PiecewiseConstant2D,
    PiecewiseLinear1D, PiecewiseLinear2D, storage_words,
};
use vzorek::rng::Pcg32;

/// A fixed stream of fractions for the comparisons.
fn bits(count: usize) -> impl Iterator<Item = u32> {
    let mut rng = Pcg32::new(2026, 14);
    (0..count).map(move |_| rng.next_u32())
}

fn weights(n: usize, seed: u64) -> Vec<f32> {
    let mut rng = Pcg32::new(seed, 22);
    (0..n)
        .map(|i| match rng.next_u32() % 5 {
            0 if i > 0 => 0.0,
            1 => 1e-30,
            _ => rng.next_f32() * 10.0,
        })
        .collect()
}

#[test]
fn every_distribution_loads_its_table_back_with_the_same_samples() {
    let w = weights(37, 1);
    let d = Discrete1D::from_weights(&w).unwrap();
    let loaded = Discrete1D::from_table(d.table()).unwrap();
    for u in bits(4000) {
        assert_eq!(loaded.sample_bits(u), d.sample_bits(u));
        assert_eq!(
            loaded.sample_index_and_reused_bits(u),
            d.sample_index_and_reused_bits(u)
        );
    }
    assert_eq!(loaded.table(), d.table());

    let (columns, rows) = (7, 5);
    let grid = weights(columns * rows, 2);
    let d2 = Discrete2D::from_weights(columns, rows, &grid).unwrap();
    let loaded2 = Discrete2D::from_table(columns, rows, d2.table()).unwrap();
    assert_eq!(loaded2.weight_sum(), d2.weight_sum());
    let env = EnvMap::from_luminance(columns, rows, &grid).unwrap();
    let loaded_env = EnvMap::from_table(columns, rows, env.table()).unwrap();
    let pc1 = PiecewiseConstant1D::from_values(&w).unwrap();
    let loaded_pc1 = PiecewiseConstant1D::from_table(pc1.table()).unwrap();
    let pc2 = PiecewiseConstant2D::from_values(columns, rows, &grid).unwrap();
    let loaded_pc2 = PiecewiseConstant2D::from_table(columns, rows, pc2.table()).unwrap();
    assert_eq!(loaded_pc2.integral(), pc2.integral());
    let pl1 = PiecewiseLinear1D::from_values(&w).unwrap();
    let loaded_pl1 = PiecewiseLinear1D::from_table(pl1.table()).unwrap();
    assert_eq!(loaded_pl1.integral(), pl1.integral());
    let pl2 = PiecewiseLinear2D::from_values(columns, rows, &grid).unwrap();
    let loaded_pl2 = PiecewiseLinear2D::from_table(columns, rows, pl2.table()).unwrap();
    assert_eq!(loaded_pl2.integral(), pl2.integral());
    let mut stream = bits(4000);
    while let (Some(x), Some(y)) = (stream.next(), stream.next()) {
        let u = UVec2::new(x, y);
        assert_eq!(loaded2.sample_bits(u), d2.sample_bits(u));
        assert_eq!(loaded_env.sample_bits(u), env.sample_bits(u));
        assert_eq!(loaded_pc1.sample_bits(x), pc1.sample_bits(x));
        assert_eq!(loaded_pc2.sample_bits(u), pc2.sample_bits(u));
        assert_eq!(loaded_pl1.sample_bits(x), pl1.sample_bits(x));
        assert_eq!(loaded_pl2.sample_bits(u), pl2.sample_bits(u));
    }
}

/// A table built offline and checked in as a `static` (here: the weights [1, 0, 3]).
static THREE_LIGHTS: [u32; storage_words(3)] = [0, 0x4000_0000, 0x4000_0000, 0, 2, 2, 2, 2];

#[test]
fn a_static_table_samples_as_the_weights_it_was_built_from() {
    let lights = Discrete1D::from_table(&THREE_LIGHTS[..]).unwrap();
    let built = Discrete1D::from_weights(&[1.0, 0.0, 3.0]).unwrap();
    assert_eq!(built.table(), &THREE_LIGHTS[..]);
    assert_eq!(
        (lights.pmf(0), lights.pmf(1), lights.pmf(2)),
        (0.25, 0.0, 0.75)
    );
    assert_eq!(lights.weight_sum(), 1.0);
    fn any_table<S: CdfStorage + ?Sized>(d: &Discrete1D<S>) -> usize {
        d.sample_index_bits(0x8000_0000)
    }
    assert_eq!(any_table(&lights), 2);
}

/// Checks a loaded 1D distribution against the meaning of its table: the bins tile
/// [0, 2³²), and every `u` samples the bin whose code points hold it, a positive one.
fn assert_consistent<S: CdfStorage + ?Sized>(d: &Discrete1D<S>, context: &str) {
    let mut end = 0u64;
    let mut ranges = Vec::new();
    for i in 0..d.len() {
        let width = d.pmf_bits(i);
        ranges.push((end, end + width));
        end += width;
    }
    assert_eq!(end, 1 << 32, "{context}");
    let probes = bits(300).chain(ranges.iter().flat_map(|&(s, e)| {
        [s, e.saturating_sub(1)]
            .into_iter()
            .filter(move |_| e > s)
            .map(|x| x as u32)
    }));
    for u in probes {
        let index = d.sample_index_bits(u);
        let (start, end) = ranges[index];
        assert!(
            start <= u as u64 && (u as u64) < end,
            "{context}: u = {u:#x} sampled bin {index} owning [{start:#x}, {end:#x})"
        );
        assert_eq!(d.sample_bits(u).index, index, "{context}");
    }
}

#[test]
fn a_corrupted_1d_table_is_an_error_or_a_consistent_distribution() {
    // Every single-bit flip of every word of three tables (zeros, tiny and large weights).
    let mut rejected = 0;
    let mut flips = 0;
    for (n, seed) in [(6usize, 3u64), (11, 4), (24, 5)] {
        let d = Discrete1D::from_weights(&weights(n, seed)).unwrap();
        let table = d.table().to_vec();
        for word in 0..table.len() {
            for bit in 0..32 {
                let mut corrupted = table.clone();
                corrupted[word] ^= 1 << bit;
                flips += 1;
                match Discrete1D::from_table(&corrupted[..]) {
                    Ok(loaded) => {
                        assert_consistent(&loaded, &format!("n {n}, word {word}, bit {bit}"))
                    }
                    Err(Error::BadTable { index, value, .. }) => {
                        assert_eq!(value, corrupted[index]);
                        rejected += 1;
                    }
                    Err(other) => panic!("word {word} bit {bit}: {other}"),
                }
            }
        }
    }
    // Most flips break an invariant (2 085 of 2 816 here); the others (a low bit of a start,
    // moving a boundary inside its guide cell) describe another valid distribution.
    assert!(rejected * 3 > flips * 2, "{rejected} of {flips} rejected");
}

#[test]
fn a_bad_guide_entry_is_reported_with_its_index_and_value() {
    let d = Discrete1D::from_weights(&[1.0, 1.0, 1.0, 1.0]).unwrap();
    let mut table = d.table().to_vec();
    // guide = words 4..8 = [0, 1, 2, 3]; point cell 2 at bin 1.
    table[6] = 1;
    let e = Discrete1D::from_table(&table[..]).unwrap_err();
    assert_eq!(
        e.to_string(),
        "table[6] = 0x00000001: the guide does not point at the bin of its cell"
    );
    table[6] = 2;
    table[0] = 5;
    assert!(matches!(
        Discrete1D::from_table(&table[..]),
        Err(Error::BadTable {
            index: 0,
            value: 5,
            ..
        })
    ));
    table[0] = 0;
    table[8] = 4; // `last` past the table
    assert!(matches!(
        Discrete1D::from_table(&table[..]),
        Err(Error::BadTable {
            index: 8,
            value: 4,
            ..
        })
    ));
}

#[test]
fn tables_of_the_wrong_length_are_size_errors() {
    for len in [0usize, 1, 2, 3, 5, 7] {
        let words = vec![0u32; len];
        assert!(
            matches!(
                Discrete1D::from_table(&words[..]),
                Err(Error::SizeMismatch { .. })
            ),
            "{len}"
        );
    }
    let d2 = Discrete2D::from_weights(2, 2, &[1.0; 4]).unwrap();
    assert!(matches!(
        Discrete2D::from_table(2, 2, &d2.table()[1..]),
        Err(Error::SizeMismatch { .. })
    ));
    assert!(matches!(
        Discrete2D::from_table(0, 2, d2.table()),
        Err(Error::Empty { .. })
    ));
    assert!(matches!(
        PiecewiseLinear1D::from_table(&[0u32; 4][..]),
        Err(Error::SizeMismatch { .. })
    ));
    assert!(matches!(
        PiecewiseLinear2D::from_table(1, 2, &[0u32; 8][..]),
        Err(Error::Invalid { .. })
    ));
}

#[test]
fn a_2d_table_whose_row_sums_disagree_with_its_marginal_is_rejected() {
    // Row 0 = [1, 1], row 1 = [0, 0]: the marginal gives row 1 no code points.
    let d = Discrete2D::from_weights(2, 2, &[1.0, 1.0, 0.0, 0.0]).unwrap();
    let mut table = d.table().to_vec();
    // Row 1's sum lives in the last two words: make it positive.
    let last = table.len() - 2;
    let bits = 1.0f64.to_bits();
    table[last] = bits as u32;
    table[last + 1] = (bits >> 32) as u32;
    assert!(matches!(
        Discrete2D::from_table(2, 2, &table[..]),
        Err(Error::BadTable { index: 1, .. })
    ));
    // A NaN sum is named where it is stored.
    let nan = f64::NAN.to_bits();
    table[last] = nan as u32;
    table[last + 1] = (nan >> 32) as u32;
    assert!(matches!(
        Discrete2D::from_table(2, 2, &table[..]),
        Err(Error::BadTable { index, .. }) if index == last
    ));
}

#[test]
fn corrupted_continuous_tables_never_give_a_sample_without_density() {
    let values = [0.0, 1.0, 0.0, 0.0, 2.0, 1.0];
    let pl1 = PiecewiseLinear1D::from_values(&values).unwrap();
    let pl2 = PiecewiseLinear2D::from_values(3, 2, &values).unwrap();
    let env = EnvMap::from_luminance(3, 2, &values).unwrap();
    for (word, bit) in (0..pl1.table().len()).flat_map(|w| (0..32).map(move |b| (w, b))) {
        let mut t = pl1.table().to_vec();
        t[word] ^= 1 << bit;
        if let Ok(p) = PiecewiseLinear1D::from_table(&t[..]) {
            for u in bits(64) {
                let (x, pdf) = p.sample_bits(u);
                assert!((0.0..1.0).contains(&x) && pdf > 0.0 && pdf.is_finite());
                assert_eq!(p.pdf(x), pdf, "word {word} bit {bit}");
            }
        }
    }
    for (word, bit) in (0..pl2.table().len()).flat_map(|w| (0..32).map(move |b| (w, b))) {
        let mut t = pl2.table().to_vec();
        t[word] ^= 1 << bit;
        if let Ok(p) = PiecewiseLinear2D::from_table(3, 2, &t[..]) {
            let mut stream = bits(64);
            while let (Some(x), Some(y)) = (stream.next(), stream.next()) {
                let (point, pdf) = p.sample_bits(UVec2::new(x, y));
                assert!(pdf > 0.0 && pdf.is_finite(), "word {word} bit {bit}: {pdf}");
                assert_eq!(p.pdf(point), pdf, "word {word} bit {bit}");
            }
        }
    }
    for (word, bit) in (0..env.table().len()).flat_map(|w| (0..32).map(move |b| (w, b))) {
        let mut t = env.table().to_vec();
        t[word] ^= 1 << bit;
        if let Ok(e) = EnvMap::from_table(3, 2, &t[..]) {
            for u in [Vec2::ZERO, Vec2::splat(0.5), Vec2::ONE, Vec2::new(0.2, 0.9)] {
                let s = e.sample(u);
                assert!(s.pdf > 0.0 && s.pdf.is_finite(), "word {word} bit {bit}");
                assert_eq!(e.pdf(s.direction), s.pdf);
            }
            assert!(e.pdf(Vec3::Z).is_finite());
        }
    }
}

/// The light table `examples/cortex-m` keeps in `.rodata` (`src/light_table.rs`, checked
/// in): it must be the table the light powers build, word for word. On a mismatch the
/// message is the file's new contents.
mod light_table {
    include!("../examples/cortex-m/src/light_table.rs");
}

#[test]
fn the_cortex_m_light_table_is_the_table_its_powers_build() {
    use light_table::{LIGHT_POWER, LIGHT_TABLE};
    let built = Discrete1D::from_weights(&LIGHT_POWER).unwrap();
    let words: Vec<String> = built.table().iter().map(|w| format!("{w:#010x}")).collect();
    assert_eq!(
        built.table(),
        &LIGHT_TABLE[..],
        "regenerate examples/cortex-m/src/light_table.rs with LIGHT_TABLE = [{}]",
        words.join(", ")
    );
    assert!(Discrete1D::from_table(&LIGHT_TABLE[..]).is_ok());
}
