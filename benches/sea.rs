//! Synthesis: ns per time step for 200 and 1000 wave components, of the elevation (phasor
//! recurrence) and of the full 6-DOF vessel motion (plus the RAO products and eta, nu, nu_dot).
//! Run: `cargo bench -p tac-benches --bench sea`.

use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use tac_sea::{
    C64, CosTwoS, Discretisation, Extrapolation, PhasorBank, RaoTable, SeaState, Spectrum,
    VesselMotion, components,
};

fn sea(c: &mut Criterion) {
    let mut group = c.benchmark_group("sea_phasor_step");
    for (frequencies, directions) in [(200, 1), (50, 20)] {
        let spreading = (directions > 1)
            .then(|| CosTwoS::new(8.0))
            .transpose()
            .ok()
            .flatten();
        let state = SeaState {
            spectrum: Spectrum::Jonswap {
                hs: 3.0,
                tp: 9.0,
                gamma: 3.3,
            },
            heading: 0.0,
            spreading,
        };
        let d = Discretisation {
            frequencies,
            directions,
            ..Discretisation::default()
        };
        let comps = components(&state, &d, 1).unwrap_or_default();
        let Ok(mut bank) = PhasorBank::new(&comps, 0.01) else {
            continue;
        };
        group.bench_function(format!("elevation_{}", comps.len()), |b| {
            b.iter(|| {
                bank.step();
                black_box(bank.elevation())
            })
        });
        let omega: Vec<f64> = (1..=40).map(|i| 0.075 * f64::from(i)).collect();
        let heading: Vec<f64> = (0..12)
            .map(|j| f64::from(j) * std::f64::consts::PI / 6.0)
            .collect();
        let values = vec![[C64::new(0.5, -0.3); 6]; omega.len() * heading.len()];
        let Ok(table) = RaoTable::new(omega, heading, values, 0.0, String::new()) else {
            continue;
        };
        let Ok(mut motion) = VesselMotion::new(&table, &comps, 0.0, 0.0, 0.01, Extrapolation::Hold)
        else {
            continue;
        };
        group.bench_function(format!("vessel_motion_{}", comps.len()), |b| {
            b.iter(|| {
                motion.step();
                black_box(motion.state())
            })
        });
    }
    group.finish();
}

criterion_group!(benches, sea);
criterion_main!(benches);
