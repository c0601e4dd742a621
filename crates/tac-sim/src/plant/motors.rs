//! The joint motors of eq. (58): alpha / u = K_DC / (T_DC s + 1) per joint, a position servo
//! (ERRATA item 9), with optional speed and angle limits.

/// Three first-order motors, integrated exactly for a command held over each substep.
#[derive(Debug, Clone)]
pub struct Motors {
    alpha: [f64; 3],
    /// exp(-h / T_DC) for the substep h.
    decay: f64,
    k_dc: f64,
    substeps: u32,
    /// Largest change per substep, rad.
    max_step: Option<f64>,
    stops: Option<(f64, f64)>,
}

impl Motors {
    /// Motors at `alpha` (rad); `dt` the control period, split into `substeps`; `rate_limit`
    /// rad/s; `stops` the mechanical joint range (rad).
    pub fn new(
        alpha: [f64; 3],
        k_dc: f64,
        t_dc: f64,
        dt: f64,
        substeps: u32,
        rate_limit: Option<f64>,
        stops: Option<(f64, f64)>,
    ) -> Self {
        let substeps = substeps.max(1);
        let h = dt / f64::from(substeps);
        Self {
            alpha,
            decay: (-h / t_dc).exp(),
            k_dc,
            substeps,
            max_step: rate_limit.map(|r| r * h),
            stops,
        }
    }

    /// The joint angles, rad.
    pub fn alpha(&self) -> [f64; 3] {
        self.alpha
    }

    /// Advances one control period with the command `u` (rad) held (eq. 58 under a zero-order
    /// hold: alpha <- e^{-h/T} alpha + (1 - e^{-h/T}) K_DC u per substep).
    pub fn step(&mut self, u: &[f64; 3]) {
        for _ in 0..self.substeps {
            for (a, &u) in self.alpha.iter_mut().zip(u) {
                let mut next = self.decay * *a + (1.0 - self.decay) * self.k_dc * u;
                if let Some(m) = self.max_step {
                    next = next.clamp(*a - m, *a + m);
                }
                if let Some((lo, hi)) = self.stops {
                    next = next.clamp(lo, hi);
                }
                *a = next;
            }
        }
    }
}
