"""place and tow against the CLI's JSON on kim2020 (to 1e-12), statuses and bad input."""

from __future__ import annotations

import pytest

import towfish_opt as tf
from conftest import assert_same, cli_json


def test_place_equals_cli_json(kim):
    r = tf.place(kim)
    want = cli_json("place")
    got = r.to_dict()
    assert got.pop("status") == "feasible"
    assert_same(got, want)
    assert r.max_margin.design.r_cx_m == want["max_margin"]["design"]["r_cx_m"]


def test_place_fixed_placement_equals_cli_flags(kim):
    got = tf.place(kim, r_cx_m=0.02, x_g_m=-0.01).to_dict()
    got.pop("status")
    assert_same(got, cli_json("place", "--rcx", "0.02", "--xg", "-0.01"))


def test_place_bad_position_names_the_argument(kim):
    with pytest.raises(tf.ProblemError) as e:
        tf.place(kim, r_cx_m=1e3)
    assert e.value.keys == ["r_cx_m"]
    assert "r_cx_m = 1000" in str(e.value)


def test_tow_equals_cli_json(kim):
    r = tf.tow(kim)
    got = r.to_dict()
    assert got.pop("all_ok") is True
    assert_same(got, cli_json("tow"))
    got = tf.tow(kim, speeds_mps=[1.0, 2.0, 1.0], lengths_m=[100.0, 300.0]).to_dict()
    got.pop("all_ok")
    want = cli_json("tow", "--speed", "1", "--speed", "2", "--length", "100", "--length", "300")
    assert_same(got, want)
    assert len(got["points"]) == 4


def test_tow_length_for_depth_equals_cli_json(kim):
    got = tf.tow(kim, depth_m=150.0).to_dict()
    got.pop("all_ok")
    assert_same(got, cli_json("tow", "--depth", "150"))
    assert got["solved"] == "length"


def test_tow_bad_input(kim):
    with pytest.raises(tf.ProblemError) as e:
        tf.tow(kim, speeds_mps=[-1.0])
    assert e.value.keys == ["speeds_mps"]
    d = kim.to_dict()
    del d["cable"]
    d["scenario"] = [s for s in d["scenario"] if s.get("mode") != "cable"]
    d.pop("sea_state", None)
    for k in ("sea_states", "max_settling_s", "check_horizon_s"):  # the sea objective's keys
        d["tuning"].pop(k, None)
    # ... and the requirements judged on the cable (sea runs, the tow table).
    for k in ("pitch_rms_deg", "seeds", "cable_safety_factor", "design_depth_m", "max_cable_m"):
        d["requirements"].pop(k, None)
    with pytest.raises(tf.ProblemError, match="no \\[cable\\]"):
        tf.tow(tf.Problem.from_dict(d))
