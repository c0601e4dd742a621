//! A plain CSV layout for RAO tables, already in the internal convention of [`super::rao`].
//!
//! Header `omega,beta_deg,dof,re,im`, then one line per (frequency, heading, DOF): omega in
//! rad/s, beta in degrees (direction of travel from +x_b towards +y_b: 0 following, 180 head
//! sea), dof 1..6 (surge, sway, heave, roll, pitch, yaw; rotations in rad/m), and the complex
//! RAO. Every (omega, beta) pair must carry all six DOFs. Lines starting with `#` are comments.
//! Headings over the full circle are used as given; tables that stop at 180 deg are mirrored.

use super::rao::{C64, RaoError, RaoTable};
use super::table_text::numeric_rows;
use core::fmt::Write;

/// The header line.
pub const RAO_CSV_HEADER: &str = "omega,beta_deg,dof,re,im";
const RAO_CSV_COLUMNS: [&str; 5] = ["omega", "beta_deg", "dof", "re", "im"];

/// Writes `table` in the CSV layout (full precision, so reading it back is exact).
pub fn rao_to_csv(table: &RaoTable) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "# {}", table.description.replace('\n', " "));
    let _ = writeln!(s, "{RAO_CSV_HEADER}");
    for (h, beta) in table.headings().iter().enumerate() {
        for (w, omega) in table.omega().iter().enumerate() {
            if let Some(v) = table.at(h, w) {
                for (k, c) in v.iter().enumerate() {
                    let _ = writeln!(
                        s,
                        "{omega:?},{:?},{},{:?},{:?}",
                        beta.to_degrees(),
                        k + 1,
                        c.re,
                        c.im
                    );
                }
            }
        }
    }
    s
}

/// Reads the CSV layout (`name` for error messages).
pub fn rao_from_csv(name: &str, text: &str) -> Result<RaoTable, RaoError> {
    let mut rows = Vec::new();
    for (line, v) in numeric_rows(name, text, &RAO_CSV_COLUMNS)? {
        if !(v[2] >= 1.0 && v[2] <= 6.0 && v[2].fract() == 0.0) {
            return Err(RaoError::Parse {
                file: name.to_string(),
                line,
                what: format!("dof {} is not 1..6", v[2]),
            });
        }
        rows.push((v[0], v[1].to_radians(), v[2] as usize, C64::new(v[3], v[4])));
    }
    let axis = |sel: fn(&(f64, f64, usize, C64)) -> f64| {
        let mut a: Vec<f64> = rows.iter().map(sel).collect();
        a.sort_by(f64::total_cmp);
        a.dedup_by(|x, y| (*x - *y).abs() < 1e-12);
        a
    };
    let (omega, beta) = (axis(|r| r.0), axis(|r| r.1));
    let nw = omega.len();
    let mut values = vec![[C64::new(f64::NAN, f64::NAN); 6]; nw * beta.len()];
    for (w_val, b_val, k, c) in rows {
        let w = omega.partition_point(|&x| x < w_val - 1e-12);
        let h = beta.partition_point(|&x| x < b_val - 1e-12);
        values[h * nw + w][k - 1] = c;
    }
    if let Some(i) = values.iter().position(|v| v.iter().any(|c| c.re.is_nan())) {
        return Err(RaoError::Shape(format!(
            "{name}: missing DOFs at omega {} rad/s, beta {} deg",
            omega[i % nw],
            beta[i / nw].to_degrees()
        )));
    }
    let table = RaoTable::new(omega, beta, values, 0.0, format!("CSV {name}"))?;
    let one_sided = table
        .headings()
        .iter()
        .all(|&b| b <= core::f64::consts::PI + 1e-9);
    if one_sided {
        table.mirrored()
    } else {
        Ok(table)
    }
}
