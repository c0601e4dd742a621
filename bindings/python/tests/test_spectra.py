"""Two-peaked, tabulated and directional sea states, wavespectra's spectra, and the steepness
warning."""

import pickle
import warnings

import numpy as np
import pytest
import xarray as xr
from wavespectra.construct.direction import cartwright
from wavespectra.construct.frequency import jonswap

import tac

W = np.linspace(0.02, 12.0, 120_000)


def hs_of(sea: tac.SeaState) -> float:
    return 4 * np.sqrt(np.trapezoid(sea.density(W), W))


@pytest.mark.parametrize("tp", [6.0, 9.0, 14.0])
def test_torsethaugen_holds_its_hs(tp):
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        sea = tac.SeaState(4.0, tp, spectrum="torsethaugen")
    s, limit = sea.steepness()  # the 6 s sea is steeper than DNV's limit: it says so
    assert [w.category for w in caught] == ([tac.TacWarning] if s > limit else [])
    assert sea.spectrum == "torsethaugen" and sea.gamma is None
    assert hs_of(sea) == pytest.approx(4.0, rel=0.03)


def test_ochi_hubble_and_tables_pickle_exactly():
    oh = tac.SeaState.ochi_hubble(hs=(2.0, 3.0), tp_s=(6.0, 14.0), lam=(2.5, 3.0), heading_deg=30)
    assert oh.hs == pytest.approx(np.hypot(2.0, 3.0))
    assert hs_of(oh) == pytest.approx(oh.hs, rel=0.01)
    table = tac.SeaState.from_table(W[::1000], oh.density(W[::1000]), spreading_s=5.0)
    directional = tac.SeaState.from_directional(
        [0.4, 0.6, 0.8], [0.0, 120.0, 240.0], np.ones((3, 3)) * 0.2)
    for sea in (oh, table, directional, tac.SeaState(2.0, 8.0, spectrum="torsethaugen")):
        back = pickle.loads(pickle.dumps(sea))
        assert back == sea
        with warnings.catch_warnings():  # outside their tables the densities are zero, and
            warnings.simplefilter("ignore", tac.TacWarning)  # say so (test_analyst_edges)
            np.testing.assert_array_equal(back.density(W[::500]), sea.density(W[::500]))


def test_wavespectra_directional_spectrum_keeps_hs_and_direction():
    freq = np.linspace(0.03, 0.5, 120)
    dirs = np.arange(0.0, 360.0, 7.5)
    # Waves coming from 300 deg (WNW), so travelling towards 120 deg.
    efth = jonswap(freq=freq, fp=0.1, hs=2.5) * cartwright(dir=dirs, dm=300.0, dspr=25.0)
    efth.name = "efth"
    sea = tac.SeaState.from_wavespectra(efth)
    assert sea.spectrum == "directional"
    assert sea.hs == pytest.approx(float(efth.spec.hs()), rel=0.005)
    c = sea.components(seed=1, frequencies=400)
    a2 = c["amplitude"] ** 2
    towards = np.degrees(np.arctan2((a2 * np.sin(c["heading"])).sum(),
                                    (a2 * np.cos(c["heading"])).sum())) % 360
    assert towards == pytest.approx((float(efth.spec.dm()) + 180) % 360, abs=0.5)
    assert np.sum(a2 / 2) == pytest.approx((sea.hs / 4) ** 2, rel=0.02)
    one_d = tac.SeaState.from_wavespectra(efth.spec.oned(), heading_deg=120.0, spreading_s=6.0)
    assert one_d.spectrum == "table" and one_d.hs == pytest.approx(sea.hs, rel=1e-3)
    with pytest.raises(tac.TacError, match="select"):
        tac.SeaState.from_wavespectra(xr.concat([efth, efth], dim="time"))


def test_a_scenario_runs_any_sea_and_labels_it():
    freq = np.linspace(0.04, 0.4, 60)
    efth = jonswap(freq=freq, fp=0.1, hs=2.0) * cartwright(dir=np.arange(0, 360, 15.0),
                                                            dm=315.0, dspr=30.0)
    sea = tac.SeaState.from_wavespectra(efth)
    s = tac.Scenario.paper().replace({"duration": 20.0}).with_sea(sea)
    assert s.to_dict()["sea"]["spectrum"] == "table"
    r = tac.simulate(s)
    assert r.metrics["hs"] == pytest.approx(sea.hs)
    assert r.metrics["tp"] == pytest.approx(10.0, rel=0.05)
    assert tac.Scenario.from_toml(s.to_toml()) == s
    oh = tac.SeaState.ochi_hubble(hs=(1.5, 1.0), tp_s=(12.0, 6.0), lam=(3.0, 2.0))
    s2 = tac.Scenario.paper().with_sea(oh)
    with pytest.raises(tac.TacError, match="not set by hs and tp"):
        tac.sweep(s2, hs=[1.0, 2.0])


def test_steep_seas_warn_or_refuse():
    steep = tac.Scenario.paper().replace({"duration": 11.0, "sea.hs": 6.0, "sea.tp": 6.0})
    with pytest.warns(tac.TacWarning, match="steepness"):
        s, limit = tac.SeaState(6.0, 6.0).steepness()
    assert s > limit
    with pytest.warns(tac.TacWarning, match="steepness"):
        tac.simulate(steep)
    with pytest.raises(tac.TacError, match="sea.steepness"):
        tac.simulate(steep.replace({"sea.steepness": "error"}))
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        tac.simulate(steep.replace({"sea.steepness": "ignore"}))
        tac.simulate(tac.Scenario.paper().replace({"duration": 11.0}))
