//! WAMIT motion RAOs (`.4` output: PER BETA I Mod Pha Re Im per line).
//!
//! Conversion to the internal convention ([`super::rao`]): WAMIT's body axes are x forward,
//! y port, z up, BETA is the direction the waves travel (deg from +x towards +y, 0 following
//! sea), and it uses e^{+i omega t} with the elevation Re[A e^{i omega t}], which is our phase
//! convention. So beta = -BETA (mod 2 pi), and the DOFs are multiplied by
//! diag(1, -1, -1, 1, -1, -1), a rotation by pi about x. WAMIT normalises translations by A and
//! rotations by A / ULEN: rotations are divided by `ulen` (m) to get rad/m. PER <= 0 (zero or
//! infinite period) lines are skipped. The reference point is WAMIT's body origin. BETA within
//! 0..180 is mirrored to the full circle.

use super::rao::{C64, RaoError, RaoTable};
use core::f64::consts::PI;

const SIGNS: [f64; 6] = [1.0, -1.0, -1.0, 1.0, -1.0, -1.0];

/// Parses a `.4` file's text; `ulen` is WAMIT's length scale (m), from its `.gdf`.
pub fn parse_4(name: &str, text: &str, ulen: f64) -> Result<RaoTable, RaoError> {
    if !(ulen.is_finite() && ulen > 0.0) {
        return Err(RaoError::Axis(format!("ulen = {ulen} must be > 0 m")));
    }
    let mut rows: Vec<(f64, f64, usize, C64)> = Vec::new();
    for (i, line) in text.lines().enumerate() {
        if line.trim().is_empty() {
            continue;
        }
        let v: Result<Vec<f64>, _> = line.split_whitespace().map(str::parse::<f64>).collect();
        let v = v.map_err(|e| RaoError::Parse {
            file: name.into(),
            line: i + 1,
            what: e.to_string(),
        })?;
        if v.len() != 7 {
            return Err(RaoError::Parse {
                file: name.into(),
                line: i + 1,
                what: format!("expected 7 columns, found {}", v.len()),
            });
        }
        let k = v[2] as usize;
        if !(1..=6).contains(&k) {
            return Err(RaoError::Parse {
                file: name.into(),
                line: i + 1,
                what: format!("DOF {} out of 1..6", v[2]),
            });
        }
        if v[0] <= 0.0 {
            continue;
        }
        let scale = if k >= 4 {
            SIGNS[k - 1] / ulen
        } else {
            SIGNS[k - 1]
        };
        rows.push((2.0 * PI / v[0], v[1], k, C64::new(v[5], v[6]) * scale));
    }
    let mut omega: Vec<f64> = rows.iter().map(|r| r.0).collect();
    omega.sort_by(f64::total_cmp);
    omega.dedup_by(|a, b| (*a - *b).abs() < 1e-9);
    let mut betas: Vec<f64> = rows.iter().map(|r| r.1).collect();
    betas.sort_by(f64::total_cmp);
    betas.dedup_by(|a, b| (*a - *b).abs() < 1e-9);
    // Internal beta = -BETA: BETA in [0, 180] maps to 0 and (180, 360]; take the table as the
    // starboard-side image and mirror: H(2 pi - b) is the port side.
    let nw = omega.len();
    let mut values = vec![[C64::new(0.0, 0.0); 6]; betas.len() * nw];
    let mut filled = vec![0u8; betas.len() * nw];
    for (w_val, b, k, c) in rows {
        let w = omega
            .iter()
            .position(|&x| (x - w_val).abs() < 1e-9)
            .unwrap_or(0);
        let h = betas
            .iter()
            .position(|&x| (x - b).abs() < 1e-9)
            .unwrap_or(0);
        values[h * nw + w][k - 1] = c;
        filled[h * nw + w] |= 1 << (k - 1);
    }
    if let Some(i) = filled.iter().position(|&f| f != 0b11_1111) {
        return Err(RaoError::Shape(format!(
            "{name}: missing DOFs at period {:.4} s, BETA {} deg",
            2.0 * PI / omega[i % nw],
            betas[i / nw]
        )));
    }
    // A wave travelling at BETA (towards port for BETA in (0, 180)) is, in {b}, beta = -BETA;
    // its mirror image travels at +BETA with H mirrored. Build the [0, pi] side from the mirror.
    let mirrored: Vec<[C64; 6]> = values
        .iter()
        .map(|v| core::array::from_fn(|k| v[k] * super::rao::MIRROR[k]))
        .collect();
    let beta: Vec<f64> = betas.iter().map(|b| b.to_radians()).collect();
    let description =
        format!("WAMIT {name}: reference point at the WAMIT body origin, ULEN {ulen} m");
    RaoTable::new(omega, beta, mirrored, 0.0, description)?.mirrored()
}
