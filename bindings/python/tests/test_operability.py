"""Operability studies from Python: pickling of what a distributed run sends, the scatter
diagram's checks, labelled results (xarray, pandas, netCDF) and a real Dask LocalCluster with
two worker processes giving the same table as the local run."""

import pickle

import numpy as np
import pytest

import tac


def small_study_args():
    scenario = tac.Scenario.paper().replace({"duration": 130.0})
    scatter = tac.ScatterDiagram(
        hs=[0.5, 1.5, 2.5, 3.5],
        period_s=[8.0, 10.0],
        occurrence=[[5, 4], [8, 6], [5, 6], [2, 3]],
        kind="tp",
        source="test site",
    )
    return dict(
        scenario=scenario,
        scatter=scatter,
        relative_headings_deg=[135.0, 180.0],
        criteria={"e_c_max": 0.05, "exit_probability": 0.5},
        seeds=[1, 2],
    )


def test_what_a_distributed_run_sends_pickles_exactly():
    s = tac.Scenario.paper().replace({"sea.hs": 2.25, "duration": 61.0})
    for obj in (
        s,
        tac.Geometry.table4(),
        tac.Geometry(2.0, 3.0, 7.5, 1.0, -30.0, 65.0),
        tac.RaoTable.supply_vessel(),
        tac.ScatterDiagram.dnv_north_atlantic(),
        tac.SeaState(3.0, 9.7, heading_deg=33.3, spreading_s=6.0),
        tac.SeaState(2.0, 8.0, spectrum="pierson-moskowitz"),
    ):
        again = pickle.loads(pickle.dumps(obj))
        assert again == obj and type(again) is type(obj)
    assert s != tac.Scenario.paper()
    result = tac.operability.run(**small_study_args(), threads=2)
    assert pickle.loads(pickle.dumps(result)) == result


def test_scatter_diagram_checks_and_normalises():
    d = tac.ScatterDiagram.dnv_north_atlantic()
    assert d.kind == "tz" and d.occurrence.shape == (17, 16)
    assert abs(d.occurrence.sum() - 1.0) < 1e-9
    with pytest.raises(tac.TacError, match="shape"):
        tac.ScatterDiagram([1.0, 2.0], [5.0], [[1.0]])
    with pytest.raises(tac.TacError, match="increase"):
        tac.ScatterDiagram([2.0, 1.0], [5.0], [[1.0], [1.0]])
    with pytest.raises(tac.TacError, match="kind"):
        tac.ScatterDiagram([1.0], [5.0], [[1.0]], kind="te")
    with pytest.raises(tac.TacError, match="criterion `e_c<=1`"):
        tac.operability.run(**{**small_study_args(), "criteria": ["e_c<=1"]})


def test_scatter_csv_errors_name_file_and_line(tmp_path):
    p = tmp_path / "site.csv"
    p.write_text("hs_m,tp_s,occurrence\n1.0,8.0,3\n1.0,8.0,x\n")
    with pytest.raises(
        tac.TacError, match=r"site.csv:3: column `occurrence`: `x` is not a number"
    ):
        tac.ScatterDiagram.from_csv(p)
    d = tac.ScatterDiagram.dnv_north_atlantic()
    p.write_text(d.to_csv())
    again = tac.ScatterDiagram.from_csv(p)
    assert again.hs == d.hs and np.allclose(again.occurrence, d.occurrence, rtol=1e-15)


def test_labelled_result_round_trips(tmp_path):
    import pandas as pd
    import xarray as xr

    r = tac.operability.run(**small_study_args(), threads=2)
    ds = r.to_xarray()
    assert ds.sizes == {"relative_heading_deg": 2, "hs": 4, "tp_s": 2}
    for name, var in ds.data_vars.items():
        assert "long_name" in var.attrs, name
        if var.dtype.kind not in "bU":
            assert "units" in var.attrs, name
    assert ds.attrs["criteria"] == "e_c_max<=0.05, exit_probability<=0.5"
    assert np.allclose(ds.percent_operable, r.percent_operable)
    # Percent operable is the probability of the operable cells.
    p = ds.probability.values
    for k in range(2):
        assert abs(100 * p[ds.operable.values[k]].sum() - r.percent_operable[k]) < 1e-9
    path = tmp_path / "op.nc"
    ds.to_netcdf(path, engine="scipy")
    with xr.open_dataset(path, engine="scipy") as back:
        xr.testing.assert_identical(back.load(), ds)
    df = r.to_dataframe()
    assert isinstance(df, pd.DataFrame) and len(df) == 16
    assert {"relative_heading_deg", "hs", "tp_s", "operable", "e_c_max_screen"} <= set(df.columns)


def test_dask_local_cluster_gives_the_local_table():
    distributed = pytest.importorskip("dask.distributed")
    local = tac.operability.run(**small_study_args(), threads=2)
    assert local.runs > 0, "the study must simulate something"
    # The dashboard on a free port (dashboard_address=None still takes 8787, and a second
    # cluster beside this one, as pytest-xdist runs them, would warn that it is taken).
    with distributed.LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, dashboard_address="127.0.0.1:0"
    ) as cluster, distributed.Client(cluster) as client:
        seen = []
        remote = tac.operability.run(
            **small_study_args(), client=client, progress=lambda k, n: seen.append((k, n))
        )
    # One call per run as it came back; all of them ran.
    assert [k for k, _ in seen] == list(range(1, remote.runs + 1))
    assert seen[-1] == (remote.runs, remote.runs)
    assert remote.table == local.table | {"screen_seconds": remote.table["screen_seconds"]}


def test_exhaustive_runs_give_the_same_verdicts():
    """Issue 34: by default a run stops once its cell is certain to fail, and a cell's other
    seeds run only if its first did not stop; exhaustive=True runs every seed of every cell to
    its end. The verdicts, limits and percentages are the same."""
    args = {**small_study_args(), "criteria": {"e_c_max": 0.05, "exit_probability": 0.05},
            "band": 2.0}
    quick = tac.operability.run(**args, threads=2)
    full = tac.operability.run(**args, threads=2, exhaustive=True)
    for key in ("limit_hs", "percent_operable"):
        assert quick.table[key] == full.table[key], key
    # A cell whose first seed stopped (and failed it) runs no other seed.
    assert quick.table["runs"] <= full.table["runs"]
    seeds_run = quick.to_xarray()["seeds_run"].values
    assert seeds_run.sum() == quick.table["runs"] and full.to_xarray()["seeds_run"].max() == 2
    verdicts = lambda r: [(c["operable"], c["source"]) for c in r.table["cells"]]  # noqa: E731
    assert verdicts(quick) == verdicts(full)
    assert quick.table["runs_stopped_early"] > 0 == full.table["runs_stopped_early"]
    assert quick.table["simulated_seconds"] < full.table["simulated_seconds"]
    stopped = quick.to_xarray()["stopped_early"].values
    assert not (stopped & quick.to_xarray()["operable"].values).any()
    # The search's runs at a quarter of the controller's rate: the same verdicts here.
    slow = tac.operability.run(**args, threads=2, search_rate_hz=250.0)
    assert verdicts(slow) == verdicts(full)
    assert slow.table["limit_hs"] == full.table["limit_hs"]
    assert slow.to_xarray().attrs["search_rate_hz"] == 250.0
    assert full.table["search_rate_hz"] == 1000.0
    with pytest.raises(tac.TacError, match="search_rate_hz.*at most the scenario's control"):
        tac.operability.run(**args, search_rate_hz=2000.0)


def test_margin_criterion_is_a_lower_bound():
    r = tac.operability.run(
        **{**small_study_args(), "criteria": {"min_margin": 0.3, "e_c_max": 0.05}}, threads=2
    )
    assert r.criteria == ["min_margin>=0.3", "e_c_max<=0.05"]
    ds = r.to_xarray()
    assert ds.min_margin_screen.attrs["units"] == "m"
    # Where the screen passes on the margin, its most probable smallest margin is >= 0.3 m.
    margin = ds.min_margin_screen.values
    ok = ds.operable.values
    screened = ds.source.values == "screen"
    assert (margin[ok & screened] >= 0.3).all() and (ok & screened).any()
    with pytest.raises(tac.TacError, match="takes `>=`"):
        tac.operability.run(**{**small_study_args(), "criteria": ["min_margin<=0.3"]})


def test_the_module_is_a_module_and_its_old_call_warns():
    import types

    import tac.operability as m

    assert isinstance(m, types.ModuleType) and m is tac.operability
    assert m.run.__module__ == "tac.operability"
    args = small_study_args()
    with pytest.warns(DeprecationWarning, match=r"tac\.operability\.run"):
        old = tac.operability(**args, threads=2)  # type: ignore[operator]
    new = m.run(**args, threads=2)
    assert old.table == new.table | {"screen_seconds": old.table["screen_seconds"]}
