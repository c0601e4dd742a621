//! A run's series file read back a sample at a time (for `tac view`): `series.csv`,
//! `series.parquet` or `series.nc` as [`super::formats`] writes them, by the column names of
//! `tac_sim::SERIES`. Errors name the file and the line (CSV) or row.

use std::collections::HashMap;
use std::fs::File;
use std::io::{BufRead, BufReader};
use std::path::{Path, PathBuf};
use tac_control::Mode;
use tac_sim::column;
use tac_view::Sample;

type Res<T> = Result<T, Box<dyn std::error::Error>>;

/// The CSV (and Parquet) column names of the quantity `name`.
fn names(name: &str) -> Vec<String> {
    column(name)
        .map(|q| {
            q.columns()
                .iter()
                .map(|c| c.replace('/', "_per_"))
                .collect()
        })
        .unwrap_or_default()
}

/// One row, whatever the file: its values by column name.
trait Row {
    fn num(&self, name: &str) -> Result<f64, String>;
    fn bits(&self, name: &str) -> Result<u16, String>;
    fn flag(&self, name: &str) -> Result<bool, String>;
    fn text(&self, name: &str) -> Result<String, String>;
}

fn mode_of(name: &str) -> Result<Mode, String> {
    Mode::ALL
        .into_iter()
        .find(|m| m.as_str() == name)
        .ok_or_else(|| format!("mode {name:?} is none of the controller's modes"))
}

fn sample(row: &dyn Row) -> Result<Sample, String> {
    fn vec<const N: usize>(row: &dyn Row, name: &str) -> Result<[f64; N], String> {
        let cols = names(name);
        let mut out = [0.0; N];
        for (k, c) in cols.iter().take(N).enumerate() {
            out[k] = row.num(c)?;
        }
        Ok(out)
    }
    Ok(Sample {
        t: row.num("t_s")?,
        eta: vec::<6>(row, "eta")?,
        alpha: vec::<3>(row, "alpha")?,
        beta: vec::<3>(row, "beta")?,
        p_c_t: vec::<3>(row, "p_c_t")?,
        p_c_n: vec::<3>(row, "p_c_n")?,
        p_s_n: vec::<3>(row, "p_s_n")?,
        p_d_n: vec::<3>(row, "p_d_n")?,
        load_n: vec::<3>(row, "load_n")?,
        e_c: row.num("e_c_m")?,
        e_s: row.num("e_s_m")?,
        mode: mode_of(&row.text("mode")?)?,
        faults: row.bits("faults")?,
        saturated: row.flag("saturated")?,
    })
}

struct CsvRow<'a> {
    fields: Vec<&'a str>,
    index: &'a HashMap<String, usize>,
}

impl CsvRow<'_> {
    fn field(&self, name: &str) -> Result<&str, String> {
        let i = *self
            .index
            .get(name)
            .ok_or_else(|| format!("no column {name:?} in the header"))?;
        self.fields
            .get(i)
            .copied()
            .ok_or_else(|| format!("no value for column {name:?} (the row is short)"))
    }
}

impl Row for CsvRow<'_> {
    fn num(&self, name: &str) -> Result<f64, String> {
        let f = self.field(name)?;
        f.trim()
            .parse::<f64>()
            .map_err(|_| format!("column {name}: {f:?} is not a number"))
    }
    fn bits(&self, name: &str) -> Result<u16, String> {
        let f = self.field(name)?;
        f.trim()
            .parse::<u16>()
            .map_err(|_| format!("column {name}: {f:?} is not a fault bit set (0-65535)"))
    }
    fn flag(&self, name: &str) -> Result<bool, String> {
        match self.field(name)?.trim() {
            "0" => Ok(false),
            "1" => Ok(true),
            f => Err(format!("column {name}: {f:?} is not 0 or 1")),
        }
    }
    fn text(&self, name: &str) -> Result<String, String> {
        Ok(self.field(name)?.trim().to_string())
    }
}

struct ParquetRow<'a> {
    row: &'a parquet::record::Row,
    index: &'a HashMap<String, usize>,
}

impl ParquetRow<'_> {
    fn at(&self, name: &str) -> Result<usize, String> {
        self.index
            .get(name)
            .copied()
            .ok_or_else(|| format!("no column {name:?} in the schema"))
    }
}

impl Row for ParquetRow<'_> {
    fn num(&self, name: &str) -> Result<f64, String> {
        use parquet::record::RowAccessor;
        self.row
            .get_double(self.at(name)?)
            .map_err(|e| format!("column {name}: {e}"))
    }
    fn bits(&self, name: &str) -> Result<u16, String> {
        use parquet::record::RowAccessor;
        let v = self
            .row
            .get_int(self.at(name)?)
            .map_err(|e| format!("column {name}: {e}"))?;
        u16::try_from(v).map_err(|_| format!("column {name}: {v} is not a fault bit set"))
    }
    fn flag(&self, name: &str) -> Result<bool, String> {
        use parquet::record::RowAccessor;
        self.row
            .get_bool(self.at(name)?)
            .map_err(|e| format!("column {name}: {e}"))
    }
    fn text(&self, name: &str) -> Result<String, String> {
        use parquet::record::RowAccessor;
        self.row
            .get_string(self.at(name)?)
            .cloned()
            .map_err(|e| format!("column {name}: {e}"))
    }
}

/// The series file of the run in `dir`: the first of `series.csv`, `series.parquet`,
/// `series.nc` there.
pub fn series_file(dir: &Path) -> Res<PathBuf> {
    ["series.csv", "series.parquet", "series.nc"]
        .iter()
        .map(|f| dir.join(f))
        .find(|p| p.is_file())
        .ok_or_else(|| {
            format!(
                "{}: no series.csv, series.parquet or series.nc (was the run made with \
                 output.series_hz = 0?)",
                dir.display()
            )
            .into()
        })
}

/// Calls `each` with every sample of the series file at `path`, in order.
pub fn for_each_sample(path: &Path, each: &mut dyn FnMut(&Sample) -> Res<()>) -> Res<()> {
    let at = |what: String| format!("{}: {what}", path.display());
    match path.extension().and_then(|e| e.to_str()) {
        Some("csv") => {
            let file = File::open(path).map_err(|e| at(e.to_string()))?;
            let mut lines = BufReader::new(file).lines();
            let header = lines
                .next()
                .ok_or_else(|| at("empty file".into()))?
                .map_err(|e| at(e.to_string()))?;
            let index: HashMap<String, usize> = header
                .split(',')
                .enumerate()
                .map(|(i, n)| (n.trim().to_string(), i))
                .collect();
            for (k, line) in lines.enumerate() {
                let line = line.map_err(|e| at(e.to_string()))?;
                if line.trim().is_empty() {
                    continue;
                }
                let row = CsvRow {
                    fields: line.split(',').collect(),
                    index: &index,
                };
                let s = sample(&row).map_err(|e| at(format!("line {}: {e}", k + 2)))?;
                each(&s).map_err(|e| at(format!("line {}: {e}", k + 2)))?;
            }
            Ok(())
        }
        Some("parquet") => {
            use parquet::file::reader::{FileReader, SerializedFileReader};
            let file = File::open(path).map_err(|e| at(e.to_string()))?;
            let reader = SerializedFileReader::new(file).map_err(|e| at(e.to_string()))?;
            let index: HashMap<String, usize> = reader
                .metadata()
                .file_metadata()
                .schema_descr()
                .columns()
                .iter()
                .enumerate()
                .map(|(i, c)| (c.name().to_string(), i))
                .collect();
            for (k, row) in reader.into_iter().enumerate() {
                let row = row.map_err(|e| at(format!("row {k}: {e}")))?;
                let s = sample(&ParquetRow {
                    row: &row,
                    index: &index,
                })
                .map_err(|e| at(format!("row {k}: {e}")))?;
                each(&s).map_err(|e| at(format!("row {k}: {e}")))?;
            }
            Ok(())
        }
        Some("nc") => netcdf_samples(path, each).map_err(|e| at(e.to_string()).into()),
        _ => Err(at("not a series file (csv, parquet or nc)".into()).into()),
    }
}

/// `series.nc` (read whole: it was written whole, within the series budget).
fn netcdf_samples(path: &Path, each: &mut dyn FnMut(&Sample) -> Res<()>) -> Res<()> {
    let mut r = netcdf3::FileReader::open(path).map_err(|e| format!("{e:?}"))?;
    let mut f64s = |name: &str| -> Res<Vec<f64>> {
        r.read_var_f64(name)
            .map_err(|e| format!("variable {name}: {e:?}").into())
    };
    let (t, pos, euler) = (f64s("time")?, f64s("eta_position_n")?, f64s("eta_euler")?);
    let vecs: Vec<Vec<f64>> = [
        "alpha", "beta", "p_c_t", "p_c_n", "p_s_n", "p_d_n", "load_n",
    ]
    .iter()
    .map(|n| f64s(n))
    .collect::<Res<_>>()?;
    let (e_c, e_s) = (f64s("e_c")?, f64s("e_s")?);
    let mut i32s = |name: &str| -> Res<Vec<i32>> {
        r.read_var_i32(name)
            .map_err(|e| format!("variable {name}: {e:?}").into())
    };
    let (mode, faults, saturated) = (i32s("mode")?, i32s("faults")?, i32s("saturated")?);
    let n = t.len();
    let short = [pos.len(), euler.len()]
        .into_iter()
        .chain(vecs.iter().map(Vec::len))
        .any(|l| l != 3 * n)
        || [
            e_c.len(),
            e_s.len(),
            mode.len(),
            faults.len(),
            saturated.len(),
        ]
        .into_iter()
        .any(|l| l != n);
    if short {
        return Err("the variables' lengths do not match the time dimension".into());
    }
    let v3 = |v: &[f64], i: usize| [v[3 * i], v[3 * i + 1], v[3 * i + 2]];
    for i in 0..n {
        let (p, e) = (v3(&pos, i), v3(&euler, i));
        let s = Sample {
            t: t[i],
            eta: [p[0], p[1], p[2], e[0], e[1], e[2]],
            alpha: v3(&vecs[0], i),
            beta: v3(&vecs[1], i),
            p_c_t: v3(&vecs[2], i),
            p_c_n: v3(&vecs[3], i),
            p_s_n: v3(&vecs[4], i),
            p_d_n: v3(&vecs[5], i),
            load_n: v3(&vecs[6], i),
            e_c: e_c[i],
            e_s: e_s[i],
            mode: usize::try_from(mode[i])
                .ok()
                .and_then(|m| Mode::ALL.get(m).copied())
                .ok_or_else(|| format!("time {i}: mode code {} is not a mode", mode[i]))?,
            faults: u16::try_from(faults[i])
                .map_err(|_| format!("time {i}: faults {} is not a bit set", faults[i]))?,
            saturated: saturated[i] != 0,
        };
        each(&s).map_err(|e| format!("time {i}: {e}"))?;
    }
    Ok(())
}
