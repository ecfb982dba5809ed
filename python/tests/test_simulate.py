"""simulate against the CLI's JSON (every kim2020 scenario, and with overrides), the NumPy
arrays (dtypes, shapes, against the CLI's CSV), cable runs, and bad input."""

from __future__ import annotations

import csv
import subprocess

import numpy as np
import pytest

import towfish_opt as tf
from conftest import CLI, REPO, assert_same, cli_json


@pytest.fixture(scope="module")
def all_runs(kim):
    return tf.simulate(kim)


def test_every_scenario_equals_cli_json(kim, all_runs):
    want = cli_json("simulate")
    runs = [r for r in all_runs if isinstance(r, tf.Run)]
    cable = [r for r in all_runs if isinstance(r, tf.CableRun)]
    assert len(runs) == len(want["runs"]) and len(cable) == len(want["cable_runs"])
    assert_same([r.to_dict() for r in runs], want["runs"])
    assert_same([r.to_dict() for r in cable], want["cable_runs"])
    # The 6-DOF runs (mode = "6dof") are the CLI's only: left out of simulate(kim).
    six_dof = {r["name"] for r in want["six_dof_runs"]}
    assert six_dof == {"c_roll20"}
    names = [n for n in kim.scenario_names if n not in six_dof]
    assert [r.name for r in runs] + [r.scenario for r in cable] == names


def test_metrics_are_attributes(all_runs):
    run = next(r for r in all_runs if isinstance(r, tf.Run) and r.name == "c_dist50")
    assert run.settling_time_s == run.metrics.settling_time_s
    assert run.settling_status == "settled" and run.settling_time_s > 0
    assert run.stability.status == "linearised" and run.stability.stable


def test_arrays_are_float64_on_the_grid(kim, all_runs):
    for run in all_runs:
        n = round(run.horizon_s / 0.01) + 1 if isinstance(run, tf.Run) else None
        for name, a in run.series.items():
            assert isinstance(a, np.ndarray) and a.ndim == 1, name
            assert a.dtype == (np.int64 if name == "slack_segments" else np.float64), name
            assert a.shape == run.t_s.shape, name
        if n is not None:
            assert run.t_s.shape == (n,)
            assert run.t_s[0] == 0.0 and run.t_s[-1] == pytest.approx(run.horizon_s)
            assert np.all(np.diff(run.t_s) > 0)
    run = all_runs[0]
    assert {"t_s", "theta_deg", "delta_deg", "q_degps", "disturbance_nm"} <= set(run.series)
    sea = next(r for r in all_runs if isinstance(r, tf.CableRun))
    assert {"t_s", "theta_deg", "depth_m", "towfish_tension_n", "heave_m"} <= set(sea.series)


def test_arrays_equal_the_cli_csv(kim, tmp_path):
    run = tf.simulate(kim, "c_dist50", sample_interval_s=0.1)
    out = tmp_path / "c.csv"
    subprocess.run(
        [str(CLI), "simulate", "--scenario", "c_dist50", "--csv", str(out)], check=True,
        capture_output=True, cwd=REPO,
    )
    rows = list(csv.DictReader(out.open()))
    assert len(rows) == run.t_s.size
    for col, decimals in [("t_s", 4), ("theta_deg", 9), ("delta_deg", 9), ("q_degps", 9)]:
        want = np.array([float(r[col]) for r in rows])
        np.testing.assert_allclose(getattr(run, col), want, rtol=0, atol=0.51 * 10.0**-decimals)


def test_overrides_equal_cli_flags(kim):
    got = tf.simulate(
        kim, ["c", "h"], kp=2.0, kd=1.5, disturbances=[(-30.0, 1.0)], horizon_s=20.0,
        mode="free", time_constant_s=0.1, rate_limit_degps=30.0, band_deg=0.2,
    )
    want = cli_json(
        "simulate", "--scenario", "c", "--scenario", "h", "--kp", "2", "--kd", "1.5",
        "--disturbance", "-30@1", "--horizon", "20", "--mode", "free", "--time-constant",
        "0.1", "--rate-limit", "30", "--band", "0.2",
    )
    assert_same([r.to_dict() for r in got], want["runs"])
    assert got[0].t_s.shape == (2001,)
    fixed = tf.simulate(kim, "c", fixed_step=True, r_cx_m=0.03, x_g_m=0.02, horizon_s=10.0)
    want = cli_json("simulate", "--scenario", "c", "--fixed-step", "--rcx", "0.03", "--xg",
                    "0.02", "--horizon", "10")
    assert_same(fixed.to_dict(), want["runs"][0])
    assert fixed.integration.method == "fixed_step"


def test_cable_run_equals_cli_json(kim):
    got = tf.simulate(kim, "heave_1m_8s", kp=2.0, horizon_s=120.0)
    want = cli_json("simulate", "--scenario", "heave_1m_8s", "--kp", "2", "--horizon", "120")
    assert isinstance(got, tf.CableRun)
    assert_same(got.to_dict(), want["cable_runs"][0])
    assert got.status == "ok" and got.pitch_rms_deg > 0
    assert got.t_s.shape == (12001,) and got.depth_m.dtype == np.float64


def test_bad_overrides_name_their_key(kim):
    cases = [
        (dict(kp=-1.0), "kp"),
        (dict(horizon_s=0.0), "horizon_s"),
        (dict(mode="sideways"), "mode"),
        (dict(colour=1), "colour"),
        (dict(disturbances=[(50.0,)]), "disturbances"),
        (dict(rtol=1e-300), "rtol"),
    ]
    for kwargs, key in cases:
        with pytest.raises(tf.ProblemError) as e:
            tf.simulate(kim, "c", **kwargs)
        assert e.value.keys == [key], kwargs
        assert str(e.value).startswith(f"{key} = "), str(e.value)
    with pytest.raises(tf.ProblemError, match="no such scenario") as e:
        tf.simulate(kim, "zz")
    assert e.value.keys == ["scenario"]


def test_no_trim_is_a_status_on_the_run(kim):
    # The elevators cannot hold 1e4 N·m: the run goes on, its stability says why.
    run = tf.simulate(kim, "c", disturbances=[(1e4, 0.0)], horizon_s=5.0)
    assert run.stability.status == "no_trim"
    assert run.settling_status in ("not_settled", "chattering")
