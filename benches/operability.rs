//! Operability studies (not criterion: the screen of a whole site takes a fraction of a second
//! and a time-domain cell about a second). Prints, measured in the same process:
//! - the frequency-domain screen of a 20 x 20 scatter diagram (H_s 0.5-10 m, T_p 4-23 s) at
//!   12 headings, median of 7, on one thread and on all cores;
//! - one cell simulated in the time domain (the paper scenario, 1200 s at 1 kHz), median of 3;
//! - the ratio: cells screened in the time one cell takes to simulate.
//!
//! Run: `cargo bench -p tac-benches --bench operability` (about half a minute).

use std::time::Instant;
use tac_operability::{Criterion, Quantity, Study};
use tac_sea::{PeriodKind, ScatterDiagram};
use tac_sim::{Scenario, simulate, thread_pool};

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn main() {
    if std::env::args().any(|a| a == "--list") {
        return;
    }
    let hs: Vec<f64> = (1..=20).map(|i| 0.5 * f64::from(i)).collect();
    let tp: Vec<f64> = (0..20).map(|j| 4.0 + f64::from(j)).collect();
    let scatter =
        ScatterDiagram::new("bench", hs, tp, PeriodKind::Peak, vec![1.0; 400]).expect("grid");
    let headings: Vec<f64> = (0..12).map(|k| 30.0 * f64::from(k)).collect();
    let criteria = vec![
        Criterion::new(Quantity::EcMax, 0.05).expect("limit"),
        Criterion::new(Quantity::ExitProbability, 0.05).expect("limit"),
    ];
    let base = Scenario::paper();
    let study =
        Study::new(base.clone(), scatter, headings, criteria, vec![1], 0.25).expect("valid study");
    let cells = study.cells();
    for threads in [Some(1), None] {
        let pool = thread_pool(threads).expect("pool");
        let walls: Vec<f64> = (0..7)
            .map(|_| {
                let start = Instant::now();
                let s = pool.install(|| study.screen()).expect("screen");
                std::hint::black_box(s.predictions.len());
                start.elapsed().as_secs_f64()
            })
            .collect();
        let w = median(walls);
        println!(
            "operability: screen of 20 x 20 x 12 = {cells} cells on {} thread(s): median {:.1} ms = {:.1} us per cell (target < 1 s)",
            pool.current_num_threads(),
            1e3 * w,
            1e6 * w / cells as f64
        );
    }
    let mut one = base;
    one.output.series_hz = 0.0;
    let sims: Vec<f64> = (0..3)
        .map(|_| {
            let start = Instant::now();
            std::hint::black_box(simulate(&one, &mut |_| {}).expect("runs").metrics);
            start.elapsed().as_secs_f64()
        })
        .collect();
    let sim = median(sims);
    let pool = thread_pool(Some(1)).expect("pool");
    let screen = median(
        (0..7)
            .map(|_| {
                let start = Instant::now();
                std::hint::black_box(pool.install(|| study.screen()).expect("screen"));
                start.elapsed().as_secs_f64()
            })
            .collect(),
    );
    println!(
        "operability: one cell simulated (1200 s at 1 kHz): median {sim:.3} s; the screen does {:.0} cells in that time on one thread",
        sim / screen * cells as f64
    );
}
