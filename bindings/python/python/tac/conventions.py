"""Wave-heading conventions of the tools an analyst meets, in one table, with converters.

Every tool names a wave direction differently: relative to the vessel or in the Earth frame,
the direction the waves travel or the one they come from, counted towards port or towards
starboard, 0 meaning following or head seas. tac's own, inside and in every result:

- relative to the vessel (``relative_heading_deg``, ``RaoTable.headings_deg``, operability's
  ``relative_headings_deg``): the direction the waves travel, from the bow (+x_b) towards
  starboard (+y_b): 0 following seas, 90 waves travelling to starboard (coming from port),
  180 head seas;
- in the Earth frame (``sea.heading_deg``, ``SeaState(heading_deg=...)``): the direction the
  waves travel in {n}, clockwise from north (0 towards north, 90 towards east); the relative
  heading is the sea's minus the vessel's (``vessel.heading_deg``).

======================  ===========  ===============================================  =============================
tool                    frame        its angle                                        tac's angle
======================  ===========  ===============================================  =============================
tac                     vessel       travel, bow towards starboard, 180 head          the same
ShipX/VERES (``.re1``)  vessel       travel, from +x aft towards starboard: 0 head,   180 - angle
                                     90 travelling to starboard (x aft, z up)
Capytaine, Nemoh        vessel       ``wave_direction`` rad, travel, +x towards       -angle (in degrees)
                                     port (y port, z up): 0 following, pi head
WAMIT (``.4``)          vessel       BETA deg, travel, +x towards port (y port, z up) -angle
OrcaFlex                vessel       travel, +x towards port: 0 from astern, 90       -angle
                                     from starboard, 180 head
wavespectra             Earth        ``dir``: nautical, coming from, clockwise from   angle + 180 (sea.heading_deg)
                                     north
======================  ===========  ===============================================  =============================

All results are wrapped into [0, 360). The RAO importers apply these (``RaoTable.from_file``,
``from_capytaine``, ``from_arrays(convention=...)``, ``from_amplitude_phase``,
``SeaState.from_wavespectra``); ``to_tac_deg`` and ``from_tac_deg`` convert a heading by hand,
for reading another tool's tables or writing for it. The tests check each row against that
tool's own data (the VERES and WAMIT files in ``data/rao``, a Capytaine dataset, a
wavespectra spectrum) and OrcaFlex's row against its documented long-wave limits.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Union

import numpy as np
import numpy.typing as npt

from ._tac import TacError

__all__ = ["CONVENTIONS", "Convention", "from_tac_deg", "to_tac_deg"]


@dataclass(frozen=True)
class Convention:
    """One tool's wave heading: ``frame`` ``"vessel"`` (relative) or ``"earth"``; tac's angle
    is ``sign * angle + offset_deg`` (mod 360)."""

    tool: str
    frame: str
    sign: float
    offset_deg: float
    meaning: str


#: The conventions by name (``tac``, ``veres``, ``capytaine``, ``nemoh``, ``wamit``,
#: ``orcaflex``, ``wavespectra``).
CONVENTIONS: dict[str, Convention] = {
    c.tool: c
    for c in (
        Convention("tac", "vessel", 1.0, 0.0,
                   "travel, from the bow towards starboard: 0 following, 180 head seas"),
        Convention("veres", "vessel", -1.0, 180.0,
                   "travel, from +x aft towards starboard (x aft, z up): 0 head seas"),
        Convention("capytaine", "vessel", -1.0, 0.0,
                   "wave_direction, travel, +x towards port (y port, z up); in degrees here"),
        Convention("nemoh", "vessel", -1.0, 0.0, "as Capytaine"),
        Convention("wamit", "vessel", -1.0, 0.0, "BETA, travel, +x towards port (y port, z up)"),
        Convention("orcaflex", "vessel", -1.0, 0.0,
                   "travel, +x towards port: 0 from astern, 90 from starboard, 180 head seas"),
        Convention("wavespectra", "earth", 1.0, 180.0,
                   "dir: nautical, the direction the waves come from, clockwise from north"),
    )
}

_Angle = Union[float, npt.ArrayLike]


def _convention(name: str) -> Convention:
    try:
        return CONVENTIONS[name]
    except KeyError:
        raise TacError(f"convention = {name!r}: expected one of {sorted(CONVENTIONS)}") from None


def _wrap(deg: np.ndarray) -> np.ndarray:
    out = np.mod(deg, 360.0) + 0.0  # + 0.0: no -0
    return np.where(out >= 360.0, 0.0, out)


def to_tac_deg(angle_deg: _Angle, convention: str) -> np.ndarray:
    """``angle_deg`` (degrees, Capytaine's radians converted first) of ``convention`` as tac's
    heading in [0, 360): relative to the vessel for the vessel conventions, the sea's
    ``heading_deg`` in {n} for ``"wavespectra"``."""
    c = _convention(convention)
    return _wrap(c.sign * np.asarray(angle_deg, dtype=float) + c.offset_deg)


def from_tac_deg(heading_deg: _Angle, convention: str) -> np.ndarray:
    """tac's heading (degrees) in ``convention``, in [0, 360): the inverse of
    ``to_tac_deg``."""
    c = _convention(convention)
    return _wrap((np.asarray(heading_deg, dtype=float) - c.offset_deg) * c.sign)
