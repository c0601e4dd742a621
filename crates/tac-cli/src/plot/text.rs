//! Symbols in figure text with real subscripts and superscripts. Text between `$` signs is a
//! symbol in the series description's plain notation (`tac_sim::Quantity::symbol`): `_x` and
//! `^x` make the alphanumeric run x (or `{...}`) a subscript or a superscript, and Greek
//! letters are spelled out (`u_alpha1` is u with subscript alpha-1, `p_ref^t` is p with
//! subscript ref and superscript t). The Python module reads the same notation into
//! matplotlib's mathtext (`tac.plot._mathtext`).

use super::{PlotError, draw_err};
use plotters::coord::Shift;
use plotters::prelude::*;

/// Where a run of text sits.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Level {
    Base,
    Sub,
    Sup,
}

const GREEK: [(&str, &str); 9] = [
    ("alpha", "\u{3b1}"),
    ("beta", "\u{3b2}"),
    ("theta", "\u{3b8}"),
    ("zeta", "\u{3b6}"),
    ("eta", "\u{3b7}"),
    ("phi", "\u{3c6}"),
    ("psi", "\u{3c8}"),
    ("omega", "\u{3c9}"),
    ("nu", "\u{3bd}"),
];

/// A Greek letter's name at the start of `word` turned into the letter.
fn greek(word: &str) -> String {
    for (name, letter) in GREEK {
        if let Some(rest) = word.strip_prefix(name) {
            return format!("{letter}{rest}");
        }
    }
    word.to_string()
}

/// The runs of `text`: plain outside `$...$`, parsed inside.
fn runs(text: &str) -> Vec<(String, Level)> {
    let mut out = Vec::new();
    for (n, part) in text.split('$').enumerate() {
        if n % 2 == 0 {
            if !part.is_empty() {
                out.push((part.to_string(), Level::Base));
            }
            continue;
        }
        let chars: Vec<char> = part.chars().collect();
        let mut i = 0;
        let mut base = String::new();
        while i < chars.len() {
            let c = chars[i];
            if c == '_' || c == '^' {
                if !base.is_empty() {
                    out.push((greek(&std::mem::take(&mut base)), Level::Base));
                }
                let level = if c == '_' { Level::Sub } else { Level::Sup };
                i += 1;
                let mut run = String::new();
                if chars.get(i) == Some(&'{') {
                    i += 1;
                    while i < chars.len() && chars[i] != '}' {
                        run.push(chars[i]);
                        i += 1;
                    }
                    i += 1;
                } else {
                    while i < chars.len() && chars[i].is_alphanumeric() {
                        run.push(chars[i]);
                        i += 1;
                    }
                }
                out.push((greek(&run), level));
            } else {
                base.push(c);
                i += 1;
            }
        }
        if !base.is_empty() {
            out.push((greek(&base), Level::Base));
        }
    }
    out
}

/// Width in pixels of `text` at `size`.
pub fn width(area: &DrawingArea<BitMapBackend<'_>, Shift>, text: &str, size: f64) -> i32 {
    runs(text)
        .iter()
        .map(|(t, level)| {
            let s = if *level == Level::Base {
                size
            } else {
                0.7 * size
            };
            area.estimate_text_size(t, &TextStyle::from(("sans-serif", s).into_font()))
                .map_or(0, |(w, _)| w as i32)
        })
        .sum()
}

/// Draws `text` with its left end's baseline-centre at `(x, y)` (pixels).
pub fn draw(
    area: &DrawingArea<BitMapBackend<'_>, Shift>,
    (x, y): (i32, i32),
    text: &str,
    size: f64,
    color: &RGBColor,
) -> Result<(), PlotError> {
    let mut x = x;
    for (t, level) in runs(text) {
        let (s, dy) = match level {
            Level::Base => (size, 0.0),
            Level::Sub => (0.7 * size, 0.3 * size),
            Level::Sup => (0.7 * size, -0.35 * size),
        };
        let style = TextStyle::from(("sans-serif", s).into_font())
            .color(color)
            .pos(plotters::style::text_anchor::Pos::new(
                plotters::style::text_anchor::HPos::Left,
                plotters::style::text_anchor::VPos::Center,
            ));
        area.draw_text(&t, &style, (x, y + dy as i32))
            .map_err(draw_err)?;
        x += area
            .estimate_text_size(&t, &TextStyle::from(("sans-serif", s).into_font()))
            .map_or(0, |(w, _)| w as i32);
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn symbols_parse_into_runs() {
        assert_eq!(
            runs("$p_ref^t$ x"),
            vec![
                ("p".into(), Level::Base),
                ("ref".into(), Level::Sub),
                ("t".into(), Level::Sup),
                (" x".into(), Level::Base),
            ]
        );
        assert_eq!(
            runs("$u_alpha1$"),
            vec![("u".into(), Level::Base), ("\u{3b1}1".into(), Level::Sub)]
        );
        assert_eq!(runs("$theta$")[0].0, "\u{3b8}");
        assert_eq!(runs("$H_{s}$")[1], ("s".into(), Level::Sub));
        assert_eq!(runs("no symbol"), vec![("no symbol".into(), Level::Base)]);
    }
}
