//! Phasor synthesis: ns per time step for 200 and 1000 wave components (the elevation sum;
//! the vessel-motion synthesis adds the RAO products on top).
//! Run: `cargo bench -p tac-benches --bench sea`.

use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use tac_sim::sea::{CosTwoS, Discretisation, PhasorBank, SeaState, Spectrum, components};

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
        group.bench_function(format!("components_{}", comps.len()), |b| {
            b.iter(|| {
                bank.step();
                black_box(bank.elevation())
            })
        });
    }
    group.finish();
}

criterion_group!(benches, sea);
criterion_main!(benches);
