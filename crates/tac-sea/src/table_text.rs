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
            let v: Result<Vec<f64>, _> = line.split(',').map(|c| c.trim().parse::<f64>()).collect();
            let v = v.map_err(|e| err(i + 1, format!("not a number: {e}")))?;
            if v.len() != columns.len() {
                return Err(err(
                    i + 1,
                    format!("expected {} columns, found {}", columns.len(), v.len()),
                ));
            }
            Ok((i + 1, v))
        })
        .collect()
}
