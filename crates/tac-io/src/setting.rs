//! A setting of the receiving side outside its bounds ([`PredictorConfig::validate`],
//! [`Mounting::validate`]).
//!
//! [`PredictorConfig::validate`]: crate::PredictorConfig::validate
//! [`Mounting::validate`]: crate::Mounting::validate

use core::fmt;

/// The named setting is NaN, infinite, or outside `[min, max]` (in the unit it is stored in:
/// m, rad, s, rad/s).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SettingError {
    /// The setting, as its field is named (`latency`, `lever_arm_b[2]`, ...).
    pub field: &'static str,
    /// The value given.
    pub value: f64,
    /// Smallest allowed value.
    pub min: f64,
    /// Largest allowed value.
    pub max: f64,
}

impl fmt::Display for SettingError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{} = {} is outside [{}, {}]",
            self.field, self.value, self.min, self.max
        )
    }
}

impl core::error::Error for SettingError {}

/// Checks that `value` is finite and within `[min, max]`.
pub(crate) fn within(
    field: &'static str,
    value: f64,
    min: f64,
    max: f64,
) -> Result<(), SettingError> {
    if value.is_finite() && value >= min && value <= max {
        Ok(())
    } else {
        Err(SettingError {
            field,
            value,
            min,
            max,
        })
    }
}

#[cfg(test)]
mod tests {
    use crate::{Mounting, PredictorConfig};

    #[test]
    fn defaults_pass_and_each_bad_setting_is_named() {
        assert_eq!(PredictorConfig::<f64>::new(0.01).validate(), Ok(()));
        assert_eq!(PredictorConfig::<f32>::new(0.01).validate(), Ok(()));
        assert_eq!(Mounting::default().validate(), Ok(()));
        type Set = fn(&mut PredictorConfig<f64>, f64);
        let fields: [(&str, Set); 12] = [
            ("latency", |c, v| c.latency = v),
            ("max_horizon", |c, v| c.max_horizon = v),
            ("memory", |c, v| c.memory = v),
            ("omega_min", |c, v| c.omega_min = v),
            ("omega_max", |c, v| c.omega_max = v),
            ("sigma_position", |c, v| c.sigma_position = v),
            ("sigma_angle", |c, v| c.sigma_angle = v),
            ("sigma_velocity", |c, v| c.sigma_velocity = v),
            ("sigma_rate", |c, v| c.sigma_rate = v),
            ("gate", |c, v| c.gate = v),
            ("reacquire_time", |c, v| c.reacquire_time = v),
            ("sigma_time", |c, v| c.sigma_time = v),
        ];
        for (name, set) in fields {
            for v in [f64::NAN, -1.0, 1e9] {
                let mut c = PredictorConfig::new(0.01);
                set(&mut c, v);
                let e = c.validate().unwrap_err();
                assert_eq!(e.field, name, "{name} = {v}");
                assert!(v.is_nan() || v < e.min || v > e.max, "{name} = {v}: {e}");
            }
        }
        // The band's ends in order.
        let mut c = PredictorConfig::new(0.01);
        c.omega_max = c.omega_min;
        assert_eq!(c.validate().unwrap_err().field, "omega_max");
        let m = Mounting {
            angles_b: [0.0, 7.0, 0.0],
            ..Mounting::default()
        };
        assert_eq!(m.validate().unwrap_err().field, "angles_b[1]");
        let m = Mounting {
            reference_lat_lon: [2.0, 0.0],
            ..Mounting::default()
        };
        assert_eq!(m.validate().unwrap_err().field, "reference_lat_lon[0]");
    }
}
