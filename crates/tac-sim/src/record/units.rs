//! One description of the metrics' units: each key of [`Metrics`](crate::Metrics) as it is
//! serialised (dotted for nested fields: `e_c.norm.rms`, `crane.rate_use`), its unit (UDUNITS
//! spelling, as CF-style `units` attributes want: `m`, `s`, `degree`, `1` for a ratio or a
//! count, `%`) and what it is. JSON, CSV, xarray and pandas outputs label the metrics from it.

/// A metric, or a family of them sharing a prefix (`e_c` covers `e_c.x.rms` ... `e_c.norm.max`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct MetricUnit {
    /// The key or key prefix.
    pub key: &'static str,
    /// UDUNITS unit; "" for a text label.
    pub unit: &'static str,
    /// What it is.
    pub description: &'static str,
}

const fn m(key: &'static str, unit: &'static str, description: &'static str) -> MetricUnit {
    MetricUnit {
        key,
        unit,
        description,
    }
}

/// Every metric key (or prefix of a statistic's keys), in the order of [`crate::Metrics`].
pub const METRIC_UNITS: [MetricUnit; 32] = [
    m("name", "", "scenario name"),
    m("hs", "m", "significant wave height"),
    m("tp", "s", "peak period"),
    m(
        "relative_heading_deg",
        "degree",
        "wave direction relative to the vessel (180 head seas)",
    ),
    m("seed", "1", "wave seed"),
    m(
        "evaluated",
        "s",
        "simulated time evaluated (from settle on)",
    ),
    m("ticks", "1", "control ticks evaluated"),
    m(
        "e_c",
        "m",
        "compensated error p_d^n - p_c^n per axis of {n} and in norm (eq. 61)",
    ),
    m(
        "e_s",
        "m",
        "uncompensated error p_d^n - p_s^n per axis of {n} and in norm (eq. 61)",
    ),
    m("reduction_percent", "%", "100 (1 - RMS e_c / RMS e_s)"),
    m(
        "min_margin",
        "m",
        "smallest distance of the reference inside the workspace hull",
    ),
    m(
        "saturated_time",
        "s",
        "time the reference was moved back into the workspace",
    ),
    m(
        "saturated_fraction",
        "1",
        "saturated time over evaluated time",
    ),
    m(
        "clipped_time",
        "s",
        "time a motor command was clipped by the command limits",
    ),
    m(
        "fault_time",
        "s",
        "time the controller flagged a sensor fault",
    ),
    m("not_compensating_time", "s", "time outside compensation"),
    m(
        "non_finite_commands",
        "1",
        "ticks with a non-finite command (must be 0)",
    ),
    m(
        "unreachable_commands",
        "1",
        "ticks with an unreachable command (must be 0)",
    ),
    m(
        "untracked_time",
        "s",
        "time claimed compensating while a joint was off its reference (must be 0)",
    ),
    m("heave_rms", "m", "vessel heave RMS at the origin of {b}"),
    m("roll_rms_deg", "degree", "vessel roll RMS"),
    m("pitch_rms_deg", "degree", "vessel pitch RMS"),
    m(
        "crane.in_loop",
        "1",
        "whether the crane was in the loop (0 or 1)",
    ),
    m(
        "crane.rate_use_rms",
        "1",
        "RMS crane joint rate over its limit (slew, luff, jib)",
    ),
    m(
        "crane.rate_use",
        "1",
        "largest crane joint rate over its limit (slew, luff, jib)",
    ),
    m(
        "crane.accel_use",
        "1",
        "largest crane joint acceleration over its limit",
    ),
    m(
        "crane.limited_time",
        "s",
        "time the crane's limits cut its command",
    ),
    m(
        "crane.over_limit",
        "1",
        "ticks a crane joint exceeded a limit (must be 0)",
    ),
    m(
        "load.present",
        "1",
        "whether a load hung from the TCP (0 or 1)",
    ),
    m(
        "load.error",
        "m",
        "load position against where it should hang, per axis of {n}",
    ),
    m("load.sway_deg", "degree", "wire angle from the vertical"),
    m("load.offset", "m", "anti-sway offset of the TCP target"),
];

/// The unit entry of a dotted metric key: the exact key, or the longest prefix ending at a
/// dot (`e_c.norm.rms` is `e_c`'s). `None` for a key [`crate::Metrics`] does not have.
pub fn metric_unit(key: &str) -> Option<&'static MetricUnit> {
    METRIC_UNITS
        .iter()
        .filter(|u| {
            key == u.key
                || (key.starts_with(u.key) && key.as_bytes().get(u.key.len()) == Some(&b'.'))
        })
        .max_by_key(|u| u.key.len())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn leaves(prefix: &str, v: &serde_json::Value, out: &mut Vec<String>) {
        match v {
            serde_json::Value::Object(o) => {
                for (k, x) in o {
                    let key = if prefix.is_empty() {
                        k.clone()
                    } else {
                        format!("{prefix}.{k}")
                    };
                    leaves(&key, x, out);
                }
            }
            _ => out.push(prefix.to_string()),
        }
    }

    #[test]
    fn every_metric_of_a_run_has_a_unit_and_every_entry_is_used() {
        let mut s = crate::Scenario::paper();
        s.duration = 12.0;
        let r = crate::simulate(&s, &mut |_| {}).expect("paper scenario runs");
        let mut keys = Vec::new();
        leaves(
            "",
            &serde_json::to_value(&r.metrics).expect("serialises"),
            &mut keys,
        );
        for k in &keys {
            assert!(metric_unit(k).is_some(), "no unit for metric `{k}`");
        }
        for u in &METRIC_UNITS {
            assert!(
                keys.iter().any(|k| metric_unit(k) == Some(u)),
                "`{}` matches no metric",
                u.key
            );
        }
        assert_eq!(metric_unit("e_c.norm.rms").map(|u| u.unit), Some("m"));
        assert_eq!(
            metric_unit("crane.rate_use_rms").map(|u| u.key),
            Some("crane.rate_use_rms")
        );
        assert_eq!(metric_unit("e_cx"), None);
    }
}
