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
    simulate_metrics_json,
)

DEFAULT_CRITERIA = ("e_c_max<=0.05", "exit_probability<=0.05")

_SOURCES = ("screen", "simulated", "inferred")


@dataclass(frozen=True)
class Operability:
    """The result of a study: ``table`` is the JSON of the Rust ``Operability`` (cells,
    limits, percentages); the properties and ``to_xarray``/``to_dataframe`` label it."""

    table: dict[str, Any] = field(repr=False)

    @property
    def headings_deg(self) -> np.ndarray:
        """Relative wave headings, degrees (180 head seas)."""
        return np.asarray(self.table["headings_deg"], dtype=float)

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

    def _shape(self) -> tuple[int, int, int]:
        return (len(self.table["headings_deg"]), len(self.table["hs"]), len(self.table["period"]))

    def operable(self) -> np.ndarray:
        """Boolean array (heading, hs, period)."""
        return np.array([c["operable"] for c in self.table["cells"]], dtype=bool).reshape(
            self._shape()
        )

    def limit_hs(self) -> np.ndarray:
        """Largest operable H_s bin per (heading, period), NaN where not even the first."""
        v = [np.nan if x is None else x for x in self.table["limit_hs"]]
        return np.asarray(v, dtype=float).reshape(self._shape()[0], self._shape()[2])

    def to_xarray(self) -> Any:
        """An ``xarray.Dataset`` over (heading_deg, hs, period) with CF-style ``units`` and
        ``long_name``; the verdict source as flag values; the study in the attributes."""
        import xarray as xr

        nk, nh, np_ = self._shape()
        cells = self.table["cells"]
        dims = ("heading_deg", "hs", self.period_kind)
        coords = {
            "heading_deg": ("heading_deg", self.headings_deg, {"units": "degree",
                            "long_name": "wave direction relative to the vessel (180 head seas)"}),
            "hs": ("hs", self.hs, {"units": "m", "long_name": "significant wave height"}),
            self.period_kind: (self.period_kind, self.period, {"units": "s",
                               "long_name": "peak period" if self.period_kind == "tp_s"
                               else "zero-crossing period"}),
        }
        data = {
            "operable": (dims, self.operable().astype(np.int8),
                         {"long_name": "all criteria met", "flag_values": np.array([0, 1], dtype=np.int8),
                          "flag_meanings": "no yes"}),
            "source": (dims, np.array([_SOURCES.index(c["source"]) for c in cells],
                                      dtype=np.int8).reshape(nk, nh, np_),
                       {"long_name": "how the verdict was reached",
                        "flag_values": np.array([0, 1, 2], dtype=np.int8),
                        "flag_meanings": " ".join(_SOURCES)}),
            "tp": (dims, np.asarray(self.table["tp"]).reshape(nk, nh, np_),
                   {"units": "s", "long_name": "peak period of the spectrum"}),
            "probability": (("hs", self.period_kind),
                            np.asarray(self.table["probability"]).reshape(nh, np_),
                            {"units": "1", "long_name": "probability of the sea state"}),
            "percent_operable": (("heading_deg",), self.percent_operable,
                                 {"units": "percent", "long_name": "time operable"}),
            "limit_hs": (("heading_deg", self.period_kind), self.limit_hs(),
                         {"units": "m", "long_name": "largest operable H_s bin"}),
            "screen_limit_hs": (("heading_deg", self.period_kind),
                                np.asarray(self.table["screen_limit_hs"], dtype=float)
                                .reshape(nk, np_),
                                {"units": "m", "long_name": "limiting H_s of the screen"}),
        }
        for n, c in enumerate(self.table["criteria"]):
            q = c["quantity"]
            unit = self.table["units"][n]
            screen = [np.nan if x["screen"][n] is None else x["screen"][n] for x in cells]
            data[f"{q}_screen"] = (dims, np.asarray(screen, float).reshape(nk, nh, np_),
                                   {"units": unit, "long_name": f"{q}, frequency-domain screen"})
            for stat in ("mean", "min", "max"):
                v = [np.nan if x["simulated"] is None else x["simulated"][n][stat] for x in cells]
                data[f"{q}_{stat}"] = (dims, np.asarray(v, float).reshape(nk, nh, np_),
                                       {"units": unit,
                                        "long_name": f"{q}, {stat} over the seeds' simulations"})
        attrs = {
            "scenario": self.table["scenario"],
            "site": self.table["site"],
            "criteria": ", ".join(self.criteria),
            "seeds": np.asarray(self.table["seeds"], dtype=np.int64),
            "band": self.table["band"],
            "operation_duration_s": self.table["duration"],
            "runs": self.runs,
        }
        return xr.Dataset(data, coords=coords, attrs=attrs)

    def to_dataframe(self) -> Any:
        """A flat ``pandas.DataFrame``, one row per cell, named columns."""
        return self.to_xarray().to_dataframe().reset_index()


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
    headings_deg: Sequence[float] = tuple(range(0, 360, 30)),
    criteria: Union[Sequence[str], dict[str, float]] = DEFAULT_CRITERIA,
    seeds: Sequence[int] = (1, 2, 3),
    band: float = 0.25,
    client: Any = None,
    threads: Optional[int] = None,
    progress: Optional[Callable[[int, int], None]] = None,
) -> Operability:
    """The operability of ``scenario`` (default the paper's) at the site ``scatter`` (default
    the DNV North Atlantic joint model) over relative ``headings_deg`` (180 head seas), judged
    by ``criteria`` (``"quantity<=limit"`` strings, ``"min_margin>=limit"``, or a
    ``{quantity: limit}`` dict), simulated with ``seeds`` near the limits.

    ``client``: a ``dask.distributed.Client``: the simulations of each round of the search go
    to its workers; None runs everything here on ``threads`` cores (default all) without the
    GIL. ``progress(round, runs)`` is called before each distributed round.
    """
    study = OperabilityStudy(
        scenario if scenario is not None else Scenario.paper(),
        scatter if scatter is not None else ScatterDiagram.dnv_north_atlantic(),
        [float(h) for h in headings_deg],
        _as_criteria(criteria),
        [int(s) for s in seeds],
        float(band),
    )
    if client is None:
        return Operability(json.loads(study.run_json(threads)))
    study.screen()
    round_ = 0
    while True:
        probes = study.pending()
        if not probes:
            break
        round_ += 1
        if progress is not None:
            progress(round_, len(probes))
        scenarios = [study.probe_scenario(c, s) for c, s in probes]
        futures = client.map(simulate_metrics_json, scenarios, pure=False)
        study.record(probes, client.gather(futures))
    return Operability(json.loads(study.result_json()))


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
