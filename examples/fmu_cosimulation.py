"""Co-simulates tac's two FMUs with FMPy: the controller and the plant of one scenario.

    python examples/fmu_cosimulation.py --out out/example-fmu [--fmi 3] [--seconds 120] [--quick]

It writes the pair (`tac fmu pair`: tac-controller.fmu, tac-plant.fmu and the
OspSystemStructure.xml that connects them for libcosim) into --out, validates both FMUs with
FMPy, co-simulates them, writes cosimulation.csv, and compares e_c with `tac simulate` of the
same scenario and seed. The `tac` program is --tac, else $TAC, else `tac` on the PATH, else
this repository's target/release or target/debug build (with libtac_fmu.so beside it:
`cargo build --release -p tac-cli -p tac-fmu`).

The master is Gauss-Seidel at the control period: at each communication point the plant's
sensor outputs go to the controller's inputs (same names, same order), the controller steps
(one control tick on them), its commands go to the plant, and the plant steps. That is the
loop `tac simulate` runs, tick for tick, so the pair's e_c is the native run's. FMI 3.0 or
2.0 FMUs alike.
"""

from __future__ import annotations

import argparse
import ctypes
import json
import os
import shutil
import subprocess
import sys
import tomllib
from pathlib import Path

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave
from fmpy.fmi3 import FMU3Slave
from fmpy.validation import validate_fmu

# (ctype, getter, setter) per variable type; FMI 2.0's Booleans are ints.
_TYPES = {
    "Float64": (ctypes.c_double, "fmi3GetFloat64", "fmi3SetFloat64"),
    "Int32": (ctypes.c_int32, "fmi3GetInt32", "fmi3SetInt32"),
    "UInt32": (ctypes.c_uint32, "fmi3GetUInt32", "fmi3SetUInt32"),
    "Boolean3": (ctypes.c_bool, "fmi3GetBoolean", "fmi3SetBoolean"),
    "Real": (ctypes.c_double, "fmi2GetReal", "fmi2SetReal"),
    "Integer": (ctypes.c_int, "fmi2GetInteger", "fmi2SetInteger"),
    "Boolean2": (ctypes.c_int, "fmi2GetBoolean", "fmi2SetBoolean"),
}


class Fmu:
    """One FMU instance, FMI 2.0 or 3.0, with typed ports of preallocated arrays."""

    def __init__(self, path: str, name: str):
        self.md = read_model_description(path)
        self.v3 = self.md.fmiVersion.startswith("3")
        cls = FMU3Slave if self.v3 else FMU2Slave
        self.fmu = cls(
            guid=self.md.guid,
            unzipDirectory=extract(path),
            modelIdentifier=self.md.coSimulation.modelIdentifier,
            instanceName=name,
        )
        self.fmu.instantiate()
        self.vars = {v.name: v for v in self.md.modelVariables}
        self.step_size = float(self.md.defaultExperiment.stepSize)

    def names(self, causality: str) -> list[str]:
        return [v.name for v in self.md.modelVariables if v.causality == causality]

    def start(self, stop_time: float) -> None:
        if self.v3:
            self.fmu.enterInitializationMode(startTime=0.0, stopTime=stop_time)
        else:
            self.fmu.setupExperiment(startTime=0.0, stopTime=stop_time)
            self.fmu.enterInitializationMode()

    def port(self, names: list[str], arrays: dict | None = None) -> "Port":
        return Port(self, names, arrays)

    def step(self, t: float, h: float) -> None:
        self.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)

    def close(self) -> None:
        self.fmu.terminate()
        self.fmu.freeInstance()


class Port:
    """Variables of one FMU moved as typed ctypes arrays; two ports sharing `arrays` pass
    values from one FMU to the other without a copy."""

    def __init__(self, fmu: Fmu, names: list[str], arrays: dict | None):
        self.fmu, self.groups = fmu, []
        arrays = {} if arrays is None else arrays
        for key in dict.fromkeys(self._key(fmu.vars[n].type, fmu.v3) for n in names):
            members = [n for n in names if self._key(fmu.vars[n].type, fmu.v3) == key]
            ctype, get, set_ = _TYPES[key]
            refs = (ctypes.c_uint32 * len(members))(*[fmu.vars[n].valueReference for n in members])
            values = arrays.setdefault(key, (ctype * len(members))())
            self.groups.append((members, refs, values, getattr(fmu.fmu, get), getattr(fmu.fmu, set_)))
        self.arrays = arrays

    @staticmethod
    def _key(t: str, v3: bool) -> str:
        return t + ("3" if v3 else "2") if t == "Boolean" else t

    def _args(self, refs, values):
        n = len(refs)
        return (self.fmu.fmu.component, refs, n, values) + ((n,) if self.fmu.v3 else ())

    def get(self) -> None:
        for _, refs, values, get, _ in self.groups:
            get(*self._args(refs, values))

    def set(self) -> None:
        for _, refs, values, _, set_ in self.groups:
            set_(*self._args(refs, values))

    def values(self) -> dict[str, float]:
        return {m: float(v[i]) for members, _, v, _, _ in self.groups for i, m in enumerate(members)}


def cosimulate(controller: str, plant: str, stop_time: float, record=("e_c", "e_s"),
               signals: bool = False) -> dict:
    """Runs the pair from 0 to `stop_time` s; the plant's `record` outputs, the controller's
    commands and mode at each communication point (before its step), as numpy arrays; with
    `signals`, the controller's inputs too (named "in:<name>")."""
    c, p = Fmu(controller, "controller"), Fmu(plant, "plant")
    h = c.step_size
    inputs = c.names("input")
    commands = [n for n in c.names("output") if n in p.vars and p.vars[n].causality == "input"]
    shared: dict = {}
    plant_out, ctrl_in = p.port(inputs, shared), c.port(inputs, shared)
    links: dict = {}
    ctrl_out, plant_in = c.port(commands, links), p.port(commands, links)
    watched, mode = p.port(list(record)), c.port(["mode"])
    n = int(round(stop_time / h))
    rows = {name: np.empty(n) for name in (*record, *commands, "mode")}
    if signals:
        rows |= {f"in:{name}": np.empty(n) for name in inputs}
    p.start(stop_time)
    c.start(stop_time)
    p.fmu.exitInitializationMode()
    c.fmu.exitInitializationMode()
    for k in range(n):
        t = k * h
        plant_out.get()
        ctrl_in.set()
        if signals:
            for name, value in ctrl_in.values().items():
                rows[f"in:{name}"][k] = value
        watched.get()
        for name, value in watched.values().items():
            rows[name][k] = value
        c.step(t, h)
        ctrl_out.get()
        mode.get()
        for name, value in ctrl_out.values().items():
            rows[name][k] = value
        rows["mode"][k] = mode.values()["mode"]
        plant_in.set()
        p.step(t, h)
    c.close()
    p.close()
    rows["t"] = np.arange(n) * h
    return rows


def find_tac(given: str | None) -> Path:
    """The `tac` program: given, $TAC, on the PATH, or this repository's build."""
    root = Path(__file__).resolve().parents[1]
    for c in (given, os.environ.get("TAC"), shutil.which("tac"),
              root / "target/release/tac", root / "target/debug/tac"):
        # A build of this repository's needs the FMU library beside it.
        if c and Path(c).is_file() and (Path(c).parent / "libtac_fmu.so").is_file():
            return Path(c)
    raise SystemExit("no `tac` program: give --tac, or `cargo build --release -p tac-cli -p tac-fmu`")


def rms(x: np.ndarray) -> float:
    return float(np.sqrt(np.mean(x**2)))


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, default=Path("out/example-fmu"))
    ap.add_argument("--fmi", type=int, choices=(2, 3), default=3)
    ap.add_argument("--seconds", type=float, default=120.0)
    ap.add_argument("--quick", action="store_true", help="a 20 s run")
    ap.add_argument("--tac", help="the tac program")
    a = ap.parse_args()
    seconds = 20.0 if a.quick else a.seconds
    tac = find_tac(a.tac)
    a.out.mkdir(parents=True, exist_ok=True)
    # The plant's scenario lasts a tick beyond the run, so its last step has a tick to sense.
    subprocess.run([tac, "fmu", "pair", "--fmi", str(a.fmi), "--duration", str(seconds + 1.0),
                    "--out", a.out], check=True)
    controller, plant = a.out / "tac-controller.fmu", a.out / "tac-plant.fmu"
    for fmu in (controller, plant):
        problems = validate_fmu(str(fmu))
        print(f"{fmu.name}: FMPy's validation: {len(problems)} problems", *problems, sep="\n  ")
        if problems:
            return 1
    run = cosimulate(str(controller), str(plant), seconds)
    names = [n for n in run if n != "t" and not n.startswith("in:")]
    np.savetxt(a.out / "cosimulation.csv", np.column_stack([run["t"]] + [run[n] for n in names]),
               delimiter=",", header=",".join(["t"] + names), comments="", fmt="%.17g")
    subprocess.run([tac, "simulate", "--duration", str(seconds), "--quiet", "--no-figures",
                    "--out", a.out / "native"], check=True, stdout=subprocess.DEVNULL)
    native = json.loads((a.out / "native/metrics.json").read_text())
    settle = tomllib.loads((a.out / "native/scenario.toml").read_text())["settle"]
    keep = run["t"] >= settle
    pair, alone = rms(run["e_c"][keep]), native["e_c"]["norm"]["rms"]
    print(f"FMI {a.fmi}.0 pair (FMPy, Gauss-Seidel at {run['t'][1]:g} s): e_c RMS {pair * 1e3:.3f} mm "
          f"over {settle:g}-{seconds:g} s; tac simulate: {alone * 1e3:.3f} mm "
          f"(ratio {pair / alone:.6f}); e_s RMS {rms(run['e_s'][keep]) * 1e3:.1f} mm")
    return 0 if abs(pair / alone - 1.0) <= 0.02 else 1


if __name__ == "__main__":
    sys.exit(main())
