//! The time series on disk, in the format asked for: CSV (streamed, each unit at a fixed
//! resolution), Parquet (streamed in row groups, snappy; units and the scenario in the file's
//! key-value metadata) or netCDF-3 (the layout of the Python module's `SimResult.to_xarray`:
//! a `time` dimension, one variable per quantity over its axis dimension, CF `units` and
//! `long_name`, the scenario and version in the global attributes; written at the end, so the
//! series is held in memory within the simulator's series budget).

use super::outdir::{RunDir, StagedFile};
use super::text::series_rows;
use std::fs::File;
use std::sync::Arc;
use tac_sim::{Column, SERIES, Scenario, Series, Values};

type Res<T> = Result<T, Box<dyn std::error::Error>>;

/// The series file's format.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Format {
    /// `series.csv`: one column per component, units in the names.
    Csv,
    /// `series.parquet`: the same columns, typed, with their units in the metadata.
    Parquet,
    /// `series.nc`: netCDF-3 (64-bit offsets), CF attributes, as `SimResult.to_xarray`.
    Netcdf,
}

/// Where the series goes while the run writes it.
pub enum SeriesSink {
    /// CSV rows appended chunk by chunk.
    Csv(StagedFile),
    /// Parquet row groups.
    Parquet(Box<ParquetSink>),
    /// The whole series, written as netCDF at the end.
    Netcdf(Box<NetcdfSink>),
}

/// The series kept for `series.nc`.
pub struct NetcdfSink {
    path: std::path::PathBuf,
    series: Series,
    scenario: Scenario,
}

impl SeriesSink {
    /// A sink for `samples` samples of `sc`'s series in `dir`.
    pub fn begin(format: Format, dir: &RunDir, sc: &Scenario) -> Res<Self> {
        Ok(match format {
            Format::Csv => {
                let mut f = dir.create("series.csv")?;
                f.write(format!("{}\n", super::text::series_header()).as_bytes())?;
                SeriesSink::Csv(f)
            }
            Format::Parquet => {
                let path = dir.staging().join("series.parquet");
                SeriesSink::Parquet(Box::new(ParquetSink::new(&path, sc)?))
            }
            Format::Netcdf => {
                sc.check_series_budget().map_err(|e| {
                    format!("--format netcdf holds the series in memory: {e}; or use --format parquet (streamed)")
                })?;
                SeriesSink::Netcdf(Box::new(NetcdfSink {
                    path: dir.staging().join("series.nc"),
                    series: Series::default(),
                    scenario: sc.clone(),
                }))
            }
        })
    }

    /// Appends a chunk of samples.
    pub fn write(&mut self, chunk: Series) -> Res<()> {
        match self {
            SeriesSink::Csv(f) => f.write(series_rows(&chunk).as_bytes())?,
            SeriesSink::Parquet(p) => p.write(&chunk)?,
            SeriesSink::Netcdf(n) => n.series.append(chunk),
        }
        Ok(())
    }

    /// Writes what is left and closes the file.
    pub fn finish(self) -> Res<()> {
        match self {
            SeriesSink::Csv(f) => f.finish()?,
            SeriesSink::Parquet(p) => p.finish()?,
            SeriesSink::Netcdf(n) => super::netcdf::write(&n.path, &n.series, &n.scenario)?,
        }
        Ok(())
    }
}

/// A Parquet file written a row group at a time.
pub struct ParquetSink {
    writer: parquet::file::writer::SerializedFileWriter<File>,
    pending: Series,
}

/// Rows per Parquet row group (about 24 MB of doubles).
const ROW_GROUP: usize = 65_536;

/// The Parquet schema: one column per CSV column, doubles, the mode as UTF-8, the fault bits
/// as INT32, the saturation flag as BOOLEAN.
fn parquet_schema() -> String {
    let mut fields = Vec::new();
    for q in &SERIES {
        for c in q.columns() {
            let (kind, annotation) = match (q.values)(&Series::default()) {
                Values::Mode(_) => ("BYTE_ARRAY", " (UTF8)"),
                Values::Bits(_) => ("INT32", ""),
                Values::Flag(_) => ("BOOLEAN", ""),
                _ => ("DOUBLE", ""),
            };
            fields.push(format!(
                "REQUIRED {kind} {}{annotation};",
                c.replace('/', "_per_")
            ));
        }
    }
    format!("message series {{ {} }}", fields.join(" "))
}

fn units_json() -> String {
    let units: serde_json::Map<String, serde_json::Value> = SERIES
        .iter()
        .flat_map(|q: &Column| {
            let cols = q.columns();
            (0..cols.len())
                .map(|i| {
                    (
                        cols[i].replace('/', "_per_"),
                        serde_json::Value::from(q.unit(i)),
                    )
                })
                .collect::<Vec<_>>()
        })
        .collect();
    serde_json::Value::Object(units).to_string()
}

impl ParquetSink {
    fn new(path: &std::path::Path, sc: &Scenario) -> Res<Self> {
        use parquet::file::metadata::KeyValue;
        use parquet::file::properties::WriterProperties;
        let schema = Arc::new(parquet::schema::parser::parse_message_type(
            &parquet_schema(),
        )?);
        let kv = |k: &str, v: String| KeyValue::new(k.to_string(), v);
        let props = WriterProperties::builder()
            .set_compression(parquet::basic::Compression::SNAPPY)
            .set_key_value_metadata(Some(vec![
                kv("tac_version", env!("CARGO_PKG_VERSION").to_string()),
                kv("scenario_toml", sc.to_toml()),
                kv("settle_s", sc.settle.to_string()),
                kv("units", units_json()),
            ]))
            .build();
        let file = super::outdir::at("create", path, File::create(path))?;
        let writer =
            parquet::file::writer::SerializedFileWriter::new(file, schema, Arc::new(props))?;
        Ok(Self {
            writer,
            pending: Series::default(),
        })
    }

    fn write(&mut self, chunk: &Series) -> Res<()> {
        self.pending.append(chunk.clone());
        if self.pending.len() >= ROW_GROUP {
            self.flush()?;
        }
        Ok(())
    }

    fn flush(&mut self) -> Res<()> {
        use parquet::data_type::{BoolType, ByteArray, ByteArrayType, DoubleType, Int32Type};
        let s = std::mem::take(&mut self.pending);
        if s.is_empty() {
            return Ok(());
        }
        let mut rg = self.writer.next_row_group()?;
        for q in &SERIES {
            let values = (q.values)(&s);
            let comps = q.columns().len();
            for i in 0..comps {
                let mut col = rg
                    .next_column()?
                    .ok_or("parquet: fewer columns than SERIES")?;
                match values {
                    Values::Scalar(x) => {
                        col.typed::<DoubleType>().write_batch(x, None, None)?;
                    }
                    Values::Vec3(x) => {
                        let v: Vec<f64> = x.iter().map(|r| r[i]).collect();
                        col.typed::<DoubleType>().write_batch(&v, None, None)?;
                    }
                    Values::Vec6(x) => {
                        let v: Vec<f64> = x.iter().map(|r| r[i]).collect();
                        col.typed::<DoubleType>().write_batch(&v, None, None)?;
                    }
                    Values::Mode(x) => {
                        let v: Vec<ByteArray> = x.iter().map(|m| m.as_str().into()).collect();
                        col.typed::<ByteArrayType>().write_batch(&v, None, None)?;
                    }
                    Values::Bits(x) => {
                        let v: Vec<i32> = x.iter().map(|&b| i32::from(b)).collect();
                        col.typed::<Int32Type>().write_batch(&v, None, None)?;
                    }
                    Values::Flag(x) => {
                        col.typed::<BoolType>().write_batch(x, None, None)?;
                    }
                }
                col.close()?;
            }
        }
        rg.close()?;
        Ok(())
    }

    fn finish(mut self) -> Res<()> {
        self.flush()?;
        self.writer.close()?;
        Ok(())
    }
}
