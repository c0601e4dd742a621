"""Sea states and vessels: spectral moments, realised elevation, the built-in vessel against the
VERES file, and vessel motion statistics against the spectral integral."""

import numpy as np
import pytest

import tac


def test_spectrum_moment_gives_hs():
    sea = tac.SeaState(3.0, 9.7, heading_deg=45.0)
    w = np.linspace(0.05, 6.0, 20000)
    m0 = np.trapezoid(sea.density(w), w) if hasattr(np, "trapezoid") else np.trapz(sea.density(w), w)
    assert 4 * np.sqrt(m0) == pytest.approx(3.0, rel=0.01)
    assert sea.gamma == 1.0  # DNV rule: Tp / sqrt(Hs) = 5.6 >= 5
    assert tac.SeaState(3.0, 7.0).gamma == pytest.approx(np.exp(5.75 - 1.15 * 7.0 / np.sqrt(3.0)))
    pm = tac.SeaState(3.0, 9.7, spectrum="pierson-moskowitz")
    assert pm.gamma == 1.0


def test_realised_elevation():
    sea = tac.SeaState(2.0, 8.0)
    t, z = sea.elevation(3 * 3600.0, dt=0.25, seed=4)
    assert t.shape == z.shape and t[1] - t[0] == 0.25
    assert 4 * z.std() == pytest.approx(2.0, rel=0.03)
    _, z2 = sea.elevation(100.0, dt=0.25, seed=4)
    assert np.array_equal(z2, z[: z2.size])


def test_components_are_seeded():
    sea = tac.SeaState(2.0, 8.0, spreading_s=6.0)
    a, b = sea.components(seed=1, frequencies=50, directions=12), sea.components(seed=1, frequencies=50, directions=12)
    assert all(np.array_equal(a[k], b[k]) for k in a)
    assert a["omega"].size == 600
    assert 4 * np.sqrt(0.5 * (a["amplitude"] ** 2).sum()) == pytest.approx(2.0, rel=0.02)


def test_bad_sea_states():
    with pytest.raises(tac.TacError, match="hs"):
        tac.SeaState(-1.0, 8.0)
    with pytest.raises(ValueError, match="spectrum"):
        tac.SeaState(1.0, 8.0, spectrum="bretschneider")
    with pytest.raises(tac.TacError, match="spreading_s"):
        tac.SeaState(1.0, 8.0, spreading_s=0.1)


def test_supply_vessel_table():
    t = tac.RaoTable.supply_vessel()
    v = t.values
    assert v.shape == (t.headings_deg.size, t.omega.size, 6) and v.dtype == np.complex128
    h = t.interpolate([0.02], 180.0)
    assert h[0, 2] == pytest.approx(-1.0, abs=0.01)  # z down: heave follows the crest
    p = tac.supply_vessel_periods()
    assert p["heave"] == pytest.approx(6.4, rel=0.1) and p["roll"] == pytest.approx(10.5, rel=0.1)


def test_veres_file_and_csv_round_trip(veres, tmp_path):
    t = tac.RaoTable.from_file(veres)
    assert t.omega.size == 36 and t.headings_deg.size == 36
    path = tmp_path / "table.csv"
    path.write_text(t.to_csv())
    back = tac.RaoTable.from_file(path)
    assert np.allclose(back.values, t.values)
    mine = tac.RaoTable.supply_vessel()
    w = t.omega[(t.omega >= 0.3) & (t.omega <= 1.5)]
    peak = np.abs(t.interpolate(t.omega, 180.0)[:, 4]).max()
    diff = np.abs(np.abs(mine.interpolate(w, 180.0)[:, 4]) - np.abs(t.interpolate(w, 180.0)[:, 4]))
    assert diff.max() < 0.2 * peak


def test_missing_and_unknown_files(tmp_path):
    with pytest.raises(OSError, match="nope.re1"):
        tac.RaoTable.from_file(tmp_path / "nope.re1")
    bad = tmp_path / "x.txt"
    bad.write_text("1 2 3")
    with pytest.raises(ValueError, match="unknown format"):
        tac.RaoTable.from_file(bad)
    broken = tmp_path / "broken.csv"
    broken.write_text("omega,heading\n1,2\n")
    with pytest.raises(tac.TacError):
        tac.RaoTable.from_file(broken)


def test_vessel_motion_heave_rms_matches_the_spectral_integral():
    table = tac.RaoTable.supply_vessel()
    sea = tac.SeaState(3.0, 9.0, heading_deg=180.0)
    m = tac.vessel_motion(table, sea, 3 * 3600.0, dt=0.5, seed=2)
    assert m["eta"].shape == (m["t"].size, 6)
    c = sea.components(seed=2)
    h = np.array([table.interpolate([w], 180.0)[0] for w in c["omega"]])
    expected = np.sqrt(0.5 * ((np.abs(h) ** 2) * (c["amplitude"] ** 2)[:, None]).sum(axis=0))
    for k in (2, 4):  # heave, pitch (head seas)
        assert m["eta"][:, k].std() == pytest.approx(expected[k], rel=0.05)
    # nu is the derivative of eta (heave rate, small angles: w ~ z_dot)
    zdot = np.gradient(m["eta"][:, 2], m["t"])
    assert np.corrcoef(zdot, m["nu"][:, 2])[0, 1] > 0.99


def test_a_steep_sea_state_warns_when_built_not_when_unpickled():
    """Regression (issue 35): the steepness warning fired only in `simulate`; a SeaState
    steeper than DNV's limit, and `vessel_motion` with it, were silent."""
    import pickle
    import warnings

    with pytest.warns(tac.TacWarning, match="steepness"):
        steep = tac.SeaState(6.0, 6.0)
    s, limit = steep.steepness()
    assert s > limit
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert pickle.loads(pickle.dumps(steep)) == steep  # a worker's copy: no warning
        tac.SeaState(3.0, 9.7)  # the paper's sea: well below the limit
