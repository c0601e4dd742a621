"""The fixed-rate controller (tac-control), its modes and fault bits.

The classes and functions are the native module's (``tac._tac``); ``tac`` re-exports them at
its top level too.
"""

from ._tac import (
    Controller,
    fault_bits,
    mode_names,
)

__all__ = [
    "Controller",
    "fault_bits",
    "mode_names",
]
