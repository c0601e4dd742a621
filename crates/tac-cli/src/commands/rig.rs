//! `tac rig`: the simulator's vessel, crane, motors and sensors in real time behind the
//! runner's interface, for testing `tac run` (or a firmware) end to end with no hardware.
//!
//! Every control tick (absolute deadlines): the plant's half of the tick
//! (`Simulation::sense`: the vessel at t, the MRU model with its rate, delay, noise and faults,
//! the encoders), a new MRU sample written in the scenario's `sensors.protocol`
//! (`tac_io::Wire`, the MRU mounted as `sensors.mru_lever_arm_m` / `mru_mounting_deg` say) to
//! `--mru-to`, the readings datagram to `--readings-to`; then the newest commands datagram
//! from `--commands-on` drives the motors and the crane's servos over the tick
//! (`Simulation::actuate`). The sea stands still (the t = 0 pose sent every 10 ms) until the
//! first command arrives, so that rig and offline simulation see the same waves. At the end:
//! e_c and e_s (eq. 61) over t >= `settle`, in `metrics.json`.

use crate::live::realtime::{self, RealTime};
use crate::live::{Moments, RealTimeArgs, Spread, Ticker};
use crate::write::outdir::RunDir;
use serde::Serialize;
use std::net::{SocketAddr, UdpSocket};
use std::path::PathBuf;
use tac_io::datagram::{Commands, Readings};
use tac_io::{MAX_FRAME, Mounting, Wire};
use tac_sim::{MruProtocol, Scenario, Sensed, Simulation};

use super::{Res, live_scenario};

/// `tac rig` options.
#[derive(clap::Args)]
pub struct RigArgs {
    /// A TOML scenario (its `sensors.protocol` is the MRU's stream); absent: the paper's with
    /// TSS1.
    pub file: Option<PathBuf>,
    /// Simulated (and wall-clock) time after the first command, s.
    #[arg(long)]
    pub duration: Option<f64>,
    /// The MRU stream's protocol, instead of the scenario's.
    #[arg(long)]
    pub protocol: Option<String>,
    /// Where the MRU stream goes.
    #[arg(long, default_value = "127.0.0.1:47001")]
    pub mru_to: SocketAddr,
    /// Where the readings datagrams go.
    #[arg(long, default_value = "127.0.0.1:47002")]
    pub readings_to: SocketAddr,
    /// Where the commands datagrams come in.
    #[arg(long, default_value = "127.0.0.1:47003")]
    pub commands_on: SocketAddr,
    /// Longest wait for the first command, s.
    #[arg(long, default_value_t = 30.0)]
    pub wait: f64,
    /// Stop when no command has come for this long, s.
    #[arg(long, default_value_t = 1.0)]
    pub idle_exit: f64,
    /// Output folder.
    #[arg(long, default_value = "out/rig")]
    pub out: PathBuf,
    #[command(flatten)]
    pub realtime: RealTimeArgs,
}

/// What `metrics.json` holds.
#[derive(Debug, Serialize)]
struct RigMetrics {
    scenario: String,
    protocol: &'static str,
    duration_s: f64,
    settle_s: f64,
    e_c_rms_m: f64,
    e_c_max_m: f64,
    e_s_rms_m: f64,
    ticks: u64,
    mru_frames_sent: u64,
    commands_received: u64,
    bad_datagrams: u64,
    /// Ticks run on the previous tick's (or an older) command.
    ticks_without_new_command: u64,
    /// When (the first 1000), s.
    without_new_command_at_s: Vec<f64>,
    /// Deadlines passed while the rig was late (their plant ticks ran at the next wake).
    missed_deadlines: u64,
    /// When (the first 1000), s.
    missed_at_s: Vec<f64>,
    /// What the system granted the rig's loop.
    realtime: RealTime,
    /// How late the rig's ticks woke, us.
    lateness_us: Spread,
    /// Why it stopped.
    stopped: String,
}

pub fn rig_cmd(a: &RigArgs) -> Res<()> {
    let sc = scenario(a)?;
    let (wire, mounting, _) = sc
        .mru_wire()
        .ok_or("sensors.protocol = \"ideal\": a rig sends a real protocol (--protocol)")?;
    let name = sc.sensors.protocol.as_str();
    // The plant's MRU model (rate, delay, noise, faults) gives the samples; the rig writes them.
    let mut plant = sc.clone();
    plant.sensors.protocol = MruProtocol::Ideal;
    plant.sensors.predictor = false;
    let mut sim = plant.resolve()?;
    let dt = sim.dt();
    let link = Link {
        out: UdpSocket::bind("127.0.0.1:0")?,
        commands: UdpSocket::bind(a.commands_on)?,
        wire,
        mounting,
        mru_to: a.mru_to,
        readings_to: a.readings_to,
    };
    link.commands.set_nonblocking(true)?;
    let mut m = Stats::default();
    let Some(first) = sim.sense()? else {
        return Err("the scenario's duration is zero".into());
    };
    println!(
        "tac rig: {} ({name} to {}, readings to {}, commands on {}); waiting for the first command",
        sc.name, a.mru_to, a.readings_to, a.commands_on
    );
    let cmd = first_command(&link, &first, &mut m, a)?;
    let rt = realtime::enter(a.realtime.priority, a.realtime.cpu.or(Some(0)));
    println!("tac rig: real time: {}", rt.summary());
    let mut lateness = Vec::new();
    let stopped = run_plant(
        &mut sim,
        &link,
        (first, cmd),
        &mut m,
        &mut lateness,
        (&sc, a),
    )?;
    let metrics = m.finish(&sc, name, Spread::of(&mut lateness, 1e6), stopped, &rt);
    print_summary(&metrics, dt);
    let dir = RunDir::begin(&a.out)?;
    dir.write("metrics.json", serde_json::to_string_pretty(&metrics)?)?;
    let toml = sc.to_toml();
    dir.write("scenario.toml", &toml)?;
    dir.commit("rig", Some((&toml, sc.seed)))?;
    println!(
        "wrote {}/{{metrics.json, scenario.toml, manifest.json}}",
        a.out.display()
    );
    Ok(())
}

/// The scenario of `a` ([`live_scenario`]), its duration overridden.
fn scenario(a: &RigArgs) -> Res<Scenario> {
    let mut sc = live_scenario(a.file.as_deref(), a.protocol.as_deref())?;
    if let Some(d) = a.duration {
        sc.duration = d;
    }
    Ok(sc)
}

/// The rig's sockets and the MRU's wire.
struct Link {
    out: UdpSocket,
    commands: UdpSocket,
    wire: Wire,
    mounting: Mounting,
    mru_to: SocketAddr,
    readings_to: SocketAddr,
}

impl Link {
    /// Sends the tick's readings, and with `mru` the MRU's frame of it.
    fn send(&self, s: &Sensed, m: &mut Stats, mru: bool) -> Res<()> {
        if mru {
            let mut frame = [0u8; MAX_FRAME];
            let view = self.mounting.sensor_view(&s.inputs.eta, &s.inputs.nu);
            let n = self.wire.encode(&view, s.t, &mut frame);
            self.out.send_to(&frame[..n], self.mru_to)?;
            m.mru_frames += 1;
        }
        let r = Readings {
            sequence: s.inputs.encoder_sequence,
            t: s.t,
            alpha: s.inputs.alpha,
            beta: s.inputs.beta,
            beta_dot: s.inputs.beta_dot,
        };
        self.out.send_to(&r.encode(), self.readings_to)?;
        Ok(())
    }
}

/// Waiting: the t = 0 pose every 10 ms, until a command comes.
fn first_command(link: &Link, first: &Sensed, m: &mut Stats, a: &RigArgs) -> Res<Commands> {
    let waited = std::time::Instant::now();
    loop {
        link.send(first, m, true)?;
        if let Some(c) = newest_command(&link.commands, m, None) {
            return Ok(c);
        }
        if waited.elapsed().as_secs_f64() > a.wait {
            return Err(format!("no command on {} within {} s", a.commands_on, a.wait).into());
        }
        std::thread::sleep(std::time::Duration::from_millis(10));
    }
}

/// The plant in real time until the scenario ends or the commands stop; gives why it stopped.
/// The plant keeps the wall clock: ticks missed by a late wake still run, on the last command;
/// the sensors are sent once, for the newest tick.
fn run_plant(
    sim: &mut Simulation,
    link: &Link,
    (mut sensed, mut cmd): (Sensed, Commands),
    m: &mut Stats,
    lateness: &mut Vec<f64>,
    (sc, a): (&Scenario, &RigArgs),
) -> Res<String> {
    let mut ticker = Ticker::new(sim.dt());
    let mut last_mru = u32::MAX;
    let mut last_command = ticker.now();
    loop {
        let (late, missed) = ticker.wait();
        lateness.push(late);
        m.missed.add(ticker.now(), missed);
        for i in 0..=missed {
            if i == missed {
                link.send(&sensed, m, sensed.inputs.mru_sequence != last_mru)?;
                last_mru = sensed.inputs.mru_sequence;
                match newest_command(&link.commands, m, Some(cmd.sequence)) {
                    Some(c) => {
                        cmd = c;
                        last_command = ticker.now();
                    }
                    None => m.stale.add(ticker.now(), 1),
                }
                if ticker.now() - last_command > a.idle_exit {
                    return Ok(format!("no command for {} s", a.idle_exit));
                }
            }
            if sensed.t >= sc.settle {
                m.add(&sensed);
            }
            sim.actuate(&cmd.u_alpha, &cmd.beta_dot_cmd);
            match sim.sense()? {
                Some(s) => sensed = s,
                None => return Ok("the scenario's duration reached".to_string()),
            }
        }
    }
}

/// The run's summary line on stdout.
fn print_summary(metrics: &RigMetrics, dt: f64) {
    println!(
        "tac rig: e_c RMS {:.2} mm (max {:.2} mm), e_s RMS {:.1} mm over {:.1} s ({}); {} MRU frames, {} commands ({} ticks without a new one, {} bad datagrams, {} deadlines missed); late p50 {:.0} us, p99 {:.0} us, max {:.0} us",
        metrics.e_c_rms_m * 1e3,
        metrics.e_c_max_m * 1e3,
        metrics.e_s_rms_m * 1e3,
        metrics.ticks as f64 * dt,
        metrics.stopped,
        metrics.mru_frames_sent,
        metrics.commands_received,
        metrics.ticks_without_new_command,
        metrics.bad_datagrams,
        metrics.missed_deadlines,
        metrics.lateness_us.p50,
        metrics.lateness_us.p99,
        metrics.lateness_us.max
    );
}

fn newest_command(sock: &UdpSocket, m: &mut Stats, after: Option<u32>) -> Option<Commands> {
    let mut buf = [0u8; 256];
    let mut newest: Option<Commands> = None;
    while let Ok(n) = sock.recv(&mut buf) {
        match Commands::decode(&buf[..n]) {
            Ok(c) if after.is_none_or(|a| c.sequence != a) => {
                m.commands += 1;
                newest = Some(c);
            }
            Ok(_) => {}
            Err(_) => m.bad += 1,
        }
    }
    newest
}

#[derive(Default)]
struct Stats {
    e_c2: f64,
    e_c_max: f64,
    e_s2: f64,
    n: u64,
    mru_frames: u64,
    commands: u64,
    bad: u64,
    stale: Moments,
    missed: Moments,
}

impl Stats {
    fn add(&mut self, s: &tac_sim::Sensed) {
        let (e_c, e_s) = (s.e_c_n().norm(), s.e_s_n().norm());
        self.e_c2 += e_c * e_c;
        self.e_c_max = self.e_c_max.max(e_c);
        self.e_s2 += e_s * e_s;
        self.n += 1;
    }

    fn finish(
        &self,
        sc: &Scenario,
        protocol: &'static str,
        lateness_us: Spread,
        stopped: String,
        realtime: &RealTime,
    ) -> RigMetrics {
        let n = self.n.max(1) as f64;
        RigMetrics {
            scenario: sc.name.clone(),
            protocol,
            duration_s: sc.duration,
            settle_s: sc.settle,
            e_c_rms_m: (self.e_c2 / n).sqrt(),
            e_c_max_m: self.e_c_max,
            e_s_rms_m: (self.e_s2 / n).sqrt(),
            ticks: self.n,
            mru_frames_sent: self.mru_frames,
            commands_received: self.commands,
            bad_datagrams: self.bad,
            ticks_without_new_command: self.stale.count,
            without_new_command_at_s: self.stale.at_s.clone(),
            missed_deadlines: self.missed.count,
            missed_at_s: self.missed.at_s.clone(),
            realtime: realtime.clone(),
            lateness_us,
            stopped,
        }
    }
}
