"""The paper's figures from a simulation (Figs. 8-12, the crane's joints and the load when
there are any) and a sweep figure, with matplotlib.

Needs the optional extra: ``pip install "tac[plot]"``. Figures are built on
``matplotlib.figure.Figure`` (no pyplot state, any backend); save them with ``fig.savefig``.
The command line (``tac simulate``) draws the same panels.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any, Optional, Sequence

import numpy as np

try:
    from matplotlib.figure import Figure
except ImportError:  # pragma: no cover - exercised only without matplotlib
    raise ImportError("tac.plot needs matplotlib: pip install 'tac[plot]'") from None

from ._tac import SimResult

_AXES = ("x", "y", "z")


def _window(t: np.ndarray, window: Optional[Sequence[float]]) -> np.ndarray:
    if window is None:
        start = float(t[0]) + 10.0 if t.size and t[-1] - t[0] > 130.0 else float(t[0]) if t.size else 0.0
        window = (start, start + 120.0)
    lo, hi = float(window[0]), float(window[1])
    if not hi > lo:
        raise ValueError(f"window: expected (start, end) with end > start, got {window!r}")
    return (t >= lo) & (t <= hi)


def _stack(rows: int, title: str) -> tuple[Figure, Any]:
    fig = Figure(figsize=(11, 2.4 * rows + 0.6), layout="constrained")
    axes = fig.subplots(rows, 1, sharex=True, squeeze=False)[:, 0]
    fig.suptitle(title)
    axes[-1].set_xlabel("t (s)")
    return fig, axes


def run_figures(
    result: SimResult, window: Optional[Sequence[float]] = None, name: str = ""
) -> dict[str, Figure]:
    """Figs. 8-12 of the paper for a run, over ``window`` = (start, end) s (default 120 s
    from 10 s in), and, when they moved or exist, the crane's joints ("fig13_crane") and the
    hanging load's path ("fig14_load"). Returns {"fig08_vessel": Figure, ...}."""
    if not isinstance(result, SimResult):
        raise TypeError(f"result: expected tac.SimResult, got {type(result).__name__}")
    s = result.series
    t = s["t"]
    if t.size == 0:
        raise ValueError("result has no time series (output.series_hz = 0)")
    k = _window(t, window)
    tag = f"{name}: " if name else ""
    figs: dict[str, Figure] = {}

    fig, ax = _stack(6, f"{tag}vessel position and orientation eta in {{n}} (Fig. 8)")
    labels = ("x (m)", "y (m)", "z (m)", "phi (deg)", "theta (deg)", "psi (deg)")
    for i in range(6):
        y = s["eta"][k, i]
        ax[i].plot(t[k], np.degrees(y) if i >= 3 else y)
        ax[i].set_ylabel(labels[i])
    figs["fig08_vessel"] = fig

    fig, ax = _stack(3, f"{tag}TCP p_c^t and its reference p_ref^t in {{t}} (Fig. 9)")
    for i in range(3):
        ax[i].plot(t[k], s["p_c_t"][k, i], label=f"p_c^t {_AXES[i]}")
        ax[i].plot(t[k], s["p_ref_t"][k, i], "--", label=f"p_ref^t {_AXES[i]}")
        ax[i].set_ylabel(f"{_AXES[i]} (m)")
        ax[i].legend(loc="upper right")
    figs["fig09_tcp_t"] = fig

    fig, ax = _stack(3, f"{tag}TCP in {{n}}: compensated p_c^n against uncompensated p_s^n (Fig. 10)")
    for i in range(3):
        ax[i].plot(t[k], s["p_s_n"][k, i], label=f"p_s^n {_AXES[i]} (uncompensated)")
        ax[i].plot(t[k], s["p_c_n"][k, i], label=f"p_c^n {_AXES[i]} (compensated)")
        ax[i].plot(t[k], s["p_d_n"][k, i], ":", color="grey", label=f"p_d^n {_AXES[i]}")
        ax[i].set_ylabel(f"{_AXES[i]} (m)")
        ax[i].legend(loc="upper right")
    figs["fig10_tcp_n"] = fig

    fig, ax = _stack(2, f"{tag}position error e_c against e_s (Fig. 11, eq. 61)")
    ax[0].plot(t[k], s["e_s"][k], label="e_s (uncompensated)")
    ax[0].plot(t[k], s["e_c"][k], label="e_c (compensated)")
    ax[0].set_ylabel("error (m)")
    ax[0].legend(loc="upper right")
    ax[1].plot(t[k], 1e3 * s["e_c"][k], label="e_c (compensated)")
    ax[1].set_ylabel("e_c (mm)")
    figs["fig11_error"] = fig

    fig, ax = _stack(3, f"{tag}joint angles alpha and motor commands u_alpha (Fig. 12)")
    for i in range(3):
        ax[i].plot(t[k], np.degrees(s["alpha"][k, i]), label=f"alpha_{i + 1}")
        ax[i].plot(t[k], np.degrees(s["u"][k, i]), "--", label=f"u_alpha{i + 1}")
        ax[i].set_ylabel(f"joint {i + 1} (deg)")
        ax[i].legend(loc="upper right")
    figs["fig12_joints"] = fig

    if np.any(s["beta_dot"][k] != 0.0):
        fig, ax = _stack(4, f"{tag}crane joint rates, their commands, and the joint angles")
        names = ("slew beta_0", "luff beta_1", "jib beta_2")
        for i in range(3):
            ax[i].plot(t[k], np.degrees(s["beta_dot"][k, i]), label=f"{names[i]} rate")
            ax[i].plot(t[k], np.degrees(s["beta_dot_cmd"][k, i]), "--", label=f"{names[i]} rate command")
            ax[i].set_ylabel(f"{names[i]} (deg/s)")
            ax[i].legend(loc="upper right")
            b = s["beta"][k, i]
            ax[3].plot(t[k], np.degrees(b - b[0]), label=names[i])
        ax[3].set_ylabel("angle change (deg)")
        ax[3].legend(loc="upper right")
        figs["fig13_crane"] = fig

    if np.any(s["load_n"][k] != 0.0):
        fig = Figure(figsize=(11, 5.5), layout="constrained")
        above, side = fig.subplots(1, 2)
        fig.suptitle(f"{tag}the load around where it should hang (below the target), and the TCP")
        e = 1e3 * s["load_error_n"][k]
        tcp = 1e3 * (s["p_c_n"][k] - s["p_d_n"][k])
        above.plot(e[:, 1], e[:, 0], label="load")
        above.plot(tcp[:, 1], tcp[:, 0], "--", label="TCP")
        above.set(xlabel="east (mm)", ylabel="north (mm)", title="from above", aspect="equal")
        side.plot(e[:, 0], e[:, 2], label="load")
        side.plot(tcp[:, 0], tcp[:, 2], "--", label="TCP")
        side.set(xlabel="north (mm)", ylabel="down (mm)", title="from the side")
        side.invert_yaxis()
        above.legend(loc="upper right")
        figs["fig14_load"] = fig
    return figs


def sweep_figure(rows: Sequence[dict[str, Any]], title: str = "sweep over Hs") -> Figure:
    """Errors (log scale), time saturated and the smallest workspace margin against Hs, from
    the metrics dicts of ``tac.sweep`` or ``tac.saturation_onset(...)["runs"]``."""
    if not rows:
        raise ValueError("rows: no runs to plot")
    rows = sorted(rows, key=lambda m: float(m["hs"]))
    hs = np.array([m["hs"] for m in rows], dtype=float)
    fig, ax = _stack(3, title)
    ax[0].semilogy(hs, [m["e_s"]["norm"]["rms"] for m in rows], "o-", label="e_s RMS")
    ax[0].semilogy(hs, [m["e_c"]["norm"]["rms"] for m in rows], "o-", label="e_c RMS")
    ax[0].semilogy(hs, [m["e_c"]["norm"]["max"] for m in rows], "o-", label="e_c max")
    ax[0].set_ylabel("error (m)")
    ax[0].legend(loc="upper left")
    ax[1].plot(hs, [100.0 * m["saturated_fraction"] for m in rows], "o-")
    ax[1].set_ylabel("saturated (% of time)")
    ax[2].plot(hs, [m["min_margin"] for m in rows], "o-")
    ax[2].axhline(0.0, color="grey", lw=0.8)
    ax[2].set_ylabel("min margin (m)")
    ax[2].set_xlabel("significant wave height Hs (m)")
    return fig


def save_run_figures(
    result: SimResult,
    folder: str | Path,
    window: Optional[Sequence[float]] = None,
    name: str = "",
) -> list[Path]:
    """Writes Figs. 8-12 of a run as PNG files into ``folder``; returns their paths."""
    out = Path(folder)
    out.mkdir(parents=True, exist_ok=True)
    paths = []
    for key, fig in run_figures(result, window, name).items():
        path = out / f"{key}.png"
        fig.savefig(path, dpi=100)
        paths.append(path)
    return paths


__all__ = ["run_figures", "save_run_figures", "sweep_figure"]


def operability_figure(result: Any, headings_deg: Optional[Sequence[float]] = None) -> Figure:
    """The scatter diagram per heading (``result`` from ``tac.operability``), cells green where
    operable and red where not, darker where more frequent, simulated cells dotted; the
    limiting H_s as a black step line and the screen's estimate dashed. ``headings_deg``: the
    panels to draw (default all)."""
    from .operability import Operability

    if not isinstance(result, Operability):
        raise TypeError(f"operability_figure: expected tac.Operability, got {type(result).__name__}")
    ds = result.to_xarray()
    period = result.period_kind
    heads = list(result.headings_deg if headings_deg is None else headings_deg)
    cols = min(len(heads), 4)
    rows = -(-len(heads) // cols)
    fig = Figure(figsize=(3.6 * cols, 3.3 * rows + 0.6), layout="constrained")
    axes = np.atleast_1d(fig.subplots(rows, cols, squeeze=False)).ravel()
    hs, per = result.hs, result.period

    def edges(c: np.ndarray) -> np.ndarray:
        mid = 0.5 * (c[1:] + c[:-1])
        return np.concatenate([[c[0] - (mid[0] - c[0])], mid, [c[-1] + (c[-1] - mid[-1])]])

    he, pe = edges(hs), edges(per)
    p = ds.probability.values
    shade = np.clip(np.log10(np.where(p > 0, p / p.max(), 1e-6)) / 4.0 + 1.0, 0.0, 1.0)
    for ax, h in zip(axes, heads):
        cell = ds.sel(heading_deg=h)
        ok = cell.operable.values == 1
        rgb = np.empty(ok.shape + (3,))
        green, red = np.array([30, 140, 60]) / 255, np.array([190, 40, 40]) / 255
        light = np.array([0.96, 0.96, 0.96])
        for mask, dark in ((ok, green), (~ok, red)):
            rgb[mask] = light + (dark - light) * shade[mask][:, None]
        ax.pcolormesh(pe, he, rgb)
        sim = cell.source.values == 1
        jj, ii = np.meshgrid(per, hs)
        ax.plot(jj[sim], ii[sim], "k.", ms=3)
        top = np.interp(cell.limit_hs.values, hs, he[1:], left=he[0])
        top = np.where(np.isnan(cell.limit_hs.values), he[0], top)
        ax.stairs(top, pe, color="k", lw=1.8, baseline=None)
        screen = np.clip(cell.screen_limit_hs.values, he[0], he[-1])
        ax.stairs(screen, pe, color="0.3", lw=1, ls="--", baseline=None)
        ax.set_title(f"heading {h:g}°: {float(cell.percent_operable):.1f} % operable", fontsize=9)
        ax.set_xlabel("$T_z$ (s)" if period == "tz_s" else "$T_p$ (s)")
        ax.set_ylabel("$H_s$ (m)")
    for ax in axes[len(heads):]:
        ax.set_visible(False)
    fig.suptitle(f"Operability of '{result.table['scenario']}': {', '.join(result.criteria)}")
    return fig


def polar_figure(result: Any) -> Figure:
    """Percent of time operable against relative wave heading (180° head seas at the top,
    90° on the right, as the command line draws it)."""
    from .operability import Operability

    if not isinstance(result, Operability):
        raise TypeError(f"polar_figure: expected tac.Operability, got {type(result).__name__}")
    fig = Figure(figsize=(5.5, 5.5), layout="constrained")
    ax: Any = fig.add_subplot(projection="polar")  # a PolarAxes
    order = np.argsort(np.mod(result.headings_deg, 360.0))
    th = np.radians(np.mod(result.headings_deg[order], 360.0))
    pct = result.percent_operable[order]
    closed = len(th) > 2
    ax.plot(np.append(th, th[0]) if closed else th, np.append(pct, pct[0]) if closed else pct, "o-")
    ax.set_theta_zero_location("S")
    ax.set_theta_direction(1)  # counter-clockwise: 90° (waves towards starboard) on the right, as the CLI
    ax.set_ylim(0, 100)
    ax.set_title(f"Time operable (%) by relative wave heading: '{result.table['scenario']}'")
    return fig
