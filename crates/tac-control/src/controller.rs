//! The fixed-rate controller (paper section 8): sensors -> reference -> workspace -> IPK and
//! J^-1 -> PID, with a mode machine for engaging, disengaging and sensor faults.
//!
//! Every step does the same bounded work (no loops over data, no allocation), returns finite
//! outputs within their limits whatever the inputs, and never calls anything that panics (the
//! firmware link check builds `step` with a panic handler that does not link).

use crate::config::ControllerConfig;
use crate::error::ConfigError;
use crate::io::{Command, Faults, Inputs, Mode, Outputs, PidTerms, Status};
use crate::pid::{JointPid, PidInput, PidParams, clamp};
use crate::reference::{reference_moving, tcp_in_n};
use nalgebra::{Vector3, Vector6, convert};
use tac_kinematics::Real;
use tac_kinematics::vessel::tac_base_motion;

/// Which command was active last tick (to detect changes).
#[derive(Debug, Clone, Copy, PartialEq)]
enum Active<T> {
    Off,
    HoldHere,
    Track([T; 3]),
    Follow,
}

/// The controller: configuration plus the state carried between ticks.
#[derive(Debug, Clone)]
pub struct Controller<'a, T: Real = f64> {
    cfg: ControllerConfig<'a, T>,
    params: PidParams<T>,
    /// Feed-forward (c, 1 / K_DC), if configured.
    ff_gains: Option<(T, T)>,
    pid: [JointPid<T>; 3],
    mode: Mode,
    /// Blend progress in [0, 1] for the blending modes.
    blend: T,
    /// Start (engaging, recovering) or end (disengaging) of the current blend, and the held
    /// reference when idle or in a fault, m in {t}.
    p_hold_t: Vector3<T>,
    /// The compensated TCP target in {n}, m, once latched.
    target_n: Option<Vector3<T>>,
    /// The target's velocity in {n}, m/s (zero but for Follow).
    target_v_n: Vector3<T>,
    active: Active<T>,
    last_p_ref_t: Vector3<T>,
    last_alpha_ref: Vector3<T>,
    last_u: [T; 3],
    last_alpha: Vector3<T>,
    mru: Staleness,
    encoder: Staleness,
    good_ticks: u32,
    encoder_was_bad: bool,
}

/// A sensor's sample counter and how many ticks it has not changed.
#[derive(Debug, Clone, Copy, Default)]
struct Staleness {
    sequence: u32,
    unchanged: u32,
}

impl Staleness {
    /// Records this tick's counter; true when it has not changed for more than `limit` ticks.
    fn update(&mut self, sequence: u32, limit: u32) -> bool {
        self.unchanged = if sequence == self.sequence {
            self.unchanged.saturating_add(1)
        } else {
            0
        };
        self.sequence = sequence;
        self.unchanged > limit
    }
}

fn finite<T: Real>(xs: &[T]) -> bool {
    xs.iter().all(|x| x.is_finite())
}

/// Quintic smootherstep s(tau) = tau^3 (10 - 15 tau + 6 tau^2) and its derivative: zero slope
/// and zero curvature at both ends, so a blend adds no step to the velocity reference nor to its
/// rate (a cubic smoothstep leaves a kink in the command that the derivative gain amplifies).
fn smoothstep<T: Real>(tau: T) -> (T, T) {
    let t = clamp(tau, T::zero(), T::one());
    let (six, ten, fifteen, thirty): (T, T, T, T) =
        (convert(6.0), convert(10.0), convert(15.0), convert(30.0));
    let one_minus = T::one() - t;
    (
        t * t * t * (ten - fifteen * t + six * t * t),
        thirty * t * t * one_minus * one_minus,
    )
}

impl<'a, T: Real> Controller<'a, T> {
    /// Builds the controller with the joints at `alpha_now` (rad), idle and holding them.
    pub fn new(cfg: ControllerConfig<'a, T>, alpha_now: [T; 3]) -> Result<Self, ConfigError> {
        cfg.validate()?;
        let alpha = Vector3::from(alpha_now);
        if !finite(&alpha_now) {
            return Err(ConfigError::NonFinite { field: "alpha_now" });
        }
        let p = cfg
            .geometry
            .fpk(&alpha)
            .map_err(|_| ConfigError::OutOfRange {
                field: "alpha_now",
                value: alpha.x.to_subset().unwrap_or(f64::NAN),
                min: cfg.geometry.alpha_min().to_subset().unwrap_or(f64::NAN),
                max: cfg.geometry.alpha_max().to_subset().unwrap_or(f64::NAN),
            })?;
        let rate_filter = cfg.rate_filter;
        let params = PidParams {
            kp: cfg.gains.kp,
            ki: cfg.gains.ki,
            kd: cfg.gains.kd,
            dt: cfg.dt,
            rate_alpha: cfg.dt / (rate_filter + cfg.dt),
            integral_limit: cfg.integral_limit,
            u_min: cfg.limits.u_min,
            u_max: cfg.limits.u_max,
            du_max: cfg.limits.rate * cfg.dt,
        };
        let u0 = alpha_now.map(|a| clamp(a, params.u_min, params.u_max));
        let mut pid = alpha_now.map(JointPid::new);
        for ((j, &a), &u) in pid.iter_mut().zip(&alpha_now).zip(&u0) {
            let input = PidInput {
                alpha_ref: a,
                alpha_dot_ref: T::zero(),
                alpha: a,
                ff: Self::ff(Self::ff_gains(&cfg), a, T::zero()),
            };
            j.reset_bumpless(a, u, &input, &params);
        }
        Ok(Self {
            ff_gains: Self::ff_gains(&cfg),
            cfg,
            params,
            pid,
            mode: Mode::Idle,
            blend: T::zero(),
            p_hold_t: p,
            target_n: None,
            target_v_n: Vector3::zeros(),
            active: Active::Off,
            last_p_ref_t: p,
            last_alpha_ref: alpha,
            last_u: u0,
            last_alpha: alpha,
            mru: Staleness::default(),
            encoder: Staleness::default(),
            good_ticks: 0,
            encoder_was_bad: false,
        })
    }

    /// The configuration.
    pub fn config(&self) -> &ControllerConfig<'a, T> {
        &self.cfg
    }

    /// The current mode.
    pub fn mode(&self) -> Mode {
        self.mode
    }

    /// Model feed-forward: the inverse of the motor lag (eq. 58) under a zero-order hold,
    /// u_ff = (alpha_ref + c alpha_dot_ref) / K_DC with c = dt / (1 - exp(-dt / T_DC)), which
    /// makes alpha reach alpha_ref + dt alpha_dot_ref at the next tick (c -> T_DC + dt / 2;
    /// using T_DC itself leaves an O(dt) tracking error). Returns (c, 1 / K_DC), computed once.
    fn ff_gains(cfg: &ControllerConfig<'a, T>) -> Option<(T, T)> {
        cfg.feedforward.map(|m| {
            let c = if m.t_dc > T::zero() {
                cfg.dt / (T::one() - (-cfg.dt / m.t_dc).exp())
            } else {
                T::zero()
            };
            (c, T::one() / m.k_dc)
        })
    }

    /// u_ff for one joint from the gains of [`Self::ff_gains`] (0 without feed-forward).
    fn ff(gains: Option<(T, T)>, alpha_ref: T, alpha_dot_ref: T) -> T {
        gains.map_or(T::zero(), |(c, inv_k)| {
            (alpha_ref + c * alpha_dot_ref) * inv_k
        })
    }

    /// Sensor checks; updates the staleness counters.
    fn check(&mut self, inp: &Inputs<T>) -> Faults {
        let f = &self.cfg.faults;
        let mut bits = 0u16;
        let (eta, nu) = (&inp.eta, &inp.nu);
        if !(finite(eta) && finite(nu)) {
            bits |= Faults::MRU_NON_FINITE;
        } else {
            let in_range = eta[..3].iter().all(|x| x.abs() <= f.max_position)
                && eta[3].abs() <= f.max_roll_pitch
                && eta[4].abs() <= f.max_roll_pitch
                && nu[..3].iter().all(|x| x.abs() <= f.max_linear_rate)
                && nu[3..].iter().all(|x| x.abs() <= f.max_angular_rate);
            if !in_range {
                bits |= Faults::MRU_RANGE;
            }
        }
        if self.mru.update(inp.mru_sequence, f.stale_ticks) {
            bits |= Faults::MRU_STALE;
        }
        if self.encoder.update(inp.encoder_sequence, f.stale_ticks) {
            bits |= Faults::ENCODER_STALE;
        }
        if !finite(&inp.alpha) {
            bits |= Faults::ENCODER_NON_FINITE;
        } else {
            let g = &self.cfg.geometry;
            let slack: T = convert(0.2);
            let jumped = Vector3::from(inp.alpha)
                .iter()
                .zip(self.last_alpha.iter())
                .any(|(a, b)| {
                    (*a - *b).abs() > f.max_alpha_step
                        || *a < g.alpha_min() - slack
                        || *a > g.alpha_max() + slack
                });
            if jumped {
                bits |= Faults::ALPHA_JUMP;
            }
        }
        let beta = Vector3::from(inp.beta);
        if !(finite(&inp.beta) && finite(&inp.beta_dot))
            || self.cfg.crane.chain().check_limits(&beta).is_err()
        {
            bits |= Faults::CRANE;
        }
        let target_ok = |p: &[T; 3], lim: T| finite(p) && p.iter().all(|x| x.abs() <= lim);
        let bad_target = match &inp.command {
            Command::Track(p) => !target_ok(p, f.max_position),
            Command::Follow { p_d_n, v_d_n } => {
                !(target_ok(p_d_n, f.max_position) && target_ok(v_d_n, f.max_linear_rate))
            }
            _ => false,
        };
        if bad_target {
            bits |= Faults::TARGET;
        }
        Faults(bits)
    }

    /// One control tick: call every `dt` seconds.
    pub fn step(&mut self, inp: &Inputs<T>) -> Outputs<T> {
        let mut faults = self.check(inp);
        let now = match inp.command {
            Command::Off => Active::Off,
            Command::HoldHere => Active::HoldHere,
            Command::Track(p) => Active::Track(p),
            Command::Follow { .. } => Active::Follow,
        };
        let encoder_ok =
            !faults.has(Faults::ENCODER_NON_FINITE | Faults::ENCODER_STALE | Faults::ALPHA_JUMP);
        let alpha_meas = if encoder_ok {
            Vector3::from(inp.alpha)
        } else {
            self.last_alpha
        };
        let sensors_ok = !faults.blocks_compensation();
        self.good_ticks = if sensors_ok {
            self.good_ticks.saturating_add(1)
        } else {
            0
        };

        // Live compensating reference, when the data allow it.
        let mut live = None;
        if !faults
            .has(Faults::MRU_NON_FINITE | Faults::MRU_RANGE | Faults::MRU_STALE | Faults::CRANE)
        {
            let beta = Vector3::from(inp.beta);
            if let Ok((t_t_b, jac)) = self.cfg.crane.forward_and_jacobian(&beta) {
                let twist = jac * Vector3::from(inp.beta_dot);
                let base = tac_base_motion(
                    &Vector6::from(inp.eta),
                    &Vector6::from(inp.nu),
                    &t_t_b,
                    &twist.fixed_rows::<3>(0).into_owned(),
                    &twist.fixed_rows::<3>(3).into_owned(),
                );

                // Latch the target on entering HoldHere or a new Track point; Off keeps the last
                // one, so that disengaging blends out of the reference it was following
                // (regression: re-latching on Off stepped the reference by the tracking error).
                let here = |me: &Self| {
                    let p = me.cfg.geometry.fpk(&alpha_meas).unwrap_or(me.last_p_ref_t);
                    Some(tcp_in_n(&p, &base))
                };
                match (now, inp.command) {
                    (Active::Track(p), _) if now != self.active && !faults.has(Faults::TARGET) => {
                        self.target_n = Some(Vector3::from(p));
                        self.target_v_n = Vector3::zeros();
                    }
                    (_, Command::Follow { p_d_n, v_d_n }) if !faults.has(Faults::TARGET) => {
                        self.target_n = Some(Vector3::from(p_d_n));
                        self.target_v_n = Vector3::from(v_d_n);
                    }
                    (_, Command::Follow { .. }) => self.target_v_n = Vector3::zeros(),
                    (Active::HoldHere, _) if now != self.active || self.target_n.is_none() => {
                        self.target_n = here(self);
                        self.target_v_n = Vector3::zeros();
                    }
                    _ if self.target_n.is_none() => self.target_n = here(self),
                    _ => {}
                }
                if matches!(inp.command, Command::Off) {
                    // Disengaging blends out of a still reference.
                    self.target_v_n = Vector3::zeros();
                }
                live = self
                    .target_n
                    .map(|t| reference_moving(&t, &self.target_v_n, &base));
            }
        }
        let wants = !matches!(inp.command, Command::Off);
        let command_changed = match (self.active, inp.command) {
            (Active::Track(a), Command::Track(b)) => a != b,
            (Active::HoldHere, Command::HoldHere)
            | (Active::Off, Command::Off)
            | (Active::Follow, Command::Follow { .. }) => false,
            _ => true,
        };
        self.active = now;

        // Mode machine.
        let ramp_step = if self.cfg.ramp_time > T::zero() {
            self.cfg.dt / self.cfg.ramp_time
        } else {
            T::one()
        };
        let start_blend = |me: &mut Self, mode: Mode| {
            me.p_hold_t = me.last_p_ref_t;
            me.blend = T::zero();
            me.mode = mode;
        };
        match (self.mode, wants, live.is_some() && sensors_ok) {
            (Mode::Idle, true, true) => start_blend(self, Mode::Engaging),
            (Mode::Idle, _, _) => {}
            (Mode::FaultHold, false, _) => self.mode = Mode::Idle,
            (Mode::FaultHold, true, true) if self.good_ticks >= self.cfg.faults.recover_ticks => {
                start_blend(self, Mode::Recovering)
            }
            (Mode::FaultHold, true, _) => {}
            (Mode::Disengaging, true, true) => start_blend(self, Mode::Engaging),
            (Mode::Disengaging, _, false) => {
                self.p_hold_t = self.last_p_ref_t;
                self.mode = Mode::Idle;
            }
            (Mode::Disengaging, false, true) => {}
            (_, false, _) => {
                // Leaving compensation: freeze where the reference is now, blending into it.
                self.p_hold_t = self.last_p_ref_t;
                self.blend = T::zero();
                self.mode = if live.is_some() {
                    Mode::Disengaging
                } else {
                    Mode::Idle
                };
            }
            (_, true, false) => {
                self.p_hold_t = self.last_p_ref_t;
                self.mode = Mode::FaultHold;
            }
            (Mode::Compensating, true, true) if command_changed => {
                start_blend(self, Mode::Engaging)
            }
            (_, true, true) => {}
        }

        // The reference for this mode.
        let zero = Vector3::zeros();
        let (p_ref, v_ref) = match (self.mode, live) {
            (Mode::Compensating, Some(l)) => l,
            (Mode::Engaging | Mode::Recovering | Mode::Disengaging, Some((p, v))) => {
                // p_hold + w (live - p_hold): the live reference's weight w rises from 0 to 1
                // when blending in and falls from 1 to 0 when blending out.
                self.blend = clamp(self.blend + ramp_step, T::zero(), T::one());
                let (s, ds) = smoothstep(self.blend);
                let rate = ds * ramp_step / self.cfg.dt;
                let out = self.mode == Mode::Disengaging;
                let (w, w_dot) = if out {
                    (T::one() - s, -rate)
                } else {
                    (s, rate)
                };
                if self.blend >= T::one() {
                    self.mode = if out { Mode::Idle } else { Mode::Compensating };
                }
                (
                    self.p_hold_t + (p - self.p_hold_t) * w,
                    v * w + (p - self.p_hold_t) * w_dot,
                )
            }
            _ => (self.p_hold_t, zero),
        };

        // Workspace: the reference sent to the IPK is always inside the conservative hull.
        let hull = &self.cfg.hull;
        let g = hull.plane_distance(&p_ref);
        let (p_sat, v_sat, workspace_distance, saturated_by) = if g <= T::zero() {
            (p_ref, v_ref, g, T::zero())
        } else {
            let proj = hull.project(&p_ref);
            let out = p_ref - proj.point;
            let n = if proj.distance > T::zero() {
                out / proj.distance
            } else {
                zero
            };
            let outward = n.dot(&v_ref).max(T::zero());
            (
                proj.point,
                v_ref - n * outward,
                proj.distance,
                proj.distance,
            )
        };
        let (p_sat, v_sat) = if finite(p_sat.as_slice()) && finite(v_sat.as_slice()) {
            (p_sat, v_sat)
        } else {
            faults.0 |= Faults::KINEMATICS;
            (self.last_p_ref_t, zero)
        };

        // eq. (51) and eq. (56).
        let (alpha_ref, alpha_dot_ref, p_used) = match self.cfg.geometry.ipk(&p_sat) {
            Ok(a) => {
                let factors = self.cfg.geometry.velocity_factors(&p_sat, &a);
                match factors.inverse_jacobian(self.cfg.singularity_threshold) {
                    Ok(j_inv) => (a, j_inv * v_sat, p_sat),
                    Err(_) => {
                        faults.0 |= Faults::KINEMATICS;
                        (a, zero, p_sat)
                    }
                }
            }
            Err(_) => {
                faults.0 |= Faults::KINEMATICS;
                (self.last_alpha_ref, zero, self.last_p_ref_t)
            }
        };

        // eq. (57) per joint, or hold the command if the joints cannot be measured.
        let mut u = self.last_u;
        let mut clipped = [T::zero(); 3];
        let zero_terms = PidTerms {
            p: T::zero(),
            i: T::zero(),
            d: T::zero(),
            ff: T::zero(),
        };
        let mut terms = [zero_terms; 3];
        if encoder_ok {
            for k in 0..3 {
                let (ar, adr, am) = (alpha_ref[k], alpha_dot_ref[k], alpha_meas[k]);
                let input = PidInput {
                    alpha_ref: ar,
                    alpha_dot_ref: adr,
                    alpha: am,
                    ff: Self::ff(self.ff_gains, ar, adr),
                };
                if self.encoder_was_bad {
                    self.pid[k].reset_bumpless(am, self.last_u[k], &input, &self.params);
                }
                let (uk, ck, tk) = self.pid[k].update(&input, self.last_u[k], &self.params);
                u[k] = if uk.is_finite() { uk } else { self.last_u[k] };
                clipped[k] = if ck.is_finite() { ck } else { T::zero() };
                terms[k] = tk;
            }
            self.last_alpha = alpha_meas;
        }
        self.encoder_was_bad = !encoder_ok;
        self.last_u = u;
        self.last_alpha_ref = alpha_ref;
        self.last_p_ref_t = p_used;
        Outputs {
            u_alpha: u,
            alpha_ref: alpha_ref.into(),
            alpha_dot_ref: alpha_dot_ref.into(),
            p_ref_t: p_used.into(),
            status: Status {
                mode: self.mode,
                faults,
                workspace_distance: if workspace_distance.is_finite() {
                    workspace_distance
                } else {
                    T::zero()
                },
                saturated_by: if saturated_by.is_finite() {
                    saturated_by
                } else {
                    T::zero()
                },
                command_clipped: clipped,
                pid: terms,
            },
        }
    }
}
