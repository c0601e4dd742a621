"""RAO tables from a boundary-element solver's dataset: ``RaoTable.from_capytaine``.

Capytaine (https://capytaine.org, Ancellin & Dias 2019) writes its results as an
``xarray.Dataset`` over ``omega`` (with ``period``, ``wavenumber`` ... as further coordinates),
``wave_direction`` (rad, the direction the waves travel, from +x towards +y) and
``radiating_dof``/``influenced_dof``, complex values for the e^{-i omega t} time factor, in
body axes x forward, y port, z up about each body's ``rotation_center``. Saved to netCDF, the
complex variables are split over a ``complex`` dimension (``re``, ``im``). This module reads
either, takes the ``RAO`` variable or solves the RAOs from the hydrodynamic coefficients with
Capytaine's own ``post_pro.rao`` (or, where Capytaine is not installed, the same linear solve
here), and hands them to ``RaoTable.from_arrays`` with ``convention="capytaine"``. It needs
xarray, not Capytaine.
"""

from __future__ import annotations

import os
from typing import TYPE_CHECKING, Optional, Union

import numpy as np

from ._tac import RaoTable, TacError

if TYPE_CHECKING:
    import xarray as xr

#: The rigid-body DOFs in tac's order, as Capytaine's ``rigid_body_dofs`` names them.
_DOFS = ("surge", "sway", "heave", "roll", "pitch", "yaw")

#: Dimensions a Capytaine dataset may index its frequencies by (``omega`` is always a
#: coordinate along it).
_FREQUENCY_DIMS = ("omega", "freq", "period", "wavenumber", "wavelength")


def _merge_complex(ds: "xr.Dataset") -> "xr.Dataset":
    """Variables split over a ``complex`` dimension (re, im) made complex again."""
    if "complex" not in ds.dims:
        return ds
    out = ds.copy()
    for name, var in ds.data_vars.items():
        if "complex" in var.dims:
            out[name] = var.sel(complex="re") + 1j * var.sel(complex="im")
    return out.drop_dims("complex")


def _select_speed(ds: "xr.Dataset", speed: Optional[float], where: str) -> tuple["xr.Dataset", float]:
    if "forward_speed" not in ds.coords:
        if speed not in (None, 0.0):
            raise TacError(f"{where}: speed = {speed} m/s, but the dataset has no forward_speed")
        return ds, 0.0
    speeds = np.atleast_1d(ds["forward_speed"].values).astype(float)
    if speed is None:
        if speeds.size > 1:
            raise TacError(f"{where}: forward_speed has {speeds.size} values {speeds.tolist()} m/s;"
                           " choose one with speed=")
        speed = float(speeds[0])
    elif not np.any(np.isclose(speeds, speed)):
        raise TacError(f"{where}: speed = {speed} m/s is not among forward_speed {speeds.tolist()}")
    if "forward_speed" in ds.dims:
        ds = ds.sel(forward_speed=speed, method="nearest")
    return ds, float(speed)


def _solve_rao(ds: "xr.Dataset", where: str) -> "xr.DataArray":
    """The RAOs X from (-omega^2 (M + A) - i omega B + C) X = F_exc: Capytaine's
    ``post_pro.rao`` when Capytaine is installed, else ``_solve_rao_here``."""
    _check_coefficients(ds, where)
    if "excitation_force" not in ds:
        ds = ds.assign(excitation_force=ds["diffraction_force"] + ds["Froude_Krylov_force"])
    try:
        from capytaine.post_pro import rao  # type: ignore[import-untyped, unused-ignore]
    except ImportError:
        return _solve_rao_here(ds)
    solved: "xr.DataArray" = rao(ds)
    return solved


def _check_coefficients(ds: "xr.Dataset", where: str) -> None:
    need = ["added_mass", "radiation_damping", "inertia_matrix", "hydrostatic_stiffness"]
    missing = [n for n in need if n not in ds]
    if "excitation_force" not in ds and not {"diffraction_force", "Froude_Krylov_force"} <= set(ds):
        missing.append("excitation_force (or diffraction_force and Froude_Krylov_force)")
    if missing:
        raise TacError(f"{where}: no RAO variable, and cannot solve for one without "
                       f"{', '.join(missing)} (add inertia_matrix and hydrostatic_stiffness "
                       "to the dataset as Capytaine's post_pro.rao requires)")


def _solve_rao_here(ds: "xr.Dataset") -> "xr.DataArray":
    """Capytaine's solve without Capytaine: its impedance in the e^{-i omega t} convention
    (``capytaine.post_pro.impedance.rao_transfer_function``) against the excitation force."""
    import xarray as xr

    omega = ds.coords["encounter_omega"] if "encounter_omega" in ds.coords else ds.coords["omega"]
    fex = ds["excitation_force"]
    h = (-omega**2 * (ds["inertia_matrix"] + ds["added_mass"])
         - 1j * omega * ds["radiation_damping"] + ds["hydrostatic_stiffness"])
    h, fex = xr.broadcast(h, fex, exclude=["radiating_dof", "influenced_dof"])
    h = h.transpose(..., "influenced_dof", "radiating_dof")
    fex = fex.transpose(..., "influenced_dof")
    x = np.linalg.solve(h.values, fex.values[..., np.newaxis])[..., 0]
    dims = [d for d in h.dims if d != "influenced_dof"]
    coords = {c: h.coords[c] for c in h.coords if "influenced_dof" not in h.coords[c].dims}
    return xr.DataArray(x, dims=dims, coords=coords)


def from_capytaine(dataset: Union["xr.Dataset", str, "os.PathLike[str]"], mirror: bool = False,
                   speed: Optional[float] = None) -> RaoTable:
    """``RaoTable.from_capytaine``: see there."""
    import xarray as xr

    if isinstance(dataset, (str, os.PathLike)):
        where = os.fspath(dataset)
        try:
            with xr.open_dataset(where) as opened:
                ds = opened.load()
        except (OSError, ValueError) as e:
            raise TacError(f"{where}: not a readable netCDF dataset ({e})") from e
    elif isinstance(dataset, xr.Dataset):
        where, ds = "Capytaine dataset", dataset
    else:
        raise TypeError(f"dataset: expected an xarray.Dataset or a path, got {type(dataset).__name__}")
    ds = _merge_complex(ds)
    ds, speed = _select_speed(ds, speed, where)
    rao = ds["RAO"] if "RAO" in ds else _solve_rao(ds, where)
    freq = next((d for d in _FREQUENCY_DIMS if d in rao.dims), None)
    for dim, what in ((freq, "a frequency dimension (omega, freq, period, ...)"),
                      ("wave_direction" if "wave_direction" in rao.dims else None, "wave_direction"),
                      ("radiating_dof" if "radiating_dof" in rao.dims else None, "radiating_dof")):
        if dim is None:
            raise TacError(f"{where}: the RAOs have dimensions {list(rao.dims)}; {what} is missing")
    extra = [d for d in rao.dims if d not in (freq, "wave_direction", "radiating_dof")]
    for d in extra:
        if rao.sizes[d] != 1:
            raise TacError(f"{where}: the RAOs vary over `{d}` ({rao.sizes[d]} values); "
                           f"select one (dataset.sel({d}=...)) first")
    rao = rao.squeeze(extra, drop=True)
    names = {str(n).lower(): n for n in rao["radiating_dof"].values}
    missing = [d for d in _DOFS if d not in names]
    if missing:
        raise TacError(f"{where}: radiating_dof {list(names)} lacks {missing}; tac needs the six "
                       "rigid-body DOFs of capytaine.rigid_body_dofs()")
    rao = rao.sel(radiating_dof=[names[d] for d in _DOFS])
    omega = np.asarray(rao["omega"].values if "omega" in rao.coords else rao[freq].values, float)
    order = np.argsort(omega)
    values = rao.transpose("wave_direction", freq, "radiating_dof").values[:, order, :]
    centre = ""
    if "rotation_center" in ds:
        centre = f", about the rotation centre {np.asarray(ds['rotation_center'].values).tolist()} m"
    elif "rotation_center" in ds.attrs:
        centre = f", about the rotation centre {ds.attrs['rotation_center']} m"
    version = ds.attrs.get("capytaine_version", "?")
    description = (f"Capytaine {version} ({where}): x forward, y port, z up converted to tac's "
                   f"axes{centre}")
    return RaoTable.from_arrays(
        omega[order], np.asarray(rao["wave_direction"].values, float), values,
        convention="capytaine", mirror=mirror, speed=speed, description=description,
    )
