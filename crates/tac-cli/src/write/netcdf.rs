//! `series.nc`: the time series as netCDF-3 (64-bit offsets) through the `netcdf3` crate, in
//! the layout of the Python module's `SimResult.to_xarray()` (`tac.labels`): a `time`
//! dimension, one variable per column of `tac_sim::SERIES` over its axis dimension
//! (`Column::dim`), a column that mixes units split into its parts (eta: `eta_position_n` in m,
//! `eta_euler` in rad; `Column::parts`), modes (`Mode::code`), fault
//! bits and flags as CF flag variables, `in_metrics` marking t >= settle, CF `units` and
//! `long_name` on every variable, the scenario and version in the global attributes. The
//! label coordinates (x, y, z; slew, luff, jib) are in each variable's `components` attribute.
//! Flags are 32-bit here (int8 in Python's): the crate pads a 1-byte attribute's values with
//! fill bytes where the format wants zeros, which strict readers (its own) refuse.

use netcdf3::{DataSet, FileWriter, Version};
use std::path::Path;
use tac_control::{Faults, Mode};
use tac_sim::{SERIES, Scenario, Series, Values};

type Res<T> = Result<T, Box<dyn std::error::Error>>;

/// One variable's data, row-major over (time, component).
enum Data {
    F64(Vec<f64>),
    I32(Vec<i32>),
}

struct Var {
    name: String,
    dim: &'static str,
    units: &'static str,
    long_name: String,
    components: String,
    data: Data,
}

fn rows<const N: usize>(x: &[[f64; N]], cols: core::ops::Range<usize>) -> Vec<f64> {
    x.iter().flat_map(|r| r[cols.clone()].to_vec()).collect()
}

/// The variables of `s`, named and described as `tac.labels.sim_to_xarray` names them.
fn variables(s: &Series, settle: f64) -> Vec<Var> {
    let mut out = Vec::new();
    for q in SERIES.iter().filter(|q| q.name != "t") {
        let long_name = format!("{}: {}", q.symbol, q.description);
        let var = |name: &str, dim, units, data| Var {
            name: name.to_string(),
            dim,
            units,
            long_name: long_name.clone(),
            components: q.components.join(" "),
            data,
        };
        match (q.values)(s) {
            Values::Scalar(x) => out.push(var(q.name, "", q.unit(0), Data::F64(x.to_vec()))),
            Values::Vec3(x) => out.push(var(q.name, q.dim(), q.unit(0), Data::F64(rows(x, 0..3)))),
            Values::Vec6(x) if q.parts.is_empty() => {
                out.push(var(q.name, q.dim(), q.unit(0), Data::F64(rows(x, 0..6))))
            }
            Values::Vec6(x) => {
                // A column whose components mix units (eta) is labelled part by part.
                out.extend(q.parts.iter().map(|p| {
                    let mut v = var(p.name, p.dim, p.unit, Data::F64(rows(x, p.start..p.end)));
                    v.long_name = format!("{}: {}", q.name, p.description);
                    v.components = q.components[p.start..p.end].join(" ");
                    v
                }));
            }
            Values::Mode(x) => {
                let codes = x.iter().map(|m| i32::from(m.code())).collect();
                out.push(var(q.name, "", "1", Data::I32(codes)));
            }
            Values::Bits(x) => {
                let bits = x.iter().map(|&b| i32::from(b)).collect();
                let mut v = var(q.name, "", "1", Data::I32(bits));
                v.long_name.push_str(" (0: none)");
                out.push(v);
            }
            Values::Flag(x) => out.push(var(
                q.name,
                "",
                "1",
                Data::I32(x.iter().map(|&f| i32::from(f)).collect()),
            )),
        }
    }
    out.push(Var {
        name: "in_metrics".into(),
        dim: "",
        units: "1",
        long_name: "sample counted in the metrics (t >= settle)".into(),
        components: String::new(),
        data: Data::I32(s.t.iter().map(|&t| i32::from(t >= settle)).collect()),
    });
    out
}

/// The modes' names in code order and the fault bits' names, for CF flag attributes.
fn flag_meanings() -> (String, Vec<i32>, String) {
    let modes: Vec<&str> = Mode::ALL.iter().map(|m| m.as_str()).collect();
    let (masks, names): (Vec<i32>, Vec<String>) = Faults::all()
        .iter_names()
        .map(|(n, f)| (i32::from(f.bits()), n.to_ascii_lowercase()))
        .unzip();
    (modes.join(" "), masks, names.join(" "))
}

/// Writes `s` (of the run of `sc`) to `path`.
pub fn write(path: &Path, s: &Series, sc: &Scenario) -> Res<()> {
    let vars = variables(s, sc.settle);
    let (mode_meanings, fault_masks, fault_meanings) = flag_meanings();
    let mut ds = DataSet::new();
    ds.add_fixed_dim("time", s.len())?;
    for d in ["axis_n", "axis_t", "euler_zyx", "joint", "crane_joint"] {
        ds.add_fixed_dim(d, 3)?;
    }
    ds.add_var_f64("time", &["time"])?;
    ds.add_var_attr_string("time", "units", "s")?;
    ds.add_var_attr_string("time", "long_name", "time since the start of the run")?;
    ds.add_var_attr_string("time", "axis", "T")?;
    for v in &vars {
        let dims: Vec<&str> = if v.dim.is_empty() {
            vec!["time"]
        } else {
            vec!["time", v.dim]
        };
        match v.data {
            Data::F64(_) => ds.add_var_f64(&v.name, &dims)?,
            Data::I32(_) => ds.add_var_i32(&v.name, &dims)?,
        }
        ds.add_var_attr_string(&v.name, "units", v.units)?;
        ds.add_var_attr_string(&v.name, "long_name", &v.long_name)?;
        if !v.components.is_empty() {
            ds.add_var_attr_string(&v.name, "components", &v.components)?;
        }
    }
    ds.add_var_attr_i32("mode", "flag_values", (0..Mode::ALL.len() as i32).collect())?;
    ds.add_var_attr_string("mode", "flag_meanings", mode_meanings)?;
    ds.add_var_attr_i32("faults", "flag_masks", fault_masks)?;
    ds.add_var_attr_string("faults", "flag_meanings", fault_meanings)?;
    for (flag, meanings) in [
        ("saturated", "no yes"),
        ("in_metrics", "settling evaluated"),
    ] {
        ds.add_var_attr_i32(flag, "flag_values", vec![0, 1])?;
        ds.add_var_attr_string(flag, "flag_meanings", meanings)?;
    }
    let version = env!("CARGO_PKG_VERSION");
    for (k, v) in [
        ("title", format!("tac run {}", sc.name)),
        ("Conventions", "CF-1.10".into()),
        ("source", format!("tac {version}")),
        ("tac_version", version.into()),
        ("scenario_name", sc.name.clone()),
        ("scenario_toml", sc.to_toml()),
    ] {
        ds.add_global_attr_string(k, v)?;
    }
    ds.add_global_attr_f64("settle_s", vec![sc.settle])?;
    let fail = |e: netcdf3::error::WriteError| format!("{}: {e:?}", path.display());
    let mut w = FileWriter::create_new(path).map_err(fail)?;
    w.set_def(&ds, Version::Offset64Bit, 0).map_err(fail)?;
    w.write_var_f64("time", &s.t).map_err(fail)?;
    for v in &vars {
        match &v.data {
            Data::F64(x) => w.write_var_f64(&v.name, x),
            Data::I32(x) => w.write_var_i32(&v.name, x),
        }
        .map_err(fail)?;
    }
    w.close().map_err(fail)?;
    Ok(())
}
