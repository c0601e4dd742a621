"""Type stubs of the native module tac._tac (checked against it by mypy.stubtest)."""

from os import PathLike
from typing import Any, Callable, Optional, Sequence, Union, final

import numpy as np
import numpy.typing as npt
from typing_extensions import Self

__version__: str
__all__ = [
    "Controller",
    "Crane",
    "Geometry",
    "RaoTable",
    "Scenario",
    "SeaState",
    "SimResult",
    "Simulation",
    "TacError",
    "Workspace",
    "__version__",
    "paper_grid_hull",
    "saturation_onset",
    "simulate",
    "supply_vessel_periods",
    "sweep",
    "vessel_motion",
]

_Array = npt.NDArray[np.float64]
_BoolArray = npt.NDArray[np.bool_]
_ComplexArray = npt.NDArray[np.complex128]

class TacError(ValueError): ...

@final
class Geometry:
    def __new__(
        cls,
        l_k: float,
        l_a: float,
        l_r: float,
        l_p: float,
        alpha_min_deg: float,
        alpha_max_deg: float,
    ) -> Self: ...
    @staticmethod
    def table4() -> Geometry: ...
    @property
    def l_k(self) -> float: ...
    @property
    def l_a(self) -> float: ...
    @property
    def l_r(self) -> float: ...
    @property
    def l_p(self) -> float: ...
    @property
    def alpha_min_deg(self) -> float: ...
    @property
    def alpha_max_deg(self) -> float: ...
    def ipk(self, p_c_t: npt.ArrayLike) -> _Array: ...
    def fpk(self, alpha: npt.ArrayLike) -> _Array: ...
    def ipk_batch(self, points: npt.ArrayLike) -> tuple[_Array, _BoolArray]: ...
    def fpk_batch(self, alpha: npt.ArrayLike) -> tuple[_Array, _BoolArray]: ...
    def jacobian(
        self, p_c_t: npt.ArrayLike, alpha: npt.ArrayLike, threshold: float = ...
    ) -> _Array: ...
    def inverse_jacobian(
        self, p_c_t: npt.ArrayLike, alpha: npt.ArrayLike, threshold: float = ...
    ) -> _Array: ...

@final
class Workspace:
    @staticmethod
    def table4() -> Workspace: ...
    @staticmethod
    def build(geometry: Geometry) -> Workspace: ...
    @property
    def volume(self) -> float: ...
    @property
    def x_d(self) -> float: ...
    @property
    def vertices(self) -> _Array: ...
    @property
    def faces(self) -> list[npt.NDArray[np.uint32]]: ...
    @property
    def planes(self) -> tuple[_Array, _Array]: ...
    def contains(self, points: npt.ArrayLike) -> _BoolArray: ...
    def signed_distance(self, points: npt.ArrayLike) -> _Array: ...
    def project(self, points: npt.ArrayLike) -> tuple[_Array, _Array]: ...

def paper_grid_hull(geometry: Geometry, h: float = 0.2) -> dict[str, Any]: ...

@final
class Crane:
    @staticmethod
    def table4() -> Crane: ...
    @staticmethod
    def from_dimensions(l_sx: float, l_sz: float, l_0: float, l_1: float, l_2: float) -> Crane: ...
    @staticmethod
    def from_dh(table: npt.ArrayLike) -> Crane: ...
    @property
    def dh(self) -> _Array: ...
    @staticmethod
    def eq60_pose() -> _Array: ...
    def forward(self, beta: npt.ArrayLike) -> tuple[_Array, _Array]: ...
    def jacobian(self, beta: npt.ArrayLike) -> _Array: ...
    def inverse(self, o_t_b: npt.ArrayLike, elbow: str = "up") -> _Array: ...

@final
class SeaState:
    def __new__(
        cls,
        hs: float,
        tp: float,
        heading_deg: float = 0.0,
        spectrum: str = "jonswap",
        gamma: Optional[float] = None,
        spreading_s: Optional[float] = None,
    ) -> Self: ...
    @property
    def hs(self) -> float: ...
    @property
    def tp(self) -> float: ...
    @property
    def gamma(self) -> float: ...
    def density(self, omega: npt.ArrayLike) -> _Array: ...
    def components(
        self, seed: int = 0, frequencies: int = 200, directions: int = 24
    ) -> dict[str, _Array]: ...
    def elevation(
        self,
        duration: float,
        dt: float = 0.1,
        seed: int = 0,
        frequencies: int = 200,
        directions: int = 24,
    ) -> tuple[_Array, _Array]: ...

@final
class RaoTable:
    @staticmethod
    def supply_vessel(speed: float = 0.0) -> RaoTable: ...
    @staticmethod
    def from_file(
        path: Union[str, PathLike[str]], ulen: float = 1.0, speed: float = 0.0
    ) -> RaoTable: ...
    @property
    def omega(self) -> _Array: ...
    @property
    def headings_deg(self) -> _Array: ...
    @property
    def speed(self) -> float: ...
    @property
    def description(self) -> str: ...
    @property
    def values(self) -> _ComplexArray: ...
    def interpolate(self, omega: npt.ArrayLike, beta_deg: float) -> _ComplexArray: ...
    def to_csv(self) -> str: ...

def supply_vessel_periods() -> dict[str, float]: ...
def vessel_motion(
    table: RaoTable,
    sea: SeaState,
    duration: float,
    dt: float = 0.1,
    seed: int = 0,
    vessel_heading_deg: float = 0.0,
    speed: float = 0.0,
    frequencies: int = 200,
    directions: int = 24,
) -> dict[str, _Array]: ...

@final
class Controller:
    def __new__(
        cls,
        dt: float = 0.001,
        kp: float = 10.0,
        ki: float = 60.0,
        kd: float = 1.0,
        feedforward: bool = False,
        ramp_time: float = 2.0,
        alpha_now: Optional[npt.ArrayLike] = None,
    ) -> Self: ...
    @staticmethod
    def home() -> _Array: ...
    @property
    def mode(self) -> str: ...
    def step(
        self,
        eta: npt.ArrayLike,
        nu: npt.ArrayLike,
        alpha: npt.ArrayLike,
        command: Union[str, npt.ArrayLike, dict[str, npt.ArrayLike], None] = None,
        beta: Optional[npt.ArrayLike] = None,
        beta_dot: Optional[npt.ArrayLike] = None,
        mru_sequence: Optional[int] = None,
        encoder_sequence: Optional[int] = None,
    ) -> dict[str, Any]: ...

@final
class Scenario:
    @staticmethod
    def paper() -> Scenario: ...
    @staticmethod
    def from_toml(text: str) -> Scenario: ...
    @staticmethod
    def from_file(path: Union[str, PathLike[str]]) -> Scenario: ...
    def to_toml(self) -> str: ...
    def to_dict(self) -> dict[str, Any]: ...
    def replace(self, changes: dict[str, Any]) -> Scenario: ...
    @property
    def name(self) -> str: ...
    @property
    def duration(self) -> float: ...

@final
class SimResult:
    @property
    def metrics(self) -> dict[str, Any]: ...
    @property
    def series(self) -> dict[str, Any]: ...
    @property
    def units(self) -> dict[str, str]: ...

@final
class Simulation:
    def __new__(
        cls,
        scenario: Optional[Scenario] = None,
        base_dir: Union[str, PathLike[str], None] = None,
    ) -> Simulation: ...
    def step(self) -> Optional[dict[str, Any]]: ...
    @property
    def progress(self) -> tuple[int, int]: ...
    def finish(self) -> SimResult: ...

def simulate(
    scenario: Optional[Scenario] = None,
    base_dir: Union[str, PathLike[str], None] = None,
    progress: Optional[Callable[[float], object]] = None,
) -> SimResult: ...
def sweep(
    scenario: Optional[Scenario] = None,
    hs: Optional[Sequence[float]] = None,
    tp: Optional[Sequence[float]] = None,
    heading_deg: Optional[Sequence[float]] = None,
    seeds: Optional[Sequence[int]] = None,
    threads: Optional[int] = None,
    base_dir: Union[str, PathLike[str], None] = None,
) -> list[dict[str, Any]]: ...
def saturation_onset(
    scenario: Optional[Scenario] = None,
    hs: Optional[Sequence[float]] = None,
    tolerance: float = 0.05,
    threads: Optional[int] = None,
    base_dir: Union[str, PathLike[str], None] = None,
) -> dict[str, Any]: ...
