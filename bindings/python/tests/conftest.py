"""Shared fixtures: the Table 4 geometry, the path of the real RAO files (data/rao) and a real
Capytaine computation of a box barge."""

from pathlib import Path

import numpy as np

import pytest

import tac

RAO = Path(__file__).resolve().parents[3] / "data" / "rao"


@pytest.fixture(scope="session")
def g() -> tac.Geometry:
    return tac.Geometry.table4()


@pytest.fixture(scope="session")
def veres() -> Path:
    path = RAO / "mss-supply" / "input.re1"
    assert path.exists(), f"{path} not found (data/rao is part of the repository)"
    return path


#: The barge's frequencies (rad/s) and wave directions (Capytaine's, degrees).
BARGE_OMEGA = np.linspace(0.25, 2.6, 12)
BARGE_DIRECTIONS_DEG = (0.0, 45.0, 90.0, 135.0, 180.0)
BARGE_L, BARGE_B, BARGE_T = 20.0, 8.0, 2.0


@pytest.fixture(scope="session")
def capytaine_barge():
    """A 20 m x 8 m box at 2 m draught, free floating, centre of mass 1 m below the water
    line, rotations about the water-plane centre; 12 frequencies, 5 directions, solved by
    Capytaine (a test dependency) with its own RAO added."""
    import capytaine as cpt
    import xarray as xr

    L, B, T = BARGE_L, BARGE_B, BARGE_T
    mesh = cpt.mesh_parallelepiped(size=(L, B, 2 * T), center=(0, 0, 0),
                                   resolution=(20, 8, 4)).immersed_part()
    # A lid on the water plane removes the irregular frequencies (one falls near 2.6 rad/s).
    lid = mesh.generate_lid(z=-0.01)
    body = cpt.FloatingBody(mesh=mesh, lid_mesh=lid,
                            dofs=cpt.rigid_body_dofs(rotation_center=(0, 0, 0)),
                            center_of_mass=(0, 0, -T / 2), name="barge")
    body.inertia_matrix = body.compute_rigid_body_inertia(rho=1025.0)
    body.hydrostatic_stiffness = body.compute_hydrostatic_stiffness(rho=1025.0)
    problems = xr.Dataset(coords={
        "omega": BARGE_OMEGA, "wave_direction": np.deg2rad(BARGE_DIRECTIONS_DEG),
        "radiating_dof": list(body.dofs), "water_depth": [np.inf], "rho": [1025.0],
    })
    ds = cpt.BEMSolver().fill_dataset(problems, body)
    ds["RAO"] = cpt.post_pro.rao(ds)
    return ds
