//! The TCP home p_d^t = [x_d, 0, 0] (paper section 8), defined precisely.
//!
//! The paper asks for the point "in the middle of the workspace" on the x_t axis. Here x_d is
//! the point of the x_t axis farthest from the workspace boundary dW: it maximises the radius
//! of the ball of reachable points around the home, so the TCP can move equally far in every
//! direction before reaching a joint limit or the end of a rod's reach.

use super::boundary::BoundarySamples;
use nalgebra::Vector3;

/// The home point and its clearance.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Home {
    /// x_d, m along x_t.
    pub x_d: f64,
    /// Distance from [x_d, 0, 0] to the nearest sampled boundary point, m.
    pub margin: f64,
}

/// Maximises the distance to the boundary samples over x in [x_lo, x_hi] (the axis reach), by
/// a scan at 1 cm then golden-section search to 1e-7 m. The answer's error is bounded by the
/// sampling of dW (it overestimates the true clearance by at most the sample spacing in space).
pub fn home_on_axis(boundary: &BoundarySamples, x_lo: f64, x_hi: f64) -> Home {
    let nearest = Nearest::new(&boundary.points);
    let clearance = |x: f64| nearest.distance(x);
    let steps = ((x_hi - x_lo) / 0.01).ceil().max(1.0) as usize;
    let best = (0..=steps)
        .map(|i| x_lo + (x_hi - x_lo) * i as f64 / steps as f64)
        .map(|x| (x, clearance(x)))
        .fold(
            (x_lo, f64::NEG_INFINITY),
            |b, c| if c.1 > b.1 { c } else { b },
        );
    let (mut a, mut b) = ((best.0 - 0.01).max(x_lo), (best.0 + 0.01).min(x_hi));
    let phi = (5f64.sqrt() - 1.0) / 2.0;
    while b - a > 1e-7 {
        let (c, d) = (b - phi * (b - a), a + phi * (b - a));
        if clearance(c) > clearance(d) {
            b = d;
        } else {
            a = c;
        }
    }
    let x_d = 0.5 * (a + b);
    Home {
        x_d,
        margin: clearance(x_d),
    }
}

/// The nearest of a set of points to any point [x, 0, 0] of the x_t axis, in O(log n) a query.
///
/// |q - [x,0,0]|^2 = x^2 + (|q|^2 - 2 q_x x): apart from x^2, which all points share, each
/// point is a line in x, so the nearest point at x is the lowest line there. The lower envelope
/// of the lines (the convex hull trick) is built once; a query finds its line by bisection over
/// the envelope's breakpoints and measures the distance to that point directly. With a million
/// boundary samples and some 650 queries this is what makes the home search take milliseconds
/// instead of a second.
struct Nearest<'a> {
    /// The envelope's points, the line of largest slope (smallest q_x) first.
    hull: Vec<&'a Vector3<f64>>,
    /// x where hull[i + 1] becomes lower than hull[i].
    breaks: Vec<f64>,
}

impl<'a> Nearest<'a> {
    fn new(points: &'a [Vector3<f64>]) -> Self {
        let line = |q: &Vector3<f64>| (-2.0 * q.x, q.norm_squared());
        let mut sorted: Vec<&Vector3<f64>> = points.iter().collect();
        // Slopes -2 q_x descending; of equal slopes, the lowest intercept first.
        sorted.sort_by(|a, b| {
            a.x.total_cmp(&b.x)
                .then(a.norm_squared().total_cmp(&b.norm_squared()))
        });
        sorted.dedup_by(|b, a| a.x == b.x);
        // l2 is never lowest when l3 undercuts l1 no later than l2 does: slopes m1 > m2 > m3,
        // (c3 - c1) / (m1 - m3) <= (c2 - c1) / (m1 - m2), cross-multiplied.
        let useless = |l1: (f64, f64), l2: (f64, f64), l3: (f64, f64)| {
            (l3.1 - l1.1) * (l1.0 - l2.0) <= (l2.1 - l1.1) * (l1.0 - l3.0)
        };
        let mut hull: Vec<&Vector3<f64>> = Vec::with_capacity(sorted.len());
        for q in sorted {
            while let [.., a, b] = hull[..] {
                if useless(line(a), line(b), line(q)) {
                    hull.pop();
                } else {
                    break;
                }
            }
            hull.push(q);
        }
        let breaks = hull
            .windows(2)
            .map(|w| {
                let ((m1, c1), (m2, c2)) = (line(w[0]), line(w[1]));
                (c2 - c1) / (m1 - m2)
            })
            .collect();
        Self { hull, breaks }
    }

    /// Distance from [x, 0, 0] to the nearest point (infinite with no points).
    fn distance(&self, x: f64) -> f64 {
        let i = self.breaks.partition_point(|&b| b < x);
        self.hull
            .get(i)
            .map_or(f64::INFINITY, |q| (*q - Vector3::new(x, 0.0, 0.0)).norm())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The envelope's nearest point is the brute-force nearest point, on boundary samples and
    /// on points with repeated x (equal slopes) and ties.
    #[test]
    fn nearest_matches_a_scan_of_every_point() {
        let g = tac_kinematics::TacGeometry::<f64>::table4();
        let samples = super::super::boundary::boundary_samples(&g, 30).unwrap();
        let mut points = samples.points.clone();
        points.extend((0..50).map(|i| Vector3::new(6.0 + 0.01 * (i % 5) as f64, 1.0, 0.5)));
        points.extend([Vector3::new(7.0, 0.3, 0.0), Vector3::new(7.0, 0.0, 0.3)]);
        let nearest = Nearest::new(&points);
        for k in 0..=2000 {
            let x = -2.0 + 14.0 * k as f64 / 2000.0;
            let scan = points
                .iter()
                .map(|q| (q - Vector3::new(x, 0.0, 0.0)).norm())
                .fold(f64::INFINITY, f64::min);
            let d = nearest.distance(x);
            assert!((d - scan).abs() < 1e-9, "x = {x}: {d} against {scan}");
        }
        assert_eq!(Nearest::new(&[]).distance(1.0), f64::INFINITY);
    }
}
