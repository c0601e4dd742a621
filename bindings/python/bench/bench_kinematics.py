"""Batch IPK and FPK through the module against the same equations in vectorised numpy and in
per-point pure Python, timed in the same run; prints medians and ratios.

    python bindings/python/bench/bench_kinematics.py [--points N] [--threads T]

The module runs on one thread by default (RAYON_NUM_THREADS=1, set before import), so the
ratio against numpy compares one core with one core; --threads 2 shows the parallel batch.
Two numpy IPKs: the leanest a user would write (eqs. 12-15, one sqrt and one arctan per arm,
no checks; the baseline of the ratio), and one computing the same function as the module:
eqs. (7)-(16) with the half-angle solution (ERRATA items 2 and 4), the joint limits and the
assembly-mode test. FPK: the circumcentre method. The per-point Python version skips the assembly test (a little less
work). All results are checked against the module's first.
"""

from __future__ import annotations

import argparse
import math
import os
import statistics
import time

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--points", type=int, default=200_000)
parser.add_argument("--threads", type=int, default=1)
parser.add_argument("--repeats", type=int, default=7)
args = parser.parse_args()
os.environ["RAYON_NUM_THREADS"] = str(args.threads)

import numpy as np  # noqa: E402

import tac  # noqa: E402

G = tac.Geometry.table4()
LK, LA, LR, LP = G.l_k, G.l_a, G.l_r, G.l_p
A = LP - LK
LO, HI = math.radians(G.alpha_min_deg), math.radians(G.alpha_max_deg)
S3 = math.sqrt(3.0) / 2.0
ARMS = ((-S3, 0.5), (0.0, -1.0), (S3, 0.5))  # (cos, sin) of R_x(5pi/6), R_x(3pi/2), R_x(pi/6)


def ipk_numpy(p: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    x, y, z = p[:, 0], p[:, 1], p[:, 2]
    out = np.empty_like(p)
    ok = np.ones(len(p), dtype=bool)
    hom = []
    for i, (co, si) in enumerate(ARMS):
        yi, zi = co * y + si * z, -si * y + co * z
        dy = yi - A
        e, f = 2 * LA * dy, -2 * LA * x
        g = x * x + dy * dy + zi * zi + LA * LA - LR * LR
        disc = e * e + f * f - g * g
        root = np.sqrt(np.maximum(disc, 0.0))
        num, den = g + e, -f + root  # knee out: tan(a/2) = (g+e)/(-f-sigma), sigma = -root
        alpha = 2 * np.arctan2(num, den)
        out[:, i] = alpha
        ok &= (disc >= 0) & (alpha >= LO) & (alpha <= HI)
        # Homogeneous knee c_i (W c_i = X_i, W = num^2 + den^2) for the assembly-mode test.
        w = num * num + den * den
        rho = A * w - LA * (den * den - num * num)
        hom.append((np.column_stack((2 * LA * num * den, co * rho, si * rho)), w))
    (x1, w1), (x2, w2), (x3, w3) = hom
    rel = [xi - p * wi[:, None] for xi, wi in hom]
    d = np.einsum("ij,ij->i", rel[0], np.cross(rel[1], rel[2]))
    yzw = [np.column_stack((xi[:, 1], xi[:, 2], wi)) for xi, wi in hom]
    e3 = np.einsum("ij,ij->i", yzw[0], np.cross(yzw[1], yzw[2]))
    ok &= d * e3 <= 0  # the TAC's assembly (TCP above the knees), not the mirror one
    out[~ok] = np.nan
    return out, ok


def ipk_numpy_lean(p: np.ndarray) -> np.ndarray:
    """The leanest IPK a user would write in numpy from eqs. (12)-(15): per arm one sqrt and one
    arctan of the knee-out half-angle tangent, no reachability, limit or assembly checks (the
    Rust bench's `baseline_lean_ipk`)."""
    x, y, z = p[:, 0], p[:, 1], p[:, 2]
    out = np.empty_like(p)
    for i, (co, si) in enumerate(ARMS):
        dy = co * y + si * z - A
        zi = -si * y + co * z
        e, f = 2 * LA * dy, -2 * LA * x
        g = x * x + dy * dy + zi * zi + (LA * LA - LR * LR)
        out[:, i] = 2 * np.arctan((-f - np.sqrt(e * e + f * f - g * g)) / (g - e))
    return out


def knees_numpy(alpha: np.ndarray) -> list[np.ndarray]:
    c = []
    for i, (co, si) in enumerate(ARMS):
        s, cs = np.sin(alpha[:, i]), np.cos(alpha[:, i])
        rho = A - LA * cs
        c.append(np.column_stack((LA * s, co * rho, si * rho)))
    return c


def fpk_numpy(alpha: np.ndarray) -> np.ndarray:
    c1, c2, c3 = knees_numpy(alpha)
    u, v = c1 - c3, c2 - c3
    w = np.cross(u, v)
    w2 = (w * w).sum(axis=1)
    m = np.cross(v * (u * u).sum(axis=1)[:, None] - u * (v * v).sum(axis=1)[:, None], w) / (2 * w2)[:, None]
    h = np.sqrt(LR * LR - (m * m).sum(axis=1))
    n = w / np.sqrt(w2)[:, None]
    h = np.where(n[:, 0] >= 0, h, -h)
    return c3 + m + n * h[:, None]


def ipk_python(p: tuple[float, float, float]) -> tuple[float, float, float] | None:
    x, y, z = p
    out = []
    for co, si in ARMS:
        yi, zi = co * y + si * z, -si * y + co * z
        dy = yi - A
        e, f = 2 * LA * dy, -2 * LA * x
        g = x * x + dy * dy + zi * zi + LA * LA - LR * LR
        disc = e * e + f * f - g * g
        if disc < 0:
            return None
        alpha = 2 * math.atan2(g + e, -f + math.sqrt(disc))
        if not LO <= alpha <= HI:
            return None
        out.append(alpha)
    return out[0], out[1], out[2]


def fpk_python(a: tuple[float, float, float]) -> tuple[float, float, float]:
    c = []
    for (co, si), ai in zip(ARMS, a):
        rho = A - LA * math.cos(ai)
        c.append((LA * math.sin(ai), co * rho, si * rho))
    (x1, y1, z1), (x2, y2, z2), (x3, y3, z3) = c
    u = (x1 - x3, y1 - y3, z1 - z3)
    v = (x2 - x3, y2 - y3, z2 - z3)
    w = (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])
    w2 = w[0] ** 2 + w[1] ** 2 + w[2] ** 2
    uu, vv = sum(t * t for t in u), sum(t * t for t in v)
    q = tuple(v[k] * uu - u[k] * vv for k in range(3))
    m = (
        (q[1] * w[2] - q[2] * w[1]) / (2 * w2),
        (q[2] * w[0] - q[0] * w[2]) / (2 * w2),
        (q[0] * w[1] - q[1] * w[0]) / (2 * w2),
    )
    h = math.sqrt(LR * LR - sum(t * t for t in m))
    nw = math.sqrt(w2)
    h = h if w[0] >= 0 else -h
    c3 = (x3, y3, z3)
    return (c3[0] + m[0] + w[0] / nw * h, c3[1] + m[1] + w[1] / nw * h, c3[2] + m[2] + w[2] / nw * h)


def median_time(f, repeats: int) -> float:
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        f()
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


def main() -> None:
    rng = np.random.default_rng(2016)
    alpha = rng.uniform(LO, HI, size=(args.points, 3))
    points, _ = G.fpk_batch(alpha)
    # Correctness first: the three implementations agree.
    a_tac, ok_tac = G.ipk_batch(points)
    a_np, ok_np = ipk_numpy(points)
    assert np.array_equal(ok_tac, ok_np) and np.nanmax(np.abs(a_tac - a_np)) < 1e-9
    assert np.abs(ipk_numpy_lean(points[ok_tac]) - a_tac[ok_tac]).max() < 1e-9
    assert np.abs(fpk_numpy(alpha) - points).max() < 1e-9
    few = 20_000
    for k in range(0, few, 997):
        assert np.allclose(ipk_python(tuple(points[k])), a_tac[k], atol=1e-9)
        assert np.allclose(fpk_python(tuple(alpha[k])), points[k], atol=1e-9)

    n, r = args.points, args.repeats
    rows = []
    for name, tac_f, lean_f, np_f, py_f, data in (
        (
            "ipk",
            lambda: G.ipk_batch(points),
            lambda: ipk_numpy_lean(points),
            lambda: ipk_numpy(points),
            ipk_python,
            points,
        ),
        ("fpk", lambda: G.fpk_batch(alpha), None, lambda: fpk_numpy(alpha), fpk_python, alpha),
    ):
        t_tac = median_time(tac_f, r) / n
        t_lean = median_time(lean_f, r) / n if lean_f else float("nan")
        t_np = median_time(np_f, r) / n
        sub = [tuple(row) for row in data[:few]]
        t_py = median_time(lambda: [py_f(p) for p in sub], max(3, r // 2)) / few
        rows.append((name, t_tac, t_lean, t_np, t_py))
    print(f"batch kinematics, {n} points, module on {args.threads} thread(s), median of {r} runs")
    print(
        "| call | tac (ns/pt) | numpy lean (ns/pt) | numpy, same checks (ns/pt) |"
        " pure Python (ns/pt) | lean / tac | numpy / tac | Python / tac |"
    )
    print("|---|---:|---:|---:|---:|---:|---:|---:|")
    for name, t_tac, t_lean, t_np, t_py in rows:
        lean = "-" if t_lean != t_lean else f"{t_lean * 1e9:.1f}"
        lean_ratio = "-" if t_lean != t_lean else f"{t_lean / t_tac:.1f}x"
        print(
            f"| {name}_batch | {t_tac * 1e9:.1f} | {lean} | {t_np * 1e9:.1f} | {t_py * 1e9:.0f} |"
            f" {lean_ratio} | {t_np / t_tac:.1f}x | {t_py / t_tac:.0f}x |"
        )


if __name__ == "__main__":
    main()
