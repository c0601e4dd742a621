//! ShipX / VERES motion transfer functions (`.re1`).
//!
//! Layout (VERES 4): six text lines; rho, g; Lpp, B, T; LCG, VCG; NOVEL, NOHEAD, NOFREQ, NDOF;
//! then for each speed a line VEL SINK TRIM XMTN ZMTN, for each heading a line with the heading
//! (deg), for each frequency a line with omega (rad/s) and NDOF lines `dof Re Im`.
//!
//! Conversion to the internal convention ([`super::rao`]): VERES axes are x aft, y starboard,
//! z up, and heading 0 is head sea with the waves travelling along +x_VERES; its phase
//! convention (motion Re[H e^{i omega t}] for elevation cos(omega t) at the origin) is ours. So
//! beta = pi - heading_VERES, and the DOFs are multiplied by diag(-1, 1, -1, -1, 1, -1), a
//! rotation by pi about y (the same map as the MSS toolbox). Rotations are in rad/m. The
//! reference point is VERES's motion reference point (XMTN aft of midships, ZMTN above the
//! keel), named in the table's description. Headings 0..180 are mirrored to the full circle.

use super::rao::{C64, RaoError, RaoTable};
use core::f64::consts::PI;

/// VERES -> {b} sign of each DOF.
const SIGNS: [f64; 6] = [-1.0, 1.0, -1.0, -1.0, 1.0, -1.0];

/// Ship particulars in the file's header.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VeresParticulars {
    /// Water density, kg/m^3, and gravity, m/s^2.
    pub rho: f64,
    /// Gravity, m/s^2.
    pub g: f64,
    /// Length between perpendiculars, breadth, draught, m.
    pub lpp: f64,
    /// Breadth, m.
    pub breadth: f64,
    /// Draught, m.
    pub draught: f64,
    /// Longitudinal and vertical centre of gravity as given, m.
    pub lcg: f64,
    /// Vertical centre of gravity above the keel, m.
    pub vcg: f64,
}

/// Parses a `.re1` file's text (`name` for error messages): one table per speed.
pub fn parse_re1(name: &str, text: &str) -> Result<(VeresParticulars, Vec<RaoTable>), RaoError> {
    let mut lines = text
        .lines()
        .enumerate()
        .skip(6)
        .filter(|(_, l)| !l.trim().is_empty());
    let err = |line: usize, what: String| RaoError::Parse {
        file: name.to_string(),
        line: line + 1,
        what,
    };
    let mut numbers = |want: usize, what: &str| -> Result<(usize, Vec<f64>), RaoError> {
        let (i, l) = lines
            .next()
            .ok_or_else(|| err(usize::MAX - 1, format!("file ends before {what}")))?;
        let v: Result<Vec<f64>, _> = l.split_whitespace().map(str::parse::<f64>).collect();
        let v = v.map_err(|e| err(i, format!("{what}: {e}")))?;
        if v.len() < want {
            return Err(err(
                i,
                format!("{what}: expected {want} numbers, found {}", v.len()),
            ));
        }
        Ok((i, v))
    };
    let (_, rg) = numbers(2, "rho, g")?;
    let (_, dims) = numbers(3, "Lpp, B, T")?;
    let (_, cg) = numbers(2, "LCG, VCG")?;
    let (ci, counts) = numbers(4, "NOVEL NOHEAD NOFREQ NDOF")?;
    let count = |x: f64, what: &str| {
        if (1.0..=10_000.0).contains(&x) && x.fract() == 0.0 {
            Ok(x as usize)
        } else {
            Err(err(ci, format!("{what} = {x} is not a count")))
        }
    };
    let (nv, nh, nf, ndof) = (
        count(counts[0], "NOVEL")?,
        count(counts[1], "NOHEAD")?,
        count(counts[2], "NOFREQ")?,
        count(counts[3], "NDOF")?,
    );
    if ndof != 6 {
        return Err(err(ci, format!("NDOF = {ndof}, only 6 is supported")));
    }
    let particulars = VeresParticulars {
        rho: rg[0],
        g: rg[1],
        lpp: dims[0],
        breadth: dims[1],
        draught: dims[2],
        lcg: cg[0],
        vcg: cg[1],
    };
    let mut tables = Vec::with_capacity(nv);
    for _ in 0..nv {
        let (_, sp) = numbers(5, "VEL SINK TRIM XMTN ZMTN")?;
        let mut omega = vec![0.0; nf];
        let mut heading = Vec::with_capacity(nh);
        let mut values = vec![[C64::new(0.0, 0.0); 6]; nh * nf];
        for h in 0..nh {
            let (_, hd) = numbers(1, "heading")?;
            heading.push(hd[0]);
            for w in 0..nf {
                let (wi, om) = numbers(1, "frequency")?;
                if h > 0 && (om[0] - omega[w]).abs() > 1e-6 {
                    return Err(err(
                        wi,
                        format!(
                            "frequency {} differs from {} of the first heading",
                            om[0], omega[w]
                        ),
                    ));
                }
                omega[w] = om[0];
                for _ in 0..6 {
                    let (di, d) = numbers(3, "dof Re Im")?;
                    let k = d[0] as usize;
                    if !(1..=6).contains(&k) {
                        return Err(err(di, format!("DOF {} out of 1..6", d[0])));
                    }
                    values[h * nf + w][k - 1] = C64::new(d[1], d[2]) * SIGNS[k - 1];
                }
            }
        }
        // beta = pi - heading_VERES: reverse the heading order to keep it increasing.
        let order: Vec<usize> = (0..nh).rev().collect();
        let beta: Vec<f64> = order
            .iter()
            .map(|&h| (PI - heading[h].to_radians()).max(0.0))
            .collect();
        let vals: Vec<[C64; 6]> = order
            .iter()
            .flat_map(|&h| values[h * nf..(h + 1) * nf].iter().copied())
            .collect();
        let description = format!(
            "VERES {name}: speed {} m/s, reference point XMTN {} m aft of midships, ZMTN {} m above the keel",
            sp[0], sp[3], sp[4]
        );
        tables.push(RaoTable::new(omega.clone(), beta, vals, sp[0], description)?.mirrored()?);
    }
    Ok((particulars, tables))
}
