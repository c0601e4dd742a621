//! Latency of one controller step (Table 4, 1 kHz, compensating a rolling, heaving vessel).
//! `step`: criterion, ns per call; `step_crane`: the same with the crane in the loop. `tail`:
//! 10^6 steps on varied inputs, each timed, printing p50, p99, p99.9 and max in ns. `parts`:
//! the step beside the closed forms it evaluates (crane, base motion, reference, hull, IPK,
//! J^-1), each timed over the same ticks in the same process, and their sum. Run:
//! `cargo bench -p tac-benches --bench control`.
//!
//! The vessel's motion is tabulated before timing (one period of [`TICKS`] ticks), so that no
//! `sin_cos` of the input synthesis is timed with the step.

use criterion::{Criterion, criterion_group, criterion_main};
use nalgebra::{Vector3, Vector6};
use std::f64::consts::TAU;
use std::hint::black_box;
use std::time::Instant;
use tac_control::{Command, Controller, ControllerConfig, CraneLoop, Inputs, reference_moving};
use tac_kinematics::crane::ElbowCrane;
use tac_kinematics::vessel::tac_base_motion;
use tac_kinematics::workspace::table4;

const DT: f64 = 0.001;

/// Ticks in one period of the tabulated motion (8.192 s).
const TICKS: usize = 8192;

/// eta and nu over one period: about 1 m heave and 3 deg roll at 0.77 rad/s.
struct Motion {
    eta: Vec<[f64; 6]>,
    nu: Vec<[f64; 6]>,
}

impl Motion {
    fn new() -> Self {
        let w = TAU / (TICKS as f64 * DT);
        let (eta, nu) = (0..TICKS)
            .map(|k| {
                let t = k as f64 * DT;
                let (s1, c1) = (w * t).sin_cos();
                let (s2, c2) = (w * t + 1.0).sin_cos();
                (
                    [0.2 * s2, 0.3 * s1, 1.0 * s1, 0.05 * s2, 0.02 * s1, 0.1],
                    [
                        0.2 * w * c2,
                        0.3 * w * c1,
                        w * c1,
                        0.05 * w * c2,
                        0.02 * w * c1,
                        0.0,
                    ],
                )
            })
            .unzip();
        Self { eta, nu }
    }

    /// The controller's inputs at tick i; every 97th tick a NaN, so the fault paths are timed
    /// too.
    fn inputs(&self, i: u32, alpha: [f64; 3]) -> Inputs<f64> {
        let k = i as usize % TICKS;
        let mut eta = self.eta[k];
        if i.is_multiple_of(97) {
            eta[2] = f64::NAN;
        }
        Inputs {
            eta,
            nu: self.nu[k],
            mru_sequence: i,
            beta: ElbowCrane::<f64>::eq60_pose().into(),
            beta_dot: [0.0; 3],
            alpha,
            encoder_sequence: i,
            command: Command::HoldHere,
            load: None,
        }
    }
}

/// The joints following the commands through a 0.2 s first-order lag for one tick (the
/// factor is a constant: 1 - exp(-DT / 0.2)).
fn follow(alpha: &mut [f64; 3], u: [f64; 3]) {
    const LAG: f64 = 0.004_987_520_807_317_68;
    for (a, u) in alpha.iter_mut().zip(u) {
        *a += LAG * (u - *a);
    }
}

fn setup() -> (Controller<'static, f64>, [f64; 3]) {
    setup_with(None)
}

fn setup_with(crane: Option<CraneLoop<f64>>) -> (Controller<'static, f64>, [f64; 3]) {
    let mut cfg = ControllerConfig::table4(DT, table4::hull());
    cfg.crane_loop = crane;
    let alpha: [f64; 3] = cfg
        .geometry
        .ipk(&Vector3::new(table4::X_D, 0.0, 0.0))
        .map(Into::into)
        .unwrap_or([0.3; 3]);
    (
        Controller::new(cfg, alpha).expect("Table 4 configuration is valid"),
        alpha,
    )
}

fn step(c: &mut Criterion) {
    let m = Motion::new();
    let (mut ctl, mut alpha) = setup();
    let mut i = 0u32;
    c.bench_function("control_step_f64", |b| {
        b.iter(|| {
            i = i.wrapping_add(1);
            let out = ctl.step(black_box(&m.inputs(i, alpha)));
            follow(&mut alpha, out.u_alpha);
            out.u_alpha
        })
    });
}

/// The same step with the crane in the loop (its allocation, damped inverse and limiter added);
/// the crane joints are fed back as the commands integrate them.
fn step_crane(c: &mut Criterion) {
    let m = Motion::new();
    let (mut ctl, mut alpha) = setup_with(Some(CraneLoop::defaults(table4::X_D)));
    let mut beta: [f64; 3] = ElbowCrane::<f64>::eq60_pose().into();
    let mut i = 0u32;
    c.bench_function("control_step_crane_f64", |b| {
        b.iter(|| {
            i = i.wrapping_add(1);
            let mut inp = m.inputs(i, alpha);
            inp.beta = beta;
            let out = ctl.step(black_box(&inp));
            follow(&mut alpha, out.u_alpha);
            for (b, v) in beta.iter_mut().zip(out.beta_dot_cmd) {
                *b += v * DT;
            }
            out.u_alpha
        })
    });
}

fn tail(_: &mut Criterion) {
    let m = Motion::new();
    let (mut ctl, mut alpha) = setup();
    let n = 1_000_000u32;
    let mut ns = Vec::with_capacity(n as usize);
    let mut baseline = Vec::with_capacity(n as usize);
    for i in 0..n {
        let inp = m.inputs(i, alpha);
        let t0 = Instant::now();
        let out = ctl.step(black_box(&inp));
        let t1 = Instant::now();
        black_box(&inp);
        let t2 = Instant::now();
        ns.push((t1 - t0).as_nanos() as u64);
        baseline.push((t2 - t1).as_nanos() as u64);
        follow(&mut alpha, out.u_alpha);
    }
    let pct = |v: &mut Vec<u64>, q: f64| {
        v.sort_unstable();
        v[((v.len() - 1) as f64 * q) as usize]
    };
    let (p50, p99, p999) = (pct(&mut ns, 0.5), pct(&mut ns, 0.99), pct(&mut ns, 0.999));
    let max = ns.last().copied().unwrap_or(0);
    let b50 = pct(&mut baseline, 0.5);
    println!(
        "control_step tail over {n} steps: p50 {p50} ns, p99 {p99} ns, p99.9 {p999} ns, max {max} ns (timer baseline p50 {b50} ns)"
    );
}

/// Median over `ROUNDS` rounds of the ns per call of `f` over every tick of the table.
fn per_call(mut f: impl FnMut(usize)) -> f64 {
    const ROUNDS: usize = 15;
    let mut v: Vec<f64> = (0..ROUNDS)
        .map(|_| {
            let t0 = Instant::now();
            for k in 0..TICKS {
                f(black_box(k));
            }
            t0.elapsed().as_nanos() as f64 / TICKS as f64
        })
        .collect();
    v.sort_by(f64::total_cmp);
    v[ROUNDS / 2]
}

/// The step beside its closed forms, each on the step's own arguments (the parked crane at
/// eq. (60), the base motion and the HoldHere reference of each tick), timed in turn in
/// this process. What the sum leaves of the step is its logic: checks, modes, blend, PID,
/// limiter and moving data.
fn parts(_: &mut Criterion) {
    let m = Motion::new();
    let (mut ctl, mut alpha) = setup();
    let cfg = *ctl.config();
    let (crane, g, hull) = (cfg.crane, cfg.geometry, cfg.hull);
    let beta = ElbowCrane::<f64>::eq60_pose();
    let Ok((t_t_b, _)) = crane.forward_and_jacobian(&beta) else {
        panic!("the eq. (60) pose is valid");
    };
    let zero = Vector3::zeros();
    let base = |k: usize| {
        let (eta, nu) = (Vector6::from(m.eta[k]), Vector6::from(m.nu[k]));
        tac_base_motion(&eta, &nu, &t_t_b, &zero, &zero)
    };
    let bases: Vec<_> = (0..TICKS).map(base).collect();
    let home = Vector3::new(table4::X_D, 0.0, 0.0);
    let p_d_n = bases[0].o_t_n + bases[0].r_t_n * home;
    let refs: Vec<_> = bases
        .iter()
        .map(|b| reference_moving(&p_d_n, &zero, b).0)
        .collect();
    let sols: Vec<_> = refs.iter().map(|p| g.ipk_solution(p)).collect();

    let mut i = 0u32;
    let step = per_call(|_| {
        i = i.wrapping_add(1);
        let out = ctl.step(&m.inputs(i, alpha));
        follow(&mut alpha, out.u_alpha);
    });
    let timed: [(&str, f64); 7] = [
        (
            "crane joint limits",
            per_call(|_| {
                black_box(crane.chain().check_limits(black_box(&beta)).is_ok());
            }),
        ),
        (
            "crane FK and J (eqs. 41-48)",
            per_call(|_| {
                black_box(crane.forward_and_jacobian(black_box(&beta)).is_ok());
            }),
        ),
        (
            "base motion (eq. 49)",
            per_call(|k| {
                black_box(base(k));
            }),
        ),
        (
            "reference (eqs. 50-55)",
            per_call(|k| {
                black_box(reference_moving(&p_d_n, &zero, &bases[k]));
            }),
        ),
        (
            "hull plane distance",
            per_call(|k| {
                black_box(hull.plane_distance(&refs[k]));
            }),
        ),
        (
            "IPK (eqs. 7-16)",
            per_call(|k| {
                black_box(g.ipk_solution(&refs[k]).is_ok());
            }),
        ),
        (
            "J^-1 factors (eqs. 26-31)",
            per_call(|k| {
                if let Ok(sol) = &sols[k] {
                    black_box(g.velocity_factors_of(&refs[k], sol));
                }
            }),
        ),
    ];
    let sum: f64 = timed.iter().map(|(_, ns)| ns).sum();
    let list: Vec<String> = timed.iter().map(|(n, ns)| format!("{n} {ns:.1}")).collect();
    println!(
        "control_step parts: step {step:.1} ns; {}; sum {sum:.1} ns ({:.0} % of the step); \
         step / sum {:.2}x (target <= 1.6x)",
        list.join(", "),
        100.0 * sum / step,
        step / sum
    );
}

criterion_group!(benches, step, step_crane, tail, parts);
criterion_main!(benches);
