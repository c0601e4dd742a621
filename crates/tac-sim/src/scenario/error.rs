//! Why a scenario was refused: the key (a dotted path), what is wrong with it, and where it is
//! set in its file (line and column), with the numbers in a message kept short.

/// Why a scenario was refused: where (the file and line, when it came from one), the key
/// (dotted path, e.g. `sea.hs`, `faults[2].bias`; empty for a syntax error) and what is wrong.
#[derive(Debug, Clone, PartialEq)]
pub struct ScenarioError {
    /// The scenario file, or empty for a scenario built in code.
    pub file: String,
    /// The 1-based line (and column) of the key in the file, when it is set there.
    pub line: Option<(usize, usize)>,
    /// The offending key; empty for a TOML syntax error.
    pub key: String,
    /// What is wrong, with the bound.
    pub message: String,
}

impl core::fmt::Display for ScenarioError {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match (self.file.is_empty(), self.line) {
            (false, Some((l, c))) => write!(f, "{}:{l}:{c}: ", self.file)?,
            (false, None) => write!(f, "{}: ", self.file)?,
            (true, _) => {}
        }
        if self.key.is_empty() {
            write!(f, "{}", self.message)
        } else {
            write!(f, "scenario key `{}`: {}", self.key, self.message)
        }
    }
}

impl std::error::Error for ScenarioError {}

impl ScenarioError {
    /// An error of the scenario key `key` (e.g. `sea.hs`), without a file position.
    pub fn new(key: impl Into<String>, message: impl Into<String>) -> Self {
        Self {
            file: String::new(),
            line: None,
            key: key.into(),
            message: message.into(),
        }
    }

    /// The error placed in the file `name` of text `text`: at `span` if known, else where its
    /// key is set (if it is).
    pub(crate) fn at(
        mut self,
        name: &str,
        text: &str,
        span: Option<core::ops::Range<usize>>,
    ) -> Self {
        self.file = name.to_string();
        self.line = span
            .map(|s| s.start)
            .or_else(|| key_offset(text, &self.key))
            .map(|o| line_col(text, o));
        self
    }
}

/// The byte offset where `key` (dotted, with `[i]` indices) is set in the TOML `text`, or,
/// for a key that is missing, where the deepest table holding it is.
fn key_offset(text: &str, key: &str) -> Option<usize> {
    use toml::de::{DeTable, DeValue};
    if key.is_empty() {
        return None;
    }
    let root = DeTable::parse(text).ok()?;
    let mut table = root.get_ref();
    let mut offset = None;
    let mut segments = key.split('.').peekable();
    while let Some(seg) = segments.next() {
        let (name, index) = match seg.split_once('[') {
            Some((n, rest)) => (n, rest.trim_end_matches(']').parse::<usize>().ok()),
            None => (seg, None),
        };
        let Some((k, mut v)) = table.iter().find(|(k, _)| k.get_ref().as_ref() == name) else {
            return offset;
        };
        offset = Some(k.span().start);
        if let Some(i) = index {
            let DeValue::Array(a) = v.get_ref() else {
                return offset;
            };
            let Some(item) = a.get(i) else {
                return offset;
            };
            v = item;
            offset = Some(v.span().start);
        }
        match v.get_ref() {
            DeValue::Table(t) if segments.peek().is_some() => table = t,
            _ => return offset,
        }
    }
    offset
}

/// A number for a message: plain where that is short, else in exponent form (regression:
/// `rate_hz = -5` printed its bounds as 300 digits each).
pub(crate) fn num(x: f64) -> String {
    let a = x.abs();
    if x == 0.0 || !x.is_finite() || (1e-4..1e9).contains(&a) {
        format!("{x}")
    } else {
        format!("{x:e}")
    }
}

/// The line (1-based) and column of a byte offset.
fn line_col(text: &str, offset: usize) -> (usize, usize) {
    let before = &text[..offset.min(text.len())];
    let line = before.matches('\n').count() + 1;
    let col = before
        .rfind('\n')
        .map_or(before.len(), |i| before.len() - i - 1)
        + 1;
    (line, col)
}

/// A `[sea]` error of tac-sea, named by its scenario key (`sea.hs`).
impl From<tac_sea::SeaSettingsError> for ScenarioError {
    fn from(e: tac_sea::SeaSettingsError) -> Self {
        Self::new(format!("sea.{}", e.key), e.message)
    }
}
