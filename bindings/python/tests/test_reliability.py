"""Hostile use from Python: exceptions from callbacks, Ctrl-C during long calls, and inputs
outside their ranges, each refused with the argument's name."""

import os
import signal
import threading
import time

import numpy as np
import pytest

import tac


def long_run():
    """A run of about a minute of CPU (10^5 s at 1 kHz), metrics only."""
    return tac.Scenario.paper().replace({"duration": 1e5, "output.series_hz": 0.0})


def interrupt_after(seconds):
    """Sends this process SIGINT (Ctrl-C) after `seconds`, from a timer thread."""
    t = threading.Timer(seconds, lambda: os.kill(os.getpid(), signal.SIGINT))
    t.start()
    return t


def test_an_exception_in_progress_ends_the_run_and_propagates():
    calls = []

    def progress(f):
        calls.append(f)
        if len(calls) == 3:
            raise RuntimeError("stop here")

    start = time.monotonic()
    with pytest.raises(RuntimeError, match="stop here"):
        tac.simulate(long_run(), progress=progress)
    assert len(calls) == 3, "the run stopped at the exception"
    assert time.monotonic() - start < 10.0


@pytest.mark.parametrize(
    "call",
    [
        lambda: tac.simulate(long_run()),
        lambda: tac.sweep(long_run(), hs=[1.0, 2.0, 3.0]),
        lambda: tac.saturation_onset(long_run(), hs=[1.0, 2.0]),
        lambda: tac.Workspace.build(tac.Geometry.table4()),
    ],
    ids=["simulate", "sweep", "saturation_onset", "Workspace.build"],
)
def test_ctrl_c_stops_long_calls_within_a_second(call):
    # The handler this test relies on is set here, not inherited: a suite started with SIGINT
    # ignored (a background job of a non-interactive shell, nohup) would otherwise never see
    # the KeyboardInterrupt (regression, issue 31).
    previous = signal.signal(signal.SIGINT, signal.default_int_handler)
    timer = interrupt_after(0.5)
    start = time.monotonic()
    try:
        with pytest.raises(KeyboardInterrupt):
            call()
    finally:
        timer.cancel()
        signal.signal(signal.SIGINT, previous)
    waited = time.monotonic() - start - 0.5
    assert waited < 1.5, f"stopped {waited:.2f} s after Ctrl-C"


def test_inputs_outside_their_ranges_name_the_argument():
    with pytest.raises(tac.TacError, match="alpha_now"):
        tac.Controller(alpha_now=[2.0, 0.3, 0.3])
    with pytest.raises(tac.TacError, match="hs: an empty list"):
        tac.sweep(hs=[])
    with pytest.raises(tac.TacError, match="seeds: an empty list"):
        tac.sweep(hs=[1.0], seeds=[])
    with pytest.raises(tac.TacError, match="hs: an empty list"):
        tac.saturation_onset(hs=[])
    with pytest.raises(tac.TacError, match="threads"):
        tac.sweep(hs=[1.0], threads=0)
    w = tac.Workspace.table4()
    with pytest.raises(TypeError, match="points: element 1"):
        w.contains(np.array([[7.0, None, 0.0]], dtype=object))
    with pytest.raises(TypeError, match="points"):
        w.project([[7.0, None, 0.0]])
    with pytest.raises(tac.TacError, match="points: row 1"):
        w.project([[7.0, 0.0, 0.0], [np.nan, 0.0, 0.0]])
    with pytest.raises(tac.TacError, match="points: row 0"):
        w.signed_distance([[np.inf, 0.0, 0.0]])


def test_a_series_beyond_the_memory_budget_is_refused_up_front():
    start = time.monotonic()
    with pytest.raises(tac.TacError, match="output.series_hz"):
        tac.simulate(tac.Scenario.paper().replace({"duration": 1e6}))
    with pytest.raises(tac.TacError, match="output.series_hz"):
        tac.Simulation(tac.Scenario.paper().replace({"duration": 1e6}))
    assert time.monotonic() - start < 5.0
