//! What a scenario names outside itself, resolved: its RAO table, its vessel-motion source
//! (files relative to `base_dir`), and the crane's joint angles along its path.

use crate::error::SimError;
use crate::scenario::Scenario;
use crate::source::MotionSource;
use crate::validate::ScenarioError;
use nalgebra::Vector3;
use tac_control::smoothstep;
use tac_sea::{
    RaoError, RaoTable, RecordedMotion, ShipParticulars, VesselMotion, components, gdf_beside,
    gdf_ulen, read_rao,
};

fn read(sc: &Scenario, file: &str) -> Result<(String, String), SimError> {
    let path = sc.base_dir.join(file);
    let text = std::fs::read_to_string(&path).map_err(|error| SimError::Io {
        path: path.display().to_string(),
        error,
    })?;
    Ok((path.display().to_string(), text))
}

/// The RAO table the scenario names (or the built-in supply vessel's), at its speed.
pub fn rao_table(sc: &Scenario) -> Result<RaoTable, SimError> {
    let Some(file) = &sc.vessel.rao_file else {
        return Ok(ShipParticulars::supply_vessel().standard_table(sc.vessel.speed)?);
    };
    let (name, text) = read(sc, file)?;
    let ulen = match (sc.vessel.wamit_ulen, gdf_beside(&sc.base_dir.join(file))) {
        (Some(u), _) => Some(u),
        (None, Some(gdf)) => {
            let gdf_name = gdf.display().to_string();
            let gdf_text = std::fs::read_to_string(&gdf).map_err(|error| SimError::Io {
                path: gdf_name.clone(),
                error,
            })?;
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
