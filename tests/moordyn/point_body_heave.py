#!/usr/bin/env python3
"""A cable ending in a point body behind a heaving ship: our lumped-mass cable against MoorDyn v2.

    python3 tests/moordyn/point_body_heave.py --ours target/release/examples/point_body_tow
    python3 tests/moordyn/point_body_heave.py --moordyn-only [--json OUT]

MODEL.md section 10's check "a cable ending in a point body (mass, volume, drag area - no towfish)
agrees with MoorDyn v2 on steady state and on the tension and end-point response to a regular
heave". The same case runs in MoorDyn-C (the `moordyn` PyPI package) and, with --ours, in our
model (`BINARY --json --segments N --amplitudes A1,A2 <the case flags below>`, which prints one
run object, see RUN JSON below); one line per quantity and segment count, exit 0 when every
quantity agrees within tolerance at the same segment count.

The case (every value a flag): cable L 100 m, d 0.017 m, 1.1 kg/m, EA 2e7 N, internal damping
BA 2e4 N s (MoorDyn's BA: segment tension EA eps + BA d(eps)/dt with eps = stretched / unstretched
- 1; MoorDyn-C Line.cpp: T = E A (1/l - 1/lstr) dr and Td = (BA/A) A (ldstr/l) qs, which
GetLineNodeTen returns summed, checked here against positions and velocities), normal drag
Cd 1.5 on d, tangential drag CdAx 0.01 on pi d (both MoorDyn's convention = MODEL section 10's),
normal added mass Ca 1.0, axial added mass CaAx 0 (our model has none; RK4 is stable without it,
see the time step below), g 9.8, rho 1024, segments 20 and 40. The point body at the lower end
(node 0): mass 200 kg, volume 0.05 m^3 (buoyancy rho V g), drag 1/2 rho CdA |v| v with CdA
0.5 m^2, no added mass of its own (the point's Ca = 0). As in MoorDyn the body also carries node
0's half segment: its mass (with the transverse added mass about segment 0's direction), weight
and drag. The ship's tow point (node N) is a Coupled point at (0, 0, zeta(t)), relative to a mean
position SHIP_DEPTH (5 m) below MoorDyn's free surface so that no segment ever leaves the water
(MoorDyn cuts buoyancy and drag of emerged segments; our model has no free surface).

Ship frame: the water flows aft at U = 1.5 m/s (Currents = 1, uniform current_profile.txt of
-U in x), as in steady_tow.py. x forward, z up. MoorDyn moves a coupled point linearly over each
outer step from the position given with the velocity given; the script passes zeta(t) and the
secant velocity (zeta(t + dt) - zeta(t)) / dt, so the tow point is exact at every outer step
(dt_out = 0.04 s / N, see outer_step) and continuous; the top tension is computed here from the
exact tow point velocity (see sample()).

Protocol (the same for our model, which gets the flags): calm water from the quasi-static shape
(MODEL.md section 9 for the body's forces: the body's position; MoorDyn puts the inner nodes on
its own catenary) until each steady quantity's Aitken limit over samples SAMPLE_DT apart has
converged (1 mm, 0.05 N); the steady values are those limits. Then from that calm state, for
each amplitude A (default 1 m and 0.05 m, period 8 s): zeta(tau) = A r(tau) sin(omega tau), tau
from the heave start, r a half-cosine ramp over --ramp-periods periods; run --settle-periods
periods, then fit y = a + b cos(omega tau) + c sin(omega tau) by least squares over the last
--fit-periods whole periods of samples every outer step. Reported: mean a, first-harmonic
amplitude sqrt(b^2 + c^2) and phase atan2(b, c) in degrees (y1 = amp sin(omega tau + phase),
a lead over zeta), of: ship_tension_n (|EA eps + BA eps'| of segment N-1, the top), body_tension_n
(segment 0), body_z_m (the body's height relative to the ship point's mean; negative) and
body_x_m (its x relative to the ship point, negative: behind). Steady: depth_m (ship point minus
body, vertical), layback_m (horizontal), ship_tension_n, body_tension_n. Settle: per-period
fits after the ramp; the time (from the heave start) after which every later period's amplitude
is within 0.2 % of the final fit's and its phase within 0.1 deg. The discretisation part is the
20/40-segment difference (printed, not checked), with the steady limits: Richardson (4 N40 - N20)
/ 3 for depth and layback (second order), 2 N40 - N20 for the end tensions (first order: an end
segment's tension is the cable's half a segment in from the end).

Time step: the stiffest mode is the axial node-to-node mode, omega = 2 sqrt(EA / (l^2 mu)), with
the damping rate 4 BA / (l^2 mu) (mu the mass per metre; l = L / N): at 40 segments it is
overdamped and its fast real eigenvalue sets RK4's step (2.785 / |lambda|); dtM = 0.8 of the
limit, at most 1 ms (0.25 ms at 40 segments, 1 ms at 20).

RUN JSON (what --ours must print, and what --json writes per run under "runs"):
  {"segments": N, "steady": {"depth_m", "layback_m", "ship_tension_n", "body_tension_n"},
   "heave": [{"amplitude_m": A, "period_s": T, "quantities": {NAME: {"mean", "amplitude",
   "phase_deg"}, ...}}, ...]}  (extra keys are ignored; "settle_s", "t_sim_s", "wall_s" shown).

Tolerances (same segment count; defaults well under MoorDyn's own 20/40-segment differences, so
a formulation difference shows): amplitude 0.3 %, phase 0.3 deg, steady depth/layback and heave
mean positions 0.01 m, steady and mean tensions 0.1 %. Measured: see tests/moordyn/README.md.

Exit status: 0 all within tolerance (or --moordyn-only ran), 1 a quantity out of tolerance or a
run failed, 2 `import moordyn` failed (pip install moordyn) or bad usage. Installs nothing;
MoorDyn's files go to a temporary directory that is removed.
"""
import argparse
import concurrent.futures
import contextlib
import json
import math
import os
import shutil
import subprocess
import sys
import tempfile
import time

SHIP_DEPTH = 5.0     # m: mean tow point below MoorDyn's free surface (keeps segments wet)
SAMPLE_DT = 20.0     # s between calm-water samples for the Aitken limit
CALM_MIN = 120.0     # s: no convergence test before this
CALM_MAX = 1500.0    # s: give up
TOL_LIMIT_M = 1e-3   # three successive Aitken limits agree to this (depth, layback)
TOL_LIMIT_N = 0.05   # and this (tensions)
DTM_MAX = 1e-3       # s, largest MoorDyn time step

HEAVE_NAMES = ("ship_tension_n", "body_tension_n", "body_z_m", "body_x_m")
STEADY_NAMES = ("depth_m", "layback_m", "ship_tension_n", "body_tension_n")

MOORDYN_INPUT = """--------------------- MoorDyn Input File ------------------------------------
towfish-opt point body heave cross-check (tests/moordyn/point_body_heave.py)
---------------------- LINE TYPES ----------------------------------------------------------------
TypeName   Diam    Mass/m   EA      BA/-zeta  EI    Cd     Ca    CdAx    CaAx
(name)     (m)     (kg/m)   (N)     (N-s/-)   (N-m^2) (-)  (-)   (-)     (-)
cable      {d!r}   {m!r}    {ea!r}  {ba!r}    0     {cd!r} {ca!r} {cdax!r} {caax!r}
---------------------- POINTS ---------------------------------------------------------------------
ID   Attachment  X       Y     Z      Mass   Volume  CdA    Ca
(#)  (word/ID)   (m)     (m)   (m)    (kg)   (m^3)   (m^2)  (-)
1    Coupled     0       0     {zs!r} 0      0       0      0
2    Free        {x0!r}  0     {z0!r} {bm!r} {bv!r}  {bcda!r} 0
---------------------- LINES ----------------------------------------------------------------------
ID   LineType   AttachA  AttachB  UnstrLen  NumSegs  LineOutputs
(#)  (name)     (ID)     (ID)     (m)       (-)      (-)
1    cable      2        1        {length!r} {nseg}  -
---------------------- OPTIONS --------------------------------------------------------------------
0             writeLog
RK4           tScheme
{dtm!r}       dtM
{g!r}         g
{rho!r}       rho
10000         WtrDpth
1             Currents
1             disableOutput
1             disableOutTime
---------------------- OUTPUTS --------------------------------------------------------------------
------------------------- need this line ----------------------------------------------------------
"""

# Flags shared with our binary (name, default, help); passed through as --name value.
CASE_FLAGS = [
    ("length", 100.0, "cable length L, m"),
    ("diameter", 0.017, "cable diameter d, m"),
    ("mass-per-length", 1.1, "cable mass, kg/m"),
    ("ea", 2e7, "axial stiffness EA, N"),
    ("ba", 2e4, "internal (axial) damping BA, N s: tension EA eps + BA d(eps)/dt"),
    ("cd", 1.5, "normal drag coefficient on d"),
    ("cdax", 0.01, "tangential drag coefficient on pi d"),
    ("ca", 1.0, "normal added mass coefficient"),
    ("caax", 0.0, "axial added mass coefficient (our model has none: keep 0)"),
    ("body-mass", 200.0, "point body mass, kg"),
    ("body-volume", 0.05, "point body volume, m^3 (buoyancy rho V g)"),
    ("body-cda", 0.5, "point body drag area, m^2 (drag 1/2 rho CdA |v| v)"),
    ("speed", 1.5, "tow speed U, m/s"),
    ("period", 8.0, "heave period T, s"),
    ("g", 9.8, "gravity, m/s^2"),
    ("rho", 1024.0, "water density, kg/m^3"),
    ("dt-out", 0.0, "outer step (tow point update and sample interval), s; 0: 0.04 s / N"),
    ("ramp-periods", 2.0, "half-cosine ramp of the heave amplitude, periods"),
    ("settle-periods", 40.0, "periods run before the fit window (after the heave start)"),
    ("fit-periods", 5.0, "whole periods in the least-squares fit window"),
]


def flag_attr(name):
    return name.replace("-", "_")


def cable_weight(c):
    return (c.mass_per_length - c.rho * math.pi * c.diameter ** 2 / 4.0) * c.g


def body_forces(c):
    """Steady force the cable must exert on the body: forward (its drag), up (net weight)."""
    return (0.5 * c.rho * c.body_cda * c.speed ** 2,
            (c.body_mass - c.rho * c.body_volume) * c.g)


def quasi_static(c, steps=4000):
    """MODEL.md section 9 from the body to the ship (RK4 in s): layback, depth, top tension."""
    w = cable_weight(c)
    u2 = c.speed ** 2

    def f(y):
        t, phi = y[0], y[1]
        co, si = math.cos(phi), math.sin(phi)
        rt = 0.5 * c.rho * math.pi * c.diameter * c.cdax * u2 * co * abs(co)
        rn = 0.5 * c.rho * c.diameter * c.cd * u2 * si * si
        k = 1.0 + t / c.ea
        return (w * si + rt, (w * co - rn) / t, k * co, k * si)

    fx, fz = body_forces(c)
    y = [math.hypot(fx, fz), math.atan2(fz, fx), 0.0, 0.0]
    h = c.length / steps
    for _ in range(steps):
        k1 = f(y)
        k2 = f([a + 0.5 * h * b for a, b in zip(y, k1)])
        k3 = f([a + 0.5 * h * b for a, b in zip(y, k2)])
        k4 = f([a + h * b for a, b in zip(y, k3)])
        y = [a + h / 6.0 * (p + 2 * q + 2 * r + s) for a, p, q, r, s in zip(y, k1, k2, k3, k4)]
    return {"layback_m": y[2], "depth_m": y[3], "ship_tension_n": y[0],
            "body_tension_n": math.hypot(fx, fz)}


def outer_step(c, nseg):
    """The outer step: --dt-out, or 0.04 s / N (2 ms at 20 segments, 1 ms at 40). MoorDyn moves
    the coupled tow point at the secant velocity of each outer step; the error that leaves in
    the top tension's damping part grows like dt_out / l (N40: amplitude +0.4 %, phase +0.6 deg
    at 5 ms, +0.09 % / +0.1 deg at 1 ms, extrapolating to ours at 0)."""
    return c.dt_out if c.dt_out > 0.0 else 0.04 / nseg


def time_step(c, nseg):
    """RK4 step from the axial node-to-node mode (see the docstring), at most DTM_MAX."""
    seg = c.length / nseg
    mu = c.mass_per_length + c.caax * c.rho * math.pi * c.diameter ** 2 / 4.0
    k = 4.0 * c.ea / (seg ** 2 * mu)      # omega^2
    b = 4.0 * c.ba / (seg ** 2 * mu)      # damping rate
    disc = b * b / 4.0 - k
    lam = b / 2.0 + math.sqrt(disc) if disc > 0 else math.sqrt(k)  # largest |eigenvalue|
    return min(DTM_MAX, 0.8 * 2.785 / lam)


@contextlib.contextmanager
def quiet_fds(path):
    """MoorDyn-C prints to the C stdout/stderr: send them to a file while it runs."""
    sys.stdout.flush()
    sys.stderr.flush()
    saved = os.dup(1), os.dup(2)
    with open(path, "ab") as sink:
        os.dup2(sink.fileno(), 1)
        os.dup2(sink.fileno(), 2)
        try:
            yield
        finally:
            os.dup2(saved[0], 1)
            os.dup2(saved[1], 2)
            os.close(saved[0])
            os.close(saved[1])


def aitken(x0, x1, x2, tiny):
    """The geometric limit of three samples; the last one when it no longer moves (< tiny)."""
    d1, d2 = x1 - x0, x2 - x1
    den = d2 - d1
    if (abs(d2) < tiny and abs(d1) < tiny) or den == 0.0:
        return x2
    r = d2 / d1 if d1 != 0.0 else 0.0
    if not -0.98 < r < 0.98:  # not a geometric approach (yet)
        return None
    return x2 - d2 * d2 / den


def harmonic_fit(taus, ys, omega):
    """Least squares y = a + b cos(omega tau) + c sin(omega tau): mean, amplitude, phase (deg)."""
    s = [[0.0] * 3 for _ in range(3)]
    r = [0.0] * 3
    for tau, y in zip(taus, ys):
        phi = (1.0, math.cos(omega * tau), math.sin(omega * tau))
        for i in range(3):
            r[i] += phi[i] * y
            for j in range(3):
                s[i][j] += phi[i] * phi[j]
    # 3x3 Gauss elimination with partial pivoting
    m = [row[:] + [rv] for row, rv in zip(s, r)]
    for i in range(3):
        p = max(range(i, 3), key=lambda k: abs(m[k][i]))
        m[i], m[p] = m[p], m[i]
        for k in range(i + 1, 3):
            f = m[k][i] / m[i][i]
            for j in range(i, 4):
                m[k][j] -= f * m[i][j]
    x = [0.0] * 3
    for i in (2, 1, 0):
        x[i] = (m[i][3] - sum(m[i][j] * x[j] for j in range(i + 1, 3))) / m[i][i]
    a, b, cc = x
    return {"mean": a, "amplitude": math.hypot(b, cc), "phase_deg": math.degrees(math.atan2(b, cc))}


def phase_diff(p, q):
    return (p - q + 180.0) % 360.0 - 180.0


def run_moordyn(c, nseg, amplitudes, workdir):
    """One segment count: calm steady state, then each heave amplitude from that state."""
    import moordyn  # noqa: checked in main

    os.makedirs(workdir, exist_ok=True)
    with open(os.path.join(workdir, "current_profile.txt"), "w") as f:
        f.write("--------------------- MoorDyn steady currents File -----------------\n"
                "uniform current: the water flows aft at the tow speed (ship's frame)\n"
                "z (m), ux (m/s), uy (m/s), uz (m/s)\n"
                f"-10000.0 {-c.speed!r} 0 0\n0.0 {-c.speed!r} 0 0\n")
    qs = quasi_static(c)
    dtm = time_step(c, nseg)
    path = os.path.join(workdir, "point_body.dat")
    with open(path, "w") as f:
        f.write(MOORDYN_INPUT.format(
            d=c.diameter, m=c.mass_per_length, ea=c.ea, ba=c.ba, cd=c.cd, ca=c.ca,
            cdax=c.cdax, caax=c.caax, zs=-SHIP_DEPTH, x0=round(-qs["layback_m"], 4),
            z0=round(-SHIP_DEPTH - qs["depth_m"], 4), bm=c.body_mass, bv=c.body_volume,
            bcda=c.body_cda, length=c.length, nseg=nseg, dtm=float(f"{dtm:.4g}"), g=c.g,
            rho=c.rho))
    wall0 = time.time()
    dt = outer_step(c, nseg)
    omega = 2.0 * math.pi / c.period
    result = {"segments": nseg, "dtm_s": float(f"{dtm:.4g}"), "dt_out_s": dt, "converged": False}
    with quiet_fds(os.path.join(workdir, "moordyn_console.txt")):
        system = moordyn.Create(path)
        try:
            x_rest = [0.0, 0.0, -SHIP_DEPTH]
            moordyn.Init_NoIC(system, x_rest, [0.0, 0.0, 0.0])
            ship = moordyn.GetPoint(system, 1)
            body = moordyn.GetPoint(system, 2)
            line = moordyn.GetLine(system, 1)

            seg = c.length / nseg

            def sample(v_top=0.0):
                """Ship point, body, top and bottom segment tensions. The top one is computed
                here, EA eps + BA eps', with the tow point's exact velocity v_top (vertical):
                MoorDyn's own (GetLineNodeTen) has the secant velocity of the last outer step,
                half a step late, which shifts the damping part (0.6 % and 0.9 deg in the
                top tension's first harmonic at dt_out 5 ms, 20 segments)."""
                a = moordyn.GetPointPos(ship)
                b = moordyn.GetPointPos(body)
                p = moordyn.GetLineNodePos(line, nseg - 1)
                vp = moordyn.GetLineNodeVel(line, nseg - 1)
                dr = [a[0] - p[0], a[1] - p[1], a[2] - p[2]]
                dv = [-vp[0], -vp[1], v_top - vp[2]]
                lstr = math.sqrt(sum(x * x for x in dr))
                strain = lstr / seg - 1.0
                rate = sum(x * y for x, y in zip(dr, dv)) / (lstr * seg)
                ts = abs((c.ea * strain if strain > 0.0 else 0.0) + c.ba * rate)
                tb = math.sqrt(sum(v * v for v in moordyn.GetLineNodeTen(line, 0)))
                return a, b, ts, tb

            # ---- calm water
            t = 0.0
            samples, limits = [], []
            steps_per_sample = int(round(SAMPLE_DT / dt))
            while t < CALM_MAX:
                for _ in range(steps_per_sample):
                    moordyn.Step(system, x_rest, [0.0, 0.0, 0.0], t, dt)
                    t += dt
                a, b, ts, tb = sample()
                row = (a[2] - b[2], a[0] - b[0], ts, tb)
                if not all(math.isfinite(v) for v in row):
                    raise RuntimeError(f"non-finite MoorDyn state at t = {t:g} s")
                samples.append(row)
                if t < CALM_MIN or len(samples) < 3:
                    continue
                limits.append([aitken(samples[-3][i], samples[-2][i], samples[-1][i],
                                      0.1 * (TOL_LIMIT_M if i < 2 else TOL_LIMIT_N))
                               for i in range(4)])
                recent = limits[-3:]
                if len(recent) == 3 and all(None not in lim for lim in recent):
                    spread = [max(lim[i] for lim in recent) - min(lim[i] for lim in recent)
                              for i in range(4)]
                    if max(spread[:2]) < TOL_LIMIT_M and max(spread[2:]) < TOL_LIMIT_N:
                        result["converged"] = True
                        break
            last = limits[-1] if limits and None not in limits[-1] else samples[-1]
            result["steady"] = dict(zip(STEADY_NAMES, last))
            result["steady_raw"] = dict(zip(STEADY_NAMES, samples[-1]))
            result["calm_s"] = t
            calm_state = moordyn.Serialize(system)
            t_calm = t

            # ---- heave, each amplitude from the calm state
            result["heave"] = []
            n_ramp = c.ramp_periods * c.period
            n_total = int(round((c.settle_periods + c.fit_periods) * c.period / dt))
            per_period = int(round(c.period / dt))
            n_fit = int(round(c.fit_periods)) * per_period
            for amp in amplitudes:
                moordyn.Deserialize(system, calm_state)

                def zeta(tau):
                    if tau <= 0.0:
                        return 0.0
                    r = 1.0 if tau >= n_ramp else 0.5 * (1.0 - math.cos(math.pi * tau / n_ramp))
                    return amp * r * math.sin(omega * tau)

                def zeta_rate(tau):
                    if tau <= 0.0:
                        return 0.0
                    if tau >= n_ramp:
                        return amp * omega * math.cos(omega * tau)
                    x = math.pi / n_ramp
                    r = 0.5 * (1.0 - math.cos(x * tau))
                    return amp * (0.5 * x * math.sin(x * tau) * math.sin(omega * tau)
                                  + r * omega * math.cos(omega * tau))

                taus, rec = [], {k: [] for k in HEAVE_NAMES}
                t = t_calm
                tmin = math.inf
                for k in range(n_total):
                    tau = k * dt
                    z0, z1 = zeta(tau), zeta(tau + dt)
                    moordyn.Step(system, [0.0, 0.0, -SHIP_DEPTH + z0],
                                 [0.0, 0.0, (z1 - z0) / dt], t, dt)
                    t += dt
                    a, b, ts, tb = sample(zeta_rate(tau + dt))
                    taus.append(tau + dt)
                    rec["ship_tension_n"].append(ts)
                    rec["body_tension_n"].append(tb)
                    rec["body_z_m"].append(b[2] + SHIP_DEPTH)
                    rec["body_x_m"].append(b[0] - a[0])
                    tmin = min(tmin, ts, tb)
                if not all(math.isfinite(v) for v in rec["body_z_m"][-n_fit:]):
                    raise RuntimeError(f"non-finite MoorDyn state in the heave, A = {amp} m")
                fits = {k: harmonic_fit(taus[-n_fit:], rec[k][-n_fit:], omega)
                        for k in HEAVE_NAMES}
                # settle time: per-period fits after the ramp
                settle = 0.0
                n_per = len(taus) // per_period
                for p in range(n_per - 1, -1, -1):
                    sl = slice(p * per_period, (p + 1) * per_period)
                    ok = True
                    for k in HEAVE_NAMES:
                        fp = harmonic_fit(taus[sl], rec[k][sl], omega)
                        ref = fits[k]
                        if (abs(fp["amplitude"] - ref["amplitude"]) > 2e-3 * ref["amplitude"]
                                or abs(phase_diff(fp["phase_deg"], ref["phase_deg"])) > 0.1):
                            ok = False
                            break
                    if not ok:
                        settle = (p + 1) * c.period
                        break
                result["heave"].append({"amplitude_m": amp, "period_s": c.period,
                                        "quantities": fits, "settle_s": settle,
                                        "min_tension_n": tmin})
        finally:
            moordyn.Close(system)
    result["t_sim_s"] = t_calm + len(amplitudes) * n_total * dt
    result["wall_s"] = time.time() - wall0
    return result


def moordyn_job(args):
    c, nseg, amplitudes, workdir = args
    try:
        return run_moordyn(c, nseg, amplitudes, workdir)
    except Exception as exc:  # reported per run
        return {"error": f"{type(exc).__name__}: {exc}", "segments": nseg}


def run_ours(binary, c, nseg, amplitudes):
    cmd = [binary, "--json", "--segments", str(nseg),
           "--amplitudes", ",".join(repr(a) for a in amplitudes)]
    for name, _, _ in CASE_FLAGS:
        value = outer_step(c, nseg) if name == "dt-out" else getattr(c, flag_attr(name))
        cmd += [f"--{name}", repr(float(value))]
    t0 = time.time()
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=900)
    if proc.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)} exited {proc.returncode}: {proc.stderr.strip()}")
    out = json.loads(proc.stdout)
    out.setdefault("wall_s", time.time() - t0)
    return out


def richardson(coarse, fine):
    return (4.0 * fine - coarse) / 3.0


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    src = ap.add_mutually_exclusive_group(required=True)
    src.add_argument("--ours", metavar="PATH", help="our example binary (point_body_tow)")
    src.add_argument("--moordyn-only", action="store_true", help="MoorDyn's numbers only")
    ap.add_argument("--segments", default="20,40", help="segment counts, comma separated")
    ap.add_argument("--amplitudes", default="1.0,0.05", help="heave amplitudes, m")
    for name, default, hlp in CASE_FLAGS:
        ap.add_argument(f"--{name}", type=float, default=default, help=f"{hlp} (default {default:g})")
    # Measured (docs/validation.md): at most 0.06 % / 0.07 deg / 0.000 m / 0.004 %, against a MoorDyn
    # 20-vs-40-segment difference of up to 0.86 % / 0.77 deg / 0.009 m / 0.58 %.
    ap.add_argument("--tol-amplitude", type=float, default=0.3,
                    help="first-harmonic amplitude tolerance, %% (default 0.3)")
    ap.add_argument("--tol-phase", type=float, default=0.3,
                    help="phase tolerance, deg (default 0.3)")
    ap.add_argument("--tol-m", type=float, default=0.01,
                    help="steady depth/layback and heave mean position tolerance, m (default 0.01)")
    ap.add_argument("--tol-tension", type=float, default=0.1,
                    help="steady and mean tension tolerance, %% (default 0.1)")
    ap.add_argument("--json", metavar="OUT", help="write every number to this JSON file")
    ap.add_argument("--jobs", type=int, default=min(2, os.cpu_count() or 1))
    ap.add_argument("--keep", action="store_true", help="keep the temporary directory")
    args = ap.parse_args()
    try:
        segs = [int(s) for s in args.segments.split(",") if s.strip()]
        amps = [float(s) for s in args.amplitudes.split(",") if s.strip()]
    except ValueError:
        print("point_body_heave.py: --segments and --amplitudes are comma-separated numbers",
              file=sys.stderr)
        return 2
    if not segs or min(segs) < 2 or not amps or min(amps) <= 0.0:
        print("point_body_heave.py: need segments >= 2 and amplitudes > 0", file=sys.stderr)
        return 2

    try:
        import moordyn  # noqa: F401
    except Exception as exc:  # ImportError, or a broken shared library
        print(f"point_body_heave.py: cannot import moordyn ({exc}); install it with "
              "`pip install moordyn` (MoorDyn v2)", file=sys.stderr)
        return 2
    try:
        from importlib.metadata import version
        md_version = version("moordyn")
    except Exception:
        md_version = "unknown"
    if args.ours and not (os.path.isfile(args.ours) and os.access(args.ours, os.X_OK)):
        print(f"point_body_heave.py: {args.ours} is not an executable file", file=sys.stderr)
        return 2

    case = argparse.Namespace(**{flag_attr(n): getattr(args, flag_attr(n)) for n, _, _ in CASE_FLAGS})
    qs = quasi_static(case)
    print(f"MoorDyn {md_version} (moordyn package); point body {case.body_mass:g} kg, "
          f"{case.body_volume:g} m^3, CdA {case.body_cda:g} m^2 on L {case.length:g} m, "
          f"EA {case.ea:g} N, BA {case.ba:g} N s; U {case.speed:g} m/s; heave "
          f"{'/'.join(f'{a:g}' for a in amps)} m, T {case.period:g} s; segments "
          f"{'/'.join(map(str, segs))}")
    print(f"quasi-static (MODEL section 9, continuous): depth {qs['depth_m']:.3f} m, layback "
          f"{qs['layback_m']:.3f} m, ship tension {qs['ship_tension_n']:.2f} N, body "
          f"{qs['body_tension_n']:.2f} N")
    tmp = tempfile.mkdtemp(prefix="point_body_heave_")
    ok = True
    out = {"moordyn_version": md_version, "case": vars(case), "amplitudes_m": amps,
           "quasi_static": qs, "moordyn": {}, "ours": {}}
    try:
        t0 = time.time()
        with concurrent.futures.ProcessPoolExecutor(max_workers=max(1, args.jobs)) as pool:
            # the most expensive (finest) run first
            # one MoorDyn job per (segments, amplitude), each from its own calm run (they are
            # identical), the most expensive (finest) first; then ours
            futs = {pool.submit(moordyn_job, (case, n, [amp],
                                              os.path.join(tmp, f"md_{n}_{ia}"))): (n, ia)
                    for n in sorted(segs, reverse=True) for ia, amp in enumerate(amps)}
            ours_futs = {}
            if args.ours:
                exe = os.path.abspath(args.ours)
                ours_futs = {pool.submit(run_ours, exe, case, n, amps): n
                             for n in sorted(segs, reverse=True)}
            parts = {futs[f]: f.result() for f in concurrent.futures.as_completed(futs)}
            md = {}
            for n in segs:
                pieces = [parts[(n, ia)] for ia in range(len(amps))]
                bad = [p for p in pieces if "error" in p]
                if bad:
                    md[n] = bad[0]
                    continue
                merged = dict(pieces[0])
                merged["heave"] = [p["heave"][0] for p in pieces]
                merged["t_sim_s"] = sum(p["t_sim_s"] for p in pieces)
                merged["wall_s"] = sum(p["wall_s"] for p in pieces)
                merged["converged"] = all(p["converged"] for p in pieces)
                md[n] = merged
            ours = {}
            for f in concurrent.futures.as_completed(ours_futs):
                n = ours_futs[f]
                try:
                    ours[n] = f.result()
                except Exception as exc:
                    print(f"N {n}: our model failed: {exc}")
                    ok = False
        wall = time.time() - t0
        for n in segs:
            out["moordyn"][str(n)] = md[n]
            if n in ours:
                out["ours"][str(n)] = ours[n]
        for n in sorted(segs):
            r = md[n]
            if "error" in r:
                print(f"N {n}: MoorDyn FAILED: {r['error']}")
                ok = False
                continue
            if not r["converged"]:
                print(f"N {n}: MoorDyn calm water did not converge by t = {r['calm_s']:g} s")
                ok = False
            print(f"N {n}: MoorDyn dtM {r['dtm_s'] * 1e3:.3g} ms, calm {r['calm_s']:g} s, "
                  f"simulated {r['t_sim_s']:g} s in {r['wall_s']:.1f} s wall (all its jobs)")
            if n in ours:
                print(f"N {n}: ours simulated {ours[n].get('t_sim_s', float('nan')):g} s in "
                      f"{ours[n].get('wall_s', float('nan')):.1f} s wall")
        # ---- steady
        for key in STEADY_NAMES:
            unit = "m" if key.endswith("_m") else "N"
            for n in sorted(segs):
                r = md[n]
                if "error" in r:
                    continue
                v = r["steady"][key]
                line = f"steady {key:<15} N {n:>3}: MoorDyn {v:10.3f} {unit}"
                if n in ours:
                    w = float(ours[n]["steady"][key])
                    if unit == "m":
                        d = w - v
                        good = abs(d) <= args.tol_m
                        line += f" | ours {w:10.3f} | diff {d:+.3f} m (tol {args.tol_m:g})"
                    else:
                        d = 100.0 * (w - v) / v
                        good = abs(d) <= args.tol_tension
                        line += f" | ours {w:10.3f} | diff {d:+.3f} % (tol {args.tol_tension:g})"
                    line += " ok" if good else " FAIL"
                    ok = ok and good
                print(line)
            if len(segs) >= 2 and all("error" not in md[n] for n in segs[-2:]):
                a, b = sorted(segs)[-2:]
                if b == 2 * a:
                    # positions converge at second order; an end segment's tension at first
                    # order (it is the tension half a segment in from the end)
                    va, vb = md[a]["steady"][key], md[b]["steady"][key]
                    lim, order = (richardson(va, vb), 2) if unit == "m" else (2.0 * vb - va, 1)
                    print(f"steady {key:<15} MoorDyn N{a}/N{b} limit (order {order}) "
                          f"{lim:10.3f} {unit} (quasi-static, continuous: {qs[key]:.3f})")
        # ---- heave
        for ia, amp in enumerate(amps):
            for key in HEAVE_NAMES:
                unit = "m" if key.endswith("_m") else "N"
                for n in sorted(segs):
                    r = md[n]
                    if "error" in r:
                        continue
                    h = r["heave"][ia]
                    q = h["quantities"][key]
                    line = (f"A {amp:g} {key:<15} N {n:>3}: MoorDyn mean {q['mean']:10.3f} amp "
                            f"{q['amplitude']:9.4f} {unit} phase {q['phase_deg']:+8.2f} deg")
                    if n in ours:
                        oq = None
                        for oh in ours[n]["heave"]:
                            if abs(float(oh["amplitude_m"]) - amp) < 1e-9 * max(1.0, amp):
                                oq = oh["quantities"][key]
                        if oq is None:
                            line += " | ours: missing FAIL"
                            ok = False
                        else:
                            dm = float(oq["mean"]) - q["mean"]
                            if unit == "m":
                                good_m = abs(dm) <= args.tol_m
                                mtxt = f"{dm:+.3f} m"
                            else:
                                dm = 100.0 * dm / q["mean"]
                                good_m = abs(dm) <= args.tol_tension
                                mtxt = f"{dm:+.3f} %"
                            da = 100.0 * (float(oq["amplitude"]) - q["amplitude"]) / q["amplitude"]
                            dp = phase_diff(float(oq["phase_deg"]), q["phase_deg"])
                            good = (good_m and abs(da) <= args.tol_amplitude
                                    and abs(dp) <= args.tol_phase)
                            line += (f" | ours mean {float(oq['mean']):10.3f} amp "
                                     f"{float(oq['amplitude']):9.4f} phase "
                                     f"{float(oq['phase_deg']):+8.2f} | diff mean {mtxt} amp "
                                     f"{da:+.2f} % phase {dp:+.2f} deg "
                                     f"{'ok' if good else 'FAIL'}")
                            ok = ok and good
                    print(line)
                if len(segs) >= 2:
                    a, b = sorted(segs)[-2:]
                    if b == 2 * a and all("error" not in md[n] for n in (a, b)):
                        qa, qb = md[a]["heave"][ia]["quantities"][key], md[b]["heave"][ia]["quantities"][key]
                        dm = qa["mean"] - qb["mean"]
                        mtxt = (f"{dm:+.3f} m" if unit == "m"
                                else f"{100.0 * dm / qb['mean']:+.3f} %")
                        print(f"A {amp:g} {key:<15} MoorDyn N{a} - N{b} (discretisation): mean "
                              f"{mtxt} amp {100.0 * (qa['amplitude'] / qb['amplitude'] - 1.0):+.2f}"
                              f" % phase {phase_diff(qa['phase_deg'], qb['phase_deg']):+.2f} deg")
            for n in sorted(segs):
                if "error" not in md[n]:
                    h = md[n]["heave"][ia]
                    print(f"A {amp:g} N {n}: MoorDyn settled (amplitudes 0.2 %, phases 0.1 deg) "
                          f"{h['settle_s']:g} s after the heave start; min tension "
                          f"{h['min_tension_n']:.1f} N")
        print(f"wall time {wall:.1f} s on {args.jobs} worker(s); "
              f"{'moordyn only' if args.moordyn_only else ('all within tolerance' if ok else 'FAILED')}")
        if args.json:
            with open(args.json, "w") as f:
                json.dump(out, f, indent=1)
    finally:
        if args.keep:
            print(f"kept {tmp}")
        else:
            shutil.rmtree(tmp, ignore_errors=True)
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
