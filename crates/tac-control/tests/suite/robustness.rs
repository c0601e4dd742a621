//! The controller under hostile inputs: any bit pattern in every input, sensor faults, and the
//! way back to compensation.

use crate::common;

use common::*;
use nalgebra::Vector3;
use proptest::prelude::*;
use tac_control::*;
use tac_kinematics::workspace::table4;

/// A float type whose every bit pattern a test can produce.
trait Float: tac_kinematics::Real + Copy {
    fn from_bits64(bits: u64) -> Self;
    fn of(x: f64) -> Self;
    fn f(self) -> f64;
}

impl Float for f64 {
    fn from_bits64(bits: u64) -> Self {
        f64::from_bits(bits)
    }
    fn of(x: f64) -> Self {
        x
    }
    fn f(self) -> f64 {
        self
    }
}

impl Float for f32 {
    fn from_bits64(bits: u64) -> Self {
        f32::from_bits((bits >> 32) as u32 ^ bits as u32)
    }
    fn of(x: f64) -> Self {
        x as f32
    }
    fn f(self) -> f64 {
        f64::from(self)
    }
}

/// Every output finite and within its limits; the reference inside the hull and reachable.
fn assert_sane<T: Float>(out: &Outputs<T>, prev_u: &[T; 3], cfg: &ControllerConfig<'_, T>) {
    let all = out
        .u_alpha
        .iter()
        .chain(&out.alpha_ref)
        .chain(&out.alpha_dot_ref)
        .chain(&out.p_ref_t);
    for x in all {
        assert!(x.is_finite(), "non-finite output {out:?}");
    }
    let (lim, g) = (&cfg.limits, &cfg.geometry);
    // One rounding of the command's type on top of the rate limit.
    let eps = if core::mem::size_of::<T>() == 4 {
        1e-6
    } else {
        1e-12
    };
    for ((&u, &p), &a) in out.u_alpha.iter().zip(prev_u).zip(&out.alpha_ref) {
        assert!(u >= lim.u_min && u <= lim.u_max, "{out:?}");
        let du = (u - p).abs().f();
        assert!(
            du <= (lim.rate * cfg.dt).f() * (1.0 + eps) + eps,
            "rate {du}"
        );
        assert!(a.f() >= g.alpha_min().f() - 1e-6 && a.f() <= g.alpha_max().f() + 1e-6);
    }
    let p = Vector3::from(out.p_ref_t);
    assert!(
        cfg.hull.plane_distance(&p).f() <= 1e-5,
        "reference outside the hull"
    );
    assert!(g.ipk(&p).is_ok());
    assert!(out.status.workspace_distance.is_finite() && out.status.saturated_by.is_finite());
}

/// With the crane in the loop: its joint-rate commands finite, within the rate limits, and
/// within one tick's acceleration of the last ones.
fn assert_crane_sane<T: Float>(out: &Outputs<T>, prev: &[T; 3], cfg: &ControllerConfig<'_, T>) {
    let Some(cl) = cfg.crane_loop else {
        assert!(out.beta_dot_cmd.iter().all(|v| *v == T::zero()));
        return;
    };
    let a = &cl.actuators;
    for (k, (v, p)) in out.beta_dot_cmd.iter().zip(prev).enumerate() {
        let (v, p) = (v.f(), p.f());
        assert!(v.is_finite(), "crane command {v}");
        assert!(
            v.abs() <= a.rate_max[k].f() * (1.0 + 1e-6),
            "crane rate {v}"
        );
        // Within the limit to the rounding of T (f32: a few ulps of the commands themselves).
        let ulps = 4.0 * T::default_epsilon().f() * (v.abs() + p.abs());
        assert!((v - p).abs() <= a.accel_max[k].f() * cfg.dt.f() * (1.0 + 1e-6) + 1e-12 + ulps);
    }
}

/// What becomes of one input channel in a hostile tick.
#[derive(Debug, Clone, Copy)]
enum Hit {
    Keep,
    Offset(f64),
    Bits(u64),
    Special(u8),
}

impl Hit {
    fn apply<T: Float>(self, sane: T) -> T {
        match self {
            Hit::Keep => sane,
            Hit::Offset(d) => sane + T::of(d),
            Hit::Bits(b) => T::from_bits64(b),
            Hit::Special(k) => T::of(
                [
                    f64::NAN,
                    f64::INFINITY,
                    f64::NEG_INFINITY,
                    f64::MIN_POSITIVE / 3.0,
                    1e300,
                    -1e300,
                ][usize::from(k % 6)],
            ),
        }
    }
}

fn hit() -> impl Strategy<Value = Hit> {
    prop_oneof![
        3 => Just(Hit::Keep),
        2 => (-1.0..1.0f64).prop_map(Hit::Offset),
        1 => any::<u64>().prop_map(Hit::Bits),
        1 => any::<u8>().prop_map(Hit::Special),
    ]
}

/// One hostile tick: a hit per channel (eta 6, nu 6, beta 3, beta_dot 3, alpha 3, target 3,
/// wire angles 2 and length 1),
/// sensor counters that may freeze, and a command that may switch.
#[derive(Debug, Clone)]
struct Hostile {
    hits: Vec<Hit>,
    mru_sequence: u32,
    encoder_sequence: u32,
    command: u8,
}

fn hostile() -> impl Strategy<Value = Hostile> {
    (
        proptest::collection::vec(hit(), 27),
        any::<u32>(),
        any::<u32>(),
        0u8..4,
    )
        .prop_map(|(hits, m, e, command)| Hostile {
            hits,
            mru_sequence: m % 4,
            encoder_sequence: e % 4,
            command,
        })
}

/// The sane inputs of tick `i` (vessel, crane parked, the plant's joints), in `T`, with the
/// target the home point's calm-water position.
fn sane<T: Float>(i: u32, alpha: &[T; 3], command: Command<f64>) -> Inputs<T> {
    let inp = inputs(f64::from(i) * DT, 0.5, alpha.map(Float::f), i, command);
    let c = |p: [f64; 3]| p.map(T::of);
    Inputs {
        eta: inp.eta.map(T::of),
        nu: inp.nu.map(T::of),
        mru_sequence: inp.mru_sequence,
        beta: c(inp.beta),
        beta_dot: c(inp.beta_dot),
        alpha: *alpha,
        encoder_sequence: inp.encoder_sequence,
        command: match command {
            Command::Off => Command::Off,
            Command::HoldHere => Command::HoldHere,
            Command::Track(p) => Command::Track(c(p)),
            Command::Follow { p_d_n, v_d_n } => Command::Follow {
                p_d_n: c(p_d_n),
                v_d_n: c(v_d_n),
            },
        },
        load: None,
    }
}

fn corrupt<T: Float>(mut inp: Inputs<T>, h: &Hostile) -> Inputs<T> {
    let hs = &h.hits;
    for (k, x) in inp.eta.iter_mut().enumerate() {
        *x = hs[k].apply(*x);
    }
    for (k, x) in inp.nu.iter_mut().enumerate() {
        *x = hs[6 + k].apply(*x);
    }
    for k in 0..3 {
        inp.beta[k] = hs[12 + k].apply(inp.beta[k]);
        inp.beta_dot[k] = hs[15 + k].apply(inp.beta_dot[k]);
        inp.alpha[k] = hs[18 + k].apply(inp.alpha[k]);
    }
    inp.load = Some(LoadInput {
        angles: [hs[24].apply(T::zero()), hs[25].apply(T::zero())],
        length: hs[26].apply(T::of(20.0)),
    });
    inp.mru_sequence = h.mru_sequence;
    inp.encoder_sequence = h.encoder_sequence;
    let target = |p: [T; 3]| [0, 1, 2].map(|k| hs[21 + k].apply(p[k]));
    inp.command = match (h.command, inp.command) {
        (0, _) => Command::Off,
        (1, _) => Command::HoldHere,
        (2, Command::Track(p)) => Command::Track(target(p)),
        (_, Command::Track(p)) => Command::Follow {
            p_d_n: target(p),
            v_d_n: target([T::zero(); 3]),
        },
        (_, c) => c,
    };
    inp
}

/// The lag plant (eq. 58) in `T`: the joints the hostile readings lie about.
fn plant_t<T: Float>(alpha: &mut [T; 3], u: &[T; 3]) {
    let mut a = alpha.map(Float::f);
    plant(&mut a, &u.map(Float::f), DT);
    *alpha = a.map(T::of);
}

/// How the controller is set up for a hostile run.
#[derive(Debug, Clone, Copy)]
enum Setup {
    /// The paper's PID alone.
    Pid,
    /// PID and the motor-model feed-forward.
    FeedForward,
    /// PID with the crane in the loop.
    CraneLoop,
    /// PID with the load-aware mode (the wire sensor gets the same treatment).
    AntiSway,
    /// Feed-forward, the crane in the loop and the load-aware mode together.
    All,
}

fn setup<T: Float>(cfg: &mut ControllerConfig<'_, T>, s: Setup) {
    match s {
        Setup::Pid => {}
        Setup::FeedForward => cfg.feedforward = true,
        Setup::CraneLoop => cfg.crane_loop = Some(CraneLoop::defaults(T::of(table4::X_D))),
        Setup::AntiSway => cfg.sway = Some(SwayDamping::default()),
        Setup::All => [Setup::FeedForward, Setup::CraneLoop, Setup::AntiSway]
            .into_iter()
            .for_each(|s| setup(cfg, s)),
    }
}

/// Settling after the way back, s: the slowest loop here (PID alone) within its bounds below.
const SETTLE: f64 = 5.0;

/// The whole controller: `seq` hostile ticks on the closed loop, then plant-consistent data
/// with a Track command. Every output is sane throughout; the controller is compensating again
/// within `way_back` s of consistent data, and stays so; and `SETTLE` s later its joints, and
/// the TCP, are where a twin controller that saw only consistent data has them (same config,
/// same sea, its own plant). Returns the largest joint difference (rad) and TCP difference (m)
/// to the twin after that.
fn hostile_then_consistent<T: Float>(cfg: ControllerConfig<'_, T>, seq: &[Hostile]) -> (f64, f64) {
    let home = Vector3::new(T::of(table4::X_D), T::zero(), T::zero());
    let alpha0: [T; 3] = cfg.geometry.ipk(&home).unwrap().into();
    let mut alpha = alpha0;
    let target = {
        let c64 = config();
        let h = Vector3::new(table4::X_D, 0.0, 0.0);
        Command::Track(tcp_in_n(&h, &parked_base(&c64, 0.0, 0.5)).into())
    };
    let mut ctl = Controller::new(cfg, alpha).unwrap();
    let (mut twin, mut alpha_twin) = (Controller::new(cfg, alpha0).unwrap(), alpha0);
    let (mut prev, mut prev_crane) = (alpha, [T::zero(); 3]);
    // One closed-loop tick on `inp(i, alpha)` with the twin beside it: sane outputs, both
    // plants advanced.
    let mut tick = |i: u32, inp: &dyn Fn(u32, &[T; 3]) -> Inputs<T>| {
        let out = ctl.step(&inp(i, &alpha));
        assert_sane(&out, &prev, &cfg);
        assert_crane_sane(&out, &prev_crane, &cfg);
        (prev, prev_crane) = (out.u_alpha, out.beta_dot_cmd);
        plant_t(&mut alpha, &out.u_alpha);
        let twin_out = twin.step(&sane(i, &alpha_twin, target));
        plant_t(&mut alpha_twin, &twin_out.u_alpha);
        (out, alpha, alpha_twin)
    };
    let mut i = 0u32;
    for h in seq {
        tick(i, &|i, a| corrupt(sane(i, a, target), h));
        i += 1;
    }
    let f = &cfg.faults;
    let way_back =
        f64::from(f.reacquire_ticks + f.recover_ticks + 5) * cfg.dt.f() + 2.0 * cfg.ramp_time.f();
    let start = i;
    let mut back = None;
    let (mut d_joint, mut d_tcp) = (0.0f64, 0.0f64);
    while f64::from(i - start) * DT < way_back + SETTLE + 1.0 {
        let (out, a, a_twin) = tick(i, &|i, a| sane(i, a, target));
        i += 1;
        let since = f64::from(i - start) * DT;
        match (back, out.status.mode) {
            (None, Mode::Compensating) => back = Some(since),
            (Some(_), m) => {
                assert_eq!(m, Mode::Compensating, "left compensation: {:?}", out.status)
            }
            _ => {}
        }
        if since > way_back + SETTLE {
            let a64 = |a: [T; 3]| Vector3::from(a.map(Float::f));
            d_joint = d_joint.max((a64(a) - a64(a_twin)).amax());
            let g = config().geometry;
            let (p, p_twin) = (g.fpk(&a64(a)).unwrap(), g.fpk(&a64(a_twin)).unwrap());
            d_tcp = d_tcp.max((p - p_twin).norm());
        }
    }
    let back = back.unwrap_or(f64::INFINITY);
    assert!(
        back <= way_back,
        "compensating only after {back} s (bound {way_back} s)"
    );
    (d_joint, d_tcp)
}

/// Joint and TCP bounds to the twin after the way back and `SETTLE`: 1 mrad and 3 mm in f64;
/// f32's rounding of the angles (1e-7 rad relative) and its hull keep it to the same.
const JOINT_TO_TWIN: f64 = 1e-3;
const TCP_TO_TWIN: f64 = 3e-3;

fn whole_controller<T: Float>(
    cfg: ControllerConfig<'_, T>,
    s: Setup,
    seq: &[Hostile],
) -> Result<(), TestCaseError> {
    let mut cfg = cfg;
    setup(&mut cfg, s);
    let (d_joint, d_tcp) = hostile_then_consistent(cfg, seq);
    if std::env::var_os("TAC_TWIN_LOG").is_some() {
        eprintln!("twin {s:?} {d_joint:.3e} {d_tcp:.3e}");
    }
    prop_assert!(
        d_joint <= JOINT_TO_TWIN && d_tcp <= TCP_TO_TWIN,
        "{s:?}: joints {d_joint:.2e} rad, TCP {d_tcp:.2e} m from the twin's"
    );
    Ok(())
}

fn f32_config() -> ControllerConfig<'static, f32> {
    ControllerConfig::<f32>::table4(DT as f32, table4::hull_f32())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(100))]

    // Per configuration and float type, 100 runs x 1000 ticks = 10^5 hostile ticks (any bit
    // pattern in every input, frozen counters, command switches), then consistent data:
    // always sane outputs, back to compensating within (reacquire + recover) ticks + two blends
    // (the recovery blend and the engage blend of a command switch), and on the twin's
    // joints and TCP after settling.

    #[test]
    fn whole_controller_pid_f64(seq in proptest::collection::vec(hostile(), 1000)) {
        whole_controller(config(), Setup::Pid, &seq)?;
    }

    #[test]
    fn whole_controller_feedforward_f64(seq in proptest::collection::vec(hostile(), 1000)) {
        whole_controller(config(), Setup::FeedForward, &seq)?;
    }

    #[test]
    fn whole_controller_crane_loop_f64(seq in proptest::collection::vec(hostile(), 1000)) {
        whole_controller(config(), Setup::CraneLoop, &seq)?;
    }

    #[test]
    fn whole_controller_anti_sway_f64(seq in proptest::collection::vec(hostile(), 1000)) {
        whole_controller(config(), Setup::AntiSway, &seq)?;
    }

    #[test]
    fn whole_controller_all_f64(seq in proptest::collection::vec(hostile(), 1000)) {
        whole_controller(config(), Setup::All, &seq)?;
    }

    #[test]
    fn whole_controller_all_f32(seq in proptest::collection::vec(hostile(), 1000)) {
        whole_controller(f32_config(), Setup::All, &seq)?;
    }

    #[test]
    fn whole_controller_pid_f32(seq in proptest::collection::vec(hostile(), 1000)) {
        whole_controller(f32_config(), Setup::Pid, &seq)?;
    }

    #[test]
    fn whole_controller_feedforward_f32(seq in proptest::collection::vec(hostile(), 1000)) {
        whole_controller(f32_config(), Setup::FeedForward, &seq)?;
    }

    #[test]
    fn whole_controller_crane_loop_f32(seq in proptest::collection::vec(hostile(), 1000)) {
        whole_controller(f32_config(), Setup::CraneLoop, &seq)?;
    }

    #[test]
    fn whole_controller_anti_sway_f32(seq in proptest::collection::vec(hostile(), 1000)) {
        whole_controller(f32_config(), Setup::AntiSway, &seq)?;
    }
}

/// Faults: a NaN burst, a stale motion sensor and a jump in alpha each put the controller in a
/// hold with finite, limited outputs; it recovers and compensates again when data are good.
#[test]
fn faults_hold_and_recover() {
    let cfg = config();
    let home = Vector3::new(table4::X_D, 0.0, 0.0);
    let mut alpha: [f64; 3] = cfg.geometry.ipk(&home).unwrap().into();
    let mut ctl = Controller::new(cfg, alpha).unwrap();
    let mut prev = ctl
        .step(&inputs(0.0, 0.5, alpha, 0, Command::HoldHere))
        .u_alpha;
    let mut seq = 1u32;
    let mut modes = Vec::new();
    for i in 1..30_000u32 {
        let t = f64::from(i) * DT;
        let mut inp = inputs(t, 0.5, alpha, seq, Command::HoldHere);
        match i {
            5_000..5_100 => inp.eta[2] = f64::NAN,  // NaN burst
            10_000..10_200 => inp.mru_sequence = 7, // stale motion sensor
            15_000 => inp.alpha[1] += 0.3,          // encoder glitch
            20_000..20_050 => inp.nu[3] = f64::INFINITY,
            _ => {}
        }
        if !(10_000..10_200).contains(&i) {
            seq = seq.wrapping_add(1);
        }
        let out = ctl.step(&inp);
        assert_sane(&out, &prev, &cfg);
        prev = out.u_alpha;
        plant(&mut alpha, &out.u_alpha, DT);
        if modes.last() != Some(&out.status.mode) {
            modes.push(out.status.mode);
        }
        if (5_000..5_100).contains(&i) {
            assert!(out.status.faults.intersects(Faults::MRU_NON_FINITE));
            assert_eq!(out.status.mode, Mode::FaultHold);
        }
        if i == 10_199 {
            assert!(out.status.faults.intersects(Faults::MRU_STALE));
        }
        if i == 15_000 {
            assert!(out.status.faults.intersects(Faults::ALPHA_JUMP));
        }
    }
    assert_eq!(ctl.mode(), Mode::Compensating, "modes {modes:?}");
    assert!(
        modes.iter().filter(|m| **m == Mode::FaultHold).count() >= 3,
        "{modes:?}"
    );
    assert!(modes.contains(&Mode::Recovering));
}
