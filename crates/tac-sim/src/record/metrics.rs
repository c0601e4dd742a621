//! The metrics of eq. (61) and the rest, accumulated every tick from `settle` on.

use super::stats::{Accumulator, Stat};
use crate::tick::Tick;
use serde::{Deserialize, Serialize};
use tac_control::Mode;
use tac_sea::RaoNotice;

/// Error statistics per axis of {n} and of the norm (eq. 61), m.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ErrorStats {
    /// North component.
    pub x: Stat,
    /// East component.
    pub y: Stat,
    /// Down component.
    pub z: Stat,
    /// Norm: e_c or e_s of eq. (61).
    pub norm: Stat,
}

/// What one run measured (from `settle` on).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Metrics {
    /// Scenario name.
    pub name: String,
    /// H_s, m; T_p, s; relative wave heading, degrees; seed.
    pub hs: f64,
    /// Peak period, s.
    pub tp: f64,
    /// Wave direction relative to the vessel, degrees (180 head sea).
    pub relative_heading_deg: f64,
    /// Seed.
    pub seed: u64,
    /// Simulated time evaluated, s.
    pub evaluated: f64,
    /// Control ticks evaluated.
    pub ticks: u64,
    /// Compensated error p_d^n - p_c^n.
    pub e_c: ErrorStats,
    /// Uncompensated error p_d^n - p_s^n.
    pub e_s: ErrorStats,
    /// 100 (1 - rms e_c / rms e_s), percent.
    pub reduction_percent: f64,
    /// Smallest distance of the unsaturated reference inside the hull, m (negative: it
    /// was outside by that much).
    pub min_margin: f64,
    /// Time the reference was moved back into the workspace, s.
    pub saturated_time: f64,
    /// The same as a fraction of `evaluated`.
    pub saturated_fraction: f64,
    /// Time some motor command was clipped by the command limits, s.
    pub clipped_time: f64,
    /// Time the controller flagged a sensor fault, s.
    pub fault_time: f64,
    /// Time outside compensation (engaging, fault hold, recovering), s.
    pub not_compensating_time: f64,
    /// Ticks whose command or reference was not finite (must be 0).
    pub non_finite_commands: u64,
    /// Ticks whose reference lay outside the hull or whose command left the joint range (must
    /// be 0).
    pub unreachable_commands: u64,
    /// Time the controller claimed to compensate (mode compensating, no `TRACKING` flag)
    /// while a joint had been off its reference for longer than the tracking supervision's
    /// `following_time`, judged here on the true joint angles (must be 0: compensation that is
    /// not happening must not be reported as compensation), s.
    pub untracked_time: f64,
    /// Vessel motion (true, at the origin of {b}): heave RMS m, roll and pitch RMS degrees.
    pub heave_rms: f64,
    /// Roll RMS, degrees.
    pub roll_rms_deg: f64,
    /// Pitch RMS, degrees.
    pub pitch_rms_deg: f64,
    /// The crane's share, when it is in the loop.
    pub crane: CraneMetrics,
    /// The hanging load, when there is one.
    pub load: LoadMetrics,
    /// Where the wave components went beyond the RAO table's data, and the policy that
    /// applied (`vessel.rao_extrapolation`); absent when they did not.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rao_notice: Option<RaoNotice>,
}

/// What the hanging load did (zeros without one).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct LoadMetrics {
    /// Whether a load hung from the TCP.
    pub present: bool,
    /// The load's position against where it should hang (straight below the target by the
    /// wire length), per axis of {n} and in norm, m.
    pub error: ErrorStats,
    /// The wire's angle from the vertical, degrees.
    pub sway_deg: Stat,
    /// The anti-sway offset of the TCP target (horizontal, m): what of the TAC's stroke
    /// anti-sway took.
    pub offset: Stat,
}

/// What the crane did in the loop (zeros when it is parked or on a prescribed path).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, Default)]
pub struct CraneMetrics {
    /// Whether the crane was in the loop.
    pub in_loop: bool,
    /// Largest |joint rate| over its limit, per joint (slew, luff, jib): 1 is at the limit.
    pub rate_use: [f64; 3],
    /// RMS joint rate over its limit, per joint.
    pub rate_use_rms: [f64; 3],
    /// Largest |joint acceleration| over its limit, per joint.
    pub accel_use: [f64; 3],
    /// Time the rate or acceleration limits cut the crane's wanted command, s.
    pub limited_time: f64,
    /// Ticks where a joint's rate or acceleration exceeded its limit (must be 0).
    pub over_limit: u64,
}

/// The controller's tracking-supervision bound (tac-control's `FaultLimits`
/// `max_following_error`, `following_time`, and its motor model's T_DC), by which
/// [`Metrics::untracked_time`] judges its claim to compensate.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FollowingBound {
    /// Error allowed beyond the lag, rad.
    pub max_error: f64,
    /// The motor model's time constant: the lag T_DC |alpha_dot_ref| is allowed too, s.
    pub t_dc: f64,
    /// Ticks beyond the bound that make a joint off its reference.
    pub ticks: u64,
}

/// The labels of a run's metrics: the scenario's name, sea, heading and seed.
#[derive(Debug, Clone, PartialEq)]
pub struct RunLabel {
    /// Scenario name.
    pub name: String,
    /// H_s, m.
    pub hs: f64,
    /// T_p, s.
    pub tp: f64,
    /// Wave direction relative to the vessel, degrees.
    pub relative_heading_deg: f64,
    /// Seed.
    pub seed: u64,
    /// Where the wave components went beyond the RAO table's data (and the policy that
    /// applied): none when they did not, or the motion was recorded.
    pub rao_notice: Option<RaoNotice>,
}

/// Accumulates the metrics tick by tick (constant memory).
#[derive(Debug, Clone)]
pub struct MetricsRecorder {
    label: RunLabel,
    dt: f64,
    settle_tick: u64,
    e_c: [Accumulator; 4],
    e_s: [Accumulator; 4],
    heave: f64,
    roll: f64,
    pitch: f64,
    saturated: u64,
    clipped: u64,
    faulted: u64,
    not_compensating: u64,
    non_finite: u64,
    unreachable: u64,
    following: FollowingBound,
    /// Per joint, consecutive ticks beyond the following bound.
    off_reference: [u64; 3],
    untracked: u64,
    min_margin: f64,
    /// The crane's rate and acceleration limits (rad/s, rad/s^2) when it is in the loop.
    crane_limits: Option<([f64; 3], [f64; 3])>,
    crane: CraneMetrics,
    crane_rate_sq: [f64; 3],
    crane_limited: u64,
    load: Option<LoadAccumulators>,
}

/// Accumulators of the load's metrics.
#[derive(Debug, Clone, Default)]
struct LoadAccumulators {
    error: [Accumulator; 4],
    sway_deg: Accumulator,
    offset: Accumulator,
}

impl MetricsRecorder {
    /// Metrics of ticks `settle_tick` on, at the control period `dt` (s); `crane_limits` the
    /// crane's rate and acceleration limits (rad/s, rad/s^2) when it is in the loop;
    /// `following` the controller's tracking-supervision bound.
    pub fn new(
        label: RunLabel,
        dt: f64,
        settle_tick: u64,
        crane_limits: Option<([f64; 3], [f64; 3])>,
        following: FollowingBound,
    ) -> Self {
        Self {
            label,
            dt,
            settle_tick,
            e_c: Default::default(),
            e_s: Default::default(),
            heave: 0.0,
            roll: 0.0,
            pitch: 0.0,
            saturated: 0,
            clipped: 0,
            faulted: 0,
            not_compensating: 0,
            non_finite: 0,
            unreachable: 0,
            following,
            off_reference: [0; 3],
            untracked: 0,
            min_margin: f64::INFINITY,
            crane_limits,
            crane: CraneMetrics {
                in_loop: crane_limits.is_some(),
                ..CraneMetrics::default()
            },
            crane_rate_sq: [0.0; 3],
            crane_limited: 0,
            load: None,
        }
    }

    /// Takes one tick into account (ticks before `settle_tick` are ignored).
    pub fn record(&mut self, k: &Tick) {
        let fb = self.following;
        let mut off = false;
        for (j, n) in self.off_reference.iter_mut().enumerate() {
            let bound = fb.max_error + fb.t_dc * k.alpha_dot_ref[j].abs();
            let within = (k.alpha_ref[j] - k.alpha[j]).abs() <= bound;
            *n = if within { 0 } else { *n + 1 };
            off |= *n > fb.ticks;
        }
        if k.k < self.settle_tick {
            return;
        }
        let st = &k.status;
        let claimed =
            st.mode == Mode::Compensating && !st.faults.contains(tac_control::Faults::TRACKING);
        self.untracked += u64::from(claimed && off);
        for i in 0..3 {
            self.e_c[i].add(k.e_c_n[i]);
            self.e_s[i].add(k.e_s_n[i]);
        }
        self.e_c[3].add(k.e_c);
        self.e_s[3].add(k.e_s);
        self.heave += k.eta[2] * k.eta[2];
        self.roll += k.eta[3] * k.eta[3];
        self.pitch += k.eta[4] * k.eta[4];
        self.saturated += u64::from(k.saturated());
        self.clipped += u64::from(st.command_clipped.iter().any(|&c| c != 0.0));
        self.faulted += u64::from(st.faults.blocks_compensation());
        self.not_compensating += u64::from(st.mode != Mode::Compensating);
        self.non_finite += u64::from(!k.finite);
        self.unreachable += u64::from(!k.reachable);
        if st.workspace_distance.is_finite() {
            self.min_margin = self.min_margin.min(-st.workspace_distance);
        }
        if let Some(l) = &k.load {
            let acc = self.load.get_or_insert_with(LoadAccumulators::default);
            for i in 0..3 {
                acc.error[i].add(l.error_n[i]);
            }
            let e = l.error_n;
            acc.error[3].add((e[0] * e[0] + e[1] * e[1] + e[2] * e[2]).sqrt());
            acc.sway_deg.add(l.sway.to_degrees());
            let d = st.sway_offset;
            acc.offset.add(d[0].hypot(d[1]));
        }
        if let Some((rate, accel)) = self.crane_limits {
            let c = &mut self.crane;
            let mut over = false;
            for j in 0..3 {
                let (r, a) = (
                    k.beta_dot[j].abs() / rate[j],
                    k.beta_ddot[j].abs() / accel[j],
                );
                c.rate_use[j] = c.rate_use[j].max(r);
                c.accel_use[j] = c.accel_use[j].max(a);
                self.crane_rate_sq[j] += r * r;
                over |= r > 1.0 + 1e-9 || a > 1.0 + 1e-6;
            }
            c.over_limit += u64::from(over);
            self.crane_limited += u64::from(st.crane.limited);
        }
    }

    /// The metrics of the ticks recorded.
    pub fn finish(&self) -> Metrics {
        let n = self.e_c[3].count();
        let time = |c: u64| c as f64 * self.dt;
        let rms = |s: f64| if n > 0 { (s / n as f64).sqrt() } else { 0.0 };
        let stats = |a: &[Accumulator; 4]| ErrorStats {
            x: a[0].stat(),
            y: a[1].stat(),
            z: a[2].stat(),
            norm: a[3].stat(),
        };
        let (e_c, e_s) = (stats(&self.e_c), stats(&self.e_s));
        let zero = Accumulator::default().stat();
        let l = &self.label;
        Metrics {
            name: l.name.clone(),
            hs: l.hs,
            tp: l.tp,
            relative_heading_deg: l.relative_heading_deg,
            seed: l.seed,
            evaluated: time(n),
            ticks: n,
            reduction_percent: if e_s.norm.rms > 0.0 {
                100.0 * (1.0 - e_c.norm.rms / e_s.norm.rms)
            } else {
                0.0
            },
            e_c,
            e_s,
            min_margin: if self.min_margin.is_finite() {
                self.min_margin
            } else {
                0.0
            },
            saturated_time: time(self.saturated),
            saturated_fraction: if n > 0 {
                self.saturated as f64 / n as f64
            } else {
                0.0
            },
            clipped_time: time(self.clipped),
            fault_time: time(self.faulted),
            not_compensating_time: time(self.not_compensating),
            non_finite_commands: self.non_finite,
            unreachable_commands: self.unreachable,
            untracked_time: time(self.untracked),
            heave_rms: rms(self.heave),
            roll_rms_deg: rms(self.roll).to_degrees(),
            pitch_rms_deg: rms(self.pitch).to_degrees(),
            load: LoadMetrics {
                present: self.load.is_some(),
                error: self
                    .load
                    .as_ref()
                    .map_or(stats(&Default::default()), |l| stats(&l.error)),
                sway_deg: self.load.as_ref().map_or(zero, |l| l.sway_deg.stat()),
                offset: self.load.as_ref().map_or(zero, |l| l.offset.stat()),
            },
            crane: CraneMetrics {
                rate_use_rms: self.crane_rate_sq.map(rms),
                limited_time: time(self.crane_limited),
                ..self.crane
            },
            rao_notice: l.rao_notice.clone(),
        }
    }
}
