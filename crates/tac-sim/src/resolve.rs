//! A scenario resolved into a ready [`Simulation`]: its settings built into typed parts once
//! ([`Scenario::build`]), the files it names read (RAO table, recorded motion; relative to
//! `base_dir`), and the plant, sensors and recorders set up from them.

use crate::error::SimError;
use crate::plant::{
    CranePath, CraneServo, Encoders, MotionSource, Motors, Mru, MruLink, SwaySensor,
};
use crate::record::{FollowingBound, MetricsRecorder, RunLabel};
use crate::scenario::{Built, Scenario, ScenarioError};
use crate::simulation::Simulation;
use std::sync::{Mutex, PoisonError};
use tac_kinematics::frames::r_b_n;
use tac_kinematics::workspace::table4;
use tac_sea::{
    Discretisation, MotionError, RaoError, RaoNotice, RaoTable, RecordedMotion, SeaState,
    ShipParticulars, VesselMotion, components, gdf_beside, gdf_ulen, rao_from_csv, read_rao,
};

fn read(sc: &Scenario, file: &str) -> Result<(String, String), SimError> {
    let path = sc.base_dir.join(file);
    let text = tac_sea::read_text(&path)?;
    Ok((path.display().to_string(), text))
}

/// How many speeds' tables of the built-in vessel [`rao_table`] keeps (about 1 MB each).
const KEPT_SPEEDS: usize = 8;

/// The RAO table the scenario names (or the built-in supply vessel's), at its speed.
///
/// The built-in vessel's table is computed once per speed and process and then copied: its
/// strip integration (150 frequencies x 72 headings) costs about what 30 s of a 1 kHz
/// simulation does, which every run of a sweep or an operability study paid before.
pub fn rao_table(sc: &Scenario) -> Result<RaoTable, SimError> {
    if let Some(text) = &sc.vessel.rao_csv {
        return rao_from_csv("vessel.rao_csv", text).map_err(SimError::Rao);
    }
    let Some(file) = &sc.vessel.rao_file else {
        return built_in_table(sc.vessel.speed);
    };
    let (name, text) = read(sc, file)?;
    let ulen = match (sc.vessel.wamit_ulen, gdf_beside(&sc.base_dir.join(file))) {
        (Some(u), _) => Some(u),
        (None, Some(gdf)) => {
            let gdf_name = gdf.display().to_string();
            let gdf_text = tac_sea::read_text(&gdf)?;
            Some(gdf_ulen(&gdf_name, &gdf_text)?)
        }
        (None, None) => None,
    };
    read_rao(&name, &text, ulen, sc.vessel.speed).map_err(|e| match e {
        RaoError::UnknownFormat { .. } => {
            SimError::Scenario(ScenarioError::new("vessel.rao_file", e.to_string()))
        }
        RaoError::NeedsUlen { .. } => {
            SimError::Scenario(ScenarioError::new("vessel.wamit_ulen", e.to_string()))
        }
        e => SimError::Rao(e),
    })
}

/// The built-in supply vessel's standard table at `speed` (m/s), from the process-wide store of
/// the last [`KEPT_SPEEDS`] speeds asked for, or computed and stored.
fn built_in_table(speed: f64) -> Result<RaoTable, SimError> {
    static TABLES: Mutex<Vec<(u64, RaoTable)>> = Mutex::new(Vec::new());
    // A panic elsewhere while the lock was held leaves the store as it was: still usable.
    let store = || TABLES.lock().unwrap_or_else(PoisonError::into_inner);
    let key = speed.to_bits();
    if let Some((_, table)) = store().iter().find(|(k, _)| *k == key) {
        return Ok(table.clone());
    }
    // Computed outside the lock, so that other threads' runs go on meanwhile.
    let table = ShipParticulars::supply_vessel().standard_table(speed)?;
    let mut kept = store();
    if !kept.iter().any(|(k, _)| *k == key) {
        if kept.len() >= KEPT_SPEEDS {
            kept.remove(0);
        }
        kept.push((key, table.clone()));
    }
    Ok(table)
}

/// The vessel motion source of the scenario: a recorded motion file, or waves synthesised
/// from its sea state through its RAO table.
pub fn motion_source(sc: &Scenario) -> Result<MotionSource, SimError> {
    let (sea, discretisation) = sc.sea.build().map_err(ScenarioError::from)?;
    source_of(sc, &sea, &discretisation, None)
}

/// [`motion_source`] with the sea state already built (and the RAO table the scenario
/// carries, parsed).
fn source_of(
    sc: &Scenario,
    sea: &SeaState,
    discretisation: &Discretisation,
    carried: Option<RaoTable>,
) -> Result<MotionSource, SimError> {
    if let Some(file) = &sc.vessel.motion_file {
        let (name, text) = read(sc, file)?;
        let rec = RecordedMotion::parse(&name, &text)?;
        let (t0, t1) = rec.span();
        if t0 > 0.0 || t1 < sc.duration {
            return Err(SimError::MotionSpan {
                record: (t0, t1),
                duration: sc.duration,
            });
        }
        return Ok(MotionSource::Recorded(Box::new(rec)));
    }
    let comps = components(sea, discretisation, sc.seed)?;
    let table = match carried {
        Some(table) => table,
        None => rao_table(sc)?,
    };
    let heading = sc.vessel.heading_deg.to_radians();
    let motion = VesselMotion::new(
        &table,
        &comps,
        heading,
        sc.vessel.speed,
        1.0 / sc.vessel.motion_rate_hz,
        sc.vessel.rao_extrapolation,
    )
    .map_err(|e| match e {
        MotionError::Sea(e) => SimError::Sea(e),
        MotionError::Beyond(notice) => SimError::Scenario(ScenarioError::new(
            "vessel.rao_extrapolation",
            notice.to_string(),
        )),
    })?;
    Ok(MotionSource::synthesised(motion, heading, sc.vessel.speed))
}

impl Scenario {
    /// Validates and builds the scenario once ([`Scenario::build`]), reads its files
    /// (relative to `base_dir`) and sets up the simulation.
    pub fn resolve(&self) -> Result<Simulation, SimError> {
        let mut built = self.build()?;
        let source = source_of(self, &built.sea, &built.discretisation, built.rao.take())?;
        let metrics = self.metrics_recorder(&built, source.rao_notice());
        let controller = built.controller;
        let cfg = controller.config();
        let dt = cfg.dt;
        let (geometry, crane) = (cfg.geometry, cfg.crane);
        let home_t = cfg.home(table4::X_D)?;
        let alpha_home: [f64; 3] = geometry
            .ipk(&home_t)
            .map_err(SimError::kinematics("home point"))?
            .into();
        let state = controller.state_at(alpha_home)?;
        let m = &self.motor;
        let motors = Motors::new(
            alpha_home,
            m.model.k_dc,
            m.model.t_dc,
            dt,
            m.substeps,
            m.rate_limit,
            m.angle_limits
                .then_some((geometry.alpha_min(), geometry.alpha_max())),
        );
        let ticks_of = |seconds: f64| (seconds / dt).round() as usize;
        let mru = Mru::new(
            self.mru_every(),
            ticks_of(self.sensors.delay),
            &self.sensors.noise,
            self.seed,
            &self.faults,
        );
        let encoders = Encoders::new(alpha_home, self.seed, &self.faults);
        let path = CranePath::new(&self.crane);
        let beta_0 = path.at(0.0).0;
        let t_t_b = crane
            .forward(&beta_0)
            .map_err(SimError::crane("crane pose"))?;
        let crane_servo = cfg.crane_loop.map(|l| {
            CraneServo::new(
                beta_0.into(),
                self.crane.servo_time,
                l.actuators.rate_max,
                l.actuators.accel_max,
                dt,
                m.substeps,
            )
        });
        let heading = self.vessel.heading_deg.to_radians();
        let r_calm = r_b_n(0.0, 0.0, heading);
        // Inside, the plane distance is minus the distance to the nearest plane.
        let home_ball = (-cfg.hull.plane_distance(&home_t)).max(0.0);
        let s = &self.sensors;
        Ok(Simulation {
            duration: self.duration,
            p_d_n: r_calm * t_t_b.apply(&home_t),
            v_d_n: nalgebra::Vector3::zeros(),
            source,
            controller,
            state,
            motors,
            mru,
            mru_link: MruLink::new(s, heading),
            encoders,
            crane_servo,
            path,
            load_settings: self.load.map(|l| {
                let sensor = SwaySensor::new(s.sway_noise_deg, ticks_of(s.sway_delay), self.seed);
                (l, sensor)
            }),
            load: None,
            metrics,
            series_every: self.series_every(),
            home_t,
            home_ball,
            r_calm,
            t_t_b,
            t_t_b_nominal: t_t_b,
            dt,
            k: 0,
            ticks: (self.duration / dt).round() as u64,
        })
    }

    /// A fresh metrics recorder for the run: its label (H_s and T_p of the built spectrum for
    /// Ochi-Hubble and tables), settle, the crane loop's limits and the following bound.
    fn metrics_recorder(&self, built: &Built, rao_notice: Option<&RaoNotice>) -> MetricsRecorder {
        let (hs, tp) = if self.sea.parametric() {
            (self.sea.hs, self.sea.tp)
        } else {
            let s = &built.sea.spectrum;
            (s.hs(), 2.0 * core::f64::consts::PI / s.omega_p())
        };
        let label = RunLabel {
            name: self.name.clone(),
            hs,
            tp,
            relative_heading_deg: (self.sea.heading_deg - self.vessel.heading_deg)
                .rem_euclid(360.0),
            seed: self.seed,
            rao_notice: rao_notice.cloned(),
        };
        let cfg = built.controller.config();
        let limits = cfg
            .crane_loop
            .map(|l| (l.actuators.rate_max, l.actuators.accel_max));
        let following = FollowingBound {
            max_error: cfg.faults.max_following_error,
            t_dc: cfg.motor.t_dc,
            ticks: (cfg.faults.following_time / cfg.dt).ceil() as u64,
        };
        let settle = (self.settle / cfg.dt).round() as u64;
        MetricsRecorder::new(label, cfg.dt, settle, limits, following)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The stored tables are the ones computed afresh, speed by speed, in any order and past
    /// the store's size; a refused speed stays refused and is not stored.
    #[test]
    fn built_in_tables_are_the_fresh_ones() {
        let vessel = ShipParticulars::supply_vessel();
        let mut sc = Scenario::paper();
        let speeds = [0.0, 2.5, 0.0, -1.0, 2.5];
        let more: Vec<f64> = (0..KEPT_SPEEDS).map(|i| 0.5 * i as f64).collect();
        for &speed in speeds.iter().chain(&more).chain(&speeds) {
            sc.vessel.speed = speed;
            let want = vessel.standard_table(speed).unwrap();
            assert_eq!(rao_table(&sc).unwrap(), want, "speed {speed}");
        }
        sc.vessel.speed = 20.0;
        assert!(matches!(
            rao_table(&sc),
            Err(SimError::Rao(RaoError::Axis(_)))
        ));
        assert!(matches!(
            rao_table(&sc),
            Err(SimError::Rao(RaoError::Axis(_)))
        ));
    }
}
