"""A run in 3D in a browser: the vessel, crane, TAC arms and plate, wire and load, workspace
hull, target and trails, with a time slider, play, speed, a camera that can follow the TCP,
the readout at the cursor and plots of e_c and e_s (tac-view, as ``tac view`` writes it).

The page is one self-contained HTML file (three.js inlined): it opens offline. The bodies'
poses are computed by the project's kinematics from the run's series, not in the page.

    >>> import tac
    >>> r = tac.simulate(tac.Scenario.paper().replace({"duration": 60.0}))  # doctest: +SKIP
    >>> tac.view(r, "view.html", at="worst-e_c")                            # doctest: +SKIP
    >>> tac.view(r)   # in Jupyter: shown inline                            # doctest: +SKIP
"""

from __future__ import annotations

import html
import numbers
from os import PathLike, fspath
from pathlib import Path
from typing import Optional, Union

from ._tac import SimResult

__all__ = ["View", "view"]


class View:
    """A written or in-memory view: ``html`` is the page, ``path`` where it was written (or
    ``None``); in Jupyter it shows inline (an ``iframe`` holding the page)."""

    def __init__(self, page: str, path: Optional[Path] = None) -> None:
        self.html = page
        self.path = path

    def save(self, path: Union[str, PathLike[str]]) -> Path:
        """Writes the page to ``path`` (UTF-8) and returns it."""
        p = Path(fspath(path))
        p.write_text(self.html, encoding="utf-8")
        self.path = p
        return p

    def __eq__(self, other: object) -> bool:  # (so not hashable: `save` changes `path`)
        return isinstance(other, View) and (self.html, self.path) == (other.html, other.path)

    def _repr_html_(self) -> str:
        return ('<iframe srcdoc="' + html.escape(self.html, quote=True) +
                '" style="width: 100%; height: 720px; border: 0"></iframe>')

    def __repr__(self) -> str:
        where = f", written to {self.path}" if self.path else ""
        return f"View({len(self.html) / 1e6:.1f} MB{where})"


def view(result: SimResult, path: Union[str, PathLike[str], None] = None, *,
         at: Union[str, float] = "start", frame_hz: float = 25.0) -> View:
    """The view of ``result`` (a ``tac.SimResult`` with a series: ``output.series_hz > 0``).

    ``at``: where it opens, ``"start"``, ``"worst-e_c"`` (the largest e_c from the settle time
    on), ``"first-saturation"`` or a time in seconds. ``frame_hz``: frames per second of run
    time kept for the 3D view (a run longer than 36 000 frames at this rate is kept at a lower
    one). With ``path`` the page is written there too. Bad values raise ``tac.TacError``
    naming the argument.
    """
    if not isinstance(result, SimResult):
        raise TypeError(f"view: result must be a tac.SimResult, not {type(result).__name__}")
    if isinstance(at, bool) or not isinstance(at, (str, numbers.Real)):
        raise TypeError(f"view: at must be a string or a time in seconds, not {type(at).__name__}")
    page = result.view_html(at if isinstance(at, str) else repr(float(at)), float(frame_hz))
    v = View(page)
    if path is not None:
        v.save(path)
    return v
