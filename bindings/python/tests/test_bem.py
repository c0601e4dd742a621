"""RaoTable.from_capytaine on a real Capytaine computation of a box barge, against the hull's
long-wave limits worked out by hand and against a spectral integral of Capytaine's own RAOs."""

import capytaine as cpt  # a test dependency (pip install .[test])
import numpy as np
import pytest
import xarray as xr

import tac

from conftest import BARGE_OMEGA as OMEGA


@pytest.fixture(scope="module")
def barge(capytaine_barge) -> xr.Dataset:
    return capytaine_barge


def test_long_wave_limits_by_hand(barge):
    t = tac.RaoTable.from_capytaine(barge)
    w = t.omega[0]
    k = w**2 / 9.81
    head = list(t.headings_deg).index(180.0)
    h = t.values[head, 0]
    # The hull follows long waves: heave -1 (z down), surge i (particles' -a sin), pitch i k
    # (the slope, bow up) in e^{+i omega t}; within the few per cent a 2 m draught makes at
    # a 160 m wave.
    assert h[2] == pytest.approx(-1.0, abs=0.05)
    assert h[0] == pytest.approx(1j, abs=0.05)
    assert h[4] == pytest.approx(1j * k, rel=0.08)
    # Beam waves travelling to port (Capytaine 90 deg) are tac's 270 deg: roll follows the
    # slope about x; sway the particles.
    port = list(t.headings_deg).index(270.0)
    b = t.values[port, 0]
    assert b[2] == pytest.approx(-1.0, abs=0.05)
    assert abs(b[1]) == pytest.approx(1.0, abs=0.05)
    assert abs(b[4]) < 1e-6 * abs(b[3])


def test_the_same_table_from_netcdf_and_from_coefficients(barge, tmp_path):
    direct = tac.RaoTable.from_capytaine(barge)
    path = tmp_path / "barge.nc"
    cpt.export_dataset(str(path), barge, format="netcdf")
    from_file = tac.RaoTable.from_capytaine(path)
    np.testing.assert_allclose(from_file.values, direct.values, rtol=1e-12, atol=1e-15)
    assert from_file.description.startswith("Capytaine") and "barge.nc" in from_file.description
    solved = tac.RaoTable.from_capytaine(barge.drop_vars("RAO"))
    np.testing.assert_allclose(solved.values, direct.values, rtol=1e-9, atol=1e-12)


def test_the_coefficients_are_solved_by_capytaine_itself(barge, monkeypatch):
    """Issue 35: with Capytaine installed its own post_pro.rao solves the RAOs; the solve
    written here for an installation without Capytaine gives the same to rounding."""
    import capytaine.post_pro
    from tac import bem

    calls = []
    real = capytaine.post_pro.rao
    monkeypatch.setattr(capytaine.post_pro, "rao", lambda ds: calls.append(1) or real(ds))
    coefficients = barge.drop_vars("RAO")
    by_capytaine = tac.RaoTable.from_capytaine(coefficients)
    assert calls == [1]
    here = bem._solve_rao_here(coefficients)
    np.testing.assert_allclose(here.transpose(*real(coefficients).dims).values,
                               real(coefficients).values, rtol=1e-12, atol=1e-15)
    assert by_capytaine == tac.RaoTable.from_capytaine(barge.drop_vars("RAO"))


def test_mirrored_table_covers_the_circle(barge):
    t = tac.RaoTable.from_capytaine(barge, mirror=True)
    assert list(t.headings_deg) == pytest.approx([0, 45, 90, 135, 180, 225, 270, 315])
    assert np.signbit(t.headings_deg[0]) == False  # noqa: E712 (0, not -0)
    np.testing.assert_allclose(t.values[2, :, 2], t.values[6, :, 2])  # heave alike both beams
    np.testing.assert_allclose(t.values[2, :, 3], -t.values[6, :, 3])  # roll opposite


def test_heave_rms_through_tac_matches_the_spectral_integral(barge):
    """Must hold (issue 17): the barge's heave RMS from tac's synthesis in long-crested head
    seas equals the spectral integral of Capytaine's own heave RAO within 2 %."""
    table = tac.RaoTable.from_capytaine(barge, mirror=True)
    sea = tac.SeaState(hs=2.0, tp_s=10.0, heading_deg=180.0, spectrum="jonswap", gamma=3.3)
    motion = tac.vessel_motion(table, sea, duration=10800.0, dt=0.25, seed=3,
                               frequencies=400)
    heave_rms = float(np.sqrt(np.mean(motion["eta"][:, 2] ** 2)))
    # The integral over the synthesis band (0.5 .. 4 omega_p), Capytaine's heave RAO (head
    # seas: wave_direction pi) interpolated in Re and Im on a fine grid.
    wp = 2 * np.pi / 10.0
    w = np.linspace(0.5 * wp, 4 * wp, 20000)
    x3 = barge["RAO"].sel(wave_direction=np.pi, radiating_dof="Heave")
    x3 = np.interp(w, OMEGA, x3.real) + 1j * np.interp(w, OMEGA, x3.imag)
    s = sea.density(w)
    integral = float(np.sqrt(np.trapezoid(np.abs(x3) ** 2 * s, w)))
    assert heave_rms == pytest.approx(integral, rel=0.02)


def test_refusals_name_what_is_missing(barge, tmp_path):
    with pytest.raises(tac.TacError, match="lacks"):
        tac.RaoTable.from_capytaine(barge.sel(radiating_dof=["Surge", "Heave"]))
    with pytest.raises(tac.TacError, match="cannot solve"):
        tac.RaoTable.from_capytaine(barge.drop_vars(["RAO", "inertia_matrix"]))
    with pytest.raises(tac.TacError, match="no forward_speed|forward_speed"):
        tac.RaoTable.from_capytaine(barge, speed=2.0)
    with pytest.raises(tac.TacError, match="not a readable"):
        bad = tmp_path / "bad.nc"
        bad.write_text("not netcdf")
        tac.RaoTable.from_capytaine(bad)
    with pytest.raises(TypeError, match="dataset"):
        tac.RaoTable.from_capytaine(42)
