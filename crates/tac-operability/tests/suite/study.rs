//! A small study end to end: the screen's verdicts against simulations of every cell it settled,
//! the search's bisection, and the table's bookkeeping.

use std::sync::atomic::AtomicBool;
use tac_operability::{Criterion, Quantity, Source, Study};
use tac_sea::{PeriodKind, ScatterDiagram};
use tac_sim::{Scenario, simulate};

fn small_study(crane_in_loop: bool) -> Study {
    let mut base = Scenario::paper();
    base.duration = 310.0;
    base.crane.in_loop = crane_in_loop;
    let scatter = ScatterDiagram::new(
        "test",
        vec![0.5, 1.5, 2.5, 3.5, 4.5],
        vec![8.0, 10.0],
        PeriodKind::Peak,
        vec![5.0, 4.0, 8.0, 6.0, 5.0, 6.0, 2.0, 3.0, 1.0, 1.0],
    )
    .unwrap();
    let criteria = vec![
        Criterion::new(Quantity::EcMax, 0.05).unwrap(),
        Criterion::new(Quantity::ExitProbability, 0.5).unwrap(),
    ];
    Study::new(
        base,
        scatter,
        vec![135.0, 180.0],
        criteria,
        vec![1, 2],
        0.25,
    )
    .unwrap()
}

#[test]
fn study_settles_every_cell_and_agrees_with_direct_simulation() {
    let study = small_study(false);
    let stop = AtomicBool::new(false);
    let op = study.run(&|_, _| {}, &stop).unwrap();
    println!("{}", op.summary());
    print!("{}", op.limits_csv());
    assert_eq!(op.cells.len(), 20);
    // Operable cells come first in every column (criteria worsen with H_s).
    for k in 0..2 {
        for j in 0..2 {
            let col: Vec<bool> = (0..5)
                .map(|i| op.cells[(k * 5 + i) * 2 + j].operable)
                .collect();
            assert!(col.windows(2).all(|w| w[0] || !w[1]), "{col:?}");
            let n = col.iter().filter(|&&o| o).count();
            assert_eq!(op.limit_hs[k * 2 + j], (n > 0).then(|| op.hs[n - 1]));
        }
    }
    // The percentage is the probability of the operable cells.
    let p = op.probability.clone();
    for k in 0..2 {
        let want: f64 = (0..10)
            .filter(|&c| op.cells[k * 10 + c].operable)
            .map(|c| p[c])
            .sum();
        assert!((op.percent_operable[k] - 100.0 * want).abs() < 1e-9);
    }
    // Every simulated cell's figures are those of a direct run of its scenario.
    let (c, cell) = op
        .cells
        .iter()
        .enumerate()
        .find(|(_, c)| c.source == Source::Simulated)
        .expect("something near a limit");
    let sim = cell.simulated.as_ref().unwrap();
    let runs: Vec<f64> = study
        .seeds
        .iter()
        .map(|&seed| {
            let s = study.scenario(tac_operability::Probe { cell: c, seed });
            simulate(&s, &mut |_| {}).unwrap().metrics.e_c.norm.max
        })
        .collect();
    let mean = runs.iter().sum::<f64>() / runs.len() as f64;
    assert_eq!(sim[0].mean, mean);
    // Every cell the screen settled, simulated with the study's seeds: the same verdict.
    let mut checked = [0usize; 2];
    for (c, cell) in op.cells.iter().enumerate() {
        if cell.source != Source::Screen {
            continue;
        }
        let runs: Vec<_> = study
            .seeds
            .iter()
            .map(|&seed| {
                let s = study.scenario(tac_operability::Probe { cell: c, seed });
                simulate(&s, &mut |_| {}).unwrap().metrics
            })
            .collect();
        let n = runs.len() as f64;
        let max = runs.iter().map(|m| m.e_c.norm.max).sum::<f64>() / n;
        let exits = runs.iter().filter(|m| m.saturated_time > 0.0).count() as f64 / n;
        let ok = max <= 0.05 && exits <= 0.5;
        assert_eq!(ok, cell.operable, "cell {c}: {:?}", study.cell_indices(c));
        checked[usize::from(ok)] += 1;
    }
    assert!(checked[0] > 0 && checked[1] > 0, "{checked:?}");
}

#[test]
fn crane_in_the_loop_is_searched_in_the_time_domain_and_works_longer() {
    let alone = small_study(false)
        .run(&|_, _| {}, &AtomicBool::new(false))
        .unwrap();
    let crane = small_study(true)
        .run(&|_, _| {}, &AtomicBool::new(false))
        .unwrap();
    println!("{}\n{}", alone.summary(), crane.summary());
    for k in 0..2 {
        assert!(crane.percent_operable[k] >= alone.percent_operable[k]);
    }
    // The screen only passes cells with the crane in the loop; every fail was simulated.
    assert!(
        crane
            .cells
            .iter()
            .all(|c| c.source != Source::Screen || c.operable)
    );
}

#[test]
fn zero_crossing_periods_become_the_spectrum_s_peak_period() {
    let scatter = ScatterDiagram::new(
        "tz",
        vec![1.0, 3.0],
        vec![6.5, 8.5],
        PeriodKind::ZeroCrossing,
        vec![1.0; 4],
    )
    .unwrap();
    let criteria = vec![Criterion::new(Quantity::EcRms, 0.02).unwrap()];
    let mut base = Scenario::paper();
    for (spectrum, gamma) in [
        (tac_sim::SpectrumKind::PiersonMoskowitz, Some(1.0)),
        (tac_sim::SpectrumKind::Jonswap, None),
    ] {
        base.sea.spectrum = spectrum;
        let study = Study::new(
            base.clone(),
            scatter.clone(),
            vec![180.0],
            criteria.clone(),
            vec![1],
            0.25,
        )
        .unwrap();
        for cell in 0..4 {
            let s = study.scenario(tac_operability::Probe { cell, seed: 7 });
            let (_, i, j) = study.cell_indices(cell);
            let (hs, tz) = (scatter.hs[i], scatter.period[j]);
            assert_eq!(s.sea.hs, hs);
            assert_eq!(s.seed, 7);
            // Back through the ratio of the spectrum the run uses.
            let g = gamma.unwrap_or_else(|| tac_sea::dnv_gamma(hs, s.sea.tp));
            assert!(
                (s.sea.tp * tac_sea::tz_over_tp(g) - tz).abs() < 1e-9,
                "{spectrum:?}"
            );
            assert_eq!(s.sea.heading_deg, s.vessel.heading_deg + 180.0);
        }
    }
}

/// Issue 35's regressions: a one-cell site at H_s 2 m gave a screen limit of 298.7 m
/// (extrapolated far beyond the diagram); the screen's e_s could not be read; the result
/// named the scenario but did not carry it.
#[test]
fn the_screen_limit_stays_inside_the_diagram_and_the_result_carries_e_s_and_the_scenario() {
    let mut base = Scenario::paper();
    base.duration = 1210.0;
    base.output.series_hz = 0.0;
    let scatter = ScatterDiagram::new(
        "one cell",
        vec![2.0],
        vec![9.7],
        PeriodKind::Peak,
        vec![1.0],
    )
    .unwrap();
    let criteria = vec![Criterion::new(Quantity::EcRms, 0.05).unwrap()];
    let study = Study::new(base.clone(), scatter, vec![180.0], criteria, vec![1], 0.25).unwrap();
    let screen = study.screen().unwrap();
    let op = study.search(&screen).finish(&study, &screen).unwrap();
    assert_eq!(op.screen_limit_hs, vec![Some(2.0)]);
    assert_eq!(op.screen_limit_beyond, vec![true]);
    assert!(
        op.limits_csv().contains(",2.000,true"),
        "{}",
        op.limits_csv()
    );
    // e_s of the screen against a simulation of the cell (an independent computation).
    let probe = study.scenario(tac_operability::Probe { cell: 0, seed: 1 });
    let run = simulate(&probe, &mut |_| {}).unwrap();
    let (screened, simulated) = (op.cells[0].screen_e_s_rms, run.metrics.e_s.norm.rms);
    assert!(
        (screened / simulated - 1.0).abs() < 0.05,
        "{screened} vs {simulated}"
    );
    assert!(
        op.cells_csv()
            .lines()
            .next()
            .unwrap()
            .contains("e_s_rms_screen")
    );
    let carried = Scenario::from_toml("carried", &op.scenario_toml).unwrap();
    assert_eq!(carried.to_toml(), base.to_toml());
    // The built-in vessel's table covers the paper's sea: nothing to report.
    assert_eq!(op.rao_notices, vec![None]);
}

/// Issue 34: a run stops once its cell is certain to fail; the bounds it stops on are lower
/// bounds of the full run's figures (checked against the full run, tick for tick the same), and
/// the study's verdicts are those of the exhaustive study.
#[test]
fn runs_stop_once_their_cell_fails_and_no_verdict_changes() {
    use std::cell::RefCell;
    use tac_operability::Criterion as C;
    // Bounds against the full run: a sea that saturates the workspace.
    let mut sc = Scenario::paper();
    (sc.duration, sc.sea.hs, sc.output.series_hz) = (310.0, 5.0, 0.0);
    let seen = RefCell::new(Vec::new());
    let (full, decided) = tac_sim::simulate_decided(
        &sc,
        &|m, done| {
            seen.borrow_mut().push((m.clone(), done));
            false
        },
        &AtomicBool::new(false),
    )
    .unwrap();
    assert!(!decided && full.saturated_time > 0.0);
    let seen = seen.into_inner();
    assert!(seen.len() > 20 && seen.last().unwrap().1 <= 1.0);
    for q in Quantity::ALL {
        for (m, done) in &seen {
            if let Some(lb) = q.lower_bound(m, *done) {
                assert!(
                    lb <= q.of_run(&full) * (1.0 + 1e-12) + 1e-15,
                    "{q:?} at {done}"
                );
            }
        }
    }
    // The study both ways, the TAC alone and with the crane in the loop.
    for crane_in_loop in [false, true] {
        let exhaustive = Study {
            exhaustive: true,
            ..small_study(crane_in_loop)
        };
        let quick = small_study(crane_in_loop);
        let stop = AtomicBool::new(false);
        let (a, b) = (
            exhaustive.run(&|_, _| {}, &stop).unwrap(),
            quick.run(&|_, _| {}, &stop).unwrap(),
        );
        println!("{}\n{}", a.summary(), b.summary());
        assert_eq!(a.limit_hs, b.limit_hs);
        assert_eq!(a.percent_operable, b.percent_operable);
        let seeds = quick.seeds.len();
        for (x, y) in a.cells.iter().zip(&b.cells) {
            assert_eq!((x.operable, x.source), (y.operable, y.source));
            assert!(!x.stopped_early);
            assert!(!y.stopped_early || !y.operable);
            // Every seed of every simulated cell in the exhaustive study; in the quick one
            // only a cell whose first run stopped (and failed it) has fewer.
            assert_eq!(x.seeds_run, if x.simulated.is_some() { seeds } else { 0 });
            assert_eq!(y.simulated.is_some(), x.simulated.is_some());
            assert!(
                y.seeds_run == x.seeds_run || (y.seeds_run == 1 && y.stopped_early),
                "{y:?}"
            );
        }
        assert!(b.runs_stopped_early > 0 && a.runs_stopped_early == 0);
        assert!(b.runs <= a.runs && b.simulated_seconds < a.simulated_seconds);
        assert_eq!(
            b.runs,
            b.cells.iter().map(|c| c.seeds_run).sum::<usize>(),
            "every run counted once"
        );
        // The search at a quarter of the controller's rate: the same verdicts (a property of
        // this scenario, measured on the North Atlantic too), a quarter of the ticks.
        let slow = quick.with_search_rate(Some(250.0)).unwrap();
        assert_eq!(slow.search_rate(), 250.0);
        let c = slow.run(&|_, _| {}, &stop).unwrap();
        println!("{}", c.summary());
        assert_eq!((c.search_rate_hz, a.search_rate_hz), (250.0, 1000.0));
        assert_eq!(a.limit_hs, c.limit_hs);
        assert_eq!(a.percent_operable, c.percent_operable);
        for (x, z) in a.cells.iter().zip(&c.cells) {
            assert_eq!((x.operable, x.source), (z.operable, z.source));
        }
        // --exhaustive is the reference: the scenario's own rate.
        let reference = Study {
            exhaustive: true,
            ..slow
        };
        assert_eq!(reference.search_rate(), 1000.0);
        assert_eq!(
            reference
                .scenario(tac_operability::Probe { cell: 0, seed: 1 })
                .control
                .rate_hz,
            1000.0
        );
    }
    // A criterion with no bound never stops a run, however far over its limit.
    let p95 = [C::new(Quantity::EcP95, 1e-9).unwrap()];
    assert!(!tac_operability::fails_already(&p95, 1, &full, 1.0));
}

/// Issue 34: a search rate the scenario cannot run at the same sampling is refused, naming the
/// field and the bound, before anything runs.
#[test]
fn a_search_rate_off_the_scenario_s_sampling_is_refused() {
    let refused = |study: Study, hz: f64, words: &str| {
        let e = study.with_search_rate(Some(hz)).unwrap_err().to_string();
        assert!(
            e.contains("search_rate_hz") && e.contains(words),
            "{hz} Hz: {e}"
        );
    };
    for hz in [0.0, -250.0, f64::NAN, f64::INFINITY, 2000.0] {
        refused(
            small_study(false),
            hz,
            "at most the scenario's control.rate_hz, 1000 Hz",
        );
    }
    let with = |mru_rate_hz: f64, delay: f64| {
        let mut s = small_study(false);
        (s.base.sensors.mru_rate_hz, s.base.sensors.delay) = (Some(mru_rate_hz), delay);
        s
    };
    refused(with(100.0, 0.0), 250.0, "sensors.mru_rate_hz, 100 Hz");
    refused(with(125.0, 0.01), 250.0, "sensors.delay, 0.01 s");
    let mut sway = small_study(false);
    sway.base.sensors.sway_delay = 0.002;
    refused(sway, 250.0, "sensors.sway_delay");
    for (mru, delay, hz) in [
        (100.0, 0.01, 200.0),
        (125.0, 0.008, 250.0),
        (100.0, 0.01, 500.0),
    ] {
        let s = with(mru, delay).with_search_rate(Some(hz)).unwrap();
        assert_eq!(s.search_rate(), hz);
    }
    let none = small_study(false).with_search_rate(None).unwrap();
    assert_eq!(none.search_rate(), 1000.0);
}
