"""From a Capytaine dataset to a site's operability on a Dask cluster, and back from the netCDF.

A notebook in cells (``# %%``: run it in Jupyter, VS Code or as a script): Capytaine computes a
40 m x 12 m box barge; its RAO table goes into a scenario in memory (``Scenario.with_rao``: no
file, the table travels with the scenario to every worker); a small operability study runs on
a ``dask.distributed.LocalCluster``; its result goes to netCDF with the full scenario in the
attributes, and ``Scenario.from_dataset`` rebuilds the scenario from that file alone, whose
run and study give the same figures again.

    python examples/barge_operability.py --out out/example-barge [--quick]

A script that starts a LocalCluster of processes must guard its work with
``if __name__ == "__main__":`` (the workers import the script): without it Dask fails with
"Nanny failed to start".
"""

# %% The hull: Capytaine's boundary elements
import argparse
import warnings
from pathlib import Path

import numpy as np
import xarray as xr

import tac
from capytaine_hull import barge  # the same hull (this folder is on the path of its scripts)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, default=Path("out/example-barge"))
    ap.add_argument("--quick", action="store_true",
                    help="10 frequencies, 2 x 2 sea states, 2 headings, 1 seed, 130 s runs")
    a = ap.parse_args()
    a.out.mkdir(parents=True, exist_ok=True)

    # Capytaine's directions 0-180 deg (its sense: travelling from +x towards port) cover one
    # side; mirror=True completes the other (without it tac warns of the gap at beam seas).
    omega = np.linspace(0.25, 2.2, 10 if a.quick else 30)
    ds = barge(omega, [0.0, 45.0, 90.0, 135.0, 180.0])
    table = tac.RaoTable.from_capytaine(ds, mirror=True)  # its coefficients, solved by Capytaine
    print(table)

    # %% A scenario that carries the table
    # Above the table's 2.2 rad/s (waves shorter than 13 m) the barge barely moves: "zero" is
    # the physics there, and every result records that it applied, and where.
    scenario = tac.Scenario.paper().replace({
        "name": "paper, Capytaine barge",
        "duration": 130.0 if a.quick else 610.0,
    }).with_rao(table, rao_extrapolation="zero")
    print(scenario)

    # %% The site and the study on a Dask LocalCluster
    from dask.distributed import Client, LocalCluster

    if a.quick:
        site = tac.ScatterDiagram([1.0, 2.0], [9.0, 11.0], [[3.0, 2.0], [2.0, 1.0]], kind="tp",
                                  source="two-by-two test site")
        headings, seeds = [135.0, 180.0], [1]
    else:
        site = tac.ScatterDiagram.dnv_north_atlantic(hs=[0.5, 1.5, 2.5, 3.5, 4.5],
                                                     tz_s=[6.5, 7.5, 8.5, 9.5])
        headings, seeds = [90.0, 135.0, 180.0], [1, 2]
    with warnings.catch_warnings(record=True) as said, \
            LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                         dashboard_address="127.0.0.1:0") as cluster, Client(cluster) as client:
        warnings.simplefilter("always", tac.TacWarning)
        study = tac.operability.run(scenario, site, relative_headings_deg=headings,
                                    criteria={"e_c_max": 0.05, "exit_probability": 0.05},
                                    seeds=seeds, client=client)
    for w in said:
        print(f"tac says: {w.message}")
    print(study)
    for h, p in zip(study.relative_headings_deg, study.percent_operable):
        print(f"heading {h:5.0f} deg: {p:5.1f} % of the time operable")

    # %% The result as netCDF, and the scenario rebuilt from that file alone
    path = a.out / "barge_operability.nc"
    study.to_xarray().to_netcdf(path)
    with xr.open_dataset(path) as back:
        again = tac.Scenario.from_dataset(back)
        back = back.load()
    assert again == scenario, "the netCDF carries the whole scenario, RAO table included"
    print(f"from {path.name}: {again}")

    # The rebuilt scenario runs like the one in memory, and its study (site, criteria and
    # seeds from the same file) gives the same table.
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", tac.TacWarning)  # the notice is in the metrics
        first, second = tac.simulate(scenario), tac.simulate(again)
    assert first.metrics == second.metrics
    m = second.metrics
    print(f"re-run of the base scenario (H_s {m['hs']:g} m, T_p {m['tp']:g} s): e_c RMS "
          f"{1e3 * m['e_c']['norm']['rms']:.2f} mm, saturated {m['saturated_time']:.1f} s, the "
          f"same to the last bit; its RAO notice: {m['rao_notice']['above']['count']} "
          "components above the table")
    kind = "tp" if "tp_s" in back.coords else "tz"
    site_again = tac.ScatterDiagram(list(back.hs.values), list(back[f"{kind}_s"].values),
                                    back.probability.values.tolist(), kind=kind,
                                    source=back.attrs["site"])
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", tac.TacWarning)  # said above
        rerun = tac.operability.run(again, site_again,
                                    relative_headings_deg=list(back.relative_heading_deg.values),
                                    criteria=back.attrs["criteria"].split(", "),
                                    seeds=[int(s) for s in back.attrs["seeds"].split()])
    same = rerun.table["cells"] == study.table["cells"]
    print(f"the study re-run from the file: {rerun.runs} simulations, "
          f"{'the same cells' if same else 'DIFFERENT cells'}")
    assert same
    study.to_dataframe().to_csv(a.out / "cells.csv", index=False)
    print(f"wrote {path} and {a.out / 'cells.csv'}")


if __name__ == "__main__":
    main()
