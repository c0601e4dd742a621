"""tac.Crane: forward kinematics against a numpy product of the DH matrices, the Jacobian
against finite differences, inverse kinematics round trip, user DH tables."""

import numpy as np
import pytest

import tac


def dh_matrix(a, alpha, d, theta):
    ct, st, ca, sa = np.cos(theta), np.sin(theta), np.cos(alpha), np.sin(alpha)
    return np.array(
        [
            [ct, -st * ca, st * sa, a * ct],
            [st, ct * ca, -ct * sa, a * st],
            [0, sa, ca, d],
            [0, 0, 0, 1],
        ]
    )


def numpy_forward(dh, beta):
    t = dh_matrix(*dh[0])
    for row, q in zip(dh[1:], beta):
        t = t @ dh_matrix(row[0], row[1], row[2], row[3] + q)
    return t[:3, :3], t[:3, 3]


def test_forward_matches_numpy_dh():
    c = tac.Crane.table4()
    rng = np.random.default_rng(0)
    for beta in rng.uniform(-1.5, 1.5, size=(50, 3)):
        r, o = c.forward(beta)
        r2, o2 = numpy_forward(c.dh, beta)
        assert np.allclose(r, r2, atol=1e-12) and np.allclose(o, o2, atol=1e-9)


def test_eq60_pose_points_to_starboard_above_deck():
    r, o = tac.Crane.table4().forward(tac.Crane.eq60_pose())
    assert o[1] > 10 and o[2] < -20  # starboard, above the deck (z down)
    assert np.allclose(r[:, 0], [0, 0, -1], atol=1e-12)  # x_t up: plates parallel to deck


def test_jacobian_against_finite_differences():
    c = tac.Crane.table4()
    beta = np.array([-1.2, -0.7, -0.5])
    j = c.jacobian(beta)
    h = 1e-6
    for k in range(3):
        e = np.eye(3)[k] * h
        (r1, o1), (r0, o0) = c.forward(beta + e), c.forward(beta - e)
        assert np.allclose(j[:3, k], (o1 - o0) / (2 * h), atol=1e-6)
        w = (r1 - r0) / (2 * h) @ c.forward(beta)[0].T
        assert np.allclose(j[3:, k], [w[2, 1], w[0, 2], w[1, 0]], atol=1e-6)


def test_inverse_round_trip():
    c = tac.Crane.table4()
    beta = tac.Crane.eq60_pose()
    _, o = c.forward(beta)
    for elbow in ("up", "down"):
        b = c.inverse(o, elbow)
        assert np.allclose(c.forward(b)[1], o, atol=1e-9)
    with pytest.raises(ValueError, match="elbow"):
        c.inverse(o, "sideways")


def test_user_dh_and_dimensions():
    dh = tac.Crane.table4().dh
    c = tac.Crane.from_dh(dh)
    beta = [-1.0, -0.5, -0.3]
    assert np.allclose(c.forward(beta)[1], tac.Crane.table4().forward(beta)[1])
    longer = tac.Crane.from_dimensions(-20.7, 3.0, 3.0, 25.0, 9.6)
    assert np.linalg.norm(longer.forward(beta)[1]) > np.linalg.norm(c.forward(beta)[1])
    bad = dh.copy()
    bad[2, 1] = 0.3  # twist on the luff link: no longer a planar elbow
    with pytest.raises(tac.TacError):
        tac.Crane.from_dh(bad)
    with pytest.raises(ValueError, match=r"\(4, 4\)"):
        tac.Crane.from_dh(np.zeros((3, 4)))
    with pytest.raises(tac.TacError, match="l_1"):
        tac.Crane.from_dimensions(-20.7, 3.0, 3.0, -1.0, 9.6)
