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
    r = tac.operability(s, d, headings_deg=[90, 135, 180], seeds=[1])
    fig = plot.operability_figure(r)
    fig.savefig(tmp_path / "op.png")
    assert len([a for a in fig.axes if a.get_visible()]) == 3
    plot.polar_figure(r).savefig(tmp_path / "polar.png")
    with pytest.raises(TypeError, match="Operability"):
        plot.polar_figure({})
