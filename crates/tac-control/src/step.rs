//! One control tick (paper section 8), stage by stage: sensor checks; the live reference with
//! the target latched (eqs. 49-55); the mode machine; the engage/disengage/recovery blend;
//! saturation onto the workspace hull; alpha_ref = IPK (eq. 51) and alpha_dot_ref = J^-1 v_ref
//! (eq. 56); the joint PID (eq. 57); with the crane in the loop, the crane's joint-rate
//! command (`crane_loop.rs`).
//!
//! Every step does the same bounded work (no loops over data, no allocation), returns finite
//! outputs within their limits whatever the inputs, and never calls anything that panics (the
//! firmware link check builds it with a panic handler that does not link).

use crate::blend::smoothstep;
use crate::controller::{Active, Prepared, State, finite};
use crate::crane_loop::{CraneKinematics, CraneView};
use crate::encoder::accepted;
use crate::faults::Faults;
use crate::pid::{PidInput, clamp};
use crate::reference::{reference_moving, tcp_in_n};
use crate::signals::{Command, Inputs, Mode, Outputs, PidTerms, Status};
use nalgebra::{Vector3, Vector6};
use tac_kinematics::Real;
use tac_kinematics::crane::CraneError;
use tac_kinematics::vessel::{TacBaseMotion, tac_base_motion};

/// The reference after saturation onto the hull.
struct Saturated<T: Real> {
    p_t: Vector3<T>,
    v_t: Vector3<T>,
    /// Signed distance of the unsaturated reference to the hull, m (negative inside).
    distance: T,
    /// How far it was moved back inside, m.
    moved_by: T,
}

/// The joint commands of eq. (57) and what limited them.
struct JointCommands<T> {
    u: [T; 3],
    clipped: [T; 3],
    terms: [PidTerms<T>; 3],
}

impl<'a, T: Real> Prepared<'a, T> {
    /// One control tick on `state`: call every `dt` seconds.
    pub fn process(&self, state: &mut State<T>, inp: &Inputs<T>) -> Outputs<T> {
        let mut faults = self.check(state, inp);
        let encoder_ok = !faults.intersects(Faults::ENCODER);
        // The accepted readings: this tick's when the encoders are good, else the last good.
        let alpha_meas = accepted(&state.encoders);
        let sensors_ok = !faults.blocks_compensation();
        state.good_ticks = if sensors_ok {
            state.good_ticks.saturating_add(1)
        } else {
            0
        };
        // Borrowed out of the Result: turning it into an Option moved its 240 bytes (a
        // memcpy call every tick).
        let kin = self.crane_kinematics(inp);
        let kin = kin.as_ref().ok();
        let command_changed = match (state.active, inp.command) {
            (Active::Track(a), Command::Track(b)) => a != b,
            (Active::HoldHere, Command::HoldHere)
            | (Active::Off, Command::Off)
            | (Active::Follow, Command::Follow { .. }) => false,
            _ => true,
        };
        let live = self.live_reference(state, inp, faults, &alpha_meas, kin);
        let wants = !matches!(inp.command, Command::Off);
        self.update_mode(state, wants, live.is_some(), sensors_ok, command_changed);
        // The crane shares the compensation on the ticks that start compensating; then the
        // blend passes the live reference through, and its margin comes from the saturation.
        let crane_live = (state.mode == Mode::Compensating && sensors_ok)
            .then(|| kin.zip(live.map(|l| l.0)))
            .flatten();
        let (p_ref, v_ref) = self.blend(state, live);
        let sat = self.saturate(state, &p_ref, &v_ref, &mut faults);
        let crane = self.crane_command(
            state,
            inp,
            crane_live.map(|(kin, p_ref_t)| CraneView {
                kin,
                p_ref_t,
                margin: -sat.distance,
            }),
        );
        let (alpha_ref, alpha_dot_ref, p_used) = self.joint_reference(state, &sat, &mut faults);
        let cmd = self.joint_pid(state, &alpha_ref, &alpha_dot_ref, &alpha_meas, encoder_ok);
        if encoder_ok && self.off_reference(state, &alpha_ref, &alpha_dot_ref, &alpha_meas) {
            faults |= Faults::TRACKING;
        }
        state.last_alpha_ref = alpha_ref;
        state.last_p_ref_t = p_used;
        let finite_or_zero = |x: T| if x.is_finite() { x } else { T::zero() };
        Outputs {
            u_alpha: cmd.u,
            alpha_ref: alpha_ref.into(),
            alpha_dot_ref: alpha_dot_ref.into(),
            p_ref_t: p_used.into(),
            beta_dot_cmd: crane.beta_dot,
            status: Status {
                mode: state.mode,
                faults,
                workspace_distance: finite_or_zero(sat.distance),
                saturated_by: finite_or_zero(sat.moved_by),
                command_clipped: cmd.clipped,
                pid: cmd.terms,
                crane,
                sway_offset: state.sway.offset.into(),
            },
        }
    }

    /// Sensor checks; updates the staleness counters.
    fn check(&self, state: &mut State<T>, inp: &Inputs<T>) -> Faults {
        let f = &self.cfg.faults;
        let mut bits = Faults::empty();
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
        if state.mru.update(inp.mru_sequence, f.stale_ticks) {
            bits |= Faults::MRU_STALE;
        }
        if state.encoder.update(inp.encoder_sequence, f.stale_ticks) {
            bits |= Faults::ENCODER_STALE;
        }
        bits |= self.judge_encoders(&mut state.encoders, &inp.alpha, &state.last_u);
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
        bits
    }

    /// The crane's forward kinematics and Jacobian (eqs. 38-48) at the measured beta.
    fn crane_kinematics(&self, inp: &Inputs<T>) -> Result<CraneKinematics<T>, CraneError> {
        self.cfg
            .crane
            .forward_and_jacobian(&Vector3::from(inp.beta))
    }

    /// The motion of the TAC base {t} in {n} (eq. 49) from the vessel's eta, nu and the crane's
    /// beta, beta_dot through the crane's forward kinematics and Jacobian.
    fn base_motion(&self, inp: &Inputs<T>, (t_t_b, jac): &CraneKinematics<T>) -> TacBaseMotion<T> {
        let twist = jac * Vector3::from(inp.beta_dot);
        tac_base_motion(
            &Vector6::from(inp.eta),
            &Vector6::from(inp.nu),
            t_t_b,
            &twist.fixed_rows::<3>(0).into_owned(),
            &twist.fixed_rows::<3>(3).into_owned(),
        )
    }

    /// The live compensating reference p_ref^t, v_ref^t (eqs. 50-55, the velocity per ERRATA
    /// item 8), when the vessel and crane data allow it; latches the target in {n} on entering
    /// HoldHere or a new Track point, and takes a Follow target every tick.
    ///
    /// The command becomes the active one here, once it is latched: a Track point or a Follow
    /// target is in {n} and latches whatever the vessel data; HoldHere needs the vessel's
    /// motion to say where the TCP is, so on a tick without it the command stays pending and
    /// latches on the first tick with it (regression: a command arriving on a tick with a NaN
    /// in the MRU data was marked active without being latched, and was never obeyed).
    fn live_reference(
        &self,
        state: &mut State<T>,
        inp: &Inputs<T>,
        faults: Faults,
        alpha_meas: &Vector3<T>,
        kin: Option<&CraneKinematics<T>>,
    ) -> Option<(Vector3<T>, Vector3<T>)> {
        let base = if faults.intersects(Faults::REFERENCE) {
            None
        } else {
            kin.map(|k| self.base_motion(inp, k))
        };
        let compensating = state.mode == Mode::Compensating;
        // The measured TCP only for the load-aware mode (`and_then`: no FPK on the hot path
        // without it).
        if let (Some(base), Some(p)) = (
            &base,
            (self.cfg.sway).and_then(|_| self.cfg.geometry.fpk(alpha_meas).ok()),
        ) {
            let p_n = tcp_in_n(&p, base);
            self.sway_offset(state, inp.load.as_ref(), &base.r_t_n, &p_n, compensating);
        }
        let now = Active::of(&inp.command);
        let target_ok = !faults.contains(Faults::TARGET);
        // The TCP where it is now, in {n}: the HoldHere target (None without the vessel data).
        let here = |s: &State<T>| {
            let p = self.cfg.geometry.fpk(alpha_meas).unwrap_or(s.last_p_ref_t);
            base.as_ref().map(|b| tcp_in_n(&p, b))
        };
        let mut latched = true;
        // Off keeps the last target, so that disengaging blends out of the reference it was
        // following (regression: re-latching on Off stepped the reference by the tracking error).
        match (now, inp.command) {
            (Active::Track(p), _) if now != state.active && target_ok => {
                state.target_n = Some(Vector3::from(p));
                state.target_v_n = Vector3::zeros();
            }
            (_, Command::Follow { p_d_n, v_d_n }) if target_ok => {
                state.target_n = Some(Vector3::from(p_d_n));
                state.target_v_n = Vector3::from(v_d_n);
            }
            (_, Command::Follow { .. }) => state.target_v_n = Vector3::zeros(),
            (Active::HoldHere, _) if now != state.active || state.target_n.is_none() => {
                match here(state) {
                    Some(h) => {
                        state.target_n = Some(h);
                        state.target_v_n = Vector3::zeros();
                    }
                    None => latched = false,
                }
            }
            _ if state.target_n.is_none() => state.target_n = here(state),
            _ => {}
        }
        if latched {
            state.active = now;
        }
        if matches!(inp.command, Command::Off) {
            // Disengaging blends out of a still reference.
            state.target_v_n = Vector3::zeros();
        }
        let base = base?;
        let (d, d_v) = (state.sway.offset, state.sway.offset_rate);
        state
            .target_n
            .map(|t| reference_moving(&(t + d), &(state.target_v_n + d_v), &base))
    }

    /// The mode machine: engage, compensate, disengage, fault hold and recovery.
    fn update_mode(
        &self,
        state: &mut State<T>,
        wants: bool,
        live: bool,
        sensors_ok: bool,
        command_changed: bool,
    ) {
        let start_blend = |s: &mut State<T>, mode: Mode| {
            s.p_hold_t = s.last_p_ref_t;
            s.blend = T::zero();
            s.mode = mode;
        };
        let recovered = state.good_ticks >= self.cfg.faults.recover_ticks;
        match (state.mode, wants, live && sensors_ok) {
            (Mode::Idle, true, true) => start_blend(state, Mode::Engaging),
            (Mode::Idle, _, _) => {}
            (Mode::FaultHold, false, _) => state.mode = Mode::Idle,
            (Mode::FaultHold, true, true) if recovered => start_blend(state, Mode::Recovering),
            (Mode::FaultHold, true, _) => {}
            (Mode::Disengaging, true, true) => start_blend(state, Mode::Engaging),
            (Mode::Disengaging, _, false) => {
                state.p_hold_t = state.last_p_ref_t;
                state.mode = Mode::Idle;
            }
            (Mode::Disengaging, false, true) => {}
            (_, false, _) => {
                // Leaving compensation: freeze where the reference is now, blending into it.
                state.p_hold_t = state.last_p_ref_t;
                state.blend = T::zero();
                state.mode = if live { Mode::Disengaging } else { Mode::Idle };
            }
            (_, true, false) => {
                state.p_hold_t = state.last_p_ref_t;
                state.mode = Mode::FaultHold;
            }
            (Mode::Compensating, true, true) if command_changed => {
                start_blend(state, Mode::Engaging)
            }
            (_, true, true) => {}
        }
    }

    /// The reference for the mode: the live one, a blend between the held and the live one, or
    /// the held one.
    fn blend(
        &self,
        state: &mut State<T>,
        live: Option<(Vector3<T>, Vector3<T>)>,
    ) -> (Vector3<T>, Vector3<T>) {
        match (state.mode, live) {
            (Mode::Compensating, Some(l)) => l,
            (Mode::Engaging | Mode::Recovering | Mode::Disengaging, Some((p, v))) => {
                // p_hold + w (live - p_hold): the live reference's weight w rises from 0 to 1
                // when blending in and falls from 1 to 0 when blending out.
                let ramp_step = self.ramp_step;
                state.blend = clamp(state.blend + ramp_step, T::zero(), T::one());
                let (s, ds) = smoothstep(state.blend);
                let rate = ds * ramp_step / self.cfg.dt;
                let out = state.mode == Mode::Disengaging;
                let (w, w_dot) = if out {
                    (T::one() - s, -rate)
                } else {
                    (s, rate)
                };
                if state.blend >= T::one() {
                    state.mode = if out { Mode::Idle } else { Mode::Compensating };
                }
                (
                    state.p_hold_t + (p - state.p_hold_t) * w,
                    v * w + (p - state.p_hold_t) * w_dot,
                )
            }
            _ => (state.p_hold_t, Vector3::zeros()),
        }
    }

    /// Workspace: the reference sent to the IPK is always inside the conservative hull; the
    /// velocity loses its outward component on the boundary.
    fn saturate(
        &self,
        state: &State<T>,
        p_ref: &Vector3<T>,
        v_ref: &Vector3<T>,
        faults: &mut Faults,
    ) -> Saturated<T> {
        let hull = &self.cfg.hull;
        let g = hull.plane_distance(p_ref);
        let mut sat = if g <= T::zero() {
            Saturated {
                p_t: *p_ref,
                v_t: *v_ref,
                distance: g,
                moved_by: T::zero(),
            }
        } else {
            let proj = hull.project(p_ref);
            let n = if proj.distance > T::zero() {
                (p_ref - proj.point) / proj.distance
            } else {
                Vector3::zeros()
            };
            let outward = n.dot(v_ref).max(T::zero());
            Saturated {
                p_t: proj.point,
                v_t: v_ref - n * outward,
                distance: proj.distance,
                moved_by: proj.distance,
            }
        };
        if !(finite(sat.p_t.as_slice()) && finite(sat.v_t.as_slice())) {
            *faults |= Faults::KINEMATICS;
            sat.p_t = state.last_p_ref_t;
            sat.v_t = Vector3::zeros();
        }
        sat
    }

    /// alpha_ref = IPK(p_ref^t) (eq. 51) and alpha_dot_ref = J^-1 v_ref^t (eq. 56); holds the
    /// last reference if the point is not reachable or J is near singular.
    fn joint_reference(
        &self,
        state: &State<T>,
        sat: &Saturated<T>,
        faults: &mut Faults,
    ) -> (Vector3<T>, Vector3<T>, Vector3<T>) {
        let g = &self.cfg.geometry;
        match g.ipk_solution(&sat.p_t) {
            Ok(sol) => {
                // J^-1 from IPK's own half-angles: no trigonometric call.
                let factors = g.velocity_factors_of(&sat.p_t, &sol);
                let a = sol.alpha;
                match factors.inverse_jacobian(self.cfg.singularity_threshold) {
                    Ok(j_inv) => (a, j_inv * sat.v_t, sat.p_t),
                    Err(_) => {
                        *faults |= Faults::KINEMATICS;
                        (a, Vector3::zeros(), sat.p_t)
                    }
                }
            }
            Err(_) => {
                *faults |= Faults::KINEMATICS;
                (state.last_alpha_ref, Vector3::zeros(), state.last_p_ref_t)
            }
        }
    }

    /// Tracking supervision: counts, per joint, the consecutive ticks its measured angle lies
    /// farther from its reference than `max_following_error + T_DC |alpha_dot_ref|`; true
    /// when one has for longer than `following_time`. A tick within the bound resets the count
    /// (the way back: the flag clears on the first tick every joint is within it).
    fn off_reference(
        &self,
        state: &mut State<T>,
        alpha_ref: &Vector3<T>,
        alpha_dot_ref: &Vector3<T>,
        alpha_meas: &Vector3<T>,
    ) -> bool {
        let f = &self.cfg.faults;
        let mut off = false;
        for k in 0..3 {
            let bound = f.max_following_error + self.cfg.motor.t_dc * alpha_dot_ref[k].abs();
            // NaN-safe: a non-finite error counts as beyond the bound.
            let within = (alpha_ref[k] - alpha_meas[k]).abs() <= bound;
            let n = &mut state.off_reference[k];
            *n = if within { 0 } else { n.saturating_add(1) };
            off |= *n > self.following_ticks;
        }
        off
    }

    /// eq. (57) per joint, or the last command held if the joints cannot be measured.
    fn joint_pid(
        &self,
        state: &mut State<T>,
        alpha_ref: &Vector3<T>,
        alpha_dot_ref: &Vector3<T>,
        alpha_meas: &Vector3<T>,
        encoder_ok: bool,
    ) -> JointCommands<T> {
        let mut cmd = JointCommands {
            u: state.last_u,
            clipped: [T::zero(); 3],
            terms: [PidTerms {
                p: T::zero(),
                i: T::zero(),
                d: T::zero(),
                ff: T::zero(),
            }; 3],
        };
        if encoder_ok {
            for k in 0..3 {
                let (ar, adr, am) = (alpha_ref[k], alpha_dot_ref[k], alpha_meas[k]);
                let input = PidInput {
                    alpha_ref: ar,
                    alpha_dot_ref: adr,
                    alpha: am,
                    ff: self.ff(ar, adr),
                };
                let (pid, u_prev) = (&mut state.pid[k], state.last_u[k]);
                if state.encoder_was_bad {
                    pid.reset_bumpless(am, u_prev, &input, &self.pid);
                }
                let (uk, ck, tk) = pid.update(&input, u_prev, &self.pid);
                cmd.u[k] = if uk.is_finite() { uk } else { u_prev };
                cmd.clipped[k] = if ck.is_finite() { ck } else { T::zero() };
                cmd.terms[k] = tk;
            }
        }
        state.encoder_was_bad = !encoder_ok;
        state.last_u = cmd.u;
        cmd
    }
}
