//! Encoder faults and the way back: glitches, slips, garbage and a stuck encoder, each on the
//! closed loop (lag plant, eq. 58) compensating the vessel's motion.
//!
//! Regression for issue 13: two accepted glitch readings (+0.04, +0.08 rad) made every correct
//! reading after them a "jump" from the last accepted one, and the controller stayed in fault
//! hold for good.

use crate::common;

use common::*;
use nalgebra::Vector3;
use proptest::prelude::*;
use tac_control::*;
use tac_kinematics::workspace::table4;

const AMP: f64 = 0.5;

/// The closed loop, compensating toward the home point's calm-water position.
struct Loop {
    cfg: ControllerConfig<'static, f64>,
    ctl: Controller<'static, f64>,
    alpha: [f64; 3],
    target: Vector3<f64>,
    tick: u32,
    /// What the encoders read at the last tick.
    last_reading: [f64; 3],
}

impl Loop {
    /// Engaged and compensating after 4 s.
    fn compensating() -> Self {
        let cfg = config();
        let home = Vector3::new(table4::X_D, 0.0, 0.0);
        let alpha: [f64; 3] = cfg.geometry.ipk(&home).unwrap().into();
        let target = tcp_in_n(&home, &parked_base(&cfg, 0.0, AMP));
        let mut l = Self {
            cfg,
            ctl: Controller::new(cfg, alpha).unwrap(),
            alpha,
            target,
            tick: 0,
            last_reading: alpha,
        };
        l.run(4.0, |_, _| {});
        assert_eq!(l.ctl.mode(), Mode::Compensating);
        l
    }

    fn t(&self) -> f64 {
        f64::from(self.tick) * DT
    }

    /// One tick; `corrupt` may change what the encoders read (true angles in, reading out).
    fn step(&mut self, corrupt: impl FnOnce(u32, &mut [f64; 3])) -> Outputs<f64> {
        let mut reading = self.alpha;
        corrupt(self.tick, &mut reading);
        self.last_reading = reading;
        let inp = inputs(
            self.t(),
            AMP,
            reading,
            self.tick,
            Command::Track(self.target.into()),
        );
        let prev = self.ctl.state().last_command();
        let out = self.ctl.step(&inp);
        let lim = &self.cfg.limits;
        for (u, p) in out.u_alpha.iter().zip(&prev) {
            assert!(
                (u - p).abs() <= lim.rate * DT * (1.0 + 1e-9),
                "rate {}",
                u - p
            );
            assert!((lim.u_min..=lim.u_max).contains(u));
        }
        plant(&mut self.alpha, &out.u_alpha, DT);
        self.tick += 1;
        out
    }

    /// `seconds` of ticks with the same corruption rule.
    fn run(&mut self, seconds: f64, mut corrupt: impl FnMut(u32, &mut [f64; 3])) -> Vec<Mode> {
        let mut modes = Vec::new();
        for _ in 0..(seconds / DT).round() as u32 {
            let out = self.step(&mut corrupt);
            if modes.last() != Some(&out.status.mode) {
                modes.push(out.status.mode);
            }
        }
        modes
    }

    /// Ticks until the controller is compensating again with good data; panics after `limit` s.
    fn ticks_to_compensating(&mut self, limit: f64) -> u32 {
        let start = self.tick;
        while self.ctl.mode() != Mode::Compensating {
            let out = self.step(|_, _| {});
            assert!(
                self.t() - f64::from(start) * DT < limit,
                "still {:?} with {:?} after {limit} s of good data",
                out.status.mode,
                out.status.faults
            );
        }
        self.tick - start
    }

    fn tcp_error(&self) -> f64 {
        tcp_error_n(&self.cfg, self.t(), AMP, &self.alpha, &self.target)
    }

    /// Runs `seconds` more of good data and checks that the TCP error is that of a loop that
    /// never saw a fault, to 0.1 mm.
    fn converges_to_the_unfaulted_loop(&mut self, seconds: f64) {
        self.run(seconds, |_, _| {});
        assert_eq!(self.ctl.mode(), Mode::Compensating);
        let mut twin = Loop::compensating();
        let ticks = self.tick - twin.tick;
        twin.run(f64::from(ticks) * DT, |_, _| {});
        assert_eq!(twin.tick, self.tick);
        let (e, e0) = (self.tcp_error(), twin.tcp_error());
        assert!((e - e0).abs() < 1e-4, "TCP error {e} m, unfaulted {e0} m");
    }
}

/// The bound on the way back, in s, for the defaults: re-acquisition (a few ticks, or
/// `reacquire_ticks` for a slip), `recover_ticks` of good data, then the `ramp_time` blend.
fn way_back_s(cfg: &ControllerConfig<'static, f64>) -> f64 {
    let f = &cfg.faults;
    f64::from(f.reacquire_ticks + f.recover_ticks + 5) * cfg.dt + cfg.ramp_time
}

#[test]
fn two_accepted_glitch_readings_do_not_latch_the_hold() {
    let mut l = Loop::compensating();
    let start = l.tick;
    let out = l.step(|_, a| a[0] += 0.04);
    assert!(
        out.status.faults.contains(Faults::ALPHA_JUMP),
        "0.04 rad in 1 ms is a jump"
    );
    l.step(|_, a| a[0] += 0.08);
    let back = l.ticks_to_compensating(way_back_s(&l.cfg));
    println!("back to compensating {back} ticks after the glitch ended");
    assert!(l.tick > start);
    l.converges_to_the_unfaulted_loop(5.0);
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]

    /// A one-tick glitch of any size (or NaN, inf) on any one joint: compensation resumes.
    #[test]
    fn one_tick_glitch_of_any_size(
        joint in 0usize..3,
        bits in any::<u64>(),
        small in -1.0..1.0f64,
        use_bits in any::<bool>(),
    ) {
        let mut l = Loop::compensating();
        let glitch = if use_bits { f64::from_bits(bits) } else { small };
        // The reading's step from the last one: the glitch and the joint's own motion in a
        // tick (regression: the bound left the latter out, and 0.01518 rad against a joint
        // moving back 0.0002 rad was, rightly, not a jump).
        let step = l.alpha[joint] + glitch - l.last_reading[joint];
        let out = l.step(|_, a| a[joint] = if use_bits { glitch } else { a[joint] + glitch });
        let bad = out.status.faults.intersects(Faults::ENCODER);
        let reach = l.cfg.faults.alpha_tolerance + l.cfg.faults.max_joint_rate * DT;
        prop_assert!(bad || use_bits || step.abs() <= reach * (1.0 + 1e-12), "step {step} rad");
        l.ticks_to_compensating(way_back_s(&l.cfg));
        l.converges_to_the_unfaulted_loop(5.0);
    }
}

/// An encoder that slips by 0.1 rad for good (a re-zero within the model tolerance) is
/// re-acquired where it reads; the joint then sits 0.1 rad off, which no sensor here can see,
/// and compensation goes on.
#[test]
fn slip_of_a_tenth_of_a_radian_is_reacquired() {
    let mut l = Loop::compensating();
    let out = l.step(|_, a| a[1] += 0.1);
    assert!(out.status.faults.contains(Faults::ALPHA_JUMP));
    let start = l.tick;
    let mut modes = Vec::new();
    while l.ctl.mode() != Mode::Compensating || modes.is_empty() {
        let out = l.step(|_, a| a[1] += 0.1);
        modes.push(out.status.mode);
        assert!(
            f64::from(l.tick - start) * DT < way_back_s(&l.cfg),
            "{:?}",
            out.status
        );
    }
    println!(
        "slip re-acquired, compensating after {} ticks",
        l.tick - start
    );
    l.run(3.0, |_, a| a[1] += 0.1);
    assert_eq!(l.ctl.mode(), Mode::Compensating);
}

/// 10^5 ticks (100 s) of garbage on every encoder: held, then compensating again.
#[test]
fn long_garbage_burst_then_compensation() {
    let mut l = Loop::compensating();
    let mut x = 0x9e37_79b9_7f4a_7c15u64;
    let modes = l.run(100.0, |_, a| {
        for v in a.iter_mut() {
            // xorshift64: any bit pattern.
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            *v = f64::from_bits(x);
        }
    });
    assert!(modes.contains(&Mode::FaultHold), "{modes:?}");
    let back = l.ticks_to_compensating(way_back_s(&l.cfg));
    println!("after 1e5 ticks of garbage: compensating in {back} ticks");
    l.converges_to_the_unfaulted_loop(5.0);
}

/// A stuck encoder (the value freezes, the counter runs): the model of the commanded motion
/// leaves it behind, `ENCODER_TRACKING` holds the joints, and compensation resumes by itself
/// when the encoder reads true again.
#[test]
fn stuck_encoder_is_caught_and_released() {
    let mut l = Loop::compensating();
    let stuck = l.alpha[2];
    let mut first = None;
    for _ in 0..3000 {
        let out = l.step(|_, a| a[2] = stuck);
        if first.is_none() && out.status.faults.contains(Faults::ENCODER_TRACKING) {
            first = Some(l.tick);
        }
    }
    assert!(
        first.is_some(),
        "a stuck encoder under compensation must be caught"
    );
    assert_eq!(l.ctl.mode(), Mode::FaultHold);
    let back = l.ticks_to_compensating(way_back_s(&l.cfg));
    println!("stuck encoder caught; compensating {back} ticks after it reads true");
}

/// An encoder off by more than the model tolerance stays refused (where the joint is cannot
/// be known from it) until it reads true again, e.g. once re-zeroed; then compensation resumes
/// by itself.
#[test]
fn large_slip_holds_until_the_encoder_reads_true() {
    let mut l = Loop::compensating();
    let modes = l.run(5.0, |_, a| a[0] -= 0.5);
    assert_eq!(l.ctl.mode(), Mode::FaultHold, "{modes:?}");
    let back = l.ticks_to_compensating(way_back_s(&l.cfg));
    println!("0.5 rad slip: held; compensating {back} ticks after the encoder reads true");
}
