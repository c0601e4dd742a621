//! What a scenario names outside itself, resolved: its RAO table, its vessel-motion source
//! (files relative to `base_dir`), and the crane's joint angles along its path.

use crate::error::SimError;
use crate::scenario::Scenario;
use crate::source::MotionSource;
use crate::validate::ScenarioError;
use nalgebra::Vector3;
use std::sync::{Mutex, PoisonError};
use tac_control::smoothstep;
use tac_sea::{
    RaoError, RaoTable, RecordedMotion, ShipParticulars, VesselMotion, components, gdf_beside,
    gdf_ulen, read_rao,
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
    let comps = components(&sc.sea.sea_state()?, &sc.sea.discretisation()?, sc.seed)?;
    let table = rao_table(sc)?;
    let heading = sc.vessel.heading_deg.to_radians();
    let motion = VesselMotion::new(
        &table,
        &comps,
        heading,
        sc.vessel.speed,
        1.0 / sc.vessel.motion_rate_hz,
    )?;
    Ok(MotionSource::synthesised(motion, heading, sc.vessel.speed))
}

/// beta(t) and beta_dot(t), rad and rad/s: the parked pose, then the path's points blended by
/// the controller's quintic smoothstep.
pub(crate) fn crane_at(sc: &Scenario, t: f64) -> (Vector3<f64>, Vector3<f64>) {
    let rad = |b: [f64; 3]| Vector3::from(b.map(f64::to_radians));
    let mut prev = (0.0, rad(sc.crane.beta_deg));
    for p in &sc.crane.path {
        let next = (p.t, rad(p.beta_deg));
        if t < next.0 {
            let span = next.0 - prev.0;
            if span <= 0.0 {
                return (next.1, Vector3::zeros());
            }
            let (s, ds) = smoothstep((t - prev.0) / span);
            let d = next.1 - prev.1;
            return (prev.1 + d * s, d * (ds / span));
        }
        prev = next;
    }
    (prev.1, Vector3::zeros())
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
