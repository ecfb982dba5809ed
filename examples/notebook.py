"""towfish-opt from Python, notebook style: sweep the towing point r_cx of the paper's towfish
(kim2020) and plot the worst-case elevator margin over the envelope and the pitch response to
a 50 N·m disturbance step. Runs headless (Matplotlib's Agg backend) and writes a PNG.

    pip install ./python matplotlib
    python examples/notebook.py [--out notebook.png]
"""

from __future__ import annotations

import argparse

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import towfish_opt as tf  # noqa: E402


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default="notebook.png", help="PNG to write")
    args = ap.parse_args()

    kim = tf.Problem.builtin("kim2020")
    best = tf.place(kim)
    x_g = best.max_margin.design.x_g_m

    # Margin: one [[point]] per r_cx at the max-margin CG; the case table gives each
    # condition's margin, the worst of which is the design's margin.
    r_cx = np.linspace(-0.15, 0.15, 61)
    d = kim.to_dict()
    d["point"] += [
        {"name": f"sweep{i}", "point_x_m": float(r), "cg_x_m": x_g} for i, r in enumerate(r_cx)
    ]
    cases = [p for p in tf.place(tf.Problem.from_dict(d)).points if p.name.startswith("sweep")]
    worst = np.array([min(e.margin_nm for e in p.entries) for p in cases])

    # Step responses: case (c) with a 50 N·m disturbance, towing point moved.
    steps = [
        (r, tf.simulate(kim, "c_dist50", r_cx_m=r, x_g_m=x_g, horizon_s=300.0))
        for r in (0.0, 0.05, 0.10)
    ]

    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(11, 4))
    ax1.plot(r_cx, worst, color="C0")
    ax1.axhline(kim.to_dict()["placement"]["required_margin_nm"], color="C3", ls="--",
                label="required margin")
    ax1.axvline(best.max_margin.design.r_cx_m, color="C2", ls=":", label="max-margin r_cx")
    ax1.set_xlabel("towing point r_cx [m forward of CB]")
    ax1.set_ylabel("worst-case elevator margin [N·m]")
    ax1.set_title(f"kim2020, x_g = {x_g:.4f} m")
    ax1.legend()
    for r, run in steps:
        settle = run.settling_time_s
        label = f"r_cx = {r:.2f} m" + (f" (t_s {settle:.2f} s)" if settle is not None else "")
        ax2.plot(run.t_s, run.theta_deg, label=label)
    ax2.set_xlabel("t [s]")
    ax2.set_ylabel("pitch θ [deg]")
    ax2.set_title("50 N·m pitching disturbance from t = 0")
    ax2.legend()
    fig.tight_layout()
    fig.savefig(args.out, dpi=100)
    i = int(np.argmax(worst))
    print(f"best worst-case margin on the sweep: {worst[i]:.2f} N·m at r_cx = {r_cx[i]:.3f} m")
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
