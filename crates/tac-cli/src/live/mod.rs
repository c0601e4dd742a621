//! The real-time commands: `tac run` (the controller against live sensors over UDP or a
//! serial line) and `tac rig` (the simulator's vessel, crane and motors behind the same
//! interface). What they share: absolute deadlines, per-tick statistics, byte sources read on
//! their own threads.

pub mod realtime;

use serde::Serialize;
use std::io::Read;
use std::net::UdpSocket;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::{Receiver, Sender, channel};
use std::time::{Duration, Instant};

/// Ticks at a fixed period on absolute deadlines (start + k dt): a late tick does not move the
/// ones after it.
pub struct Ticker {
    start: Instant,
    /// The start on `CLOCK_MONOTONIC` (the clock `Instant` reads on Linux), s.
    #[cfg(target_os = "linux")]
    start_monotonic: f64,
    dt: f64,
    k: u64,
}

/// How long before a deadline the wait stops sleeping and spins, s: a sleep's wake-up is late
/// by tens of microseconds on a loaded machine, a short spin is not.
const SPIN: f64 = 50e-6;

#[cfg(target_os = "linux")]
fn monotonic() -> f64 {
    use nix::time::{ClockId, clock_gettime};
    clock_gettime(ClockId::CLOCK_MONOTONIC)
        .map_or(0.0, |t| t.tv_sec() as f64 + t.tv_nsec() as f64 * 1e-9)
}

impl Ticker {
    /// Starts now.
    pub fn new(dt: f64) -> Self {
        Self {
            start: Instant::now(),
            #[cfg(target_os = "linux")]
            start_monotonic: monotonic(),
            dt,
            k: 0,
        }
    }

    /// The instant it started.
    pub fn start(&self) -> Instant {
        self.start
    }

    /// Seconds since the start.
    pub fn now(&self) -> f64 {
        self.start.elapsed().as_secs_f64()
    }

    /// Sleeps until `SPIN` before `deadline` (s since the start) on the absolute clock.
    #[cfg(target_os = "linux")]
    fn sleep_until(&self, deadline: f64) {
        use nix::sys::time::TimeSpec;
        use nix::time::{ClockId, ClockNanosleepFlags, clock_nanosleep};
        let at = self.start_monotonic + deadline - SPIN;
        let secs = at.floor();
        let wake = TimeSpec::new(secs as _, ((at - secs) * 1e9) as _);
        // EINTR (a signal) only shortens the sleep: the spin below still waits the rest.
        let _ = clock_nanosleep(
            ClockId::CLOCK_MONOTONIC,
            ClockNanosleepFlags::TIMER_ABSTIME,
            &wake,
        );
    }

    #[cfg(not(target_os = "linux"))]
    fn sleep_until(&self, deadline: f64) {
        let ahead = deadline - SPIN - self.now();
        if ahead > 0.0 {
            std::thread::sleep(Duration::from_secs_f64(ahead));
        }
    }

    /// Waits for the next deadline: asleep on the absolute clock until `SPIN` before it, then
    /// spinning. If it wakes so late that later deadlines have passed too, those ticks are
    /// missed: the next deadline is the first still ahead. Returns how late it woke for the
    /// newest passed deadline (s) and how many deadlines it missed.
    ///
    /// Missing ticks instead of running them in a burst: a burst would run the controller
    /// several times on the same sensor data within microseconds.
    pub fn wait(&mut self) -> (f64, u64) {
        let deadline = self.k as f64 * self.dt;
        if deadline - self.now() > SPIN {
            self.sleep_until(deadline);
        }
        while self.now() < deadline {
            std::hint::spin_loop();
        }
        let now = self.now();
        let passed = ((now - deadline) / self.dt).floor().max(0.0) as u64;
        self.k += 1 + passed;
        (now - (deadline + passed as f64 * self.dt), passed)
    }

    /// Moves the next deadline to the first one not yet passed (after a wait outside the
    /// loop), without moving the clock.
    pub fn skip_to_now(&mut self) {
        self.k = (self.now() / self.dt).ceil() as u64;
    }

    /// The deadline of the tick after the one last waited for, s since the start.
    pub fn next_deadline(&self) -> f64 {
        self.k as f64 * self.dt
    }
}

/// The times (s) of up to [`Moments::KEPT`] events and how many there were, for a report
/// that names every missed deadline without growing without bound.
#[derive(Debug, Clone, Default, Serialize, PartialEq)]
pub struct Moments {
    /// How many.
    pub count: u64,
    /// The first [`Moments::KEPT`] of them, s since the start.
    pub at_s: Vec<f64>,
}

impl Moments {
    /// How many times are kept.
    pub const KEPT: usize = 1000;

    /// `n` events at `t` (s).
    pub fn add(&mut self, t: f64, n: u64) {
        self.count += n;
        for _ in 0..n {
            if self.at_s.len() < Self::KEPT {
                self.at_s.push(t);
            }
        }
    }
}

/// The real-time options `tac run` and `tac rig` share.
#[derive(clap::Args, Debug, Clone)]
pub struct RealTimeArgs {
    /// SCHED_FIFO priority of the loop's thread (1-99).
    #[arg(long, default_value_t = 50)]
    pub priority: u8,
    /// The CPU to pin the loop to (absent: `tac run` the last one it may use, `tac rig` the
    /// first).
    #[arg(long)]
    pub cpu: Option<usize>,
}

/// p50, p99 and the largest of a set of per-tick values, in the unit they are scaled to.
#[derive(Debug, Clone, Copy, Default, Serialize, PartialEq)]
pub struct Spread {
    /// Median.
    pub p50: f64,
    /// 99th percentile.
    pub p99: f64,
    /// Largest.
    pub max: f64,
}

impl Spread {
    /// Of `values`, times `scale` (e.g. 1e6 for us).
    pub fn of(values: &mut [f64], scale: f64) -> Self {
        values.sort_by(f64::total_cmp);
        let at = |q: f64| {
            values
                .get(((values.len() as f64 - 1.0) * q).round() as usize)
                .map_or(0.0, |v| v * scale)
        };
        Self {
            p50: at(0.5),
            p99: at(0.99),
            max: at(1.0),
        }
    }
}

/// Bytes that arrived, and when (s on the receiver's [`Ticker`] clock).
pub type Arrival = (f64, Vec<u8>);

/// Reads a byte source on its own thread until `stop` is set: each read goes to the channel
/// with its arrival time. `clock` is the receiver's start instant.
pub struct Source {
    /// The received bytes.
    pub rx: Receiver<Arrival>,
    stop: Arc<AtomicBool>,
}

impl Drop for Source {
    fn drop(&mut self) {
        self.stop.store(true, Ordering::Relaxed);
    }
}

/// Where a byte stream comes from.
#[derive(Debug, Clone)]
pub enum Endpoint {
    /// UDP datagrams to this local address.
    Udp(std::net::SocketAddr),
    /// A serial line (or any character device or FIFO), configured beforehand, e.g.
    /// `stty -F /dev/ttyUSB0 115200 raw`.
    Serial(std::path::PathBuf),
}

impl std::str::FromStr for Endpoint {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        if let Some(a) = s.strip_prefix("udp:") {
            a.parse()
                .map(Endpoint::Udp)
                .map_err(|e| format!("`{s}`: not an address (udp:HOST:PORT): {e}"))
        } else if let Some(p) = s.strip_prefix("serial:") {
            Ok(Endpoint::Serial(p.into()))
        } else {
            Err(format!("`{s}`: expected udp:HOST:PORT or serial:PATH"))
        }
    }
}

impl Source {
    /// Starts reading `from`; arrival times on the clock of `start`.
    pub fn open(from: &Endpoint, start: Instant) -> std::io::Result<Self> {
        let stop = Arc::new(AtomicBool::new(false));
        let (tx, rx) = channel();
        let flag = stop.clone();
        match from {
            Endpoint::Udp(addr) => {
                let sock = UdpSocket::bind(addr)?;
                sock.set_read_timeout(Some(Duration::from_millis(50)))?;
                std::thread::spawn(move || udp_loop(&sock, &tx, &flag, start));
            }
            Endpoint::Serial(path) => {
                // Opened on the reading thread: a FIFO's open waits for its writer.
                let path = path.clone();
                std::thread::spawn(move || {
                    if let Ok(file) = std::fs::File::open(&path) {
                        serial_loop(file, &tx, &flag, start);
                    } else {
                        eprintln!("tac: cannot open {}", path.display());
                    }
                });
            }
        }
        Ok(Self { rx, stop })
    }

    /// Everything that arrived since the last call.
    pub fn drain(&self) -> impl Iterator<Item = Arrival> + '_ {
        self.rx.try_iter()
    }
}

fn udp_loop(sock: &UdpSocket, tx: &Sender<Arrival>, stop: &AtomicBool, start: Instant) {
    let mut buf = [0u8; 2048];
    while !stop.load(Ordering::Relaxed) {
        if let Ok((n, _)) = sock.recv_from(&mut buf) {
            let t = start.elapsed().as_secs_f64();
            if tx.send((t, buf[..n].to_vec())).is_err() {
                return;
            }
        }
    }
}

fn serial_loop(mut file: std::fs::File, tx: &Sender<Arrival>, stop: &AtomicBool, start: Instant) {
    let mut buf = [0u8; 512];
    while !stop.load(Ordering::Relaxed) {
        match file.read(&mut buf) {
            Ok(0) => std::thread::sleep(Duration::from_millis(1)),
            Ok(n) => {
                let t = start.elapsed().as_secs_f64();
                if tx.send((t, buf[..n].to_vec())).is_err() {
                    return;
                }
            }
            Err(_) => return,
        }
    }
}
