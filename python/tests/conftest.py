"""Shared fixtures: the kim2020 problem, the release CLI, and a JSON comparison to 1e-12."""

from __future__ import annotations

import json
import math
import os
import subprocess
from pathlib import Path

import pytest

import towfish_opt as tf

REPO = Path(__file__).resolve().parents[2]
CLI = Path(os.environ.get("TOWFISH_OPT_BIN", REPO / "target" / "release" / "towfish-opt"))
TOLERANCE = 1e-12


@pytest.fixture(scope="session")
def kim() -> tf.Problem:
    return tf.Problem.builtin("kim2020")


def cli_json(*args: str, ok_codes=(0,)) -> dict:
    """`towfish-opt ARGS --json`, parsed (the release binary; build it with
    `cargo build --release` or point TOWFISH_OPT_BIN at one)."""
    assert CLI.exists(), f"{CLI} missing: run `cargo build --release` at the repository root"
    done = subprocess.run([str(CLI), *args, "--json"], capture_output=True, text=True, cwd=REPO)
    assert done.returncode in ok_codes, done.stderr
    return json.loads(done.stdout)


def assert_same(got, want, path: str = "$") -> None:
    """Equal JSON, every number to TOLERANCE (relative above 1, absolute below)."""
    if isinstance(want, dict):
        assert isinstance(got, dict), path
        assert sorted(got) == sorted(want), f"{path}: keys {sorted(got)} != {sorted(want)}"
        for k in want:
            assert_same(got[k], want[k], f"{path}.{k}")
    elif isinstance(want, list):
        assert isinstance(got, list) and len(got) == len(want), f"{path}: lengths differ"
        for i, (g, w) in enumerate(zip(got, want)):
            assert_same(g, w, f"{path}[{i}]")
    elif isinstance(want, float) and not isinstance(want, bool):
        assert isinstance(got, (int, float)), path
        assert math.isclose(got, want, rel_tol=TOLERANCE, abs_tol=TOLERANCE), (
            f"{path}: {got!r} != {want!r}"
        )
    else:
        assert got == want, f"{path}: {got!r} != {want!r}"
