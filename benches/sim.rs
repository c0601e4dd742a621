//! Simulation throughput (not criterion: whole runs of seconds). Prints
//! - the paper scenario at a 1 kHz control rate: simulated seconds per wall-clock second, the
//!   median of 5 runs of 600 s, and one 3-hour sea state timed end to end at 1 kHz and at
//!   500 Hz (one core);
//! - a sweep of 8 runs on a 1-thread pool and on a 2-thread pool, median of 3 each, and the
//!   speed-up ratio measured in the same process.
//!
//! Run: `cargo bench -p tac-benches --bench sim` (about 2 minutes).

use std::time::Instant;
use tac_sim::{Scenario, SweepSpec, run_all, simulate, thread_pool};

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn timed(s: &Scenario) -> f64 {
    let start = Instant::now();
    let r = simulate(s, &mut |_| {}).expect("paper scenario runs");
    std::hint::black_box(r.metrics);
    start.elapsed().as_secs_f64()
}

fn main() {
    if std::env::args().any(|a| a == "--list") {
        return;
    }
    let mut s = Scenario::paper();
    s.output.series_hz = 0.0;
    s.duration = 600.0;
    let walls: Vec<f64> = (0..5).map(|_| timed(&s)).collect();
    let w = median(walls);
    println!(
        "sim: paper scenario, 1 kHz control, 600 s: median {w:.3} s wall = {:.0} simulated s per wall s",
        600.0 / w
    );
    let mut long = s.clone();
    long.duration = 3.0 * 3600.0;
    let w3 = timed(&long);
    println!("sim: 3-hour sea state at 1 kHz on one core: {w3:.2} s wall (target 3 s, issue 19)");
    long.control.rate_hz = 500.0;
    let w5 = timed(&long);
    println!("sim: 3-hour sea state at 500 Hz on one core: {w5:.2} s wall");

    let mut base = Scenario::paper();
    base.duration = 300.0;
    let spec = SweepSpec {
        hs: vec![1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0, 4.5],
        ..SweepSpec::default()
    };
    let runs = spec.scenarios(&base).expect("a JONSWAP sweep");
    let on = |threads: usize| {
        let pool = thread_pool(Some(threads)).expect("thread pool");
        let walls: Vec<f64> = (0..3)
            .map(|_| {
                let start = Instant::now();
                pool.install(|| {
                    run_all(
                        &runs,
                        &|_, _| {},
                        &std::sync::atomic::AtomicBool::new(false),
                    )
                })
                .expect("sweep runs");
                start.elapsed().as_secs_f64()
            })
            .collect();
        median(walls)
    };
    let (one, two) = (on(1), on(2));
    println!(
        "sim: sweep of 8 x 300 s: 1 thread {one:.2} s, 2 threads {two:.2} s, speed-up {:.2}x (cores: {})",
        one / two,
        std::thread::available_parallelism().map_or(0, |n| n.get())
    );
}
