//! The comma-separated text shared by the CSV formats here: `#` comments and blank lines
//! skipped, one header line, then rows of numbers.

/// A text file refused at a line: the file, the 1-based line and what was wrong there.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{file}:{line}: {what}")]
pub struct ParseError {
    /// The file.
    pub file: String,
    /// 1-based line number.
    pub line: usize,
    /// What was wrong.
    pub what: String,
}

/// Why a text file could not be read.
#[derive(Debug, thiserror::Error)]
pub enum TextFileError {
    /// The OS refused it (missing, no permission, ...).
    #[error("{file}: {source}")]
    Io {
        /// The file.
        file: String,
        /// The OS error.
        #[source]
        source: std::io::Error,
    },
    /// It is not UTF-8 text: the line of the first byte that is not.
    #[error(transparent)]
    NotText(#[from] ParseError),
}

/// `bytes` of the file `name` as text, or the file and line of the first byte that is not
/// UTF-8 (regression: a 0xFF byte in a `.re1` gave "stream did not contain valid UTF-8",
/// with no file or line).
pub fn text_of(name: &str, bytes: Vec<u8>) -> Result<String, ParseError> {
    String::from_utf8(bytes).map_err(|e| {
        let at = e.utf8_error().valid_up_to();
        let bytes = e.as_bytes();
        let line = 1 + bytes[..at].iter().filter(|&&b| b == b'\n').count();
        let column = 1 + at
            - bytes[..at]
                .iter()
                .rposition(|&b| b == b'\n')
                .map_or(0, |p| p + 1);
        ParseError {
            file: name.to_string(),
            line,
            what: format!(
                "byte 0x{:02X} at column {column} is not UTF-8 text (a binary file, or a text \
                 file in another encoding: save it as UTF-8)",
                bytes.get(at).copied().unwrap_or(0)
            ),
        }
    })
}

/// Reads the file at `path` as UTF-8 text ([`text_of`]).
pub fn read_text(path: &std::path::Path) -> Result<String, TextFileError> {
    let file = path.display().to_string();
    let bytes = std::fs::read(path).map_err(|source| TextFileError::Io {
        file: file.clone(),
        source,
    })?;
    Ok(text_of(&file, bytes)?)
}

/// Checks the header against `columns` (spaces around commas ignored) and parses every row
/// into `columns.len()` numbers, each with its 1-based line number.
pub(crate) fn numeric_rows(
    name: &str,
    text: &str,
    columns: &[&str],
) -> Result<Vec<(usize, Vec<f64>)>, ParseError> {
    let err = |line: usize, what: String| ParseError {
        file: name.to_string(),
        line,
        what,
    };
    let mut lines = text
        .lines()
        .enumerate()
        .filter(|(_, l)| !l.trim().is_empty() && !l.trim_start().starts_with('#'));
    let (hi, header) = lines
        .next()
        .ok_or_else(|| err(1, "empty file: expected a header".into()))?;
    let names: Vec<&str> = header.split(',').map(str::trim).collect();
    if names != columns {
        return Err(err(
            hi + 1,
            format!(
                "header must be {}, found {}",
                columns.join(","),
                names.join(",")
            ),
        ));
    }
    lines
        .map(|(i, line)| {
            let cells: Vec<&str> = line.split(',').map(str::trim).collect();
            if let Some(missing) = columns.get(cells.len()) {
                // Regression (issue 31): a short line said "not a number" (its last cell
                // empty) instead of naming what was missing.
                return Err(err(
                    i + 1,
                    format!(
                        "column `{missing}` missing: expected {} columns ({}), found {}",
                        columns.len(),
                        columns.join(","),
                        cells.len()
                    ),
                ));
            }
            if cells.len() > columns.len() {
                return Err(err(
                    i + 1,
                    format!("expected {} columns, found {}", columns.len(), cells.len()),
                ));
            }
            let v = cells
                .iter()
                .zip(columns)
                .map(|(c, name)| {
                    c.parse::<f64>().map_err(|e| {
                        err(
                            i + 1,
                            format!("column `{name}`: `{c}` is not a number ({e})"),
                        )
                    })
                })
                .collect::<Result<Vec<f64>, _>>()?;
            Ok((i + 1, v))
        })
        .collect()
}
