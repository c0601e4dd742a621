"""An operability question: at a site, at which headings and up to which sea states can the
TAC alone keep e_c within 50 mm, and for what share of the time?

The site is DNV-RP-C205's North Atlantic joint model (a small part of it with --quick); the
screen decides most cells in the frequency domain and the simulations settle the rest. The
table goes to CSV and netCDF through xarray, the figures to PNG.

    python examples/operability_question.py --out out/example-operability [--quick]
"""

import argparse
from pathlib import Path

import tac
import tac.plot


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, default=Path("out/example-operability"))
    ap.add_argument("--quick", action="store_true", help="4 headings, 2 minutes a run, 1 seed")
    a = ap.parse_args()
    a.out.mkdir(parents=True, exist_ok=True)

    scenario = tac.Scenario.paper()
    if a.quick:
        scenario = scenario.replace({"duration": 130.0})
        site = tac.ScatterDiagram.dnv_north_atlantic(hs=[0.5, 1.5, 2.5, 3.5], tz_s=[6.5, 8.5])
        headings, seeds = [90.0, 150.0, 180.0, 270.0], [1]
    else:
        site = tac.ScatterDiagram.dnv_north_atlantic()
        headings, seeds = list(range(0, 360, 30)), [1, 2, 3]
    result = tac.operability.run(scenario, site, relative_headings_deg=headings,
                             criteria=["e_c_max<=0.05", "exit_probability<=0.05"], seeds=seeds)
    for h, p in zip(result.relative_headings_deg, result.percent_operable):
        print(f"heading {h:5.0f} deg: {p:5.1f} % of the time operable")
    ds = result.to_xarray()
    ds.to_netcdf(a.out / "operability.nc")
    result.to_dataframe().to_csv(a.out / "cells.csv")
    tac.plot.operability_figure(result).savefig(a.out / "operability.png", dpi=90)
    tac.plot.polar_figure(result).savefig(a.out / "polar.png", dpi=90)
    print(f"{result.runs} simulations; wrote {a.out}")


if __name__ == "__main__":
    main()
