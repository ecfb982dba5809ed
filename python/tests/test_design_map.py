"""design_map(): the dynamic design map, equal to `towfish-opt map --json`."""

from __future__ import annotations

import math

import pytest

import towfish_opt as tf
from conftest import assert_same, cli_json

TUNED = (11.3358, 3.0537, 9.9999)


def test_design_map_equals_cli_json(kim):
    m = tf.design_map(kim, grid=5, gains=TUNED)
    got = m.to_dict()
    assert got.pop("has_best") is True
    want = cli_json("map", "--quiet", "--grid", "5", "--gains", ",".join(map(str, TUNED)))
    assert_same(got, want)
    assert m.counts.ok + m.counts.infeasible == 25
    # values[j, i] is points[j * grid + i]; NaN without a value.
    v = m.values
    assert v.shape == (5, 5)
    for k, q in enumerate(want["points"]):
        j, i = divmod(k, 5)
        if q["value"] is None:
            assert math.isnan(v[j, i])
        else:
            assert v[j, i] == q["value"]
    assert m.best.value == pytest.approx(1.80, abs=0.05)


def test_design_map_with_the_papers_gains_has_no_best(kim):
    m = tf.design_map(kim, grid=3, gains="paper")
    assert m.has_best is False
    assert m.best is None
    assert m.counts.unsettled > 0


def test_design_map_bad_input(kim):
    for kwargs in (
        {"grid": 1, "gains": "paper"},
        {"gains": "soft"},
        {"gains": "paper", "seed": 3},
        {"gains": (1.0, 2.0, 0.0)},
        {"gains": "paper", "metric": "roll"},
    ):
        with pytest.raises(tf.ProblemError):
            tf.design_map(kim, **kwargs)
