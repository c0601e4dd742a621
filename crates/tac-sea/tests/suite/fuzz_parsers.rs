//! Byte-level mutations of real files fed to every parser here (VERES `.re1`, WAMIT `.4`, RAO
//! CSV, recorded-motion CSV, scatter-diagram CSV), 10^4 cases each: no input panics, and every refusal names the
//! file and a line within it (or says the file is empty).
//!
//! The `.re1` and `.4` files are the MSS toolbox's (data/rao; the `.4` file's first ten
//! periods); the CSV files are made from them: the VERES table's first ten frequencies in the
//! RAO CSV layout, and 60 s of the supply vessel's motion at Hs 3 m recorded at 10 Hz.

use crate::support;

use proptest::prelude::*;
use std::path::PathBuf;
use std::sync::OnceLock;
use support::{mutate, mutation, names_the_place};
use tac_sea::*;

fn data(rel: &str) -> String {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../data/rao")
        .join(rel);
    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

fn re1() -> &'static [u8] {
    static F: OnceLock<String> = OnceLock::new();
    F.get_or_init(|| data("mss-supply/input.re1")).as_bytes()
}

/// The WAMIT file's first ten periods (1140 of its 6612 lines: every heading and DOF of each).
/// A case's cost is its parse, in proportion to the file's length; the structure the mutations
/// break is all there in the first periods.
fn four() -> &'static [u8] {
    static F: OnceLock<String> = OnceLock::new();
    F.get_or_init(|| {
        let text = data("mss-fpso/fpso.4");
        let mut periods = 0;
        let mut last = "";
        let mut kept = String::new();
        for line in text.lines() {
            let period = line.split_whitespace().next().unwrap_or("");
            if period != last {
                periods += 1;
                last = period;
            }
            if periods > 10 {
                break;
            }
            kept.push_str(line);
            kept.push('\n');
        }
        kept
    })
    .as_bytes()
}

/// The VERES table's first ten frequencies, every heading, in the RAO CSV layout (short for the
/// reason `four` is).
fn rao_csv() -> &'static [u8] {
    static F: OnceLock<String> = OnceLock::new();
    F.get_or_init(|| {
        let (_, tables) = parse_re1("input.re1", &data("mss-supply/input.re1")).unwrap();
        let t = &tables[0];
        let nw = t.omega().len().min(10);
        let values = (0..t.headings().len())
            .flat_map(|h| (0..nw).map(move |w| t.at(h, w).unwrap()))
            .collect();
        let short = RaoTable::new(
            t.omega()[..nw].to_vec(),
            t.headings().to_vec(),
            values,
            t.speed,
            t.description.clone(),
        )
        .unwrap();
        rao_to_csv(&short)
    })
    .as_bytes()
}

fn motion_csv() -> &'static [u8] {
    static F: OnceLock<String> = OnceLock::new();
    F.get_or_init(|| {
        let (_, tables) = parse_re1("input.re1", &data("mss-supply/input.re1")).unwrap();
        let sea = SeaState {
            spectrum: Spectrum::jonswap(3.0, 9.7, None).unwrap(),
            heading: 135f64.to_radians(),
            spreading: None,
        };
        let comps = components(&sea, &Discretisation::default(), 2016).unwrap();
        let mut m =
            VesselMotion::new(&tables[0], &comps, 0.0, 0.0, 0.1, Extrapolation::Hold).unwrap();
        let mut text = format!(
            "# 60 s of the MSS supply vessel at Hs 3 m\n{}\n",
            COLUMNS.join(",")
        );
        for _ in 0..600 {
            let s = m.state();
            let row: Vec<String> = std::iter::once(s.t)
                .chain(s.eta.iter().copied())
                .chain(s.nu.iter().copied())
                .map(|x| format!("{x:?}"))
                .collect();
            text.push_str(&row.join(","));
            text.push('\n');
            m.step();
        }
        text
    })
    .as_bytes()
}

fn scatter_csv() -> &'static [u8] {
    static F: OnceLock<String> = OnceLock::new();
    F.get_or_init(|| {
        let (hs, tz) = DnvJointModel::north_atlantic_bins();
        DnvJointModel::north_atlantic()
            .diagram(hs, tz)
            .unwrap()
            .to_csv()
    })
    .as_bytes()
}

#[test]
fn the_unmutated_files_parse() {
    ScatterDiagram::from_csv("site.csv", std::str::from_utf8(scatter_csv()).unwrap()).unwrap();
    let s = |b: &[u8]| String::from_utf8(b.to_vec()).unwrap();
    parse_re1("input.re1", &s(re1())).unwrap();
    parse_4("fpso.4", &s(four()), 1.0).unwrap();
    rao_from_csv("supply.csv", &s(rao_csv())).unwrap();
    RecordedMotion::parse("motion.csv", &s(motion_csv())).unwrap();
}

/// A conflicting duplicate row is refused at its line, naming the first; a value outside its
/// physical range is refused saying which.
#[test]
fn conflicts_and_ranges_are_refused_with_the_reason() {
    let text = format!("{RAO_CSV_HEADER}\n0.5,0,1,1,0\n0.5,0,1,2,0\n");
    let e = rao_from_csv("dup.csv", &text).unwrap_err().to_string();
    assert!(e.starts_with("dup.csv:3:") && e.contains("line 2"), "{e}");
    // The same row twice is no conflict: the file then fails for its missing DOFs only.
    let text = format!("{RAO_CSV_HEADER}\n0.5,0,1,1,0\n0.5,0,1,1,0\n");
    let e = rao_from_csv("same.csv", &text).unwrap_err().to_string();
    assert!(e.contains("lacks DOF 2, 3, 4, 5, 6"), "{e}");
    let text = format!("{RAO_CSV_HEADER}\n0.5,0,1,NaN,0\n");
    let e = rao_from_csv("nan.csv", &text).unwrap_err().to_string();
    assert!(
        e.starts_with("nan.csv:2:") && e.contains("not finite"),
        "{e}"
    );
    let text = format!("{RAO_CSV_HEADER}\n0.5,0,1,1e6,0\n");
    let e = rao_from_csv("big.csv", &text).unwrap_err().to_string();
    assert!(
        e.starts_with("big.csv:2:") && e.contains("not physical"),
        "{e}"
    );
    let e = parse_4("dup.4", "10 0 1 1 0 1 0\n10 0 1 1 0 3 0\n", 1.0)
        .unwrap_err()
        .to_string();
    assert!(e.starts_with("dup.4:2:") && e.contains("line 1"), "{e}");
    let e = parse_4("empty.4", "", 1.0).unwrap_err().to_string();
    assert!(e.starts_with("empty.4:1:") && e.contains("empty"), "{e}");
    let e = parse_re1("empty.re1", "").unwrap_err().to_string();
    assert!(e.starts_with("empty.re1:1:") && e.contains("empty"), "{e}");
    let mut lines: Vec<&str> = std::str::from_utf8(motion_csv()).unwrap().lines().collect();
    let mut fields: Vec<&str> = lines[5].split(',').collect();
    fields[4] = "2.0"; // phi, rad
    let bad = fields.join(",");
    lines[5] = &bad;
    let e = RecordedMotion::parse("m.csv", &lines.join("\n"))
        .unwrap_err()
        .to_string();
    assert!(e.starts_with("m.csv:6:") && e.contains("beyond"), "{e}");
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 10_000, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn re1_mutations(ms in proptest::collection::vec(mutation(), 1..6)) {
        let text = mutate(re1(), &ms);
        if let Err(e) = parse_re1("input.re1", &text) {
            names_the_place(&e.to_string(), "input.re1", &text);
        }
    }

    #[test]
    fn wamit_4_mutations(ms in proptest::collection::vec(mutation(), 1..6)) {
        let text = mutate(four(), &ms);
        if let Err(e) = parse_4("fpso.4", &text, 1.0) {
            names_the_place(&e.to_string(), "fpso.4", &text);
        }
    }

    #[test]
    fn rao_csv_mutations(ms in proptest::collection::vec(mutation(), 1..6)) {
        let text = mutate(rao_csv(), &ms);
        if let Err(e) = rao_from_csv("supply.csv", &text) {
            names_the_place(&e.to_string(), "supply.csv", &text);
        }
    }

    #[test]
    fn scatter_csv_mutations(ms in proptest::collection::vec(mutation(), 1..6)) {
        let text = mutate(scatter_csv(), &ms);
        if let Err(e) = ScatterDiagram::from_csv("site.csv", &text) {
            names_the_place(&e.to_string(), "site.csv", &text);
        }
    }

    /// Any table survives its CSV exactly (cells that never occur are left out and come back
    /// as zeros; an axis value whose every cell is zero drops out of the axis).
    #[test]
    fn scatter_csv_round_trip(
        occ in proptest::collection::vec(
            prop_oneof![Just(0.0), 1e-9..1e6f64], 1..=48),
        cols in 1usize..=6,
    ) {
        let rows = occ.len().div_ceil(cols);
        let mut occurrence = occ.clone();
        occurrence.resize(rows * cols, 0.0);
        prop_assume!(occurrence.iter().any(|&o| o > 0.0));
        let hs: Vec<f64> = (0..rows).map(|i| 0.25 + 0.5 * i as f64).collect();
        let tp: Vec<f64> = (0..cols).map(|j| 3.0 + 1.3 * j as f64).collect();
        let d = ScatterDiagram::new("p", hs.clone(), tp.clone(), PeriodKind::Peak, occurrence)
            .unwrap();
        let back = ScatterDiagram::from_csv("p.csv", &d.to_csv()).unwrap();
        for (i, &h) in back.hs.iter().enumerate() {
            for (j, &t) in back.period.iter().enumerate() {
                let (oi, oj) = (
                    hs.iter().position(|&x| x == h).unwrap(),
                    tp.iter().position(|&x| x == t).unwrap(),
                );
                prop_assert_eq!(
                    back.occurrence[i * back.period.len() + j],
                    d.occurrence[oi * cols + oj]
                );
            }
        }
        let total = |x: &ScatterDiagram| x.occurrence.iter().sum::<f64>();
        prop_assert_eq!(total(&back), total(&d));
    }

    #[test]
    fn motion_csv_mutations(ms in proptest::collection::vec(mutation(), 1..6)) {
        let text = mutate(motion_csv(), &ms);
        if let Err(e) = RecordedMotion::parse("motion.csv", &text) {
            names_the_place(&e.to_string(), "motion.csv", &text);
        }
    }
}
