"""The time-domain part of an operability study on a real dask.distributed.LocalCluster with
one worker process and with two, the same study and seeds, timed in the same run; prints the
medians and the speed-up, and checks that both give the same table as the local run.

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
    headings_deg=[90.0, 135.0, 180.0],
    criteria=["e_c_max<=0.05", "exit_probability<=0.05"],
    seeds=[1, 2],
)


def timed_on(workers: int) -> tuple[float, dict]:
    times = []
    table: dict = {}
    with LocalCluster(
        n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None
    ) as cluster, Client(cluster) as client:
        client.run(lambda: __import__("tac"))  # import on every worker before timing
        for _ in range(args.repeats):
            start = time.perf_counter()
            r = tac.operability.run(**STUDY, client=client)
            times.append(time.perf_counter() - start - r.table["screen_seconds"])
            table = r.table
    return statistics.median(times), table


if __name__ == "__main__":
    local = tac.operability.run(**STUDY).table
    one, t1 = timed_on(1)
    two, t2 = timed_on(2)
    strip = lambda t: {k: v for k, v in t.items() if k != "screen_seconds"}  # noqa: E731
    assert strip(t1) == strip(local) == strip(t2), "distributed tables differ from the local one"
    print(
        f"operability on Dask: {local['runs']} runs of 310 s in {len(local['cells'])} cells; "
        f"time-domain part 1 worker {one:.2f} s, 2 workers {two:.2f} s (medians of {args.repeats}), "
        f"speed-up {one / two:.2f}x; tables equal to the local run"
    )
