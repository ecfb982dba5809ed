"""Problem: built in, from a file, from TOML text, the dict round trip, and bad input."""

from __future__ import annotations

import pytest

import towfish_opt as tf
from conftest import REPO, assert_same


def test_builtin_is_the_shipped_file(kim):
    assert kim.name == "kim2020"
    assert kim.path is None
    assert kim.to_toml() == (REPO / "problems" / "kim2020.toml").read_text()
    assert "c_dist50" in kim.scenario_names and "sea_ss4" in kim.scenario_names


def test_load_and_from_toml_give_the_same_problem(kim):
    path = REPO / "problems" / "kim2020.toml"
    loaded = tf.Problem.load(path)
    assert loaded.path == str(path)
    parsed = tf.Problem.from_toml(path.read_text())
    for p in (loaded, parsed):
        assert_same(tf.place(p).to_dict(), tf.place(kim).to_dict())


def test_dict_round_trip_keeps_every_number(kim):
    d = kim.to_dict()
    assert isinstance(d["scenario"], list) and d["scenario"][0]["name"] == kim.scenario_names[0]
    again = tf.Problem.from_dict(d)
    assert again.to_dict() == d
    assert_same(tf.place(again).to_dict(), tf.place(kim).to_dict())


def test_dict_edit_changes_the_answer(kim):
    d = kim.to_dict()
    d["placement"]["required_margin_nm"] = 1e6
    edited = tf.Problem.from_dict(d)
    # A margin the elevators cannot give is a status, not an exception.
    assert tf.place(edited).status == "below_required_margin"
    assert tf.place(kim).status == "feasible"


def test_bad_value_names_its_key(kim):
    d = kim.to_dict()
    d["vehicle"]["mass_kg"] = -5.0
    with pytest.raises(tf.ProblemError) as e:
        tf.Problem.from_dict(d)
    assert "vehicle.mass_kg" in e.value.keys
    assert "vehicle.mass_kg = -5" in str(e.value)
    key, value, reason = e.value.errors[e.value.keys.index("vehicle.mass_kg")]
    assert value == "-5" and reason


def test_unknown_key_and_syntax_errors_are_problem_errors(kim):
    d = kim.to_dict()
    d["vehicle"]["colour"] = "yellow"
    with pytest.raises(tf.ProblemError, match="colour"):
        tf.Problem.from_dict(d)
    with pytest.raises(tf.ProblemError) as e:
        tf.Problem.from_toml("name = [", source_name="broken.toml")
    assert "broken.toml:1" in str(e.value)
    assert isinstance(e.value, tf.TowfishError)


def test_unreadable_and_unrepresentable_inputs(tmp_path):
    with pytest.raises(tf.ProblemError, match="cannot read problem file"):
        tf.Problem.load(tmp_path / "missing.toml")
    with pytest.raises(tf.ProblemError) as e:
        tf.Problem.builtin("kim2021")
    assert e.value.keys == ["name"]
    with pytest.raises(tf.ProblemError, match="None"):
        tf.Problem.from_dict({"name": None})
