"""From an RAO file to a simulation, its figures and labelled tables.

The ShipX/VERES table of the MSS supply vessel (data/rao/mss-supply/input.re1) replaces the
built-in vessel in the paper's scenario; the run is written as netCDF (xarray) and Parquet
or CSV (pandas), Figs. 8-12 as PNG, and a short summary is printed.

    python examples/rao_to_figures.py --out out/example-rao [--quick]
"""

import argparse
from pathlib import Path

import tac
import tac.plot

ROOT = Path(__file__).resolve().parents[1]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, default=Path("out/example-rao"))
    ap.add_argument("--quick", action="store_true", help="60 s instead of 20 minutes")
    a = ap.parse_args()
    a.out.mkdir(parents=True, exist_ok=True)

    table = tac.RaoTable.from_file(ROOT / "data/rao/mss-supply/input.re1")
    print(table)
    scenario = tac.Scenario.paper().replace({
        "name": "paper, VERES vessel",
        "vessel.rao_file": str(ROOT / "data/rao/mss-supply/input.re1"),
        **({"duration": 60.0} if a.quick else {}),
    })
    result = tac.simulate(scenario)
    m = result.metrics
    print(f"e_c RMS {1e3 * m['e_c']['norm']['rms']:.2f} mm against e_s RMS "
          f"{1e3 * m['e_s']['norm']['rms']:.0f} mm; saturated {m['saturated_time']:.2f} s")

    ds = result.to_xarray()
    ds.to_netcdf(a.out / "run.nc")
    df = result.to_pandas()
    try:
        df.to_parquet(a.out / "run.parquet")
    except ImportError:  # no Parquet engine: CSV, with the units in the header's names
        df.to_csv(a.out / "run.csv")
    # The metrics as one labelled row, with their units.
    flat = tac.flat_metrics(m)
    print("\n".join(f"  {k}: {v} {tac.labels.metric_unit(k)[0]}"
                    for k, v in flat.items() if k.startswith("e_c.norm")))
    for path in tac.plot.save_run_figures(result, a.out, window=(10.0, 60.0) if a.quick else None):
        print("figure:", path)


if __name__ == "__main__":
    main()
