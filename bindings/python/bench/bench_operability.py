"""The time-domain part of an operability study on a real dask.distributed.LocalCluster with
one worker process and with two, the same study and seeds, timed in the same run; prints the
medians and the speed-up, and checks that both give the same table as the local run. The
baseline on two workers is the search a user would write with rounds (`client.map` the pending
runs, `client.gather` them, record, repeat), against tac's, which submits each run as soon as
the search needs it.

    python bindings/python/bench/bench_operability.py [--repeats N]

Each worker is a process with one thread (the simulations release the GIL, but one thread
per worker keeps the comparison one core against two). The screen runs on the client and is
timed apart: it is the same for both.
"""

from __future__ import annotations

import argparse
import statistics
import time

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--repeats", type=int, default=3)
args = parser.parse_args()

import tac  # noqa: E402
from dask.distributed import Client, LocalCluster  # noqa: E402

STUDY = dict(
    scenario=tac.Scenario.paper().replace({"duration": 310.0}),
    scatter=tac.ScatterDiagram.dnv_north_atlantic(),
    relative_headings_deg=[90.0, 135.0, 180.0],
    criteria=["e_c_max<=0.05", "exit_probability<=0.05"],
    seeds=[1, 2],
)


def in_rounds(client: Client) -> dict:
    """The baseline: the search in synchronous rounds."""
    study = tac.OperabilityStudy(STUDY["scenario"], STUDY["scatter"],
                                 STUDY["relative_headings_deg"], STUDY["criteria"],
                                 STUDY["seeds"])
    study.screen()
    while probes := study.pending():
        scenarios = [study.probe_scenario(c, s) for c, s in probes]
        study.record(probes, client.gather(client.map(tac.simulate_metrics_json, scenarios,
                                                      pure=False)))
    import json
    return json.loads(study.result_json())


def timed_on(workers: int, rounds: bool = False) -> tuple[float, dict]:
    times = []
    table: dict = {}
    with LocalCluster(
        n_workers=workers, threads_per_worker=1, processes=True, dashboard_address="127.0.0.1:0"
    ) as cluster, Client(cluster) as client:
        client.run(lambda: __import__("tac"))  # import on every worker before timing
        for _ in range(args.repeats):
            start = time.perf_counter()
            table = in_rounds(client) if rounds else tac.operability.run(**STUDY,
                                                                          client=client).table
            times.append(time.perf_counter() - start - table["screen_seconds"])
    return statistics.median(times), table


if __name__ == "__main__":
    local = tac.operability.run(**STUDY).table
    one, t1 = timed_on(1)
    two, t2 = timed_on(2)
    rounds, t3 = timed_on(2, rounds=True)
    strip = lambda t: {k: v for k, v in t.items() if k != "screen_seconds"}  # noqa: E731
    assert strip(t1) == strip(local) == strip(t2) == strip(t3), \
        "distributed tables differ from the local one"
    print(
        f"operability on Dask: {local['runs']} runs of 310 s in {len(local['cells'])} cells; "
        f"time-domain part 1 worker {one:.2f} s, 2 workers {two:.2f} s (medians of {args.repeats}), "
        f"speed-up {one / two:.2f}x; 2 workers in synchronous rounds {rounds:.2f} s "
        f"({rounds / two:.2f}x tac's time); tables equal to the local run"
    )
