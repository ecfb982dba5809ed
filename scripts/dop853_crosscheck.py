#!/usr/bin/env python3
"""One-off cross-check of the test DOP853 (tests/common/dop853.rs) against SciPy's DOP853.

Prints, at rtol 1e-12 / atol 1e-14:
  1. the Arenstorf orbit (HNW's DOP853 example) after one period;
  2. case c_dist50 of tests/data (kim2020 at (c), held mode, paper PID, ideal actuator, 50 N.m
     from t = 0), with the pitch row of MODEL.md section 5 written out here again, compared
     with the independent file tests/data/c_dist50.csv.
Compare with the values `cargo test --release --test dynamics_accuracy_reference -- --nocapture`
prints for the same problems. Needs numpy and scipy.
"""
import math
import pathlib

import numpy as np
from scipy.integrate import solve_ivp

RTOL, ATOL = 1e-12, 1e-14

# 1. Arenstorf orbit.
MU = 0.012277471
PERIOD = 17.0652165601579625588917206249


def arenstorf(_t, y):
    mup = 1.0 - MU
    d1 = ((y[0] + MU) ** 2 + y[1] ** 2) ** 1.5
    d2 = ((y[0] - mup) ** 2 + y[1] ** 2) ** 1.5
    return [y[2], y[3],
            y[0] + 2 * y[3] - mup * (y[0] + MU) / d1 - MU * (y[0] - mup) / d2,
            y[1] - 2 * y[2] - mup * y[1] / d1 - MU * y[1] / d2]


y0 = [0.994, 0.0, 0.0, -2.00158510637908252240537862224]
sol = solve_ivp(arenstorf, (0.0, PERIOD), y0, method="DOP853", rtol=RTOL, atol=ATOL)
print("Arenstorf y(T):", " ".join(f"{v:.16e}" for v in sol.y[:, -1]),
      f"|y(T)-y(0)| {np.max(np.abs(sol.y[:, -1] - y0)):.2e}, nfev {sol.nfev}")

# 2. c_dist50: held mode, theta_dot = q, (I_y - M_qdot) q_dot = tau_M - C_RB,M - D_M.
m, iy, mqd, mq, mqq, weight = 300.0, 309.25, -144.4516, -200.0, -300.0, 2940.0
rho, area, n, cl, le = 1024.0, 0.025, 2, 0.11 * 180 / math.pi, 1.7
dmax = math.radians(30.0)
u0, fcx, fcz = 1.5, 115.0, 2450.0
rcx, xg, hc, zg = 0.05, 0.03, 0.2, 0.0
kp, kd, ki = 3.0, 5.0, 0.01
md = 50.0
c0 = 0.5 * rho * area * u0 ** 2


def towfish(_t, x):
    q, th, ei = x
    delta = min(max(kp * (0.0 - th) - kd * q + ki * ei, -dmax), dmax)
    s, c = math.sin(th), math.cos(th)
    fx, fz = fcx * c + fcz * s, fcx * s - fcz * c
    tau = -zg * weight * s - xg * weight * c - hc * fx - rcx * fz + le * n * c0 * cl * delta + md
    c_rb = m * xg * u0 * q
    d = -(mq + mqq * abs(q)) * q
    return [(tau - c_rb - d) / (iy - mqd), q, 0.0 - th]


rows = np.loadtxt(pathlib.Path(__file__).resolve().parent.parent / "tests/data/c_dist50.csv",
                  delimiter=",", skiprows=1)
sol = solve_ivp(towfish, (0.0, rows[-1, 0]), [0.0, 0.0, 0.0], method="DOP853",
                t_eval=rows[:, 0], rtol=RTOL, atol=ATOL)
theta = np.degrees(sol.y[1])
print(f"c_dist50: SciPy vs tests/data max |dtheta| {np.max(np.abs(theta - rows[:, 4])):.2e} deg")
for t in (1.0, 5.0, 10.0, 30.0, 60.0):
    k = int(round(t / 0.1))
    print(f"c_dist50 theta({t:g}) = {theta[k]:.15e} deg (file {rows[k, 4]:.9f})")
