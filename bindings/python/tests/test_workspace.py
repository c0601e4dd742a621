"""tac.Workspace against its own planes (numpy), projection against signed distance, and the
paper's grid hull."""

import numpy as np
import pytest

import tac


@pytest.fixture(scope="module")
def w():
    return tac.Workspace.table4()


def test_table4_figures(w):
    assert w.volume == pytest.approx(200.72, abs=0.01)
    assert w.x_d == pytest.approx(6.9934, abs=1e-4)
    n, d = w.planes
    assert n.shape == (67, 3) and d.shape == (67,)
    assert np.allclose(np.linalg.norm(n, axis=1), 1.0)
    assert len(w.faces) == 67
    v = w.vertices
    for k, face in enumerate(w.faces):
        assert np.allclose(v[face] @ n[k], d[k], atol=1e-7)


def test_contains_matches_the_planes(w):
    rng = np.random.default_rng(1)
    pts = rng.uniform([3.5, -5, -5], [10.5, 5, 5], size=(20000, 3))
    n, d = w.planes
    inside = (pts @ n.T <= d).all(axis=1)
    assert np.array_equal(w.contains(pts), inside)
    assert 0.05 < inside.mean() < 0.9


def test_committed_hull_is_reachable(w, g):
    rng = np.random.default_rng(2)
    pts = rng.uniform([3.5, -5, -5], [10.5, 5, 5], size=(50000, 3))
    inside = pts[w.contains(pts)]
    _, ok = g.ipk_batch(inside)
    assert ok.all()


def test_project_and_signed_distance(w):
    rng = np.random.default_rng(3)
    pts = rng.uniform([2, -7, -7], [12, 7, 7], size=(3000, 3))
    proj, dist = w.project(pts)
    sd = w.signed_distance(pts)
    outside = sd > 0
    assert np.allclose(dist[outside], sd[outside], atol=1e-9)
    assert np.allclose(np.linalg.norm(proj - pts, axis=1), dist, atol=1e-9)
    assert np.array_equal(proj[~outside], pts[~outside])
    assert (w.signed_distance(proj) < 1e-9).all()


def test_paper_grid_hull_is_larger_than_the_runtime_hull(g, w):
    hull = tac.paper_grid_hull(g, 0.4)
    assert hull["volume"] > w.volume
    assert hull["triangles"].shape[1] == 3
    assert hull["reachable"] <= hull["tested"]
    with pytest.raises(tac.TacError, match="h"):
        tac.paper_grid_hull(g, 0.0)
