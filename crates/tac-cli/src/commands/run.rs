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
use tac_control::{Command, Faults, Inputs, Mode};
use tac_io::datagram::{Commands, Readings};
use tac_io::{Counters, MotionInput};
use tac_sim::Scenario;

type Res<T> = Result<T, Box<dyn core::error::Error>>;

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

pub fn run_cmd(a: &RunArgs) -> Res<()> {
    let mut sc = match &a.file {
        Some(p) => Scenario::from_file(p)?,
        None => {
            let mut s = Scenario::paper();
            s.sensors.protocol = tac_sim::MruProtocol::Tss1;
            s
        }
    };
    if let Some(p) = &a.protocol {
        sc.sensors.protocol = p.parse().map_err(|e| format!("--protocol: {e}"))?;
    }
    if !sc.crane.path.is_empty() || sc.crane.in_loop {
        return Err("crane.path and crane.in_loop: the runner holds a parked crane's TCP; its crane datagram gives no path".into());
    }
    let target = sc.resolve()?.target_n();
    let prepared = sc.controller()?;
    let dt = prepared.config().dt;
    let (wire, mounting, pcfg) = sc
        .mru_wire()
        .ok_or("sensors.protocol = \"ideal\": the runner reads a real protocol (--protocol)")?;
    let protocol = sc.sensors.protocol.as_str();
    let mut input = MotionInput::new(wire.decoder(), mounting, pcfg, sc.sensors.predictor);
    // Before the byte sources' threads start, so that they inherit the scheduling class.
    let rt = realtime::enter(a.realtime.priority, a.realtime.cpu);
    println!("tac run: real time: {}", rt.summary());
    let mut ticker = Ticker::new(dt);
    let mru = Source::open(&a.mru, ticker.start())?;
    let readings = Source::open(&Endpoint::Udp(a.readings_on), ticker.start())?;
    let out_sock = UdpSocket::bind("127.0.0.1:0")?;
    let duration = a.duration.unwrap_or(sc.duration + a.wait);
    println!(
        "tac run: {} at {:.0} Hz, MRU {protocol} from {:?}, readings on {}, commands to {}",
        sc.name,
        1.0 / dt,
        a.mru,
        a.readings_on,
        a.commands_to
    );

    // The first readings give the joints' angles to start from.
    let mut bad_datagrams = 0u64;
    let mut latest: Option<(f64, Readings)> = None;
    while latest.is_none() {
        for (t, bytes) in readings.drain() {
            match Readings::decode(&bytes) {
                Ok(r) => latest = Some((t, r)),
                Err(_) => bad_datagrams += 1,
            }
        }
        if ticker.now() > a.wait {
            return Err(format!("no readings on {} within {} s", a.readings_on, a.wait).into());
        }
        std::thread::sleep(std::time::Duration::from_millis(1));
    }
    let Some((mut readings_at, mut r)) = latest else {
        return Err("no readings".into());
    };
    let mut state = prepared.state_at(r.alpha)?;
    // Ticks from now on; the clock (and the arrival times) from the program's start.
    ticker.skip_to_now();

    let dir = RunDir::begin(&a.out)?;
    let mut log = dir.create("log.csv")?;
    log.write(b"t_s,late_us,compute_us,mode,faults,mru_age_ms,horizon_ms,eta_x_m,eta_y_m,eta_z_m,eta_phi_rad,eta_theta_rad,eta_psi_rad,u_1_rad,u_2_rad,u_3_rad,alpha_1_rad,alpha_2_rad,alpha_3_rad\n")?;
    let log_every = ((1.0 / dt / a.log_hz).round() as u64).max(1);
    let (mut lateness, mut compute, mut mru_age, mut readings_age, mut horizon) =
        (Vec::new(), Vec::new(), Vec::new(), Vec::new(), Vec::new());
    let mut mode_ticks = [0u64; 6];
    let (mut overruns, mut episodes, mut k) = (0u64, 0u64, 0u64);
    let mut missed = Moments::default();
    let mut mru_at = f64::NEG_INFINITY;
    let mut live_ticks = 0usize;
    let mut fault_since: Option<f64> = None;
    let mut off = false;
    let mut line = String::new();
    let stopped = loop {
        let (late, passed) = ticker.wait();
        let t = ticker.now();
        missed.add(t, passed);
        for (ta, bytes) in mru.drain() {
            input.receive(ta, &bytes);
            mru_at = ta;
        }
        for (ta, bytes) in readings.drain() {
            match Readings::decode(&bytes) {
                Ok(x) => {
                    r = x;
                    readings_at = ta;
                    live_ticks = lateness.len() + 1;
                }
                Err(_) => bad_datagrams += 1,
            }
        }
        let motion = input.tick(t);
        let command = if off {
            Command::Off
        } else {
            Command::Track(target)
        };
        let out = prepared.process(
            &mut state,
            &Inputs {
                eta: motion.eta,
                nu: motion.nu,
                mru_sequence: motion.sequence,
                beta: r.beta,
                beta_dot: r.beta_dot,
                alpha: r.alpha,
                encoder_sequence: r.sequence,
                command,
                load: None,
            },
        );
        let mode = out.status.mode;
        let mode_code = mode.code();
        let c = Commands {
            sequence: k as u32,
            t,
            u_alpha: out.u_alpha,
            beta_dot_cmd: out.beta_dot_cmd,
            mode: mode_code,
            faults: out.status.faults.bits(),
        };
        // A lost datagram is the rig's (or the drives') to notice; the next tick sends anew.
        let _ = out_sock.send_to(&c.encode(), a.commands_to);
        let done = ticker.now();
        if done > ticker.next_deadline() {
            overruns += 1;
        }
        lateness.push(late);
        compute.push(done - t);
        mru_age.push(t - mru_at);
        readings_age.push(t - readings_at);
        horizon.push(motion.horizon);
        mode_ticks[usize::from(mode_code)] += 1;

        // The fault contract: report episodes; a long one turns compensation off.
        let faults = out.status.faults;
        match (faults.blocks_compensation(), fault_since) {
            (true, None) => {
                episodes += 1;
                fault_since = Some(t);
                eprintln!(
                    "tac run: t {t:.3} s: fault {} (holding)",
                    fault_names(faults)
                );
            }
            (true, Some(since)) if !off && t - since > a.fault_timeout => {
                off = true;
                eprintln!(
                    "tac run: t {t:.3} s: fault {} for more than {} s: compensation off; start tac run again to re-engage",
                    fault_names(faults),
                    a.fault_timeout
                );
            }
            (false, Some(since)) => {
                fault_since = None;
                eprintln!(
                    "tac run: t {t:.3} s: fault cleared after {:.3} s",
                    t - since
                );
            }
            _ => {}
        }
        if k.is_multiple_of(log_every) {
            use std::fmt::Write as _;
            line.clear();
            let _ = write!(
                line,
                "{t:.6},{:.1},{:.1},{},{},{:.3},{:.3}",
                late * 1e6,
                (done - t) * 1e6,
                mode.as_str(),
                faults.bits(),
                (t - mru_at) * 1e3,
                motion.horizon * 1e3
            );
            for x in motion.eta.iter().chain(&out.u_alpha).chain(&r.alpha) {
                let _ = write!(line, ",{x:.8}");
            }
            line.push('\n');
            log.write(line.as_bytes())?;
        }
        k += 1;
        if t >= duration {
            break format!("--duration {duration} s reached");
        }
        if t - readings_at > a.idle_exit {
            break format!("no readings for {} s", a.idle_exit);
        }
    };
    log.finish()?;
    // The statistics stop at the last readings: the ticks waiting out --idle-exit after the
    // sensors fell silent would only measure the silence.
    for v in [
        &mut lateness,
        &mut compute,
        &mut mru_age,
        &mut readings_age,
        &mut horizon,
    ] {
        v.truncate(live_ticks.max(1));
    }
    let counters: Counters = input.counters();
    let n = k.max(1) as f64;
    let report = Report {
        scenario: sc.name.clone(),
        protocol,
        predictor: sc.sensors.predictor,
        rate_hz: 1.0 / dt,
        ticks: k,
        run_s: ticker.now(),
        lateness_us: Spread::of(&mut lateness, 1e6),
        compute_us: Spread::of(&mut compute, 1e6),
        overruns,
        missed_ticks: missed.count,
        kept_deadlines: rt.granted() && (missed.count + overruns) * 1000 <= k,
        missed_at_s: missed.at_s,
        realtime: rt,
        mru_age_ms: Spread::of(&mut mru_age, 1e3),
        readings_age_ms: Spread::of(&mut readings_age, 1e3),
        horizon_ms: Spread::of(&mut horizon, 1e3),
        mru_frames: counters.frames,
        mru_bad_frames: counters.bad_frames,
        mru_skipped_bytes: counters.skipped_bytes,
        mru_invalid_samples: input.invalid_samples(),
        predictor_rejected: input.predictor().rejected(),
        predictor_resets: input.predictor().resets(),
        bad_datagrams,
        fault_episodes: episodes,
        mode_share: Mode::ALL
            .iter()
            .zip(mode_ticks)
            .filter(|(_, c)| *c > 0)
            .map(|(m, c)| (m.as_str().to_string(), c as f64 / n))
            .collect(),
        stopped,
    };
    let _ = std::io::stdout().flush();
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
