"""Sea states from wavespectra (https://wavespectra.readthedocs.io): ``SeaState.from_wavespectra``.

wavespectra holds a spectrum as an ``xarray.DataArray`` named ``efth`` over ``freq`` (Hz) and,
when directional, ``dir`` (degrees, the direction the waves come from, clockwise from north:
the nautical convention of its ``sea_surface_wave_from_direction``), in m^2 / Hz / degree
(m^2 / Hz without ``dir``). tac's directional spectrum is over omega (rad/s) and the direction
the waves travel towards in {n} (0 north, 90 east), in m^2 s / rad^2: the frequency axis is
multiplied by 2 pi and the density divided by it, each degree is pi / 180 rad, and 180 degrees
turn "from" into "towards".
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Optional

import numpy as np

from ._tac import SeaState, TacError

if TYPE_CHECKING:
    import xarray as xr


def from_wavespectra(efth: "xr.DataArray", heading_deg: float = 0.0,
                     spreading_s: Optional[float] = None) -> SeaState:
    """``SeaState.from_wavespectra``: see there."""
    if not hasattr(efth, "dims") or "freq" not in efth.dims:
        raise TacError("efth: expected a wavespectra DataArray with a `freq` dimension (Hz)")
    extra = [d for d in efth.dims if d not in ("freq", "dir")]
    if any(efth.sizes[d] != 1 for d in extra):
        raise TacError(f"efth: one spectrum at a time; select along {extra} first "
                       f"(e.g. efth.isel(time=0))")
    efth = efth.squeeze(extra, drop=True)
    freq = np.asarray(efth["freq"].values, dtype=float)
    order = np.argsort(freq)
    omega = 2 * np.pi * freq[order]
    if "dir" not in efth.dims:
        density = np.asarray(efth.values, dtype=float)[order] / (2 * np.pi)
        return SeaState.from_table(omega, density, heading_deg=heading_deg,
                                   spreading_s=spreading_s)
    if spreading_s is not None:
        raise TacError("spreading_s: a directional spectrum brings its own spreading")
    values = np.asarray(efth.transpose("freq", "dir").values, dtype=float)[order]
    towards = (np.asarray(efth["dir"].values, dtype=float) + 180.0) % 360.0
    by_dir = np.argsort(towards)
    density = values[:, by_dir] / (2 * np.pi) * (180.0 / np.pi)
    return SeaState.from_directional(omega, towards[by_dir], density)
