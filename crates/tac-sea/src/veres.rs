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
use super::rao_rows::{at, check_omega, check_value, dof_index, in_file};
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

/// Parses a `.re1` file's text (`name` for error messages): one table per speed. Each number
/// is checked on its line: particulars within physical ranges (rho 800-1100 kg/m^3, g 9.7-9.9
/// m/s^2, dimensions (0, 1000] m), speed within +-30 m/s, headings increasing in [0, 360] deg,
/// frequencies increasing in (0, 50] rad/s and the same for every heading, each DOF 1..6 once
/// per frequency, RAO parts finite within 1e3.
pub fn parse_re1(name: &str, text: &str) -> Result<(VeresParticulars, Vec<RaoTable>), RaoError> {
    if text.trim().is_empty() {
        return Err(at(name, 1, "empty file: expected the VERES .re1 header"));
    }
    let mut r = Reader {
        name,
        lines: text
            .lines()
            .enumerate()
            .skip(6)
            .filter(|(_, l)| !l.trim().is_empty())
            .collect(),
        next: 0,
        last_line: text.lines().count(),
    };
    let (particulars, [nv, nh, nf]) = r.particulars()?;
    let mut tables = Vec::with_capacity(nv.min(100));
    for _ in 0..nv {
        tables.push(r.speed_table(nh, nf)?);
    }
    Ok((particulars, tables))
}

/// The non-blank lines of a `.re1` file after its title lines, read in order, each number
/// checked where it stands.
struct Reader<'a> {
    name: &'a str,
    /// (0-based line number, text).
    lines: Vec<(usize, &'a str)>,
    next: usize,
    last_line: usize,
}

impl Reader<'_> {
    /// The next line's numbers (at least `want`, all finite) and its 1-based line number.
    fn numbers(&mut self, want: usize, what: &str) -> Result<(usize, Vec<f64>), RaoError> {
        let name = self.name;
        let &(i, l) = self
            .lines
            .get(self.next)
            .ok_or_else(|| at(name, self.last_line, format!("the file ends before {what}")))?;
        self.next += 1;
        let v: Result<Vec<f64>, _> = l.split_whitespace().map(str::parse::<f64>).collect();
        let v = v.map_err(|e| at(name, i + 1, format!("{what}: {e}")))?;
        if v.len() < want {
            return Err(at(
                name,
                i + 1,
                format!("{what}: expected {want} numbers, found {}", v.len()),
            ));
        }
        if let Some(x) = v.iter().find(|x| !x.is_finite()) {
            return Err(at(name, i + 1, format!("{what}: {x} is not finite")));
        }
        Ok((i + 1, v))
    }

    /// `x` if it lies in [lo, hi], else an error at `line`.
    fn within(&self, line: usize, what: &str, x: f64, lo: f64, hi: f64) -> Result<f64, RaoError> {
        if (lo..=hi).contains(&x) {
            Ok(x)
        } else {
            Err(at(
                self.name,
                line,
                format!("{what} = {x} is outside [{lo}, {hi}]"),
            ))
        }
    }

    /// The particulars and the counts of speeds, headings and frequencies.
    fn particulars(&mut self) -> Result<(VeresParticulars, [usize; 3]), RaoError> {
        let (l, rg) = self.numbers(2, "rho, g")?;
        self.within(l, "rho (kg/m^3)", rg[0], 800.0, 1100.0)?;
        self.within(l, "g (m/s^2)", rg[1], 9.7, 9.9)?;
        let (l, dims) = self.numbers(3, "Lpp, B, T")?;
        for (what, x) in ["Lpp (m)", "B (m)", "T (m)"].iter().zip(&dims) {
            self.within(l, what, *x, 1e-3, 1e3)?;
        }
        let (l, cg) = self.numbers(2, "LCG, VCG")?;
        self.within(l, "LCG (m)", cg[0], -1e3, 1e3)?;
        self.within(l, "VCG (m)", cg[1], -1e3, 1e3)?;
        let (ci, counts) = self.numbers(4, "NOVEL NOHEAD NOFREQ NDOF")?;
        let count = |x: f64, what: &str| {
            if (1.0..=10_000.0).contains(&x) && x.fract() == 0.0 {
                Ok(x as usize)
            } else {
                Err(at(
                    self.name,
                    ci,
                    format!("{what} = {x} is not a count in 1..10000"),
                ))
            }
        };
        let (nv, nh, nf, ndof) = (
            count(counts[0], "NOVEL")?,
            count(counts[1], "NOHEAD")?,
            count(counts[2], "NOFREQ")?,
            count(counts[3], "NDOF")?,
        );
        if ndof != 6 {
            return Err(at(
                self.name,
                ci,
                format!("NDOF = {ndof}, only 6 is supported"),
            ));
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
        Ok((particulars, [nv, nh, nf]))
    }

    /// One speed's table: `nh` headings of `nf` frequencies, each with its six DOFs.
    fn speed_table(&mut self, nh: usize, nf: usize) -> Result<RaoTable, RaoError> {
        let name = self.name;
        let (sl, sp) = self.numbers(5, "VEL SINK TRIM XMTN ZMTN")?;
        self.within(sl, "VEL (m/s)", sp[0], -30.0, 30.0)?;
        let mut omega = vec![0.0; nf];
        let mut heading: Vec<f64> = Vec::with_capacity(nh.min(360));
        let mut values = Vec::with_capacity((nh * nf).min(1 << 20));
        for h in 0..nh {
            let (hl, hd) = self.numbers(1, "heading")?;
            self.within(hl, "heading (deg)", hd[0], 0.0, 360.0)?;
            if let Some(&prev) = heading.last()
                && !(hd[0] > prev)
            {
                return Err(at(
                    name,
                    hl,
                    format!("heading {} does not increase (previous {prev})", hd[0]),
                ));
            }
            heading.push(hd[0]);
            for w in 0..nf {
                self.frequency(h, w, &mut omega)?;
                values.push(self.dofs()?);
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
        RaoTable::new(omega, beta, vals, sp[0], description)
            .and_then(RaoTable::mirrored)
            .map_err(in_file(name, sl))
    }

    /// Frequency `w` of heading `h`: increasing along the first heading (which sets `omega`),
    /// the same for every other.
    fn frequency(&mut self, h: usize, w: usize, omega: &mut [f64]) -> Result<(), RaoError> {
        let name = self.name;
        let (wl, om) = self.numbers(1, "frequency")?;
        if h == 0 {
            check_omega(name, wl, om[0])?;
            if w > 0 && !(om[0] > omega[w - 1]) {
                return Err(at(
                    name,
                    wl,
                    format!(
                        "frequency {} does not increase (previous {})",
                        om[0],
                        omega[w - 1]
                    ),
                ));
            }
            omega[w] = om[0];
        } else if (om[0] - omega[w]).abs() > 1e-6 {
            return Err(at(
                name,
                wl,
                format!(
                    "frequency {} differs from {} of the first heading",
                    om[0], omega[w]
                ),
            ));
        }
        Ok(())
    }

    /// The six DOFs of one frequency, each once, in this project's signs.
    fn dofs(&mut self) -> Result<[C64; 6], RaoError> {
        let name = self.name;
        let mut v = [C64::new(0.0, 0.0); 6];
        let mut given = [0usize; 6];
        for _ in 0..6 {
            let (dl, d) = self.numbers(3, "dof Re Im")?;
            let k = dof_index(name, dl, d[0])?;
            if given[k] != 0 {
                return Err(at(
                    name,
                    dl,
                    format!(
                        "DOF {} given twice for this frequency (first on line {})",
                        k + 1,
                        given[k]
                    ),
                ));
            }
            given[k] = dl;
            v[k] = check_value(name, dl, d[1], d[2])? * SIGNS[k];
        }
        Ok(v)
    }
}
