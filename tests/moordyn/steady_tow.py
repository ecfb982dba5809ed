#!/usr/bin/env python3
"""Cross-check of the quasi-static tow cable (docs/MODEL.md section 9) against MoorDyn v2.

    python3 tests/moordyn/steady_tow.py --towfish-opt PATH_TO_BINARY [--cases all|quick]
    python3 tests/moordyn/steady_tow.py --reference-table [--cases all|quick]

For each case (U, L, C_t) it writes a problem file, runs `BINARY tow PROBLEM --speed U --length L
--json` (our answer: points[0]), runs MoorDyn-C through the `moordyn` Python package to a steady
state, and prints one line per case with both answers and their differences. --reference-table
compares MoorDyn with the inextensible figures of MODEL.md section 9 instead (MoorDyn's own
stretch, the sum over segments of (stretched - unstretched length) along each segment, is taken
off its depth and layback first; it is shown as `stretch`).

The MoorDyn model (ship's frame): the ship's tow point is a Fixed point at the origin, the water
flows aft at U (Currents = 1, a uniform current_profile.txt of -U in x); the towfish is a Free
point of mass 2450/9.8 kg, volume 0, CdA = 2 f_cx / (rho U^2) (MoorDyn's point drag is
1/2 rho CdA |v| v), so that the cable pulls it forward f_cx = 115 (U/1.5)^2 N and up 2450 N. Line:
d = 0.017 m, 1.1 kg/m, EA (--ea, default 1e8 N), Cd = C_n = 1.5 on d, CdAx = C_t on pi d (MoorDyn's
convention, the same as ours), g = 9.8, rho = 1024. MoorDyn-C does not apply currents during its
initial-condition solve, so it is skipped (Init_NoIC) and the line is integrated in time from a
crude straight-cable guess. The slowest mode (the whole cable swinging about the tow point, held
back by the cable's own normal drag) decays like exp(-t/130 s) at these speeds, so each quantity
is taken as the Aitken (geometric) limit of samples 25 s apart once three successive limits agree
to 1 mm (and 0.05 N); the raw value then is within a few cm and the limit within a fraction of a mm
of a run to t = 1500 s. Added mass does not enter the steady state: the axial added mass CaAx is
raised so that RK4 is stable at dtM = 3 ms with EA = 1e8 (the fast axial mode sets the step).

Discretisation: a 40-segment lumped-mass line differs from the continuous cable by about 0.07 m
in depth and 0.10 m in layback on U 1.5 / L 300, and 0.18 / 0.19 m on U 2.0 / L 300 (second order
in the segment length: 20/40/80/160 segments on U 1.5 give depth 210.622 / 210.807 / 210.859 /
210.873 m). So each case runs 40 and 80 segments and compares the Richardson limit
(4 x N80 - N40) / 3 with our model within --tol-m (0.05 m) and --tol-tension (0.5 %); the raw
40-segment result is also checked, more loosely: --tol-m-40 (0.30 m), the same tension tolerance.

Exit status: 0 all within tolerance, 1 some difference out of tolerance (or a run that did not
converge / failed), 2 `import moordyn` failed (pip install moordyn) or bad usage.
Installs nothing. MoorDyn's files go to a temporary directory that is removed.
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

RHO = 1024.0
G = 9.8
DIAM = 0.017
MASS_PER_M = 1.1
CN = 1.5
F_UP = 2450.0
FISH_MASS = F_UP / G  # 250 kg, volume 0: weight 2450 N down
W_WATER = (MASS_PER_M - RHO * math.pi * DIAM ** 2 / 4.0) * G  # 8.5022 N/m


def f_forward(speed):
    return 115.0 * (speed / 1.5) ** 2


# (U, L, C_t)
QUICK_CASES = [(1.5, 300.0, 0.0), (1.5, 300.0, 0.05)]
ALL_CASES = QUICK_CASES + [(1.0, 300.0, 0.0), (2.0, 300.0, 0.0), (1.5, 100.0, 0.0)]

# MODEL.md section 9, inextensible: depth, layback, top tension, top angle (None: not given).
REFERENCE_TABLE = {
    (1.0, 300.0, 0.0): (267.140, 126.354, 4721.82, 52.712),
    (1.5, 100.0, 0.0): (87.668, 43.950, 3198.07, 47.880),
    (1.5, 300.0, 0.0): (210.871, 200.873, 4245.56, 33.250),
    (2.0, 300.0, 0.0): (162.863, 241.083, 3843.21, 23.642),
    (1.5, 300.0, 0.05): (211.729, 200.188, 4698.78, None),
}

PROBLEM_TOML = """name = "moordyn_check"
[vehicle]
mass_kg = 300.0
inertia_pitch_kgm2 = 309.25
added_mass_surge_kg = -12.8397
added_mass_heave_kg = -276.2693
added_mass_pitch_kgm2 = -144.4516
damping_surge_kgps = -20.0
damping_heave_kgps = -200.0
damping_pitch_kgm2ps = -200.0
quad_damping_surge_kgpm = -30.0
quad_damping_heave_kgpm = -300.0
quad_damping_pitch_kgm2 = -300.0
weight_n = 2940.0
buoyancy_n = 490.0
[water]
density_kgpm3 = 1024.0
[tow]
speed_mps = {speed!r}
force_forward_n = 115.0
force_up_n = 2450.0
point_height_m = 0.2
[elevators]
area_m2 = 0.025
lift_slope_per_deg = 0.11
drag_slope_per_deg = 0.065
max_deflection_deg = 30.0
lever_arm_m = 1.7
[controller]
kp = 3.0
kd = 5.0
ki = 0.01
[placement]
point_x_range_m = [-0.15, 0.15]
cg_x_range_m = [-0.08, 0.08]
[cable]
diameter_m = 0.017
mass_kgpm = 1.1
normal_drag_coefficient = 1.5
tangential_drag_coefficient = {ct!r}
axial_stiffness_n = {ea!r}
length_m = {length!r}
"""

MOORDYN_INPUT = """--------------------- MoorDyn Input File ------------------------------------
towfish-opt steady tow cross-check (tests/moordyn/steady_tow.py)
---------------------- LINE TYPES ----------------------------------------------------------------
TypeName   Diam    Mass/m   EA      BA/-zeta  EI    Cd     Ca    CdAx    CaAx
(name)     (m)     (kg/m)   (N)     (N-s/-)   (N-m^2) (-)  (-)   (-)     (-)
cable      {d!r}   {m!r}    {ea!r}  -0.1      0     {cn!r} 1.0   {ct!r}  {caax!r}
---------------------- POINTS ---------------------------------------------------------------------
ID   Attachment  X       Y     Z      Mass   Volume  CdA    Ca
(#)  (word/ID)   (m)     (m)   (m)    (kg)   (m^3)   (m^2)  (-)
1    Fixed       0       0     0      0      0       0      0
2    Free        {x0!r}  0     {z0!r} {mass!r} 0     {cda!r} 0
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

DTM = 3e-3           # largest MoorDyn time step, s
CAAX_MAX = 300.0     # largest axial added mass coefficient
SAMPLE_DT = 25.0     # seconds between samples for the Aitken limit
T_MIN = 150.0        # no convergence test before this (initial transient)
T_MAX = 4000.0       # give up after this much simulated time
TOL_LIMIT_M = 1e-3   # three successive Aitken limits of depth and layback agree to this
TOL_LIMIT_N = 0.05   # and of the tensions to this


def initial_guess(speed, length):
    """Towfish start: a straight rigid cable in moment balance about the tow point, 0.97 L long."""
    drag_fish = f_forward(speed)

    def moment(theta):  # theta below horizontal; positive: weight wins (steeper)
        c, s = math.cos(theta), math.sin(theta)
        weight = (F_UP * length + W_WATER * length ** 2 / 2.0) * c
        drag = drag_fish * length * s + 0.5 * RHO * DIAM * CN * (speed * s) ** 2 * length ** 2 / 2.0
        return weight - drag

    lo, hi = 1e-3, math.pi / 2 - 1e-3
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        if moment(mid) > 0:
            lo = mid
        else:
            hi = mid
    theta = 0.5 * (lo + hi)
    chord = 0.97 * length
    return -chord * math.cos(theta), -chord * math.sin(theta)


def step_and_added_mass(ea, length, nseg):
    """dtM and CaAx: the axial node mode (omega = 2 sqrt(EA / (seg^2 mu_ax))) at omega dtM <= 2.0
    (RK4's limit is ~2.8 on the imaginary axis), with dtM <= 3 ms and CaAx <= 300."""
    seg = length / nseg
    area = math.pi * DIAM ** 2 / 4.0
    mu_ax = 4.0 * ea * DTM ** 2 / (2.0 ** 2 * seg ** 2)  # mass per metre needed at DTM
    caax = min(CAAX_MAX, max(0.0, (mu_ax - MASS_PER_M) / (RHO * area)))
    mu_ax = MASS_PER_M + caax * RHO * area
    omega = 2.0 * math.sqrt(ea / (seg ** 2 * mu_ax))
    return min(DTM, 2.0 / omega), caax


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


def aitken(x0, x1, x2):
    d1, d2 = x1 - x0, x2 - x1
    den = d2 - d1
    if abs(d2) < 1e-12 or den == 0.0:
        return x2
    r = d2 / d1 if d1 != 0.0 else 0.0
    if not 0.0 <= r < 0.98:  # not a geometric approach (yet)
        return None
    return x2 - d2 * d2 / den


def run_moordyn(speed, length, ct, ea, nseg, workdir):
    """Integrate MoorDyn to steady state. Returns a dict (raw and Aitken-limit values)."""
    import moordyn  # noqa: checked in main

    os.makedirs(workdir, exist_ok=True)
    with open(os.path.join(workdir, "current_profile.txt"), "w") as f:
        f.write("--------------------- MoorDyn steady currents File -----------------\n"
                "uniform current: the water flows aft at the tow speed (ship's frame)\n"
                "z (m), ux (m/s), uy (m/s), uz (m/s)\n"
                f"-10000.0 {-speed!r} 0 0\n0.0 {-speed!r} 0 0\n")
    x0, z0 = initial_guess(speed, length)
    cda = 2.0 * f_forward(speed) / (RHO * speed ** 2)
    dtm, caax = step_and_added_mass(ea, length, nseg)
    path = os.path.join(workdir, "tow.dat")
    with open(path, "w") as f:
        f.write(MOORDYN_INPUT.format(d=DIAM, m=MASS_PER_M, ea=float(ea), cn=CN, ct=float(ct),
                                     caax=round(caax, 3), x0=round(x0, 3), z0=round(z0, 3),
                                     mass=FISH_MASS, cda=cda, length=float(length), nseg=nseg,
                                     dtm=float(f"{dtm:.3g}"), g=G, rho=RHO))
    wall0 = time.time()
    names = ("depth", "layback", "top_tension", "fish_tension", "top_angle", "fish_angle")
    samples, limits = [], []
    result = {"nseg": nseg, "caax": caax, "dtm": dtm, "cda": cda, "converged": False}
    with quiet_fds(os.path.join(workdir, "moordyn_console.txt")):
        system = moordyn.Create(path)
        try:
            moordyn.Init_NoIC(system, [], [])
            ship = moordyn.GetPoint(system, 1)
            fish = moordyn.GetPoint(system, 2)
            line = moordyn.GetLine(system, 1)
            t = 0.0
            while t < T_MAX:
                moordyn.Step(system, [], [], t, SAMPLE_DT)
                t += SAMPLE_DT
                a = moordyn.GetPointPos(ship)
                b = moordyn.GetPointPos(fish)
                ftop = moordyn.GetLineNodeForce(line, nseg)   # end node at the ship
                ffish = moordyn.GetLineNodeForce(line, 0)     # end node at the towfish
                sample = (a[2] - b[2], a[0] - b[0],
                          math.sqrt(sum(c * c for c in ftop)), math.sqrt(sum(c * c for c in ffish)),
                          math.degrees(math.atan2(abs(ftop[2]), abs(ftop[0]))),
                          math.degrees(math.atan2(abs(ffish[2]), abs(ffish[0]))))
                if not all(math.isfinite(v) for v in sample):
                    raise RuntimeError(f"non-finite MoorDyn state at t = {t} s")
                samples.append(sample)
                if t < T_MIN or len(samples) < 3:
                    continue
                lim = [aitken(samples[-3][i], samples[-2][i], samples[-1][i])
                       for i in range(len(names))]
                limits.append(lim)
                recent = limits[-3:]
                if len(recent) == 3 and all(None not in lim for lim in recent):
                    spread = [max(lim[i] for lim in recent) - min(lim[i] for lim in recent)
                              for i in range(len(names))]
                    if max(spread[:2]) < TOL_LIMIT_M and max(spread[2:4]) < TOL_LIMIT_N:
                        result["converged"] = True
                        break
            # MoorDyn's own stretch: sum of (lstr - l) along each segment, (dz, dx) components.
            seg = length / nseg
            sdz = sdx = 0.0
            for i in range(nseg):
                p = moordyn.GetLineNodePos(line, i)
                q = moordyn.GetLineNodePos(line, i + 1)
                dx, dz = q[0] - p[0], q[2] - p[2]
                lstr = math.hypot(dx, dz)
                sdx += dx * (1.0 - seg / lstr)
                sdz += dz * (1.0 - seg / lstr)
        finally:
            moordyn.Close(system)
    result["t_sim"] = t
    result["wall"] = time.time() - wall0
    result["raw"] = dict(zip(names, samples[-1]))
    last = limits[-1] if limits and None not in limits[-1] else samples[-1]
    result["limit"] = dict(zip(names, last))
    result["stretch"] = {"depth": sdz, "layback": sdx}
    return result


def moordyn_job(args):
    speed, length, ct, ea, nseg, workdir = args
    try:
        return run_moordyn(speed, length, ct, ea, nseg, workdir)
    except Exception as exc:  # reported per case
        return {"error": f"{type(exc).__name__}: {exc}", "nseg": nseg}


def run_ours(binary, speed, length, ct, ea, workdir):
    problem = os.path.join(workdir, f"problem_U{speed}_L{length}_ct{ct}.toml")
    with open(problem, "w") as f:
        f.write(PROBLEM_TOML.format(speed=float(speed), ct=float(ct), ea=float(ea),
                                    length=float(length)))
    cmd = [binary, "tow", problem, "--speed", repr(float(speed)), "--length",
           repr(float(length)), "--json"]
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
    if proc.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)} exited {proc.returncode}: {proc.stderr.strip()}")
    point = json.loads(proc.stdout)["points"][0]
    if point.get("status", "ok") != "ok":
        raise RuntimeError(f"our model's status is {point.get('status')!r}")
    return {"depth": float(point["depth_m"]), "layback": float(point["layback_m"]),
            "top_tension": float(point["top_tension_n"]),
            "top_angle": float(point["top_angle_deg"]) if "top_angle_deg" in point else None}


def richardson(coarse, fine):
    return {k: (4.0 * fine[k] - coarse[k]) / 3.0 for k in coarse}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    src = ap.add_mutually_exclusive_group(required=True)
    src.add_argument("--towfish-opt", metavar="PATH", help="the towfish-opt binary")
    src.add_argument("--reference-table", action="store_true",
                     help="compare with MODEL.md section 9's inextensible figures instead")
    ap.add_argument("--cases", choices=("all", "quick"), default="quick")
    ap.add_argument("--ea", type=float, default=1e8, help="axial stiffness EA, N (default 1e8)")
    ap.add_argument("--tol-m", type=float, default=0.05,
                    help="depth/layback tolerance for the 40/80-segment Richardson limit, m")
    ap.add_argument("--tol-m-40", type=float, default=0.30,
                    help="depth/layback tolerance for the raw 40-segment result, m")
    ap.add_argument("--tol-tension", type=float, default=0.5, help="top tension tolerance, %%")
    ap.add_argument("--jobs", type=int, default=min(2, os.cpu_count() or 1))
    ap.add_argument("--keep", action="store_true", help="keep the temporary directory")
    args = ap.parse_args()

    try:
        import moordyn  # noqa: F401
    except Exception as exc:  # ImportError, or a broken shared library
        print(f"steady_tow.py: cannot import moordyn ({exc}); install it with "
              "`pip install moordyn` (MoorDyn v2)", file=sys.stderr)
        return 2
    try:
        from importlib.metadata import version
        md_version = version("moordyn")
    except Exception:
        md_version = "unknown"
    if args.towfish_opt and not (os.path.isfile(args.towfish_opt)
                                 and os.access(args.towfish_opt, os.X_OK)):
        print(f"steady_tow.py: {args.towfish_opt} is not an executable file", file=sys.stderr)
        return 2

    cases = ALL_CASES if args.cases == "all" else QUICK_CASES
    tmp = tempfile.mkdtemp(prefix="steady_tow_")
    print(f"MoorDyn {md_version} (moordyn package), EA {args.ea:g} N, RK4 at dtM <= {DTM} s, "
          f"segments 40 and 80; tolerances: Richardson limit {args.tol_m} m, 40 segments "
          f"{args.tol_m_40} m, top tension {args.tol_tension} %")
    ok = True
    try:
        ours = {}
        if args.towfish_opt:
            for case in cases:
                try:
                    ours[case] = run_ours(os.path.abspath(args.towfish_opt), *case, args.ea, tmp)
                except Exception as exc:
                    print(f"U {case[0]} L {case[1]:g} C_t {case[2]}: our model failed: {exc}")
                    ok = False
        jobs = [(case, nseg) for case in cases for nseg in (40, 80)]
        t0 = time.time()
        with concurrent.futures.ProcessPoolExecutor(max_workers=max(1, args.jobs)) as pool:
            futs = {pool.submit(moordyn_job, (*case, args.ea, nseg,
                                              os.path.join(tmp, f"md_{i}"))): (case, nseg)
                    for i, (case, nseg) in enumerate(jobs)}
            md = {futs[f]: f.result() for f in concurrent.futures.as_completed(futs)}
        total_wall = time.time() - t0

        for case in cases:
            speed, length, ct = case
            label = f"U {speed:.1f} L {length:g} C_t {ct:.2f}"
            r40, r80 = md[(case, 40)], md[(case, 80)]
            errs = [r.get("error") for r in (r40, r80) if "error" in r]
            errs += [f"{r['nseg']} segments did not converge by t = {r['t_sim']:g} s"
                     for r in (r40, r80) if "error" not in r and not r["converged"]]
            if errs:
                print(f"{label}: MoorDyn FAILED: {'; '.join(errs)}")
                ok = False
                continue
            ext = richardson(r40["limit"], r80["limit"])
            if args.reference_table:
                ref = REFERENCE_TABLE.get(case)
                if ref is None:
                    print(f"{label}: no reference figures")
                    continue
                other = {"depth": ref[0], "layback": ref[1], "top_tension": ref[2],
                         "top_angle": ref[3]}
                # take MoorDyn's own stretch off (Richardson limit of it too)
                st = richardson(r40["stretch"], r80["stretch"])
                for key in ("depth", "layback"):
                    ext[key] -= st[key]
                    r40["limit"][key] -= r40["stretch"][key]
                who = "table"
            elif case in ours:
                other, who = ours[case], "ours"
            else:
                continue
            d_ext = {k: ext[k] - other[k] for k in ("depth", "layback", "top_tension")}
            d_40 = {k: r40["limit"][k] - other[k] for k in ("depth", "layback", "top_tension")}
            pct_ext = 100.0 * d_ext["top_tension"] / other["top_tension"]
            pct_40 = 100.0 * d_40["top_tension"] / other["top_tension"]
            case_ok = (max(abs(d_ext["depth"]), abs(d_ext["layback"])) <= args.tol_m
                       and max(abs(d_40["depth"]), abs(d_40["layback"])) <= args.tol_m_40
                       and abs(pct_ext) <= args.tol_tension and abs(pct_40) <= args.tol_tension)
            ok = ok and case_ok
            ang = ""
            if other.get("top_angle") is not None:
                ang = f" top angle {who} {other['top_angle']:.3f} MD {ext['top_angle']:.3f};"
            stretch = ""
            if args.reference_table:
                stretch = (f" stretch(MD, removed) depth {r80['stretch']['depth']:+.3f} layback "
                           f"{r80['stretch']['layback']:+.3f};")
            print(f"{label}: {who} depth {other['depth']:.3f} layback {other['layback']:.3f} "
                  f"T {other['top_tension']:.2f} | MoorDyn N40 {r40['limit']['depth']:.3f} "
                  f"{r40['limit']['layback']:.3f} {r40['limit']['top_tension']:.2f}, "
                  f"N40/80 limit {ext['depth']:.3f} {ext['layback']:.3f} "
                  f"{ext['top_tension']:.2f} | d(limit) {d_ext['depth']:+.3f} m "
                  f"{d_ext['layback']:+.3f} m {pct_ext:+.3f} %; d(N40) {d_40['depth']:+.3f} m "
                  f"{d_40['layback']:+.3f} m {pct_40:+.3f} % |{ang}{stretch} towfish T "
                  f"{r40['limit']['fish_tension']:.2f} (want "
                  f"{math.hypot(f_forward(speed), F_UP):.2f}); t_sim {r40['t_sim']:g}/"
                  f"{r80['t_sim']:g} s, wall {r40['wall']:.1f}/{r80['wall']:.1f} s "
                  f"-> {'ok' if case_ok else 'FAIL'}")
        print(f"MoorDyn wall time {total_wall:.1f} s for {len(jobs)} runs on {args.jobs} "
              f"worker(s); {'all within tolerance' if ok else 'FAILED'}")
    finally:
        if args.keep:
            print(f"kept {tmp}")
        else:
            shutil.rmtree(tmp, ignore_errors=True)
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
