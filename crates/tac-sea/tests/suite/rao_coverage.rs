//! Queries beyond an RAO table's data are reported, or refused, by the documented policy
//! (regressions of issue 35: a heading gap and frequencies past the table were silent).

use core::f64::consts::PI;
use tac_sea::*;

/// A table over `headings_deg` and 0.2..1.8 rad/s whose sway RAO is |sin beta| (a beam-sea
/// peak) and heave 1 at every frequency.
fn table(headings_deg: &[f64]) -> RaoTable {
    let omega: Vec<f64> = (0..=8).map(|i| 0.2 + 0.2 * f64::from(i)).collect();
    let heading: Vec<f64> = headings_deg.iter().map(|d| d.to_radians()).collect();
    let values = heading
        .iter()
        .flat_map(|b| {
            let sway = b.sin().abs();
            omega.iter().map(move |_| {
                let mut v = [C64::new(0.0, 0.0); 6];
                v[1] = C64::new(sway, 0.0);
                v[2] = C64::new(1.0, 0.0);
                v
            })
        })
        .collect();
    RaoTable::new(omega, heading, values, 0.0, "test".into()).unwrap()
}

#[test]
fn a_heading_gap_is_found_and_reported_with_its_share() {
    // Capytaine's 0-150 deg without mirroring, in tac's sense: 0, 210, 270, 330 deg.
    let t = table(&[0.0, 210.0, 270.0, 330.0]);
    assert_eq!(t.heading_gaps(), vec![(0, 1)]);
    let mut c = t.coverage(Extrapolation::Hold);
    c.query(1.0, PI / 2.0, 3.0); // beam sea: inside the 0-210 gap
    c.query(1.0, 300f64.to_radians(), 1.0);
    let n = c.finish().unwrap().expect("the gap is reported");
    assert_eq!(n.gaps.len(), 1);
    assert!(n.gaps[0].from_deg == 0.0 && (n.gaps[0].to_deg - 210.0).abs() < 1e-9);
    assert_eq!(n.gaps[0].queried.count, 1);
    assert!((n.gaps[0].queried.share - 0.75).abs() < 1e-12);
    assert!(
        n.to_string()
            .contains("between its headings 0.0 and 210.0 deg"),
        "{n}"
    );
    // A uniform table has no gap, and a query on a tabulated heading is none.
    assert!(table(&[0.0, 90.0, 180.0, 270.0]).heading_gaps().is_empty());
    let mut c = t.coverage(Extrapolation::Hold);
    c.query(1.0, 0.0, 1.0);
    assert_eq!(c.finish().unwrap(), None);
}

#[test]
fn frequencies_beyond_the_table_are_held_zeroed_or_refused() {
    let t = table(&[0.0, 90.0, 180.0, 270.0]);
    let beyond = 5.0;
    assert_eq!(
        t.interpolate_with(beyond, PI, Extrapolation::Hold)[2].re,
        1.0
    );
    assert_eq!(
        t.interpolate_with(beyond, PI, Extrapolation::Zero)[2].re,
        0.0
    );
    assert_eq!(t.interpolate_with(1.0, PI, Extrapolation::Zero)[2].re, 1.0);
    for policy in Extrapolation::ALL {
        let mut c = t.coverage(policy);
        c.query(0.1, PI, 1.0);
        c.query(beyond, PI, 1.0);
        c.query(1.0, PI, 2.0);
        let n = match policy {
            Extrapolation::Refuse => c.finish().expect_err("refused"),
            _ => c.finish().unwrap().expect("reported"),
        };
        assert_eq!(n.policy, policy);
        assert_eq!((n.below.count, n.above.count), (1, 1));
        assert!((n.above.share - 0.25).abs() < 1e-12);
        assert_eq!(n.omega_range_rad_s, [0.2, 1.8]);
        assert_eq!(Extrapolation::from_name(policy.name()), Some(policy));
    }
}

#[test]
fn vessel_motion_reports_refuses_and_zeroes_by_its_policy() {
    let sea = SeaState {
        spectrum: Spectrum::jonswap(2.0, 5.0, None).unwrap(),
        heading: PI,
        spreading: None,
    };
    // 0.5-4 omega_p of T_p 5 s reaches 5 rad/s: beyond the table's 1.8.
    let comps = components(&sea, &Discretisation::default(), 1).unwrap();
    let t = table(&[0.0, 90.0, 180.0, 270.0]);
    let hold = VesselMotion::new(&t, &comps, 0.0, 0.0, 0.1, Extrapolation::Hold).unwrap();
    let n = hold.notice().expect("reported");
    assert!(n.above.count > 0 && n.above.share > 0.0 && n.above.share < 1.0);
    let zero = VesselMotion::new(&t, &comps, 0.0, 0.0, 0.1, Extrapolation::Zero).unwrap();
    assert_eq!(zero.notice().map(|n| n.policy), Some(Extrapolation::Zero));
    // Heave of the zeroed motion lacks the components beyond the table: less variance.
    let var = |mut m: VesselMotion| {
        (0..2000)
            .map(|_| {
                m.step();
                m.state().eta[2].powi(2)
            })
            .sum::<f64>()
    };
    assert!(var(zero) < var(hold));
    let refused = VesselMotion::new(&t, &comps, 0.0, 0.0, 0.1, Extrapolation::Refuse);
    assert!(matches!(refused, Err(MotionError::Beyond(_))));
}
