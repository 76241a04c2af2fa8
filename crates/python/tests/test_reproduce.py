"""`ahv.reproduce` against `ahv reproduce` (issue 25): one library call behind both front ends,
so the two write the same files, byte for byte, apart from the timing table of report.md (the
last section, `## Timing`: one `| step | seconds |` row per step and the total). `--quick`
takes about 2 s for the paper's vehicle and under 1 s for the winged-cone (release build)."""

import pathlib

import pytest

import ahv
from conftest import run_ahv


def files_of(root: pathlib.Path) -> list[str]:
    return sorted(str(p.relative_to(root)) for p in root.rglob("*") if p.is_file())


def split_timing(text: str) -> tuple[str, list[str]]:
    """The report before `## Timing`, and the step names of the timing table (not the times)."""
    head, sep, timing = text.partition("\n## Timing\n")
    assert sep, "report.md has a timing section"
    rows = [line for line in timing.splitlines() if line.startswith("| ")]
    assert rows[0] == "| step | seconds |"
    names = [line.split("|")[1].strip() for line in rows[1:]]
    return head, names


@pytest.mark.parametrize("preset", [None, "winged-cone"])
def test_reproduce_matches_the_cli(tmp_path, preset):
    cli_out, py_out = tmp_path / "cli", tmp_path / "py"
    args = ["reproduce", "--quick", "--quiet", "--out", str(cli_out)]
    if preset is not None:
        args += ["--preset", preset]
    run_ahv(*args)
    r = ahv.reproduce(py_out, quick=True, **({"preset": preset} if preset else {}))

    assert r["out"] == str(py_out)
    assert r["markdown"] == str(py_out / "report.md")
    assert r["kind"] == ("aero_only" if preset == "winged-cone" else "paper")
    # The summary lists every file written, and nothing else is in the folder.
    assert r["files"] == files_of(py_out)
    assert "report.md" in r["files"] and "aero.csv" in r["files"]
    assert [name for name, _ in r["steps"]] and r["total_secs"] > 0.0

    assert files_of(cli_out) == files_of(py_out)
    for name in files_of(cli_out):
        a, b = (cli_out / name).read_bytes(), (py_out / name).read_bytes()
        if name == "report.md":
            (ha, na), (hb, nb) = split_timing(a.decode()), split_timing(b.decode())
            assert ha == hb, "report.md differs before its timing table"
            assert na == nb == [s for s, _ in r["steps"]] + ["**total**"]
        else:
            assert a == b, f"{name} differs between ahv reproduce and ahv.reproduce"


def test_reproduce_bad_input(tmp_path):
    with pytest.raises(ahv.InputError, match="winged-cone"):
        ahv.reproduce(tmp_path / "x", preset="x-43", quick=True)
    f = tmp_path / "file"
    f.write_text("")
    with pytest.raises(ahv.InputError, match="not a folder"):
        ahv.reproduce(f, quick=True)
    with pytest.raises(ahv.InputError, match="give one of them"):
        ahv.reproduce(tmp_path / "y", preset="winged-cone", config=f, quick=True)
