"""The simulator from Python: scenarios (TOML, dict overrides, validation), runs, sweeps and
the saturation onset."""

import numpy as np
import pytest

import tac


def short(**changes):
    base = {"duration": 30.0, "control.rate_hz": 500.0, "sea.frequencies": 80}
    base.update(changes)
    return tac.Scenario.paper().replace(base)


def test_calm_sea_is_still():
    r = tac.simulate(short(**{"sea.hs": 0.0}))
    m = r.metrics
    assert m["e_c"]["norm"]["max"] < 1e-9 and m["e_s"]["norm"]["max"] < 1e-9


def test_run_series_and_metrics_agree():
    r = tac.simulate(short(**{"sea.hs": 2.0, "duration": 60.0}))
    s, m = r.series, r.metrics
    n = s["t"].size
    assert n == 3000 and s["eta"].shape == (n, 6) and len(s["mode"]) == n
    assert set(r.units) >= {"t", "eta", "e_c", "e_s"}
    # e_c is the distance of p_c^n from the target, recomputed here.
    assert np.allclose(np.linalg.norm(s["p_d_n"] - s["p_c_n"], axis=1), s["e_c"], atol=1e-12)
    late = s["t"] >= 10.0
    assert np.sqrt((s["e_s"][late] ** 2).mean()) == pytest.approx(m["e_s"]["norm"]["rms"], rel=0.02)
    assert m["e_c"]["norm"]["rms"] < 0.05 * m["e_s"]["norm"]["rms"]
    assert m["non_finite_commands"] == 0 and m["unreachable_commands"] == 0


def test_reproducible_and_progress():
    seen = []
    a = tac.simulate(short(**{"sea.hs": 1.5}), progress=seen.append)
    b = tac.simulate(short(**{"sea.hs": 1.5}))
    assert a.metrics == b.metrics
    assert seen[-1] == 1.0 and len(seen) > 10


def test_scenario_round_trip_and_validation(tmp_path):
    s = tac.Scenario.paper()
    assert tac.Scenario.from_toml(s.to_toml()).to_dict() == s.to_dict()
    path = tmp_path / "s.toml"
    path.write_text('name = "x"\n[sea]\nhs = 2.5\n')
    f = tac.Scenario.from_file(path)
    assert f.name == "x" and f.to_dict()["sea"]["hs"] == 2.5
    with pytest.raises(tac.TacError, match="sea.hs"):
        s.replace({"sea.hs": 40.0})
    with pytest.raises(tac.TacError, match="sea.hight"):
        s.replace({"sea.hight": 1.0})
    with pytest.raises(KeyError, match="nosuch"):
        s.replace({"nosuch.key": 1.0})
    with pytest.raises(TypeError, match="duration"):
        s.replace({"duration": object()})
    faults = s.replace({"faults": [{"kind": "nan", "start": 1.0, "duration": 2.0}]})
    assert faults.to_dict()["faults"][0]["kind"] == "nan"


def test_sweep_and_onset():
    base = short(**{"duration": 60.0})
    rows = tac.sweep(base, hs=[1.0, 2.0], seeds=[1, 2], threads=2)
    assert [(r["hs"], r["seed"]) for r in rows] == [(1.0, 1), (2.0, 1), (1.0, 2), (2.0, 2)]
    assert rows[0]["e_s"]["norm"]["rms"] < rows[1]["e_s"]["norm"]["rms"]
    o = tac.saturation_onset(base, hs=[3.0, 6.0], tolerance=0.5)
    lo, hi = o["bracket"]
    assert 3.0 <= lo < hi <= 6.0 and hi - lo <= 0.5
    clean = [r for r in o["runs"] if r["hs"] <= lo]
    assert all(r["saturated_time"] == 0.0 for r in clean)
    with pytest.raises(tac.TacError, match="increasing"):
        tac.saturation_onset(base, hs=[2.0, 1.0])


def test_stepping_the_loop_gives_what_simulate_gives():
    sc = short(**{"sea.hs": 2.0, "duration": 12.0})
    sim = tac.Simulation(sc)
    ticks = []
    while (tick := sim.step()) is not None:
        ticks.append(tick)
    done, total = sim.progress
    assert done == total == len(ticks) == 6000
    stepped, whole = sim.finish(), tac.simulate(sc)
    assert stepped.metrics == whole.metrics
    for k in ("t", "e_c", "p_c_n", "faults"):
        assert np.array_equal(stepped.series[k], whole.series[k])
    # One tick's e_c is the distance of the TCP from its target.
    last = ticks[-1]
    assert np.linalg.norm(last["p_d_n"] - last["p_c_n"]) == pytest.approx(last["e_c"], abs=1e-12)
    assert last["mode"] == "compensating"
    # A tick's dict has every recorded column (from the one column table), with the values the
    # series recorded for that tick.
    names = [q["name"] for q in tac.series_quantities()]
    assert list(last) == ["k", *names]
    every = round(stepped.series["t"][1] / ticks[1]["t"])  # control ticks per series sample
    for row, tick in enumerate(ticks[::every]):
        for name in names:
            got, want = tick[name], stepped.series[name][row]
            assert np.array_equal(np.asarray(got), np.asarray(want)), (row, name)


def test_scenario_file_paths_start_from_the_file(tmp_path):
    (tmp_path / "sub").mkdir()
    motion = tmp_path / "sub" / "m.csv"
    motion.write_text("t,x,y,z,phi,theta,psi,u,v,w,p,q,r\n0,0,0,0,0,0,0,0,0,0,0,0,0\n20,0,0,0,0,0,0,0,0,0,0,0,0\n")
    f = tmp_path / "sub" / "s.toml"
    f.write_text('duration = 5.0\nsettle = 1.0\n[vessel]\nmotion_file = "m.csv"\n')
    r = tac.simulate(tac.Scenario.from_file(f))
    assert r.metrics["e_s"]["norm"]["max"] < 1e-9


def test_crane_in_the_loop():
    """The crane's joints share the compensation: a smaller error than the TAC alone, the
    crane's series and metrics, no joint over its limits."""
    changes = {"sea.hs": 4.0, "duration": 60.0}
    alone = tac.simulate(short(**changes))
    crane = tac.simulate(short(**changes, **{"crane.in_loop": True}))
    m = crane.metrics["crane"]
    assert m["in_loop"] and m["over_limit"] == 0 and max(m["rate_use"]) <= 1.0 + 1e-9
    assert not alone.metrics["crane"]["in_loop"]
    assert crane.metrics["e_c"]["norm"]["rms"] < alone.metrics["e_c"]["norm"]["rms"]
    n = crane.series["t"].size
    assert crane.series["beta_dot"].shape == (n, 3) and crane.series["beta"].shape == (n, 3)
    assert np.abs(crane.series["beta_dot"]).max() > 0.0
    assert np.abs(alone.series["beta_dot"]).max() == 0.0
    with pytest.raises(tac.TacError, match="crane.rate_limit_deg_s"):
        short(**{"crane.rate_limit_deg_s": [9.0, 6.0, 0.0]})


def test_suspended_load_and_anti_sway():
    """A load on 20 m of wire: its series and metrics, and the load-aware mode damping a
    5 degree sway."""
    changes = {"sea.hs": 0.0, "duration": 40.0, "load": {"initial_sway_deg": [5.0, 0.0]}}
    plain = tac.simulate(short(**changes))
    aware = tac.simulate(short(**changes, **{"control.anti_sway": True}))
    for r in (plain, aware):
        assert r.metrics["load"]["present"] and r.series["load_n"].shape == (r.series["t"].size, 3)
    late = aware.series["t"] > 25.0
    assert np.degrees(np.abs(aware.series["sway"][late])).max() < 0.5
    assert np.degrees(np.abs(plain.series["sway"][late])).max() > 2.0
    with pytest.raises(tac.TacError, match="control.anti_sway"):
        short(**{"control.anti_sway": True})


def test_replace_errors_name_the_callers_key_not_an_internal_line():
    s = tac.Scenario.paper()
    with pytest.raises(tac.TacError) as e:
        s.replace({"sea.hs": 40.0})
    assert str(e.value) == "Scenario.replace: scenario key `sea.hs`: hs = 40 is outside [0, 30]"
    with pytest.raises(tac.TacError, match=r"^Scenario.replace: scenario key `sea.torsethaugen`: unknown field"):
        s.replace({"sea.torsethaugen": 1.0})
