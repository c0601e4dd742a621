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

mod formats;
mod live;
mod netcdf;
mod operability;
mod outdir;
mod output;
mod plot;
mod sim;

use clap::{Parser, Subcommand};
use plot::workspace_figure;
use std::process::ExitCode;
use tac_kinematics::TacGeometry;
use tac_kinematics::crane::ElbowCrane;
use tac_kinematics::workspace::table4;
use tac_workspace::{
    AnalysisOptions, ConservativeParams, GeometryReport, analyse, boundary_samples,
    conservative_hull, rust_tables,
};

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
    Paper {
        /// Output folder.
        #[arg(long, default_value = "out/paper")]
        out: std::path::PathBuf,
        /// No progress bars.
        #[arg(long, short)]
        quiet: bool,
    },
    /// Workspace analysis of the Table 4 TAC (paper section 6): the paper's grid-and-hull
    /// method for each step, the exact reachable volume, the conservative runtime hull, the home
    /// point x_d, and a 3D figure.
    Workspace(WorkspaceArgs),
    /// Runs one closed-loop simulation: the paper's scenario, or a TOML scenario FILE (keys as in
    /// `tac preset`; a file states only what differs from the paper's). Writes series.csv,
    /// metrics.json, scenario.toml (every key, to reproduce the run) and the figures.
    Simulate(SimulateArgs),
    /// Runs a scenario (the paper's, or FILE) over significant wave heights, peak periods,
    /// headings and seeds in parallel; prints the metrics table and finds the H_s at which the
    /// workspace saturates. Writes sweep.csv, sweep.json and sweep.png.
    Sweep(SweepArgs),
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
    Run(live::run::RunArgs),
    /// The simulator's vessel, crane and motors in real time behind `tac run`'s interface: the
    /// MRU stream in a chosen protocol, readings out, commands in, over UDP on 127.0.0.1 by
    /// default; writes e_c and e_s in metrics.json.
    Rig(live::rig::RigArgs),
}

/// Options shared by `simulate` and `sweep` to override a scenario.
#[derive(clap::Args)]
struct Overrides {
    /// Simulated time, s.
    #[arg(long)]
    duration: Option<f64>,
    /// Seed of the waves and the sensor noise.
    #[arg(long)]
    seed: Option<u64>,
    /// Control rate, Hz.
    #[arg(long)]
    rate_hz: Option<f64>,
}

#[derive(clap::Args)]
struct SimulateArgs {
    /// A TOML scenario; absent: the paper's.
    file: Option<std::path::PathBuf>,
    #[command(flatten)]
    overrides: Overrides,
    /// Significant wave height, m.
    #[arg(long)]
    hs: Option<f64>,
    /// Output folder.
    #[arg(long, default_value = "out/simulate")]
    out: std::path::PathBuf,
    /// Skip the figures.
    #[arg(long)]
    no_figures: bool,
    /// The time series' file: csv (series.csv), parquet (series.parquet, streamed) or
    /// netcdf (series.nc, held in memory within the series budget).
    #[arg(long, value_enum, default_value = "csv")]
    format: formats::Format,
    /// No progress bar.
    #[arg(long, short)]
    quiet: bool,
}

#[derive(clap::Args)]
struct SweepArgs {
    /// A TOML scenario; absent: the paper's.
    file: Option<std::path::PathBuf>,
    #[command(flatten)]
    overrides: Overrides,
    /// Significant wave heights, m: a list (1,2,3) or a range start:stop:step.
    #[arg(long, default_value = "0.5:5.0:0.5")]
    hs: String,
    /// Peak periods, s (list or range; absent: the scenario's).
    #[arg(long)]
    tp: Option<String>,
    /// Wave directions of travel in the Earth frame, degrees: 0 north, 90 east (list or range;
    /// absent: the scenario's).
    #[arg(long)]
    heading_deg: Option<String>,
    /// Seeds (comma-separated; absent: the scenario's).
    #[arg(long, value_delimiter = ',')]
    seeds: Vec<u64>,
    /// Worker threads (default: all cores).
    #[arg(long)]
    threads: Option<usize>,
    /// Refine the saturation onset by bisection to this many metres (0: no refinement), for
    /// every (Tp, heading, seed) combination in turn.
    #[arg(long, default_value_t = 0.05)]
    refine: f64,
    /// Output folder.
    #[arg(long, default_value = "out/sweep")]
    out: std::path::PathBuf,
    /// No progress bar.
    #[arg(long, short)]
    quiet: bool,
}

#[derive(clap::Args)]
struct WorkspaceArgs {
    /// Folder for the figure (workspace.png; the paper's hull is drawn for the first grid step).
    #[arg(long, default_value = "out/workspace")]
    out: std::path::PathBuf,
    /// Grid steps h of the paper's method, m (comma-separated).
    #[arg(long, value_delimiter = ',', default_values_t = [0.2, 0.1, 0.05])]
    grid_steps: Vec<f64>,
    /// Monte Carlo samples per estimate.
    #[arg(long, default_value_t = 2_000_000)]
    samples: usize,
    /// Seed of the Monte Carlo estimates.
    #[arg(long, default_value_t = 2016)]
    seed: u64,
    /// Write the conservative hull as a Rust source file (the committed table is
    /// crates/tac-kinematics/src/workspace/table4.rs) and stop.
    #[arg(long, value_name = "FILE")]
    emit_rust: Option<std::path::PathBuf>,
    /// Build the conservative hull for bottom cuts x_t = 4.50 .. 5.50 m (0.05 m steps) and
    /// print each volume, to choose the cut.
    #[arg(long)]
    scan_bottom: bool,
}

/// The command that regenerates the committed Table 4 hull.
const EMIT_TABLE4: &str = "cargo run --release --bin tac -- workspace --emit-rust crates/tac-kinematics/src/workspace/table4.rs";

fn workspace(args: &WorkspaceArgs) -> Result<(), Box<dyn core::error::Error>> {
    let g = TacGeometry::<f64>::table4();
    let params = ConservativeParams::table4();
    if let Some(path) = &args.emit_rust {
        let hull = conservative_hull(&g, &params)?;
        outdir::at(
            "write",
            path,
            std::fs::write(path, rust_tables(&hull, &params, EMIT_TABLE4)),
        )?;
        say!(
            "wrote {}: {} planes, {:.2} m^3, x_d = {:.4} m",
            path.display(),
            hull.polytope.planes().len(),
            hull.polytope.volume(),
            hull.home.x_d
        );
        return Ok(());
    }
    if args.scan_bottom {
        for i in 0..=20 {
            let bottom = 4.5 + 0.05 * f64::from(i);
            let p = ConservativeParams {
                bottom_x: Some(bottom),
                ..params
            };
            match conservative_hull(&g, &p) {
                Ok(h) => say!(
                    "bottom x_t = {bottom:.2} m: {:.2} m^3, {} planes",
                    h.polytope.volume(),
                    h.polytope.planes().len()
                ),
                Err(e) => say!("bottom x_t = {bottom:.2} m: {e}"),
            }
        }
        return Ok(());
    }
    let opts = AnalysisOptions {
        grid_steps: args.grid_steps.clone(),
        samples: args.samples,
        seed: args.seed,
        ..AnalysisOptions::default()
    };
    let analysis = analyse(&g, &opts)?;
    say!("{analysis}");
    let dir = outdir::RunDir::begin(&args.out)?;
    let png = dir.staging().join("workspace.png");
    let boundary = boundary_samples(&g, 40)?;
    let faces: Vec<_> = analysis
        .conservative
        .polytope
        .faces()
        .map(|(_, corners)| corners)
        .collect();
    let outer = analysis
        .grid_hulls
        .last()
        .map_or((&[][..], &[][..]), |h| (&h.vertices[..], &h.triangles[..]));
    workspace_figure(
        &png,
        &boundary.points,
        outer,
        &faces,
        "TAC workspace (Table 4), frame {t}: x_t up",
    )
    .map_err(|e| format!("{}: {e}", png.display()))?;
    dir.commit("workspace", None)?;
    say!("figure: {}", args.out.join("workspace.png").display());
    Ok(())
}

fn paper(out: &std::path::Path, quiet: bool) -> Result<(), Box<dyn core::error::Error>> {
    let report = GeometryReport::new(TacGeometry::table4(), table4::X_D)?;
    say!("{report}");
    let t = ElbowCrane::<f64>::table4().forward(&ElbowCrane::eq60_pose())?;
    let (o, x) = (t.o, t.r.column(0));
    say!(
        "crane at eq. (60):      o_t^b = [{:.3}, {:.3}, {:.3}] m, x_t^b = [{:.3}, {:.3}, {:.3}] (z_b down)",
        o.x,
        o.y,
        o.z,
        x.x,
        x.y,
        x.z
    );
    sim::paper_cmd(out, quiet)
}

/// The first error writing to stdout, if any.
static STDOUT_ERROR: std::sync::OnceLock<String> = std::sync::OnceLock::new();

fn stdout_failed(e: std::io::Error) {
    let _ = STDOUT_ERROR.set(e.to_string());
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let (name, result) = match &cli.command {
        Command::Workspace(args) => ("workspace", workspace(args)),
        Command::Paper { out, quiet } => ("paper", paper(out, *quiet)),
        Command::Simulate(args) => ("simulate", sim::simulate_cmd(args)),
        Command::Sweep(args) => ("sweep", sim::sweep_cmd(args)),
        Command::Operability(args) => ("operability", operability::operability_cmd(args)),
        Command::Run(args) => ("run", live::run::run_cmd(args)),
        Command::Rig(args) => ("rig", live::rig::rig_cmd(args)),
        Command::Preset => {
            say!("{}", tac_sim::Scenario::paper().to_toml());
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
