"""The analyst's examples (examples/ at the repository's root) run to the end and write what
they say they write."""

import subprocess
import sys
from pathlib import Path

import pytest

EXAMPLES = Path(__file__).resolve().parents[3] / "examples"

CASES = {
    "rao_to_figures.py": ["run.nc", "fig11_error.png"],
    "operability_question.py": ["operability.nc", "cells.csv", "polar.png"],
    "capytaine_hull.py": ["barge.nc", "barge_rao.csv", "run.nc"],
    "barge_operability.py": ["barge_operability.nc", "cells.csv"],
    "measured_sea.py": ["scenario.toml", "run.csv"],
    "fmu_cosimulation.py": ["cosimulation.csv", "tac-controller.fmu", "tac-plant.fmu", "OspSystemStructure.xml"],
}


def test_every_example_is_tested():
    assert sorted(p.name for p in EXAMPLES.glob("*.py")) == sorted(CASES)


@pytest.mark.parametrize("script", sorted(CASES))
def test_example_runs(script, tmp_path):
    out = tmp_path / "out"
    done = subprocess.run([sys.executable, str(EXAMPLES / script), "--quick", "--out", str(out)],
                          capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stdout + done.stderr
    for name in CASES[script]:
        assert (out / name).is_file(), f"{script} did not write {name}"
    assert done.stdout.strip()
