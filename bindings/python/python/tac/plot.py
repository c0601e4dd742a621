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

from ._tac import Geometry, SimResult, Workspace, mode_names

_AXES = ("x", "y", "z")

#: The colours of the command line's figures too: compensated blue, uncompensated or a
#: reference orange, targets grey; shading red (saturated), purple (sensor fault), grey (not
#: compensating).
COLORS = {"compensated": "#1f77b4", "uncompensated": "#e67814", "target": "#6e6e6e",
          "green": "#2ca02c", "saturated": "#d62728", "fault": "#9467bd",
          "not_compensating": "#6e6e6e"}

_GREEK = ("alpha", "beta", "theta", "zeta", "eta", "phi", "psi", "omega", "nu")


def _mathtext(symbol: str) -> str:
    """A series symbol in the plain notation of ``tac_sim::SERIES`` (``p_ref^t``, ``u_alpha1``:
    ``_x``/``^x`` take the alphanumeric run x) as matplotlib mathtext (``$p_{ref}^{t}$``)."""
    import re

    def word(w: str) -> str:
        for g in _GREEK:
            if w.startswith(g):
                return "\\" + g + (f"{{{w[len(g):]}}}" if w[len(g):] else "")
        return f"\\mathrm{{{w}}}" if len(w) > 1 else w

    out = re.sub(r"([_^])\{?([A-Za-z0-9]+)\}?", lambda m: f"{m[1]}{{{word(m[2])}}}", symbol)
    out = out.replace("}_{", ",")  # beta_dot_cmd: one subscript "dot, cmd"
    head = re.match(r"[A-Za-z]+", out)
    if head:
        out = word(head[0]) + out[head.end():]
    return f"${out}$"


def _window(t: np.ndarray, window: Optional[Sequence[float]]) -> np.ndarray:
    if window is None:
        start = float(t[0]) + 10.0 if t.size and t[-1] - t[0] > 130.0 else float(t[0]) if t.size else 0.0
        window = (start, start + 120.0)
    lo, hi = float(window[0]), float(window[1])
    if not hi > lo:
        raise ValueError(f"window: expected (start, end) with end > start, got {window!r}")
    return (t >= lo) & (t <= hi)


def run_title(result: SimResult, shown: Optional[tuple[float, float]] = None) -> str:
    """The line naming a run: its sea, heading, seed and length, and the span ``shown`` (s)
    when a figure shows only part of it."""
    m = result.metrics
    title = (f"{m['name']}: $H_s$ {m['hs']:g} m, $T_p$ {m['tp']:g} s, waves at "
             f"{m['relative_heading_deg']:.0f}° to the vessel, seed {m['seed']}, "
             f"{result.scenario.duration:g} s run")
    if shown is not None:
        title += f", t = {shown[0]:.0f}-{shown[1]:.0f} s shown"
    return title


def _spans(t: np.ndarray, on: np.ndarray) -> list[tuple[float, float]]:
    """The (start, end) times where ``on`` holds."""
    edges = np.flatnonzero(np.diff(np.concatenate(([0], on.astype(np.int8), [0]))))
    return [(float(t[a]), float(t[min(b, t.size) - 1])) for a, b in zip(edges[::2], edges[1::2])]


def _shade(axes: Any, t: np.ndarray, s: dict[str, Any], k: np.ndarray) -> None:
    """Saturation, sensor faults and time outside compensation shaded on every panel, once in
    the first panel's legend."""
    modes = np.asarray(s["mode"], dtype=object)[k]
    kinds = (("reference saturated", np.asarray(s["saturated"])[k], COLORS["saturated"]),
             ("sensor fault", np.asarray(s["faults"])[k] != 0, COLORS["fault"]),
             ("not compensating", modes != mode_names()[2], COLORS["not_compensating"]))
    for label, on, color in kinds:
        for n, (a, b) in enumerate(_spans(t[k], on)):
            for i, ax in enumerate(axes):
                ax.axvspan(a, b, color=color, alpha=0.25, lw=0,
                           label=label if (n == 0 and i == 0) else None)


def _stack(rows: int, what: str, run: str) -> tuple[Figure, Any]:
    fig = Figure(figsize=(11, 2.4 * rows + 0.9), layout="constrained")
    axes = fig.subplots(rows, 1, sharex=True, squeeze=False)[:, 0]
    fig.suptitle(f"{what}\n{run}" if run else what)
    axes[-1].set_xlabel("t (s)")
    return fig, axes


def run_figures(
    result: SimResult, window: Optional[Sequence[float]] = None, name: str = ""
) -> dict[str, Figure]:
    """Figs. 8-12 of the paper for a run, over ``window`` = (start, end) s (default 120 s
    from 10 s in), and, when they moved or exist, the crane's joints ("fig13_crane") and the
    hanging load's path ("fig14_load"). Titles name the run (sea state, heading, seed,
    duration; ``name`` replaces its scenario name); saturation, faults and time outside
    compensation are shaded. Returns {"fig08_vessel": Figure, ...}."""
    if not isinstance(result, SimResult):
        raise TypeError(f"result: expected tac.SimResult, got {type(result).__name__}")
    s = result.series
    t = s["t"]
    if t.size == 0:
        raise ValueError("result has no time series (output.series_hz = 0)")
    k = _window(t, window)
    run = run_title(result, (float(t[k][0]), float(t[k][-1])) if k.any() else None)
    if name:
        run = name + run[len(result.metrics["name"]):]
    blue, orange, grey = COLORS["compensated"], COLORS["uncompensated"], COLORS["target"]
    figs: dict[str, Figure] = {}

    def done(key: str, fig: Figure, axes: Any) -> None:
        _shade(axes, t, s, k)
        for ax in axes:
            if ax.get_legend_handles_labels()[0]:
                ax.legend(loc="upper right", fontsize=8)
        figs[key] = fig

    fig, ax = _stack(6, f"Fig. 8: vessel position and orientation {_mathtext('eta')} in {{n}}", run)
    labels = ("x (m)", "y (m)", "z (m)", r"$\phi$ (deg)", r"$\theta$ (deg)", r"$\psi$ (deg)")
    for i in range(6):
        y = s["eta"][k, i]
        ax[i].plot(t[k], np.degrees(y) if i >= 3 else y, color=blue)
        ax[i].set_ylabel(labels[i])
    done("fig08_vessel", fig, ax)

    pc, pref = _mathtext("p_c^t"), _mathtext("p_ref^t")
    fig, ax = _stack(3, f"Fig. 9: TCP {pc} and its reference {pref} in {{t}}", run)
    for i in range(3):
        ax[i].plot(t[k], s["p_c_t"][k, i], color=blue, label=f"{pc} {_AXES[i]}")
        ax[i].plot(t[k], s["p_ref_t"][k, i], "--", color=orange, label=f"{pref} {_AXES[i]}")
        ax[i].set_ylabel(f"{_AXES[i]} (m)")
    done("fig09_tcp_t", fig, ax)

    pcn, psn, pdn = _mathtext("p_c^n"), _mathtext("p_s^n"), _mathtext("p_d^n")
    fig, ax = _stack(3, f"Fig. 10: TCP in {{n}}, compensated {pcn} against uncompensated {psn}", run)
    for i in range(3):
        ax[i].plot(t[k], s["p_s_n"][k, i], color=orange, label=f"{psn} {_AXES[i]} (uncompensated)")
        ax[i].plot(t[k], s["p_c_n"][k, i], color=blue, label=f"{pcn} {_AXES[i]} (compensated)")
        ax[i].plot(t[k], s["p_d_n"][k, i], "--", color=grey, label=f"{pdn} {_AXES[i]}")
        ax[i].set_ylabel(f"{_AXES[i]} (m)")
    done("fig10_tcp_n", fig, ax)

    ec, es = _mathtext("e_c"), _mathtext("e_s")
    fig, ax = _stack(2, f"Fig. 11: compensated {ec} against uncompensated {es} (eq. 61)", run)
    ax[0].semilogy(t[k], 1e3 * s["e_s"][k], color=orange, label=f"{es} (uncompensated)")
    ax[0].semilogy(t[k], 1e3 * s["e_c"][k], color=blue, label=f"{ec} (compensated)")
    ax[0].set_ylabel("error (mm, log scale)")
    ax[1].plot(t[k], 1e3 * s["e_c"][k], color=blue, label=f"{ec} (compensated)")
    ax[1].set_ylabel("compensated error (mm)")
    done("fig11_error", fig, ax)

    fig, ax = _stack(3, f"Fig. 12: joint angles {_mathtext('alpha')} and motor commands "
                        f"{_mathtext('u_alpha')}", run)
    geometry = Geometry.table4()
    for i in range(3):
        ax[i].plot(t[k], np.degrees(s["alpha"][k, i]), color=blue, label=_mathtext(f"alpha_{i + 1}"))
        ax[i].plot(t[k], np.degrees(s["u"][k, i]), "--", color=orange,
                   label=_mathtext(f"u_alpha{i + 1}"))
        for n, limit in enumerate((geometry.alpha_min_deg, geometry.alpha_max_deg)):
            ax[i].axhline(limit, color=grey, lw=0.8, ls=":",
                          label="joint limits (Table 4)" if n == 0 else None)
        ax[i].set_ylabel(f"joint {i + 1} (deg)")
    done("fig12_joints", fig, ax)

    if np.any(s["beta_dot"][k] != 0.0):
        fig, ax = _stack(4, "crane joint rates, their commands, and the joint angles", run)
        names = [f"{j} {_mathtext(f'beta_{i}')}" for i, j in enumerate(("slew", "luff", "jib"))]
        for i in range(3):
            ax[i].plot(t[k], np.degrees(s["beta_dot"][k, i]), color=blue, label=f"{names[i]} rate")
            ax[i].plot(t[k], np.degrees(s["beta_dot_cmd"][k, i]), "--", color=orange,
                       label=f"{names[i]} rate command")
            ax[i].set_ylabel(f"{names[i]} (deg/s)")
            b = s["beta"][k, i]
            ax[3].plot(t[k], np.degrees(b - b[0]), color=(blue, orange, COLORS["green"])[i],
                       label=names[i])
        ax[3].set_ylabel("angle change (deg)")
        done("fig13_crane", fig, ax)

    if np.any(s["load_n"][k] != 0.0):
        fig = Figure(figsize=(11, 5.5), layout="constrained")
        above, side = fig.subplots(1, 2)
        fig.suptitle(f"the load around where it should hang (below the target), and the TCP\n{run}")
        e = 1e3 * s["load_error_n"][k]
        tcp = 1e3 * (s["p_c_n"][k] - s["p_d_n"][k])
        above.plot(e[:, 1], e[:, 0], color=blue, label="load")
        above.plot(tcp[:, 1], tcp[:, 0], "--", color=orange, label="TCP")
        above.set(xlabel="east (mm)", ylabel="north (mm)", title="from above", aspect="equal")
        side.plot(e[:, 0], e[:, 2], color=blue, label="load")
        side.plot(tcp[:, 0], tcp[:, 2], "--", color=orange, label="TCP")
        side.set(xlabel="north (mm)", ylabel="down (mm)", title="from the side")
        side.invert_yaxis()
        above.legend(loc="upper right")
        figs["fig14_load"] = fig
    return figs


def sweep_figure(rows: Sequence[dict[str, Any]], title: str = "sweep over Hs") -> Figure:
    """Errors (log scale) against H_s from the metrics dicts of ``tac.sweep`` or
    ``tac.saturation_onset(...)["runs"]``: one panel (facet) per (T_p, heading), a line per
    seed sorted by H_s, the H_s range where a run saturated shaded. With one facet, the time
    saturated and the smallest workspace margin follow in two more panels."""
    if not rows:
        raise ValueError("rows: no runs to plot")
    facets: dict[tuple[float, float], list[dict[str, Any]]] = {}
    for m in rows:
        facets.setdefault((float(m["tp"]), float(m["relative_heading_deg"])), []).append(m)
    single = len(facets) == 1
    fig = Figure(figsize=(11, 2.6 * (3 if single else len(facets)) + 0.6), layout="constrained")
    axes = fig.subplots(3 if single else len(facets), 1, sharex=True, squeeze=False)[:, 0]
    fig.suptitle(title)
    for ax, ((tp, heading), ms) in zip(axes, sorted(facets.items())):
        seeds = sorted({int(m["seed"]) for m in ms})
        for n, seed in enumerate(seeds):
            run = sorted((m for m in ms if int(m["seed"]) == seed), key=lambda m: float(m["hs"]))
            hs = [float(m["hs"]) for m in run]
            tag = f" ({len(seeds)} seeds)" if len(seeds) > 1 else ""
            for key, stat, color, label in (("e_s", "rms", COLORS["uncompensated"], "$e_s$ RMS"),
                                            ("e_c", "rms", COLORS["compensated"], "$e_c$ RMS"),
                                            ("e_c", "max", COLORS["target"], "$e_c$ max")):
                ax.semilogy(hs, [m[key]["norm"][stat] for m in run], "o-", color=color,
                            label=label + tag if n == 0 else None)
        saturated = [float(m["hs"]) for m in ms if m["saturated_time"] > 0]
        if saturated:
            first = min(saturated)
            below = [float(m["hs"]) for m in ms if float(m["hs"]) < first]
            start = 0.5 * (max(below) + first) if below else first
            ax.axvspan(start, max(float(m["hs"]) for m in ms),
                       color=COLORS["saturated"], alpha=0.2, lw=0,
                       label="a run saturated (from midway)")
        ax.set_ylabel("error (m)" if single else f"$T_p$ {tp:g} s, {heading:.0f}°\nerror (m)")
        ax.legend(loc="upper left", fontsize=8)
    if single:
        ms = sorted(rows, key=lambda m: (int(m["seed"]), float(m["hs"])))
        for seed in sorted({int(m["seed"]) for m in ms}):
            run = [m for m in ms if int(m["seed"]) == seed]
            hs = [float(m["hs"]) for m in run]
            axes[1].plot(hs, [100.0 * m["saturated_fraction"] for m in run], "o-", color=COLORS["green"])
            axes[2].plot(hs, [m["min_margin"] for m in run], "o-", color=COLORS["green"])
        axes[1].set_ylabel("saturated (% of time)")
        axes[2].axhline(0.0, color="grey", lw=0.8)
        axes[2].set_ylabel("min margin (m)")
    axes[-1].set_xlabel("significant wave height $H_s$ (m)")
    return fig


def workspace_figure(workspace: Workspace, home: Optional[Sequence[float]] = None,
                     points: Optional[np.ndarray] = None) -> Figure:
    """The runtime workspace hull in {t} (m): its faces in 3D and its sections through
    ``home`` (default the home point x_d on the x_t axis) in the x-y and x-z planes; ``points`` (N, 3), e.g. a run's ``p_ref_t``, are
    drawn over it (outside the hull in red)."""
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection  # type: ignore[import-untyped]

    v = np.asarray(workspace.vertices, dtype=float)
    polygons = [v[np.asarray(f, dtype=int)] for f in workspace.faces]
    fig = Figure(figsize=(12, 4.6), layout="constrained")
    ax3 = fig.add_subplot(1, 3, 1, projection="3d")
    ax3.add_collection3d(Poly3DCollection(polygons, alpha=0.25, facecolor=COLORS["compensated"],
                                          edgecolor="k", lw=0.3))
    lo, hi = v.min(axis=0), v.max(axis=0)
    ax3.set(xlim=(lo[0], hi[0]), ylim=(lo[1], hi[1]), zlim=(lo[2], hi[2]),
            xlabel="$x_t$ (m)", ylabel="$y_t$ (m)", zlabel="$z_t$ (m)",
            title=f"hull: {len(v)} vertices, {workspace.volume:.2f} m³")
    centre = np.asarray(home if home is not None else (workspace.x_d, 0.0, 0.0), dtype=float)
    for n, (a, b, name) in enumerate(((0, 1, "x-y"), (0, 2, "x-z")), start=2):
        ax = fig.add_subplot(1, 3, n)
        u = np.linspace(lo[a] - 0.1, hi[a] + 0.1, 241)
        w = np.linspace(lo[b] - 0.1, hi[b] + 0.1, 241)
        grid = np.zeros((w.size * u.size, 3)) + centre
        gu, gw = np.meshgrid(u, w)
        grid[:, a], grid[:, b] = gu.ravel(), gw.ravel()
        inside = np.asarray(workspace.contains(grid)).reshape(gw.shape)
        ax.contourf(gu, gw, inside.astype(float), levels=[0.5, 1.5], colors=[COLORS["compensated"]],
                    alpha=0.3)
        ax.contour(gu, gw, inside.astype(float), levels=[0.5], colors="k", linewidths=0.8)
        ax.plot(centre[a], centre[b], "k+", ms=10)
        if points is not None:
            p = np.asarray(points, dtype=float)
            out = ~np.asarray(workspace.contains(p), dtype=bool)
            ax.plot(p[~out, a], p[~out, b], ".", ms=1, color=COLORS["uncompensated"])
            ax.plot(p[out, a], p[out, b], ".", ms=2, color=COLORS["saturated"])
        ax.set(xlabel=f"${'xyz'[a]}_t$ (m)", ylabel=f"${'xyz'[b]}_t$ (m)",
               title=f"{name} section", aspect="equal")
    fig.suptitle("The runtime workspace (convex hull of Table 4's reachable set) in {t}")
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


__all__ = ["COLORS", "operability_figure", "polar_figure", "run_figures", "run_title",
           "save_run_figures", "sweep_figure", "workspace_figure"]


def operability_figure(result: Any,
                       relative_headings_deg: Optional[Sequence[float]] = None) -> Figure:
    """The scatter diagram per heading (``result`` from ``tac.operability``), cells green where
    operable and red where not, darker where more frequent, simulated cells dotted; the
    limiting H_s as a black step line and the screen's estimate dashed, all in a legend.
    ``relative_headings_deg``: the panels to draw (default all)."""
    from .operability import Operability

    if not isinstance(result, Operability):
        raise TypeError(f"operability_figure: expected tac.Operability, got {type(result).__name__}")
    ds = result.to_xarray()
    period = result.period_kind
    heads = list(result.relative_headings_deg if relative_headings_deg is None
                 else relative_headings_deg)
    cols = min(len(heads), 4)
    rows = -(-len(heads) // cols)
    fig = Figure(figsize=(3.6 * cols, 3.3 * rows + 0.6), layout="constrained")
    axes = np.atleast_1d(fig.subplots(rows, cols, squeeze=False)).ravel()
    hs, per = result.hs, result.period

    def edges(c: np.ndarray) -> np.ndarray:
        if c.size == 1:  # one bin: 1 m or 1 s wide, as the DNV diagram's
            return np.array([c[0] - 0.5, c[0] + 0.5])
        mid = 0.5 * (c[1:] + c[:-1])
        return np.concatenate([[c[0] - (mid[0] - c[0])], mid, [c[-1] + (c[-1] - mid[-1])]])

    he, pe = edges(hs), edges(per)
    p = ds.probability.values
    shade = np.clip(np.log10(np.where(p > 0, p / p.max(), 1e-6)) / 4.0 + 1.0, 0.0, 1.0)
    for ax, h in zip(axes, heads):
        cell = ds.sel(relative_heading_deg=h)
        ok = cell.operable.values
        rgb = np.empty(ok.shape + (3,))
        green, red = np.array([30, 140, 60]) / 255, np.array([190, 40, 40]) / 255
        light = np.array([0.96, 0.96, 0.96])
        for mask, dark in ((ok, green), (~ok, red)):
            rgb[mask] = light + (dark - light) * shade[mask][:, None]
        ax.pcolormesh(pe, he, rgb)
        sim = cell.source.values == "simulated"
        jj, ii = np.meshgrid(per, hs)
        ax.plot(jj[sim], ii[sim], "k.", ms=3)
        top = np.interp(cell.limit_hs.values, hs, he[1:], left=he[0])
        top = np.where(np.isnan(cell.limit_hs.values), he[0], top)
        ax.stairs(top, pe, color="k", lw=1.8, baseline=None)
        screen = np.where(cell.screen_limit_beyond.values, he[-1],
                          np.maximum(cell.screen_limit_hs.values, he[0]))
        ax.stairs(screen, pe, color="0.3", lw=1, ls="--", baseline=None)
        ax.set_title(f"heading {h:g}°: {float(cell.percent_operable):.1f} % operable", fontsize=9)
        ax.set_xlabel("$T_z$ (s)" if period == "tz_s" else "$T_p$ (s)")
        ax.set_ylabel("$H_s$ (m)")
    for ax in axes[len(heads):]:
        ax.set_visible(False)
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch

    legend = [Patch(color=(30 / 255, 140 / 255, 60 / 255), label="operable"),
              Patch(color=(190 / 255, 40 / 255, 40 / 255), label="not operable"),
              Patch(color="0.85", label="paler: rarer sea state"),
              Line2D([], [], color="k", ls="", marker=".", label="simulated cell"),
              Line2D([], [], color="k", lw=1.8, label="limiting $H_s$"),
              Line2D([], [], color="0.3", lw=1, ls="--", label="screen's limit")]
    fig.legend(handles=legend, loc="outside lower center", ncols=6, fontsize=8, frameon=False)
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
    order = np.argsort(np.mod(result.relative_headings_deg, 360.0))
    th = np.radians(np.mod(result.relative_headings_deg[order], 360.0))
    pct = result.percent_operable[order]
    closed = len(th) > 2
    ax.plot(np.append(th, th[0]) if closed else th, np.append(pct, pct[0]) if closed else pct, "o-")
    ax.set_theta_zero_location("S")
    ax.set_theta_direction(1)  # counter-clockwise: 90° (waves towards starboard) on the right, as the CLI
    ax.set_ylim(0, 100)
    ax.set_title(f"Time operable (%) by relative wave heading: '{result.table['scenario']}'")
    return fig
