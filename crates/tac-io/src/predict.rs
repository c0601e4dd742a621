//! Bridging the motion sensor's latency and rate to the control tick: a Kalman filter per
//! degree of freedom on a wave-frequency model fitted online, predicting to the tick.
//!
//! Model (per channel y of eta): y = m + xi, m a slowly varying mean (the vessel's heading,
//! a mean heel or trim, set-down), xi the wave-frequency motion, a harmonic oscillator at
//! omega driven by white acceleration noise of intensity q:
//! d/dt [xi, xi_dot] = [[0, 1], [-omega^2, 0]] [xi, xi_dot] + [0, w]. Its transition over
//! tau is exact, Phi(tau) = [[cos, sin / omega], [-omega sin, cos]] (omega tau), and so is the
//! prediction: the state at the sample, moved by Phi(age) to the tick.
//!
//! Fitted online: m and the variances of xi and xi_dot are running means over `memory`;
//! omega^2 = var(xi_dot) / var(xi) (the mean-square frequency m2 / m0 of the motion's
//! spectrum), kept in [omega_min, omega_max]; q proportional to omega^3 var(xi), which scales
//! the filter's bandwidth with the sea state (the oscillator's acceleration variance is
//! omega^4 var(xi), taken as white over a correlation time 1 / omega; `Q_SCALE`). Rates, when
//! the sensor sends them (the simulator's ideal MRU), are a second measurement of xi_dot;
//! protocols with angles and heave only (TSS1, EM3000) get their rates from the filter.
//!
//! Why this predictor: the horizon is short (a 5-20 ms latency plus up to one sample period,
//! omega tau < 0.1), where any consistent second-order model predicts well, but the filter
//! must also produce the rates the reference generation needs (eqs. 52-55) from angle-only
//! protocols, and stay bounded when samples stop (the oscillator does not run away as a
//! polynomial extrapolation does; the horizon is capped besides). Küchler et al. (2011), the
//! paper's source, predict seconds ahead for a crane's slow winch from a sum of sinusoids fitted
//! by FFT; a one-mode oscillator suffices for milliseconds and runs in fixed time without
//! buffers. Fossen (2011, sec. 11.3) uses the same wave model in DP wave filters.
//!
//! Outlier gate: every measurement is tested against the filter's own prediction before it is
//! used, by its normalised innovation squared nu^2 / S, one degree of freedom, where S is the
//! larger of the filter's own innovation variance P + R and the running mean of the innovations
//! it accepted (the one-mode model is not consistent on an irregular sea: with a precise sensor
//! such as KM Binary, P + R alone puts ordinary prediction errors at tens of standard
//! deviations): above `gate` (default 25, five standard deviations; a Gaussian innovation
//! exceeds it once in 1.7 million) it is refused; the first `GATE_AFTER` measurements of a
//! channel, before that mean means anything, are not gated. A refused measurement is counted
//! ([`Predictor::rejected`]) and changes nothing: the channel keeps its state, the mean and
//! variances of the fit are not updated, and its prediction goes on from its last accepted
//! sample (capped at `max_horizon` as always). A flipped bit that leaves a value inside the
//! decoders' physical envelope ([`crate::envelope`]) therefore moves eta by centimetres at
//! most, not by the tens of metres it did. The way back from a real step in the data (a sensor
//! re-zeroed, a position fix that jumps): a channel whose measurements have all been refused
//! for `reacquire_time` starts its state afresh at the next one, keeping its fit and its gate
//! ([`Predictor::resets`]), so consistent data are followed again at most `reacquire_time`
//! plus one sample period after they begin. A sample none of whose channels was accepted is not
//! a new sample ([`Predictor::update`] returns false): the controller's staleness check then
//! sees the stream as stopped and holds.
//!
//! Sample times: a sample is taken to be `latency` older than its arrival, and arrivals
//! jitter (a link that queues, a scheduler that wakes the reader late). A measurement whose
//! time is uncertain by sigma_t carries, on top of the sensor's own noise, the motion over
//! sigma_t: variance (y_dot sigma_t)^2 for a position, (omega^2 xi sigma_t)^2 for a rate
//! (`sigma_time`, default 1 ms). Without it a precise sensor (KM Binary: angles to 5e-8 rad)
//! is believed to the rounding of its numbers, and a sample delayed so that it arrives just
//! before the next one (10 ms of motion in 0.2 ms) gave the channel a rate of 0.3-0.4 rad/s;
//! the gate then refused the sensor's true rate and every sample after it until
//! re-acquisition, a second of prediction 0.2-0.5 rad off (regression in
//! tests/suite/predictor.rs; found by the live runner against the rig on a loaded host). The
//! term weights the samples by how well their times are known; it costs nothing at the
//! simulator's exact ticks beyond trusting a precise position a little less (the rates,
//! measured or filtered, carry it).
//!
//! Fixed work: [`Predictor::update`] (at the sensor's rate) and [`Predictor::predict`] (every
//! tick) run the same operations whatever the data; no allocation; no panics.

use nalgebra::{Matrix3, Vector3};
use tac_kinematics::Real;
use tac_kinematics::frames::{euler_rate_matrix, euler_rate_matrix_inverse, r_b_n};

/// q = Q_SCALE omega^3 var(xi): the white-acceleration intensity relative to the oscillator's
/// own (omega^4 var(xi) over a correlation time 1 / omega). Chosen on irregular JONSWAP heave
/// (tests/suite/predictor.rs) between 0.5 and 500: 5 halves the prediction error of 0.5 with
/// TSS1's resolution; larger values gain little and pass more measurement noise to the rates.
const Q_SCALE: f64 = 5.0;

/// Measurements of a channel taken before its outlier gate applies (its running mean of the
/// innovations needs a few).
const GATE_AFTER: u32 = 20;

/// Running mean of the squared innovations of one measurement, bias-corrected from the first
/// (exponential, over the predictor's `memory`).
#[derive(Debug, Clone, Copy, PartialEq)]
struct Innovations<T> {
    mean_sq: T,
    weight: T,
    count: u32,
}

impl<T: Real> Innovations<T> {
    fn new() -> Self {
        Self {
            mean_sq: T::zero(),
            weight: T::zero(),
            count: 0,
        }
    }

    /// Whether `innovation` with the filter's variance `s` passes `gate`.
    fn pass(&self, innovation: T, s: T, gate: T) -> bool {
        if self.count < GATE_AFTER {
            return true;
        }
        let seen = if self.weight > T::zero() {
            self.mean_sq / self.weight
        } else {
            T::zero()
        };
        innovation * innovation <= gate * s.max(seen)
    }

    /// Takes an accepted innovation, with the mean's step `a`.
    fn take(&mut self, innovation: T, a: T) {
        self.mean_sq += a * (innovation * innovation - self.mean_sq);
        self.weight += a * (T::one() - self.weight);
        self.count = self.count.saturating_add(1);
    }
}

/// How the predictor is set up.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PredictorConfig<T> {
    /// Age of a sample when it reaches the controller (sensor latency and transport), s.
    pub latency: T,
    /// Longest prediction, s: older samples are predicted this far and no further.
    pub max_horizon: T,
    /// Time constant of the running mean and variances, s.
    pub memory: T,
    /// Lowest and highest wave frequency the fit may take, rad/s.
    pub omega_min: T,
    /// See `omega_min`.
    pub omega_max: T,
    /// Standard deviation of a position measurement (m) and of an angle (rad).
    pub sigma_position: T,
    /// See `sigma_position`.
    pub sigma_angle: T,
    /// Standard deviation of a velocity (m/s) and of a rate (rad/s) measurement.
    pub sigma_velocity: T,
    /// See `sigma_velocity`.
    pub sigma_rate: T,
    /// Largest normalised innovation squared (nu^2 / S) of an accepted measurement.
    pub gate: T,
    /// After this long (s) with every measurement of a channel refused, the channel's state
    /// starts afresh at the next one (its fit and gate kept).
    pub reacquire_time: T,
    /// Standard deviation of a sample's time as the predictor takes it (its arrival less
    /// `latency`), s: the link's and the scheduler's jitter. See the module's "Sample times".
    pub sigma_time: T,
}

impl<T: Real> PredictorConfig<T> {
    /// For a sensor `latency` s late: horizon capped at 0.5 s, 60 s memory, omega in
    /// 0.2-3 rad/s (periods 2-30 s), positions to 3 mm and angles to 0.003 deg (the rounding
    /// error of TSS1's and EM3000's 1 cm and 0.01 deg, resolution / sqrt 12), rates to 1 cm/s
    /// and 0.05 deg/s; the outlier gate at 25 (five standard deviations), re-acquisition after
    /// 1 s of refused measurements; sample times to 1 ms.
    pub fn new(latency: T) -> Self {
        let c = |x: f64| nalgebra::convert::<f64, T>(x);
        Self {
            latency,
            max_horizon: c(0.5),
            memory: c(60.0),
            omega_min: c(0.2),
            omega_max: c(3.0),
            sigma_position: c(0.003),
            sigma_angle: c(0.003f64.to_radians()),
            sigma_velocity: c(0.01),
            sigma_rate: c(0.05f64.to_radians()),
            gate: c(25.0),
            reacquire_time: c(1.0),
            sigma_time: c(1e-3),
        }
    }

    /// Checks every setting: latency and horizon in [0, 10] s, memory in [1, 10^5] s, the
    /// frequency band within [10^-3, 100] rad/s with `omega_min` < `omega_max`, the standard
    /// deviations in [10^-9, 10^3] (m, rad, m/s, rad/s; `sigma_time` in [0, 1] s), the gate in
    /// [1, 10^6] and the re-acquisition time in [10^-3, 10^4] s. The predictor itself stays finite
    /// on any settings; these are the ones for which it predicts.
    pub fn validate(&self) -> Result<(), crate::SettingError> {
        use crate::setting::within;
        let f = |x: T| x.to_subset().unwrap_or(f64::NAN);
        within("latency", f(self.latency), 0.0, 10.0)?;
        within("max_horizon", f(self.max_horizon), 0.0, 10.0)?;
        within("memory", f(self.memory), 1.0, 1e5)?;
        within("omega_min", f(self.omega_min), 1e-3, 100.0)?;
        within(
            "omega_max",
            f(self.omega_max),
            f(self.omega_min) * (1.0 + 1e-6),
            100.0,
        )?;
        for (field, v) in [
            ("sigma_position", self.sigma_position),
            ("sigma_angle", self.sigma_angle),
            ("sigma_velocity", self.sigma_velocity),
            ("sigma_rate", self.sigma_rate),
        ] {
            within(field, f(v), 1e-9, 1e3)?;
        }
        within("gate", f(self.gate), 1.0, 1e6)?;
        within("reacquire_time", f(self.reacquire_time), 1e-3, 1e4)?;
        within("sigma_time", f(self.sigma_time), 0.0, 1.0)
    }
}

/// One degree of freedom.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Channel<T> {
    /// Running mean m.
    mean: T,
    /// [xi, xi_dot] at the last sample.
    x: [T; 2],
    /// Covariance of x.
    p: [[T; 2]; 2],
    var_xi: T,
    var_v: T,
    omega: T,
    /// The last raw measurement and its unwrapped value (for the heading).
    last_raw: T,
    last_unwrapped: T,
    measured: bool,
    /// Time from the channel's state to the predictor's newest sample, s: nonzero while its
    /// measurements are refused.
    lag: T,
    /// The position's and the rate's accepted innovations, for the gate.
    seen: [Innovations<T>; 2],
}

/// What became of one channel's measurement.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Outcome {
    Accepted,
    /// Refused by the gate; the channel unchanged.
    Refused,
    /// Refused for `reacquire_time`: the channel's state started afresh at this measurement.
    Reset,
}

fn phi<T: Real>(omega: T, tau: T) -> [[T; 2]; 2] {
    let (s, c) = (omega * tau).sin_cos_fast();
    [[c, s / omega], [-omega * s, c]]
}

fn square<T: Real>(a: T) -> T {
    a * a
}

fn wrap_pi<T: Real>(a: T) -> T {
    let (pi, two_pi) = (T::pi(), T::two_pi());
    a - two_pi * ((a + pi) / two_pi).floor()
}

impl<T: Real> Channel<T> {
    fn new() -> Self {
        let z = T::zero();
        Self {
            mean: z,
            x: [z, z],
            p: [[z, z], [z, z]],
            var_xi: z,
            var_v: z,
            omega: nalgebra::convert(core::f64::consts::TAU / 8.0),
            last_raw: z,
            last_unwrapped: z,
            measured: false,
            lag: z,
            seen: [Innovations::new(); 2],
        }
    }

    /// Starts the channel at measurement `y` (its raw value `raw`) and rate.
    fn start(&mut self, y: T, raw: T, rate: Option<T>, r0: T) {
        *self = Self::new();
        self.mean = y;
        self.x = [T::zero(), rate.unwrap_or(T::zero())];
        self.p = [[r0, T::zero()], [T::zero(), T::one()]];
        self.last_raw = raw;
        self.last_unwrapped = y;
        self.measured = true;
    }

    /// Starts the state afresh at measurement `y` (its raw value `raw`) after `reacquire_time`
    /// of refusals, keeping what the fit has learnt of the motion (its mean level is moved to
    /// `y`; the frequency, the variances and the innovations' statistics stay, so the gate
    /// goes on applying: an ungated restart took garbage that happened to arrive then).
    fn reacquire(&mut self, y: T, raw: T, rate: Option<T>, r0: T) {
        self.mean = y;
        self.x = [T::zero(), rate.unwrap_or(T::zero())];
        let v = self.var_v.max(r0);
        self.p = [[r0, T::zero()], [T::zero(), v]];
        self.last_raw = raw;
        self.last_unwrapped = y;
        self.lag = T::zero();
    }

    /// Scalar measurement `z` of state component `k` with variance `r`, if it passes the
    /// outlier `gate` (`None`: already judged by the caller); true when taken. `a`: the
    /// innovations' mean's step.
    fn measure(&mut self, k: usize, z: T, r: T, gate: Option<T>, a: T) -> bool {
        let s = self.p[k][k] + r;
        let innovation = z - self.x[k];
        let passes = gate.is_none_or(|g| self.seen[k & 1].pass(innovation, s, g));
        if !(s > T::zero() && passes) {
            return false;
        }
        self.seen[k & 1].take(innovation, a);
        let gain = [self.p[0][k] / s, self.p[1][k] / s];
        let pk = [self.p[k][0], self.p[k][1]];
        for (i, g) in gain.iter().enumerate() {
            self.x[i] += *g * innovation;
            self.p[i][0] -= *g * pk[0];
            self.p[i][1] -= *g * pk[1];
        }
        true
    }

    /// The state and covariance moved over `dt`: Phi x, Phi P Phi^T + Q (white acceleration,
    /// intensity q).
    fn time_update(&self, dt: T, r0: T) -> ([T; 2], [[T; 2]; 2]) {
        let f = phi(self.omega, dt);
        let x = self.x;
        let x = [
            f[0][0] * x[0] + f[0][1] * x[1],
            f[1][0] * x[0] + f[1][1] * x[1],
        ];
        let p = self.p;
        let mut fp = [[T::zero(); 2]; 2];
        for i in 0..2 {
            for j in 0..2 {
                fp[i][j] = f[i][0] * p[0][j] + f[i][1] * p[1][j];
            }
        }
        let half: T = nalgebra::convert(0.5);
        let third: T = nalgebra::convert(1.0 / 3.0);
        let q = nalgebra::convert::<f64, T>(Q_SCALE)
            * self.omega
            * self.omega
            * self.omega
            * self.var_xi.max(r0);
        let qm = [
            [q * dt * dt * dt * third, q * dt * dt * half],
            [q * dt * dt * half, q * dt],
        ];
        let mut pn = [[T::zero(); 2]; 2];
        for i in 0..2 {
            for j in 0..2 {
                pn[i][j] = fp[i][0] * f[j][0] + fp[i][1] * f[j][1] + qm[i][j];
            }
        }
        (x, pn)
    }

    fn update(
        &mut self,
        dt: T,
        raw: T,
        rate: Option<T>,
        r: (T, T),
        cfg: &PredictorConfig<T>,
        wraps: bool,
    ) -> Outcome {
        // A wrapping angle (the heading) is unwrapped: each step taken the short way round
        // from the last accepted measurement.
        let y = if wraps && self.measured {
            self.last_unwrapped + wrap_pi(raw - self.last_raw)
        } else {
            raw
        };
        if !self.measured {
            self.start(y, raw, rate, r.0);
            return Outcome::Accepted;
        }
        let dt = dt + self.lag;
        let (x, p) = self.time_update(dt, r.0);
        // The motion over the sample time's uncertainty, added to each measurement's own
        // variance: the rate (the sensor's where it sends one, if larger) for the position,
        // omega^2 xi for the rate (module doc, "Sample times").
        let speed = rate.map_or(x[1].abs(), |v| v.abs().max(x[1].abs()));
        let r = (
            r.0 + square(speed * cfg.sigma_time),
            r.1 + square(self.omega * self.omega * x[0] * cfg.sigma_time),
        );
        // The gate, before anything of the fit moves: the innovation of the position against
        // the predicted xi + mean (the running mean's shift below cancels out of it).
        let innovation = y - self.mean - x[0];
        let s = p[0][0] + r.0;
        if !(s > T::zero() && self.seen[0].pass(innovation, s, cfg.gate)) {
            if dt > cfg.reacquire_time {
                self.reacquire(y, raw, rate, r.0);
                return Outcome::Reset;
            }
            self.lag = dt;
            return Outcome::Refused;
        }
        self.x = x;
        self.p = p;
        self.lag = T::zero();
        self.last_raw = raw;
        self.last_unwrapped = y;
        // The running mean moves; xi moves the other way by as much.
        let a = dt / (cfg.memory + dt);
        let shift = a * (y - self.mean);
        self.mean += shift;
        self.x[0] -= shift;
        // The position passed the gate above (its innovation is the same after the shift).
        let accepted = self.measure(0, y - self.mean, r.0, None, a);
        // A rate that fails the gate is dropped alone (the position was good).
        let rate_ok = rate.is_none_or(|v| self.measure(1, v, r.1, Some(cfg.gate), a));
        let xi = y - self.mean;
        self.var_xi += a * (xi * xi - self.var_xi);
        self.var_v += a * (self.x[1] * self.x[1] - self.var_v);
        let tiny: T = nalgebra::convert(1e-12);
        if self.var_xi > tiny {
            self.omega = (self.var_v / self.var_xi)
                .sqrt()
                .clamp(cfg.omega_min, cfg.omega_max);
        }
        if accepted && rate_ok {
            Outcome::Accepted
        } else {
            Outcome::Refused
        }
    }

    /// Value and rate `ahead` s after the predictor's newest sample (this channel's state is
    /// `lag` older), at most `max_horizon` after the channel's own last sample.
    fn at(&self, ahead: T, max_horizon: T) -> (T, T) {
        if !self.measured {
            return (T::zero(), T::zero());
        }
        let tau = (ahead + self.lag).clamp(T::zero(), max_horizon);
        let f = phi(self.omega, tau);
        (
            self.mean + f[0][0] * self.x[0] + f[0][1] * self.x[1],
            f[1][0] * self.x[0] + f[1][1] * self.x[1],
        )
    }
}

/// The prediction at a tick.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PredictedMotion<T> {
    /// eta = [x y z phi theta psi] in {n} (eq. 35), m and rad; psi in [-pi, pi).
    pub eta: [T; 6],
    /// d eta / dt, m/s and rad/s.
    pub eta_dot: [T; 6],
    /// How far the prediction reached past the newest sample, s.
    pub horizon: T,
}

impl<T: Real> PredictedMotion<T> {
    /// nu = [u v w p q r] in {b} from eta_dot: R_b^n^T times the linear part, T(Theta)^-1
    /// times the Euler rates (eq. 53, Fossen 2011 eq. 2.41).
    pub fn nu(&self) -> [T; 6] {
        let [_, _, _, ph, th, ps] = self.eta;
        let e = &self.eta_dot;
        let v: Vector3<T> = r_b_n(ph, th, ps).transpose() * Vector3::new(e[0], e[1], e[2]);
        let w: Vector3<T> = euler_rate_matrix_inverse(ph, th) * Vector3::new(e[3], e[4], e[5]);
        [v.x, v.y, v.z, w.x, w.y, w.z]
    }
}

/// eta_dot from eta and nu (eqs. 35, 53): the inverse of [`PredictedMotion::nu`]; `None` at
/// +-90 deg pitch.
pub fn eta_dot<T: Real>(eta: &[T; 6], nu: &[T; 6]) -> Option<[T; 6]> {
    let r: Matrix3<T> = r_b_n(eta[3], eta[4], eta[5]);
    let v = r * Vector3::new(nu[0], nu[1], nu[2]);
    let t = euler_rate_matrix(eta[3], eta[4]).ok()?;
    let w = t * Vector3::new(nu[3], nu[4], nu[5]);
    Some([v.x, v.y, v.z, w.x, w.y, w.z])
}

/// The six-channel predictor.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Predictor<T> {
    cfg: PredictorConfig<T>,
    ch: [Channel<T>; 6],
    /// Sample time of the newest sample, s (on the caller's clock; f64 whatever T is, so that
    /// an f32 firmware keeps millisecond horizons after hours of running).
    t_sample: f64,
    started: bool,
    rejected: u32,
    resets: u32,
}

impl<T: Real> Predictor<T> {
    /// A predictor that has seen nothing yet.
    pub fn new(cfg: PredictorConfig<T>) -> Self {
        Self {
            cfg,
            ch: [Channel::new(); 6],
            t_sample: 0.0,
            started: false,
            rejected: 0,
            resets: 0,
        }
    }

    /// Its configuration.
    pub fn config(&self) -> &PredictorConfig<T> {
        &self.cfg
    }

    /// Measurements refused by the outlier gate so far (a channel's position or rate each).
    pub fn rejected(&self) -> u32 {
        self.rejected
    }

    /// Channels started afresh after `reacquire_time` of refused measurements, so far.
    pub fn resets(&self) -> u32 {
        self.resets
    }

    /// A sample received at `t_arrival` (s): eta measured channel by channel (`None`:
    /// not measured) and, where the sensor sends them, the rates d eta / dt. The sample
    /// time is `t_arrival - latency`; a sample not newer than the last one is ignored, and
    /// true means the sample was taken: newer, and at least one channel's measurement passed
    /// the outlier gate (or re-acquired the channel).
    /// Times are f64 seconds for every T: only their differences, milliseconds, become T.
    pub fn update(&mut self, t_arrival: f64, eta: &[Option<T>; 6], rates: &[Option<T>; 6]) -> bool {
        let latency: f64 = self.cfg.latency.to_subset().unwrap_or(0.0);
        let t = t_arrival - latency;
        if self.started && !(t > self.t_sample) {
            return false;
        }
        let dt: T = if self.started {
            nalgebra::convert(t - self.t_sample)
        } else {
            T::zero()
        };
        let (c, cfg) = (&mut self.ch, &self.cfg);
        let mut taken = !self.started;
        for (k, ch) in c.iter_mut().enumerate() {
            let angle = k >= 3;
            let r = if angle {
                (
                    cfg.sigma_angle * cfg.sigma_angle,
                    cfg.sigma_rate * cfg.sigma_rate,
                )
            } else {
                (
                    cfg.sigma_position * cfg.sigma_position,
                    cfg.sigma_velocity * cfg.sigma_velocity,
                )
            };
            // Non-finite values are not measurements: the channel goes on from its last state.
            let rate = rates[k].filter(|v| v.is_finite());
            match eta[k].filter(|y| y.is_finite()) {
                Some(y) => match ch.update(dt, y, rate, r, cfg, k == 5) {
                    Outcome::Accepted => taken = true,
                    Outcome::Refused => self.rejected = self.rejected.saturating_add(1),
                    Outcome::Reset => {
                        self.resets = self.resets.saturating_add(1);
                        taken = true;
                    }
                },
                None => ch.lag += dt,
            }
        }
        self.t_sample = t;
        self.started = true;
        taken
    }

    /// The filtered motion at the newest sample's time (no prediction).
    pub fn latest(&self) -> PredictedMotion<T> {
        self.predict(self.t_sample)
    }

    /// The motion at `t_now` (s, the clock of [`Predictor::update`]): each measured channel
    /// moved by its oscillator from the newest sample, at most `max_horizon` ahead; channels
    /// never measured are 0.
    pub fn predict(&self, t_now: f64) -> PredictedMotion<T> {
        let ahead: T = nalgebra::convert(t_now - self.t_sample);
        let max = self.cfg.max_horizon;
        let horizon = ahead.clamp(T::zero(), max);
        let mut eta = [T::zero(); 6];
        let mut eta_dot = [T::zero(); 6];
        for k in 0..6 {
            let (y, v) = self.ch[k].at(ahead, max);
            eta[k] = y;
            eta_dot[k] = v;
        }
        eta[5] = wrap_pi(eta[5]);
        PredictedMotion {
            eta,
            eta_dot,
            horizon,
        }
    }
}
