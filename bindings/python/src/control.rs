//! `tac.Controller`: the fixed-rate controller of tac-control (paper section 8), Table 4 TAC,
//! crane and committed workspace hull, one `step` per control tick.

use crate::{err, vec3, vec6};
use numpy::ndarray::Array1;
use numpy::{IntoPyArray, PyArray1};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyBytes, PyDict};
use tac_control::{Command, Controller as Core, ControllerConfig, Inputs, State};
use tac_kinematics::crane::ElbowCrane;
use tac_kinematics::workspace::table4;

/// The TAC controller: sensors -> reference (eqs. 49-55) -> workspace saturation -> IPK and
/// J^-1 -> PID (eq. 57). Every output is finite and within its limits whatever the inputs;
/// sensor faults hold the last good reference and are reported by name.
#[pyclass(module = "tac._tac", name = "Controller")]
pub struct Controller {
    core: Core<'static, f64>,
    mru_sequence: u32,
    encoder_sequence: u32,
}

#[pymethods]
impl Controller {
    /// A controller ticking every `dt` s with PID gains `kp`, `ki` (1/s), `kd` (s) and, if
    /// `feedforward`, the inverse of the motor model (K_DC 1, T_DC 0.2 s). The joints start
    /// at `alpha_now` (rad; default the home point's angles), idle.
    #[new]
    #[pyo3(signature = (dt = 0.001, kp = 10.0, ki = 60.0, kd = 1.0, feedforward = false, ramp_time = 2.0, alpha_now = None))]
    fn new(
        dt: f64,
        kp: f64,
        ki: f64,
        kd: f64,
        feedforward: bool,
        ramp_time: f64,
        alpha_now: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Self> {
        let mut cfg = ControllerConfig::table4(dt, table4::hull());
        cfg.gains.kp = kp;
        cfg.gains.ki = ki;
        cfg.gains.kd = kd;
        cfg.feedforward = feedforward;
        cfg.ramp_time = ramp_time;
        cfg.validate().map_err(err)?;
        let alpha = match alpha_now {
            Some(a) => vec3("alpha_now", a)?,
            None => {
                let home = cfg.home(table4::X_D).map_err(err)?;
                cfg.geometry.ipk(&home).map_err(err)?.into()
            }
        };
        Ok(Self {
            core: Core::new(cfg, alpha).map_err(err)?,
            mru_sequence: 0,
            encoder_sequence: 0,
        })
    }

    /// Rebuilds a controller from its pickled state: the constructor's parameters, the
    /// controller's `State` (postcard bytes) and the sample counters.
    #[staticmethod]
    #[allow(clippy::too_many_arguments)]
    fn _from_state(
        dt: f64,
        kp: f64,
        ki: f64,
        kd: f64,
        feedforward: bool,
        ramp_time: f64,
        state: &[u8],
        mru_sequence: u32,
        encoder_sequence: u32,
    ) -> PyResult<Self> {
        let fresh = Self::new(dt, kp, ki, kd, feedforward, ramp_time, None)?;
        let (prepared, _) = fresh.core.into_parts();
        let state: State<f64> = postcard::from_bytes(state).map_err(err)?;
        Ok(Self {
            core: Core::from_parts(prepared, state),
            mru_sequence,
            encoder_sequence,
        })
    }

    /// Pickles exactly: the parameters, every integrator, filter, blend and supervision state
    /// of the tick it stands at, and the sample counters; the unpickled controller's next
    /// step gives the same outputs as this one's.
    #[allow(clippy::type_complexity)]
    fn __reduce__<'py>(
        slf: &Bound<'py, Self>,
    ) -> PyResult<(
        Bound<'py, PyAny>,
        (f64, f64, f64, f64, bool, f64, Bound<'py, PyBytes>, u32, u32),
    )> {
        let me = slf.borrow();
        let c = me.core.config();
        let state = postcard::to_stdvec(me.core.state()).map_err(err)?;
        Ok((
            slf.get_type().getattr("_from_state")?,
            (
                c.dt,
                c.gains.kp,
                c.gains.ki,
                c.gains.kd,
                c.feedforward,
                c.ramp_time,
                PyBytes::new(slf.py(), &state),
                me.mru_sequence,
                me.encoder_sequence,
            ),
        ))
    }

    /// Equal when the configuration, the state and the sample counters are.
    fn __eq__(&self, other: &Bound<'_, PyAny>) -> bool {
        other.cast::<Self>().is_ok_and(|o| {
            let o = o.borrow();
            o.core.prepared() == self.core.prepared()
                && o.core.state() == self.core.state()
                && (o.mru_sequence, o.encoder_sequence)
                    == (self.mru_sequence, self.encoder_sequence)
        })
    }

    /// The home point p_d^t = [x_d, 0, 0] of the committed hull, m.
    #[staticmethod]
    fn home<'py>(py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        Array1::from(vec![table4::X_D, 0.0, 0.0]).into_pyarray(py)
    }

    /// The current mode: "idle", "engaging", "compensating", "disengaging", "fault_hold" or
    /// "recovering".
    #[getter]
    fn mode(&self) -> &'static str {
        self.core.mode().as_str()
    }

    /// One control tick. `eta` (6,) vessel position and Euler angles in {n} (m, rad); `nu`
    /// (6,) body velocities (m/s, rad/s); `alpha` (3,) measured joint angles (rad); `beta`,
    /// `beta_dot` (3,) crane joints (default: parked in the eq. (60) pose). `command` is
    /// "off", "hold" (keep the TCP where it is now in {n}), a fixed target p_d^n (3,) m, or
    /// a moving target {"p_d_n": (3,) m, "v_d_n": (3,) m/s} given every tick.
    /// Sequence numbers count new sensor samples; by default each call is a new sample.
    /// Returns a dict: u_alpha, alpha_ref, alpha_dot_ref, p_ref_t (3,) arrays; mode; faults
    /// (list of names); workspace_distance and saturated_by (m); command_clipped (3,).
    #[pyo3(signature = (eta, nu, alpha, command = None, beta = None, beta_dot = None, mru_sequence = None, encoder_sequence = None))]
    #[allow(clippy::too_many_arguments)]
    fn step<'py>(
        &mut self,
        py: Python<'py>,
        eta: &Bound<'py, PyAny>,
        nu: &Bound<'py, PyAny>,
        alpha: &Bound<'py, PyAny>,
        command: Option<&Bound<'py, PyAny>>,
        beta: Option<&Bound<'py, PyAny>>,
        beta_dot: Option<&Bound<'py, PyAny>>,
        mru_sequence: Option<u32>,
        encoder_sequence: Option<u32>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let command = match command {
            None => Command::HoldHere,
            Some(c) => match c.extract::<String>() {
                Ok(s) if s == "hold" => Command::HoldHere,
                Ok(s) if s == "off" => Command::Off,
                Ok(s) => {
                    return Err(PyValueError::new_err(format!(
                        "command: expected \"off\", \"hold\" or a target (3,), got {s:?}"
                    )));
                }
                Err(_) => match c.cast::<PyDict>() {
                    Ok(d) => {
                        let get = |k: &str| -> PyResult<[f64; 3]> {
                            let v = d.get_item(k)?.ok_or_else(|| {
                                PyValueError::new_err(format!(
                                    "command: a follow command needs keys \"p_d_n\" and \"v_d_n\", missing {k:?}"
                                ))
                            })?;
                            vec3(&format!("command[{k:?}]"), &v)
                        };
                        Command::Follow {
                            p_d_n: get("p_d_n")?,
                            v_d_n: get("v_d_n")?,
                        }
                    }
                    Err(_) => Command::Track(vec3("command", c)?),
                },
            },
        };
        self.mru_sequence = mru_sequence.unwrap_or(self.mru_sequence.wrapping_add(1));
        self.encoder_sequence = encoder_sequence.unwrap_or(self.encoder_sequence.wrapping_add(1));
        let inputs = Inputs {
            eta: vec6("eta", eta)?,
            nu: vec6("nu", nu)?,
            mru_sequence: self.mru_sequence,
            beta: match beta {
                Some(b) => vec3("beta", b)?,
                None => ElbowCrane::<f64>::eq60_pose().into(),
            },
            beta_dot: match beta_dot {
                Some(b) => vec3("beta_dot", b)?,
                None => [0.0; 3],
            },
            alpha: vec3("alpha", alpha)?,
            encoder_sequence: self.encoder_sequence,
            command,
            load: None,
        };
        let out = self.core.step(&inputs);
        let arr = |v: [f64; 3]| Array1::from(v.to_vec()).into_pyarray(py);
        let d = PyDict::new(py);
        d.set_item("u_alpha", arr(out.u_alpha))?;
        d.set_item("alpha_ref", arr(out.alpha_ref))?;
        d.set_item("alpha_dot_ref", arr(out.alpha_dot_ref))?;
        d.set_item("p_ref_t", arr(out.p_ref_t))?;
        let st = out.status;
        d.set_item("mode", st.mode.as_str())?;
        let names: Vec<String> = st
            .faults
            .iter_names()
            .map(|(n, _)| n.to_ascii_lowercase())
            .collect();
        d.set_item("faults", names)?;
        d.set_item("workspace_distance", st.workspace_distance)?;
        d.set_item("saturated_by", st.saturated_by)?;
        d.set_item("command_clipped", arr(st.command_clipped))?;
        Ok(d)
    }

    fn __repr__(&self) -> String {
        let g = self.core.config().gains;
        format!(
            "Controller(dt={}, kp={}, ki={}, kd={}, mode={:?})",
            self.core.config().dt,
            g.kp,
            g.ki,
            g.kd,
            self.core.mode().as_str()
        )
    }
}

pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<Controller>()
}
