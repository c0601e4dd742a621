"""Type stubs of ``tac.sea``: sea states, RAO tables, vessel motion and scatter diagrams (tac-sea).

The classes live in the native module ``tac._tac``; ``tac`` re-exports them at its top
level too."""

from os import PathLike
from typing import Any, Optional, Sequence, Union, final

import numpy as np
import numpy.typing as npt
from typing_extensions import Self

_Array = npt.NDArray[np.float64]
_ComplexArray = npt.NDArray[np.complex128]
__all__ = [
    "RaoTable",
    "ScatterDiagram",
    "SeaState",
    "supply_vessel_periods",
    "vessel_motion",
]

@final
class SeaState:
    def __new__(
        cls,
        hs: float,
        tp_s: Optional[float] = None,
        heading_deg: float = 0.0,
        spectrum: str = "jonswap",
        gamma: Union[float, str, None] = None,
        spreading_s: Optional[float] = None,
        *,
        tp: Optional[float] = None,
    ) -> Self: ...
    @staticmethod
    def ochi_hubble(
        hs: tuple[float, float],
        tp_s: tuple[float, float],
        lam: tuple[float, float],
        heading_deg: float = 0.0,
        spreading_s: Optional[float] = None,
    ) -> SeaState: ...
    @staticmethod
    def from_table(
        omega_rad_s: npt.ArrayLike,
        density: npt.ArrayLike,
        heading_deg: float = 0.0,
        spreading_s: Optional[float] = None,
    ) -> SeaState: ...
    @staticmethod
    def from_directional(
        omega_rad_s: npt.ArrayLike, theta_deg: npt.ArrayLike, density: npt.ArrayLike
    ) -> SeaState: ...
    @staticmethod
    def from_wavespectra(
        efth: Any, heading_deg: float = 0.0, spreading_s: Optional[float] = None
    ) -> SeaState: ...
    @staticmethod
    def _from_state(
        kind: str,
        params: Sequence[float],
        heading: float,
        spreading_s: Optional[float],
        omega: Sequence[float],
        theta: Sequence[float],
        density: Sequence[float],
    ) -> SeaState: ...
    def __reduce__(self) -> tuple[Any, tuple[Any, ...]]: ...
    def __eq__(self, value: object, /) -> bool: ...
    @property
    def hs(self) -> float: ...
    @property
    def tp(self) -> float: ...
    @property
    def gamma(self) -> Optional[float]: ...
    @property
    def gamma_source(self) -> Optional[str]: ...
    def describe(self) -> str: ...
    @property
    def spectrum(self) -> str: ...
    def steepness(self) -> tuple[float, float]: ...
    def density(self, omega_rad_s: npt.ArrayLike) -> _Array: ...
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
    def _from_state(
        omega: Sequence[float],
        heading: Sequence[float],
        re: Sequence[float],
        im: Sequence[float],
        speed: float,
        description: str,
    ) -> RaoTable: ...
    def __reduce__(self) -> tuple[Any, tuple[Any, ...]]: ...
    def __eq__(self, value: object, /) -> bool: ...
    @staticmethod
    def from_file(
        path: Union[str, PathLike[str]], ulen: Optional[float] = None, speed: float = 0.0
    ) -> RaoTable: ...
    @staticmethod
    def from_arrays(
        omega_rad_s: npt.ArrayLike,
        headings: npt.ArrayLike,
        values: npt.ArrayLike,
        *,
        convention: str = "tac",
        phase: Optional[str] = None,
        axes: Optional[str] = None,
        heading_unit: Optional[str] = None,
        rotation_unit: Optional[str] = None,
        mirror: bool = False,
        speed: float = 0.0,
        description: Optional[str] = None,
    ) -> RaoTable: ...
    @staticmethod
    def from_amplitude_phase(
        period_s: npt.ArrayLike,
        headings_deg: npt.ArrayLike,
        amplitude: npt.ArrayLike,
        phase_deg: npt.ArrayLike,
        *,
        phase: str = "lag",
        rotation_unit: str = "deg",
        convention: str = "orcaflex",
        mirror: bool = False,
        speed: float = 0.0,
        description: Optional[str] = None,
    ) -> RaoTable: ...
    @staticmethod
    def from_capytaine(
        dataset: Any, *, mirror: bool = False, speed: Optional[float] = None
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
    def interpolate(
        self, omega_rad_s: npt.ArrayLike, beta_deg: float, rao_extrapolation: str = "hold"
    ) -> _ComplexArray: ...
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
    rao_extrapolation: str = "hold",
) -> dict[str, _Array]: ...

@final
class ScatterDiagram:
    def __new__(
        cls,
        hs: Sequence[float],
        period_s: Optional[Sequence[float]] = None,
        occurrence: Optional[Sequence[Sequence[float]]] = None,
        kind: str = "tp",
        source: str = "user",
        *,
        period: Optional[Sequence[float]] = None,
    ) -> ScatterDiagram: ...
    @staticmethod
    def from_csv(path: Union[str, PathLike[str]]) -> ScatterDiagram: ...
    @staticmethod
    def dnv_north_atlantic(
        hs: Optional[Sequence[float]] = None, tz_s: Optional[Sequence[float]] = None
    ) -> ScatterDiagram: ...
    @property
    def hs(self) -> list[float]: ...
    @property
    def period(self) -> list[float]: ...
    @property
    def kind(self) -> str: ...
    @property
    def source(self) -> str: ...
    @property
    def occurrence(self) -> _Array: ...
    def to_csv(self) -> str: ...
    def __reduce__(self) -> tuple[Any, tuple[Any, ...]]: ...
    def __eq__(self, value: object, /) -> bool: ...
