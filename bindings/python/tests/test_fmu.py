"""tac's FMUs in the FMI tools (issue 32): FMPy validates and dumps them, runs the pair against
`tac simulate` of the same scenario and seed, and runs each alone on inputs from a CSV; the Open
Simulation Platform's libcosim (libcosimpy from PyPI) runs the pair from its
OspSystemStructure.xml. The `tac` program and libtac_fmu.so are the repository's build
(target/debug after the test command's cargo test; built here if missing, or $TAC)."""

import importlib.util
import json
import os
import subprocess
import sys
import tomllib
from pathlib import Path

import numpy as np
import pytest
from fmpy import dump, read_csv, simulate_fmu
from fmpy.validation import validate_fmu

ROOT = Path(__file__).resolve().parents[3]
SECONDS = 120.0


def _load_example():
    spec = importlib.util.spec_from_file_location("fmu_cosimulation", ROOT / "examples/fmu_cosimulation.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


cosim = _load_example()


@pytest.fixture(scope="module")
def tac_bin() -> Path:
    for c in (os.environ.get("TAC"), ROOT / "target/debug/tac"):
        if c and Path(c).is_file() and (Path(c).parent / "libtac_fmu.so").is_file():
            return Path(c)
    subprocess.run(["cargo", "build", "--locked", "-q", "-p", "tac-cli", "-p", "tac-fmu"], cwd=ROOT, check=True)
    return ROOT / "target/debug/tac"


@pytest.fixture(scope="module")
def pairs(tac_bin, tmp_path_factory) -> dict[int, Path]:
    out = {}
    for fmi in (3, 2):
        d = tmp_path_factory.mktemp(f"fmi{fmi}")
        subprocess.run([tac_bin, "fmu", "pair", "--fmi", str(fmi), "--duration", str(SECONDS + 1.0),
                        "--out", d], check=True, capture_output=True)
        out[fmi] = d
    return out


@pytest.fixture(scope="module")
def native(tac_bin, tmp_path_factory) -> Path:
    d = tmp_path_factory.mktemp("native")
    subprocess.run([tac_bin, "simulate", "--duration", str(SECONDS), "--quiet", "--no-figures",
                    "--out", d], check=True, capture_output=True)
    return d


@pytest.fixture(scope="module")
def pair_run(pairs) -> dict:
    d = pairs[3]
    return cosim.cosimulate(str(d / "tac-controller.fmu"), str(d / "tac-plant.fmu"), SECONDS,
                            signals=True)


def test_fmpy_validates_and_dumps_every_fmu(pairs, capsys):
    for fmi, d in pairs.items():
        for name in ("tac-controller.fmu", "tac-plant.fmu"):
            assert validate_fmu(str(d / name)) == [], (fmi, name)
            dump(str(d / name))
            text = capsys.readouterr().out
            assert f"FMI Version        {fmi}.0" in text, text
            assert "Co-Simulation" in text and "u_alpha_1" in text, text


def test_the_pair_runs_tac_simulates_loop(pair_run, native):
    """e_c of the co-simulated pair against the native run over 120 s: within 2 % in RMS (the
    issue's bound), and equal tick for tick (to series.csv's rounding) where the native series
    has a row."""
    settle = tomllib.loads((native / "scenario.toml").read_text())["settle"]
    metrics = json.loads((native / "metrics.json").read_text())
    keep = pair_run["t"] >= settle
    rms = float(np.sqrt(np.mean(pair_run["e_c"][keep] ** 2)))
    assert abs(rms / metrics["e_c"]["norm"]["rms"] - 1.0) <= 0.02
    series = np.genfromtxt(native / "series.csv", delimiter=",", names=True)
    k = np.rint(series["t_s"] / 1e-3).astype(int)
    assert len(k) > 1000
    # series.csv writes lengths to 0.1 um (7 decimals): equal to its rounding.
    np.testing.assert_allclose(pair_run["e_c"][k], series["e_c_m"], rtol=0, atol=5.001e-8)
    assert (pair_run["mode"][pair_run["t"] > 3.0] == 2).all()  # compensating after the engage blend


def test_fmi2_and_fmi3_pairs_agree(pairs, pair_run):
    d = pairs[2]
    run2 = cosim.cosimulate(str(d / "tac-controller.fmu"), str(d / "tac-plant.fmu"), 20.0)
    n = len(run2["t"])
    for name in ("e_c", "u_alpha_1", "u_alpha_2", "u_alpha_3", "mode"):
        np.testing.assert_array_equal(run2[name], pair_run[name][:n], err_msg=name)


def _csv(path: Path, run: dict, names: list[str], n: int) -> Path:
    np.savetxt(path, np.column_stack([run["t"][:n]] + [run[m][:n] for m in names]), delimiter=",",
               header=",".join(["time"] + names), comments="", fmt="%.17g")
    return path


def test_each_fmu_runs_alone_on_inputs_from_a_csv(pairs, pair_run, tmp_path):
    """FMPy's own simulate_fmu drives each FMU from a CSV of what the other sent in the pair:
    the plant on the controller's commands gives the pair's e_c, the controller on the plant's
    sensor outputs the pair's commands."""
    d, n, h = pairs[3], 2000, 1e-3
    commands = ["u_alpha_1", "u_alpha_2", "u_alpha_3", "beta_dot_cmd_1", "beta_dot_cmd_2", "beta_dot_cmd_3"]
    plant = simulate_fmu(str(d / "tac-plant.fmu"), stop_time=(n - 1) * h, output_interval=h,
                         input=read_csv(str(_csv(tmp_path / "commands.csv", pair_run, commands, n))),
                         output=["e_c"])
    # FMPy records the outputs at 0 and after each step: row k is time k h.
    np.testing.assert_allclose(plant["time"], pair_run["t"][:n], atol=1e-12)
    np.testing.assert_array_equal(plant["e_c"], pair_run["e_c"][:n])
    signals = [m for m in pair_run if m.startswith("in:")]
    assert len(signals) == 34
    table = {m[3:]: pair_run[m] for m in signals} | {"t": pair_run["t"]}
    ctrl = simulate_fmu(str(d / "tac-controller.fmu"), stop_time=(n - 1) * h, output_interval=h,
                        input=read_csv(str(_csv(tmp_path / "signals.csv", table, [m[3:] for m in signals], n))),
                        output=["u_alpha_1", "mode"])
    # The controller's outputs after step k (row k + 1) are the pair's commands of tick k.
    np.testing.assert_array_equal(ctrl["u_alpha_1"][1:], pair_run["u_alpha_1"][: n - 1])
    np.testing.assert_array_equal(ctrl["mode"][1:], pair_run["mode"][: n - 1])


def test_libcosim_runs_the_pair_from_its_system_structure(pairs, native):
    """libcosim's fixed-step algorithm on OspSystemStructure.xml (FMI 2.0 FMUs): e_c within 2 %
    of the native run's over 120 s."""
    CosimExecution = pytest.importorskip("libcosimpy.CosimExecution").CosimExecution
    from libcosimpy.CosimEnums import CosimVariableType
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    log_output_level(CosimLogLevel.WARNING)
    ex = CosimExecution.from_osp_config_file(str(pairs[2] / "OspSystemStructure.xml"))
    plant = ex.slave_index_from_instance_name("plant")
    refs = {v.name.decode(): v.reference for v in ex.slave_variables(plant)}
    n = int(SECONDS * 1000)
    obs = CosimObserver.create_time_series(buffer_size=n + 10)
    ex.add_observer(obs)
    obs.start_time_series(plant, refs["e_c"], CosimVariableType.REAL)
    assert ex.simulate_until(int(SECONDS * 1e9))
    times, _, values = obs.time_series_real_samples(plant, refs["e_c"], from_step=0, sample_count=n)
    t, e_c = np.array(times) * 1e-9, np.array(values)
    assert len(t) >= n - 2 and t[-1] > SECONDS - 0.01
    settle = tomllib.loads((native / "scenario.toml").read_text())["settle"]
    rms = float(np.sqrt(np.mean(e_c[t >= settle] ** 2)))
    native_rms = json.loads((native / "metrics.json").read_text())["e_c"]["norm"]["rms"]
    assert abs(rms / native_rms - 1.0) <= 0.02, (rms, native_rms)


def test_the_fmus_refuse_what_they_cannot_do(pairs):
    """A token that is not the resources', a step that is not the control period, a parameter
    after initialisation: refused with the FMI error status, nothing crashes."""
    from fmpy import extract, read_model_description
    from fmpy.fmi3 import FMU3Slave

    path = str(pairs[3] / "tac-controller.fmu")
    md, unzipped = read_model_description(path), extract(path)
    wrong = FMU3Slave(guid="{tac-controller-0000000000000000}", unzipDirectory=unzipped,
                      modelIdentifier="tac_controller", instanceName="wrong")
    with pytest.raises(Exception):
        wrong.instantiate()
    fmu = FMU3Slave(guid=md.guid, unzipDirectory=unzipped, modelIdentifier="tac_controller", instanceName="c")
    fmu.instantiate()
    vr = {v.name: v.valueReference for v in md.modelVariables}
    fmu.setFloat64([vr["control.gains.kp"]], [12.0])
    fmu.enterInitializationMode(startTime=0.0, stopTime=1.0)
    fmu.exitInitializationMode()
    with pytest.raises(Exception):
        fmu.setFloat64([vr["control.gains.kp"]], [13.0])
    with pytest.raises(Exception):
        fmu.doStep(0.0, 0.002)
    with pytest.raises(Exception):
        fmu.getFloat64([10_000])
    fmu.doStep(0.0, 0.001)
    assert fmu.getFloat64([vr["time"]]) == [0.001]
    fmu.terminate()
    fmu.freeInstance()
