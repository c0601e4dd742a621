"""Scenarios and the closed-loop simulator (tac-sim): runs, sweeps, the saturation onset, the series columns and the metrics' units.

The classes and functions are the native module's (``tac._tac``); ``tac`` re-exports them at
its top level too.
"""

from ._tac import (
    Scenario,
    SimResult,
    Simulation,
    metric_unit,
    metric_units,
    saturation_onset,
    series_quantities,
    simulate,
    simulate_metrics_json,
    simulate_probe_json,
    sweep,
)

__all__ = [
    "Scenario",
    "SimResult",
    "Simulation",
    "metric_unit",
    "metric_units",
    "saturation_onset",
    "series_quantities",
    "simulate",
    "simulate_metrics_json",
    "simulate_probe_json",
    "sweep",
]
