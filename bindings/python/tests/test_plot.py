"""tac.plot draws the paper's figures and the sweep figure."""

import pytest

import tac

plot = pytest.importorskip("tac.plot")


def test_run_figures(tmp_path):
    r = tac.simulate(tac.Scenario.paper().replace({"duration": 40.0, "control.rate_hz": 200.0}))
    figs = plot.run_figures(r, window=(5.0, 35.0), name="test")
    assert list(figs) == ["fig08_vessel", "fig09_tcp_t", "fig10_tcp_n", "fig11_error", "fig12_joints"]
    assert len(figs["fig08_vessel"].axes) == 6
    paths = plot.save_run_figures(r, tmp_path, window=(5.0, 35.0))
    assert all(p.stat().st_size > 10_000 for p in paths)
    with pytest.raises(ValueError, match="window"):
        plot.run_figures(r, window=(10.0, 5.0))
    with pytest.raises(TypeError, match="SimResult"):
        plot.run_figures({"t": []})


def test_sweep_figure(tmp_path):
    rows = tac.sweep(tac.Scenario.paper().replace({"duration": 20.0, "control.rate_hz": 200.0}), hs=[1.0, 2.0])
    fig = plot.sweep_figure(rows)
    fig.savefig(tmp_path / "sweep.png")
    assert len(fig.axes) == 3
    with pytest.raises(ValueError):
        plot.sweep_figure([])


def test_crane_and_load_figures():
    r = tac.simulate(
        tac.Scenario.paper().replace(
            {"duration": 40.0, "control.rate_hz": 200.0, "crane.in_loop": True, "load": {}}
        )
    )
    figs = plot.run_figures(r, window=(5.0, 35.0))
    assert "fig13_crane" in figs and "fig14_load" in figs
    assert len(figs["fig13_crane"].axes) == 4 and len(figs["fig14_load"].axes) == 2


def test_operability_figures(tmp_path):
    s = tac.Scenario.paper().replace({"duration": 70.0, "control.rate_hz": 200.0})
    d = tac.ScatterDiagram([1.0, 2.0, 3.0], [8.0, 10.0], [[3, 2], [2, 2], [1, 1]])
    r = tac.operability.run(s, d, relative_headings_deg=[90, 135, 180], seeds=[1])
    fig = plot.operability_figure(r)
    fig.savefig(tmp_path / "op.png")
    assert len([a for a in fig.axes if a.get_visible()]) == 3
    plot.polar_figure(r).savefig(tmp_path / "polar.png")
    with pytest.raises(TypeError, match="Operability"):
        plot.polar_figure({})


def test_titles_name_the_run_and_faults_are_shaded():
    s = tac.Scenario.from_toml(
        'duration = 80.0\n[[faults]]\nkind = "dropout"\nstart = 30.0\nduration = 3.0\n')
    r = tac.simulate(s)
    figs = tac.plot.run_figures(r, window=(20.0, 60.0))
    title = figs["fig11_error"].get_suptitle()
    assert "$H_s$ 3 m" in title and "$T_p$ 9.7 s" in title and "seed 2016" in title
    ax = figs["fig11_error"].axes[0]
    labels = ax.get_legend_handles_labels()[1]
    assert "sensor fault" in labels and "not compensating" in labels
    # The same colours as the command line: e_s orange, e_c blue.
    lines = {line.get_label(): line.get_color() for line in ax.get_lines()}
    ec, es = tac.plot._mathtext("e_c"), tac.plot._mathtext("e_s")
    assert lines[f"{ec} (compensated)"] == tac.plot.COLORS["compensated"] == "#1f77b4"
    assert lines[f"{es} (uncompensated)"] == tac.plot.COLORS["uncompensated"]
    assert ax.get_yscale() == "log"


def test_symbols_become_mathtext():
    assert tac.plot._mathtext("p_ref^t") == r"$p_{\mathrm{ref}}^{t}$"
    assert tac.plot._mathtext("u_alpha1") == r"$u_{\alpha{1}}$"
    assert tac.plot._mathtext("eta") == r"$\eta$"
    from matplotlib.mathtext import MathTextParser

    assert tac.plot._mathtext("beta_dot_cmd") == r"$\beta_{\mathrm{dot},\mathrm{cmd}}$"
    for q in tac.series_quantities():  # every symbol renders
        MathTextParser("path").parse(tac.plot._mathtext(q["symbol"]))


def test_sweep_facets_per_period_and_heading(tmp_path):
    s = tac.Scenario.paper().replace({"duration": 20.0, "settle": 5.0})
    runs = tac.sweep(s, hs=[2.0, 1.0], heading_deg=[90.0, 135.0], seeds=[1, 2], threads=2)
    fig = tac.plot.sweep_figure(runs)
    assert len(fig.axes) == 2
    for ax in fig.axes:
        assert len(ax.get_legend_handles_labels()[1]) <= 4  # no legend entry per run
        for line in ax.get_lines():
            x = line.get_xdata()
            assert list(x) == sorted(x)  # no zig-zag across headings or seeds


def test_workspace_figure(tmp_path):
    ws = tac.Workspace.table4()
    r = tac.simulate(tac.Scenario.paper().replace({"duration": 20.0}))
    fig = tac.plot.workspace_figure(ws, points=r.series["p_ref_t"])
    assert len(fig.axes) == 3
    fig.savefig(tmp_path / "ws.png")
    assert (tmp_path / "ws.png").stat().st_size > 10_000


def test_every_public_figure_function_is_exported():
    """Regression (issue 35): `tac.plot.__all__` lacked operability_figure and polar_figure."""
    import inspect

    import tac.plot

    public = {n for n, f in vars(tac.plot).items()
              if inspect.isfunction(f) and f.__module__ == "tac.plot" and not n.startswith("_")}
    assert public <= set(tac.plot.__all__), public - set(tac.plot.__all__)
    assert {"operability_figure", "polar_figure"} <= set(tac.plot.__all__)
