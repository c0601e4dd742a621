"""Labelled results: a run's series as an ``xarray.Dataset`` or a ``pandas.DataFrame``, a
sweep's metrics as a Dataset over its parameters, with CF-style ``units`` and ``long_name``
on every variable.

Everything here is made from the one description of the series (``tac_sim::SERIES``: name,
symbol, frame, components, units) and of the metrics' units (``tac.metric_units()``), so the
CSV files, the figures and these tables name things alike. xarray and pandas are imported
when used (``pip install tac[operability]`` brings both).
"""

from __future__ import annotations

import json
from typing import TYPE_CHECKING, Any, Mapping, Optional, Sequence

import numpy as np

from ._tac import (
    SimResult,
    __version__,
    metric_unit,
    series_quantities,
    fault_bits,
    mode_names,
)

if TYPE_CHECKING:
    import pandas as pd
    import xarray as xr

#: The crane joints (the `crane_joint` labels of the per-joint metrics).
_CRANE_JOINTS = ("slew", "luff", "jib")

#: What each label dimension counts.
_DIM_NAMES = {
    "axis_n": "axis of the Earth frame {n} (x north, y east, z down)",
    "axis_t": "axis of the TAC base frame {t}",
    "euler_zyx": "Euler angle (zyx convention)",
    "joint": "TAC joint",
    "crane_joint": "crane joint",
}

_CONVENTIONS = "CF-1.10"


def _long_name(q: Mapping[str, Any]) -> str:
    return f"{q['symbol']}: {q['description']}"


def _attrs(result: SimResult) -> dict[str, Any]:
    m = result.metrics
    return {
        "title": f"tac run {m['name']}: H_s {m['hs']:g} m, T_p {m['tp']:g} s, "
        f"heading {m['relative_heading_deg']:g} deg, seed {m['seed']}",
        "Conventions": _CONVENTIONS,
        "source": f"tac {__version__}",
        "tac_version": __version__,
        "scenario_name": m["name"],
        "scenario_toml": result.scenario.to_toml(),
        "settle_s": result.settle,
        "metrics_json": json.dumps(m),
        "hs_m": m["hs"],
        "tp_s": m["tp"],
        "relative_heading_deg": m["relative_heading_deg"],
        "seed": m["seed"],
    }


def sim_to_xarray(result: SimResult) -> "xr.Dataset":
    """``SimResult.to_xarray()``: see there. Modes are their names (strings, one of
    ``flag_meanings``); fault bits an int32 with ``flag_masks``; saturated and in_metrics 0/1
    flags; every variable writes to netCDF-3 or -4 and reads back unchanged."""
    import xarray as xr

    series = result.series
    t = np.asarray(series["t"], dtype=float)
    data: dict[str, Any] = {}
    coords: dict[str, Any] = {
        "time": ("time", t, {"units": "s", "long_name": "time since the start of the run",
                             "axis": "T"}),
    }
    for q in series_quantities():
        name, kind, values = q["name"], q["kind"], series[q["name"]]
        if name == "t":
            continue
        if q["parts"]:
            # A column whose components mix units (eta) is labelled part by part.
            for p in q["parts"]:
                dim = p["dim"]
                data[p["name"]] = (("time", dim), np.asarray(values)[:, p["start"]:p["end"]],
                                   {"units": p["unit"],
                                    "long_name": f"{name}: {p['description']}"})
                coords[dim] = (dim, list(p["components"]), {"long_name": _DIM_NAMES[dim]})
        elif kind == "vec3":
            dim = q["dim"]
            coords[dim] = (dim, list(q["components"]), {"long_name": _DIM_NAMES[dim]})
            data[name] = (("time", dim), np.asarray(values),
                          {"units": q["units"][0], "long_name": _long_name(q)})
        elif kind == "scalar":
            data[name] = ("time", np.asarray(values),
                          {"units": q["units"][0], "long_name": _long_name(q)})
        elif kind == "mode":
            data[name] = ("time", np.asarray(list(values), dtype=str), {
                "long_name": _long_name(q) + ": " + ", ".join(mode_names()),
            })
        elif kind == "bits":
            bits = fault_bits()
            data[name] = ("time", np.asarray(values, dtype=np.int32), {
                "long_name": _long_name(q) + " (0: none)",
                "flag_masks": np.array([b for _, b in bits], dtype=np.int32),
                "flag_meanings": " ".join(n for n, _ in bits),
            })
        elif kind == "flag":
            data[name] = ("time", np.asarray(values, dtype=np.int8), {
                "long_name": _long_name(q),
                "flag_values": np.array([0, 1], dtype=np.int8),
                "flag_meanings": "no yes",
            })
    data["in_metrics"] = ("time", (t >= result.settle).astype(np.int8), {
        "long_name": "sample counted in the metrics (t >= settle)",
        "flag_values": np.array([0, 1], dtype=np.int8),
        "flag_meanings": "settling evaluated",
    })
    for var in data.values():
        if var[1].dtype.kind != "U":
            var[2].setdefault("units", "1")
    return xr.Dataset(data, coords=coords, attrs=_attrs(result))


def sim_to_pandas(result: SimResult) -> "pd.DataFrame":
    """``SimResult.to_pandas()``: see there."""
    import pandas as pd

    series = result.series
    columns: dict[str, Any] = {}
    units: dict[str, str] = {}
    for q in series_quantities():
        name, kind, values = q["name"], q["kind"], series[q["name"]]
        if name == "t":
            continue
        if kind in ("vec3", "vec6"):
            arr = np.asarray(values)
            for i, (col, comp) in enumerate(zip(q["columns"], q["components"])):
                columns[col] = arr[:, i]
                units[col] = q["units"][i] if len(q["units"]) > 1 else q["units"][0]
        elif kind == "mode":
            # Strings, not a Categorical: they go through to_xarray, netCDF and Parquet as
            # they are.
            columns[name] = np.asarray(list(values), dtype=object)
        elif kind == "flag":
            columns[name] = np.asarray(values, dtype=bool)
        else:
            columns[q["columns"][0]] = np.asarray(values)
            units[q["columns"][0]] = q["units"][0] if q["units"] else ""
    index = pd.Index(np.asarray(series["t"], dtype=float), name="t_s")
    df = pd.DataFrame(columns, index=index)
    df.attrs.update(_attrs(result))
    df.attrs["units"] = units
    return df


def flat_metrics(metrics: Mapping[str, Any], prefix: str = "") -> dict[str, Any]:
    """A metrics dict with nested fields as dotted keys (``e_c.norm.rms``); lists (the crane's
    per-joint figures) stay lists."""
    out: dict[str, Any] = {}
    for k, v in metrics.items():
        key = f"{prefix}{k}"
        if isinstance(v, Mapping):
            out.update(flat_metrics(v, f"{key}."))
        else:
            out[key] = v
    return out


_SWEEP_DIMS = (
    ("relative_heading_deg", "degree", "wave direction relative to the vessel (180 head seas)"),
    ("tp", "s", "peak period"),
    ("hs", "m", "significant wave height"),
    ("seed", "1", "wave seed"),
)


def sweep_to_xarray(runs: Sequence[Mapping[str, Any]],
                    scenario: Optional[Any] = None) -> "xr.Dataset":
    """The metrics dicts of ``tac.sweep`` (or ``saturation_onset``'s ``runs``) as a Dataset over
    (relative_heading_deg, tp, hs, seed): one variable per metric (dotted keys joined by
    underscores: ``e_c_norm_rms``), ``units`` and ``long_name`` on each, the crane's per-joint figures over ``crane_joint``; combinations not run are NaN.
    ``scenario`` (a ``tac.Scenario``), if given, goes into the attributes as TOML. Runs that
    used their RAO table beyond its data say so in ``rao_notice`` (a string; empty where
    none)."""
    import pandas as pd
    import xarray as xr

    from .operability import _notice_text

    if not runs:
        raise ValueError("runs: an empty list; give the metrics dicts of at least one run")
    notices = [_notice_text(r.get("rao_notice")) for r in runs]
    flat = [flat_metrics({k: v for k, v in r.items() if k != "rao_notice"}) for r in runs]
    dims = [d for d, _, _ in _SWEEP_DIMS]
    index = pd.MultiIndex.from_tuples([tuple(r[d] for d in dims) for r in flat], names=dims)
    if index.has_duplicates:
        raise ValueError("runs: two runs share heading, period, H_s and seed")
    ds = xr.Dataset()
    for key in flat[0]:
        if key in dims or key == "name":
            continue
        unit, description = metric_unit(key)
        if isinstance(flat[0][key], list):
            arr = np.array([r[key] for r in flat], dtype=float)
            parts = [xr.DataArray.from_series(pd.Series(arr[:, j], index=index))
                     for j in range(len(_CRANE_JOINTS))]
            da = xr.concat(parts, dim="crane_joint").assign_coords(crane_joint=(
                "crane_joint", np.array(_CRANE_JOINTS, dtype=object),
                {"long_name": _DIM_NAMES["crane_joint"]}))
        else:
            da = xr.DataArray.from_series(pd.Series([float(r[key]) for r in flat], index=index))
        ds[key.replace(".", "_")] = da.assign_attrs(units=unit, long_name=description)
    ds["rao_notice"] = xr.DataArray.from_series(pd.Series(notices, index=index)).fillna("") \
        .astype(str).assign_attrs(long_name="where the run used its RAO table beyond its data "
                                            "(empty: nowhere)")
    for d, unit, long_name in _SWEEP_DIMS:
        ds[d].attrs.update({"units": unit, "long_name": long_name})
    ds.attrs.update({
        "title": f"tac sweep of {flat[0]['name']}: {len(flat)} runs",
        "Conventions": _CONVENTIONS,
        "source": f"tac {__version__}",
        "tac_version": __version__,
        "scenario_name": flat[0]["name"],
    })
    if scenario is not None:
        ds.attrs["scenario_toml"] = scenario.to_toml()
    return ds
