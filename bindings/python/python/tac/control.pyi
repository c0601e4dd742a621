"""Type stubs of ``tac.control``: the fixed-rate controller (tac-control), its modes and fault bits.

The classes live in the native module ``tac._tac``; ``tac`` re-exports them at its top
level too."""

from typing import Any, Optional, Union, final

import numpy as np
import numpy.typing as npt
from typing_extensions import Self

_Array = npt.NDArray[np.float64]
__all__ = [
    "Controller",
    "fault_bits",
    "mode_names",
]

@final
class Controller:
    @staticmethod
    def _from_state(
        dt: float,
        kp: float,
        ki: float,
        kd: float,
        feedforward: bool,
        ramp_time: float,
        state: bytes,
        mru_sequence: int,
        encoder_sequence: int,
    ) -> Controller: ...
    def __reduce__(self) -> tuple[Any, tuple[Any, ...]]: ...
    def __eq__(self, value: object, /) -> bool: ...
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

def mode_names() -> list[str]: ...

def fault_bits() -> list[tuple[str, int]]: ...
