"""Every public class pickles exactly and compares by value; stateful ones (Controller,
Simulation, OperabilityStudy) carry on from the pickled state as the original does."""

import inspect
import json
import pickle

import numpy as np
import pytest

import tac


def roundtrip(x):
    back = pickle.loads(pickle.dumps(x))
    assert back == x and not (back != x)
    return back


def test_every_public_class_defines_pickling_and_equality():
    for name in tac.__all__:
        cls = getattr(tac, name)
        if not inspect.isclass(cls) or issubclass(cls, BaseException):
            continue
        if cls.__module__ == "tac._tac":  # Rust classes: pickled by their own state
            assert cls.__reduce__ is not object.__reduce__, name
        assert cls.__eq__ is not object.__eq__, name
    pickle.loads(pickle.dumps(tac.Operability({"cells": []})))  # the Python dataclass


def test_value_classes():
    roundtrip(tac.Geometry.table4())
    crane = roundtrip(tac.Crane.table4())
    assert crane != tac.Crane.from_dimensions(-20.0, 3.0, 3.0, 19.2, 9.6)
    roundtrip(tac.Crane.from_dimensions(-20.0, 3.0, 3.0, 19.2, 9.6))
    ws = roundtrip(tac.Workspace.table4())
    np.testing.assert_array_equal(ws.vertices, tac.Workspace.table4().vertices)
    roundtrip(tac.RaoTable.supply_vessel())
    roundtrip(tac.SeaState(2.0, 8.0, heading_deg=30.0, spreading_s=5.0))
    roundtrip(tac.Scenario.paper())
    roundtrip(tac.ScatterDiagram.dnv_north_atlantic())


def test_controller_carries_on_identically():
    c = tac.Controller()
    eta = np.array([0.1, -0.2, 0.3, 0.02, -0.01, 0.005])
    nu = np.zeros(6)
    alpha = tac.Geometry.table4().ipk(tac.Controller.home())
    for k in range(300):
        alpha = c.step(eta * np.sin(0.01 * k), nu, alpha)["u_alpha"]
    back = roundtrip(c)
    assert back.mode == c.mode
    for k in range(300, 400):
        a = c.step(eta * np.sin(0.01 * k), nu, alpha)
        b = back.step(eta * np.sin(0.01 * k), nu, alpha)
        np.testing.assert_array_equal(a["u_alpha"], b["u_alpha"])
        alpha = a["u_alpha"]
    assert back == c
    assert tac.Controller() != c


def test_simulation_carries_on_identically():
    s = tac.Simulation(tac.Scenario.paper().replace({"duration": 3.0, "settle": 1.0}))
    for _ in range(1234):
        s.step()
    back = roundtrip(s)
    assert back.progress == s.progress == (1234, 3000)
    while (a := s.step()) is not None:
        b = back.step()
        np.testing.assert_array_equal(a["p_c_n"], b["p_c_n"])
        assert a["e_c"] == b["e_c"]
    assert back.step() is None
    assert back.finish() == s.finish()


def test_a_half_done_study_resumes_elsewhere():
    scatter = tac.ScatterDiagram(hs=[1.0, 2.0, 3.0], period_s=[9.0],
                                 occurrence=[[1.0], [1.0], [1.0]])
    s = tac.Scenario.paper().replace({"duration": 30.0, "settle": 10.0})
    study = tac.OperabilityStudy(s, scatter, [135.0], ["e_c_max<=0.02"], [1])
    roundtrip(study)
    study.screen()
    pending = study.pending()
    assert pending
    first = pending[:1]
    results = [tac.simulate_metrics_json(study.probe_scenario(*p)) for p in first]
    study.record(first, results)
    back = roundtrip(study)
    while (todo := study.pending()):
        assert back.pending() == todo
        r = [tac.simulate_metrics_json(study.probe_scenario(*p)) for p in todo]
        study.record(todo, r)
        back.record(todo, r)
    def table(study):  # the study's own timing aside
        return {k: v for k, v in json.loads(study.result_json()).items() if "seconds" not in k}

    assert table(back) == table(study)


def test_a_study_keeps_its_search_rate_through_a_pickle():
    scatter = tac.ScatterDiagram(hs=[1.0, 2.0], period_s=[9.0], occurrence=[[1.0], [1.0]])
    s = tac.Scenario.paper().replace({"duration": 30.0, "settle": 10.0})
    study = tac.OperabilityStudy(s, scatter, [135.0], ["e_c_max<=0.02"], [1],
                                 search_rate_hz=250.0)
    back = roundtrip(study)
    assert back.probe_scenario(0, 1).to_dict()["control"]["rate_hz"] == 250.0
    assert back != tac.OperabilityStudy(s, scatter, [135.0], ["e_c_max<=0.02"], [1])
