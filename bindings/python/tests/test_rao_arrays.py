"""RaoTable from arrays in a stated convention, and WAMIT's length scale required."""

import shutil

import numpy as np
import pytest

import tac
from conftest import RAO


def test_arrays_in_tacs_own_convention_round_trip():
    t = tac.RaoTable.supply_vessel()
    back = tac.RaoTable.from_arrays(t.omega, np.deg2rad(t.headings_deg), t.values,
                                    speed=t.speed, description=t.description)
    np.testing.assert_array_equal(back.values, t.values)
    np.testing.assert_allclose(back.headings_deg, t.headings_deg, rtol=1e-15)
    assert (back.speed, back.description) == (t.speed, t.description)


def test_capytaine_convention_by_hand():
    # Long head waves (Capytaine wave_direction pi): surge -i, heave 1, pitch i k in
    # e^{-i omega t} with z up; in tac's convention surge i, heave -1, pitch i k at 180 deg.
    k = 0.004
    x = np.array([[[-1j, 0, 1, 0, 1j * k, 0]]])
    t = tac.RaoTable.from_arrays([0.2], [np.pi], x, convention="capytaine")
    assert list(t.headings_deg) == [180.0]
    np.testing.assert_allclose(t.values[0, 0], [1j, 0, -1, 0, 1j * k, 0], atol=1e-15)
    # The parts override the preset: degrees of rotation per metre, headings in degrees.
    d = tac.RaoTable.from_arrays([0.2], [180.0], x * [1, 1, 1, 180 / np.pi, 180 / np.pi, 180 / np.pi],
                                 convention="capytaine", heading_unit="deg",
                                 rotation_unit="deg")
    assert d.values[0, 0, 2] == pytest.approx(-1.0)  # translations not scaled
    assert d.values[0, 0, 4] == pytest.approx(1j * k)


@pytest.mark.parametrize("kwargs, match", [
    ({"convention": "veres"}, "convention"),
    ({"phase": "iwt"}, "phase"),
    ({"axes": "z_left"}, "axes"),
    ({"heading_unit": "grad"}, "heading_unit"),
])
def test_bad_conventions_are_named(kwargs, match):
    with pytest.raises(tac.TacError, match=match):
        tac.RaoTable.from_arrays([0.5], [0.0], np.ones((1, 1, 6)), **kwargs)


def test_bad_shapes_and_headings_are_named():
    with pytest.raises(tac.TacError, match="values: expected shape"):
        tac.RaoTable.from_arrays([0.5, 0.6], [0.0], np.ones((1, 1, 6)))
    with pytest.raises(tac.TacError, match="same direction"):
        tac.RaoTable.from_arrays([0.5], [0.0, 360.0], np.ones((2, 1, 6)), heading_unit="deg")
    with pytest.raises(tac.TacError, match="frequencies"):
        tac.RaoTable.from_arrays([0.6, 0.5], [0.0], np.ones((1, 2, 6)))


def test_wamit_needs_its_length_scale(tmp_path):
    four = tmp_path / "fpso.4"
    shutil.copy(RAO / "mss-fpso" / "fpso.4", four)
    with pytest.raises(tac.TacError, match="ULEN"):
        tac.RaoTable.from_file(four)
    one = tac.RaoTable.from_file(four, ulen=1.0)
    hundred = tac.RaoTable.from_file(four, ulen=100.0)
    np.testing.assert_allclose(hundred.values[..., 3:], one.values[..., 3:] / 100.0, rtol=1e-14)
    np.testing.assert_array_equal(hundred.values[..., :3], one.values[..., :3])
    (tmp_path / "fpso.gdf").write_text("FPSO hull\n 100.0 9.80665  ULEN GRAV\n 0 1\n 1\n")
    assert tac.RaoTable.from_file(four) == hundred
    (tmp_path / "fpso.gdf").write_text("FPSO hull\n ULEN GRAV\n")
    with pytest.raises(tac.TacError, match="fpso.gdf:2"):
        tac.RaoTable.from_file(four)


def test_a_file_that_is_not_text_is_a_tac_error_with_its_line(tmp_path):
    # Regression (issue 31): a 0xFF byte in a .re1 raised OSError("stream did not contain
    # valid UTF-8") with no file or line.
    bad = tmp_path / "ship.re1"
    bad.write_bytes(b"VERES\nline two\nab\xffcd\n")
    with pytest.raises(tac.TacError, match=r"ship\.re1:3: byte 0xFF at column 3"):
        tac.RaoTable.from_file(bad)
    with pytest.raises(OSError):
        tac.RaoTable.from_file(tmp_path / "absent.re1")


def test_headings_in_degrees_given_as_radians_are_refused():
    """Regression (issue 35): `from_arrays(omega, [0., 180.], rao)` read the headings as radians
    and gave headings_deg [0, 233.24] without a word."""
    values = np.ones((2, 2, 6), dtype=complex)
    with pytest.raises(tac.TacError, match=r"heading 180 rad is more than a turn.*\"deg\""):
        tac.RaoTable.from_arrays([0.5, 1.0], [0.0, 180.0], values)
    t = tac.RaoTable.from_arrays([0.5, 1.0], [0.0, 180.0], values, heading_unit="deg")
    assert list(t.headings_deg) == [0.0, 180.0]
