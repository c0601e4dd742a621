//! `tac paper`: the main job, the paper's case end to end: the TAC geometry at the home point,
//! the crane in the eq. (60) pose, the paper's scenario with Figs. 8-12, then the H_s sweeps
//! for the saturation onset, the TAC alone and with the crane in the loop.

use super::simulate::run_one;
use super::sweep::{SweepArgs, sweep_scenario};
use super::{Overrides, Res};
use crate::write::formats::Format;
use crate::write::text::compare_table;
use std::path::Path;
use tac_kinematics::TacGeometry;
use tac_kinematics::crane::ElbowCrane;
use tac_kinematics::workspace::table4;
use tac_sim::Scenario;
use tac_workspace::GeometryReport;

/// Output folder and quietness of `tac paper`.
#[derive(clap::Args)]
pub struct PaperArgs {
    /// Output folder.
    #[arg(long, default_value = "out/paper")]
    pub out: std::path::PathBuf,
    /// No progress bars.
    #[arg(long, short)]
    pub quiet: bool,
}

/// The main job.
pub fn paper_cmd(a: &PaperArgs) -> Res<()> {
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
    scenario_and_sweeps(&a.out, a.quiet)
}

/// The main job's simulation part: the paper scenario, then the H_s sweeps with the onset,
/// the TAC alone (the paper) and with the crane in the loop, side by side.
fn scenario_and_sweeps(out: &Path, quiet: bool) -> Res<()> {
    let sc = Scenario::paper();
    say!("\n== the paper's scenario (section 10) ==");
    // The run in 3D too, opening at its largest e_c.
    let view = super::view::ViewOpts {
        at: tac_view::At::WorstEc,
        frame_hz: tac_view::ViewOptions::default().frame_hz,
    };
    run_one(
        &sc,
        &out.join("scenario"),
        true,
        Format::Csv,
        quiet,
        Some(&view),
    )?;
    let args = |dir: &str| SweepArgs {
        file: None,
        overrides: Overrides {
            duration: Some(sc.duration),
            seed: None,
            rate_hz: None,
        },
        hs: "0.5:6.0:0.5".into(),
        tp: None,
        heading_deg: None,
        seeds: Vec::new(),
        threads: None,
        refine: 0.05,
        out: out.join(dir),
        quiet,
    };
    say!("\n== sweep, the TAC alone (the paper): Hs 0.5 .. 6.0 m, saturation onset ==");
    let alone = sweep_scenario(&sc, &args("sweep"))?;
    let mut in_loop = sc.clone();
    in_loop.name = "crane in the loop".into();
    in_loop.crane.in_loop = true;
    say!("\n== sweep, the crane in the loop: Hs 0.5 .. 6.0 m, saturation onset ==");
    let crane = sweep_scenario(&in_loop, &args("sweep-crane"))?;
    say!("\n== the TAC alone against the crane in the loop ==");
    say!("{}", compare_table(&alone, &crane));
    Ok(())
}
