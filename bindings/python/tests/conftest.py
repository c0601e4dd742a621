"""Shared fixtures: the Table 4 geometry and the path of the real RAO files (if present)."""

from pathlib import Path

import pytest

import tac

RAO = Path(__file__).resolve().parents[3].parent / "shared" / "data" / "rao"


@pytest.fixture(scope="session")
def g() -> tac.Geometry:
    return tac.Geometry.table4()


@pytest.fixture(scope="session")
def veres() -> Path:
    path = RAO / "mss-supply" / "input.re1"
    if not path.exists():
        pytest.skip(f"{path} not found (the RAO test data live beside the repository)")
    return path
