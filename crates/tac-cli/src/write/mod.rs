//! What the commands write: output folders all or nothing with their manifest (`outdir`),
//! the series files in their formats (`formats`: CSV and Parquet streamed, netCDF through
//! `netcdf`), and the text outputs (`text`: CSV rows, metrics JSON, summaries and tables).

pub mod formats;
pub mod netcdf;
pub mod outdir;
pub mod read_back;
pub mod text;
