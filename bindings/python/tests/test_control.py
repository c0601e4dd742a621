"""tac.Controller in a closed loop with a motor model written here in numpy, and its fault
handling."""

import numpy as np
import pytest

import tac

DT = 0.001


def base_motion(t):
    """A heaving, rolling vessel: eta and nu consistent (small angles, zero yaw)."""
    w = 2 * np.pi / 9.0
    eta = np.array([0.0, 0.0, 0.8 * np.sin(w * t), 0.03 * np.sin(w * t + 1.0), 0.0, 0.0])
    nu = np.array([0.0, 0.0, 0.8 * w * np.cos(w * t), 0.03 * w * np.cos(w * t + 1.0), 0.0, 0.0])
    return eta, nu


def tcp_n(g, alpha, eta):
    """p_c^n from alpha and the vessel pose, computed here: Crane.forward and zyx Euler."""
    r_t_b, o_t_b = tac.Crane.table4().forward(tac.Crane.eq60_pose())
    phi, theta, psi = eta[3:]
    cx, sx, cy, sy, cz, sz = np.cos(phi), np.sin(phi), np.cos(theta), np.sin(theta), np.cos(psi), np.sin(psi)
    rx = np.array([[1, 0, 0], [0, cx, -sx], [0, sx, cx]])
    ry = np.array([[cy, 0, sy], [0, 1, 0], [-sy, 0, cy]])
    rz = np.array([[cz, -sz, 0], [sz, cz, 0], [0, 0, 1]])
    r_b_n = rz @ ry @ rx
    return eta[:3] + r_b_n @ (o_t_b + r_t_b @ g.fpk(alpha))


def test_closed_loop_keeps_the_tcp_still(g):
    c = tac.Controller(dt=DT, feedforward=True, kd=0.0, ramp_time=1.0)
    alpha = g.ipk(tac.Controller.home())
    target = tcp_n(g, alpha, base_motion(0.0)[0])
    a = np.exp(-DT / 0.2)
    late, unc = 0.0, 0.0
    alpha_home = alpha.copy()
    for i in range(15000):
        t = i * DT
        eta, nu = base_motion(t)
        out = c.step(eta, nu, alpha, command=target)
        assert out["faults"] == []
        alpha = a * alpha + (1 - a) * out["u_alpha"]
        if t > 8.0:
            eta1, _ = base_motion(t + DT)
            late = max(late, np.linalg.norm(tcp_n(g, alpha, eta1) - target))
            unc = max(unc, np.linalg.norm(tcp_n(g, alpha_home, eta1) - target))
    assert c.mode == "compensating"
    assert unc > 0.5
    assert late < 1e-3 * unc, (late, unc)


def test_nan_input_is_flagged_and_outputs_stay_finite(g):
    c = tac.Controller()
    alpha = g.ipk(tac.Controller.home())
    eta, nu = base_motion(0.0)
    for _ in range(3000):
        c.step(eta, nu, alpha, command="hold")
    bad = eta.copy()
    bad[2] = np.nan
    out = c.step(bad, nu, alpha, command="hold")
    assert "mru_non_finite" in out["faults"]
    assert c.mode == "fault_hold"
    assert np.isfinite(out["u_alpha"]).all() and np.isfinite(out["p_ref_t"]).all()
    assert c.step(eta, nu, alpha, command="off")["mode"] in ("idle", "disengaging")


def test_follow_a_moving_target(g):
    c = tac.Controller(feedforward=True, kd=0.0, ramp_time=0.5)
    alpha = g.ipk(tac.Controller.home())
    eta, nu = np.zeros(6), np.zeros(6)
    p0 = tcp_n(g, alpha, eta)
    a = np.exp(-DT / 0.2)
    v = np.array([0.05, 0.0, 0.0])
    for i in range(4000):
        target = p0 + v * i * DT
        out = c.step(eta, nu, alpha, command={"p_d_n": target, "v_d_n": v})
        alpha = a * alpha + (1 - a) * out["u_alpha"]
    assert c.mode == "compensating"
    assert np.linalg.norm(tcp_n(g, alpha, eta) - (p0 + v * 4000 * DT)) < 1e-3
    with pytest.raises(ValueError, match="v_d_n"):
        c.step(eta, nu, alpha, command={"p_d_n": p0})


def test_bad_commands_and_config():
    c = tac.Controller()
    z = np.zeros(6)
    with pytest.raises(ValueError, match="command"):
        c.step(z, z, [0.3, 0.3, 0.3], command="dance")
    with pytest.raises(ValueError, match=r"eta: expected shape \(6\)"):
        c.step(np.zeros(5), z, [0.3, 0.3, 0.3])
    with pytest.raises(tac.TacError, match="dt"):
        tac.Controller(dt=-1.0)
    with pytest.raises(tac.TacError, match="gains.kp"):
        tac.Controller(kp=float("nan"))
