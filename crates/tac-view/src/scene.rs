//! What the view draws, computed here with the project's own kinematics: per frame the vessel's
//! pose, the crane's joints from its DH chain (eqs. 39-41), the TAC base {t} in {n} (eq. 49),
//! the arms' knees from the recorded joint angles (eq. 3) and the travelling plate from FPK;
//! once, the parts that do not move in their own frame (the TAC's pivots and rod joints, the
//! controller's workspace hull, the hull's main dimensions). The page only places them.

use crate::{At, Sample, ViewError, ViewOptions};
use nalgebra::{Matrix3, Rotation3, UnitQuaternion, Vector3};
use tac_kinematics::crane::ElbowCrane;
use tac_kinematics::frames::r_b_n;
use tac_kinematics::{Arm, TacGeometry};
use tac_sim::Scenario;

/// Numbers (f32) per frame, in the order of the `F_*` offsets.
pub const FRAME: usize = 50;
/// o_b^n: the vessel's origin in {n}, m.
pub const F_O_B_N: usize = 0;
/// q_b^n: R_b^n as a unit quaternion (x, y, z, w).
pub const F_Q_B_N: usize = 3;
/// The crane's joints in {b}: its base on the deck, the slew/luff joint at the top of the
/// pedestal, the boom tip (jib joint) and the jib tip (the TAC base's origin), m.
pub const F_CRANE_B: usize = 7;
/// o_t^n: the TAC base's origin in {n} (eq. 49), m.
pub const F_O_T_N: usize = 19;
/// q_t^n: R_t^n = R_b^n R_t^b as a unit quaternion (x, y, z, w).
pub const F_Q_T_N: usize = 22;
/// The three knees k_i^t (eq. 3, ERRATA item 1) from the recorded joint angles, m.
pub const F_KNEES_T: usize = 26;
/// The plate centre (the TCP) p_c^t by FPK of the recorded joint angles, m.
pub const F_P_C_T: usize = 35;
/// p_c^n: the TCP in {n} (o_t^n + R_t^n p_c^t), m.
pub const F_P_C_N: usize = 38;
/// p_s^n: the uncompensated TCP in {n} (the series' own), m.
pub const F_P_S_N: usize = 41;
/// p_d^n: the target in {n} (the series' own), m.
pub const F_P_D_N: usize = 44;
/// The load in {n} (the series' own; zero without a load), m.
pub const F_LOAD_N: usize = 47;

/// The frame layout's names and offsets, given to the page (one description of it).
pub const LAYOUT: [(&str, usize); 12] = [
    ("o_b_n", F_O_B_N),
    ("q_b_n", F_Q_B_N),
    ("crane_b", F_CRANE_B),
    ("o_t_n", F_O_T_N),
    ("q_t_n", F_Q_T_N),
    ("knees_t", F_KNEES_T),
    ("p_c_t", F_P_C_T),
    ("p_c_n", F_P_C_N),
    ("p_s_n", F_P_S_N),
    ("p_d_n", F_P_D_N),
    ("load_n", F_LOAD_N),
    ("end", FRAME),
];

/// Frames the view keeps at most (20 minutes at 30 Hz): a longer run is shown at a lower rate.
pub const MAX_FRAMES: usize = 36_000;

/// The hull drawn for the vessel: its main dimensions and where they came from.
#[derive(Debug, Clone, PartialEq)]
pub struct HullShape {
    /// Length between perpendiculars, m.
    pub lpp: f64,
    /// Breadth, m.
    pub breadth: f64,
    /// Draught below {b}'s origin, m.
    pub draught: f64,
    /// Deck height above {b}'s origin (where the crane's base stands), m.
    pub freeboard: f64,
    /// Where the dimensions come from.
    pub source: String,
}

/// Wave components drawn for the sea surface at most (the largest by amplitude; the page
/// sums them at each of its grid's 2 401 points every frame).
pub const SEA_COMPONENTS: usize = 200;

/// The sea surface as the page draws it, in {n} (the vessel's mean path's frame at forward
/// speed): zeta(x, y, t) = sum a cos(omega_e t - k_x x - k_y y + phase), with the same
/// components and phases as the run's vessel motion (tac-sea: deep water, k = omega^2 / g, met at the
/// encounter frequency omega_e = omega - k U cos(chi - psi_0)).
#[derive(Debug, Clone, PartialEq)]
pub struct SeaSurface {
    /// Per component: amplitude a (m), omega_e (rad/s), k_x, k_y (rad/m), phase (rad).
    pub components: Vec<[f64; 5]>,
    /// The share of the sea's variance (sum of a^2 / 2) the drawn components carry.
    pub variance_share: f64,
    /// Components of the run.
    pub of: usize,
}

/// The parts that do not move in their own frame.
#[derive(Debug, Clone, PartialEq)]
pub struct Fixed {
    /// The vessel's hull ({b}: origin midships on the waterline, x forward, z down).
    pub hull: HullShape,
    /// The arms' pivots in {t}: R_{t_i}^t [0, -l_k, 0] (eq. 3 at l_a = 0), m.
    pub pivots_t: [[f64; 3]; 3],
    /// Each rod's joint on the plate relative to the plate centre, in {t}:
    /// R_{t_i}^t [0, -l_p, 0] (eq. 4), m.
    pub rod_offsets_t: [[f64; 3]; 3],
    /// Each arm's joint axis z_{t_i} in {t} (eq. 1).
    pub axes_t: [[f64; 3]; 3],
    /// Arm length l_a, m.
    pub l_a: f64,
    /// Rod length l_r, m.
    pub l_r: f64,
    /// The controller's workspace hull in {t}: its vertices (m) and triangles (each face's
    /// polygon as a fan).
    pub workspace_t: (Vec<[f64; 3]>, Vec<[u32; 3]>),
    /// Whether a load hangs from the TCP.
    pub load: bool,
    /// The sea surface, when the vessel's motion is synthesised from waves (not a record).
    pub sea: Option<SeaSurface>,
}

/// A run made ready to draw.
#[derive(Debug, Clone, PartialEq)]
pub struct Scene {
    /// The scenario's name.
    pub name: String,
    /// The run's duration and settle time, s.
    pub duration: f64,
    /// Metrics are taken from this time on, s.
    pub settle: f64,
    /// The fixed parts.
    pub fixed: Fixed,
    /// Series rows between frames (the extra moments of [`At`] are frames too).
    pub stride: usize,
    /// Each frame's row of the series.
    pub rows: Vec<usize>,
    /// Each frame's sample.
    pub samples: Vec<Sample>,
    /// Each frame's bodies, [`FRAME`] numbers laid out as the `F_*` offsets say.
    pub frames: Vec<[f32; FRAME]>,
    /// The largest e_c and e_s over each frame's rows (up to the next frame of the stride; a
    /// frame added for [`At`] carries its own), m: the plots show every peak of the series,
    /// not only the frames' samples.
    pub peaks: Vec<[f32; 2]>,
    /// The frame the view opens at.
    pub start: usize,
    /// What the reader should know (a moment asked for that the run does not have, frames
    /// whose FPK failed and took the recorded TCP).
    pub notes: Vec<String>,
}

/// Builds a [`Scene`] from a scenario and its samples pushed in order.
#[derive(Debug)]
pub struct SceneBuilder {
    geometry: TacGeometry<f64>,
    crane: ElbowCrane<f64>,
    fixed: Fixed,
    name: String,
    duration: f64,
    settle: f64,
    stride: usize,
    at: At,
    row: usize,
    rows: Vec<usize>,
    samples: Vec<Sample>,
    peaks: Vec<[f32; 2]>,
    /// The largest e_c from `settle` on, and before it (used when the run never settles).
    worst: [Option<(usize, Sample)>; 2],
    first_saturation: Option<(usize, Sample)>,
    last_t: f64,
}

fn put(out: &mut [f32; FRAME], at: usize, v: &[f64]) {
    for (k, x) in v.iter().enumerate() {
        out[at + k] = *x as f32;
    }
}

fn quaternion(r: &Matrix3<f64>) -> [f64; 4] {
    let q = UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(*r));
    [q.i, q.j, q.k, q.w]
}

impl SceneBuilder {
    /// A builder for `sc`'s series, sampled at the scenario's `output.series_hz`.
    pub fn new(sc: &Scenario, opts: &ViewOptions) -> Result<Self, ViewError> {
        let prepared = sc
            .controller()
            .map_err(|e| ViewError::Scenario(e.to_string()))?;
        let cfg = prepared.config();
        let (geometry, crane) = (cfg.geometry, cfg.crane);
        let every = sc.series_every().ok_or(ViewError::NoSeries)?;
        if !(opts.frame_hz > 0.0 && opts.frame_hz <= 1000.0) {
            return Err(ViewError::Option {
                field: "frame_hz",
                message: format!("{} is not in (0, 1000] Hz", opts.frame_hz),
            });
        }
        let dt = every as f64 / sc.control.rate_hz;
        let rows = (sc.duration / dt).ceil() + 1.0;
        let stride = ((1.0 / opts.frame_hz / dt).round().max(1.0))
            .max((rows / MAX_FRAMES as f64).ceil()) as usize;
        let hull = &cfg.hull;
        let vertices: Vec<[f64; 3]> = hull.vertices().to_vec();
        let mut triangles = Vec::new();
        for k in 0..hull.planes().len() {
            let face = hull.face(k);
            for w in 1..face.len().saturating_sub(1) {
                triangles.push([
                    u32::from(face[0]),
                    u32::from(face[w]),
                    u32::from(face[w + 1]),
                ]);
            }
        }
        let unit = |arm: Arm, v: Vector3<f64>| -> [f64; 3] { (geometry.r_ti_t(arm) * v).into() };
        let fixed = Fixed {
            hull: hull_shape(sc, &crane)?,
            pivots_t: Arm::ALL.map(|a| unit(a, Vector3::new(0.0, -geometry.l_k(), 0.0))),
            rod_offsets_t: Arm::ALL.map(|a| unit(a, Vector3::new(0.0, -geometry.l_p(), 0.0))),
            axes_t: Arm::ALL.map(|a| unit(a, Vector3::z())),
            l_a: geometry.l_a(),
            l_r: geometry.l_r(),
            workspace_t: (vertices, triangles),
            load: sc.load.is_some(),
            sea: sea_surface(sc)?,
        };
        Ok(Self {
            geometry,
            crane,
            fixed,
            name: sc.name.clone(),
            duration: sc.duration,
            settle: sc.settle,
            stride,
            at: opts.at,
            row: 0,
            rows: Vec::new(),
            samples: Vec::new(),
            peaks: Vec::new(),
            worst: [None, None],
            first_saturation: None,
            last_t: f64::NEG_INFINITY,
        })
    }

    /// Takes the next sample of the series (in time order).
    pub fn push(&mut self, s: &Sample) -> Result<(), ViewError> {
        if let Some(column) = s.non_finite() {
            return Err(ViewError::Series {
                row: self.row,
                message: format!("{column}: a value is not finite"),
            });
        }
        if !(s.t > self.last_t) {
            return Err(ViewError::Series {
                row: self.row,
                message: format!(
                    "t = {} s does not follow the previous sample's {} s",
                    s.t, self.last_t
                ),
            });
        }
        self.last_t = s.t;
        let (ec, es) = (s.e_c as f32, s.e_s as f32);
        if self.row.is_multiple_of(self.stride) {
            self.rows.push(self.row);
            self.samples.push(*s);
            self.peaks.push([ec, es]);
        } else if let Some(p) = self.peaks.last_mut() {
            p[0] = p[0].max(ec);
            p[1] = p[1].max(es);
        }
        let worst = &mut self.worst[usize::from(s.t < self.settle)];
        if worst.is_none_or(|(_, w)| s.e_c > w.e_c) {
            *worst = Some((self.row, *s));
        }
        if s.saturated && self.first_saturation.is_none() {
            self.first_saturation = Some((self.row, *s));
        }
        self.row += 1;
        Ok(())
    }

    /// The bodies of the sample of series row `row`, and whether its FPK failed.
    fn frame(&self, row: usize, s: &Sample) -> Result<([f32; FRAME], bool), ViewError> {
        let r = r_b_n(s.eta[3], s.eta[4], s.eta[5]);
        let o_b_n = Vector3::new(s.eta[0], s.eta[1], s.eta[2]);
        let beta = Vector3::from(s.beta);
        let crane_error = |e: tac_kinematics::crane::CraneError| ViewError::Series {
            row,
            message: format!("crane joints at t = {} s: {e}", s.t),
        };
        let joints = self.crane.chain().frames(&beta).map_err(crane_error)?;
        let t_t_b = self.crane.forward(&beta).map_err(crane_error)?;
        let (o_t_n, r_t_n) = (r * t_t_b.o + o_b_n, r * t_t_b.r);
        let alpha = Vector3::from(s.alpha);
        let fpk = self.geometry.fpk(&alpha);
        let p_c_t = fpk.unwrap_or(Vector3::from(s.p_c_t));
        let p_c_n = o_t_n + r_t_n * p_c_t;
        let mut out = [0f32; FRAME];
        put(&mut out, F_O_B_N, o_b_n.as_slice());
        put(&mut out, F_Q_B_N, &quaternion(&r));
        for (j, f) in joints.iter().enumerate() {
            put(&mut out, F_CRANE_B + 3 * j, f.o.as_slice());
        }
        put(&mut out, F_O_T_N, o_t_n.as_slice());
        put(&mut out, F_Q_T_N, &quaternion(&r_t_n));
        for (i, arm) in Arm::ALL.into_iter().enumerate() {
            let knee = self.geometry.knee_t(arm, alpha[i]);
            put(&mut out, F_KNEES_T + 3 * i, knee.as_slice());
        }
        put(&mut out, F_P_C_T, p_c_t.as_slice());
        put(&mut out, F_P_C_N, p_c_n.as_slice());
        put(&mut out, F_P_S_N, &s.p_s_n);
        put(&mut out, F_P_D_N, &s.p_d_n);
        put(&mut out, F_LOAD_N, &s.load_n);
        Ok((out, fpk.is_err()))
    }

    /// The scene: the frames' bodies, with the moment [`At`] asks for among them.
    pub fn finish(mut self) -> Result<Scene, ViewError> {
        if self.samples.is_empty() {
            return Err(ViewError::Series {
                row: 0,
                message: "the series has no samples".into(),
            });
        }
        let mut notes = Vec::new();
        let wanted = match self.at {
            At::Start => None,
            At::Time(t) => Some((None, t)),
            At::WorstEc => self.worst[0]
                .or(self.worst[1])
                .map(|(k, s)| (Some((k, s)), s.t)),
            At::FirstSaturation => match self.first_saturation {
                Some((k, s)) => Some((Some((k, s)), s.t)),
                None => {
                    notes.push(
                        "--at first-saturation: the reference was never saturated in this run; \
                         the view opens at the start"
                            .into(),
                    );
                    None
                }
            },
        };
        // The moment asked for is a frame of its own (its row exactly, not the nearest frame).
        if let Some((Some((k, s)), _)) = wanted
            && let Err(i) = self.rows.binary_search(&k)
        {
            self.rows.insert(i, k);
            self.samples.insert(i, s);
            self.peaks.insert(i, [s.e_c as f32, s.e_s as f32]);
        }
        let start = match wanted {
            None => 0,
            Some((_, t)) => {
                // The nearest frame (the earlier one on a tie).
                let i = self.samples.partition_point(|s| s.t < t);
                let later_is_farther = |i: usize| self.samples[i].t - t > t - self.samples[i - 1].t;
                if i == self.samples.len() || (i > 0 && later_is_farther(i)) {
                    i - 1
                } else {
                    i
                }
            }
        };
        let mut frames = Vec::with_capacity(self.samples.len());
        let mut fallbacks = 0usize;
        for (s, &row) in self.samples.iter().zip(&self.rows) {
            let (f, fell_back) = self.frame(row, s)?;
            fallbacks += usize::from(fell_back);
            frames.push(f);
        }
        if fallbacks > 0 {
            notes.push(format!(
                "{fallbacks} frame(s) whose FPK failed show the recorded TCP p_c^t"
            ));
        }
        Ok(Scene {
            name: self.name,
            duration: self.duration,
            settle: self.settle,
            fixed: self.fixed,
            stride: self.stride,
            rows: self.rows,
            samples: self.samples,
            frames,
            peaks: self.peaks,
            start,
            notes,
        })
    }
}

/// The run's wave components as the page sums them (none for a recorded motion).
fn sea_surface(sc: &Scenario) -> Result<Option<SeaSurface>, ViewError> {
    if sc.vessel.motion_file.is_some() {
        return Ok(None);
    }
    let (sea, d) = sc
        .sea
        .build()
        .map_err(|e| ViewError::Scenario(e.to_string()))?;
    let all =
        tac_sea::components(&sea, &d, sc.seed).map_err(|e| ViewError::Scenario(e.to_string()))?;
    let psi_0 = sc.vessel.heading_deg.to_radians();
    let total: f64 = all.iter().map(|c| c.amplitude * c.amplitude).sum();
    let mut by_size: Vec<_> = all.iter().collect();
    by_size.sort_by(|a, b| b.amplitude.total_cmp(&a.amplitude));
    by_size.truncate(SEA_COMPONENTS);
    let kept: f64 = by_size.iter().map(|c| c.amplitude * c.amplitude).sum();
    let components = by_size
        .iter()
        .map(|c| {
            let k = c.omega * c.omega / tac_kinematics::vessel::G;
            let omega_e = c.omega - k * sc.vessel.speed * (c.heading - psi_0).cos();
            [
                c.amplitude,
                omega_e,
                k * c.heading.cos(),
                k * c.heading.sin(),
                c.phase,
            ]
        })
        .collect();
    Ok(Some(SeaSurface {
        components,
        variance_share: if total > 0.0 { kept / total } else { 1.0 },
        of: all.len(),
    }))
}

/// The hull's main dimensions: the built-in supply vessel's particulars, or, for a vessel from
/// an RAO table or a recorded motion (which carry none the view reads), the same supply
/// vessel's drawn as a nominal shape and said so. The deck is at the crane's base.
fn hull_shape(sc: &Scenario, crane: &ElbowCrane<f64>) -> Result<HullShape, ViewError> {
    let p = tac_sea::ShipParticulars::supply_vessel();
    let base = crane
        .chain()
        .frames(&Vector3::zeros())
        .map_err(|e| ViewError::Scenario(e.to_string()))?[0]
        .o;
    let builtin = sc.vessel.rao_file.is_none()
        && sc.vessel.rao_csv.is_none()
        && sc.vessel.motion_file.is_none();
    Ok(HullShape {
        lpp: p.lpp,
        breadth: p.breadth,
        draught: p.draught,
        freeboard: (-base.z).max(1.0),
        source: if builtin {
            format!(
                "the built-in supply vessel: Lpp {} m, B {} m, T {} m",
                p.lpp, p.breadth, p.draught
            )
        } else {
            format!(
                "nominal: the vessel's motion is from a table or record without main \
                 dimensions; drawn as the supply vessel (Lpp {} m, B {} m, T {} m)",
                p.lpp, p.breadth, p.draught
            )
        },
    })
}
