"""Issue 35, the analyst's edges: each defect reproduced as it was found (the test fails on the
code before the fix) and the property an analyst relies on asserted after it."""

import json
import pickle
import warnings

import numpy as np
import pytest
import xarray as xr

import tac
from conftest import RAO
from tac.conventions import from_tac_deg, to_tac_deg

G = 9.80665


def one_cell_study(**kw):
    scenario = tac.Scenario.paper().replace({"duration": 130.0})
    site = tac.ScatterDiagram([2.0], [9.7], [[1.0]], kind="tp", source="one cell")
    return tac.operability.run(scenario, site, relative_headings_deg=[180.0],
                               criteria={"e_c_rms": 0.05}, seeds=[1], threads=2, **kw)


# --- 1. units that cannot be mixed up ---------------------------------------------------

def test_amplitude_and_phase_against_periods_meet_the_long_wave_limits():
    """OrcaFlex's convention (x forward, y port, z up; travel from +x towards port; phase lag
    against the crest): in long waves a free vessel follows the surface, so heave is 1 at lag
    0 in every heading, sway in a beam sea from starboard (90) is 1 at lag 90 (the particles'
    horizontal displacement), pitch in head seas (180) is k at lag 90 (the slope, bow down
    positive) and roll in that beam sea k at lag 90 (port side up positive). tac's built-in
    vessel, computed on its own, must meet the same limits after the conversion."""
    period = np.array([200.0, 300.0])  # long waves, in increasing period (as tables list them)
    k = (2 * np.pi / period) ** 2 / G
    amp = np.zeros((2, 2, 6))
    lag = np.zeros((2, 2, 6))
    amp[:, :, 2] = 1.0                                    # heave, both headings
    amp[0, :, 1], lag[0, :, 1] = 1.0, 90.0                # sway, beam from starboard
    amp[0, :, 3], lag[0, :, 3] = np.degrees(k), 90.0      # roll, deg/m
    amp[1, :, 4], lag[1, :, 4] = np.degrees(k), 90.0      # pitch, head seas
    t = tac.RaoTable.from_amplitude_phase(period, [90.0, 180.0], amp, lag)
    assert list(t.headings_deg) == [180.0, 270.0]          # 180 head; OrcaFlex 90 is tac 270
    np.testing.assert_allclose(t.omega, 2 * np.pi / period[::-1])
    beam, head = t.values[1], t.values[0]
    vessel = tac.RaoTable.supply_vessel()
    w = t.omega
    for values, beta in ((beam, 270.0), (head, 180.0)):
        np.testing.assert_allclose(values[:, 2], -1.0, atol=1e-12)  # tac's z is down
        ref = vessel.interpolate(w, beta)
        np.testing.assert_allclose(ref[:, 2], values[:, 2], atol=0.01)
    # Beam sea from starboard: OrcaFlex's sway towards port lags 90 deg (-i); tac's y is
    # starboard, so +i.
    np.testing.assert_allclose(beam[:, 1], 1j * np.ones(2), atol=1e-12)
    np.testing.assert_allclose(beam[:, 3], -1j * k[::-1], rtol=1e-12)   # roll about +x alike
    np.testing.assert_allclose(head[:, 4], 1j * k[::-1], rtol=1e-12)    # pitch bow up in tac
    ref = vessel.interpolate(w, 270.0)
    np.testing.assert_allclose(ref[:, 1], beam[:, 1], atol=0.02)
    # Strip theory's pitch is 5-10 % above the slope at these periods; the phase is the test.
    np.testing.assert_allclose(vessel.interpolate(w, 180.0)[:, 4], head[:, 4], rtol=0.15)
    lead = tac.RaoTable.from_amplitude_phase(period, [90.0, 180.0], amp, -lag, phase="lead")
    np.testing.assert_allclose(lead.values, t.values, atol=1e-15)
    with pytest.raises(tac.TacError, match="period"):
        tac.RaoTable.from_amplitude_phase([0.0, 10.0], [180.0], amp[:1], lag[:1])
    with pytest.raises(tac.TacError, match="amplitude"):
        tac.RaoTable.from_amplitude_phase(period, [90.0, 180.0], -amp, lag)


def test_arguments_name_their_units_and_the_old_names_still_work_with_a_warning():
    assert tac.SeaState(2.0, tp_s=8.0) == tac.SeaState(2.0, 8.0)
    with pytest.warns(DeprecationWarning, match="tp_s"):
        assert tac.SeaState(2.0, tp=8.0) == tac.SeaState(2.0, 8.0)
    with pytest.raises(TypeError, match="not both"):
        tac.SeaState(2.0, tp_s=8.0, tp=8.0)
    s = tac.Scenario.paper().replace({"duration": 21.0, "settle": 1.0})
    with pytest.warns(DeprecationWarning, match="tp_s"):
        old = tac.sweep(s, hs=[1.0], tp=[8.0], threads=1)
    assert old == tac.sweep(s, hs=[1.0], tp_s=[8.0], threads=1)
    with pytest.warns(DeprecationWarning, match="period_s"):
        tac.ScatterDiagram([1.0], period=[8.0], occurrence=[[1.0]])
    # The sweep's heading is the sea's (in {n}); the study's are relative to the vessel.
    r = tac.sweep(s, hs=[1.0], heading_deg=[100.0], threads=1)[0]
    assert r["relative_heading_deg"] == pytest.approx(100.0 - 0.0)
    with pytest.warns(DeprecationWarning, match="relative_headings_deg"):
        tac.operability.run(s, tac.ScatterDiagram([1.0], [9.7], [[1.0]]), headings_deg=[180.0],
                            criteria={"e_c_rms": 0.05}, seeds=[1], threads=1)


def test_arrays_take_pint_quantities_in_any_unit_of_their_dimension():
    pint = pytest.importorskip("pint")
    u = pint.UnitRegistry()
    w = np.linspace(0.2, 1.8, 9)
    v = np.ones((2, 9, 6), complex)
    plain = tac.RaoTable.from_arrays(w, [0.0, np.pi], v)
    # Headings in degrees into a convention of radians, frequencies in rad/min.
    assert tac.RaoTable.from_arrays((w * 60) * u("rad/min"), [0.0, 180.0] * u.degree, v) == plain
    wamit = tac.RaoTable.from_arrays(w, [0.0, np.pi] * u.radian, v, convention="wamit")
    assert wamit == tac.RaoTable.from_arrays(w, [0.0, 180.0], v, convention="wamit")
    g = tac.Geometry.table4()
    np.testing.assert_array_equal(g.fpk([10.0, 20.0, 30.0] * u.degree),
                                  g.fpk(np.radians([10.0, 20.0, 30.0])))
    sea = tac.SeaState(2.0, 9.0)
    np.testing.assert_allclose(sea.density([0.5, 0.7] * u("rad/s")), sea.density([0.5, 0.7]))
    with pytest.raises(TypeError, match="multiply it by 2 pi rad"):
        sea.density([0.1] * u.hertz)  # pint would take 0.1 Hz as 0.1 rad/s
    with pytest.raises(TypeError, match="omega_rad_s: a quantity in meter"):
        sea.density([0.5] * u.meter)


def test_heading_conventions_against_each_tool_s_own_data():
    # VERES: head seas (its 0) have no sway, its beam seas (90) the most.
    re1 = tac.RaoTable.from_file(RAO / "mss-supply" / "input.re1")
    assert to_tac_deg(0.0, "veres") == 180.0 and to_tac_deg(90.0, "veres") == 90.0
    head = list(re1.headings_deg).index(to_tac_deg(0.0, "veres"))
    sway, heave = np.abs(re1.values[head, :, 1]), np.abs(re1.values[head, :, 2])
    assert sway.max() < 1e-3 * heave.max()
    beam = list(re1.headings_deg).index(to_tac_deg(90.0, "veres"))
    assert np.abs(re1.values[beam, :, 1]).max() > 100 * sway.max()
    # WAMIT: the .4 file's BETA column, read by hand, against the headings of the table.
    with open(RAO / "mss-fpso" / "fpso.4") as f:
        rows = [ln.split() for ln in f if ln.strip()]
    beta = sorted({float(r[1]) for r in rows if float(r[0]) > 0})
    fpso = tac.RaoTable.from_file(RAO / "mss-fpso" / "fpso.4", ulen=1.0)
    tabulated = set(np.round(fpso.headings_deg, 9))
    assert set(np.round(to_tac_deg(beta, "wamit"), 9)) <= tabulated  # (and their mirrors)
    # wavespectra: a spectrum coming from 300 deg travels towards 120 deg in {n}.
    from wavespectra.construct.direction import cartwright
    from wavespectra.construct.frequency import jonswap

    freq = np.linspace(0.03, 0.5, 120)
    efth = jonswap(freq=freq, fp=0.1, hs=2.0) * cartwright(dir=np.arange(0, 360, 7.5), dm=300.0,
                                                           dspr=25.0)
    assert float(efth.spec.dm()) == pytest.approx(300.0, abs=1.0)
    assert to_tac_deg(300.0, "wavespectra") == 120.0
    # OrcaFlex: the round trip, and its 90 (from starboard) is tac's 270 (travelling to port).
    assert to_tac_deg(90.0, "orcaflex") == 270.0
    for name in tac.conventions.CONVENTIONS:
        h = np.array([0.0, 45.0, 90.0, 180.0, 300.0])
        np.testing.assert_allclose(to_tac_deg(from_tac_deg(h, name), name), h, atol=1e-12)
    with pytest.raises(tac.TacError, match="convention"):
        to_tac_deg(0.0, "ansys")


# --- 2. no silent extrapolation ----------------------------------------------------------

def test_frequencies_beyond_a_table_warn_zero_or_refuse():
    """Found: heave 0.078 at 5 rad/s from a table ending at 1.8 rad/s, without a word."""
    w = np.linspace(0.2, 1.8, 9)
    v = np.zeros((4, 9, 6), complex)
    v[:, :, 2] = 1.0
    t = tac.RaoTable.from_arrays(w, [0.0, 90.0, 180.0, 270.0], v, heading_unit="deg")
    with pytest.warns(tac.TacWarning, match=r"above its last frequency 1\.8000 rad/s"):
        held = t.interpolate([1.0, 5.0], 180.0)
    assert held[1, 2] == 1.0
    with pytest.warns(tac.TacWarning, match="took zero motion"):
        assert t.interpolate([5.0], 180.0, rao_extrapolation="zero")[0, 2] == 0
    with pytest.raises(tac.TacError, match="refused"):
        t.interpolate([5.0], 180.0, rao_extrapolation="refuse")
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        t.interpolate([0.5, 1.0], 180.0)  # inside: silent


def test_a_heading_gap_warns_and_mirroring_closes_it(capytaine_barge):
    """Found: Capytaine directions 0-150 deg without mirror=True became headings
    [0, 210, 270, 330] and sway at 90 deg was interpolated across the 0-210 gap."""
    half = tac.RaoTable.from_capytaine(capytaine_barge)
    assert list(half.headings_deg) == [0.0, 180.0, 225.0, 270.0, 315.0]
    with pytest.warns(tac.TacWarning, match="between its headings 0.0 and 180.0 deg"):
        half.interpolate([1.0], 90.0)
    whole = tac.RaoTable.from_capytaine(capytaine_barge, mirror=True)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        whole.interpolate([1.0], 90.0)


def test_runs_and_studies_report_where_they_went_beyond_the_table(capytaine_barge):
    table = tac.RaoTable.from_capytaine(capytaine_barge, mirror=True)  # 0.25 .. 2.6 rad/s
    s = tac.Scenario.paper().replace({"duration": 21.0, "settle": 1.0, "sea.tp": 4.0,
                                      "sea.hs": 0.5}).with_rao(table)
    with pytest.warns(tac.TacWarning, match="above its last frequency"):
        r = tac.simulate(s)
    notice = r.metrics["rao_notice"]
    assert notice["policy"] == "hold" and notice["above"]["count"] > 0
    with pytest.raises(tac.TacError, match="vessel.rao_extrapolation"):
        tac.simulate(s.replace({"vessel.rao_extrapolation": "refuse"}))
    with pytest.warns(tac.TacWarning, match="2 of 2 runs used the RAO table beyond"):
        runs = tac.sweep(s, hs=[0.5, 1.0], threads=2)
    ds = tac.sweep_to_xarray(runs, s)
    assert all("above its last frequency" in str(n) for n in ds["rao_notice"].values.ravel())
    assert tac.Scenario.from_dataset(ds) == s
    site = tac.ScatterDiagram([0.5], [4.0], [[1.0]], kind="tp")
    with pytest.warns(tac.TacWarning, match="relative heading 180 deg: RAO table used beyond"):
        op = tac.operability.run(s, site, relative_headings_deg=[180.0],
                                 criteria={"e_c_rms": 0.05}, seeds=[1], threads=1)
    assert "above its last frequency" in str(op.to_xarray()["rao_notice"].values[0])


def test_a_table_spectrum_says_when_it_is_asked_outside_its_table():
    sea = tac.SeaState.from_table([0.4, 0.6, 0.8, 1.0], [0.0, 0.5, 0.3, 0.0])
    with pytest.warns(tac.TacWarning, match=r"outside the table's 0.4 .. 1 rad/s"):
        assert sea.density([0.2, 0.5])[0] == 0.0


# --- 3. results that carry everything ----------------------------------------------------

def test_the_screen_reads_e_s_and_clips_its_limit_to_the_diagram():
    """Found: screen_limit_hs 298.7 m for a one-cell site at H_s 2 (extrapolated); e_s only
    through an e_c_rms criterion with the gains at 0."""
    op = one_cell_study()
    ds = op.to_xarray()
    assert ds.screen_limit_hs.item() == 2.0 and ds.screen_limit_beyond.item()
    e_s = ds.e_s_rms_screen.item()
    run = tac.simulate(op.scenario.replace({"sea.hs": 2.0, "sea.heading_deg": 180.0,
                                            "vessel.heading_deg": 0.0, "duration": 1210.0}))
    assert e_s == pytest.approx(run.metrics["e_s"]["norm"]["rms"], rel=0.05)


def test_the_dataset_carries_everything_the_json_has_and_reruns_itself(tmp_path):
    op = one_cell_study()
    ds = op.to_xarray()
    cell = op.table["cells"][0]
    assert str(ds.governing.values.ravel()[0]) == "e_c_rms"
    assert str(ds.source.values.ravel()[0]) == cell["source"]
    assert ds.operable.dtype == bool
    # Everything cells.csv has, by name.
    header = ("heading_deg,hs_m,tp_s,spectrum_tp_s,probability,operable,source,governing,"
              "stopped_early,e_s_rms_screen,e_c_rms_screen,e_c_rms_mean,e_c_rms_min,e_c_rms_max").split(",")
    names = {"heading_deg": "relative_heading_deg", "hs_m": "hs"}
    for col in header:
        assert names.get(col, col) in ds.variables, col
    # The full TOML, re-run: the same metrics.
    path = tmp_path / "op.nc"
    ds.to_netcdf(path)
    with xr.open_dataset(path) as back:
        xr.testing.assert_identical(back.load(), ds)
        again = tac.Scenario.from_dataset(back)
    assert again == op.scenario
    assert ds.attrs["scenario_name"] == "paper"
    with pytest.raises(tac.TacError, match="scenario_toml"):
        tac.Scenario.from_dataset(xr.Dataset())


def test_dataframes_are_flat_typed_and_go_through_parquet(tmp_path):
    pd = pytest.importorskip("pandas")
    op = one_cell_study()
    df = op.to_dataframe()
    assert "percent_operable" not in df.columns and "limit_hs" not in df.columns
    assert df["operable"].dtype == bool and df["source"].dtype == object
    assert list(op.headings_dataframe()["percent_operable"]) == list(op.percent_operable)
    assert "screen_limit_beyond" in op.limits_dataframe()
    for frame in (df, op.limits_dataframe(), op.headings_dataframe()):
        path = tmp_path / "frame.parquet"
        frame.to_parquet(path)
        back = pd.read_parquet(path)
        pd.testing.assert_frame_equal(back, frame)
        assert back.attrs["scenario_toml"] == op.table["scenario_toml"]
    # A run's frame: mode as strings, through xarray into netCDF (found: the categorical
    # mode column failed there) and Parquet.
    run = tac.simulate(tac.Scenario.paper().replace({"duration": 21.0, "settle": 1.0}))
    frame = run.to_pandas()
    frame.to_xarray().to_netcdf(tmp_path / "run.nc")
    frame.to_parquet(tmp_path / "run.parquet")
    pd.testing.assert_frame_equal(pd.read_parquet(tmp_path / "run.parquet"), frame)
    assert tac.Scenario.from_dataset(frame) == run.scenario


def test_every_xarray_output_quantifies_with_pint():
    pytest.importorskip("pint_xarray")
    run = tac.simulate(tac.Scenario.paper().replace({"duration": 21.0, "settle": 1.0}))
    runs = tac.sweep(tac.Scenario.paper().replace({"duration": 21.0, "settle": 1.0}),
                     hs=[1.0, 2.0], threads=2)
    for ds in (run.to_xarray(), one_cell_study().to_xarray(), tac.sweep_to_xarray(runs)):
        q = ds.pint.quantify()
        for name, var in q.data_vars.items():
            if ds[name].dtype.kind in "fiu" and "units" in ds[name].attrs:
                assert hasattr(var.data, "units"), name
    e_c = run.to_xarray().pint.quantify()["e_c"]
    assert str(e_c.pint.to("mm").pint.units) == "millimeter"


def test_a_scenario_carries_its_table_to_a_worker_without_a_file(capytaine_barge):
    table = tac.RaoTable.from_capytaine(capytaine_barge, mirror=True)
    s = tac.Scenario.paper().replace({"duration": 21.0, "settle": 1.0}).with_rao(table)
    assert s.to_dict()["vessel"]["rao_file"] is None
    back = pickle.loads(pickle.dumps(s))
    assert back == s
    assert json.loads(tac.simulate_metrics_json(back)) == tac.simulate(s).metrics
    with pytest.raises(tac.TacError, match="rao_extrapolation"):
        s.with_rao(table, rao_extrapolation="clamp")


# --- 4, 5. calling conventions and figures -----------------------------------------------

def test_gamma_is_explicit():
    """A comparison trap: tac's default gamma follows DNV's rule (1 for the paper's sea),
    wavespectra and most users assume 3.3; repr and describe say which applied."""
    dnv = tac.SeaState(2.0, 9.0)
    assert dnv.gamma_source == "dnv" and "(dnv)" in repr(dnv)
    assert tac.SeaState(2.0, 9.0, gamma="dnv") == dnv
    given = tac.SeaState(2.0, 9.0, gamma=3.3)
    assert given.gamma_source == "given" and "3.3000 (given)" in repr(given)
    assert "DNV-RP-C205's rule" in dnv.describe() and "gamma 3.300 (given)" in given.describe()
    assert "DNV-RP-C205's rule" in repr(tac.Scenario.paper())
    with pytest.raises(ValueError, match="gamma"):
        tac.SeaState(2.0, 9.0, gamma="wavespectra")


def test_figures_name_their_span_draw_the_joint_limits_and_explain_the_shading():
    pytest.importorskip("matplotlib")
    import tac.plot

    run = tac.simulate(tac.Scenario.paper().replace({"duration": 300.0}))
    figs = tac.plot.run_figures(run)
    title = figs["fig11_error"].texts[0].get_text() if figs["fig11_error"].texts else \
        figs["fig11_error"]._suptitle.get_text()
    assert "300 s run, t = 10-130 s shown" in title
    ax = figs["fig12_joints"].axes[0]
    g = tac.Geometry.table4()
    levels = {round(line.get_ydata()[0], 9) for line in ax.get_lines() if len(line.get_ydata()) == 2}
    assert {round(g.alpha_min_deg, 9), round(g.alpha_max_deg, 9)} <= levels
    fig = tac.plot.operability_figure(one_cell_study())
    labels = [t.get_text() for leg in fig.legends for t in leg.get_texts()]
    assert {"operable", "not operable", "simulated cell", "limiting $H_s$",
            "screen's limit"} <= set(labels)
