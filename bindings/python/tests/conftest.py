"""Shared fixtures: the Table 4 geometry and the path of the real RAO files (data/rao)."""

from pathlib import Path

import pytest

import tac

RAO = Path(__file__).resolve().parents[3] / "data" / "rao"


@pytest.fixture(scope="session")
def g() -> tac.Geometry:
    return tac.Geometry.table4()


@pytest.fixture(scope="session")
def veres() -> Path:
    path = RAO / "mss-supply" / "input.re1"
    assert path.exists(), f"{path} not found (data/rao is part of the repository)"
    return path
