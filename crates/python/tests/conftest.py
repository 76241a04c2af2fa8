"""Shared pytest fixtures: the path of the `ahv` binary built by scripts/test.sh."""

import json
import os
import pathlib
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[3]


def ahv_bin() -> str:
    return os.environ.get("AHV_BIN", str(ROOT / "target" / "release" / "ahv"))


def run_ahv(*args: str, check: bool = True) -> subprocess.CompletedProcess:
    return subprocess.run([ahv_bin(), *args], capture_output=True, text=True, check=check)


def ahv_json(*args: str) -> dict:
    out = run_ahv(*args, "--json")
    return json.loads(out.stdout)


@pytest.fixture
def cli():
    return run_ahv
