//! The tables of the guide made from the code: every scenario key with the paper's value, the
//! series columns (`tac_sim::SERIES`) and the metrics (`tac_sim::METRIC_UNITS`).

use tac_sim::{METRIC_UNITS, SERIES, Scenario};

/// (marker name, Markdown table) of each generated table.
pub fn tables() -> Vec<(&'static str, String)> {
    vec![
        ("scenario-keys", scenario_keys()),
        ("series-columns", series_columns()),
        ("metrics", metrics()),
    ]
}

/// A TOML value as a table cell.
fn cell(v: &toml::Value) -> String {
    let s = v.to_string();
    if s.len() > 60 {
        format!("`{}...`", &s[..57])
    } else {
        format!("`{s}`")
    }
}

/// The keys under `prefix` of `table`, dotted, with their values.
fn keys(prefix: &str, table: &toml::Table, out: &mut Vec<(String, String)>) {
    for (k, v) in table {
        let key = if prefix.is_empty() {
            k.clone()
        } else {
            format!("{prefix}.{k}")
        };
        match v {
            toml::Value::Table(t) => keys(&key, t, out),
            v => out.push((key, cell(v))),
        }
    }
}

/// Every key of the paper's scenario as `tac preset` prints it, with its value. Optional keys
/// absent from the preset (a load, faults, a recorded motion, a spectrum table) are in the
/// key's section of this chapter and in the scenario files of `scenarios/`.
fn scenario_keys() -> String {
    let table: toml::Table = toml::from_str(&Scenario::paper().to_toml()).unwrap();
    let mut rows = Vec::new();
    keys("", &table, &mut rows);
    let mut s = String::from("| key | the paper's value |\n|---|---|\n");
    for (k, v) in rows {
        s.push_str(&format!("| `{k}` | {v} |\n"));
    }
    s
}

fn series_columns() -> String {
    let mut s = String::from(
        "| column | symbol | frame | components | unit | what |\n|---|---|---|---|---|---|\n",
    );
    for c in &SERIES {
        let comps = c.components.join(", ");
        s.push_str(&format!(
            "| `{}` | {} | {} | {} | {} | {} |\n",
            c.name,
            c.symbol,
            c.frame,
            comps,
            c.units.join(", "),
            c.description.replace('|', "\\|")
        ));
    }
    s
}

fn metrics() -> String {
    let mut s = String::from("| metric (dotted key) | unit | what |\n|---|---|---|\n");
    for m in &METRIC_UNITS {
        s.push_str(&format!(
            "| `{}` | {} | {} |\n",
            m.key,
            m.unit,
            m.description.replace('|', "\\|")
        ));
    }
    s
}
