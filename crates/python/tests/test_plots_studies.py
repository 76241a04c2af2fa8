"""ahv.study.sensitivity / optimize / table against the CLI's subcommands, and ahv.plot's
figures rendered to PNG with the Agg backend."""

import json
import pathlib
import subprocess

import numpy as np
import pytest

import ahv
import ahv.study
from conftest import ahv_bin, run_ahv

pd = pytest.importorskip("pandas")

STUDY = """
[study]
base = "paper"
sampling = "grid"
fidelity = "quick"
[[parameter]]
path = "vehicle.wing.span_m"
range = [0.30, 0.36]
levels = 3
[metrics]
cruise = [[1788.2, 24.4]]
mach = [6]
[optimize]
objective = "max_l_over_d"
sense = "maximize"
constraints = ["trim_status_1 == trimmed"]
max_evaluations = 6
"""


@pytest.fixture(scope="module")
def study(tmp_path_factory):
    p = tmp_path_factory.mktemp("st") / "s.toml"
    p.write_text(STUDY)
    return p


def test_sensitivity_frame_equals_the_cli(study):
    df = ahv.study.sensitivity(study, metrics=["volume_m3", "max_l_over_d"], steps=[0.2, 0.1])
    assert list(df.columns[:4]) == ["parameter", "metric", "fraction", "step"]
    assert len(df) == 4
    cli = json.loads(run_ahv("study", "sensitivity", "--study", str(study), "--metric", "volume_m3",
                             "--metric", "max_l_over_d", "--steps", "0.2,0.1", "--json").stdout)
    want = [(s["parameter"], s["metric"], st["derivative"]) for s in cli["sensitivities"] for st in s["steps"]]
    assert list(zip(df["parameter"], df["metric"], df["derivative"])) == want


def test_optimize_equals_the_cli(study, tmp_path):
    r = ahv.study.optimize(study, out=tmp_path / "py")
    run_ahv("study", "optimize", "--study", str(study), "--out", str(tmp_path / "cli"))
    for f in ["optimize.json", "optimize.md"]:
        assert (tmp_path / "py" / f).read_bytes() == (tmp_path / "cli" / f).read_bytes(), f
    h = r["history_frame"]
    assert list(h.columns) == ["poll", "vehicle.wing.span_m", "objective", "feasible"]
    assert len(h) == len(r["history"]) and r["optimum"] is not None


def test_table_is_a_frame_with_statuses(study, tmp_path):
    ahv.study.run(study, out=tmp_path / "run")
    df = ahv.study.table(tmp_path / "run")
    assert len(df) == 3 and list(df["status"]) == ["ok"] * 3
    assert np.allclose(df["vehicle.wing.span_m"], [0.30, 0.33, 0.36], rtol=1e-15)
    assert df["volume_m3"].dtype == float
    assert str(df["trim_status_1"].dtype) == "string"


def _png(fig, path):
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    FigureCanvasAgg(fig)
    fig.savefig(path, format="png")
    data = pathlib.Path(path).read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 2000
    return data


def test_figures_render_to_png(tmp_path, study):
    pytest.importorskip("matplotlib")
    import matplotlib

    matplotlib.use("Agg")
    import ahv.plot

    aero = ahv.aero_sweep(mach=[5.0, 6.0], alpha_deg=[-2.0, 2.0, 6.0, 10.0])
    fig = ahv.plot.aero_curves(aero)
    assert len(fig.axes) == 3 and len(fig.axes[0].lines) == 2
    # The plotted curve is the sweep's column (Mach 6, in α order).
    y = fig.axes[0].lines[1].get_ydata()
    assert np.array_equal(y, aero["c_lift"][aero["mach"] == 6.0])
    _png(fig, tmp_path / "aero.png")
    eng = ahv.engine_sweep(mach=[5.0, 6.0, 7.0], alpha_deg=[0.0], beta_deg=[0.0], altitude_km=[27.0],
                           phi=[0.2, 0.6])
    _png(ahv.plot.engine(eng, quantity="thrust_n"), tmp_path / "engine.png")
    m = ahv.Model.paper()
    c = ahv.corridor(m, speeds_m_s=list(np.linspace(1500, 2300, 9)), altitudes_km=list(np.linspace(22, 34, 7)))
    fig = ahv.plot.corridor(c)
    assert f"{c['inside']} of" in fig.axes[0].get_title()
    _png(fig, tmp_path / "corridor.png")
    sim = ahv.simulate(m, speed_m_s=1788.2, altitude_km=24.4, duration_s=3.0, rate_hz=10.0,
                       altitude_step_m=20.0, step_time_s=0.5, ramp_s=1.0)
    fig = ahv.plot.time_history(sim)
    assert len(fig.axes) == 6
    _png(fig, tmp_path / "sim.png")
    ahv.study.run(study, out=tmp_path / "run")
    t = ahv.study.table(tmp_path / "run")
    _png(ahv.plot.scatter_matrix(t, ["vehicle.wing.span_m"], ["volume_m3", "max_l_over_d"]), tmp_path / "sm.png")
    fig = ahv.plot.pareto(t, "volume_m3", "max_l_over_d")
    front = fig.axes[0].lines[0].get_xdata()
    assert len(front) >= 1
    _png(fig, tmp_path / "pareto.png")
