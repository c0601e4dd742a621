//! Key figures of a TAC geometry: reach along the x_t axis, the joint angles and Jacobian
//! condition at the home point. Offline analysis (std); every figure comes from the kinematics
//! crate.

use core::fmt;
use nalgebra::Vector3;
use tac_kinematics::{KinematicsError, TacGeometry};

/// Why a report could not be made.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ReportError {
    /// No point of the x_t axis is reachable.
    #[error("no point of the x_t axis is reachable")]
    AxisUnreachable,
    /// The reachable part of the axis is not one interval (reported as found, m).
    #[error(
        "the reachable part of the x_t axis is not one interval (reachable from {first} m, gap at {gap} m)"
    )]
    AxisReachSplit {
        /// First reachable x found, m.
        first: f64,
        /// An unreachable x between reachable ones, m.
        gap: f64,
    },
    /// A kinematic computation failed at the reported point.
    #[error(transparent)]
    Kinematics(#[from] KinematicsError),
}

/// The reachable interval [x_lo, x_hi] of the x_t axis, m, found by scanning x over the paper's
/// search range [0, l_a + l_r] (eq. 33) with `samples` steps and bisecting each edge to 1e-12 m.
///
/// Reachable means accepted by the knee-out IPK inside the joint limits, the exact test.
pub fn axis_reach(g: &TacGeometry<f64>, samples: usize) -> Result<(f64, f64), ReportError> {
    let reach = |x: f64| g.ipk(&Vector3::new(x, 0.0, 0.0)).is_ok();
    let x_max = g.l_a() + g.l_r();
    let n = samples.max(2);
    let xs = (0..=n).map(|k| x_max * k as f64 / n as f64);
    let mut first = None;
    let mut last = None;
    for x in xs {
        match (reach(x), first, last) {
            (true, None, _) => first = Some(x),
            (true, Some(_), Some(end)) if end < x => {
                return Err(ReportError::AxisReachSplit {
                    first: first.unwrap_or(x),
                    gap: end,
                });
            }
            (false, Some(_), None) => last = Some(x),
            _ => {}
        }
    }
    let first = first.ok_or(ReportError::AxisUnreachable)?;
    let step = x_max / n as f64;
    // Bisect between an unreachable and a reachable sample at each end.
    let bisect = |mut out: f64, mut inside: f64| {
        while (out - inside).abs() > 1e-12 {
            let mid = 0.5 * (out + inside);
            if reach(mid) {
                inside = mid;
            } else {
                out = mid;
            }
        }
        inside
    };
    let lo = if first > 0.0 {
        bisect(first - step, first)
    } else {
        first
    };
    let hi = match last {
        Some(out) => bisect(out, out - step),
        None => x_max,
    };
    Ok((lo, hi))
}

/// Key figures of a geometry, as printed by `tac paper`.
#[derive(Debug, Clone, PartialEq)]
pub struct GeometryReport {
    /// The geometry reported on.
    pub geometry: TacGeometry<f64>,
    /// Reachable interval of the x_t axis, m.
    pub axis_reach: (f64, f64),
    /// The home x_d on the x_t axis, m.
    pub x_d: f64,
    /// Joint angles at [x_d, 0, 0], rad (equal by symmetry).
    pub alpha_home: Vector3<f64>,
    /// 2-norm condition number of J at the home (ratio of extreme singular values).
    pub cond_2: f64,
    /// Frobenius condition number ||J||_F ||J^-1||_F at the home.
    pub cond_frobenius: f64,
    /// |det A| / l_r^3 at the home (1 best, 0 parallel singularity).
    pub parallel_measure: f64,
    /// min_i |s_i . d_i| / (l_r l_a) at the home (1 best, 0 serial singularity).
    pub serial_measure: f64,
}

impl GeometryReport {
    /// Computes the report for the home [x_d, 0, 0] (axis scanned with 10^5 steps).
    pub fn new(geometry: TacGeometry<f64>, x_d: f64) -> Result<Self, ReportError> {
        let axis_reach = axis_reach(&geometry, 100_000)?;
        let p = Vector3::new(x_d, 0.0, 0.0);
        let alpha_home = geometry.ipk(&p)?;
        let factors = geometry.velocity_factors(&p, &alpha_home);
        let j = factors.jacobian(tac_kinematics::DEFAULT_SINGULARITY_THRESHOLD)?;
        let sv = j.singular_values();
        let measures = factors.measures();
        Ok(Self {
            geometry,
            axis_reach,
            x_d,
            alpha_home,
            cond_2: sv.max() / sv.min(),
            cond_frobenius: factors
                .condition_frobenius(tac_kinematics::DEFAULT_SINGULARITY_THRESHOLD)?,
            parallel_measure: measures.parallel,
            serial_measure: measures.worst_serial().1,
        })
    }
}

impl fmt::Display for GeometryReport {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let g = &self.geometry;
        writeln!(
            f,
            "TAC geometry: l_k {:.2} m, l_a {:.2} m, l_r {:.2} m, l_p {:.2} m, alpha {:.1}..{:.1} deg",
            g.l_k(),
            g.l_a(),
            g.l_r(),
            g.l_p(),
            g.alpha_min().to_degrees(),
            g.alpha_max().to_degrees()
        )?;
        writeln!(
            f,
            "reach along x_t:        {:.4} .. {:.4} m ({:.4} m of stroke)",
            self.axis_reach.0,
            self.axis_reach.1,
            self.axis_reach.1 - self.axis_reach.0
        )?;
        writeln!(
            f,
            "home (x_d):             p_d^t = [{:.4}, 0, 0] m, the x_t-axis point farthest from the workspace boundary",
            self.x_d
        )?;
        writeln!(
            f,
            "joint angles there:     alpha = {:.4} deg (all three arms)",
            self.alpha_home.x.to_degrees()
        )?;
        writeln!(
            f,
            "Jacobian there:         cond_2 {:.4}, cond_F {:.4}, |det A|/l_r^3 {:.4}, min |s.d|/(l_r l_a) {:.4}",
            self.cond_2, self.cond_frobenius, self.parallel_measure, self.serial_measure
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// On the axis the three arms are equal, so
    /// x(alpha) = l_a sin(alpha) + sqrt(l_r^2 - (l_k - l_p + l_a cos(alpha))^2); for Table 4 it
    /// rises monotonically over the limits, so the reach is [x(alpha_min), x(alpha_max)].
    #[test]
    fn axis_reach_matches_the_symmetric_closed_form() {
        let g = TacGeometry::<f64>::table4();
        let x = |a: f64| {
            g.l_a() * a.sin()
                + (g.l_r().powi(2) - (g.l_k() - g.l_p() + g.l_a() * a.cos()).powi(2)).sqrt()
        };
        let (lo, hi) = axis_reach(&g, 1000).unwrap();
        assert!(
            (lo - x(g.alpha_min())).abs() < 1e-9,
            "{lo} vs {}",
            x(g.alpha_min())
        );
        assert!(
            (hi - x(g.alpha_max())).abs() < 1e-9,
            "{hi} vs {}",
            x(g.alpha_max())
        );
    }

    #[test]
    fn report_is_consistent() {
        let r = GeometryReport::new(TacGeometry::table4(), 6.99).unwrap();
        assert!((r.alpha_home.x - r.alpha_home.y).abs() < 1e-12);
        assert!((r.alpha_home.x - r.alpha_home.z).abs() < 1e-12);
        assert!(r.cond_2 >= 1.0 && r.cond_frobenius >= 3.0);
        assert!(r.to_string().contains("reach along x_t"));
    }
}
