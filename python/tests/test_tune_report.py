"""tune_gains (2 threads, the GIL released) and report against the CLI."""

from __future__ import annotations

import json
import subprocess
import threading
import time

import pytest

import towfish_opt as tf
from conftest import CLI, REPO, assert_same, cli_json


def test_tune_gains_on_two_threads_equals_cli(kim):
    r = tf.tune_gains(kim, threads=2)
    want = cli_json("tune-gains", "--threads", "2", "--quiet")
    assert_same(r.to_dict(), want)
    assert (r.tuned.kp, r.tuned.kd, r.tuned.ki) == (
        want["tuned"]["kp"], want["tuned"]["kd"], want["tuned"]["ki"],
    )
    assert r.tuned.worst_settling_time_s < 5.0


def test_tune_gains_seed_and_thread_count(kim):
    one = tf.tune_gains(kim, seed=7, threads=1)
    assert_same(one.to_dict(), cli_json("tune-gains", "--seed", "7", "--threads", "1", "--quiet"))
    with pytest.raises(tf.ProblemError) as e:
        tf.tune_gains(kim, threads=0)
    assert e.value.keys == ["threads"]


def test_tune_gains_releases_the_gil(kim):
    ticks = 0
    done = threading.Event()

    def tick():
        nonlocal ticks
        while not done.is_set():
            ticks += 1
            time.sleep(0.001)

    t = threading.Thread(target=tick)
    t.start()
    start = time.perf_counter()
    tf.tune_gains(kim, threads=1)
    elapsed = time.perf_counter() - start
    done.set()
    t.join()
    # With the GIL held the ticker would stop for the whole tune.
    assert ticks >= 0.2 * elapsed / 0.001, (ticks, elapsed)


def test_tune_without_tuning_section_is_bad_input(kim):
    d = kim.to_dict()
    del d["tuning"]
    with pytest.raises(tf.ProblemError, match="tuning"):
        tf.tune_gains(tf.Problem.from_dict(d))


def _kim2020_edited(edits, count: int = -1) -> str:
    """problems/kim2020.toml with each (old, new) replaced (`count` times, every one by default);
    an edit whose text is not there fails the test rather than silently testing kim2020."""
    text = (REPO / "problems" / "kim2020.toml").read_text()
    for old, new in edits:
        assert old in text, old
        text = text.replace(old, new, count)
    return text


def _small_report_problem_text() -> str:
    """kim2020 with small swarms and short horizons (tests/report/fresh.rs's small_kim2020), its
    sea requirement in ss3 alone over one seed: the report's (and design's) plumbing at a
    fraction of the full tune's cost. The committed results are checked
    against the full problem by the Rust suite (tests/report)."""
    return _kim2020_edited([
        ("particles = 24\n", "particles = 4\n"),
        ("iterations = 25\n", "iterations = 2\n"),
        ("polish_iterations = 40\n", "polish_iterations = 3\n"),
        (
            "seed = 2020\n",
            "seed = 2020\nhorizon_s = 30.0\nsegments = 10\n"
            "roll_particles = 4\nroll_iterations = 2\nroll_polish_iterations = 3\n",
        ),
        ('sea_states = ["ss3", "ss4"]', 'sea_states = ["ss3"]'),
        ("pitch_rms_deg = { ss3 = 0.5, ss4 = 1.0 }", "pitch_rms_deg = { ss3 = 0.5 }"),
        ("seeds = 4\n", "seeds = 1\n"),
        ("check_horizon_s = 400.0", "check_horizon_s = 70.0"),
        ("horizon_s = 1500.0", "horizon_s = 60.0"),
        ("horizon_s = 660.0", "horizon_s = 70.0"),
    ])


def test_report_writes_the_cli_report(tmp_path):
    text = _small_report_problem_text()
    path = tmp_path / "small.toml"
    path.write_text(text)
    p = tf.Problem.from_toml(text, str(path), str(tmp_path))
    r = tf.report(p, out=tmp_path / "py", threads=2)
    assert r.figures > 0
    for name in ("report.html", "report.md", "summary.json"):
        assert (tmp_path / "py" / name).is_file()
    done = subprocess.run(
        [str(CLI), "report", str(path), "--out", str(tmp_path / "cli"), "--threads", "2"],
        capture_output=True, cwd=REPO,
    )
    # The same verdict as the library's: 0 when every requirement is met, 1 when not.
    assert done.returncode == (0 if r.unmet_requirements == [] else 1), done.stderr
    want = json.loads((tmp_path / "cli" / "summary.json").read_text())
    assert_same(r.summary.to_dict(), want)
    assert (tmp_path / "py" / "report.md").read_text() == (
        tmp_path / "cli" / "report.md"
    ).read_text()


def test_report_refuses_a_foreign_directory(kim, tmp_path):
    (tmp_path / "mine.txt").write_text("keep")
    with pytest.raises(tf.ProblemError):
        tf.report(kim, out=tmp_path)
    assert (tmp_path / "mine.txt").read_text() == "keep"


def _reduced_sea_problem_text() -> str:
    """kim2020 with a small sea tuning set: design (c) at 2 m/s, ss3, a short swarm."""
    return _kim2020_edited([
        ('points = ["c", "h"]', 'points = ["c"]'),
        ("include_max_margin = true", "include_max_margin = false"),
        ('conditions = ["slow", "fast"]', 'conditions = ["fast"]'),
        ("particles = 24", "particles = 6"),
        ("iterations = 25", "iterations = 3"),
        ("polish_iterations = 40", "polish_iterations = 4"),
        ('sea_states = ["ss3", "ss4"]', 'sea_states = ["ss3"]'),
        ("pitch_rms_deg = { ss3 = 0.5, ss4 = 1.0 }", "pitch_rms_deg = { ss3 = 0.5 }"),
        ("check_horizon_s = 400.0", "check_horizon_s = 100.0"),
    ], count=1)


def test_tune_gains_sea_objective_equals_cli(tmp_path):
    text = _reduced_sea_problem_text()
    path = tmp_path / "sea.toml"
    path.write_text(text)
    p = tf.Problem.from_toml(text, str(path), str(tmp_path))
    r = tf.tune_gains(p, threads=2, objective="sea")
    want = cli_json("tune-gains", str(path), "--objective", "sea", "--threads", "2", "--quiet")
    assert_same(r.to_dict(), want)
    assert r.objective == "sea"
    labels = [g["label"] for g in r.sea["gain_sets"]]
    assert labels == ["paper", "settling", "sea"]
    sea, settling = r.sea["gain_sets"][2], r.sea["gain_sets"][1]
    assert sea["worst_spectral_pitch_rms_deg"] <= settling["worst_spectral_pitch_rms_deg"]
    assert (r.tuned.kp, r.tuned.kd, r.tuned.ki) == (sea["kp"], sea["kd"], sea["ki"])
    with pytest.raises(tf.ProblemError):
        tf.tune_gains(p, objective="rms")
