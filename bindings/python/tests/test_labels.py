"""Labelled results: SimResult.to_xarray / to_pandas, netCDF round trips, pickling, and a
sweep as a Dataset over its parameters."""

import json
import pickle

import numpy as np
import pandas as pd
import pytest
import xarray as xr

import tac


@pytest.fixture(scope="module")
def run() -> tac.SimResult:
    return tac.simulate(tac.Scenario.paper().replace({"duration": 14.0, "settle": 4.0}))


def test_dataset_labels_every_variable_and_matches_the_series(run):
    ds = run.to_xarray()
    for name, var in {**ds.data_vars, **ds.coords}.items():
        assert var.attrs.get("long_name"), name
        if var.dtype.kind in "fiu":
            assert var.attrs.get("units") is not None, name
    s = run.series
    np.testing.assert_array_equal(ds["time"], s["t"])
    np.testing.assert_array_equal(ds["p_c_n"].sel(axis_n="z"), s["p_c_n"][:, 2])
    np.testing.assert_array_equal(ds["p_ref_t"].sel(axis_t="x"), s["p_ref_t"][:, 0])
    np.testing.assert_array_equal(ds["eta_euler"].sel(euler_zyx="phi"), s["eta"][:, 3])
    np.testing.assert_array_equal(ds["beta"].sel(crane_joint="luff"), s["beta"][:, 1])
    assert ds["eta_position_n"].attrs["units"] == "m"
    assert ds["eta_euler"].attrs["units"] == "rad"
    # e_c is eq. (61)'s norm, computed here from the labelled positions.
    e_c = np.sqrt(((ds["p_d_n"] - ds["p_c_n"]) ** 2).sum("axis_n"))
    np.testing.assert_allclose(e_c, ds["e_c"], atol=1e-12)
    # Modes are their names.
    assert list(ds["mode"].values) == list(s["mode"])


def test_settle_is_marked_and_the_metrics_start_there(run):
    ds = run.to_xarray()
    assert ds.attrs["settle_s"] == run.settle == 4.0
    inside = ds["in_metrics"].values.astype(bool)
    assert not inside[ds["time"].values < 4.0].any()
    assert inside[ds["time"].values >= 4.0].all()
    e_c = ds["e_c"].where(ds["in_metrics"] == 1, drop=True)
    # The series is decimated (50 Hz of 1 kHz): its RMS estimates the metric's closely.
    rms = float(np.sqrt((e_c**2).mean()))
    assert rms == pytest.approx(run.metrics["e_c"]["norm"]["rms"], rel=0.05)


def test_attributes_reproduce_the_run(run):
    ds = run.to_xarray()
    assert json.loads(ds.attrs["metrics_json"]) == run.metrics
    assert ds.attrs["tac_version"] == tac.__version__
    again = tac.simulate(tac.Scenario.from_toml(ds.attrs["scenario_toml"]))
    assert again.metrics == run.metrics


@pytest.mark.parametrize("engine", ["scipy", None])
def test_netcdf_written_and_read_back_equal(run, tmp_path, engine):
    ds = run.to_xarray()
    path = tmp_path / "run.nc"
    ds.to_netcdf(path, engine=engine)
    with xr.open_dataset(path, engine=engine) as back:
        xr.testing.assert_identical(ds, back.load())


def test_dataframe_is_flat_with_units(run):
    df = run.to_pandas()
    header = [c for q in tac.series_quantities() for c in q["columns"]]
    assert ["t_s", *df.columns] == header
    assert df.index.name == "t_s"
    assert df["mode"].dtype == object and set(df["mode"]) <= set(tac.mode_names())
    assert df["saturated"].dtype == bool
    np.testing.assert_array_equal(df["eta_phi_rad"], run.series["eta"][:, 3])
    assert df.attrs["units"]["eta_phi_rad"] == "rad"
    assert df.attrs["units"]["p_c_n_z_m"] == "m"
    assert df.attrs["settle_s"] == run.settle
    numeric = df.select_dtypes("number")
    assert np.isfinite(numeric.to_numpy()).all()


def test_result_pickles_exactly(run):
    back = pickle.loads(pickle.dumps(run))
    assert back == run
    assert back.metrics == run.metrics
    assert back.scenario == run.scenario
    xr.testing.assert_identical(back.to_xarray(), run.to_xarray())
    assert back != tac.simulate(run.scenario.replace({"seed": 7}))


def test_every_metric_has_a_unit(run):
    for key in tac.flat_metrics(run.metrics):
        unit, description = tac.labels.metric_unit(key)
        assert description, key
    with pytest.raises(KeyError, match="e_cx"):
        tac.labels.metric_unit("e_cx")


def test_sweep_as_a_dataset_over_its_parameters():
    s = tac.Scenario.paper().replace({"duration": 12.0, "settle": 4.0})
    runs = tac.sweep(s, hs=[1.0, 2.0], heading_deg=[90.0, 135.0], seeds=[1, 2], threads=2)
    ds = tac.sweep_to_xarray(runs, s)
    assert dict(ds.sizes) == {
        "relative_heading_deg": 2, "tp": 1, "hs": 2, "seed": 2, "crane_joint": 3,
    }
    for r in runs:
        cell = ds.sel(relative_heading_deg=r["relative_heading_deg"], tp=r["tp"], hs=r["hs"],
                      seed=r["seed"])
        assert float(cell["e_c_norm_rms"]) == r["e_c"]["norm"]["rms"]
        assert list(cell["crane_rate_use"].values) == r["crane"]["rate_use"]
    for name, var in {**ds.data_vars, **ds.coords}.items():
        assert var.attrs.get("long_name"), name
        if var.dtype.kind in "fiu":
            assert "units" in var.attrs, name
    assert ds["e_c_norm_rms"].attrs["units"] == "m"
    assert ds["roll_rms_deg"].attrs["units"] == "degree"
    assert tac.Scenario.from_toml(ds.attrs["scenario_toml"]) == s


def test_sweep_dataset_refuses_duplicates_and_nothing():
    with pytest.raises(ValueError, match="empty"):
        tac.sweep_to_xarray([])
    s = tac.Scenario.paper().replace({"duration": 11.0})
    (r,) = tac.sweep(s)
    with pytest.raises(ValueError, match="share"):
        tac.sweep_to_xarray([r, r])
