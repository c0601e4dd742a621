//! `tac`: the TAC crane-head command-line program.

use clap::{Parser, Subcommand};
use std::process::ExitCode;
use tac_kinematics::TacGeometry;
use tac_kinematics::crane::ElbowCrane;
use tac_kinematics::workspace::table4;
use tac_sim::plot::workspace_figure;
use tac_sim::report::GeometryReport;
use tac_sim::workspace::{
    AnalysisOptions, ConservativeParams, analyse, boundary_samples, conservative_hull, rust_tables,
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
    /// The paper's case (Table 4): prints the key figures of the TAC geometry at the home point
    /// and the crane in the eq. (60) pose.
    Paper,
    /// Workspace analysis of the Table 4 TAC (paper section 6): the paper's grid-and-hull
    /// method for each step, the exact reachable volume, the conservative runtime hull, the home
    /// point x_d, and a 3D figure.
    Workspace(WorkspaceArgs),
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
        std::fs::write(path, rust_tables(&hull, &params, EMIT_TABLE4))?;
        println!(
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
                Ok(h) => println!(
                    "bottom x_t = {bottom:.2} m: {:.2} m^3, {} planes",
                    h.polytope.volume(),
                    h.polytope.planes().len()
                ),
                Err(e) => println!("bottom x_t = {bottom:.2} m: {e}"),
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
    print!("{analysis}");
    std::fs::create_dir_all(&args.out)?;
    let png = args.out.join("workspace.png");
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
    )?;
    println!("figure: {}", png.display());
    Ok(())
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    match cli.command {
        Command::Workspace(args) => match workspace(&args) {
            Ok(()) => ExitCode::SUCCESS,
            Err(e) => {
                eprintln!("tac workspace: {e}");
                ExitCode::FAILURE
            }
        },
        Command::Paper => match GeometryReport::new(TacGeometry::table4(), table4::X_D) {
            Ok(report) => {
                print!("{report}");
                match ElbowCrane::<f64>::table4().forward(&ElbowCrane::eq60_pose()) {
                    Ok(t) => {
                        let (o, x) = (t.o, t.r.column(0));
                        println!(
                            "crane at eq. (60):      o_t^b = [{:.3}, {:.3}, {:.3}] m, x_t^b = [{:.3}, {:.3}, {:.3}] (z_b down)",
                            o.x, o.y, o.z, x.x, x.y, x.z
                        );
                        ExitCode::SUCCESS
                    }
                    Err(e) => {
                        eprintln!("tac paper: {e}");
                        ExitCode::FAILURE
                    }
                }
            }
            Err(e) => {
                eprintln!("tac paper: {e}");
                ExitCode::FAILURE
            }
        },
    }
}
