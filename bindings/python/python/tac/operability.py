"""Operability studies: in which sea states and headings can the TAC work, and for what share
of the time?

``tac.operability.run(...)`` screens every cell of a scatter diagram at every heading in the frequency
domain (microseconds a cell), then simulates the cells within the screen's band of trust of a
limit, and those whose criteria the screen cannot predict, with several seeds, searching each
column of the diagram by bisection over H_s. Locally it runs on all cores without the GIL;
given a ``dask.distributed.Client`` it spreads the simulations over the cluster, and gets the
same table for the same seeds.

To use an existing cluster::

    from dask.distributed import Client
    client = Client("tcp://scheduler-host:8786")   # or LocalCluster(n_workers=...)
    result = tac.operability.run(scenario, client=client)

Every worker needs the ``tac`` module installed and, if the scenario names files (an RAO
table, a recorded motion), those files at the same paths.

``tac.operability.run(...)``, the call of this module itself, is the former name of ``run``: it
still works, with a ``DeprecationWarning``.
"""

from __future__ import annotations

import json
import sys
import types
import warnings
from dataclasses import dataclass, field
from typing import Any, Callable, Optional, Sequence, Union

import numpy as np

from ._tac import (
    OperabilityStudy,
    ScatterDiagram,
    Scenario,
    TacWarning,
    __version__,
    simulate_probe_json,
)
from .labels import _CONVENTIONS

DEFAULT_CRITERIA = ("e_c_max<=0.05", "exit_probability<=0.05")

_SOURCES = ("screen", "simulated", "inferred")


@dataclass(frozen=True)
class Operability:
    """The result of a study: ``table`` is the JSON of the Rust ``Operability`` (cells,
    limits, percentages, the scenario's TOML); the properties and
    ``to_xarray``/``to_dataframe`` label it."""

    table: dict[str, Any] = field(repr=False)

    def __post_init__(self) -> None:
        notices = zip(self.table.get("headings_deg", []), self.table.get("rao_notices", []))
        for heading, notice in notices:
            if notice is not None:
                warnings.warn(f"relative heading {heading:g} deg: {_notice_text(notice)}",
                              TacWarning, stacklevel=3)

    def __repr__(self) -> str:
        return (f"Operability({self.table['scenario']!r} at {self.table['site']!r}: "
                f"{len(self.table['headings_deg'])} headings x {len(self.table['hs'])} H_s x "
                f"{len(self.table['period'])} {self.period_kind} bins, {self.runs} runs)")

    @property
    def relative_headings_deg(self) -> np.ndarray:
        """Wave directions relative to the vessel, degrees (180 head seas)."""
        return np.asarray(self.table["headings_deg"], dtype=float)

    @property
    def headings_deg(self) -> np.ndarray:
        """Former name of ``relative_headings_deg`` (deprecated)."""
        warnings.warn("Operability.headings_deg is deprecated: use relative_headings_deg",
                      DeprecationWarning, stacklevel=2)
        return self.relative_headings_deg

    @property
    def hs(self) -> np.ndarray:
        """H_s bin centres, m."""
        return np.asarray(self.table["hs"], dtype=float)

    @property
    def period(self) -> np.ndarray:
        """Period bin centres, s (see ``period_kind``)."""
        return np.asarray(self.table["period"], dtype=float)

    @property
    def period_kind(self) -> str:
        """``"tp_s"`` or ``"tz_s"``."""
        return str(self.table["period_kind"])

    @property
    def criteria(self) -> list[str]:
        """The criteria, ``quantity<=limit``."""
        return [_criterion(c["quantity"], c["limit"]) for c in self.table["criteria"]]

    @property
    def percent_operable(self) -> np.ndarray:
        """Per heading, % of the time operable (probability-weighted)."""
        return np.asarray(self.table["percent_operable"], dtype=float)

    @property
    def runs(self) -> int:
        """Time-domain runs made."""
        return int(self.table["runs"])

    @property
    def scenario(self) -> Scenario:
        """The study's base scenario, rebuilt from the TOML the result carries."""
        return Scenario.from_toml(self.table["scenario_toml"])

    def _shape(self) -> tuple[int, int, int]:
        return (len(self.table["headings_deg"]), len(self.table["hs"]), len(self.table["period"]))

    def operable(self) -> np.ndarray:
        """Boolean array (heading, hs, period)."""
        return np.array([c["operable"] for c in self.table["cells"]], dtype=bool).reshape(
            self._shape()
        )

    def limit_hs(self) -> np.ndarray:
        """Largest operable H_s bin per (heading, period), NaN where not even the first."""
        return _floats(self.table["limit_hs"]).reshape(self._shape()[0], self._shape()[2])

    def to_xarray(self) -> Any:
        """An ``xarray.Dataset`` over (relative_heading_deg, hs, tp_s or tz_s): every figure the
        JSON and ``cells.csv`` have (verdict, how it was reached, the governing criterion, the
        screen's e_s and figures, the simulations' mean, min and max), per column the limiting
        H_s and the screen's, per heading the time operable and any RAO notice; CF ``units``
        that pint parses on every numeric variable; verdicts as booleans and categories as
        strings; the base scenario's full TOML in ``attrs["scenario_toml"]``
        (``tac.Scenario.from_dataset(ds)`` rebuilds it). Writes to netCDF and reads back
        identical."""
        import xarray as xr

        nk, nh, np_ = self._shape()
        cells = self.table["cells"]
        kind = self.period_kind
        dims = ("relative_heading_deg", "hs", kind)
        column = ("relative_heading_deg", kind)

        def per_cell(values: Any, dtype: Any = float) -> np.ndarray:
            return np.asarray(values, dtype=dtype).reshape(nk, nh, np_)

        coords = {
            "relative_heading_deg": ("relative_heading_deg", self.relative_headings_deg,
                                     {"units": "degree", "long_name":
                                      "wave direction relative to the vessel (180 head seas)"}),
            "hs": ("hs", self.hs, {"units": "m", "long_name": "significant wave height"}),
            kind: (kind, self.period, {"units": "s", "long_name": "peak period"
                                       if kind == "tp_s" else "zero-crossing period"}),
        }
        names = [c["quantity"] for c in self.table["criteria"]]
        data: dict[str, Any] = {
            "operable": (dims, per_cell([c["operable"] for c in cells], bool),
                         {"long_name": "all criteria met"}),
            "source": (dims, per_cell([c["source"] for c in cells], str),
                       {"long_name": "how the verdict was reached: " + ", ".join(_SOURCES)}),
            "governing": (dims, per_cell(["" if c["governing"] is None else names[c["governing"]]
                                          for c in cells], str),
                          {"long_name": "criterion nearest (or furthest over) its limit"}),
            "stopped_early": (dims, per_cell([c["stopped_early"] for c in cells], bool),
                              {"long_name": "a run stopped once the cell was certain to fail "
                               "(its figures cover the ticks run)"}),
            "seeds_run": (dims, per_cell([c["seeds_run"] for c in cells], int),
                          {"units": "1", "long_name": "seeds simulated (0: not simulated; "
                           "fewer when the first stopped early and failed the cell)"}),
            "e_s_rms_screen": (dims, per_cell([c["screen_e_s_rms"] for c in cells]),
                               {"units": "m", "long_name": "RMS of the uncompensated error e_s "
                                "(eq. 61), frequency-domain screen"}),
            "spectrum_tp_s": (dims, per_cell(self.table["tp"]),
                            {"units": "s", "long_name": "peak period of the spectrum"}),
            "probability": (("hs", kind), np.asarray(self.table["probability"]).reshape(nh, np_),
                            {"units": "1", "long_name": "probability of the sea state"}),
            "percent_operable": (("relative_heading_deg",), self.percent_operable,
                                 {"units": "percent", "long_name": "time operable"}),
            "rao_notice": (("relative_heading_deg",),
                           np.asarray([_notice_text(n) for n in self.table["rao_notices"]], str),
                           {"long_name": "where the screen used the RAO table beyond its data "
                            "(empty: nowhere)"}),
            "limit_hs": (column, self.limit_hs(),
                         {"units": "m", "long_name": "largest operable H_s bin"}),
            "screen_limit_hs": (column, _floats(self.table["screen_limit_hs"]).reshape(nk, np_),
                                {"units": "m", "long_name": "limiting H_s of the screen, "
                                 "clipped to the last bin (NaN: no criterion screened)"}),
            "screen_limit_beyond": (column, np.asarray(self.table["screen_limit_beyond"],
                                                       dtype=bool).reshape(nk, np_),
                                    {"long_name": "the screen's limit lies beyond the last "
                                     "H_s bin (screen_limit_hs is then a lower bound)"}),
        }
        for n, c in enumerate(self.table["criteria"]):
            q, unit = c["quantity"], self.table["units"][n]
            data[f"{q}_screen"] = (dims, per_cell(_floats(x["screen"][n] for x in cells)),
                                   {"units": unit, "long_name": f"{q}, frequency-domain screen"})
            for stat in ("mean", "min", "max"):
                v = _floats(None if x["simulated"] is None else x["simulated"][n][stat]
                            for x in cells)
                data[f"{q}_{stat}"] = (dims, per_cell(v), {
                    "units": unit, "long_name": f"{q}, {stat} over the seeds' simulations"})
        attrs = {
            "title": f"tac operability of {self.table['scenario']} at {self.table['site']}",
            "Conventions": _CONVENTIONS,
            "source": f"tac {__version__}",
            "tac_version": __version__,
            "scenario_name": self.table["scenario"],
            "scenario_toml": self.table["scenario_toml"],
            "site": self.table["site"],
            "criteria": ", ".join(self.criteria),
            "seeds": " ".join(str(s) for s in self.table["seeds"]),
            "band": self.table["band"],
            "operation_duration_s": self.table["duration"],
            "runs": self.runs,
            "runs_stopped_early": self.table["runs_stopped_early"],
            "simulated_seconds": self.table["simulated_seconds"],
            "search_rate_hz": self.table["search_rate_hz"],
            "rao_extrapolation": self.scenario.to_dict()["vessel"]["rao_extrapolation"],
        }
        return xr.Dataset(data, coords=coords, attrs=attrs)

    def to_dataframe(self) -> Any:
        """One row per cell (relative heading, H_s, period) with that cell's figures: verdict
        (bool), source and governing criterion (strings), the screen's and the simulations'
        figures. What is per heading (``percent_operable``, ``rao_notice``) or per column
        (the limits) is in ``headings_dataframe()`` and ``limits_dataframe()``, not repeated
        on every row. ``attrs`` hold the dataset's (the scenario's TOML among them); the frame
        writes to Parquet and back."""
        return self._frame(lambda v: v.dims == ("relative_heading_deg", "hs", self.period_kind))

    def limits_dataframe(self) -> Any:
        """One row per (relative heading, period): the limiting H_s, simulated and screened."""
        return self._frame(lambda v: v.dims == ("relative_heading_deg", self.period_kind))

    def headings_dataframe(self) -> Any:
        """One row per relative heading: the time operable and any RAO notice."""
        return self._frame(lambda v: v.dims == ("relative_heading_deg",))

    def _frame(self, keep: Callable[[Any], bool]) -> Any:
        ds = self.to_xarray()
        names = [n for n, v in ds.data_vars.items() if keep(v)]
        df = ds[names].to_dataframe().reset_index()
        for n in names:
            if ds[n].dtype.kind == "U":
                df[n] = df[n].astype(object)
        df.attrs.update({k: (v.tolist() if isinstance(v, np.ndarray) else v)
                         for k, v in ds.attrs.items()})
        df.attrs["units"] = {n: ds[n].attrs["units"] for n in [*ds.coords, *names]
                             if "units" in ds[n].attrs}
        return df


def _floats(values: Any) -> np.ndarray:
    """Numbers with None (JSON null) as NaN."""
    return np.asarray([np.nan if v is None else v for v in values], dtype=float)


def _notice_text(notice: Optional[dict[str, Any]]) -> str:
    """A RAO notice (the JSON of tac-sea's ``RaoNotice``) as the one line Rust prints."""
    return "" if notice is None else OperabilityStudy._notice_text(json.dumps(notice))


def _criterion(quantity: str, limit: float) -> str:
    """``quantity<=limit``, or ``min_margin>=limit`` (the one lower bound)."""
    return f"{quantity}{'>=' if quantity == 'min_margin' else '<='}{limit}"


def _as_criteria(criteria: Union[Sequence[str], dict[str, float]]) -> list[str]:
    if isinstance(criteria, dict):
        return [_criterion(k, v) for k, v in criteria.items()]
    return [str(c) for c in criteria]


def run(
    scenario: Optional[Scenario] = None,
    scatter: Optional[ScatterDiagram] = None,
    relative_headings_deg: Sequence[float] = tuple(range(0, 360, 30)),
    criteria: Union[Sequence[str], dict[str, float]] = DEFAULT_CRITERIA,
    seeds: Sequence[int] = (1, 2, 3),
    band: float = 0.25,
    client: Any = None,
    threads: Optional[int] = None,
    progress: Optional[Callable[[int, int], None]] = None,
    *,
    exhaustive: bool = False,
    search_rate_hz: Optional[float] = None,
    headings_deg: Optional[Sequence[float]] = None,
) -> Operability:
    """The operability of ``scenario`` (default the paper's) at the site ``scatter`` (default
    the DNV North Atlantic joint model) over ``relative_headings_deg``, the waves' directions
    relative to the vessel (180 head seas; not the sea's own ``heading_deg`` in {n}, which
    ``tac.sweep`` takes), judged by ``criteria`` (``"quantity<=limit"`` strings,
    ``"min_margin>=limit"``, or a ``{quantity: limit}`` dict), simulated with ``seeds`` near
    the limits.

    ``client``: a ``dask.distributed.Client``: the simulations of each round of the search go
    to its workers; None runs everything here on ``threads`` cores (default all) without the
    GIL; on a cluster each run is submitted as soon as the search needs it and
    ``progress(finished, submitted)`` is called as each comes back. A run stops as soon as its
    cell is certain to fail (a criterion's lower bound from the run so far is over its limit:
    the verdicts are those of full runs, the failed cells' figures those of the ticks run);
    ``exhaustive=True`` runs every one to its end, at the scenario's control rate.
    ``search_rate_hz``: the control rate of the search's runs (None: the scenario's); a run's
    work is proportional to it, so a lower rate whose verdicts hold (the paper's TAC and the
    crane in the loop at 250 Hz against 1 kHz: the same North Atlantic table) answers that much
    sooner; check a new scenario once against ``exhaustive=True``. ``headings_deg``
    is the former name of ``relative_headings_deg`` (deprecated).

    Where the screen uses the scenario's RAO table beyond its data, the result says so
    (``rao_notice`` per heading) and a ``tac.TacWarning`` is issued; ``vessel.rao_extrapolation
    = "refuse"`` in the scenario makes it an error instead.
    """
    if headings_deg is not None:
        warnings.warn("run(headings_deg=...) is deprecated: the argument is "
                      "relative_headings_deg", DeprecationWarning, stacklevel=2)
        relative_headings_deg = headings_deg
    study = OperabilityStudy(
        scenario if scenario is not None else Scenario.paper(),
        scatter if scatter is not None else ScatterDiagram.dnv_north_atlantic(),
        [float(h) for h in relative_headings_deg],
        _as_criteria(criteria),
        [int(s) for s in seeds],
        float(band),
        exhaustive,
        None if search_rate_hz is None else float(search_rate_hz),
    )
    if client is None:
        return Operability(json.loads(study.run_json(threads)))
    study.screen()
    _search_on(client, study, progress)
    return Operability(json.loads(study.result_json()))


def _search_on(client: Any, study: OperabilityStudy,
               progress: Optional[Callable[[int, int], None]]) -> None:
    """The study's search on a Dask cluster, submitting each run as soon as the search knows
    it needs it: the seeds of a cell sent out together are recorded together (in the study's
    seed order, as the local run records them, so the table is the same to the last bit) the
    moment the last of them comes back, and what that column needs next (the cell's other
    seeds after its first, or the next cell) goes out at once, while the other columns' runs
    are still going (no rounds to wait out)."""
    from dask.distributed import as_completed

    waiting: dict[int, list[int]] = {}  # per cell, the seeds out and not yet recorded
    results: dict[int, dict[int, str]] = {}
    submitted: dict[Any, tuple[int, int]] = {}
    queued: set[tuple[int, int]] = set()
    finished = 0
    flow: Any = as_completed()  # type: ignore[no-untyped-call]

    def submit_pending() -> None:
        for cell, seed in study.pending():
            if (cell, seed) in queued:
                continue
            queued.add((cell, seed))
            waiting.setdefault(cell, []).append(seed)
            future = client.submit(simulate_probe_json, *study.probe_args(cell, seed),
                                   pure=False)
            submitted[future] = (cell, seed)
            flow.add(future)

    submit_pending()
    try:
        for future in flow:
            cell, seed = submitted.pop(future)
            results.setdefault(cell, {})[seed] = future.result()
            finished += 1
            if progress is not None:
                progress(finished, len(queued))
            order = waiting[cell]
            if all(s in results[cell] for s in order):
                study.record([(cell, s) for s in order], [results[cell].pop(s) for s in order])
                del waiting[cell]
                submit_pending()
    finally:
        client.cancel(list(submitted))


class _CallableModule(types.ModuleType):
    """This module, callable as ``run`` was before it had a name of its own."""

    def __call__(self, *args: Any, **kwargs: Any) -> Operability:
        warnings.warn(
            "tac.operability.run(...) is deprecated: call tac.operability.run(...)",
            DeprecationWarning,
            stacklevel=2,
        )
        return run(*args, **kwargs)


sys.modules[__name__].__class__ = _CallableModule
