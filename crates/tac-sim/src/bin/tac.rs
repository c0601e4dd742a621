//! `tac`: the TAC crane-head command-line program.

use clap::{Parser, Subcommand};
use std::process::ExitCode;
use tac_kinematics::TacGeometry;
use tac_sim::report::GeometryReport;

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
    /// The paper's case (Table 4): prints the key figures of the TAC geometry.
    Paper,
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    match cli.command {
        Command::Paper => match GeometryReport::new(TacGeometry::table4()) {
            Ok(report) => {
                print!("{report}");
                ExitCode::SUCCESS
            }
            Err(e) => {
                eprintln!("tac paper: {e}");
                ExitCode::FAILURE
            }
        },
    }
}
