#!/usr/bin/env python3
"""A straightforward SciPy implementation of WireCal's default solve, as a speed baseline.

Same steps as `solve/paper_dual` in wirecal-bench: per (robot, point) a linear start, a robust
least-squares fit (soft L1 loss), rejection beyond 3.5 robust scales and a refit; then the joint
maximum-likelihood solve over every accepted wire length (points in the reference frame, the other
robot's pose) and its covariance. Needs Debian's python3-scipy (not installed by install-deps.sh).

    /usr/bin/python3 app/bench/scipy_reference.py resources/data/mao2023/dual_robot.csv KUKA
"""
import csv
import statistics
import sys
import time

import numpy as np
from scipy.optimize import least_squares
from scipy.spatial.transform import Rotation


def load(path):
    data = {}
    with open(path) as f:
        rows = [r for r in csv.DictReader(line for line in f if not line.startswith("#"))]
    for r in rows:
        key = (r["robot"], int(r["point"]))
        data.setdefault(key, []).append(
            (float(r["x_mm"]), float(r["y_mm"]), float(r["z_mm"]), float(r["wire_length_mm"])))
    return {k: np.array(v) for k, v in data.items()}


def fit_point(s):
    t, L = s[:, :3], s[:, 3]
    A = np.hstack([-2 * t, np.ones((len(t), 1))])
    b = L ** 2 - (t ** 2).sum(1)
    p0 = np.linalg.lstsq(A, b, rcond=None)[0][:3]
    res = lambda p, tt, LL: np.linalg.norm(tt - p, axis=1) - LL
    p = least_squares(res, p0, args=(t, L), loss="soft_l1", f_scale=0.5).x
    r = res(p, t, L)
    scale = max(1.4826 * np.median(np.abs(r)), 0.05)
    keep = np.abs(r) <= 3.5 * scale
    p = least_squares(res, p, args=(t[keep], L[keep])).x
    return p, s[keep]


def solve(data, reference):
    robots = sorted({k[0] for k in data}, key=lambda n: n != reference)
    points = sorted({k[1] for k in data})
    fits = {k: fit_point(v) for k, v in data.items()}
    other = robots[1]
    # Start: Kabsch of the other robot's points onto the reference's.
    P = np.array([fits[(reference, k)][0] for k in points])
    Q = np.array([fits[(other, k)][0] for k in points])
    cp, cq = P.mean(0), Q.mean(0)
    U, _, Vt = np.linalg.svd((Q - cq).T @ (P - cp))
    D = np.diag([1, 1, np.sign(np.linalg.det(Vt.T @ U.T))])
    R0 = Vt.T @ D @ U.T
    x0 = np.concatenate([P.ravel(), Rotation.from_matrix(R0).as_rotvec(), cp - R0 @ cq])

    def residuals(x):
        pts = x[:3 * len(points)].reshape(-1, 3)
        R = Rotation.from_rotvec(x[-6:-3]).as_matrix()
        t = x[-3:]
        out = []
        for i, k in enumerate(points):
            s = fits[(reference, k)][1]
            out.append(np.linalg.norm(s[:, :3] - pts[i], axis=1) - s[:, 3])
            s = fits[(other, k)][1]
            q = R.T @ (pts[i] - t)
            out.append(np.linalg.norm(s[:, :3] - q, axis=1) - s[:, 3])
        return np.concatenate(out)

    sol = least_squares(residuals, x0)
    J = sol.jac
    s2 = (sol.fun ** 2).sum() / (len(sol.fun) - len(x0))
    cov = s2 * np.linalg.inv(J.T @ J)
    return sol.x, cov


def main():
    data = load(sys.argv[1])
    reference = sys.argv[2]
    for _ in range(3):
        solve(data, reference)
    times = []
    for _ in range(50):
        t0 = time.perf_counter()
        solve(data, reference)
        times.append((time.perf_counter() - t0) * 1e6)
    x, _ = solve(data, reference)
    print(f"scipy/paper_dual median {statistics.median(times):.0f} us over {len(times)} runs; "
          f"translation {x[-3:].round(3)} mm")


if __name__ == "__main__":
    main()
