//! `tac run` against `tac rig` on 127.0.0.1 in real time (issue 18): e_c against the offline
//! simulation of the same scenario, the MRU stream in TSS1 and in KM Binary; the runner's
//! fault handling; MRU input from a serial line (a FIFO). Every process is bounded in time and
//! stops by itself; the tests run one at a time (real time on a shared machine).

use std::net::UdpSocket;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::sync::Mutex;
use std::time::{Duration, Instant};
use tac_sim::{Scenario, simulate};

static ONE_AT_A_TIME: Mutex<()> = Mutex::new(());

fn tac() -> Command {
    Command::new(env!("CARGO_BIN_EXE_tac"))
}

/// Starts a command with its output captured.
trait Spawned {
    fn spawned(&mut self) -> Child;
}

impl Spawned for Command {
    fn spawned(&mut self) -> Child {
        self.stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap()
    }
}

fn scratch(name: &str) -> PathBuf {
    let d = Path::new(env!("CARGO_TARGET_TMPDIR")).join(name);
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// A free UDP port on 127.0.0.1.
fn port() -> String {
    let s = UdpSocket::bind("127.0.0.1:0").unwrap();
    format!("127.0.0.1:{}", s.local_addr().unwrap().port())
}

/// Waits for a child at most `limit`; kills it beyond.
fn finish(mut c: Child, limit: Duration, what: &str) -> String {
    let start = Instant::now();
    loop {
        if let Some(status) = c.try_wait().unwrap() {
            let mut out = String::new();
            use std::io::Read;
            c.stdout.take().unwrap().read_to_string(&mut out).unwrap();
            let mut err = String::new();
            c.stderr.take().unwrap().read_to_string(&mut err).unwrap();
            assert!(status.success(), "{what} failed: {out}\n{err}");
            return format!("{out}{err}");
        }
        if start.elapsed() > limit {
            let _ = c.kill();
            panic!("{what} did not stop within {limit:?}");
        }
        std::thread::sleep(Duration::from_millis(50));
    }
}

fn json(path: &Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

/// Rig and runner on fresh ports; the rig's metrics and the runner's report.
fn live(
    dir: &Path,
    scenario: &Path,
    runner_args: &[&str],
) -> (serde_json::Value, serde_json::Value, String) {
    let (mru, readings, commands) = (port(), port(), port());
    let rig = tac()
        .arg("rig")
        .arg(scenario)
        .args([
            "--mru-to",
            &mru,
            "--readings-to",
            &readings,
            "--commands-on",
            &commands,
            "--wait",
            "20",
        ])
        .arg("--out")
        .arg(dir.join("rig"))
        .spawned();
    std::thread::sleep(Duration::from_millis(300));
    let run = tac()
        .arg("run")
        .arg(scenario)
        .args([
            "--mru",
            &format!("udp:{mru}"),
            "--readings-on",
            &readings,
            "--commands-to",
            &commands,
        ])
        .args(runner_args)
        .arg("--out")
        .arg(dir.join("run"))
        .spawned();
    let limit = Duration::from_secs(150);
    let run_out = finish(run, limit, "tac run");
    finish(rig, limit, "tac rig");
    (
        json(&dir.join("rig/metrics.json")),
        json(&dir.join("run/report.json")),
        run_out,
    )
}

/// The paper's scenario at H_s 2 m over `duration` s, the first 5 s not evaluated (e_c is
/// compared with the offline run of the same seed, so the comparison needs no long average),
/// an MRU at 100 Hz 10 ms late in `protocol`, the predictor on.
fn scenario(dir: &Path, protocol: &str, duration: f64, extra: &str) -> (PathBuf, Scenario) {
    let text = format!(
        "name = \"live-{protocol}\"\nduration = {duration:.1}\nsettle = 5.0\n[sea]\nhs = 2.0\n[sensors]\nmru_rate_hz = 100.0\ndelay = 0.01\npredictor = true\nprotocol = \"{protocol}\"\nmru_lever_arm_m = [8.0, 3.0, -10.0]\n{extra}"
    );
    let path = dir.join("scenario.toml");
    std::fs::write(&path, &text).unwrap();
    (path.clone(), Scenario::from_file(&path).unwrap())
}

/// Why a live run cannot be compared with the offline one, from what the runner and the rig
/// report: the runner says it did not keep its deadlines (the system refused it what it asked
/// for, or more than one tick in a thousand was missed or overran), the rig was refused what
/// it asked for or missed more than one deadline in a thousand, or the rig went without a new
/// command on more than 1 % of its ticks. `None`: both held.
fn not_held(run: &serde_json::Value, rig: &serde_json::Value) -> Option<String> {
    let mut why = Vec::new();
    for (who, r) in [("runner", run), ("rig", rig)] {
        for (k, v) in r["realtime"].as_object().into_iter().flatten() {
            if v["ok"] != true {
                why.push(format!("{who}: {k}: {}", v["what"]));
            }
        }
    }
    if run["kept_deadlines"] != true {
        why.push(format!(
            "runner: {} of {} ticks missed (first at {} s), {} overruns",
            run["missed_ticks"], run["ticks"], run["missed_at_s"][0], run["overruns"]
        ));
    }
    let count = |key: &str| rig[key].as_u64().unwrap_or(u64::MAX);
    let ticks = rig["ticks"].as_u64().unwrap_or(0);
    if count("missed_deadlines").saturating_mul(1000) > ticks {
        why.push(format!(
            "rig: {} of {ticks} deadlines missed (first at {} s)",
            rig["missed_deadlines"], rig["missed_at_s"][0]
        ));
    }
    if count("ticks_without_new_command").saturating_mul(100) > ticks {
        why.push(format!(
            "rig: {} of {ticks} ticks without a new command (first at {} s)",
            rig["ticks_without_new_command"], rig["without_new_command_at_s"][0]
        ));
    }
    (!why.is_empty()).then(|| why.join("; "))
}

/// Where a live test that could not be judged says so, for the test command to print: a
/// passing test's output is not shown, and such a pass must not be silent.
fn report_not_judged(test: &str, why: &str) {
    let line = format!("{test}: not judged: the host did not hold the deadlines: {why}\n");
    eprint!("{line}");
    let path = Path::new(env!("CARGO_TARGET_TMPDIR")).join("live-not-judged.txt");
    let mut f = std::fs::OpenOptions::new()
        .create(true)
        .append(true)
        .open(path)
        .unwrap();
    use std::io::Write;
    f.write_all(line.as_bytes()).unwrap();
}

/// The runner against the rig, judged by what they report (issue 31: the verdict depended on
/// how busy the machine was). Both ask for locked memory, SCHED_FIFO and a CPU each and wait
/// on absolute deadlines; when they say they held them, e_c must be within 1.2x of the offline
/// simulation; when they say they did not, the test says precisely why, and judges only that
/// e_c stays within 2x while at most 3 % of the ticks were missed or left without a command.
#[test]
fn runner_against_rig_matches_the_offline_simulation() {
    let _one = ONE_AT_A_TIME.lock().unwrap_or_else(|e| e.into_inner());
    for protocol in ["tss1", "kmbinary"] {
        let dir = scratch(&format!("live-{protocol}"));
        let (path, sc) = scenario(&dir, protocol, 25.0, "");
        let offline = simulate(&sc, &mut |_| {}).unwrap().metrics.e_c.norm.rms;
        let (rig, run, _) = live(&dir, &path, &[]);
        let e_c = rig["e_c_rms_m"].as_f64().unwrap();
        eprintln!(
            "{protocol}: e_c RMS live {:.2} mm, offline {:.2} mm ({:.3}x); runner late p99 {} us, {} ticks missed, {} overruns; rig {} ticks without a new command, {} deadlines missed",
            e_c * 1e3,
            offline * 1e3,
            e_c / offline,
            run["lateness_us"]["p99"],
            run["missed_ticks"],
            run["overruns"],
            rig["ticks_without_new_command"],
            rig["missed_deadlines"]
        );
        assert!(rig["ticks"].as_u64().unwrap() >= 20_000, "20 s evaluated");
        assert_eq!(run["mru_bad_frames"], 0);
        assert!(
            run["mru_frames"].as_u64().unwrap() >= 2400,
            "an MRU frame every 10 ms"
        );
        if let Some(why) = not_held(&run, &rig) {
            // Deadlines missed now and then must cost little: a compensation that falls apart
            // on them is a defect, not a busy host (regression: a KM Binary frame delayed to
            // just before the next derailed the predictor, e_c 13-132x the offline run's with
            // 0.9-3.7 % of the ticks missed; 0.98-1.22x since).
            let share = |r: &serde_json::Value, k: &str, of: &str| {
                r[k].as_f64().unwrap_or(f64::INFINITY) / r[of].as_f64().unwrap_or(0.0)
            };
            let missed = share(&run, "missed_ticks", "ticks");
            let stale = share(&rig, "ticks_without_new_command", "ticks");
            if missed <= 0.03 && stale <= 0.03 {
                assert!(
                    e_c <= 2.0 * offline,
                    "{protocol}: {e_c} against {offline} with {:.1} % of the runner's ticks \
                     missed and {:.1} % of the rig's without a new command",
                    100.0 * missed,
                    100.0 * stale
                );
            }
            report_not_judged(&format!("runner_against_rig ({protocol})"), &why);
            continue;
        }
        assert!(
            e_c <= 1.2 * offline && e_c >= offline / 1.2,
            "{protocol}: {e_c} against {offline} with the deadlines held"
        );
    }
}

#[test]
fn a_long_mru_dropout_turns_compensation_off() {
    let _one = ONE_AT_A_TIME.lock().unwrap_or_else(|e| e.into_inner());
    let dir = scratch("live-dropout");
    let (path, _) = scenario(
        &dir,
        "em3000",
        16.0,
        "[[faults]]\nkind = \"dropout\"\nstart = 6.0\nduration = 0.5\n[[faults]]\nkind = \"dropout\"\nstart = 10.0\nduration = 3.0\n",
    );
    let (_, run, out) = live(&dir, &path, &["--duration", "16", "--fault-timeout", "1.5"]);
    // The short dropout: held and resumed; the long one: off after 1.5 s, and off it stays.
    assert!(out.contains("fault MRU_STALE (holding)"), "{out}");
    assert!(out.contains("fault cleared"), "{out}");
    assert!(out.contains("compensation off"), "{out}");
    assert!(run["fault_episodes"].as_u64().unwrap() >= 2, "{run}");
    // Off from the fault hold: the joints held, idle to the end (log.csv's mode column, 100 Hz).
    let log = std::fs::read_to_string(dir.join("run/log.csv")).unwrap();
    let modes: Vec<&str> = log
        .lines()
        .skip(1)
        .map(|l| l.split(',').nth(3).unwrap())
        .collect();
    let off_from = modes.iter().rposition(|&m| m != "idle").unwrap() + 1;
    assert!(
        modes[..off_from].contains(&"compensating"),
        "compensated before the fault"
    );
    assert!(
        modes.len() - off_from > 200,
        "idle for the last 2 s: {}",
        modes.len() - off_from
    );
}

#[test]
fn mru_bytes_from_a_serial_line() {
    // A FIFO stands in for the tty: the test writes TSS1 frames into it and sends the readings
    // datagrams itself; the runner decodes every frame.
    let _one = ONE_AT_A_TIME.lock().unwrap_or_else(|e| e.into_inner());
    let dir = scratch("live-serial");
    let fifo = dir.join("mru.fifo");
    assert!(
        Command::new("mkfifo")
            .arg(&fifo)
            .status()
            .unwrap()
            .success()
    );
    let (readings, commands) = (port(), port());
    let cmd_sock = UdpSocket::bind(&commands).unwrap();
    cmd_sock
        .set_read_timeout(Some(Duration::from_millis(1)))
        .unwrap();
    let run = tac()
        .args(["run", "--protocol", "tss1", "--duration", "3"])
        .arg("--mru")
        .arg(format!("serial:{}", fifo.display()))
        .args(["--readings-on", &readings, "--commands-to", &commands])
        .arg("--out")
        .arg(dir.join("run"))
        .spawned();
    let writer = {
        let fifo = fifo.clone();
        std::thread::spawn(move || {
            use std::io::Write;
            let mut f = std::fs::OpenOptions::new().write(true).open(&fifo).unwrap();
            for k in 0..200 {
                let heave = 0.3 * (k as f64 * 0.05).sin();
                let _ = f.write_all(&tac_io::tss1::encode(heave, 0.01, -0.005, 0.0));
                std::thread::sleep(Duration::from_millis(10));
            }
        })
    };
    let sock = UdpSocket::bind("127.0.0.1:0").unwrap();
    let alpha = tac_kinematics::TacGeometry::<f64>::table4()
        .ipk(
            &tac_control::ControllerConfig::table4(1e-3, tac_kinematics::workspace::table4::hull())
                .home(tac_kinematics::workspace::table4::X_D)
                .unwrap(),
        )
        .unwrap();
    let mut got = 0;
    for k in 0..3500u32 {
        let r = tac_io::datagram::Readings {
            sequence: k,
            t: k as f64 * 1e-3,
            alpha: alpha.into(),
            beta: [
                -90f64.to_radians(),
                -45f64.to_radians(),
                -45f64.to_radians(),
            ],
            beta_dot: [0.0; 3],
        };
        let _ = sock.send_to(&r.encode(), &readings);
        let mut buf = [0u8; 128];
        if cmd_sock.recv(&mut buf).is_ok() && tac_io::datagram::Commands::decode(&buf[..74]).is_ok()
        {
            got += 1;
        }
        std::thread::sleep(Duration::from_micros(900));
    }
    writer.join().unwrap();
    finish(run, Duration::from_secs(30), "tac run");
    let report = json(&dir.join("run/report.json"));
    assert_eq!(report["mru_frames"], 200, "{report}");
    assert_eq!(report["mru_bad_frames"], 0);
    assert!(got > 1000, "commands received: {got}");
}
