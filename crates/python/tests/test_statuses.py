"""Issue 26's three bugs, from Python: `fit` takes the sweeps as returned (the engine's word
column `mode` is left out, as `ahv fit` leaves a CSV column of words out); a design whose trim
ends at a limit is a status through every later step (CLI, wheel, Dask, OpenMDAO); a commanded
step that ends off its command is `not_tracked`, with the reason."""

import csv
import json
import subprocess

import numpy as np
import pytest

import ahv
import ahv.study
from conftest import ahv_bin, run_ahv

# ------------------------------------------------------------------ (a) fit of the sweeps


def _paper_aero_table():
    m = ahv.Model.paper()
    g = np.meshgrid([5.0, 6.0, 7.0], [-2.0, 4.0, 10.0], [-3.0, 0.0, 5.0], [-20.0, 0.0, 10.0], [-5.0, 20.0],
                    [-10.0, -2.0, 5.0, 10.0], indexing="ij")
    cols = [c.ravel() for c in g]
    aero = dict(zip(["mach", "alpha_deg", "beta_deg", "de1_deg", "de2_deg", "dr_deg"], cols))
    outs = [m.eval(mach=p[0], alpha_deg=p[1], beta_deg=p[2], de1_deg=p[3], de2_deg=p[4], dr_deg=p[5],
                   altitude_km=30.0) for p in zip(*cols)]
    for k, src in [("c_lift", "c_lift_a"), ("c_drag", "c_drag_a"), ("c_side", "c_side"), ("c_roll", "c_roll"),
                   ("c_pitch", "c_pitch_a"), ("c_yaw", "c_yaw")]:
        aero[k] = np.array([o[src] for o in outs])
    return aero


@pytest.fixture(scope="module")
def engine_sweep():
    return ahv.engine_sweep(mach=[5.0, 6.0, 7.0], alpha_deg=[-2.0, 4.0, 10.0], beta_deg=[0.0],
                            altitude_km=[24.4, 30.0], phi=[0.0, 0.3, 0.6, 1.0])


def test_fit_takes_the_engine_sweep_as_returned(engine_sweep):
    assert "mode" in engine_sweep and any(isinstance(m, str) for m in engine_sweep["mode"])
    aero = _paper_aero_table()
    fitted = ahv.fit(aero, engine_sweep)
    popped = dict(engine_sweep)
    popped.pop("mode")
    want = ahv.fit(aero, popped)
    # Leaving the word column out is the only difference: the same coefficients, bit for bit.
    assert fitted.to_json() == want.to_json()


def test_word_columns_are_left_out_never_an_error():
    x = np.linspace(0.0, 1.0, 9)
    y = 2.0 + 3.0 * x
    for words in (["a"] * 9, np.array(["a"] * 9), [None] * 9, ["ram", None] * 4 + [None], [b"x"] * 9):
        g = ahv.fit_terms({"x": x, "y": y, "mode": words}, "y", "1, x")
        assert np.allclose(g["coefficients"], [2.0, 3.0])
    # A column that is neither numbers nor words is still an error naming it.
    with pytest.raises(ahv.InputError, match="column \"bad\""):
        ahv.fit_terms({"x": x, "y": y, "bad": [[1.0, 2.0]] * 9}, "y", "1, x")


# ------------------------------------------------------------------ (b) a trim at a limit

LIMIT_STUDY = """
[study]
base = "paper"
sampling = "grid"
fidelity = "quick"
chunk_designs = 1
[[parameter]]
path = "vehicle.wing.span_m"
values = [0.33, 2.0]
[metrics]
cruise = [[1788.2, 24.4]]
mach = [6]
"""


def _rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


@pytest.fixture(scope="module")
def limit_study(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("limit")
    p = tmp / "limit.toml"
    p.write_text(LIMIT_STUDY)
    return p


def _check_limit_rows(rows):
    base, wide = rows
    assert base["status"] == "ok" and base["trim_status_1"] == "trimmed" and base["engine_status_1"] == "ok"
    # The 2 m wing trims at δT < 0: a status, the engine cells empty, the rest kept.
    assert wide["status"] == "ok", wide
    assert wide["trim_status_1"] == "limit_throttle"
    assert float(wide["phi_1"]) < 0.0
    assert wide["engine_status_1"] == "" and wide["isp_s_1"] == "" and wide["fuel_flow_kg_s_1"] == ""
    for k in ["volume_m3", "max_l_over_d", "alpha_deg_1", "de_deg_1", "friction_share_1"]:
        assert wide[k] != "", k
        float(wide[k])


def test_a_trim_at_a_limit_is_a_status_in_the_wheel_and_the_cli(limit_study, tmp_path):
    ahv.study.run(limit_study, out=tmp_path / "py")
    _check_limit_rows(_rows(tmp_path / "py" / "designs.csv"))
    run_ahv("study", "--study", str(limit_study), "--out", str(tmp_path / "cli"))
    assert (tmp_path / "cli" / "designs.csv").read_bytes() == (tmp_path / "py" / "designs.csv").read_bytes()


def test_a_trim_at_a_limit_is_a_status_on_dask(limit_study, tmp_path):
    distributed = pytest.importorskip("dask.distributed")
    with distributed.LocalCluster(n_workers=1, threads_per_worker=1, processes=False,
                                  dashboard_address=None) as cluster, distributed.Client(cluster) as client:
        ahv.study.run(limit_study, out=tmp_path / "dask", client=client)
    _check_limit_rows(_rows(tmp_path / "dask" / "designs.csv"))


def test_openmdao_outputs_a_limit_design_and_names_the_status_of_an_empty_metric(limit_study):
    om = pytest.importorskip("openmdao.api")
    from ahv.openmdao import DesignComponent

    prob = om.Problem(reports=False)
    prob.model.add_subsystem("d", DesignComponent(study=limit_study, metrics=["volume_m3", "phi_1"]),
                             promotes=["*"])
    prob.setup()
    prob.set_val("vehicle:wing:span_m", 2.0)
    prob.run_model()
    assert prob.get_val("phi_1")[0] < 0.0
    assert prob.get_val("volume_m3")[0] > 0.0
    prob = om.Problem(reports=False)
    prob.model.add_subsystem("d", DesignComponent(study=limit_study, metrics=["isp_s_1"]), promotes=["*"])
    prob.setup()
    prob.set_val("vehicle:wing:span_m", 2.0)
    with pytest.raises(om.AnalysisError, match="trim_status_1 = limit_throttle"):
        prob.run_model()


# ------------------------------------------------------------------ (c) not_tracked


@pytest.fixture(scope="module")
def paper_model(tmp_path_factory):
    p = tmp_path_factory.mktemp("m") / "paper.json"
    run_ahv("model", "paper", "--out", str(p))
    return p


def test_the_speed_step_is_tracked(paper_model):
    # The +20 m/s step of `ahv reproduce`: its ramp is stretched to the excess power (263 s);
    # 60 s after the step the run is honest about it, after the ramp it is on its command.
    kw = dict(speed_m_s=1788.2, altitude_km=24.4, dt_s=4e-3, rate_hz=0.2, speed_step_m_s=20.0, step_time_s=5.0)
    short = ahv.simulate(paper_model, duration_s=65.0, **kw)
    assert short["status"] == "not_tracked"
    assert "the reference ramp ends at t = 268.2 s" in short["detail"]
    ramp = short["tracking"]["ramp_s"]
    r = ahv.simulate(paper_model, duration_s=5.0 + ramp + 30.0, **kw)
    assert r["status"] == "completed", r["detail"]
    tr = r["tracking"]
    assert tr["tracked"] is True and tr["reason"] is None
    assert abs(tr["speed_error_m_s"]) <= 1.0 and abs(tr["altitude_error_m"]) <= 10.0
    assert max(r.arrays["phi"]) < 1.0  # never saturated


def test_a_run_that_ends_off_its_command_is_not_tracked(paper_model, tmp_path):
    # 10 s after a step at 5 s with the default 20 s ramp the reference is half way; with the
    # ramp at 0 s the command is a sharp 200 m step that 3 s cannot reach: not_tracked, why.
    kw = dict(speed_m_s=1788.2, altitude_km=24.4, duration_s=4.0, dt_s=2e-3, rate_hz=5.0,
              altitude_step_m=200.0, step_time_s=1.0, ramp_s=0.0)
    r = ahv.simulate(paper_model, **kw)
    assert r["status"] == "not_tracked"
    assert "H is" in r["detail"] and "tolerance" in r["detail"]
    assert r["tracking"]["tracked"] is False
    out = subprocess.run([ahv_bin(), "simulate", "--model", str(paper_model), "--speed-m-s", "1788.2",
                          "--altitude-km", "24.4", "--duration-s", "4", "--dt-s", "2e-3", "--rate-hz", "5",
                          "--altitude-step-m", "200", "--step-time-s", "1", "--ramp-s", "0",
                          "--out", str(tmp_path / "r.mcap"), "--json"],
                         capture_output=True, text=True, check=True)
    cli = json.loads(out.stdout)
    assert cli["status"] == "not_tracked" and cli["detail"] == r["detail"]
