//! `tac fmu`: the scenario's controller or plant as an FMI co-simulation FMU (tac-fmu).

use super::{Overrides, Res, load};
use std::path::{Path, PathBuf};
use std::time::{SystemTime, UNIX_EPOCH};
use tac_fmu::{Fmi, Kind, Package};

/// Which FMU.
#[derive(clap::ValueEnum, Clone, Copy, Debug)]
pub enum Model {
    /// The controller: MRU motion, encoders and crane joints in, motor commands, mode and
    /// faults out.
    Controller,
    /// The plant: sea, vessel, crane, TAC motors, load and sensors; commands in, sensors and
    /// the metrics' quantities out.
    Plant,
    /// Both, into the folder --out (tac-controller.fmu, tac-plant.fmu), with the
    /// OspSystemStructure.xml that connects them for libcosim.
    Pair,
}

#[derive(clap::Args)]
pub struct FmuArgs {
    /// Which FMU to write.
    pub model: Model,
    /// A TOML scenario (default: the paper's).
    pub file: Option<PathBuf>,
    #[command(flatten)]
    pub overrides: Overrides,
    /// FMI version: 3 (3.0, binaries in x86_64-linux) or 2 (2.0, linux64; libcosim reads it).
    #[arg(long, default_value_t = 3, value_parser = clap::value_parser!(u8).range(2..=3))]
    pub fmi: u8,
    /// The .fmu file to write (a folder for `pair`).
    #[arg(long)]
    pub out: PathBuf,
    /// The FMU's shared library (default: $TAC_FMU_LIBRARY, else libtac_fmu.so beside this
    /// program, which `cargo build --release -p tac-fmu` puts there).
    #[arg(long)]
    pub library: Option<PathBuf>,
}

pub fn fmu_cmd(a: &FmuArgs) -> Res<()> {
    let sc = load(&a.file, &a.overrides)?;
    sc.validate()?;
    let library = match (&a.library, std::env::var_os("TAC_FMU_LIBRARY")) {
        (Some(p), _) => p.clone(),
        (None, Some(p)) => PathBuf::from(p),
        (None, None) => std::env::current_exe()?
            .parent()
            .map(|d| d.join("libtac_fmu.so"))
            .ok_or("no folder for this program")?,
    };
    if !library.is_file() {
        return Err(format!(
            "{}: no FMU library there; build it with `cargo build --release -p tac-fmu` (or give --library)",
            library.display()
        )
        .into());
    }
    let secs = SystemTime::now()
        .duration_since(UNIX_EPOCH)
        .map_or(0, |d| d.as_secs());
    let date = tac_fmu::package::iso8601(secs);
    let fmi = if a.fmi == 2 { Fmi::V2 } else { Fmi::V3 };
    let write = |kind: Kind, out: &Path| -> Res<()> {
        // Written beside the target and renamed: a failed run leaves no half file.
        let partial = out.with_extension("fmu.partial");
        let p = Package {
            kind,
            fmi,
            scenario: &sc,
            library: &library,
            date: &date,
        };
        let written = tac_fmu::package(&p, &partial)
            .map_err(|e| e.to_string())
            .and_then(|()| std::fs::rename(&partial, out).map_err(|e| e.to_string()));
        if let Err(e) = written {
            let _ = std::fs::remove_file(&partial);
            return Err(format!("{}: {e}", out.display()).into());
        }
        println!(
            "{}: {} (FMI {}.0, co-simulation, step {} s) of scenario {:?}",
            out.display(),
            kind.model_name(),
            a.fmi,
            1.0 / sc.control.rate_hz,
            sc.name
        );
        Ok(())
    };
    match a.model {
        Model::Controller => write(Kind::Controller, &a.out)?,
        Model::Plant => write(Kind::Plant, &a.out)?,
        Model::Pair => {
            std::fs::create_dir_all(&a.out).map_err(|e| format!("{}: {e}", a.out.display()))?;
            let names = ["tac-controller.fmu", "tac-plant.fmu"];
            write(Kind::Controller, &a.out.join(names[0]))?;
            write(Kind::Plant, &a.out.join(names[1]))?;
            let xml = tac_fmu::osp::system_structure(1.0 / sc.control.rate_hz, names[0], names[1]);
            let path = a.out.join("OspSystemStructure.xml");
            std::fs::write(&path, xml).map_err(|e| format!("{}: {e}", path.display()))?;
            println!("{}: the pair for libcosim", path.display());
        }
    }
    Ok(())
}
