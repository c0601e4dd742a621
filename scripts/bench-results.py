#!/usr/bin/env python3
"""Print criterion's medians as a Markdown table, with the machine they were measured on.

Usage: cargo bench -p tac-benches --bench kinematics && python3 scripts/bench-results.py
Reads target/criterion/<group>/<bench>/new/estimates.json (standard library only).
"""
import datetime
import json
import pathlib
import platform
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
CRITERION = ROOT / "target" / "criterion"
# A full `cargo bench -p tac-benches` takes about 12 minutes; results more than this much older
# than the newest are not from the same run.
STALE_SECONDS = 6 * 3600


def cpu_model() -> str:
    try:
        for line in pathlib.Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown"


def command(*args: str) -> str:
    try:
        return subprocess.run(args, capture_output=True, text=True, check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "unknown"


def main() -> int:
    rows = []
    # Grouped benchmarks sit two levels deep, ungrouped ones one level.
    found = sorted(CRITERION.glob("*/*/new/estimates.json")) + sorted(CRITERION.glob("*/new/estimates.json"))
    # criterion never deletes a result: one far older than the newest is from a benchmark
    # renamed or removed since (or not re-run), and is left out, saying so.
    newest = max((est.stat().st_mtime for est in found), default=0.0)
    stale = [est for est in found if newest - est.stat().st_mtime > STALE_SECONDS]
    for est in stale:
        print(f"left out, {(newest - est.stat().st_mtime) / 3600:.1f} h older than the newest result: "
              f"{est.parent.parent.relative_to(CRITERION)}", file=sys.stderr)
    for est in (e for e in found if e not in stale):
        data = json.loads(est.read_text())
        bench = est.parent.parent
        group = bench.parent.name if bench.parent != CRITERION else "-"
        median = data["median"]
        rows.append((group, bench.name, median["point_estimate"],
                     median["confidence_interval"]["lower_bound"],
                     median["confidence_interval"]["upper_bound"]))
    if not rows:
        print("no criterion results under target/criterion: run cargo bench first", file=sys.stderr)
        return 1
    print(f"Measured {datetime.date.today().isoformat()} on: {cpu_model()}, "
          f"{command('nproc')} cores, {command('rustc', '--version')}, {platform.system()} "
          f"{platform.release()}.\n")
    print("| group | benchmark | median (ns) | 95% CI of median (ns) |")
    print("|---|---|---:|---|")
    for group, name, med, lo, hi in rows:
        print(f"| {group} | {name} | {med:.1f} | {lo:.1f} .. {hi:.1f} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
