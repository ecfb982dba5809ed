"""examples/notebook.py runs headless and writes its PNG."""

from __future__ import annotations

import subprocess
import sys

from conftest import REPO


def test_notebook_example_writes_its_png(tmp_path):
    out = tmp_path / "notebook.png"
    done = subprocess.run(
        [sys.executable, str(REPO / "examples" / "notebook.py"), "--out", str(out)],
        capture_output=True, text=True, cwd=tmp_path, env={"MPLBACKEND": "Agg", "PATH": ""},
    )
    assert done.returncode == 0, done.stderr
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert out.stat().st_size > 10_000
    assert "best worst-case margin on the sweep" in done.stdout
