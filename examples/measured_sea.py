"""A measured or hindcast sea: a directional spectrum (wavespectra) instead of a formula.

A bimodal sea, swell from the west and wind sea from the north-east, is built with
wavespectra's own constructors (as a buoy or a wave model would deliver it), turned into a
tac sea state (Hz to rad/s, coming-from degrees to the direction of travel, per degree to per
radian), and run in the paper's scenario; its steepness is checked against DNV's limit.

    python examples/measured_sea.py --out out/example-sea [--quick]
"""

import argparse
from pathlib import Path

import numpy as np
from wavespectra.construct.direction import cartwright
from wavespectra.construct.frequency import jonswap

import tac


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, default=Path("out/example-sea"))
    ap.add_argument("--quick", action="store_true", help="a 60 s run")
    a = ap.parse_args()
    a.out.mkdir(parents=True, exist_ok=True)

    freq = np.linspace(0.03, 0.4, 75)
    dirs = np.arange(0.0, 360.0, 10.0)
    swell = jonswap(freq=freq, fp=0.07, hs=1.5, gamma=5.0) * cartwright(dir=dirs, dm=270.0, dspr=15.0)
    wind = jonswap(freq=freq, fp=0.16, hs=1.8) * cartwright(dir=dirs, dm=45.0, dspr=30.0)
    efth = (swell + wind).rename("efth")
    print(f"wavespectra: Hs {float(efth.spec.hs()):.2f} m, Tp {float(efth.spec.tp()):.1f} s")
    sea = tac.SeaState.from_wavespectra(efth)
    s, limit = sea.steepness()
    print(f"tac: {sea}; steepness 1/{1 / s:.0f} (DNV's limit here 1/{1 / limit:.0f})")

    scenario = tac.Scenario.paper().replace({"name": "measured sea",
                                             "duration": 60.0 if a.quick else 1200.0})
    scenario = scenario.with_sea(sea)
    (a.out / "scenario.toml").write_text(scenario.to_toml())
    r = tac.simulate(scenario)
    mt = r.metrics
    print(f"e_c RMS {1e3 * mt['e_c']['norm']['rms']:.2f} mm against e_s RMS "
          f"{1e3 * mt['e_s']['norm']['rms']:.0f} mm (vessel roll RMS {mt['roll_rms_deg']:.2f} deg)")
    r.to_pandas().to_csv(a.out / "run.csv")


if __name__ == "__main__":
    main()
