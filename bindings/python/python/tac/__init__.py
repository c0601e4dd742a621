"""tac: the software of a three-axis motion-compensated crane head (a Delta robot at a crane's
jib tip that keeps the load still while the vessel rolls, pitches and heaves).

Everything runs in Rust; numpy arrays go in and out. Units are SI and radians except where a
name says ``_deg``; frames are part of the names (``p_c_t`` is the TCP in the TAC base frame
{t}, ``eta`` is in the Earth frame {n}, ``nu`` in the body frame {b}).

- ``Geometry``: TAC dimensions, inverse/forward kinematics and Jacobians (scalar and batch).
- ``Workspace``: the convex runtime workspace (contains, project, vertices, faces, volume) and
  ``paper_grid_hull`` (the paper's method).
- ``Crane``: the elbow crane (Table 4, dimensions or a DH table).
- ``SeaState`` (JONSWAP, Pierson-Moskowitz, Torsethaugen, Ochi-Hubble, tables, directional
  spectra, wavespectra), ``RaoTable`` (files, arrays in any convention, Capytaine),
  ``vessel_motion``, ``supply_vessel_periods``: waves and vessels.
- ``Controller``: the fixed-rate controller, one ``step`` per tick.
- ``Scenario``, ``simulate``, ``sweep``, ``saturation_onset``: the closed-loop simulator.
- ``SimResult.to_xarray``/``to_pandas``, ``sweep_to_xarray``: labelled results (units on
  every variable, the scenario and version in the attributes).
- ``tac.operability.run``: operability at a site, on all cores or a Dask cluster.
- ``tac.plot`` (needs matplotlib, ``pip install tac[plot]``): the paper's figures.
- ``tac.view(result)``: the run in 3D in a browser (one offline HTML page; inline in
  Jupyter).
- ``tac.conventions``: the wave-heading conventions of VERES, Capytaine, WAMIT, OrcaFlex and
  wavespectra in one table, with converters.

The same names by domain: ``tac.kinematics``, ``tac.sea``, ``tac.control``, ``tac.sim``,
``tac.operability`` (each with its own type stubs).

Errors from the Rust side raise ``TacError`` (a ``ValueError``) with the Rust message.
"""

from ._tac import *  # noqa: F403  (the names are listed once, in _tac's __all__)
from ._tac import __all__ as __all__
from . import control, conventions, kinematics, operability, sea, sim
from ._view import View, view
from .labels import flat_metrics, sweep_to_xarray
from .operability import Operability

__all__ = [
    *__all__,
    "Operability",
    "View",
    "control",
    "conventions",
    "flat_metrics",
    "kinematics",
    "operability",
    "sea",
    "sim",
    "sweep_to_xarray",
    "view",
]
