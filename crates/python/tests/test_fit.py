"""ahv-fit from Python: least squares against numpy, constraints, LASSO, and the paper model
against an independent hand-written evaluation of Eqs. 2-13 (paper-model.md §4, §5)."""

import json
import math
import os
import random
import warnings

import numpy as np
import pytest

import ahv
from conftest import ahv_bin, run_ahv


# ---------------------------------------------------------------- least squares vs numpy


def rel_close(a, b, rtol):
    a = np.asarray(a, dtype=float)
    b = np.asarray(b, dtype=float)
    return np.all(np.abs(a - b) <= rtol * np.maximum(np.abs(b), np.max(np.abs(b))))


def test_lstsq_matches_numpy():
    rng = np.random.default_rng(1)
    mach = rng.uniform(5, 7, 500)
    alpha = rng.uniform(-2, 10, 500)
    data = {"mach": mach, "alpha_deg": alpha}
    terms = "1, mach, alpha_deg, alpha_deg*mach, mach^2, alpha_deg^2"
    a = ahv.design_matrix(data, terms)
    # The design matrix itself, by hand.
    a_ref = np.column_stack([np.ones_like(mach), mach, alpha, alpha * mach, mach**2, alpha**2])
    assert np.array_equal(a, a_ref)
    b = 0.1 - 0.02 * mach + 0.07 * alpha + rng.normal(0, 1e-3, 500)
    x_np, *_ = np.linalg.lstsq(a_ref, b, rcond=None)
    r = ahv.lstsq(a, b)
    # Both backward-stable; cond(A) ~ 1e3, so 1e-8 relative (to the largest coefficient) holds.
    assert rel_close(r["coefficients"], x_np, 1e-8)
    # RE (Eq. 1) equals a direct computation from the returned coefficients.
    pred = a_ref @ r["coefficients"]
    re = np.linalg.norm(b - pred) / np.linalg.norm(b) * 100
    assert r["re_percent"] == pytest.approx(re, rel=1e-12)
    assert r["max_abs_error"] == pytest.approx(np.max(np.abs(b - pred)), rel=1e-9)
    r2 = 1 - np.sum((b - pred) ** 2) / np.sum((b - b.mean()) ** 2)
    assert r["r2"] == pytest.approx(r2, rel=1e-12)
    assert r["condition_number"] == pytest.approx(np.linalg.cond(a_ref), rel=1e-8)
    assert r["rank"] == 6 and not r["warnings"]
    # The generic fit gives the same numbers.
    g = ahv.fit_terms({**data, "y": b}, "y", terms)
    assert np.array_equal(g["coefficients"], r["coefficients"])
    assert g["terms"][3] == "alpha_deg*mach"


def test_weighted_lstsq_matches_numpy():
    rng = np.random.default_rng(2)
    a = rng.normal(size=(200, 4))
    b = rng.normal(size=200)
    w = rng.uniform(0.1, 2.0, 200)
    sw = np.sqrt(w)
    x_np, *_ = np.linalg.lstsq(a * sw[:, None], b * sw, rcond=None)
    r = ahv.lstsq(a, b, weights=w)
    assert rel_close(r["coefficients"], x_np, 1e-10)


def test_cross_validation_re():
    rng = np.random.default_rng(3)
    a = np.column_stack([np.ones(60), rng.uniform(-1, 1, 60)])
    b = 1 + 2 * a[:, 1] + rng.normal(0, 0.05, 60)
    r = ahv.lstsq(a, b, folds=4)
    cv = np.empty(60)
    for f in range(4):
        test = np.arange(60) % 4 == f
        x, *_ = np.linalg.lstsq(a[~test], b[~test], rcond=None)
        cv[test] = a[test] @ x
    assert r["cv_re_percent"] == pytest.approx(np.linalg.norm(b - cv) / np.linalg.norm(b) * 100, rel=1e-9)


def test_rank_deficient_warns_and_gives_minimum_norm():
    rng = np.random.default_rng(4)
    x = rng.uniform(-1, 1, 80)
    a = np.column_stack([np.ones(80), x, 2 * x, x**2])  # column 2 = 2 x column 1
    b = 0.5 + x - 0.3 * x**2 + rng.normal(0, 1e-3, 80)
    with pytest.warns(RuntimeWarning, match="rank-deficient"):
        r = ahv.lstsq(a, b)
    assert r["rank"] == 3
    assert r["condition_number"] is None
    x_np, _, rank, _ = np.linalg.lstsq(a, b, rcond=None)
    assert rank == 3
    # numpy's gelsd returns the minimum-norm solution too.
    assert rel_close(r["coefficients"], x_np, 1e-8)
    assert np.linalg.norm(r["coefficients"]) == pytest.approx(np.linalg.norm(x_np), rel=1e-9)


def test_bad_input_raises_input_error():
    with pytest.raises(ahv.InputError):
        ahv.lstsq(np.ones((3, 2)), np.ones(4))
    with pytest.raises(ahv.InputError):
        ahv.lstsq(np.ones((3, 2)), np.array([1.0, np.nan, 2.0]))
    with pytest.raises(ahv.InputError, match="masked"):
        ahv.lstsq(np.ones((3, 2)), np.ma.MaskedArray([1.0, 0.0, 2.0], mask=[False, True, False]))
    # A masked array without masked cells is an ordinary column.
    r = ahv.lstsq(np.ones((3, 1)), np.ma.MaskedArray([1.0, 2.0, 3.0], mask=False))
    assert r["coefficients"][0] == pytest.approx(2.0)
    with pytest.raises(ahv.InputError, match="position"):
        ahv.design_matrix({"mach": np.ones(3)}, "1, mach*")
    with pytest.raises(ahv.InputError, match="unknown variable"):
        ahv.design_matrix({"mach": np.ones(3)}, "1, speed")


def test_masked_cells_leave_a_column_out():
    # As an empty CSV cell does for `ahv fit --data`: the column is not in the table.
    x = np.linspace(0.0, 1.0, 11)
    y = 1.0 + 2.0 * x
    hole = np.ma.MaskedArray(x, mask=x == 0.5)
    g = ahv.fit_terms({"x": x, "y": y, "hole": hole}, "y", "1, x")
    assert np.allclose(g["coefficients"], [1.0, 2.0], rtol=0, atol=1e-12)
    with pytest.raises(ahv.InputError, match="unknown variable"):
        ahv.fit_terms({"x": hole, "y": y}, "y", "1, x")


# ---------------------------------------------------------------- constraints and LASSO


def test_constrained_fit_meets_its_constraints():
    rng = np.random.default_rng(5)
    a = np.column_stack([np.ones(300), rng.uniform(-1, 1, (300, 2))])
    b = a @ [1.0, 2.0, -0.5] + rng.normal(0, 0.01, 300)
    free = ahv.lstsq(a, b)["coefficients"]
    # Inactive bound: exactly the unconstrained fit.
    r = ahv.constrained_lstsq(a, b, constraints=[([0, 1, 0], "le", 10.0)])
    assert r["status"] == "solved" and r["active"] == []
    assert np.array_equal(r["coefficients"], free)
    # Active: x1 <= 1.5 and x0 + x2 = 0.25; the fitted value at (1, 1, 1) >= 1.6 stays inactive.
    cons = [([0, 1, 0], "le", 1.5), ([1, 0, 1], "eq", 0.25), ([1, 1, 1], "ge", 1.6)]
    r = ahv.constrained_lstsq(a, b, constraints=cons)
    assert r["status"] == "solved"
    x = r["coefficients"]
    # clarabel's default feasibility tolerance is 1e-8 (scaled problem): allow 1e-7.
    assert x[1] <= 1.5 + 1e-7
    assert abs(x[0] + x[2] - 0.25) <= 1e-7
    assert x.sum() >= 1.6 - 1e-7
    assert r["active"] == [0, 1]
    assert r["max_violation"] <= 1e-7
    # KKT check against an independent solve of the equality-constrained problem with x1 = 1.5
    # (the active set reported), by numpy.
    act = [cons[i] for i in r["active"]]
    c = np.array([row for row, _, _ in act], dtype=float)
    d = np.array([rhs for _, _, rhs in act])
    kkt = np.block([[a.T @ a, c.T], [c, np.zeros((len(act), len(act)))]])
    sol = np.linalg.solve(kkt, np.concatenate([a.T @ b, d]))
    assert np.allclose(x, sol[:3], rtol=1e-6, atol=1e-7)
    r = ahv.constrained_lstsq(a, b, constraints=[([1, 0, 0], "ge", 1), ([1, 0, 0], "le", 0)])
    assert r["status"] == "infeasible" and r["coefficients"] is None


def test_lasso_path_drops_zero_terms():
    rng = np.random.default_rng(6)
    truth = np.array([0.5, 2.0, 0.0, -1.5, 0.0, 0.0, 1.0])
    a = np.column_stack([np.ones(500), rng.uniform(-1, 1, (500, 6))])
    b = a @ truth + rng.normal(0, 0.01, 500)
    kept = []
    for lam in [0.0, 0.05, 0.5, 2.0]:
        r = ahv.constrained_lstsq(a, b, lasso_lambda=lam, unpenalized=[0])
        assert r["status"] == "solved"
        kept.append(r["selected"])
    # Past a small penalty, exactly the true zeros are dropped and the rest kept.
    for sel in kept[2:]:
        assert sel == [bool(t != 0) for t in truth]


# ---------------------------------------------------------------- the paper model


def hand_eqs(x, r):
    """Eqs. 2-13 written out by hand from paper-model.md §4 with the §5 switches."""
    ma, b, h, dt = x["mach"], x["beta_deg"], x["altitude_km"], x["phi"]
    conv = (lambda v: math.radians(v)) if r["angles"] == "rad" else (lambda v: v)
    a, bb, e1, e2, dr = (conv(x[k]) for k in ("alpha_deg", "beta_deg", "de1_deg", "de2_deg", "dr_deg"))
    m = ma * math.cos(math.radians(b))
    s = r["c_side_sign"]
    out = {}
    out["c_lift_a"] = (0.1498 - 0.02751 * ma + 0.07235 * a - 0.003368 * a * ma + 0.002343 * ma**2
                       + 0.001185 * a**2 + 0.006515 * (e1 + e2))
    out["c_drag_a"] = (0.05099 - 0.004863 * ma + 0.002967 * a + 0.001364 * a**2
                       + 0.00053627 * (e1 + e2) + 0.0001313 * (e1**2 + e2**2))
    out["c_side"] = s * (0.04626 * bb - 0.002833 * bb * ma - 0.0003691 * a * bb
                         + (-0.007779 + 0.00050269 * ma) * dr)
    out["c_roll"] = ((0.008739 - 0.00045027 * ma) * bb + (0.003319 - 0.00021396 * ma) * dr
                     + (0.004906 - 0.00022831 * ma) * (e1 - e2))
    out["c_pitch_a"] = (0.2414 + r["c_ma_ma"] * ma + 0.1012 * a + 0.00121 * a**2
                        + (-0.03702 + 0.001733 * ma) * (e1 + e2))
    out["c_yaw"] = (-0.001495 * bb * ma - 0.00028642 * a * bb + 0.01215 * bb
                    + (-0.01255 + 0.00098133 * ma) * dr - 0.000027973 * dr**3
                    - 0.0000787 * (e1**2 - e2**2))
    last = m**2 if r["ct_last"] == "square" else m
    out["c_thrust_c"] = dt * (0.1029 - 0.02022 * m - 0.001757 * a + 0.000088233 * a**2 + 0.001221 * last)
    out["c_thrust_n"] = (0.03791 + 0.005176 * a - 0.01235 * m - 0.00054887 * m * a + 0.00096897 * last
                         + 0.05627 * dt - r["c_tn_adt"] * a * dt + 0.002103 * m * dt)
    le = 0.7215 + 0.02635 * a + 0.1147 * m - 0.002795 * m * a
    if r["c_le"] == "sqrt_dt":
        le += -0.5782 * math.sqrt(m) + 0.2894 * dt - 0.004363 * a * dt + 0.01083 * m * dt
    elif r["c_le"] == "ocr":
        le += -0.5782 * m * dt
    else:
        le += -0.5782 * math.sqrt(m)
    out["c_lift_e"] = le
    out["c_drag_e"] = 0.002339 * a + 0.00012182 * a**2 - 0.00033126 * m * a + r["c_de_alpha_phi"] * a * dt
    me = -0.8297 + 0.2703 * m - 0.1133 * a - 1.2315 * dt + 0.01695 * a * dt - 0.04602 * m * dt
    if r["c_me"] == "full":
        me += -0.02121 * m**2 + 0.01201 * m * a
    out["c_pitch_e"] = me
    out["fuel_flow"] = dt * (r["mdot_c0"] - 0.05455 * a + 0.001599 * a**2 - 0.204 * h + 0.486 * m
                             + 0.002515 * a * h + 0.003635 * h**2 - 0.008598 * m * a - 0.01216 * m * h)
    out["c_lift"] = out["c_lift_a"] + out["c_lift_e"]
    out["c_drag"] = out["c_drag_a"] + out["c_drag_e"]
    out["c_pitch"] = out["c_pitch_a"] + out["c_pitch_e"]
    out["c_thrust"] = out["c_thrust_c"] + out["c_thrust_n"]
    return out


DEFAULT = dict(c_de_alpha_phi=0.0055557, mdot_c0=2.4805, ixz=43.0, c_le="sqrt_dt", c_me="full",
               ct_last="square", angles="deg", c_ma_ma=0.01168, c_tn_adt=0.0007467, c_side_sign=1.0)
SWITCHES = [
    {},
    {"c_de_alpha_phi": -0.0063557},
    {"c_de_alpha_phi": 0.0063557},
    {"mdot_c0": 0.24805},
    {"ixz": 430.0},
    {"c_le": "ocr"},
    {"c_le": "sqrt"},
    {"c_me": "truncated"},
    {"ct_last": "linear"},
    {"angles": "rad"},
    {"c_ma_ma": 0.011618},
    {"c_tn_adt": 0.00077467},
    {"c_side_sign": -1.0},
]


def random_points(n, seed):
    rnd = random.Random(seed)
    for _ in range(n):
        yield {
            "mach": rnd.uniform(5, 7), "alpha_deg": rnd.uniform(-2, 10), "beta_deg": rnd.uniform(-6, 6),
            "de1_deg": rnd.uniform(-20, 20), "de2_deg": rnd.uniform(-20, 20), "dr_deg": rnd.uniform(-10, 10),
            "altitude_km": rnd.uniform(25, 35), "phi": rnd.uniform(0, 1),
        }


def close(got, want):
    # 1e-12 relative to the value (floor 1e-13 absolute for values that cancel to ~0): the two
    # evaluations differ only in the order of floating-point operations.
    return abs(got - want) <= 1e-12 * abs(want) + 1e-13


@pytest.mark.parametrize("switch", SWITCHES, ids=lambda s: ",".join(f"{k}={v}" for k, v in s.items()) or "default")
def test_cli_paper_model_equals_hand_written_eqs(tmp_path, switch):
    if not os.path.exists(ahv_bin()):
        pytest.skip(f"no ahv binary at {ahv_bin()} (set AHV_BIN)")
    r = {**DEFAULT, **switch}
    path = tmp_path / "paper.json"
    args = ["model", "paper", "--out", str(path)]
    for k, v in switch.items():
        args += ["--reading", f"{k}={v}"]
    run_ahv(*args)
    model = json.loads(path.read_text())
    assert model["vehicle"]["ixz_kg_m2"] == r["ixz"]
    for i, x in enumerate(random_points(4, hash(tuple(switch.items())) & 0xFFFF)):
        out = run_ahv("model", "eval", "--model", str(path), "--mach", repr(x["mach"]), "--alpha", repr(x["alpha_deg"]),
                      "--beta", repr(x["beta_deg"]), "--de1", repr(x["de1_deg"]), "--de2", repr(x["de2_deg"]),
                      "--dr", repr(x["dr_deg"]), "--altitude-km", repr(x["altitude_km"]), "--phi", repr(x["phi"]), "--json")
        got = json.loads(out.stdout)
        want = hand_eqs(x, r)
        for k, v in want.items():
            assert close(got[k], v), (switch, i, k, got[k], v)


@pytest.mark.parametrize("switch", SWITCHES, ids=lambda s: ",".join(f"{k}={v}" for k, v in s.items()) or "default")
def test_python_paper_model_equals_hand_written_eqs(switch):
    r = {**DEFAULT, **switch}
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        m = ahv.Model.paper(**switch)
    for x in random_points(20, 7):
        got = m.eval(**x)
        for k, v in hand_eqs(x, r).items():
            assert close(got[k], v), (switch, k, got[k], v)


def test_model_round_trip_and_vehicle(tmp_path):
    m = ahv.Model.paper()
    assert m.source == "paper"
    v = m.vehicle
    assert (v["mass_kg"], v["s_m2"], v["c_m"], v["b_m"]) == (671.33, 0.2986, 0.3732, 0.8)
    assert (v["ix_kg_m2"], v["iy_kg_m2"], v["iz_kg_m2"], v["ixz_kg_m2"]) == (34.13, 1040.0, 1034.0, 43.0)
    p = tmp_path / "m.json"
    m.save(p)
    back = ahv.Model.load(p)
    assert back.to_json() == m.to_json()
    d = back.to_dict()
    assert d["format"] == "ahv-model/1"
    assert d["validity"]["mach"] == {"min": 5.0, "max": 7.0}
    assert d["coefficients"]["c_lift_a"]["re_percent"] == 4.91
    with pytest.warns(RuntimeWarning, match="non-physical"):
        ahv.Model.paper(ixz=430)
    with pytest.raises(ahv.InputError, match="sqrt_dt"):
        ahv.Model.paper(c_le="nope")
    with pytest.raises(ahv.InputError):
        m.eval(mach=-6.0, alpha_deg=0.0, altitude_km=30.0)
    out = m.eval(mach=8.0, alpha_deg=0.0, altitude_km=30.0)
    assert out["outside_validity"] == ["mach"]


def test_twelve_fits_from_numpy_tables_recover_the_paper_model():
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
    g = np.meshgrid([5.0, 5.5, 6.0, 7.0], [-2.0, 3.0, 10.0], [-2.0, 0.0, 4.0], [25.0, 30.0, 35.0], [0.0, 0.4, 1.0],
                    indexing="ij")
    cols = [c.ravel() for c in g]
    engine = dict(zip(["mach", "alpha_deg", "beta_deg", "altitude_km", "phi"], cols))
    outs = [m.eval(mach=p[0], alpha_deg=p[1], beta_deg=p[2], altitude_km=p[3], phi=p[4]) for p in zip(*cols)]
    for k in ["c_thrust_c", "c_thrust_n", "c_lift_e", "c_drag_e", "c_pitch_e"]:
        engine[k] = np.array([o[k] for o in outs])
    engine["fuel_flow_kg_s"] = np.array([o["fuel_flow"] for o in outs])
    # Two rows of other statuses, one with garbage values, one masked as `engine_sweep` returns
    # it: both must be ignored. A column with a masked cell on an "ok" row (`isp_s` at phi = 0)
    # is left out, as `ahv fit` leaves out a CSV column with an empty cell.
    n = len(engine["mach"])
    for k in engine:
        engine[k] = np.append(engine[k], [1e6, 0.0])
    for k in ["c_thrust_c", "c_thrust_n", "c_lift_e", "c_drag_e", "c_pitch_e", "fuel_flow_kg_s"]:
        engine[k] = np.ma.MaskedArray(engine[k], mask=[False] * (n + 1) + [True])
    engine["status"] = ["ok"] * n + ["unstarted", "choked"]
    engine["isp_s"] = np.ma.MaskedArray(np.ones(n + 2), mask=[True] + [False] * (n + 1))
    fitted = ahv.fit(aero, engine)
    fd, pd = fitted.to_dict()["coefficients"], m.to_dict()["coefficients"]
    for name in pd:
        assert fd[name]["terms"] == pd[name]["terms"]
        assert np.allclose(fd[name]["values"], pd[name]["values"], rtol=1e-9, atol=1e-12), name
        assert fd[name]["re_percent"] < 1e-8
