#!/usr/bin/env python3
"""Compares two `tac operability` output folders against the tolerances of issue 34: the
limiting H_s per heading and period within one H_s bin everywhere and equal in at least 95 %
of the columns, the percent operable per heading within 2 points. Standard library only.

    python3 scripts/compare-operability.py REFERENCE_DIR CANDIDATE_DIR

Prints the columns that differ, the counts and the per-heading table of both; exits 1 when a
tolerance is not met.
"""

import csv
import json
import sys
from pathlib import Path


def limits(folder: Path) -> dict:
    with open(folder / "limits.csv", newline="") as f:
        rows = list(csv.reader(f))
    head, body = rows[0], rows[1:]
    period = head[1]
    return {
        (float(r[0]), float(r[1])): (float(r[2]) if r[2] else None) for r in body
    }, period


def main() -> int:
    if len(sys.argv) != 3:
        print(__doc__)
        return 2
    ref_dir, new_dir = Path(sys.argv[1]), Path(sys.argv[2])
    (ref, period), (new, _) = limits(ref_dir), limits(new_dir)
    if ref.keys() != new.keys():
        print("the folders cover different headings or periods")
        return 1
    hs = json.loads((ref_dir / "operability.json").read_text())["hs"]
    bin_of = {h: i for i, h in enumerate(hs)}

    def index(h):
        return -1 if h is None else bin_of[h]

    differ = [(k, ref[k], new[k]) for k in ref if ref[k] != new[k]]
    worst = max((abs(index(a) - index(b)) for _, a, b in differ), default=0)
    exact = 100.0 * (len(ref) - len(differ)) / len(ref)
    for (heading, p), a, b in differ:
        print(f"  heading {heading:5.0f} deg, {period} {p:4.1f}: limit H_s {a} -> {b}")
    a_json = json.loads((ref_dir / "operability.json").read_text())
    b_json = json.loads((new_dir / "operability.json").read_text())
    pa, pb = a_json["percent_operable"], b_json["percent_operable"]
    gap = max(abs(x - y) for x, y in zip(pa, pb))
    print("heading_deg  reference_%  candidate_%")
    for h, x, y in zip(a_json["headings_deg"], pa, pb):
        print(f"{h:11.0f}  {x:11.1f}  {y:11.1f}")
    print(
        f"columns: {len(ref)}, equal {exact:.1f} %, largest difference {worst} bin(s); "
        f"percent operable: largest difference {gap:.2f} points; runs {a_json['runs']} -> "
        f"{b_json['runs']}, simulated {a_json['simulated_seconds']:.0f} s -> "
        f"{b_json['simulated_seconds']:.0f} s"
    )
    ok = worst <= 1 and exact >= 95.0 and gap <= 2.0
    print("within the tolerances" if ok else "OUTSIDE the tolerances")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
