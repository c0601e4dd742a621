//! What an analyst waits for: the whole North Atlantic study of `docs/src/operability.md`
//! (DNV-RP-C205's joint model on 1 m x 1 s bins, 12 headings 0-330 deg, seeds 1, 2, 3, the
//! default criteria `e_c_max<=0.05, exit_probability<=0.05`), the TAC alone (the paper's
//! scenario) and with the crane in the loop (`scenarios/crane-in-loop-parked.toml`), on all
//! cores. Prints per mode the wall time, the runs and how many stopped early, the seconds
//! simulated against the seconds a full run of every probe would simulate, and the percent
//! operable per heading (the table the docs give). One study per mode: each takes minutes.
//!
//! Run: `cargo bench -p tac-benches --bench operability_site`: the study as the guide runs it,
//! the search's runs at 250 Hz (`Study::search_rate_hz`, `tac operability --search-rate-hz
//! 250`); `-- --search-rate-hz 1000` at the scenarios' own rate; `-- --exhaustive` every probe
//! to its end at 1 kHz (the reference study, about half an hour); `-- --tac-alone` skips the
//! crane study. The figures are in `benches/RESULTS.md`.

use std::sync::atomic::AtomicBool;
use std::time::Instant;
use tac_operability::{Criterion, Quantity, Study};
use tac_sea::DnvJointModel;
use tac_sim::{Scenario, thread_pool};

fn main() {
    let args: Vec<String> = std::env::args().collect();
    if args.iter().any(|a| a == "--list") {
        return;
    }
    if !args.iter().any(|a| a == "--bench") {
        // `cargo test --benches` runs a bench without `--bench`: a study takes minutes.
        println!("operability_site: skipped (run it with `cargo bench`)");
        return;
    }
    let exhaustive = args.iter().any(|a| a == "--exhaustive");
    let search_rate_hz = args
        .iter()
        .position(|a| a == "--search-rate-hz")
        .map_or(250.0, |k| {
            args.get(k + 1)
                .and_then(|v| v.parse::<f64>().ok())
                .expect("--search-rate-hz takes a rate in Hz")
        });
    let crane = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../scenarios/crane-in-loop-parked.toml"
    );
    let mut modes = vec![("TAC alone", Scenario::paper())];
    if !args.iter().any(|a| a == "--tac-alone") {
        modes.push((
            "crane in the loop",
            Scenario::from_file(std::path::Path::new(crane)).expect("the crane scenario"),
        ));
    }
    let (hs, tz) = DnvJointModel::north_atlantic_bins();
    let scatter = DnvJointModel::north_atlantic()
        .diagram(hs, tz)
        .expect("the North Atlantic");
    let headings: Vec<f64> = (0..12).map(|k| 30.0 * f64::from(k)).collect();
    let criteria = vec![
        Criterion::new(Quantity::EcMax, 0.05).expect("limit"),
        Criterion::new(Quantity::ExitProbability, 0.05).expect("limit"),
    ];
    let pool = thread_pool(None).expect("pool");
    for (name, base) in modes {
        let study = Study {
            exhaustive,
            ..Study::new(
                base,
                scatter.clone(),
                headings.clone(),
                criteria.clone(),
                vec![1, 2, 3],
                0.25,
            )
            .and_then(|s| s.with_search_rate(Some(search_rate_hz)))
            .expect("a valid study")
        };
        let start = Instant::now();
        let op = pool
            .install(|| study.run(&|_, _| {}, &AtomicBool::new(false)))
            .expect("the study runs");
        let wall = start.elapsed().as_secs_f64();
        let full = op.runs as f64 * study.base.duration;
        let percent: Vec<String> = op
            .headings_deg
            .iter()
            .zip(&op.percent_operable)
            .map(|(h, p)| format!("{h:.0}: {p:.1}"))
            .collect();
        println!(
            "operability_site {name}{}: {wall:.1} s wall on {} threads; {} cells simulated, {} runs \
             at {} Hz ({} stopped early); {:.0} s simulated of {full:.0} s ({:.0} %); screen {:.3} s",
            if exhaustive { " (exhaustive)" } else { "" },
            pool.current_num_threads(),
            op.cells.iter().filter(|c| c.simulated.is_some()).count(),
            op.runs,
            op.search_rate_hz,
            op.runs_stopped_early,
            op.simulated_seconds,
            100.0 * op.simulated_seconds / full,
            op.screen_seconds,
        );
        println!(
            "  percent operable per heading (deg: %): {}",
            percent.join(", ")
        );
    }
}
