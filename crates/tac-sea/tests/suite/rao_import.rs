//! RAO importers on the real ShipX/VERES and WAMIT files in `data/rao` (MSS toolbox, MIT
//! licence; see `data/rao/README.md`), checked against wave kinematics.

use std::f64::consts::PI;
use std::path::PathBuf;
use tac_sea::*;

fn data(rel: &str) -> String {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../data/rao")
        .join(rel);
    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

fn close(a: C64, b: C64, tol: f64) -> bool {
    (a - b).norm() < tol
}

#[test]
fn veres_supply_vessel() {
    let text = data("mss-supply/input.re1");
    let (p, tables) = parse_re1("input.re1", &text).unwrap();
    assert!(
        (p.lpp - 82.8).abs() < 1e-4
            && (p.breadth - 19.2).abs() < 1e-4
            && (p.draught - 6.0).abs() < 1e-4
    );
    assert_eq!(tables.len(), 1);
    let t = &tables[0];
    assert_eq!(
        t.headings().len(),
        36,
        "19 headings mirrored to the full circle"
    );
    let w0 = t.omega()[0];
    let k0 = w0 * w0 / 9.81;
    // Long waves: the vessel follows the surface; z is down, so rising with the crest is -1
    // (magnitude 1, in phase with the elevation in VERES's z-up terms).
    for (h, &beta) in t.headings().iter().enumerate() {
        let v = t.at(h, 0).unwrap();
        assert!(
            close(v[2], C64::new(-1.0, 0.0), 0.01),
            "heave at beta {beta}: {}",
            v[2]
        );
        // Horizontal particle motion along the travel direction: -i (cos beta, sin beta).
        let expect = C64::new(0.0, -1.0);
        assert!(
            close(v[0], expect * beta.cos(), 0.02),
            "surge at beta {beta}: {}",
            v[0]
        );
        assert!(
            close(v[1], expect * beta.sin(), 0.02),
            "sway at beta {beta}: {}",
            v[1]
        );
    }
    // Head sea (waves travelling aft): pitch = wave slope, +i k (bow up positive).
    let head = t
        .headings()
        .iter()
        .position(|&b| (b - PI).abs() < 1e-9)
        .unwrap();
    assert!(close(
        t.at(head, 0).unwrap()[4],
        C64::new(0.0, k0),
        0.1 * k0
    ));
    // Beam sea roll peaks near the roll period (9.5 s in this table; about 10.5 s decoupled).
    let beam = t
        .headings()
        .iter()
        .position(|&b| (b - PI / 2.0).abs() < 1e-9)
        .unwrap();
    let (w_peak, _) = t
        .omega()
        .iter()
        .map(|&w| {
            (
                w,
                t.at(beam, t.omega().iter().position(|&x| x == w).unwrap())
                    .unwrap()[3]
                    .norm(),
            )
        })
        .fold((0.0, 0.0), |b, c| if c.1 > b.1 { c } else { b });
    let period = 2.0 * PI / w_peak;
    assert!((9.0..11.0).contains(&period), "roll peak at {period} s");
    // Mirrored headings: roll, sway and yaw change sign.
    let port = t
        .headings()
        .iter()
        .position(|&b| (b - 3.0 * PI / 2.0).abs() < 1e-9)
        .unwrap();
    for w in 0..t.omega().len() {
        let (s, q) = (t.at(beam, w).unwrap(), t.at(port, w).unwrap());
        for k in 0..6 {
            assert!(close(q[k], s[k] * MIRROR[k], 1e-12));
        }
    }
    // Interpolation reproduces grid points and is periodic in heading.
    let w5 = t.omega()[5];
    assert_eq!(t.interpolate(w5, PI / 2.0), t.at(beam, 5).unwrap());
    let a = t.interpolate(0.77, 0.3);
    let b = t.interpolate(0.77, 0.3 + 2.0 * PI);
    assert!(a.iter().zip(&b).all(|(x, y)| close(*x, *y, 1e-12)));
    assert!(t.description.contains("XMTN"));
}

#[test]
fn wamit_fpso() {
    let text = data("mss-fpso/fpso.4");
    let t = parse_4("fpso.4", &text, 1.0).unwrap();
    assert_eq!(t.headings().len(), 36);
    // Longest period: heave follows the surface for every heading.
    for (h, &beta) in t.headings().iter().enumerate() {
        let v = t.at(h, 0).unwrap();
        assert!(
            (v[2].norm() - 1.0).abs() < 0.05,
            "heave at beta {beta}: {}",
            v[2]
        );
    }
    // Mirror symmetry and sign conventions as for VERES.
    let beam = t
        .headings()
        .iter()
        .position(|&b| (b - PI / 2.0).abs() < 1e-9)
        .unwrap();
    let v = t.at(beam, 0).unwrap();
    assert!(
        close(v[1] / v[1].norm(), C64::new(0.0, -1.0), 0.1),
        "sway at beam sea: {}",
        v[1]
    );
}

#[test]
fn malformed_files_are_typed_errors() {
    let header = "a\nb\nc\nd\ne\nf\n 1025 9.81\n 82.8 19.2 6.0\n 5.4 7.3\n 1 1 1 6\n 0 0 0 5.4 6.0\n 0.0\n 0.5\n";
    let truncated = format!("{header} 1 1.0 0.0\n 2 0.0 0.0\n");
    match parse_re1("bad.re1", &truncated) {
        Err(RaoError::Parse { file, what, .. }) => {
            assert!(file == "bad.re1" && what.contains("file ends"), "{what}")
        }
        other => panic!("{other:?}"),
    }
    let garbled = format!("{header} 1 x 0.0\n");
    match parse_re1("bad.re1", &garbled) {
        Err(RaoError::Parse { line, .. }) => assert_eq!(line, 14),
        other => panic!("{other:?}"),
    }
    assert!(matches!(
        parse_4("bad.4", "1.0 0.0 1 1 0 1\n", 1.0),
        Err(RaoError::Parse { line: 1, .. })
    ));
    // Five DOFs missing: named at the line of the one given.
    assert!(matches!(
        parse_4("bad.4", "1.0 0.0 1 1 0 1 0\n", 1.0),
        Err(RaoError::Parse { line: 1, .. })
    ));
    assert!(parse_4("x", "", 0.0).is_err());
    let shape = RaoTable::new(
        vec![1.0, 2.0],
        vec![0.0],
        vec![[C64::new(0.0, 0.0); 6]],
        0.0,
        String::new(),
    );
    assert!(matches!(shape, Err(RaoError::Shape(_))));
}

/// The CSV layout round-trips a real table exactly, and rejects incomplete files.
#[test]
fn csv_round_trip() {
    let text = data("mss-supply/input.re1");
    let (_, tables) = parse_re1("input.re1", &text).unwrap();
    let csv = rao_to_csv(&tables[0]);
    let back = rao_from_csv("supply.csv", &csv).unwrap();
    assert_eq!(back.omega(), tables[0].omega());
    assert_eq!(back.headings().len(), tables[0].headings().len());
    for h in 0..back.headings().len() {
        assert!((back.headings()[h] - tables[0].headings()[h]).abs() < 1e-12);
        for w in 0..back.omega().len() {
            assert_eq!(back.at(h, w), tables[0].at(h, w));
        }
    }
    let missing = format!("{RAO_CSV_HEADER}\n0.5,0,1,1,0\n");
    assert!(matches!(
        rao_from_csv("m.csv", &missing),
        Err(RaoError::Parse { line: 2, .. })
    ));
    assert!(matches!(
        rao_from_csv("m.csv", "omega,beta\n"),
        Err(RaoError::Parse { line: 1, .. })
    ));
    let bad_dof = format!("{RAO_CSV_HEADER}\n0.5,0,7,1,0\n");
    assert!(matches!(
        rao_from_csv("m.csv", &bad_dof),
        Err(RaoError::Parse { line: 2, .. })
    ));
}

/// `read_rao` picks the format from the name (any case); an unknown extension and a .re1
/// declaring no speed are typed errors naming the file.
#[test]
fn read_rao_dispatch_and_empty_files() {
    let header = "a\nb\nc\nd\ne\nf\n1025 9.81\n82.8 19.2 6.0\n5.4 7.3\n0 1 1 6\n";
    match read_rao("empty.re1", header, None, 0.0) {
        Err(RaoError::Parse { file, what, .. }) => {
            assert!(file == "empty.re1" && what.contains("NOVEL"), "{what}");
        }
        other => panic!("expected a typed error, got {other:?}"),
    }
    let e = read_rao("table.txt", "1 2 3", None, 0.0).unwrap_err();
    assert_eq!(
        e,
        RaoError::UnknownFormat {
            file: "table.txt".into()
        }
    );
    assert!(e.to_string().contains("unknown format"), "{e}");
    let csv = rao_to_csv(
        &ShipParticulars::supply_vessel()
            .rao_table(0.0, &[0.5, 1.0], 90.0)
            .unwrap(),
    );
    let t = read_rao("vessel.CSV", &csv, None, 0.0).unwrap();
    assert_eq!(t.omega(), &[0.5, 1.0]);
}

/// A `.4` table is non-dimensional: without ULEN it is refused (no silent 1 m), ULEN divides
/// the rotations only, and a `.gdf`'s ULEN is its second line's first number.
#[test]
fn wamit_ulen_is_required_and_scales_rotations_only() {
    let text = data("mss-fpso/fpso.4");
    let e = read_rao("fpso.4", &text, None, 0.0).unwrap_err();
    assert!(matches!(e, RaoError::NeedsUlen { .. }), "{e}");
    assert!(e.to_string().contains("fpso.4") && e.to_string().contains("ULEN"));
    let one = read_rao("fpso.4", &text, Some(1.0), 0.0).unwrap();
    let hundred = read_rao("fpso.4", &text, Some(100.0), 0.0).unwrap();
    for h in 0..one.headings().len() {
        for w in 0..one.omega().len() {
            let (a, b) = (one.at(h, w).unwrap(), hundred.at(h, w).unwrap());
            for k in 0..3 {
                assert_eq!(a[k], b[k]);
                assert!((a[k + 3] / 100.0 - b[k + 3]).norm() <= 1e-15 * a[k + 3].norm());
            }
        }
    }
    let gdf = "WAMIT FPSO hull\n 100.0   9.80665  ULEN GRAV\n 0 1  ISX ISY\n 1200\n";
    assert_eq!(gdf_ulen("fpso.gdf", gdf).unwrap(), 100.0);
    let e = gdf_ulen("fpso.gdf", "header\n -3 9.81\n")
        .unwrap_err()
        .to_string();
    assert!(e.starts_with("fpso.gdf:2:"), "{e}");
    let e = gdf_ulen("fpso.gdf", "header only\n")
        .unwrap_err()
        .to_string();
    assert!(e.starts_with("fpso.gdf:2:"), "{e}");
}

/// Regression (issue 31): a 0xFF byte in a `.re1` gave "stream did not contain valid UTF-8",
/// with no file or line. The error names both, and the byte's column.
#[test]
fn a_byte_that_is_not_text_is_named_with_its_line() {
    let dir = std::env::temp_dir().join(format!("tac-not-text-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("ship.re1");
    std::fs::write(&path, b"VERES\nline two\nab\xFFcd\n").unwrap();
    let e = tac_sea::read_text(&path).unwrap_err();
    let msg = e.to_string();
    assert!(
        msg.starts_with(&format!("{}:3: byte 0xFF at column 3", path.display())),
        "{msg}"
    );
    assert!(matches!(e, tac_sea::TextFileError::NotText(ref p) if p.line == 3));
    let missing = tac_sea::read_text(&dir.join("absent.re1")).unwrap_err();
    assert!(
        matches!(missing, tac_sea::TextFileError::Io { .. }),
        "{missing}"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

/// Regression (issue 35): headings in degrees given as radians were taken silently
/// (`[0, 180]` became headings 0 and 233.24 deg); more than a turn in the stated unit is
/// refused, naming the heading and the unit to give.
#[test]
fn headings_beyond_a_turn_in_their_unit_are_refused() {
    use tac_sea::{AngleUnit, C64, Convention, from_convention};
    let omega = vec![0.5, 1.0];
    let rows = vec![vec![[C64::new(0.1, 0.0); 6]; 2]; 2];
    let conv = Convention::TAC;
    let e = from_convention(
        omega.clone(),
        &[0.0, 180.0],
        &rows,
        conv,
        false,
        0.0,
        String::new(),
    )
    .unwrap_err()
    .to_string();
    assert!(
        e.contains("heading 180 rad is more than a turn") && e.contains("\"deg\""),
        "{e}"
    );
    let deg = Convention {
        heading_unit: AngleUnit::Deg,
        ..conv
    };
    let t = from_convention(
        omega.clone(),
        &[0.0, 180.0],
        &rows,
        deg,
        false,
        0.0,
        String::new(),
    );
    assert!(t.is_ok());
    let e = from_convention(omega, &[0.0, 400.0], &rows, deg, false, 0.0, String::new())
        .unwrap_err()
        .to_string();
    assert!(e.contains("heading 400 deg is more than a turn"), "{e}");
}
