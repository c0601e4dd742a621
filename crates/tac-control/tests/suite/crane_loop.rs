//! The crane in the loop: the home point's Jacobian against finite differences of the crane's
//! forward kinematics, the limiter's guarantees under random commands, a still TCP in calm
//! water, and the crane stopping within its limits when the data fail.

use crate::common;

use common::*;
use nalgebra::{Matrix3, Vector3};
use proptest::prelude::*;
use tac_control::*;
use tac_kinematics::crane::ElbowCrane;
use tac_kinematics::workspace::table4;

fn actuators() -> CraneActuators<f64> {
    CraneLoop::defaults(table4::X_D).actuators
}

fn config_in_loop() -> ControllerConfig<'static, f64> {
    let mut cfg = config();
    cfg.crane_loop = Some(CraneLoop::defaults(table4::X_D));
    cfg
}

/// The home point o_t^b + R_t^b p_h^t of the crane at beta, m in {b}.
fn home_point(crane: &ElbowCrane<f64>, beta: &Vector3<f64>) -> Vector3<f64> {
    let t = crane.forward(beta).unwrap();
    t.o + t.r * Vector3::new(table4::X_D, 0.0, 0.0)
}

proptest! {
    /// J_h = J_v - S(R p_h) J_w equals the finite-difference Jacobian of the home point.
    #[test]
    fn home_point_jacobian_matches_finite_differences(
        b0 in -3.0..3.0f64, b1 in -1.4..-0.1f64, b2 in -2.8..-0.2f64,
    ) {
        let crane = ElbowCrane::<f64>::table4();
        let beta = Vector3::new(b0, b1, b2);
        let (t, jac) = crane.forward_and_jacobian(&beta).unwrap();
        let j_h = home_point_jacobian(&jac, &(t.r * Vector3::new(table4::X_D, 0.0, 0.0)));
        let h = 1e-6;
        let mut fd = Matrix3::zeros();
        for k in 0..3 {
            let mut d = Vector3::zeros();
            d[k] = h;
            let col = (home_point(&crane, &(beta + d)) - home_point(&crane, &(beta - d))) / (2.0 * h);
            fd.set_column(k, &col);
        }
        prop_assert!((j_h - fd).amax() < 1e-6, "{j_h} vs {fd}");
    }

    /// Whatever is wanted, the limited command keeps the rate limits, moves at most
    /// accel_max dt from the last one, never heads into a joint limit faster than it can stop,
    /// and is the wanted one whenever that is within every limit.
    #[test]
    fn the_limiter_keeps_every_limit(
        frac in proptest::collection::vec(-1.0..1.0f64, 3),
        wanted in proptest::collection::vec(prop_oneof![-1e3..1e3f64, -0.3..0.3f64], 3),
        at in proptest::collection::vec(0.0..1.0f64, 3),
        dt in 1e-4..0.05f64,
    ) {
        let act = actuators();
        let prev = Vector3::from_fn(|k, _| frac[k] * act.rate_max[k]);
        let beta = Vector3::from_fn(|k, _| act.beta_min[k] + at[k] * (act.beta_max[k] - act.beta_min[k]));
        let w = Vector3::from_fn(|k, _| wanted[k]);
        let (out, cut) = limit(&act, &beta, &prev, &w, dt);
        let mut inside = true;
        for k in 0..3 {
            let (r, a) = (act.rate_max[k], act.accel_max[k]);
            prop_assert!(out[k].abs() <= r * (1.0 + 1e-12), "rate {k}: {}", out[k]);
            prop_assert!((out[k] - prev[k]).abs() <= a * dt * (1.0 + 1e-9) + 1e-15, "accel {k}");
            let up = (2.0 * a * (act.beta_max[k] - beta[k]).max(0.0)).sqrt();
            let down = (2.0 * a * (beta[k] - act.beta_min[k]).max(0.0)).sqrt();
            // Heading into a limit: no faster than the braking bound, or slowing towards it.
            prop_assert!(out[k] <= up.max(prev[k]) + 1e-12 && out[k] >= (-down).min(prev[k]) - 1e-12);
            inside &= w[k].abs() <= r && w[k] <= up && w[k] >= -down && (w[k] - prev[k]).abs() <= a * dt;
        }
        if inside {
            prop_assert!(!cut && (out - w).amax() < 1e-15);
        }
    }
}

/// The closed loop with the crane in it: the lag plant for the TAC, the crane's joints
/// integrating their rate commands, the vessel moving with amplitude `amp`.
struct Rig {
    cfg: ControllerConfig<'static, f64>,
    ctl: Controller<'static, f64>,
    alpha: [f64; 3],
    beta: Vector3<f64>,
    target: Vector3<f64>,
    amp: f64,
}

impl Rig {
    fn new(amp: f64) -> Self {
        let cfg = config_in_loop();
        let home = Vector3::new(table4::X_D, 0.0, 0.0);
        let alpha: [f64; 3] = cfg.geometry.ipk(&home).unwrap().into();
        Self {
            ctl: Controller::new(cfg, alpha).unwrap(),
            target: tcp_in_n(&home, &parked_base(&cfg, 0.0, amp)),
            beta: ElbowCrane::<f64>::eq60_pose(),
            cfg,
            alpha,
            amp,
        }
    }

    /// Tick `i`; `change` may spoil the inputs.
    fn step(&mut self, i: u32, change: impl FnOnce(&mut Inputs<f64>)) -> Outputs<f64> {
        let t = f64::from(i) * DT;
        let mut inp = inputs(
            t,
            self.amp,
            self.alpha,
            i,
            Command::Track(self.target.into()),
        );
        inp.beta = self.beta.into();
        change(&mut inp);
        let out = self.ctl.step(&inp);
        self.beta += Vector3::from(out.beta_dot_cmd) * DT;
        plant(&mut self.alpha, &out.u_alpha, DT);
        out
    }
}

/// Calm water: the crane does not move and the TCP stays where it is to 1e-9 m.
#[test]
fn calm_water_holds_the_tcp_still() {
    let mut rig = Rig::new(0.0);
    let cfg = rig.cfg;
    // The vessel is still at the origin of {n} ({b} = {n} rotated by the mean yaw): the TCP in
    // {n} is R_b^n T_t^b(beta) p_c^t.
    let b = parked_base(&cfg, 0.0, 0.0);
    let r_b_n = b.r_t_n
        * cfg
            .crane
            .forward(&ElbowCrane::eq60_pose())
            .unwrap()
            .r
            .transpose();
    let mut worst = 0.0f64;
    for i in 0..10_000u32 {
        rig.step(i, |_| {});
        let t = cfg.crane.forward(&rig.beta).unwrap();
        let p_b = t.apply(&cfg.geometry.fpk(&Vector3::from(rig.alpha)).unwrap());
        worst = worst.max((r_b_n * p_b - rig.target).norm());
    }
    assert_eq!(rig.ctl.mode(), Mode::Compensating);
    assert!(worst < 1e-9, "TCP moved {worst} m");
}

/// Vessel data lost while the crane shares the compensation: its command decelerates to rest
/// within the acceleration limit, and the TAC holds as it does alone.
#[test]
fn the_crane_stops_within_its_limits_when_the_data_fail() {
    let mut rig = Rig::new(2.0);
    let act = actuators();
    let mut prev = [0.0; 3];
    let mut moving = false;
    for i in 0..12_000u32 {
        let out = rig.step(i, |inp| {
            if i >= 8_000 {
                inp.eta[2] = f64::NAN;
            }
        });
        for (k, (v, p)) in out.beta_dot_cmd.iter().zip(&prev).enumerate() {
            assert!((v - p).abs() <= act.accel_max[k] * DT * (1.0 + 1e-9));
            assert!(v.abs() <= act.rate_max[k] * (1.0 + 1e-12));
        }
        if i == 7_999 {
            moving = out.status.crane.active && out.beta_dot_cmd.iter().any(|v| v.abs() > 1e-4);
        }
        if i >= 8_000 {
            assert!(!out.status.crane.active);
            assert_eq!(out.status.mode, Mode::FaultHold);
        }
        prev = out.beta_dot_cmd;
    }
    assert!(moving, "the crane shared the compensation before the fault");
    assert!(
        prev.iter().all(|v| *v == 0.0),
        "at rest after the fault: {prev:?}"
    );
}
