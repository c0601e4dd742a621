//! What a run keeps of its ticks: the metrics of eq. (61) and the rest (from `settle` on),
//! accumulated every tick, and the time series at their output rate. Both are fed the same
//! [`Tick`]s, separately, so a caller stepping the loop itself can keep either.

use crate::scenario::Scenario;
use crate::simulation::{LoadTick, Tick};
use crate::stats::{Accumulator, Stat};
use crate::validate::ScenarioError;
use serde::{Deserialize, Serialize};
use tac_control::Mode;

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
        }
    }
}

/// The recorded time series (SI; one row per output sample). [`crate::SERIES`] describes each
/// field: name, unit, frame.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Series {
    /// Time, s.
    pub t: Vec<f64>,
    /// True vessel eta, m and rad.
    pub eta: Vec<[f64; 6]>,
    /// TCP reference p_ref^t, m.
    pub p_ref_t: Vec<[f64; 3]>,
    /// TCP p_c^t (FPK of the joint angles), m.
    pub p_c_t: Vec<[f64; 3]>,
    /// TCP p_c^n, m.
    pub p_c_n: Vec<[f64; 3]>,
    /// Uncompensated TCP p_s^n, m.
    pub p_s_n: Vec<[f64; 3]>,
    /// Target p_d^n, m.
    pub p_d_n: Vec<[f64; 3]>,
    /// e_c of eq. (61), m.
    pub e_c: Vec<f64>,
    /// e_s of eq. (61), m.
    pub e_s: Vec<f64>,
    /// Joint angles alpha, rad.
    pub alpha: Vec<[f64; 3]>,
    /// Motor commands u_alpha, rad.
    pub u: Vec<[f64; 3]>,
    /// Crane joint angles, rad.
    pub beta: Vec<[f64; 3]>,
    /// Crane joint rates, rad/s.
    pub beta_dot: Vec<[f64; 3]>,
    /// Crane joint-rate commands, rad/s.
    pub beta_dot_cmd: Vec<[f64; 3]>,
    /// Load position in {n}, m (zero without a load).
    pub load_n: Vec<[f64; 3]>,
    /// Load position against where it should hang, m in {n}.
    pub load_error_n: Vec<[f64; 3]>,
    /// The wire's angle from the vertical, rad.
    pub sway: Vec<f64>,
    /// Anti-sway offset of the TCP target in {n}, m.
    pub sway_offset_n: Vec<[f64; 3]>,
    /// Controller mode.
    pub mode: Vec<Mode>,
    /// Fault bits.
    pub faults: Vec<u16>,
    /// Whether the reference was saturated.
    pub saturated: Vec<bool>,
}

impl Series {
    /// Bytes one sample takes in memory (every field of one row).
    pub const ROW_BYTES: usize = core::mem::size_of::<f64>() * 4
        + core::mem::size_of::<[f64; 6]>()
        + core::mem::size_of::<[f64; 3]>() * 13
        + core::mem::size_of::<Mode>()
        + core::mem::size_of::<u16>()
        + core::mem::size_of::<bool>();

    /// Number of samples.
    pub fn len(&self) -> usize {
        self.t.len()
    }

    /// Whether there are none.
    pub fn is_empty(&self) -> bool {
        self.t.is_empty()
    }

    /// Appends `other`'s samples after these.
    pub fn append(&mut self, other: Series) {
        let Series {
            t,
            eta,
            p_ref_t,
            p_c_t,
            p_c_n,
            p_s_n,
            p_d_n,
            e_c,
            e_s,
            alpha,
            u,
            beta,
            beta_dot,
            beta_dot_cmd,
            load_n,
            load_error_n,
            sway,
            sway_offset_n,
            mode,
            faults,
            saturated,
        } = other;
        self.t.extend(t);
        self.eta.extend(eta);
        self.p_ref_t.extend(p_ref_t);
        self.p_c_t.extend(p_c_t);
        self.p_c_n.extend(p_c_n);
        self.p_s_n.extend(p_s_n);
        self.p_d_n.extend(p_d_n);
        self.e_c.extend(e_c);
        self.e_s.extend(e_s);
        self.alpha.extend(alpha);
        self.u.extend(u);
        self.beta.extend(beta);
        self.beta_dot.extend(beta_dot);
        self.beta_dot_cmd.extend(beta_dot_cmd);
        self.load_n.extend(load_n);
        self.load_error_n.extend(load_error_n);
        self.sway.extend(sway);
        self.sway_offset_n.extend(sway_offset_n);
        self.mode.extend(mode);
        self.faults.extend(faults);
        self.saturated.extend(saturated);
    }
}

/// Largest time series kept in memory by [`crate::simulate`] and the Python `simulate`,
/// 512 MiB (2.2 million samples: 12 h at the default 50 Hz); longer runs stream their series
/// to disk (`tac simulate`) or record metrics only (`output.series_hz = 0`).
pub const SERIES_BUDGET_BYTES: u64 = 512 << 20;

impl Scenario {
    /// Samples of the time series the run records: one every `rate_hz / series_hz` ticks.
    pub fn series_samples(&self) -> u64 {
        let hz = self.output.series_hz;
        if !(hz > 0.0) || !(self.control.rate_hz > 0.0) {
            return 0;
        }
        let every = ((self.control.rate_hz / hz).round() as u64).max(1);
        let ticks = (self.duration * self.control.rate_hz).round() as u64;
        ticks.div_ceil(every)
    }

    /// Refuses, before the run, a time series that would not fit [`SERIES_BUDGET_BYTES`] in
    /// memory, naming `output.series_hz` and the rate that would fit.
    pub fn check_series_budget(&self) -> Result<(), ScenarioError> {
        let n = self.series_samples();
        let bytes = n.saturating_mul(Series::ROW_BYTES as u64);
        if bytes <= SERIES_BUDGET_BYTES {
            return Ok(());
        }
        let fits_hz = (SERIES_BUDGET_BYTES / Series::ROW_BYTES as u64) as f64 / self.duration;
        Err(ScenarioError::new(
            "output.series_hz",
            format!(
                "{n} samples ({:.1} GiB) over {} s at {} Hz exceed the in-memory budget of {} MiB: \
                 set series_hz <= {fits_hz:.3}, or 0 for metrics only, or stream the series to \
                 disk with `tac simulate`",
                bytes as f64 / f64::from(1u32 << 30),
                self.duration,
                self.output.series_hz,
                SERIES_BUDGET_BYTES >> 20
            ),
        ))
    }
}

/// Keeps every `every`-th tick (none if `every` is `None`).
#[derive(Debug, Clone, Default)]
pub struct SeriesRecorder {
    every: Option<u64>,
    series: Series,
}

impl SeriesRecorder {
    /// A recorder keeping ticks 0, every, 2 every, ...
    pub fn new(every: Option<u64>) -> Self {
        Self {
            every: every.map(|e| e.max(1)),
            series: Series::default(),
        }
    }

    /// Keeps the tick if it falls on the output rate.
    pub fn record(&mut self, k: &Tick) {
        if !self.every.is_some_and(|e| k.k.is_multiple_of(e)) {
            return;
        }
        let s = &mut self.series;
        s.t.push(k.t);
        s.eta.push(k.eta);
        s.p_ref_t.push(k.p_ref_t);
        s.p_c_t.push(k.p_c_t);
        s.p_c_n.push(k.p_c_n);
        s.p_s_n.push(k.p_s_n);
        s.p_d_n.push(k.p_d_n);
        s.e_c.push(k.e_c);
        s.e_s.push(k.e_s);
        s.alpha.push(k.alpha);
        s.u.push(k.u);
        s.beta.push(k.beta);
        s.beta_dot.push(k.beta_dot);
        s.beta_dot_cmd.push(k.beta_dot_cmd);
        let l = k.load.unwrap_or(LoadTick {
            x_n: [0.0; 3],
            error_n: [0.0; 3],
            sway: 0.0,
        });
        s.load_n.push(l.x_n);
        s.load_error_n.push(l.error_n);
        s.sway.push(l.sway);
        s.sway_offset_n.push(k.status.sway_offset);
        s.mode.push(k.status.mode);
        s.faults.push(k.status.faults.bits());
        s.saturated.push(k.saturated());
    }

    /// The series recorded.
    pub fn finish(self) -> Series {
        self.series
    }

    /// Samples held now.
    pub fn len(&self) -> usize {
        self.series.len()
    }

    /// Whether it holds none.
    pub fn is_empty(&self) -> bool {
        self.series.is_empty()
    }

    /// The samples held so far, leaving it empty (for writing a long series in chunks).
    pub fn take(&mut self) -> Series {
        core::mem::take(&mut self.series)
    }
}

/// A run's metrics and time series.
#[derive(Debug, Clone)]
pub struct SimResult {
    /// The metrics.
    pub metrics: Metrics,
    /// The time series at `output.series_hz`.
    pub series: Series,
}
