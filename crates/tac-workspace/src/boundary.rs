//! The exact workspace boundary as the image of the joint-limit box's faces under FPK.
//!
//! When FPK maps the box B = [alpha_min, alpha_max]^3 one-to-one onto the workspace W (checked
//! by [`check_bijective`]: the knee-out IPK inverts FPK on a grid of B and no pose of the grid
//! is near a singularity), W = FPK(B) and its boundary is FPK(dB), the six faces. Sampling them
//! is far cheaper than the paper's volume grid and finds the boundary directly.

use super::error::WorkspaceError;
use nalgebra::Vector3;
use tac_kinematics::TacGeometry;

/// Points of dW: each face of B sampled on an (n+1) x (n+1) grid.
#[derive(Debug, Clone)]
pub struct BoundarySamples {
    /// The points, m, in {t}.
    pub points: Vec<Vector3<f64>>,
    /// Intervals per face edge.
    pub n: usize,
    /// Grid spacing in joint space, rad.
    pub spacing: f64,
}

/// Samples the six faces of the joint-limit box through FPK (n >= 2 intervals per edge).
pub fn boundary_samples(g: &TacGeometry<f64>, n: usize) -> Result<BoundarySamples, WorkspaceError> {
    if n < 2 {
        return Err(WorkspaceError::Parameter {
            name: "n",
            reason: "needs >= 2 intervals",
        });
    }
    let (lo, hi) = (g.alpha_min(), g.alpha_max());
    let at = |k: usize| lo + (hi - lo) * k as f64 / n as f64;
    let mut points = Vec::with_capacity(6 * (n + 1) * (n + 1));
    for axis in 0..3 {
        for fixed in [lo, hi] {
            for i in 0..=n {
                for j in 0..=n {
                    let mut alpha = Vector3::repeat(fixed);
                    alpha[(axis + 1) % 3] = at(i);
                    alpha[(axis + 2) % 3] = at(j);
                    points.push(g.fpk(&alpha)?);
                }
            }
        }
    }
    Ok(BoundarySamples {
        points,
        n,
        spacing: (hi - lo) / n as f64,
    })
}

/// Checks on an (n+1)^3 grid of B that IPK(FPK(alpha)) = alpha and both Jacobians exist, and
/// returns max ||J||_2 over the grid, m/rad.
pub fn check_bijective(g: &TacGeometry<f64>, n: usize) -> Result<f64, WorkspaceError> {
    let (lo, hi) = (g.alpha_min(), g.alpha_max());
    let at = |k: usize| lo + (hi - lo) * k as f64 / n.max(1) as f64;
    let mut max_norm: f64 = 0.0;
    for i in 0..=n {
        for j in 0..=n {
            for k in 0..=n {
                let alpha = Vector3::new(at(i), at(j), at(k));
                let p = g.fpk(&alpha)?;
                let back = g.ipk(&p).map_err(|_| WorkspaceError::NotBijective {
                    alpha: alpha.into(),
                })?;
                if (back - alpha).amax() > 1e-9 {
                    return Err(WorkspaceError::NotBijective {
                        alpha: alpha.into(),
                    });
                }
                let factors = g.velocity_factors(&p, &alpha);
                let j = factors.jacobian(1e-3)?;
                factors.inverse_jacobian(1e-3)?;
                max_norm = max_norm.max(j.singular_values().max());
            }
        }
    }
    Ok(max_norm)
}
