"""design(): the recommended towfish and its verdicts, equal to `towfish-opt design --json`."""

from __future__ import annotations

import pytest

import towfish_opt as tf
from conftest import REPO, assert_same, cli_json
from test_tune_report import _small_report_problem_text

VERDICT_FIELDS = {"requirement", "value", "limit", "pass", "margin", "decided_by"}


@pytest.fixture(scope="module")
def small(tmp_path_factory):
    """The report tests' reduced kim2020 (small swarms, short horizons, the sea requirement in
    ss3 over one seed): the whole design in about 1.5 CPU-s."""
    path = tmp_path_factory.mktemp("design") / "small.toml"
    path.write_text(_small_report_problem_text())
    return path


def test_design_equals_cli_json(small):
    r = tf.design(tf.Problem.load(small), threads=2)
    # Exit 1 when a requirement is missed: the record is printed all the same.
    want = cli_json("design", str(small), "--threads", "2", ok_codes=(0, 1))
    assert_same(r.to_dict(), want)
    assert isinstance(r, tf.DesignRecord)
    assert r.problem == "kim2020"
    assert r.seed == 2020
    names = [v.requirement for v in r.verdicts]
    assert names[0] == "margin" and "settling" in names, names
    for v in r.verdicts:
        assert VERDICT_FIELDS <= set(v.keys()), v.keys()
        assert isinstance(v["pass"], bool)
        assert isinstance(v.limit, float)
        assert isinstance(v.decided_by, str) and v.decided_by
    assert r.meets_requirements == all(v["pass"] for v in r.verdicts)
    # The static margin is the max-margin placement's: 155.8 N·m over the 50 N·m required.
    margin = r.verdicts[0]
    assert margin["pass"] is True
    assert margin.limit == 50.0
    assert margin.value == pytest.approx(155.8, abs=0.1)
    assert margin.margin == pytest.approx(margin.value - margin.limit, abs=1e-9)
    assert r.configuration.point_x_m == pytest.approx(0.0446, abs=1e-4)


def test_design_seed_and_text_given_as_the_cli_reads_it(small):
    text = small.read_text()
    p = tf.Problem.from_toml(text, str(small), str(small.parent))
    r = tf.design(p, seed=3, threads=1)
    want = cli_json("design", str(small), "--seed", "3", "--threads", "1", ok_codes=(0, 1))
    assert_same(r.to_dict(), want)
    assert r.seed == 3


def test_design_bad_input_is_problem_error(small):
    p = tf.Problem.load(small)
    with pytest.raises(tf.ProblemError) as e:
        tf.design(p, threads=0)
    assert e.value.keys == ["threads"]
    # Requirements judged on the [tuning] set are refused without one, before any design.
    d = p.to_dict()
    del d["tuning"]
    with pytest.raises(tf.ProblemError, match="needs a \\[tuning\\] table") as e:
        tf.Problem.from_dict(d, base_dir=small.parent)
    assert e.value.keys == [
        "requirements.settling_s", "requirements.pitch_rms_deg", "requirements.heel_deg",
    ]
    d = p.to_dict()
    d["requirements"]["seeds"] = 0
    with pytest.raises(tf.ProblemError) as e:
        tf.Problem.from_dict(d)
    assert e.value.keys == ["requirements.seeds"]


def test_design_resizes_the_naca0018_elevators():
    p = tf.Problem.load(REPO / "problems" / "kim2020-naca0018.toml")
    r = tf.design(p, threads=2)
    c = r.configuration
    assert c.file_elevator_area_m2 == 0.025
    assert c.elevator_area_m2 == pytest.approx(0.055, abs=1e-12)
    assert [s.step for s in r.steps][:2] == ["placement", "elevators"]
    assert r.meets_requirements is True
    assert all(v["pass"] for v in r.verdicts)
