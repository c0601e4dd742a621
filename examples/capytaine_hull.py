"""A hull of one's own, from a boundary-element computation to the TAC's compensation.

Capytaine computes the RAOs of a 40 m x 12 m box barge (3 m draught); tac converts them
(e^{-i omega t} and z-up axes into its own convention), checks the heave RMS in a sea state
against the spectral integral of Capytaine's own RAO, and runs the paper's controller on it.

    python examples/capytaine_hull.py --out out/example-capytaine [--quick]
"""

import argparse
from pathlib import Path

import capytaine as cpt
import numpy as np
import xarray as xr

import tac


def barge(omega: np.ndarray, directions_deg: list[float]) -> xr.Dataset:
    """A 40 m x 12 m box at 3 m draught, free floating, rotations about the water plane: its
    hydrodynamic coefficients, inertia and stiffness (no RAO variable)."""
    mesh = cpt.mesh_parallelepiped(size=(40.0, 12.0, 6.0), center=(0, 0, 0),
                                   resolution=(20, 6, 3)).immersed_part()
    body = cpt.FloatingBody(mesh=mesh, lid_mesh=mesh.generate_lid(z=-0.01),
                            dofs=cpt.rigid_body_dofs(rotation_center=(0, 0, 0)),
                            center_of_mass=(0, 0, -1.0), name="barge")
    body.inertia_matrix = body.compute_rigid_body_inertia(rho=1025.0)
    body.hydrostatic_stiffness = body.compute_hydrostatic_stiffness(rho=1025.0)
    problems = xr.Dataset(coords={"omega": omega, "wave_direction": np.deg2rad(directions_deg),
                                  "radiating_dof": list(body.dofs), "water_depth": [np.inf],
                                  "rho": [1025.0]})
    return cpt.BEMSolver().fill_dataset(problems, body)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, default=Path("out/example-capytaine"))
    ap.add_argument("--quick", action="store_true", help="fewer frequencies, a 60 s run")
    a = ap.parse_args()
    a.out.mkdir(parents=True, exist_ok=True)

    # Up to 2.2 rad/s: 1 m panels resolve waves down to 8 m (a wavelength over 8 panels).
    omega = np.linspace(0.25, 2.2, 10 if a.quick else 30)
    ds = barge(omega, [0.0, 45.0, 90.0, 135.0, 180.0])
    ds["RAO"] = cpt.post_pro.rao(ds)
    cpt.export_dataset(str(a.out / "barge.nc"), ds, format="netcdf")
    table = tac.RaoTable.from_capytaine(a.out / "barge.nc", mirror=True)
    print(table)
    (a.out / "barge_rao.csv").write_text(table.to_csv())

    sea = tac.SeaState(2.0, 9.0, heading_deg=180.0)
    # The synthesis band (0.5-4 omega_p) reaches 2.8 rad/s, beyond the table's 2.2: tac says
    # so (a TacWarning) and holds the end values there, 0.8 % of the wave variance.
    m = tac.vessel_motion(table, sea, duration=3600.0, dt=0.25, seed=1)
    w = np.linspace(0.5 * 2 * np.pi / 9.0, 4 * 2 * np.pi / 9.0, 5000)
    x3 = ds["RAO"].sel(wave_direction=np.pi, radiating_dof="Heave")
    x3 = np.interp(w, omega, x3.real) + 1j * np.interp(w, omega, x3.imag)
    print(f"heave RMS: tac {np.sqrt(np.mean(m['eta'][:, 2] ** 2)):.3f} m, spectral integral "
          f"{np.sqrt(np.trapezoid(np.abs(x3) ** 2 * sea.density(w), w)):.3f} m")

    scenario = tac.Scenario.paper().replace({
        "name": "paper, Capytaine barge",
        "vessel.rao_file": str(a.out / "barge_rao.csv"),
        "duration": 60.0 if a.quick else 1200.0,
    })
    r = tac.simulate(scenario)
    print(f"the paper's controller on the barge: e_c RMS {1e3 * r.metrics['e_c']['norm']['rms']:.2f}"
          f" mm against e_s RMS {1e3 * r.metrics['e_s']['norm']['rms']:.0f} mm")
    r.to_xarray().to_netcdf(a.out / "run.nc")


if __name__ == "__main__":
    main()
