//! Where an RAO table is asked for what it does not hold: frequencies beyond its first and last
//! (where it can only extrapolate) and headings across a gap in its directions (where linear
//! interpolation between distant headings can be far off: sway at beam seas from 90 deg on
//! either side of it, say). A documented policy says what such a query gets; every use that
//! met one reports a [`RaoNotice`] naming where, how often and how much of the waves' variance
//! it concerned, so that nothing is extrapolated without a word.

use crate::rao::{C64, RaoTable};
use core::f64::consts::PI;
use core::fmt;

/// What a query beyond an RAO table's frequencies gets (headings across a gap are interpolated
/// under `Hold` and `Zero`, and reported).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "snake_case"))]
pub enum Extrapolation {
    /// The table's end values (below its first frequency the first, above its last the last),
    /// reported: right for heave and pitch at long waves, conservative for short ones.
    #[default]
    Hold,
    /// No motion beyond the table's frequencies, reported: the wave energy there is dropped.
    Zero,
    /// Refused: a component beyond the table's frequencies or across a heading gap is an error.
    Refuse,
}

impl Extrapolation {
    /// Every policy, in the order of [`Extrapolation::name`].
    pub const ALL: [Extrapolation; 3] = [Self::Hold, Self::Zero, Self::Refuse];

    /// The name in scenario files and Python: `hold`, `zero`, `refuse`.
    pub fn name(self) -> &'static str {
        match self {
            Self::Hold => "hold",
            Self::Zero => "zero",
            Self::Refuse => "refuse",
        }
    }

    /// The policy of a name.
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|p| p.name() == name)
    }
}

/// Queries on one side of a table's frequencies, or across one heading gap.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Outside {
    /// Queries (wave components, or frequencies of a transfer function) concerned.
    pub count: usize,
    /// Their share of the weight given (the waves' variance), 0..1.
    pub share: f64,
}

/// A span between neighbouring headings of a table wider than twice its median spacing.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct HeadingGap {
    /// The table's heading before the gap, degrees.
    pub from_deg: f64,
    /// The next heading (counter-clockwise, wrapping through 360), degrees.
    pub to_deg: f64,
    /// What was queried inside it.
    pub queried: Outside,
}

/// A use of an RAO table that went beyond its data, and the policy that applied.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct RaoNotice {
    /// The policy.
    pub policy: Extrapolation,
    /// The table's frequency range, rad/s.
    pub omega_range_rad_s: [f64; 2],
    /// Queries below the first frequency.
    pub below: Outside,
    /// Queries above the last frequency.
    pub above: Outside,
    /// Heading gaps that were queried inside.
    pub gaps: Vec<HeadingGap>,
}

impl fmt::Display for RaoNotice {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let [lo, hi] = self.omega_range_rad_s;
        let pct = |s: f64| 100.0 * s;
        let beyond = match self.policy {
            Extrapolation::Hold => "took the end value",
            Extrapolation::Zero => "took zero motion",
            Extrapolation::Refuse => "are refused",
        };
        write!(
            f,
            "RAO table used beyond its data (policy `{}`):",
            self.policy.name()
        )?;
        let mut first = true;
        let mut sep = |f: &mut fmt::Formatter<'_>| {
            let s = if first { " " } else { "; " };
            first = false;
            f.write_str(s)
        };
        for (o, side, w) in [(self.below, "below", lo), (self.above, "above", hi)] {
            if o.count > 0 {
                sep(f)?;
                write!(
                    f,
                    "{} queries ({:.2} % of the wave variance) {side} its {} frequency {w:.4} \
                     rad/s {beyond}",
                    o.count,
                    pct(o.share),
                    if side == "below" { "first" } else { "last" }
                )?;
            }
        }
        for g in &self.gaps {
            sep(f)?;
            write!(
                f,
                "{} queries ({:.2} % of the wave variance) between its headings {:.1} and \
                 {:.1} deg, a gap over twice its median spacing, {}",
                g.queried.count,
                pct(g.queried.share),
                g.from_deg,
                g.to_deg,
                if self.policy == Extrapolation::Refuse {
                    "are refused"
                } else {
                    "interpolated across it"
                }
            )?;
        }
        Ok(())
    }
}

/// Tallies the queries of one use of a table ([`RaoTable::coverage`]).
#[derive(Debug, Clone)]
pub struct Coverage<'a> {
    table: &'a RaoTable,
    policy: Extrapolation,
    /// (before, after) heading indices of each gap.
    gaps: Vec<(usize, usize)>,
    below: Outside,
    above: Outside,
    in_gap: Vec<Outside>,
    total: f64,
}

const NONE: Outside = Outside {
    count: 0,
    share: 0.0,
};

impl RaoTable {
    /// The spans between neighbouring headings (wrapping) wider than twice the table's median
    /// spacing, as (index before, index after); none for a table of one heading (it holds one
    /// direction for all: that is its documented meaning).
    pub fn heading_gaps(&self) -> Vec<(usize, usize)> {
        let h = self.headings();
        let n = h.len();
        if n < 2 {
            return Vec::new();
        }
        let span = |i: usize| (h[(i + 1) % n] - h[i]).rem_euclid(2.0 * PI);
        let mut spans: Vec<f64> = (0..n).map(span).collect();
        spans.sort_by(f64::total_cmp);
        let median = spans[n / 2];
        (0..n)
            .filter(|&i| span(i) > 2.0 * median + 1e-9)
            .map(|i| (i, (i + 1) % n))
            .collect()
    }

    /// A tally of queries under `policy`: feed it with [`Coverage::query`], then
    /// [`Coverage::finish`].
    pub fn coverage(&self, policy: Extrapolation) -> Coverage<'_> {
        let gaps = self.heading_gaps();
        Coverage {
            table: self,
            policy,
            in_gap: vec![NONE; gaps.len()],
            gaps,
            below: NONE,
            above: NONE,
            total: 0.0,
        }
    }

    /// H(omega, beta) under `policy`: [`RaoTable::interpolate`], but zero beyond the table's
    /// frequencies under [`Extrapolation::Zero`] (`Refuse` is for [`Coverage::finish`] to
    /// enforce; here it holds).
    pub fn interpolate_with(&self, omega: f64, beta: f64, policy: Extrapolation) -> [C64; 6] {
        let w = self.omega();
        if policy == Extrapolation::Zero && (omega < w[0] || omega > w[w.len() - 1]) {
            return [C64::new(0.0, 0.0); 6];
        }
        self.interpolate(omega, beta)
    }
}

impl Coverage<'_> {
    /// Counts one query at `omega` (rad/s) and heading `beta` (rad) of `weight` (the
    /// component's variance, or any non-negative weight).
    pub fn query(&mut self, omega: f64, beta: f64, weight: f64) {
        let w = self.table.omega();
        self.total += weight;
        let add = |o: &mut Outside| {
            o.count += 1;
            o.share += weight;
        };
        if omega < w[0] {
            add(&mut self.below);
        } else if omega > w[w.len() - 1] {
            add(&mut self.above);
        }
        let h = self.table.headings();
        let beta = beta.rem_euclid(2.0 * PI);
        for (k, &(a, b)) in self.gaps.iter().enumerate() {
            let span = (h[b] - h[a]).rem_euclid(2.0 * PI);
            let off = (beta - h[a]).rem_euclid(2.0 * PI);
            if off > 1e-9 && off < span - 1e-9 {
                add(&mut self.in_gap[k]);
            }
        }
    }

    /// The notice, if any query went beyond the table (shares normalised by the total weight);
    /// under [`Extrapolation::Refuse`] such a notice is returned as the error.
    pub fn finish(self) -> Result<Option<RaoNotice>, RaoNotice> {
        let norm = |o: Outside| Outside {
            count: o.count,
            share: if self.total > 0.0 {
                o.share / self.total
            } else {
                0.0
            },
        };
        let h = self.table.headings();
        let gaps: Vec<HeadingGap> = self
            .gaps
            .iter()
            .zip(&self.in_gap)
            .filter(|(_, o)| o.count > 0)
            .map(|(&(a, b), &o)| HeadingGap {
                from_deg: h[a].to_degrees(),
                to_deg: h[b].to_degrees(),
                queried: norm(o),
            })
            .collect();
        if self.below.count == 0 && self.above.count == 0 && gaps.is_empty() {
            return Ok(None);
        }
        let w = self.table.omega();
        let notice = RaoNotice {
            policy: self.policy,
            omega_range_rad_s: [w[0], w[w.len() - 1]],
            below: norm(self.below),
            above: norm(self.above),
            gaps,
        };
        if self.policy == Extrapolation::Refuse {
            Err(notice)
        } else {
            Ok(Some(notice))
        }
    }
}
