//! A built-in vessel: 6-DOF motion RAOs of a monohull from its main particulars alone, by
//! closed-form sectional expressions integrated along the length (no external file).
//!
//! Model (departures from Jensen, Mansour & Olsen 2004, "JMO", are marked):
//! - Hull: waterplane half-breadth b(x)/2 = B/2 (1 - |2x/L|^n_w) and sectional area
//!   S(x) = C_m B T (1 - |2x/L|^n_s), with n_w and n_s fixed by C_wp and the prismatic
//!   coefficient C_p = C_b / C_m, so that the waterplane and the displaced volume are the
//!   ship's. C_wp = (1 + 2 C_b) / 3 and C_m = 1 / (1 + (1 - C_b)^3.5) (Schneekluth & Bertram,
//!   "Ship design for efficiency and economy", 1998) when not given. JMO use one box of
//!   breadth C_b B instead; the sectional form keeps the real waterplane area and its
//!   longitudinal inertia, which set the heave and pitch natural periods (the box puts both at
//!   2 pi sqrt(2 T / g), 6.95 s here, against VERES's 6.4 s and 6.1 s).
//! - Heave and pitch (JMO's section model, per strip): mass plus added mass 2 rho S(x);
//!   restoring rho g b(x); radiation damping rho g^2 A^2 / omega_e^3 with JMO's amplitude
//!   ratio A = 2 sin(k b / 2) e^{-k T}; wave force per unit length (restoring - omega^2
//!   added mass + i omega_e damping) times the undisturbed elevation, with the Smith factor
//!   e^{-k S/b} at the section's mean draught. The two coupled equations are solved per
//!   frequency (encounter frequency omega_e in inertia and damping, as JMO's alpha).
//! - Roll (a damped 1-DOF model, as JMO's simplified roll): natural period from the IMO
//!   formula T_44 = 2 c B / sqrt(GM_T), c = 0.373 + 0.023 B/T - 0.043 L/100 (IMO Intact
//!   Stability Code, Res. A.749(18), weather criterion; it includes the added inertia),
//!   linear damping ratio zeta_44, wave moment = restoring x wave slope, with the Smith
//!   factor at half draught, summed along the length with each section's share of the roll
//!   restoring (b^3/12 + S (KB(x) - KG): the waterplane's and the buoyancy's lever per strip;
//!   midship carries most). JMO average the slope uniformly; in oblique seas that cancels too
//!   much of the moment, since the ends' phase differs most: the roll RMS at 45 deg in the
//!   paper's sea was 0.71 of the VERES table's, 0.89 with the weights (no parameter fitted).
//! - Surge, sway, yaw (no restoring, inertia dominated): the hull takes the rigid motion that
//!   best fits the water particles' horizontal displacement e^{-k S/(2b)}, weighted by section
//!   mass (Froude-Krylov plus added mass proportional to the section's mass).
//!
//! The result is a [`RaoTable`] at the midship waterline in the internal convention of
//! [`super::rao`].

use super::rao::{C64, RaoError, RaoTable};
use core::f64::consts::PI;
use tac_kinematics::vessel::G;

/// Sea-water density used by the model, kg/m^3 (gravity: tac-kinematics' G).
const RHO: f64 = 1025.0;
/// Strips along the length.
const STRIPS: usize = 200;

/// Main particulars of a monohull, SI units.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ShipParticulars {
    /// Length between perpendiculars, m.
    pub lpp: f64,
    /// Breadth, m.
    pub breadth: f64,
    /// Draught, m.
    pub draught: f64,
    /// Block coefficient.
    pub cb: f64,
    /// Waterplane area coefficient; `None`: (1 + 2 C_b) / 3.
    pub cwp: Option<f64>,
    /// Midship section coefficient; `None`: 1 / (1 + (1 - C_b)^3.5).
    pub cm: Option<f64>,
    /// Transverse metacentric height, m.
    pub gm_t: f64,
    /// Roll natural period, s; `None`: the IMO estimate from B, T, L and GM_T.
    pub roll_period: Option<f64>,
    /// Equivalent linear roll damping ratio (radiation, viscous and bilge keels).
    pub roll_damping: f64,
}

/// Natural periods of the model, s.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NaturalPeriods {
    /// Heave (uncoupled): 2 pi sqrt(sum 2 rho S / sum rho g b).
    pub heave: f64,
    /// Roll.
    pub roll: f64,
    /// Pitch (uncoupled): 2 pi sqrt(sum 2 rho S x^2 / sum rho g b x^2).
    pub pitch: f64,
}

impl ShipParticulars {
    /// The offshore supply vessel of the paper's simulation (the MSS toolbox's, Fossen & Perez):
    /// Lpp 82.8 m, B 19.2 m, T 6.0 m, C_b 0.651 (6362 t), GM_T 2.144 m. Its roll damping ratio
    /// 0.25 is the one value of this model set against data: VERES's beam-sea roll of the same
    /// ship (which includes viscous damping) peaks at 0.054 rad/m; 0.25 is within the usual
    /// range 0.1-0.3 for a bilge-keeled hull at moderate roll.
    pub fn supply_vessel() -> Self {
        Self {
            lpp: 82.8,
            breadth: 19.2,
            draught: 6.0,
            cb: 0.651,
            cwp: None,
            cm: None,
            gm_t: 2.144,
            roll_period: None,
            roll_damping: 0.25,
        }
    }

    /// Displaced mass, kg.
    pub fn displacement(&self) -> f64 {
        RHO * self.cb * self.lpp * self.breadth * self.draught
    }

    fn check(&self) -> Result<(), RaoError> {
        let range = |name: &str, v: f64, lo: f64, hi: f64| {
            if v.is_finite() && v >= lo && v <= hi {
                Ok(())
            } else {
                Err(RaoError::Axis(format!(
                    "{name} = {v} is outside [{lo}, {hi}]"
                )))
            }
        };
        range("lpp", self.lpp, 5.0, 500.0)?;
        range("breadth", self.breadth, 1.0, self.lpp)?;
        range("draught", self.draught, 0.2, self.breadth)?;
        range("cb", self.cb, 0.3, 0.95)?;
        range("cwp", self.cwp(), self.cb, 1.0)?;
        range("cm", self.cm(), self.cb, 1.0)?;
        range("gm_t", self.gm_t, 0.05, self.breadth)?;
        range("roll_period", self.roll_period(), 2.0, 60.0)?;
        range("roll_damping", self.roll_damping, 0.005, 2.0)?;
        if self.cm() * self.cwp() < self.cb {
            return Err(RaoError::Axis(format!(
                "cb = {} needs cm * cwp >= cb (prismatic coefficient <= 1)",
                self.cb
            )));
        }
        Ok(())
    }

    fn cwp(&self) -> f64 {
        self.cwp.unwrap_or((1.0 + 2.0 * self.cb) / 3.0)
    }

    fn cm(&self) -> f64 {
        self.cm.unwrap_or(1.0 / (1.0 + (1.0 - self.cb).powf(3.5)))
    }

    /// IMO: T = 2 c B / sqrt(GM_T), c = 0.373 + 0.023 B/T - 0.043 L/100.
    fn roll_period(&self) -> f64 {
        self.roll_period.unwrap_or_else(|| {
            let c = 0.373 + 0.023 * self.breadth / self.draught - 0.043 * self.lpp / 100.0;
            2.0 * c * self.breadth / self.gm_t.sqrt()
        })
    }

    /// Strips: (x, b, S) at the midpoints, x from midship forward.
    fn strips(&self) -> Vec<(f64, f64, f64)> {
        let cp = self.cb / self.cm();
        let n_w = self.cwp() / (1.0 - self.cwp()).max(1e-9);
        let n_s = cp / (1.0 - cp).max(1e-9);
        (0..STRIPS)
            .map(|i| {
                let xi = (i as f64 + 0.5) / STRIPS as f64 * 2.0 - 1.0;
                let b = self.breadth * (1.0 - xi.abs().powf(n_w));
                let s = self.cm() * self.breadth * self.draught * (1.0 - xi.abs().powf(n_s));
                (xi * self.lpp / 2.0, b, s)
            })
            .collect()
    }

    /// Each strip's share of the roll restoring moment rho g nabla GM_T (eq. of the
    /// metacentric height split along the length): b^3 / 12 + S (KB(x) - KG), with the
    /// section's centre of buoyancy KB(x) that of a trapezoid of the strip's breadth and area
    /// (T/2 for a rectangle, 2T/3 for a V), and KG = KB + BM - GM_T from the whole hull. The
    /// weights sum to nabla GM_T / dx; midship sections carry most (the ends can be
    /// negative: they alone would be unstable).
    fn roll_weights(&self, strips: &[(f64, f64, f64)]) -> Vec<f64> {
        let t = self.draught;
        let kb_local = |b: f64, s: f64| {
            let keel = (2.0 * s / t - b).max(0.0);
            if b + keel > 0.0 {
                t * (keel + 2.0 * b) / (3.0 * (keel + b))
            } else {
                0.0
            }
        };
        let volume: f64 = strips.iter().map(|&(_, _, s)| s).sum();
        let kb = strips
            .iter()
            .map(|&(_, b, s)| s * kb_local(b, s))
            .sum::<f64>()
            / volume;
        let bm = strips
            .iter()
            .map(|&(_, b, _)| b * b * b / 12.0)
            .sum::<f64>()
            / volume;
        let kg = kb + bm - self.gm_t;
        strips
            .iter()
            .map(|&(_, b, s)| b * b * b / 12.0 + s * (kb_local(b, s) - kg))
            .collect()
    }

    /// The model's natural periods.
    pub fn natural_periods(&self) -> Result<NaturalPeriods, RaoError> {
        self.check()?;
        let (mut m3, mut c3, mut m5, mut c5) = (0.0, 0.0, 0.0, 0.0);
        for (x, b, s) in self.strips() {
            m3 += 2.0 * RHO * s;
            c3 += RHO * G * b;
            m5 += 2.0 * RHO * s * x * x;
            c5 += RHO * G * b * x * x;
        }
        Ok(NaturalPeriods {
            heave: 2.0 * PI * (m3 / c3).sqrt(),
            roll: self.roll_period(),
            pitch: 2.0 * PI * (m5 / c5).sqrt(),
        })
    }

    /// The RAO table at forward `speed` (m/s) on the standard grid: 0.02-3.0 rad/s every
    /// 0.02 rad/s, then to 6.0 rad/s every 0.1 rad/s (so that a sea of T_p down to 4.2 s stays
    /// inside the table over the discretisation's 0.5-4 omega_p), headings every 5 degrees.
    pub fn standard_table(&self, speed: f64) -> Result<RaoTable, RaoError> {
        let fine = (1..=150).map(|i| 0.02 * f64::from(i));
        let coarse = (31..=60).map(|i| 0.1 * f64::from(i));
        let omega: Vec<f64> = fine.chain(coarse).collect();
        self.rao_table(speed, &omega, 5.0)
    }

    /// The RAO table at forward `speed` (m/s) over `omega` (rad/s, increasing, > 0) and
    /// headings every `heading_step_deg` degrees around the circle.
    pub fn rao_table(
        &self,
        speed: f64,
        omega: &[f64],
        heading_step_deg: f64,
    ) -> Result<RaoTable, RaoError> {
        self.check()?;
        if !(speed.is_finite() && speed.abs() <= 15.0) {
            return Err(RaoError::Axis(format!(
                "speed = {speed} m/s is outside [-15, 15]"
            )));
        }
        if !(1.0..=90.0).contains(&heading_step_deg) {
            return Err(RaoError::Axis(format!(
                "heading_step_deg = {heading_step_deg} is outside [1, 90]"
            )));
        }
        let nh = (360.0 / heading_step_deg).round() as usize;
        let headings: Vec<f64> = (0..nh).map(|j| 2.0 * PI * j as f64 / nh as f64).collect();
        let strips = self.strips();
        let roll_weights = self.roll_weights(&strips);
        let nw = omega.len();
        let mut values = vec![[C64::default(); 6]; nw * nh];
        let mut depth = Vec::with_capacity(strips.len());
        for (wi, &w) in omega.iter().enumerate() {
            // Heading-independent per strip: JMO's amplitude ratio squared and the Smith
            // factors at the mean draught and at half of it.
            let k = w * w / G;
            depth.clear();
            depth.extend(strips.iter().map(|&(_, b, s)| {
                let a = 2.0 * (k * b / 2.0).sin() * (-k * self.draught).exp();
                let t_mean = if b > 1e-9 { s / b } else { 0.0 };
                (a * a, (-k * t_mean).exp(), (-k * t_mean / 2.0).exp())
            }));
            for (h, &beta) in headings.iter().enumerate() {
                values[h * nw + wi] = self.rao(&strips, &roll_weights, &depth, speed, w, beta);
            }
        }
        RaoTable::new(
            omega.to_vec(),
            headings,
            values,
            speed,
            format!(
                "closed-form strip model, Lpp {} m, B {} m, T {} m, Cb {}, at midship waterline",
                self.lpp, self.breadth, self.draught, self.cb
            ),
        )
    }

    /// The six RAOs at wave frequency `w` and heading `beta`; `depth` holds per strip
    /// (A^2, e^{-k S/b}, e^{-k S/(2b)}) at this frequency.
    fn rao(
        &self,
        strips: &[(f64, f64, f64)],
        roll_weights: &[f64],
        depth: &[(f64, f64, f64)],
        speed: f64,
        w: f64,
        beta: f64,
    ) -> [C64; 6] {
        let k = w * w / G;
        let kx = k * beta.cos();
        // Encounter frequency; kept away from zero (the waves then ride with the ship and
        // the motion is quasi-static).
        let we = (w - kx * speed).abs().max(1e-3);
        let i = C64::new(0.0, 1.0);
        // Vertical plane: z up and bow-up pitch, [Z33 Z35; Z35 Z55] [z; theta] = [F3; F5].
        let (mut z33, mut z35, mut z55) = (C64::default(), C64::default(), C64::default());
        let (mut f3, mut f5) = (C64::default(), C64::default());
        // Horizontal: mass-weighted fit of the particles' displacement.
        let (mut h0, mut h1, mut m0, mut m2) = (C64::default(), C64::default(), 0.0, 0.0);
        // Roll: the wave phase averaged over the length with each strip's share of the roll
        // restoring.
        let mut phase_mean = C64::default();
        // The strips are evenly spaced: the wave phase e^{-i kx x} advances by one rotation.
        let dx = self.lpp / strips.len() as f64;
        let step = C64::from_polar(1.0, -kx * dx);
        let mut wave = C64::from_polar(1.0, -kx * strips.first().map_or(0.0, |s| s.0));
        for ((&(x, b, s), &(a2, smith, smith_half)), &r) in
            strips.iter().zip(depth).zip(roll_weights)
        {
            let damping = RHO * G * G * a2 / (we * we * we);
            let restoring = RHO * G * b;
            let z = C64::new(restoring - we * we * 2.0 * RHO * s, we * damping);
            z33 += z;
            z35 += z * x;
            z55 += z * x * x;
            let f = C64::new(restoring - w * w * RHO * s, we * damping) * wave * smith;
            f3 += f;
            f5 += f * x;
            let d = wave * smith_half;
            h0 += d * s;
            h1 += d * s * x;
            m0 += s;
            m2 += s * x * x;
            phase_mean += wave * r;
            wave *= step;
        }
        let det = z33 * z55 - z35 * z35;
        let (heave_up, pitch) = if det.norm() > 0.0 {
            ((f3 * z55 - f5 * z35) / det, (z33 * f5 - z35 * f3) / det)
        } else {
            (C64::default(), C64::default())
        };
        let horizontal = -i * h0 / m0;
        let w44 = 2.0 * PI / self.roll_period();
        let roll_resonance = C64::new(1.0 - (we / w44).powi(2), 2.0 * self.roll_damping * we / w44);
        let roll = i * k * beta.sin() * (-k * self.draught / 2.0).exp() * phase_mean
            / roll_weights.iter().sum::<f64>()
            / roll_resonance;
        [
            horizontal * beta.cos(),
            horizontal * beta.sin(),
            -heave_up,
            roll,
            pitch,
            -i * beta.sin() * h1 / m2,
        ]
    }
}
