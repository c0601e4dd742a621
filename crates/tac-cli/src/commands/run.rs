//! `tac run`: the controller in real time against live sensors, on Linux.
//!
//! Reads the MRU stream (`--mru udp:HOST:PORT` or `serial:PATH`, in the scenario's
//! `sensors.protocol`) through `tac_io::MotionInput` (decoder, the MRU's mounting, the
//! predictor when `sensors.predictor` is on), the joint and crane readings as `TACS`
//! datagrams (`tac_io::datagram`) on `--readings-on`; runs the scenario's controller at its
//! rate on absolute deadlines, holding the TCP at the calm-water point of the crane's pose
//! (`Command::Track`); sends each tick's commands as a `TACC` datagram to `--commands-to`.
//! Writes `log.csv` (at `--log-hz`) and `report.json`: tick lateness and compute time (p50,
//! p99, max), overruns, the age of the newest MRU sample and readings, the decoder's counters,
//! the fault episodes.
//!
//! The fault contract (tac-control's crate documentation) on the runner's side: every fault
//! episode is reported on stderr when it starts and ends, with its bits; the controller holds
//! by itself and resumes when the data are good again. A compensation-blocking fault that
//! lasts longer than `--fault-timeout` makes the runner send `Command::Off` (the TAC blends
//! out to held joints) and keep it off: re-engaging is the operator's decision, by starting
//! `tac run` again. The runner stops by itself at `--duration`, or when no readings have come
//! for `--idle-exit` s.

use crate::live::realtime::{self, RealTime};
use crate::live::{Endpoint, Moments, RealTimeArgs, Source, Spread, Ticker};
use crate::write::outdir::RunDir;
use serde::Serialize;
use std::io::Write as _;
use std::net::{SocketAddr, UdpSocket};
use std::path::PathBuf;
use tac_control::{Command, Faults, Inputs, Mode, Prepared, State};
use tac_io::datagram::{Commands, Readings};
use tac_io::{Counters, MotionInput};
use tac_sim::Scenario;

use super::{Res, live_scenario};

/// `tac run` options.
#[derive(clap::Args)]
pub struct RunArgs {
    /// A TOML scenario: its controller, sensors (protocol, MRU mounting, delay, predictor) and
    /// crane pose; absent: the paper's with TSS1.
    pub file: Option<PathBuf>,
    /// Longest run, s (absent: the scenario's duration plus the wait for the sensors).
    #[arg(long)]
    pub duration: Option<f64>,
    /// The MRU stream's protocol, instead of the scenario's.
    #[arg(long)]
    pub protocol: Option<String>,
    /// Where the MRU stream comes from: udp:HOST:PORT or serial:PATH.
    #[arg(long, default_value = "udp:127.0.0.1:47001")]
    pub mru: Endpoint,
    /// Where the readings datagrams come in.
    #[arg(long, default_value = "127.0.0.1:47002")]
    pub readings_on: SocketAddr,
    /// Where the commands datagrams go.
    #[arg(long, default_value = "127.0.0.1:47003")]
    pub commands_to: SocketAddr,
    /// A compensation-blocking fault lasting longer than this (s) turns compensation off.
    #[arg(long, default_value_t = 5.0)]
    pub fault_timeout: f64,
    /// Stop when no readings have come for this long, s.
    #[arg(long, default_value_t = 1.0)]
    pub idle_exit: f64,
    /// Longest wait for the first readings, s.
    #[arg(long, default_value_t = 30.0)]
    pub wait: f64,
    /// Rows of log.csv per second.
    #[arg(long, default_value_t = 100.0)]
    pub log_hz: f64,
    /// Output folder.
    #[arg(long, default_value = "out/run")]
    pub out: PathBuf,
    #[command(flatten)]
    pub realtime: RealTimeArgs,
}

/// What `report.json` holds.
#[derive(Debug, Serialize)]
struct Report {
    scenario: String,
    protocol: &'static str,
    predictor: bool,
    rate_hz: f64,
    ticks: u64,
    run_s: f64,
    /// How late each tick woke after its deadline, us.
    lateness_us: Spread,
    /// Time from waking to the commands sent, us.
    compute_us: Spread,
    /// Ticks that finished after the next tick's deadline.
    overruns: u64,
    /// Deadlines passed while the runner was late: those ticks were not run (the next tick
    /// runs on the newest data instead of a burst on the same data).
    missed_ticks: u64,
    /// When each was missed (the first 1000), s.
    missed_at_s: Vec<f64>,
    /// What the system granted the loop (memory lock, SCHED_FIFO, CPU).
    realtime: RealTime,
    /// Whether the runner held its deadlines: everything it asked of the system granted, and
    /// at most one tick in a thousand missed or overrun (a virtual machine's host stalls
    /// both processes for milliseconds now and then, even under SCHED_FIFO).
    kept_deadlines: bool,
    /// Age of the newest MRU bytes at each tick, ms.
    mru_age_ms: Spread,
    /// Age of the newest readings at each tick, ms.
    readings_age_ms: Spread,
    /// How far the predictor reached past the newest sample, ms.
    horizon_ms: Spread,
    mru_frames: u32,
    mru_bad_frames: u32,
    mru_skipped_bytes: u32,
    /// Samples the sensor marked not valid (not taken).
    mru_invalid_samples: u32,
    /// Measurements the predictor's outlier gate refused, and channels it re-acquired.
    predictor_rejected: u32,
    predictor_resets: u32,
    bad_datagrams: u64,
    fault_episodes: u64,
    /// Fraction of ticks per mode.
    mode_share: Vec<(String, f64)>,
    /// Why it stopped.
    stopped: String,
}

fn fault_names(f: Faults) -> String {
    let names: Vec<&str> = f.iter_names().map(|(n, _)| n).collect();
    names.join("|")
}

/// The header of `log.csv`.
const LOG_HEADER: &[u8] = b"t_s,late_us,compute_us,mode,faults,mru_age_ms,horizon_ms,eta_x_m,eta_y_m,eta_z_m,eta_phi_rad,eta_theta_rad,eta_psi_rad,u_1_rad,u_2_rad,u_3_rad,alpha_1_rad,alpha_2_rad,alpha_3_rad\n";

pub fn run_cmd(a: &RunArgs) -> Res<()> {
    let sc = scenario(a)?;
    let target = sc.resolve()?.target_n();
    let prepared = sc.controller()?;
    let dt = prepared.config().dt;
    let (wire, mounting, pcfg) = sc
        .mru_wire()
        .ok_or("sensors.protocol = \"ideal\": the runner reads a real protocol (--protocol)")?;
    let protocol = sc.sensors.protocol.as_str();
    let input = MotionInput::new(wire.decoder(), mounting, pcfg, sc.sensors.predictor);
    // Before the byte sources' threads start, so that they inherit the scheduling class.
    let rt = realtime::enter(a.realtime.priority, a.realtime.cpu);
    println!("tac run: real time: {}", rt.summary());
    let mut ticker = Ticker::new(dt);
    let mru = Source::open(&a.mru, ticker.start())?;
    let readings = Source::open(&Endpoint::Udp(a.readings_on), ticker.start())?;
    let out = UdpSocket::bind("127.0.0.1:0")?;
    let duration = a.duration.unwrap_or(sc.duration + a.wait);
    println!(
        "tac run: {} at {:.0} Hz, MRU {protocol} from {:?}, readings on {}, commands to {}",
        sc.name,
        1.0 / dt,
        a.mru,
        a.readings_on,
        a.commands_to
    );
    let (readings_at, r, bad_datagrams) = first_readings(&readings, &ticker, a)?;
    let state = prepared.state_at(r.alpha)?;
    // Ticks from now on; the clock (and the arrival times) from the program's start.
    ticker.skip_to_now();

    let dir = RunDir::begin(&a.out)?;
    let mut log = dir.create("log.csv")?;
    log.write(LOG_HEADER)?;
    let mut lp = Loop {
        state,
        input,
        ticker,
        r,
        readings_at,
        mru_at: f64::NEG_INFINITY,
        bad_datagrams,
        k: 0,
        live_ticks: 0,
        stats: TickStats::default(),
        faults: FaultWatch::default(),
        line: String::new(),
    };
    let log_every = ((1.0 / dt / a.log_hz).round() as u64).max(1);
    let stopped = loop {
        let log_now = lp.k.is_multiple_of(log_every);
        if let Some(line) = lp.tick(&prepared, target, (&mru, &readings), (&out, a), log_now) {
            log.write(line.as_bytes())?;
        }
        lp.k += 1;
        if let Some(why) = lp.stop(duration, a.idle_exit) {
            break why;
        }
    };
    log.finish()?;
    let report = lp.report(&sc, protocol, dt, rt, stopped);
    let _ = std::io::stdout().flush();
    print_summary(&report);
    dir.write("report.json", serde_json::to_string_pretty(&report)?)?;
    let toml = sc.to_toml();
    dir.write("scenario.toml", &toml)?;
    dir.commit("run", Some((&toml, sc.seed)))?;
    println!(
        "wrote {}/{{log.csv, report.json, scenario.toml, manifest.json}}",
        a.out.display()
    );
    Ok(())
}

/// The scenario of `a` ([`live_scenario`]), checked to have a parked crane.
fn scenario(a: &RunArgs) -> Res<Scenario> {
    let sc = live_scenario(a.file.as_deref(), a.protocol.as_deref())?;
    if !sc.crane.path.is_empty() || sc.crane.in_loop {
        return Err("crane.path and crane.in_loop: the runner holds a parked crane's TCP; its crane datagram gives no path".into());
    }
    Ok(sc)
}

/// The first readings (when they came, what they say, bad datagrams before them): the joints'
/// angles to start from.
fn first_readings(readings: &Source, ticker: &Ticker, a: &RunArgs) -> Res<(f64, Readings, u64)> {
    let mut bad = 0u64;
    loop {
        let mut latest = None;
        for (t, bytes) in readings.drain() {
            match Readings::decode(&bytes) {
                Ok(r) => latest = Some((t, r)),
                Err(_) => bad += 1,
            }
        }
        if let Some((t, r)) = latest {
            return Ok((t, r, bad));
        }
        if ticker.now() > a.wait {
            return Err(format!("no readings on {} within {} s", a.readings_on, a.wait).into());
        }
        std::thread::sleep(std::time::Duration::from_millis(1));
    }
}

/// Per-tick figures for the report.
#[derive(Default)]
struct TickStats {
    lateness: Vec<f64>,
    compute: Vec<f64>,
    mru_age: Vec<f64>,
    readings_age: Vec<f64>,
    horizon: Vec<f64>,
    mode_ticks: [u64; Mode::ALL.len()],
    overruns: u64,
    missed: Moments,
}

/// The fault contract on the runner's side: episodes reported when they start and end; one
/// that lasts longer than `--fault-timeout` turns compensation off for good.
#[derive(Default)]
struct FaultWatch {
    since: Option<f64>,
    episodes: u64,
    off: bool,
}

impl FaultWatch {
    fn observe(&mut self, t: f64, faults: Faults, timeout: f64) {
        match (faults.blocks_compensation(), self.since) {
            (true, None) => {
                self.episodes += 1;
                self.since = Some(t);
                eprintln!(
                    "tac run: t {t:.3} s: fault {} (holding)",
                    fault_names(faults)
                );
            }
            (true, Some(since)) if !self.off && t - since > timeout => {
                self.off = true;
                eprintln!(
                    "tac run: t {t:.3} s: fault {} for more than {timeout} s: compensation off; start tac run again to re-engage",
                    fault_names(faults)
                );
            }
            (false, Some(since)) => {
                self.since = None;
                eprintln!(
                    "tac run: t {t:.3} s: fault cleared after {:.3} s",
                    t - since
                );
            }
            _ => {}
        }
    }
}

/// The real-time loop's running state.
struct Loop {
    state: State<f64>,
    input: MotionInput<f64>,
    ticker: Ticker,
    /// The newest readings, and when they came (s).
    r: Readings,
    readings_at: f64,
    /// When the newest MRU bytes came, s.
    mru_at: f64,
    bad_datagrams: u64,
    /// Ticks run.
    k: u64,
    /// Ticks up to the last readings.
    live_ticks: usize,
    stats: TickStats,
    faults: FaultWatch,
    line: String,
}

impl Loop {
    /// One tick: wait for the deadline, take what arrived, run the controller, send the
    /// commands, keep the figures; gives the tick's `log.csv` line if `log` asks for it.
    fn tick(
        &mut self,
        prepared: &Prepared<'static, f64>,
        target: [f64; 3],
        (mru, readings): (&Source, &Source),
        (out, a): (&UdpSocket, &RunArgs),
        log: bool,
    ) -> Option<&str> {
        let (late, passed) = self.ticker.wait();
        let t = self.ticker.now();
        self.stats.missed.add(t, passed);
        for (ta, bytes) in mru.drain() {
            self.input.receive(ta, &bytes);
            self.mru_at = ta;
        }
        for (ta, bytes) in readings.drain() {
            match Readings::decode(&bytes) {
                Ok(x) => {
                    self.r = x;
                    self.readings_at = ta;
                    self.live_ticks = self.stats.lateness.len() + 1;
                }
                Err(_) => self.bad_datagrams += 1,
            }
        }
        let motion = self.input.tick(t);
        let r = &self.r;
        let inputs = Inputs {
            eta: motion.eta,
            nu: motion.nu,
            mru_sequence: motion.sequence,
            beta: r.beta,
            beta_dot: r.beta_dot,
            alpha: r.alpha,
            encoder_sequence: r.sequence,
            command: if self.faults.off {
                Command::Off
            } else {
                Command::Track(target)
            },
            load: None,
        };
        let o = prepared.process(&mut self.state, &inputs);
        let (mode, faults) = (o.status.mode, o.status.faults);
        let c = Commands {
            sequence: self.k as u32,
            t,
            u_alpha: o.u_alpha,
            beta_dot_cmd: o.beta_dot_cmd,
            mode: mode.code(),
            faults: faults.bits(),
        };
        // A lost datagram is the rig's (or the drives') to notice; the next tick sends anew.
        let _ = out.send_to(&c.encode(), a.commands_to);
        let done = self.ticker.now();
        let s = &mut self.stats;
        s.overruns += u64::from(done > self.ticker.next_deadline());
        s.lateness.push(late);
        s.compute.push(done - t);
        s.mru_age.push(t - self.mru_at);
        s.readings_age.push(t - self.readings_at);
        s.horizon.push(motion.horizon);
        s.mode_ticks[usize::from(mode.code())] += 1;
        self.faults.observe(t, faults, a.fault_timeout);
        if !log {
            return None;
        }
        use std::fmt::Write as _;
        let line = &mut self.line;
        line.clear();
        let _ = write!(
            line,
            "{t:.6},{:.1},{:.1},{},{},{:.3},{:.3}",
            late * 1e6,
            (done - t) * 1e6,
            mode.as_str(),
            faults.bits(),
            (t - self.mru_at) * 1e3,
            motion.horizon * 1e3
        );
        for x in motion.eta.iter().chain(&o.u_alpha).chain(&self.r.alpha) {
            let _ = write!(line, ",{x:.8}");
        }
        line.push('\n');
        Some(line)
    }

    /// Why the loop stops now, if it does.
    fn stop(&self, duration: f64, idle_exit: f64) -> Option<String> {
        let t = self.ticker.now();
        if t >= duration {
            Some(format!("--duration {duration} s reached"))
        } else if t - self.readings_at > idle_exit {
            Some(format!("no readings for {idle_exit} s"))
        } else {
            None
        }
    }

    /// `report.json`'s figures. The statistics stop at the last readings: the ticks waiting
    /// out --idle-exit after the sensors fell silent would only measure the silence.
    fn report(
        mut self,
        sc: &Scenario,
        protocol: &'static str,
        dt: f64,
        rt: RealTime,
        stopped: String,
    ) -> Report {
        let s = &mut self.stats;
        for v in [
            &mut s.lateness,
            &mut s.compute,
            &mut s.mru_age,
            &mut s.readings_age,
            &mut s.horizon,
        ] {
            v.truncate(self.live_ticks.max(1));
        }
        let counters: Counters = self.input.counters();
        let (k, n) = (self.k, self.k.max(1) as f64);
        Report {
            scenario: sc.name.clone(),
            protocol,
            predictor: sc.sensors.predictor,
            rate_hz: 1.0 / dt,
            ticks: k,
            run_s: self.ticker.now(),
            lateness_us: Spread::of(&mut s.lateness, 1e6),
            compute_us: Spread::of(&mut s.compute, 1e6),
            overruns: s.overruns,
            missed_ticks: s.missed.count,
            kept_deadlines: rt.granted() && (s.missed.count + s.overruns) * 1000 <= k,
            missed_at_s: core::mem::take(&mut s.missed.at_s),
            realtime: rt,
            mru_age_ms: Spread::of(&mut s.mru_age, 1e3),
            readings_age_ms: Spread::of(&mut s.readings_age, 1e3),
            horizon_ms: Spread::of(&mut s.horizon, 1e3),
            mru_frames: counters.frames,
            mru_bad_frames: counters.bad_frames,
            mru_skipped_bytes: counters.skipped_bytes,
            mru_invalid_samples: self.input.invalid_samples(),
            predictor_rejected: self.input.predictor().rejected(),
            predictor_resets: self.input.predictor().resets(),
            bad_datagrams: self.bad_datagrams,
            fault_episodes: self.faults.episodes,
            mode_share: Mode::ALL
                .iter()
                .zip(s.mode_ticks)
                .filter(|(_, c)| *c > 0)
                .map(|(m, c)| (m.as_str().to_string(), c as f64 / n))
                .collect(),
            stopped,
        }
    }
}

/// The run's summary line on stdout.
fn print_summary(report: &Report) {
    println!(
        "tac run: {} ticks in {:.1} s ({}); late p50 {:.0} us, p99 {:.0} us, max {:.0} us; compute p50 {:.1} us, p99 {:.1} us; {} overruns, {} ticks missed; MRU age p50 {:.1} ms, p99 {:.1} ms; {} MRU frames ({} bad, {} refused by the predictor's gate); {} fault episodes",
        report.ticks,
        report.run_s,
        report.stopped,
        report.lateness_us.p50,
        report.lateness_us.p99,
        report.lateness_us.max,
        report.compute_us.p50,
        report.compute_us.p99,
        report.overruns,
        report.missed_ticks,
        report.mru_age_ms.p50,
        report.mru_age_ms.p99,
        report.mru_frames,
        report.mru_bad_frames,
        report.predictor_rejected,
        report.fault_episodes
    );
}
