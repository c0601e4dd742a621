//! `tac`: the TAC crane-head command-line program.

/// println! that does not panic when stdout is closed (e.g. piped into `head`): output is
/// best effort, the run goes on and its files are still written.
/// Prints a line on stdout; a failed write (a closed pipe, a full disk) is remembered and
/// makes the program exit non-zero.
macro_rules! say {
    ($($arg:tt)*) => {{
        use std::io::Write as _;
        if let Err(e) = writeln!(std::io::stdout().lock(), $($arg)*) {
            $crate::stdout_failed(e);
        }
    }};
}

mod commands;
mod live;
mod plot;
mod write;

use clap::{Parser, Subcommand};
use commands::{fmu, operability, paper, rig, run, simulate, sweep, view, workspace};
use std::process::ExitCode;

/// Control software for a three-axis motion-compensated crane head (a Delta robot at a crane's
/// jib tip): kinematics, workspace and simulation of Henriksen et al. (2016).
#[derive(Parser)]
#[command(version, about, long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// The main job: the paper's case end to end. Prints the key figures of the TAC geometry at
    /// the home point and of the crane in the eq. (60) pose, runs the paper's scenario (section
    /// 10; see `tac preset`) and writes Figs. 8-12, then sweeps H_s 0.5-5.0 m to find where the
    /// workspace saturates, against the paper's 3.0 m.
    Paper(paper::PaperArgs),
    /// Workspace analysis of the Table 4 TAC (paper section 6): the paper's grid-and-hull
    /// method for each step, the exact reachable volume, the conservative runtime hull, the home
    /// point x_d, and a 3D figure.
    Workspace(workspace::WorkspaceArgs),
    /// Runs one closed-loop simulation: the paper's scenario, or a TOML scenario FILE (keys as in
    /// `tac preset`; a file states only what differs from the paper's). Writes series.csv,
    /// metrics.json, scenario.toml (every key, to reproduce the run) and the figures.
    Simulate(simulate::SimulateArgs),
    /// Runs a scenario (the paper's, or FILE) over significant wave heights, peak periods,
    /// headings and seeds in parallel; prints the metrics table and finds the H_s at which the
    /// workspace saturates. Writes sweep.csv, sweep.json and sweep.png.
    Sweep(sweep::SweepArgs),
    /// Operability of a scenario (the paper's, or FILE) at a site: every cell of the scatter
    /// diagram at every heading screened in the frequency domain, the cells near a limit
    /// simulated with several seeds; prints the percentage of time operable per heading and
    /// writes cells.csv, limits.csv, operability.json and the figures.
    Operability(operability::OperabilityArgs),
    /// Prints the paper's scenario as TOML: a template for your own.
    Preset,
    /// The controller in real time (Linux): the MRU stream (UDP or a serial line, in the
    /// scenario's `sensors.protocol`), joint and crane readings over UDP, motor commands out
    /// over UDP, at the control rate on absolute deadlines; writes log.csv and report.json
    /// (tick jitter, overruns, sensor staleness, faults).
    Run(run::RunArgs),
    /// The simulator's vessel, crane and motors in real time behind `tac run`'s interface: the
    /// MRU stream in a chosen protocol, readings out, commands in, over UDP on 127.0.0.1 by
    /// default; writes e_c and e_s in metrics.json.
    Rig(rig::RigArgs),
    /// A run in 3D: writes view.html from an output folder of `tac simulate` (its
    /// scenario.toml and series file): the vessel, crane, TAC arms and plate, wire and load,
    /// workspace hull, target and trails, with a time slider, play, speed, a camera that can
    /// follow the TCP, the readout at the cursor and plots of e_c and e_s. One file, offline.
    View(view::ViewArgs),
    /// The scenario's controller or plant as an FMI co-simulation FMU (FMI 3.0, or 2.0 with
    /// --fmi 2): model description, this platform's shared library, the scenario and
    /// documentation in one .fmu, for FMPy, libcosim and the other FMI tools.
    Fmu(fmu::FmuArgs),
}

/// The first error writing to stdout, if any.
static STDOUT_ERROR: std::sync::OnceLock<String> = std::sync::OnceLock::new();

fn stdout_failed(e: std::io::Error) {
    let _ = STDOUT_ERROR.set(e.to_string());
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let (name, result) = match &cli.command {
        Command::Workspace(args) => ("workspace", workspace::workspace_cmd(args)),
        Command::Paper(args) => ("paper", paper::paper_cmd(args)),
        Command::Simulate(args) => ("simulate", simulate::simulate_cmd(args)),
        Command::Sweep(args) => ("sweep", sweep::sweep_cmd(args)),
        Command::Operability(args) => ("operability", operability::operability_cmd(args)),
        Command::Run(args) => ("run", run::run_cmd(args)),
        Command::Rig(args) => ("rig", rig::rig_cmd(args)),
        Command::View(args) => ("view", view::view_cmd(args)),
        Command::Fmu(args) => ("fmu", fmu::fmu_cmd(args)),
        Command::Preset => {
            commands::preset();
            ("preset", Ok(()))
        }
    };
    let flushed = std::io::Write::flush(&mut std::io::stdout());
    if let Err(e) = flushed {
        stdout_failed(e);
    }
    match (result, STDOUT_ERROR.get()) {
        (Ok(()), None) => ExitCode::SUCCESS,
        (Ok(()), Some(e)) => {
            eprintln!("tac {name}: cannot write to standard output: {e}");
            ExitCode::FAILURE
        }
        (Err(e), _) => {
            eprintln!("tac {name}: {e}");
            ExitCode::FAILURE
        }
    }
}
