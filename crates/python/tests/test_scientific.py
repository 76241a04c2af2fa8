"""The wheel in scientific Python: numpy state space against python-control and SciPy, the
simulation as arrays / xarray / pandas, labelled sweeps, study results as DataFrames, figures
rendered with Agg, and the core wheel without the optional extras."""

import builtins
import json
import sys

import numpy as np
import pytest

import ahv
import ahv.labelled
import ahv.lti
from conftest import run_ahv

V, H = 1788.2, 24.4


@pytest.fixture(scope="module")
def model(tmp_path_factory):
    p = tmp_path_factory.mktemp("m") / "paper.json"
    run_ahv("model", "paper", "--out", str(p))
    return str(p)


@pytest.fixture(scope="module")
def lin(model):
    return ahv.linearize(model, speed_m_s=V, altitude_km=H)


# ------------------------------------------------------------------ state space


def test_linearization_is_numpy_and_keeps_the_cli_keys(lin, model):
    assert isinstance(lin, dict) and isinstance(lin, ahv.lti.Linearization)
    assert lin.A.shape == (12, 12) and lin.B.shape == (12, 4)
    assert lin.C.shape == (14, 12) and lin.D.shape == (14, 4)
    assert lin.eigenvalues.dtype == complex
    assert lin.outputs[-2:] == ["altitude_m", "alpha_rad"]
    assert lin.units["q_rad_s"] == "rad/s" and lin.units["phi"] == "1"
    cli = json.loads(run_ahv("linearize", "--model", model, "--speed-m-s", str(V), "--altitude-km", str(H),
                             "--json").stdout)
    assert np.array_equal(lin.A, np.array(cli["a"])) and np.array_equal(lin.B, np.array(cli["b"]))
    # The eigenvalues are those of A (numpy's, an independent solver), as complex numbers.
    _same_spectrum(lin.eigenvalues, np.linalg.eigvals(lin.A))


def _same_spectrum(a, b):
    # Each eigenvalue of one within 1e-6 of one of the other (the neutral modes near 0 are a
    # defective cluster whose members move by ~sqrt(eps) between solvers).
    assert len(a) == len(b)
    for x in a:
        assert np.min(np.abs(b - x)) < 1e-6 * max(1.0, abs(x)), x
    for x in b:
        assert np.min(np.abs(a - x)) < 1e-6 * max(1.0, abs(x)), x


def test_to_control_and_scipy_agree_with_the_matrices(lin):
    control = pytest.importorskip("control")
    sys_ = lin.to_control()
    assert isinstance(sys_, control.StateSpace)
    assert np.array_equal(sys_.A, lin.A) and np.array_equal(sys_.B, lin.B)
    assert list(sys_.state_labels) == lin.states and list(sys_.input_labels) == lin.inputs
    _same_spectrum(control.poles(sys_), lin.eigenvalues)
    sp = lin.to_scipy()
    assert np.array_equal(sp.A, lin.A)


def test_alpha_output_row_matches_the_nonlinear_alpha(model, lin):
    # C's alpha row (θ − μ) against the simulated α after a small elevon doublet, open loop:
    # the deviations are small, so the linear output equals α to second order.
    r = ahv.simulate(model, speed_m_s=V, altitude_km=H, duration_s=1.0, controller="none",
                     doublets=[("de", 0.1, 0.4, 0.2)], rate_hz=50.0)
    a = r.arrays
    k = lin.outputs.index("alpha_rad")
    x = np.zeros((len(r.t), 12))
    x[:, lin.states.index("theta_rad")] = np.radians(a["pitch_deg"])
    x[:, lin.states.index("mu_rad")] = np.radians(a["flight_path_deg"])
    alpha = np.degrees(x @ lin.C[k])
    assert np.max(np.abs(alpha - a["alpha_deg"])) < 1e-6
    assert np.ptp(a["alpha_deg"]) > 0.01  # the doublet moved α


# ------------------------------------------------------------------ simulation


def test_simulation_arrays_dataset_and_frame(model):
    pytest.importorskip("xarray")
    pytest.importorskip("pandas")
    r = ahv.simulate(model, speed_m_s=V, altitude_km=H, duration_s=2.0, rate_hz=10.0)
    assert r["status"] == "completed" and len(r.t) == r["samples"]
    assert np.array_equal(r.arrays["speed_m_s"], [h["speed_m_s"] for h in r["history"]])
    ds = r.to_dataset()
    assert ds["altitude_m"].attrs["units"] == "m" and ds["alpha_deg"].attrs["units"] == "deg"
    assert ds.attrs["status"] == "completed"
    assert list(ds["t_s"].values) == list(r.t)
    df = r.to_pandas()
    assert df.index.name == "t_s" and np.array_equal(df["mach"].to_numpy(), r.arrays["mach"])


def test_open_loop_steps_and_doublets_equal_the_cli(model, tmp_path):
    from mcap.reader import make_reader

    kw = dict(speed_m_s=V, altitude_km=H, duration_s=1.5, rate_hz=20.0)
    py = ahv.simulate(model, controller="none", steps=[("phi", 0.2, 0.0, 0.05)],
                      doublets=[("de", 0.5, 0.6, 0.3)], **kw)
    out = tmp_path / "r.mcap"
    run_ahv("simulate", "--model", model, "--speed-m-s", str(V), "--altitude-km", str(H), "--duration-s", "1.5",
            "--rate-hz", "20", "--controller", "none", "--step", "phi:0.2:0:0.05", "--doublet", "de:0.5:0.6:0.3",
            "--out", str(out))
    with open(out, "rb") as f:
        cli = [json.loads(m.data) for _, _, m in make_reader(f).iter_messages(topics=["/ahv/state"])]
    assert [c["speed_m_s"] for c in cli] == list(py.arrays["speed_m_s"])
    assert [c["de1_deg"] for c in cli] == list(py.arrays["de1_deg"])
    with pytest.raises(ahv.InputError, match="channel"):
        ahv.simulate(model, steps=[("flap", 0.0, 1.0, 1.0)], **kw)
    with pytest.raises(ahv.InputError, match="controller"):
        ahv.simulate(model, controller="pid", **kw)


def test_a_python_controller_sees_alpha_beta_and_mach(model):
    seen = []

    def ctl(t, x):
        seen.append(x)
        return {}

    r = ahv.simulate(model, speed_m_s=V, altitude_km=H, duration_s=0.01, controller=ctl)
    assert seen and {"alpha_deg", "beta_deg", "mach", "dynamic_pressure_pa", "bank_deg"} <= set(seen[0])
    assert seen[0]["alpha_deg"] == pytest.approx(r["trim"]["alpha_deg"], abs=1e-9)
    assert seen[0]["mach"] == pytest.approx(r["trim"]["mach"], rel=1e-12)


# ------------------------------------------------------------------ labelled sweeps


@pytest.fixture(scope="module")
def engine_table():
    return ahv.engine_sweep(mach=[5.0, 6.0, 7.0], alpha_deg=[0.0, 4.0], beta_deg=[0.0], altitude_km=[24.4, 30.0],
                            phi=[0.0, 0.5, 1.0, 5.0])


def test_engine_sweep_as_dataset(engine_table):
    xr = pytest.importorskip("xarray")
    ds = ahv.labelled.to_dataset(engine_table, vehicle=None)
    assert isinstance(ds, xr.Dataset)
    assert tuple(ds["thrust_n"].dims) == ahv.labelled.ENGINE_AXES
    assert ds["thrust_n"].shape == (3, 2, 1, 2, 4)
    assert ds["alpha_deg"].attrs["units"] == "deg" and ds["thrust_n"].attrs["units"] == "N"
    assert ds["status"].dtype.kind == "U"
    assert "[engine]" in ds.attrs["vehicle_toml"] or "engine" in ds.attrs["vehicle_toml"]
    # Row k of the flat table is the C-order index of the grid.
    flat_thrust = np.ma.filled(engine_table["thrust_n"].astype(float), np.nan)
    assert np.array_equal(ds["thrust_n"].values.ravel(), flat_thrust, equal_nan=True)
    one = ds.sel(mach=6.0, alpha_deg=4.0, beta_deg=0.0, altitude_km=30.0, phi=0.5)
    p = ahv.engine_point(mach=6.0, alpha_deg=4.0, altitude_km=30.0, phi=0.5)
    assert float(one["thrust_n"]) == p["thrust_n"]
    # Masked cells are NaN, beside their reason: thrust only off "ok" rows, Isp also at δT 0.
    bad = np.isnan(ds["thrust_n"].values)
    assert np.array_equal(bad, ds["status"].values != "ok")
    no_isp = (ds["status"].values != "ok") | (ds["phi"] == 0.0).broadcast_like(ds["isp_s"]).values
    assert np.array_equal(np.isnan(ds["isp_s"].values), no_isp)
    ds2 = ahv.engine_sweep(mach=[6.0], alpha_deg=[0.0], beta_deg=[0.0], altitude_km=[30.0], phi=[0.5],
                           as_dataset=True)
    assert ds2.attrs["source"] == "ahv.engine_sweep" and "vehicle_toml" in ds2.attrs


def test_aero_sweep_as_dataset_and_frame():
    pytest.importorskip("xarray")
    pd = pytest.importorskip("pandas")
    ds = ahv.aero_sweep(mach=[5.0, 6.0], alpha_deg=[0.0, 2.0, 4.0], as_dataset=True)
    assert tuple(ds["c_lift"].dims) == ahv.labelled.AERO_AXES and ds["c_lift"].shape == (2, 3, 1, 1, 1, 1)
    assert ds["c_lift"].attrs["units"] == "1" and ds["mach"].attrs["units"] == "1"
    t = ahv.aero_sweep(mach=[5.0, 6.0], alpha_deg=[0.0, 2.0, 4.0])
    df = ahv.labelled.to_pandas(t)
    assert isinstance(df, pd.DataFrame) and len(df) == 6 and np.array_equal(df["c_lift"], t["c_lift"])
    with pytest.raises(ahv.InputError, match="tensor grid"):
        ahv.labelled.to_dataset({k: v[:5] for k, v in t.items()})


def test_the_core_wheel_works_without_the_extras(monkeypatch, engine_table, lin):
    # Without xarray, pandas, python-control and matplotlib: the dicts work, the conversions
    # raise ImportError naming the extra.
    real = builtins.__import__

    def no_extras(name, *a, **k):
        if name.split(".")[0] in {"xarray", "pandas", "control", "matplotlib"}:
            raise ImportError(f"No module named {name!r}")
        return real(name, *a, **k)

    for m in [m for m in sys.modules if m.split(".")[0] in {"xarray", "pandas", "control", "matplotlib"}]:
        monkeypatch.delitem(sys.modules, m)
    monkeypatch.setattr(builtins, "__import__", no_extras)
    t = ahv.engine_sweep(mach=[6.0], alpha_deg=[0.0], beta_deg=[0.0], altitude_km=[30.0], phi=[0.5])
    assert t["status"] == ["ok"]
    with pytest.raises(ImportError, match=r"ahv\[xarray\]"):
        ahv.labelled.to_dataset(t)
    with pytest.raises(ImportError, match=r"ahv\[pandas\]"):
        ahv.labelled.to_pandas(t)
    with pytest.raises(ImportError, match=r"ahv\[control\]"):
        lin.to_control()
    import importlib

    plot = importlib.import_module("ahv.plot")
    with pytest.raises(ImportError, match=r"ahv\[plot\]"):
        plot.engine(t)
    assert lin.A.shape == (12, 12)
