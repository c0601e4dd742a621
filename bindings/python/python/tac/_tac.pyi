"""Type stubs of the native module tac._tac (checked against it by mypy.stubtest): the
errors and warnings, the operability search, and every class and function of the domain
stubs (kinematics, sea, control, sim) under one flat namespace."""

from typing import Any, Optional, Sequence, final

from .kinematics import (
    Geometry as Geometry,
    Workspace as Workspace,
    paper_grid_hull as paper_grid_hull,
    Crane as Crane,
)
from .sea import (
    SeaState as SeaState,
    RaoTable as RaoTable,
    supply_vessel_periods as supply_vessel_periods,
    vessel_motion as vessel_motion,
    ScatterDiagram as ScatterDiagram,
)
from .control import (
    Controller as Controller,
    mode_names as mode_names,
    fault_bits as fault_bits,
)
from .sim import (
    Scenario as Scenario,
    SimResult as SimResult,
    series_quantities as series_quantities,
    metric_units as metric_units,
    metric_unit as metric_unit,
    Simulation as Simulation,
    simulate as simulate,
    sweep as sweep,
    saturation_onset as saturation_onset,
    simulate_metrics_json as simulate_metrics_json,
    simulate_probe_json as simulate_probe_json,
)

__version__: str
__all__ = [
    "Controller",
    "Crane",
    "Geometry",
    "OperabilityStudy",
    "RaoTable",
    "ScatterDiagram",
    "Scenario",
    "SeaState",
    "SimResult",
    "Simulation",
    "TacError",
    "TacWarning",
    "Workspace",
    "__version__",
    "fault_bits",
    "metric_unit",
    "metric_units",
    "mode_names",
    "paper_grid_hull",
    "saturation_onset",
    "series_quantities",
    "simulate",
    "simulate_metrics_json",
    "simulate_probe_json",
    "supply_vessel_periods",
    "sweep",
    "vessel_motion",
]

class TacError(ValueError): ...

class TacWarning(UserWarning): ...

@final
class OperabilityStudy:
    @staticmethod
    def _from_state(
        scenario: Scenario,
        scatter: ScatterDiagram,
        headings_deg: Sequence[float],
        criteria: Sequence[str],
        seeds: Sequence[int],
        band: float,
        exhaustive: bool,
        search_rate_hz: Optional[float],
        screened: bool,
        records: Sequence[tuple[Sequence[tuple[int, int]], Sequence[str]]],
    ) -> OperabilityStudy: ...
    def __reduce__(self) -> tuple[Any, tuple[Any, ...]]: ...
    def __eq__(self, value: object, /) -> bool: ...
    @staticmethod
    def _notice_text(notice_json: str) -> str: ...
    def __new__(
        cls,
        scenario: Scenario,
        scatter: ScatterDiagram,
        headings_deg: Sequence[float],
        criteria: Sequence[str],
        seeds: Sequence[int],
        band: float = 0.25,
        exhaustive: bool = False,
        search_rate_hz: Optional[float] = None,
    ) -> OperabilityStudy: ...
    @property
    def cells(self) -> int: ...
    def screen(self) -> None: ...
    def pending(self) -> list[tuple[int, int]]: ...
    def probe_scenario(self, cell: int, seed: int) -> Scenario: ...
    def probe_args(self, cell: int, seed: int) -> tuple[Scenario, list[str], int, bool]: ...
    def record(self, probes: Sequence[tuple[int, int]], metrics_json: Sequence[str]) -> None: ...
    def result_json(self) -> str: ...
    def run_json(self, threads: Optional[int] = None) -> str: ...
