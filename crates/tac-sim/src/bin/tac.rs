//! `tac`: the TAC crane-head command-line program.

use clap::{Parser, Subcommand};
use std::process::ExitCode;
use tac_kinematics::TacGeometry;
use tac_kinematics::crane::ElbowCrane;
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
