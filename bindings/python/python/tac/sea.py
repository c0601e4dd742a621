"""Sea states, RAO tables, vessel motion and scatter diagrams (tac-sea).

The classes and functions are the native module's (``tac._tac``); ``tac`` re-exports them at
its top level too.
"""

from ._tac import (
    RaoTable,
    ScatterDiagram,
    SeaState,
    supply_vessel_periods,
    vessel_motion,
)

__all__ = [
    "RaoTable",
    "ScatterDiagram",
    "SeaState",
    "supply_vessel_periods",
    "vessel_motion",
]
