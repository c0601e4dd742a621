"""The type stubs describe the built module (mypy.stubtest), the package type-checks under
`mypy --strict`, and every public name has a docstring."""

import inspect
import subprocess
import sys

import pytest

import tac


def test_stubtest():
    pytest.importorskip("mypy")
    r = subprocess.run(
        [sys.executable, "-m", "mypy.stubtest", "tac"],
        capture_output=True,
        text=True,
    )
    assert r.returncode == 0, r.stdout + r.stderr


def test_docstrings():
    for name in tac.__all__:
        obj = getattr(tac, name)
        if name == "__version__":
            continue
        assert inspect.getdoc(obj), name
        if inspect.isclass(obj):
            for attr, member in vars(obj).items():
                if not attr.startswith("_"):
                    assert inspect.getdoc(member), f"{name}.{attr}"


def test_package_type_checks_strictly(tmp_path):
    """(Its cache in the test's folder: not in the source tree, and not shared with a run of
    the suite beside it.)"""
    pytest.importorskip("mypy")
    r = subprocess.run(
        [sys.executable, "-m", "mypy", "--strict", "--cache-dir", str(tmp_path), "-p", "tac"],
        capture_output=True,
        text=True,
    )
    assert r.returncode == 0, r.stdout + r.stderr


def test_the_domain_modules_share_out_the_flat_names():
    """Every native name is in exactly one of tac.kinematics, tac.sea, tac.control and tac.sim
    (or is one of the package's own), and is the same object there as at the top level."""
    domains = [tac.kinematics, tac.sea, tac.control, tac.sim]
    own = {"TacError", "TacWarning", "OperabilityStudy", "__version__"}
    for name in tac._tac.__all__:
        homes = [d for d in domains if name in d.__all__]
        assert len(homes) == (0 if name in own else 1), (name, homes)
        for d in homes:
            assert getattr(d, name) is getattr(tac, name), name
