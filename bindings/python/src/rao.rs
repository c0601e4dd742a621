//! RAO tables: `tac.RaoTable` (the built-in supply vessel, a file, arrays in any stated
//! convention, a Capytaine dataset), pickled exactly.

use crate::{array, err, floats};
use numpy::ndarray::{Array1, Array2, Array3};
use numpy::{
    Complex64, IntoPyArray, PyArray1, PyArray2, PyArray3, PyReadonlyArrayDyn, PyUntypedArrayMethods,
};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use tac_sea::{
    AngleUnit, Axes, Convention, Extrapolation, Phase, PhaseSense, RaoTable as Table,
    ShipParticulars, from_amplitude_phase, from_convention, gdf_beside, gdf_ulen, rao_to_csv,
    read_rao,
};

/// The extrapolation policy of a name (`hold`, `zero`, `refuse`).
pub(crate) fn policy(name: &str) -> PyResult<Extrapolation> {
    Extrapolation::from_name(name).ok_or_else(|| {
        err(format!(
            "rao_extrapolation = {name:?}: expected \"hold\", \"zero\" or \"refuse\""
        ))
    })
}

/// Six reals per (heading, period) of an array of shape (headings, periods, 6).
fn rows6(name: &str, obj: &Bound<'_, PyAny>, nh: usize, np: usize) -> PyResult<Vec<Vec<[f64; 6]>>> {
    let a = array(name, obj, &[Some(nh), Some(np), Some(6)])?;
    let a = a.as_array();
    Ok((0..nh)
        .map(|h| {
            (0..np)
                .map(|p| core::array::from_fn(|k| a[[h, p, k]]))
                .collect()
        })
        .collect())
}

/// The convention a preset names, with the given parts overriding it.
fn convention(
    preset: &str,
    phase: Option<&str>,
    axes: Option<&str>,
    heading_unit: Option<&str>,
    rotation_unit: Option<&str>,
) -> PyResult<Convention> {
    let mut c = match preset {
        "tac" => Convention::TAC,
        "capytaine" | "nemoh" => Convention::CAPYTAINE,
        "wamit" => Convention::WAMIT,
        "orcaflex" => Convention::ORCAFLEX,
        other => {
            return Err(err(format!(
                "convention = {other:?}: expected \"tac\", \"capytaine\", \"nemoh\", \"wamit\" \
                 or \"orcaflex\""
            )));
        }
    };
    let unit = |field: &str, v: &str| match v {
        "rad" => Ok(AngleUnit::Rad),
        "deg" => Ok(AngleUnit::Deg),
        _ => Err(err(format!("{field} = {v:?}: expected \"rad\" or \"deg\""))),
    };
    if let Some(p) = phase {
        c.phase = match p {
            "+iwt" => Phase::PlusIOmegaT,
            "-iwt" => Phase::MinusIOmegaT,
            _ => return Err(err(format!("phase = {p:?}: expected \"+iwt\" or \"-iwt\""))),
        };
    }
    if let Some(a) = axes {
        c.axes = match a {
            "z_down" => Axes::ZDown,
            "z_up" => Axes::ZUp,
            _ => {
                return Err(err(format!(
                    "axes = {a:?}: expected \"z_down\" or \"z_up\""
                )));
            }
        };
    }
    if let Some(u) = heading_unit {
        c.heading_unit = unit("heading_unit", u)?;
    }
    if let Some(u) = rotation_unit {
        c.rotation_unit = unit("rotation_unit", u)?;
    }
    Ok(c)
}

/// A complex array of `shape` (None: any length), through numpy's `asarray`.
fn complex_array<'py>(
    name: &str,
    obj: &Bound<'py, PyAny>,
    shape: &[Option<usize>],
) -> PyResult<PyReadonlyArrayDyn<'py, Complex64>> {
    let py = obj.py();
    let kwargs = PyDict::new(py);
    kwargs.set_item("dtype", "complex128")?;
    let a = py
        .import("numpy")?
        .call_method("asarray", (obj,), Some(&kwargs))
        .map_err(|e| {
            err(format!(
                "{name}: expected an array of complex numbers ({e})"
            ))
        })?;
    let a: PyReadonlyArrayDyn<'py, Complex64> = a
        .extract()
        .map_err(|e: PyErr| err(format!("{name}: {e}")))?;
    match crate::shape_mismatch(name, a.shape(), shape) {
        Some(m) => Err(err(m)),
        None => Ok(a),
    }
}

/// Motion RAOs H_k(omega, beta) of a vessel in the project's convention: Fossen body axes
/// (x forward, y starboard, z down), beta the waves' direction of travel from +x_b towards
/// +y_b (180 deg head sea), motion Re[H a e^{i omega t}]; DOFs surge, sway, heave (m/m),
/// roll, pitch, yaw (rad/m).
#[pyclass(module = "tac._tac", name = "RaoTable", frozen)]
pub struct RaoTable {
    pub(crate) t: Table,
}

#[pymethods]
impl RaoTable {
    /// A table from arrays: `omega_rad_s` (increasing), `headings` (the waves' direction of
    /// travel, in the convention's unit and sense), `values` complex of shape (headings,
    /// frequencies, 6): surge, sway, heave (m/m), roll, pitch, yaw (per m, in
    /// `rotation_unit`). `convention` names a preset, whose parts the other arguments
    /// override:
    ///
    /// - `"tac"`: phase `"+iwt"` (motion Re[H a e^{+i omega t}]), axes `"z_down"` (x forward,
    ///   y starboard, z down), headings and rotations in `"rad"`;
    /// - `"capytaine"` / `"nemoh"`: `"-iwt"`, `"z_up"` (x forward, y port, z up; heading beta
    ///   becomes -beta), `"rad"`, `"rad"`;
    /// - `"wamit"`: `"+iwt"`, `"z_up"`, headings `"deg"`, rotations `"rad"` (dimensional);
    /// - `"orcaflex"`: `"+iwt"`, `"z_up"`, headings and rotations `"deg"`.
    ///
    /// Headings beyond one turn in their unit are refused (degrees read as radians).
    /// `mirror` adds each heading's port-starboard image where missing (a table over one side
    /// of a symmetric hull). The reference point is the one the values are about: say which
    /// in `description`.
    #[staticmethod]
    #[pyo3(signature = (omega_rad_s, headings, values, *, convention = "tac", phase = None,
                        axes = None, heading_unit = None, rotation_unit = None, mirror = false,
                        speed = 0.0, description = None))]
    #[allow(clippy::too_many_arguments)]
    fn from_arrays(
        omega_rad_s: &Bound<'_, PyAny>,
        headings: &Bound<'_, PyAny>,
        values: &Bound<'_, PyAny>,
        convention: &str,
        phase: Option<&str>,
        axes: Option<&str>,
        heading_unit: Option<&str>,
        rotation_unit: Option<&str>,
        mirror: bool,
        speed: f64,
        description: Option<String>,
    ) -> PyResult<Self> {
        let description = description.unwrap_or_default();
        let conv = self::convention(convention, phase, axes, heading_unit, rotation_unit)?;
        let omega: Vec<f64> = floats("omega_rad_s", omega_rad_s)?;
        // A pint quantity goes in the convention's heading unit.
        let unit = match conv.heading_unit {
            AngleUnit::Deg => "degree",
            AngleUnit::Rad => "radian",
        };
        let headings = crate::magnitude("headings", headings, Some(unit))?;
        let headings: Vec<f64> = floats("headings", &headings)?;
        let v = complex_array(
            "values",
            values,
            &[Some(headings.len()), Some(omega.len()), Some(6)],
        )?;
        let v = v.as_array();
        let rows: Vec<Vec<[Complex64; 6]>> = (0..headings.len())
            .map(|h| {
                (0..omega.len())
                    .map(|w| core::array::from_fn(|k| v[[h, w, k]]))
                    .collect()
            })
            .collect();
        from_convention(omega, &headings, &rows, conv, mirror, speed, description)
            .map(|t| Self { t })
            .map_err(err)
    }

    /// A table from amplitudes and phases against wave periods, as OrcaFlex and most BEM
    /// reports tabulate RAOs: `period_s` (any order), `headings_deg`, `amplitude` and
    /// `phase_deg` of shape (headings, periods, 6) for surge, sway, heave (m/m), roll, pitch,
    /// yaw (per m, in `rotation_unit`, `"deg"` by default). The phase is a `"lag"` (motion
    /// R a cos(omega t - phi) against the wave crest at the reference point: OrcaFlex's
    /// default) or a `"lead"`. `convention` names the axes and heading sense, OrcaFlex's by
    /// default: x forward, y port, z up, headings the direction the waves travel from +x
    /// towards +y (0 from astern, 90 from starboard, 180 head seas); `"tac"` for this
    /// project's (y starboard, z down). Long waves check it: heave amplitude 1 at lag 0 in
    /// every heading becomes tac's -1 (z down).
    #[staticmethod]
    #[pyo3(signature = (period_s, headings_deg, amplitude, phase_deg, *, phase = "lag",
                        rotation_unit = "deg", convention = "orcaflex", mirror = false,
                        speed = 0.0, description = None))]
    #[allow(clippy::too_many_arguments)]
    fn from_amplitude_phase(
        period_s: &Bound<'_, PyAny>,
        headings_deg: &Bound<'_, PyAny>,
        amplitude: &Bound<'_, PyAny>,
        phase_deg: &Bound<'_, PyAny>,
        phase: &str,
        rotation_unit: &str,
        convention: &str,
        mirror: bool,
        speed: f64,
        description: Option<String>,
    ) -> PyResult<Self> {
        let sense = match phase {
            "lag" => PhaseSense::Lag,
            "lead" => PhaseSense::Lead,
            _ => {
                return Err(err(format!(
                    "phase = {phase:?}: expected \"lag\" or \"lead\""
                )));
            }
        };
        let conv = self::convention(convention, None, None, Some("deg"), Some(rotation_unit))?;
        let period: Vec<f64> = floats("period_s", period_s)?;
        let headings: Vec<f64> = floats("headings_deg", headings_deg)?;
        let (nh, np) = (headings.len(), period.len());
        let amplitude = rows6("amplitude", amplitude, nh, np)?;
        let phase = rows6("phase_deg", phase_deg, nh, np)?;
        from_amplitude_phase(
            &period,
            &headings,
            &amplitude,
            &phase,
            sense,
            conv,
            mirror,
            speed,
            description.unwrap_or_default(),
        )
        .map(|t| Self { t })
        .map_err(err)
    }

    /// A table from a Capytaine dataset (an `xarray.Dataset` from `assemble_dataset` or
    /// `fill_dataset`, or the path of one saved with `capytaine.export_dataset` or
    /// `separate_complex_values(...).to_netcdf`): its `RAO` variable if it has one, else the
    /// RAOs solved from its added mass, damping, excitation force, `inertia_matrix` and
    /// `hydrostatic_stiffness` as Capytaine's `post_pro.rao` does; then converted from
    /// Capytaine's convention (e^{-i omega t}, z up) into tac's. Needs xarray, not Capytaine.
    /// `speed` selects a `forward_speed` when the dataset has several.
    #[staticmethod]
    #[pyo3(signature = (dataset, *, mirror = false, speed = None))]
    fn from_capytaine<'py>(
        py: Python<'py>,
        dataset: &Bound<'py, PyAny>,
        mirror: bool,
        speed: Option<f64>,
    ) -> PyResult<Bound<'py, PyAny>> {
        crate::python(py, "tac.bem", "from_capytaine", (dataset, mirror, speed))
    }

    /// The built-in supply vessel (Lpp 82.8 m, B 19.2 m, T 6.0 m, 6362 t, GM_T 2.144 m) from
    /// closed-form sectional expressions, at forward `speed` (m/s).
    #[staticmethod]
    #[pyo3(signature = (speed = 0.0))]
    fn supply_vessel(speed: f64) -> PyResult<Self> {
        ShipParticulars::supply_vessel()
            .standard_table(speed)
            .map(|t| Self { t })
            .map_err(err)
    }

    /// Reads a table: ShipX/VERES `.re1` (the table nearest `speed`), WAMIT `.4` (with its
    /// length scale `ulen`, m, required: given, or read from the `.gdf` of the same stem
    /// beside the `.4`) or this project's `.csv` layout.
    #[staticmethod]
    #[pyo3(signature = (path, ulen = None, speed = 0.0))]
    fn from_file(path: std::path::PathBuf, ulen: Option<f64>, speed: f64) -> PyResult<Self> {
        let read = |p: &std::path::Path| {
            let name = p.display().to_string();
            crate::read_text(p).map(|text| (name.clone(), text))
        };
        let (name, text) = read(&path)?;
        let ulen = match (ulen, gdf_beside(&path)) {
            (Some(u), _) => Some(u),
            (None, Some(gdf)) => {
                let (gdf_name, gdf_text) = read(&gdf)?;
                Some(gdf_ulen(&gdf_name, &gdf_text).map_err(err)?)
            }
            (None, None) => None,
        };
        let t = read_rao(&name, &text, ulen, speed).map_err(err)?;
        Ok(Self { t })
    }

    /// Rebuilds a table from frequencies (rad/s), headings (rad), the real and imaginary parts
    /// in the layout of `values` flattened, speed and description: the pickle's state.
    #[staticmethod]
    fn _from_state(
        omega: Vec<f64>,
        heading: Vec<f64>,
        re: Vec<f64>,
        im: Vec<f64>,
        speed: f64,
        description: String,
    ) -> PyResult<Self> {
        if re.len() != im.len() || !re.len().is_multiple_of(6) {
            return Err(err(
                "RaoTable state: re and im must have the same length, a multiple of 6",
            ));
        }
        let values = re
            .chunks(6)
            .zip(im.chunks(6))
            .map(|(r, i)| core::array::from_fn(|k| Complex64::new(r[k], i[k])))
            .collect();
        Table::new(omega, heading, values, speed, description)
            .map(|t| Self { t })
            .map_err(err)
    }

    /// Pickles as its axes, values, speed and description (exact).
    #[allow(clippy::type_complexity)]
    fn __reduce__<'py>(
        slf: &Bound<'py, Self>,
    ) -> PyResult<(
        Bound<'py, PyAny>,
        (Vec<f64>, Vec<f64>, Vec<f64>, Vec<f64>, f64, String),
    )> {
        let t = &slf.get().t;
        let (nh, nw) = (t.headings().len(), t.omega().len());
        let (mut re, mut im) = (
            Vec::with_capacity(6 * nh * nw),
            Vec::with_capacity(6 * nh * nw),
        );
        for h in 0..nh {
            for w in 0..nw {
                for c in t.at(h, w).unwrap_or_default() {
                    re.push(c.re);
                    im.push(c.im);
                }
            }
        }
        Ok((
            slf.get_type().getattr("_from_state")?,
            (
                t.omega().to_vec(),
                t.headings().to_vec(),
                re,
                im,
                t.speed,
                t.description.clone(),
            ),
        ))
    }

    fn __eq__(&self, other: &Bound<'_, PyAny>) -> bool {
        other.cast::<Self>().is_ok_and(|o| o.get().t == self.t)
    }

    /// Frequencies, rad/s.
    #[getter]
    fn omega<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        Array1::from(self.t.omega().to_vec()).into_pyarray(py)
    }

    /// Headings beta, degrees.
    #[getter]
    fn headings_deg<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        Array1::from_iter(self.t.headings().iter().map(|h| h.to_degrees())).into_pyarray(py)
    }

    /// Forward speed, m/s.
    #[getter]
    fn speed(&self) -> f64 {
        self.t.speed
    }

    /// Where the data came from and the reference point.
    #[getter]
    fn description(&self) -> String {
        self.t.description.clone()
    }

    /// The tabulated values, complex, shape (headings, frequencies, 6).
    #[getter]
    fn values<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray3<Complex64>> {
        let (nh, nw) = (self.t.headings().len(), self.t.omega().len());
        Array3::from_shape_fn((nh, nw, 6), |(h, w, k)| {
            self.t
                .at(h, w)
                .map_or(Complex64::new(f64::NAN, f64::NAN), |v| v[k])
        })
        .into_pyarray(py)
    }

    /// H(omega, beta) interpolated in Re/Im, complex (N, 6), for frequencies `omega_rad_s` (N,)
    /// at heading `beta_deg`. Beyond the table's frequencies by `rao_extrapolation`: `"hold"`
    /// its end values, `"zero"`, or `"refuse"` (`TacError`); those, and a heading inside a gap
    /// of the table (a span over twice its median spacing), are reported (`tac.TacWarning`).
    #[pyo3(signature = (omega_rad_s, beta_deg, rao_extrapolation = "hold"))]
    fn interpolate<'py>(
        &self,
        py: Python<'py>,
        omega_rad_s: &Bound<'py, PyAny>,
        beta_deg: f64,
        rao_extrapolation: &str,
    ) -> PyResult<Bound<'py, PyArray2<Complex64>>> {
        let policy = policy(rao_extrapolation)?;
        let w = array("omega_rad_s", omega_rad_s, &[None])?;
        let w = w.as_array();
        let beta = beta_deg.to_radians();
        let mut coverage = self.t.coverage(policy);
        for &x in w.iter() {
            coverage.query(x, beta, 1.0);
        }
        match coverage.finish() {
            Ok(Some(notice)) => {
                crate::warn(py, &notice.to_string().replace("wave variance", "queries"))?
            }
            Ok(None) => {}
            Err(notice) => return Err(err(notice.to_string().replace("wave variance", "queries"))),
        }
        let rows: Vec<[Complex64; 6]> = w
            .iter()
            .map(|&w| self.t.interpolate_with(w, beta, policy))
            .collect();
        Ok(Array2::from_shape_fn((rows.len(), 6), |(i, k)| rows[i][k]).into_pyarray(py))
    }

    /// The table in this project's CSV layout.
    fn to_csv(&self) -> String {
        rao_to_csv(&self.t)
    }

    fn __repr__(&self) -> String {
        format!(
            "RaoTable({} headings x {} frequencies x 6 DOFs, speed {} m/s: {})",
            self.t.headings().len(),
            self.t.omega().len(),
            self.t.speed,
            self.t.description
        )
    }
}

pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<RaoTable>()
}
