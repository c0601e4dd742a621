"""The TAC's kinematics (tac-kinematics), its runtime workspace and the paper's grid hull (tac-workspace), the crane.

The classes and functions are the native module's (``tac._tac``); ``tac`` re-exports them at
its top level too.
"""

from ._tac import (
    Crane,
    Geometry,
    Workspace,
    paper_grid_hull,
)

__all__ = [
    "Crane",
    "Geometry",
    "Workspace",
    "paper_grid_hull",
]
