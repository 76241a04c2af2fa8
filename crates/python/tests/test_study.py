"""ahv.study: the same table in-process, on a Dask LocalCluster and from the CLI, byte for
byte; resume after an interrupted run; Sobol designs against SciPy's unscrambled sequence."""

import json
import os
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

import ahv
import ahv.study

STUDY = """
[study]
base = "paper"
sampling = "grid"
fidelity = "quick"
chunk_designs = 1
[[parameter]]
path = "vehicle.wing.span_m"
values = [0.33, 0.36]
[metrics]
cruise = [[1788.2, 24.4]]
mach = [6]
"""


def _files(d: Path) -> tuple[bytes, bytes]:
    return (d / "designs.csv").read_bytes(), (d / "study.json").read_bytes()


@pytest.fixture(scope="module")
def local_run(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("study")
    study = tmp / "span.toml"
    study.write_text(STUDY)
    out = tmp / "local"
    r = ahv.study.run(study, out=out)
    assert r["chunks"] == 2 and r["chunks_resumed"] == 0
    return study, out


def test_local_run_writes_the_table(local_run):
    _, out = local_run
    lines = (out / "designs.csv").read_text().splitlines()
    header = lines[0].split(",")
    assert header[:2] == ["design", "vehicle.wing.span_m"] and header[-1] == "status"
    for col in ["max_l_over_d", "dcn_dbeta_per_deg", "trim_status_1", "alpha_deg_1",
                "de_deg_1", "phi_1", "short_period_pole_1"]:
        assert col in header
    assert len(lines) == 3
    rows = [dict(zip(header, line.split(","))) for line in lines[1:]]
    assert [r["status"] for r in rows] == ["ok", "ok"]
    assert rows[0]["trim_status_1"] == "trimmed"
    summary = json.loads((out / "study.json").read_text())
    assert summary["counts"] == {"failed": 0, "invalid_config": 0, "ok": 2}


def test_dask_local_cluster_gives_the_same_bytes(local_run, tmp_path):
    distributed = pytest.importorskip("dask.distributed")
    study, out = local_run
    with distributed.LocalCluster(
        n_workers=2, threads_per_worker=1, processes=False, dashboard_address=None
    ) as cluster, distributed.Client(cluster) as client:
        r = ahv.study.run(study, out=tmp_path / "dask", client=client)
        # Both workers live in this process: their chunks share one pool of 2 threads.
        assert client.submit(ahv.study._worker_threads, pure=False).result() == 2
    assert r["chunks_resumed"] == 0
    assert _files(tmp_path / "dask") == _files(out)


def test_dask_worker_processes_run_chunks_on_their_own_threads(local_run, tmp_path):
    distributed = pytest.importorskip("dask.distributed")
    study, out = local_run
    with distributed.LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None
    ) as cluster, distributed.Client(cluster) as client:
        workers = sorted(client.scheduler_info()["workers"])
        assert len(workers) == 2
        # One thread each (not a pool of every core per worker process: 4 threads on 2 cores).
        threads = [
            client.submit(ahv.study._worker_threads, workers=[w], pure=False).result()
            for w in workers
        ]
        assert threads == [1, 1]
        ahv.study.run(study, out=tmp_path / "dask", client=client)
        ahv.study.run(study, out=tmp_path / "dask2", client=client, threads=2)
    assert _files(tmp_path / "dask") == _files(out)
    assert _files(tmp_path / "dask2") == _files(out)


def test_threads_give_the_same_bytes(local_run, tmp_path):
    study, out = local_run
    r = ahv.study.run(study, out=tmp_path / "one", threads=1)
    assert r["chunks_resumed"] == 0
    assert _files(tmp_path / "one") == _files(out)
    plan, _ = ahv._ahv._study_plan(study)
    one = ahv._ahv._study_run_chunk(plan, 1, 1)
    assert one == ahv._ahv._study_run_chunk(plan, 1, 3) == ahv._ahv._study_run_chunk(plan, 1)
    assert one == (out / "chunks" / "chunk_000001.json").read_text()
    for bad in [0, -1, 1025]:
        with pytest.raises(ahv.InputError, match=f"^threads = {bad}: allowed 1 to 1024"):
            ahv._ahv._study_run_chunk(plan, 0, bad)
    for bad in [0, 1025, 2.0, True]:
        with pytest.raises(ahv.InputError, match=r"^threads = .*: allowed (an integer )?1 to 1024"):
            ahv.study.run(study, out=tmp_path / "bad", threads=bad)


def test_resume_after_an_interrupted_run(local_run, tmp_path):
    study, out = local_run
    again = tmp_path / "again"
    shutil.copytree(out, again)
    (again / "chunks" / "chunk_000001.json").unlink()
    (again / "designs.csv").unlink()
    r = ahv.study.run(study, out=again)
    assert r["chunks_resumed"] == 1
    assert _files(again) == _files(out)
    # Another study on the same folder is refused.
    other = tmp_path / "other.toml"
    other.write_text(STUDY.replace("0.36", "0.37"))
    with pytest.raises(ahv.InputError, match="another study"):
        ahv.study.run(other, out=again)


@pytest.mark.skipif("AHV_BIN" not in os.environ, reason="needs AHV_BIN (a release ahv)")
def test_the_cli_gives_the_same_bytes(local_run, tmp_path):
    study, out = local_run
    cli = tmp_path / "cli"
    subprocess.run(
        [os.environ["AHV_BIN"], "study", "--study", str(study), "--out", str(cli)],
        check=True,
        capture_output=True,
    )
    assert _files(cli) == _files(out)
    assert (cli / "chunks" / "plan.json").read_bytes() == (out / "chunks" / "plan.json").read_bytes()
    # The CLI's figures are well-formed SVG (an XML parser reads them) with one marker per
    # design in each scatter panel: 6 default metrics x 1 parameter x 2 designs.
    import xml.etree.ElementTree as ET
    svg = "{http://www.w3.org/2000/svg}"
    for name in ["scatter_matrix.svg", "main_effects.svg", "pareto.svg"]:
        root = ET.parse(cli / name).getroot()
        assert root.tag == svg + "svg", name
    scatter = ET.parse(cli / "scatter_matrix.svg").getroot()
    assert len(scatter.findall(f".//{svg}circle")) == 6 * 1 * 2
    texts = " ".join(t.text or "" for t in scatter.iter(svg + "text"))
    assert "peak_heat_flux_w_m2 vs vehicle.wing.span_m" in texts


def test_sobol_designs_are_scipys_unscrambled_sequence(tmp_path):
    qmc = pytest.importorskip("scipy.stats.qmc")
    study = tmp_path / "sobol.toml"
    study.write_text(
        '[study]\nsampling = "sobol"\ndesigns = 16\n'
        '[[parameter]]\npath = "vehicle.wing.span_m"\nrange = [0.0, 1.0]\n'
        '[[parameter]]\npath = "vehicle.tail.height_m"\nrange = [0.0, 1.0]\n'
        '[[parameter]]\npath = "vehicle.wing.sweep_le_deg"\nrange = [0.0, 1.0]\n'
    )
    plan, chunks = ahv._ahv._study_plan(study)
    assert chunks == 4
    ours = np.array(json.loads(plan)["designs"])
    theirs = qmc.Sobol(d=3, scramble=False).random(16)
    np.testing.assert_array_equal(ours, theirs)


def test_bad_study_files_name_the_field(tmp_path):
    study = tmp_path / "bad.toml"
    study.write_text('[study]\nsampling = "lhs"\n[[parameter]]\npath = "vehicle.nope"\nrange = [1, 0]\n')
    with pytest.raises(ahv.InputError) as e:
        ahv.study.run(study, out=tmp_path / "out")
    for field in ["study.designs", "parameter[0].path", "parameter[0].range"]:
        assert field in str(e.value)


def test_engine_parameters_and_metrics_equal_the_cli(tmp_path):
    """Engine parameters (`engine.*`, the optional isolator length included) are study
    parameters, and the engine metrics (afterbody share at the trim, unstart margin and counts
    over the engine database, fixed-delta_T thrust slopes) are columns, the same bytes from the
    wheel and the CLI. A narrower burner (A4/A3 1.3) gives the afterbody a larger share."""
    study = tmp_path / "engine.toml"
    study.write_text(
        '[study]\nbase = "paper"\nsampling = "grid"\nfidelity = "quick"\nchunk_designs = 2\n'
        '[[parameter]]\npath = "engine.burner_area_ratio"\nvalues = [1.3, 2.0]\n'
        '[[parameter]]\npath = "engine.isolator_length_m"\nvalues = [0.4]\n'
        '[metrics]\ncruise = [[1788.2, 24.4]]\nmach = [6]\nthrust_phi = [0.25, 1.0]\n'
    )
    out = tmp_path / "py"
    ahv.study.run(study, out=out)
    lines = (out / "designs.csv").read_text().splitlines()
    header = lines[0].split(",")
    rows = [dict(zip(header, line.split(","))) for line in lines[1:]]
    assert [r["status"] for r in rows] == ["ok", "ok"]
    for col in ["afterbody_share_1", "unstart_margin", "unstarted_points", "choked_points",
                "thrust_mach_slope_n_phi_0p25_mach_5_6", "thrust_mach_slope_n_phi_1_mach_6_7",
                "thrust_mach_slope_min_n", "thrust_rises_at_falling_rate"]:
        assert col in header, col
    narrow, wide = (float(r["afterbody_share_1"]) for r in rows)
    assert 0.0 < wide < narrow < 1.0
    assert all(-10.0 < float(r["unstart_margin"]) <= 1.0 for r in rows)
    assert rows[1]["thrust_rises_at_falling_rate"] == "false"
    smallest = min(float(rows[1][c]) for c in header if c.startswith("thrust_mach_slope_n_"))
    assert float(rows[1]["thrust_mach_slope_min_n"]) == smallest
    cli = tmp_path / "cli"
    subprocess.run(
        [os.environ["AHV_BIN"], "study", "--study", str(study), "--out", str(cli)],
        check=True,
        capture_output=True,
    )
    assert _files(cli) == _files(out)
