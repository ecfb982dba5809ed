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


def test_report_writes_the_cli_report(kim, tmp_path):
    r = tf.report(kim, out=tmp_path / "py", threads=2)
    assert r.unmet_requirements == [] and r.figures > 0
    for name in ("report.html", "report.md", "summary.json"):
        assert (tmp_path / "py" / name).is_file()
    subprocess.run(
        [str(CLI), "report", "--out", str(tmp_path / "cli"), "--threads", "2"],
        check=True, capture_output=True, cwd=REPO,
    )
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
