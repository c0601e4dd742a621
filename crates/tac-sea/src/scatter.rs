//! Scatter diagrams: how often each sea state (H_s, period) occurs at a site, read from a CSV
//! table or generated from the DNV joint model (DNV-RP-C205, 2010, section 3.6.3): a
//! three-parameter Weibull distribution of H_s and a log-normal distribution of the
//! zero-crossing period T_z given H_s.
//!
//! Periods are either peak periods T_p or zero-crossing periods T_z (as in DNV's and IACS'
//! tables); [`ScatterDiagram::tp`] converts T_z to the T_p a JONSWAP spectrum needs with DNV's
//! relation between them (RP-C205 section 3.5.5: the ratio T_z / T_p of the JONSWAP spectrum
//! as a cubic in gamma, gamma itself from T_p / sqrt(H_s), solved by fixed-point iteration).

use super::spectrum::dnv_gamma;
use super::table_text::{ParseError, numeric_rows};

/// Which period a scatter diagram is tabulated against.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PeriodKind {
    /// Spectral peak period T_p, s.
    Peak,
    /// Zero-crossing period T_z (T_m02), s.
    ZeroCrossing,
}

impl PeriodKind {
    /// The CSV column name: `tp_s` or `tz_s`.
    pub fn column(self) -> &'static str {
        match self {
            Self::Peak => "tp_s",
            Self::ZeroCrossing => "tz_s",
        }
    }
}

/// Occurrences of sea states on an H_s x period grid (bin centres), any scale (counts, parts
/// per thousand, probabilities); cells not listed occur never.
#[derive(Debug, Clone, PartialEq)]
pub struct ScatterDiagram {
    /// Where the table comes from (file name or model).
    pub source: String,
    /// H_s bin centres, m, increasing.
    pub hs: Vec<f64>,
    /// Period bin centres, s, increasing.
    pub period: Vec<f64>,
    /// Which period `period` is.
    pub kind: PeriodKind,
    /// Occurrence of (`hs[i]`, `period[j]`) at `i * period.len() + j`, >= 0.
    pub occurrence: Vec<f64>,
}

/// Why a scatter diagram was refused.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ScatterError {
    /// A line of the CSV file.
    #[error(transparent)]
    Parse(#[from] ParseError),
    /// The arrays do not make a table.
    #[error("scatter diagram: {0}")]
    Shape(String),
}

/// The ratio T_z / T_p of a JONSWAP spectrum with peak factor gamma (DNV-RP-C205 section
/// 3.5.5, a fit valid for 1 <= gamma < 7).
pub fn tz_over_tp(gamma: f64) -> f64 {
    0.6673 + 0.05037 * gamma - 0.006230 * gamma * gamma + 0.0003341 * gamma.powi(3)
}

/// T_p (s) of the JONSWAP sea with zero-crossing period `tz` (s) and H_s `hs` (m), gamma
/// by [`dnv_gamma`] unless given: T_p = T_z / (T_z / T_p)(gamma(T_p)), iterated (gamma depends
/// on T_p; the map contracts, 30 steps reach rounding).
pub fn tp_from_tz(tz: f64, hs: f64, gamma: Option<f64>) -> f64 {
    let mut tp = tz / tz_over_tp(1.0);
    for _ in 0..30 {
        tp = tz / tz_over_tp(gamma.unwrap_or_else(|| dnv_gamma(hs, tp)));
    }
    tp
}

impl ScatterDiagram {
    /// A table from its bin centres and occurrences (`occurrence[i * period.len() + j]` for
    /// `hs[i]`, `period[j]`); checks that both axes increase, every value is finite and
    /// non-negative and something occurs.
    pub fn new(
        source: impl Into<String>,
        hs: Vec<f64>,
        period: Vec<f64>,
        kind: PeriodKind,
        occurrence: Vec<f64>,
    ) -> Result<Self, ScatterError> {
        let shape = |m: String| Err(ScatterError::Shape(m));
        for (name, axis) in [("hs", &hs), ("period", &period)] {
            if axis.is_empty() {
                return shape(format!("`{name}` is empty"));
            }
            if let Some(x) = axis.iter().find(|x| !(x.is_finite() && **x > 0.0)) {
                return shape(format!("`{name}` value {x} must be finite and > 0"));
            }
            if let Some(w) = axis.windows(2).find(|w| !(w[1] > w[0])) {
                return shape(format!("`{name}` must increase: {} then {}", w[0], w[1]));
            }
        }
        if occurrence.len() != hs.len() * period.len() {
            return shape(format!(
                "{} occurrences for {} x {} cells",
                occurrence.len(),
                hs.len(),
                period.len()
            ));
        }
        if let Some(x) = occurrence.iter().find(|x| !(x.is_finite() && **x >= 0.0)) {
            return shape(format!("occurrence {x} must be finite and >= 0"));
        }
        if !(occurrence.iter().sum::<f64>() > 0.0) {
            return shape("nothing occurs (all occurrences are 0)".into());
        }
        Ok(Self {
            source: source.into(),
            hs,
            period,
            kind,
            occurrence,
        })
    }

    /// Reads the long CSV layout: a header `hs_m,tp_s,occurrence` or `hs_m,tz_s,occurrence`,
    /// then one row per cell (`#` comments and blank lines skipped); cells not listed are 0.
    /// Every number is checked at its line; a cell listed twice is refused.
    pub fn from_csv(name: &str, text: &str) -> Result<Self, ScatterError> {
        let kind = if text
            .lines()
            .find(|l| !l.trim().is_empty() && !l.trim_start().starts_with('#'))
            .is_some_and(|h| h.contains("tz_s"))
        {
            PeriodKind::ZeroCrossing
        } else {
            PeriodKind::Peak
        };
        let rows = numeric_rows(name, text, &["hs_m", kind.column(), "occurrence"])?;
        let at = |line: usize, what: String| ParseError {
            file: name.to_string(),
            line,
            what,
        };
        for (line, v) in &rows {
            for (col, x) in ["hs_m", kind.column()].iter().zip(v) {
                if !(x.is_finite() && *x > 0.0) {
                    return Err(at(*line, format!("`{col}` {x} must be finite and > 0")).into());
                }
            }
            if !(v[2].is_finite() && v[2] >= 0.0) {
                return Err(at(*line, format!("`occurrence` {} must be >= 0", v[2])).into());
            }
        }
        let axis = |c: usize| {
            let mut a: Vec<f64> = rows.iter().map(|(_, v)| v[c]).collect();
            a.sort_by(f64::total_cmp);
            a.dedup();
            a
        };
        let (hs, period) = (axis(0), axis(1));
        let mut occurrence = vec![0.0; hs.len() * period.len()];
        let mut seen = vec![0usize; occurrence.len()];
        for (line, v) in &rows {
            let i = hs.partition_point(|&h| h < v[0]);
            let j = period.partition_point(|&p| p < v[1]);
            let k = i * period.len() + j;
            if seen[k] != 0 {
                return Err(at(
                    *line,
                    format!(
                        "cell hs_m = {}, {} = {} already given at line {}",
                        v[0],
                        kind.column(),
                        v[1],
                        seen[k]
                    ),
                )
                .into());
            }
            seen[k] = *line;
            occurrence[k] = v[2];
        }
        // Every value passed its line; what is left to refuse is the table as a whole (nothing
        // occurs), named at the header.
        let header = text
            .lines()
            .position(|l| !l.trim().is_empty() && !l.trim_start().starts_with('#'))
            .map_or(1, |i| i + 1);
        Self::new(name, hs, period, kind, occurrence).map_err(|e| match e {
            ScatterError::Shape(what) => at(header, what).into(),
            e => e,
        })
    }

    /// The long CSV layout read by [`Self::from_csv`] (cells that occur only).
    pub fn to_csv(&self) -> String {
        // The source is a comment line: a line break in it would end the comment.
        let source = self.source.replace(['\n', '\r'], " ");
        let mut out = format!("# {source}\nhs_m,{},occurrence\n", self.kind.column());
        for (i, &h) in self.hs.iter().enumerate() {
            for (j, &p) in self.period.iter().enumerate() {
                let o = self.occurrence[i * self.period.len() + j];
                if o > 0.0 {
                    out.push_str(&format!("{h},{p},{o}\n"));
                }
            }
        }
        out
    }

    /// Occurrences normalised to probabilities (summing to 1), in the same layout.
    pub fn probabilities(&self) -> Vec<f64> {
        let total: f64 = self.occurrence.iter().sum();
        self.occurrence.iter().map(|o| o / total).collect()
    }

    /// The peak period (s) of cell (`hs[i]`, `period[j]`): the period itself, or converted from
    /// T_z by [`tp_from_tz`] (gamma from the DNV rule unless given).
    pub fn tp(&self, i: usize, j: usize, gamma: Option<f64>) -> f64 {
        match self.kind {
            PeriodKind::Peak => self.period[j],
            PeriodKind::ZeroCrossing => tp_from_tz(self.period[j], self.hs[i], gamma),
        }
    }
}

/// The DNV joint model of H_s and T_z (DNV-RP-C205 section 3.6.3): H_s three-parameter Weibull,
/// F(h) = 1 - exp(-((h - gamma) / alpha)^beta); ln T_z given H_s normal with mean
/// mu = a0 + a1 h^a2 and standard deviation sigma = b0 + b1 exp(b2 h).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DnvJointModel {
    /// Weibull scale alpha, m.
    pub alpha: f64,
    /// Weibull shape beta.
    pub beta: f64,
    /// Weibull location gamma, m.
    pub gamma: f64,
    /// Mean of ln T_z: a0, a1, a2.
    pub a: [f64; 3],
    /// Standard deviation of ln T_z: b0, b1, b2.
    pub b: [f64; 3],
}

/// The standard normal CDF, by erfc (W. J. Cody's rational approximations via libm).
fn normal_cdf(x: f64) -> f64 {
    0.5 * libm::erfc(-x / core::f64::consts::SQRT_2)
}

impl DnvJointModel {
    /// The North Atlantic, with the parameters DNV-RP-C205 (2010, section 3.6.3) gives for it
    /// (the sea area DNV recommends for design of ships in world-wide trade): alpha 3.041 m,
    /// beta 1.484, gamma 0.661 m; a = (0.700, 1.27, 0.131), b = (0.1334, 0.0264, -0.1906).
    pub fn north_atlantic() -> Self {
        Self {
            alpha: 3.041,
            beta: 1.484,
            gamma: 0.661,
            a: [0.700, 1.27, 0.131],
            b: [0.1334, 0.0264, -0.1906],
        }
    }

    /// The bins the project's North Atlantic site uses: centres H_s 0.5 .. 16.5 m and
    /// T_z 3.5 .. 18.5 s, 1 m x 1 s (the `dnv-north-atlantic` site of `tac operability`).
    pub fn north_atlantic_bins() -> (Vec<f64>, Vec<f64>) {
        (
            (0..17).map(|i| 0.5 + f64::from(i)).collect(),
            (0..16).map(|j| 3.5 + f64::from(j)).collect(),
        )
    }

    /// P(H_s <= h).
    pub fn hs_cdf(&self, h: f64) -> f64 {
        if h <= self.gamma {
            return 0.0;
        }
        1.0 - (-((h - self.gamma) / self.alpha).powf(self.beta)).exp()
    }

    /// P(T_z <= t | H_s = h).
    pub fn tz_cdf(&self, t: f64, h: f64) -> f64 {
        if t <= 0.0 {
            return 0.0;
        }
        let mu = self.a[0] + self.a[1] * h.powf(self.a[2]);
        let sigma = self.b[0] + self.b[1] * (self.b[2] * h).exp();
        normal_cdf((t.ln() - mu) / sigma)
    }

    /// The model's probabilities on the bins centred at `hs` and `tz` (widths from the spacing
    /// of neighbouring centres; the outer bins reach 0 and infinity, so the table sums to 1):
    /// the H_s bin's probability split over T_z by the conditional CDF, integrated over the
    /// H_s bin by 16-point midpoint sums.
    pub fn diagram(&self, hs: Vec<f64>, tz: Vec<f64>) -> Result<ScatterDiagram, ScatterError> {
        let edges = |c: &[f64]| -> Vec<f64> {
            let mut e = vec![0.0];
            e.extend(c.windows(2).map(|w| 0.5 * (w[0] + w[1])));
            e.push(f64::INFINITY);
            e
        };
        // Validate the axes first (a one-cell table of ones).
        ScatterDiagram::new("", hs.clone(), tz.clone(), PeriodKind::ZeroCrossing, {
            vec![1.0; hs.len() * tz.len()]
        })?;
        let (he, te) = (edges(&hs), edges(&tz));
        let mut occurrence = vec![0.0; hs.len() * tz.len()];
        for i in 0..hs.len() {
            let (lo, hi) = (he[i].max(self.gamma), he[i + 1]);
            if hi <= lo {
                continue;
            }
            // Integrate over the H_s bin in equal-probability slices (the last bin is open).
            let (f_lo, f_hi) = (self.hs_cdf(lo), self.hs_cdf(hi));
            const SLICES: usize = 16;
            for s in 0..SLICES {
                let f = f_lo + (f_hi - f_lo) * (s as f64 + 0.5) / SLICES as f64;
                let h = self.gamma + self.alpha * (-(1.0 - f).ln()).powf(1.0 / self.beta);
                let w = (f_hi - f_lo) / SLICES as f64;
                for j in 0..tz.len() {
                    let p = self.tz_cdf(te[j + 1], h) - self.tz_cdf(te[j], h);
                    occurrence[i * tz.len() + j] += w * p;
                }
            }
        }
        ScatterDiagram::new(
            format!(
                "DNV joint model (alpha {}, beta {}, gamma {}, a {:?}, b {:?})",
                self.alpha, self.beta, self.gamma, self.a, self.b
            ),
            hs,
            tz,
            PeriodKind::ZeroCrossing,
            occurrence,
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tz_to_tp_inverts_the_dnv_ratio() {
        // gamma 1 (PM): T_z = 0.71177 T_p (0.6673 + 0.05037 - 0.006230 + 0.0003341).
        assert!((tp_from_tz(7.1177, 1.0, Some(1.0)) - 10.0).abs() < 1e-4);
        // gamma from the DNV rule: the T_p found gives back T_z through its own gamma.
        for (tz, hs) in [(5.5, 2.0), (8.5, 6.0), (4.5, 3.0), (11.5, 1.0)] {
            let tp = tp_from_tz(tz, hs, None);
            let back = tp * tz_over_tp(dnv_gamma(hs, tp));
            assert!((back - tz).abs() < 1e-9, "{tz} {hs}: {tp} gives {back}");
        }
    }

    #[test]
    fn joint_model_sums_to_one_and_matches_its_marginal() {
        let m = DnvJointModel::north_atlantic();
        let (hs, tz) = DnvJointModel::north_atlantic_bins();
        let d = m.diagram(hs.clone(), tz.clone()).unwrap();
        let p = d.probabilities();
        assert!((d.occurrence.iter().sum::<f64>() - 1.0).abs() < 1e-9);
        // Marginal of H_s bin 2.5 (2..3 m) against the Weibull CDF directly.
        let row: f64 = p[2 * tz.len()..3 * tz.len()].iter().sum();
        assert!((row - (m.hs_cdf(3.0) - m.hs_cdf(2.0))).abs() < 1e-9);
        // The median T_z at H_s 3 m is exp(mu): half the conditional mass below it.
        let mu = 0.7 + 1.27 * 3f64.powf(0.131);
        assert!((m.tz_cdf(mu.exp(), 3.0) - 0.5).abs() < 1e-12);
    }

    #[test]
    fn csv_round_trip_and_errors_at_their_line() {
        let text = "# site\nhs_m,tz_s,occurrence\n0.5,4.5,10\n1.5,4.5,3\n1.5,6.5,2\n";
        let d = ScatterDiagram::from_csv("s.csv", text).unwrap();
        assert_eq!(d.kind, PeriodKind::ZeroCrossing);
        assert_eq!(d.hs, vec![0.5, 1.5]);
        assert_eq!(d.period, vec![4.5, 6.5]);
        assert_eq!(d.occurrence, vec![10.0, 0.0, 3.0, 2.0]);
        let again = ScatterDiagram::from_csv("s.csv", &d.to_csv()).unwrap();
        assert_eq!(again.occurrence, d.occurrence);
        let dup = "hs_m,tp_s,occurrence\n1,5,1\n1,5,2\n";
        let e = ScatterDiagram::from_csv("d.csv", dup)
            .unwrap_err()
            .to_string();
        assert!(e.starts_with("d.csv:3:") && e.contains("line 2"), "{e}");
        let neg = "hs_m,tp_s,occurrence\n1,5,-1\n";
        let e = ScatterDiagram::from_csv("n.csv", neg)
            .unwrap_err()
            .to_string();
        assert!(e.starts_with("n.csv:2:") && e.contains("occurrence"), "{e}");
        let zero = "hs_m,tp_s,occurrence\n1,5,0\n";
        assert!(ScatterDiagram::from_csv("z.csv", zero).is_err());
    }
}
