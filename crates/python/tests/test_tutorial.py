"""The tutorial (examples/tutorial.py) runs from start to end and writes its figures."""

import os
import pathlib
import subprocess
import sys

import pytest

TUTORIAL = pathlib.Path(__file__).resolve().parents[1] / "examples" / "tutorial.py"


def test_tutorial_runs(tmp_path):
    for m in ["xarray", "pandas", "control", "matplotlib"]:
        pytest.importorskip(m)
    r = subprocess.run([sys.executable, str(TUTORIAL), str(tmp_path)], capture_output=True, text=True,
                       env=os.environ.copy(), timeout=600)
    assert r.returncode == 0, r.stderr[-3000:]
    for f in ["aero.png", "engine.png", "step_response.png"]:
        assert (tmp_path / f).read_bytes()[:4] == b"\x89PNG", f
    assert "completed" in r.stdout
