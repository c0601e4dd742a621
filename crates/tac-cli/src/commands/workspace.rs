//! `tac workspace`: the workspace analysis of the Table 4 TAC (paper section 6) and its 3D
//! figure; the generation of the committed conservative hull.

use super::Res;
use crate::plot::workspace_figure;
use crate::write::outdir;
use tac_kinematics::TacGeometry;
use tac_workspace::{
    AnalysisOptions, ConservativeParams, analyse, boundary_samples, conservative_hull, rust_tables,
};

#[derive(clap::Args)]
pub struct WorkspaceArgs {
    /// Folder for the figure (workspace.png; the paper's hull is drawn for the first grid step).
    #[arg(long, default_value = "out/workspace")]
    pub out: std::path::PathBuf,
    /// Grid steps h of the paper's method, m (comma-separated).
    #[arg(long, value_delimiter = ',', default_values_t = [0.2, 0.1, 0.05])]
    pub grid_steps: Vec<f64>,
    /// Monte Carlo samples per estimate.
    #[arg(long, default_value_t = 2_000_000)]
    pub samples: usize,
    /// Seed of the Monte Carlo estimates.
    #[arg(long, default_value_t = 2016)]
    pub seed: u64,
    /// Write the conservative hull as a Rust source file (the committed table is
    /// crates/tac-kinematics/src/workspace/table4.rs) and stop.
    #[arg(long, value_name = "FILE")]
    pub emit_rust: Option<std::path::PathBuf>,
    /// Build the conservative hull for bottom cuts x_t = 4.50 .. 5.50 m (0.05 m steps) and
    /// print each volume, to choose the cut.
    #[arg(long)]
    pub scan_bottom: bool,
}

/// The command that regenerates the committed Table 4 hull.
const EMIT_TABLE4: &str = "cargo run --release --bin tac -- workspace --emit-rust crates/tac-kinematics/src/workspace/table4.rs";

pub fn workspace_cmd(args: &WorkspaceArgs) -> Res<()> {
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
