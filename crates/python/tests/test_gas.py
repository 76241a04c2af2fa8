"""ahv gas relations and panel pressure methods against pygasflow (an independent Python
implementation) and the shared reference vectors (ahv_gas::cases).

Tolerances: where pygasflow evaluates the same closed form (normal shock, isentropic, ν(M),
Rayleigh star ratios) the two agree to rounding, 1e-10. Where pygasflow solves numerically its
own solver tolerance sets the bar: its oblique-shock β and inverse Prandtl–Meyer use bisection
(about 1e-7 relative here: 1e-6), its Taylor–Maccoll uses scipy solve_ivp at default tolerances
(1e-4). The panel-method bars are the issue's: 0.3 % (flat plate) and 1.5 % (tangent cone).
"""

import math
import warnings

import numpy as np
import pytest

import ahv

warnings.filterwarnings("ignore", category=UserWarning, module="pygasflow")
pgf = pytest.importorskip("pygasflow")
from pygasflow import (  # noqa: E402
    conical_shockwave_solver,
    isentropic_solver,
    normal_shockwave_solver,
    oblique_shockwave_solver,
    rayleigh_solver,
)
from pygasflow.isentropic import m_from_prandtl_meyer_angle, prandtl_meyer_angle  # noqa: E402

MACHS = [1.2, 1.5, 2.0, 3.0, 4.5, 6.0, 8.0, 12.0, 20.0]


def rel(a, b):
    return abs(a - b) / abs(b)


# ---------------------------------------------------------------- reference vectors


def evaluate(case):
    """Our value of every expected key, through the Python bindings."""
    r, i, g = case["relation"], case["inputs"], case["gamma"]
    m = i.get("mach")
    if r == "isentropic":
        return ahv.isentropic_ratios(m, g)
    if r == "normal_shock":
        return ahv.normal_shock(m, g)
    if r == "oblique_shock":
        s = ahv.oblique_shock(m, i["theta_deg"], g)
        return {**s, "detached": 1.0 if s["status"] == "detached" else 0.0}
    if r == "oblique_shock_dim":
        s = ahv.oblique_shock(m, i["theta_deg"], g)
        return {"p2_pa": s["p2_p1"] * i["p1_pa"], "t2_k": s["t2_t1"] * i["t1_k"], "m2": s["m2"]}
    if r == "theta_max":
        t, b = ahv.oblique_theta_max_deg(m, g)
        return {"theta_max_deg": t, "beta_at_max_deg": b}
    if r == "prandtl_meyer_nu":
        return {"nu_deg": ahv.prandtl_meyer_nu_deg(m, g)}
    if r == "prandtl_meyer_hall":
        return None  # Hall's unpolished start is internal to the Rust crate
    if r == "prandtl_meyer_inverse":
        return {"mach": ahv.prandtl_meyer_mach(i["nu_deg"], g)}
    if r in ("expansion", "expansion_dim"):
        e = ahv.prandtl_meyer_expand(m, i["turn_deg"], g)
        return {
            **e,
            "cp": (e["p2_p1"] - 1.0) * 2.0 / (g * m * m),
            "p2_pa": e["p2_p1"] * i.get("p1_pa", math.nan),
            "t2_k": e["t2_t1"] * i.get("t1_k", math.nan),
        }
    if r == "cone":
        c = ahv.taylor_maccoll(m, i["cone_deg"], g)
        return {"shock_deg": c["shock_deg"], "cp": c["cp"], "mach_surface": c["mach_surface"]}
    if r == "rayleigh":
        return ahv.rayleigh_heat_addition(m, i["tt2_over_tt1"], g)
    if r == "ramp_chain":
        a = ahv.oblique_shock(m, i["theta1_deg"], g)
        b = ahv.oblique_shock(a["m2"], i["theta2_deg"], g)
        e = ahv.prandtl_meyer_expand(b["m2"], i["turn_deg"], g)
        p3 = a["p2_p1"] * b["p2_p1"] * e["p2_p1"]
        return {
            "beta1_deg": a["beta_deg"], "p1_p_inf": a["p2_p1"], "m1": a["m2"], "p01_p0_inf": a["p02_p01"],
            "beta2_deg": b["beta_deg"], "p2_p_inf": a["p2_p1"] * b["p2_p1"], "m2": b["m2"],
            "p02_p0_inf": a["p02_p01"] * b["p02_p01"], "m3": e["m2"], "p3_p_inf": p3,
            "cp3": (p3 - 1) * 2 / (g * m * m),
        }
    if r == "rayleigh_choke":
        return {"tt_star_over_tt": 1.0 / ahv.rayleigh_ratios(m, g)["tt_over_tt_star"]}
    if r == "nozzle":
        a = ahv.isentropic_ratios(m, g)["area_ratio"] * i["area_ratio"]
        me = ahv.mach_from_area_ratio(a, g, "supersonic")
        p = ahv.isentropic_ratios(m, g)["p0_over_p"] / ahv.isentropic_ratios(me, g)["p0_over_p"]
        return {"mach_exit": me, "p_exit_over_p_in": p}
    raise AssertionError(f"unknown relation {r}")


CASES = ahv.gas_cases()


@pytest.mark.parametrize("case", CASES, ids=lambda c: f"{c['relation']}-{c['inputs']}")
def test_reference_vector_through_bindings(case):
    got = evaluate(case)
    if got is None:
        pytest.skip("internal-only relation")
    for key, want in case["expected"].items():
        have = got[key]
        if want == 0.0:
            assert have == 0.0, key
        else:
            assert rel(have, want) <= case["rel_tol"], (key, have, want, case["source"])


def pygasflow_value(case):
    """pygasflow's value of the expected keys, where it has the relation."""
    r, i, g = case["relation"], case["inputs"], case["gamma"]
    m = i.get("mach")
    if r == "isentropic":
        d = isentropic_solver("m", m, gamma=g, to_dict=True)
        return {"t0_over_t": 1 / d["tr"], "p0_over_p": 1 / d["pr"], "rho0_over_rho": 1 / d["dr"], "area_ratio": d["ars"]}
    if r == "normal_shock":
        d = normal_shockwave_solver("mu", m, gamma=g, to_dict=True)
        return {"p2_p1": d["pr"], "rho2_rho1": d["dr"], "t2_t1": d["tr"], "m2": d["md"], "p02_p01": d["tpr"]}
    if r == "oblique_shock" and "theta_deg" in i and i["theta_deg"] < ahv.oblique_theta_max_deg(m, g)[0] and i["theta_deg"] > 0.01:
        d = oblique_shockwave_solver("mu", m, "theta", i["theta_deg"], gamma=g, to_dict=True)
        pr = float(d["pr"])
        return {"beta_deg": d["beta"], "m2": d["md"], "p2_p1": pr, "rho2_rho1": d["dr"], "t2_t1": d["tr"],
                "p02_p01": d["tpr"], "cp": (pr - 1) * 2 / (g * m * m)}
    if r == "prandtl_meyer_nu":
        return {"nu_deg": prandtl_meyer_angle(m, g)}
    if r == "cone":
        d = conical_shockwave_solver(m, "theta_c", i["cone_deg"], gamma=g, to_dict=True)
        return {"shock_deg": d["beta"], "mach_surface": d["mc"], "cp": (float(d["pc_pu"]) - 1) * 2 / (g * m * m)}
    return None


@pytest.mark.parametrize("case", CASES, ids=lambda c: f"{c['relation']}-{c['inputs']}")
def test_reference_vector_agrees_with_pygasflow(case):
    """The reference vectors themselves, checked independently by pygasflow (same tolerance,
    or pygasflow's own solver tolerance 1e-4 for cones)."""
    theirs = pygasflow_value(case)
    if theirs is None:
        pytest.skip("pygasflow has no such relation")
    tol = max(case["rel_tol"], 1e-4 if case["relation"] == "cone" else 0.0)
    for key, want in case["expected"].items():
        if key in theirs:
            assert rel(float(theirs[key]), want) <= tol, (key, float(theirs[key]), want)


# ---------------------------------------------------------------- grids against pygasflow


@pytest.mark.parametrize("mach", MACHS)
def test_normal_shock_and_isentropic_grid(mach):
    ours = ahv.normal_shock(mach)
    d = normal_shockwave_solver("mu", mach, to_dict=True)
    for k_ours, k_pgf in [("p2_p1", "pr"), ("rho2_rho1", "dr"), ("t2_t1", "tr"), ("m2", "md"), ("p02_p01", "tpr")]:
        assert rel(ours[k_ours], float(d[k_pgf])) < 1e-10, k_ours
    for g in (1.2, 1.4, 5 / 3):
        i = ahv.isentropic_ratios(mach, g)
        d = isentropic_solver("m", mach, gamma=g, to_dict=True)
        assert rel(i["p0_over_p"], 1 / float(d["pr"])) < 1e-10
        assert rel(i["rho0_over_rho"], 1 / float(d["dr"])) < 1e-10
        assert rel(i["t0_over_t"], 1 / float(d["tr"])) < 1e-10
        assert rel(i["area_ratio"], float(d["ars"])) < 1e-10
        assert rel(ahv.mach_from_area_ratio(float(d["ars"]), g), mach) < 1e-12


@pytest.mark.parametrize("mach", MACHS)
def test_oblique_shock_grid(mach):
    tmax, _ = ahv.oblique_theta_max_deg(mach)
    for frac in (0.02, 0.1, 0.3, 0.6, 0.9, 0.99):
        theta = frac * tmax
        ours = ahv.oblique_shock(mach, theta)
        assert ours["status"] == "attached"
        d = oblique_shockwave_solver("mu", mach, "theta", theta, to_dict=True)
        for k_ours, k_pgf in [("beta_deg", "beta"), ("m2", "md"), ("p2_p1", "pr"), ("rho2_rho1", "dr"),
                              ("t2_t1", "tr"), ("p02_p01", "tpr")]:
            assert rel(ours[k_ours], float(d[k_pgf])) < 1e-6, (theta, k_ours, ours[k_ours], float(d[k_pgf]))
    assert ahv.oblique_shock(mach, tmax + 0.1)["status"] == "detached"


@pytest.mark.parametrize("gamma", [1.2, 1.4, 5 / 3])
def test_prandtl_meyer_and_inverse_grid(gamma):
    for mach in MACHS + [1.0001, 35.0]:
        nu = ahv.prandtl_meyer_nu_deg(mach, gamma)
        assert rel(nu, float(prandtl_meyer_angle(mach, gamma))) < 1e-10
        # Our inverse is polished to machine precision; pygasflow bisects (≈1e-7 relative).
        assert rel(ahv.prandtl_meyer_mach(nu, gamma), mach) < 1e-12
        if mach < 30:
            assert rel(ahv.prandtl_meyer_mach(nu, gamma), float(m_from_prandtl_meyer_angle(nu, gamma))) < 1e-6
    nu_max = 90 * (math.sqrt((gamma + 1) / (gamma - 1)) - 1)
    assert ahv.prandtl_meyer_mach(nu_max, gamma) is None
    e = ahv.prandtl_meyer_expand(6.0, nu_max - ahv.prandtl_meyer_nu_deg(6.0, gamma) + 0.5, gamma)
    assert e["vacuum"] and e["m2"] is None and e["p2_p1"] == 0.0


@pytest.mark.parametrize("mach", [1.5, 2.0, 4.0, 6.0, 10.0])
def test_taylor_maccoll_grid(mach):
    for cone in (2.0, 5.0, 10.0, 15.0, 20.0, 30.0):
        d = conical_shockwave_solver(mach, "theta_c", cone, to_dict=True)
        ours = ahv.taylor_maccoll(mach, cone)
        if not np.isfinite(float(d["beta"])):
            continue
        assert ours["status"] == "attached"
        assert rel(ours["shock_deg"], float(d["beta"])) < 1e-4
        assert rel(ours["mach_surface"], float(d["mc"])) < 1e-4
        cp_theirs = (float(d["pc_pu"]) - 1) * 2 / (1.4 * mach * mach)
        assert rel(ours["cp"], cp_theirs) < 1e-4
    # The per-Mach table agrees with the direct solve to 1e-4 (the crate's promise).
    angles = [1.0, 3.0, 7.5, 12.0, 25.0]
    for a, t in zip(angles, ahv.cone_table_cp(mach, angles)):
        assert t is not None and rel(t, ahv.taylor_maccoll(mach, a)["cp"]) < 1e-4


@pytest.mark.parametrize("mach", [0.3, 0.8, 1.5, 2.0, 3.0, 5.0])
def test_rayleigh_grid(mach):
    ours = ahv.rayleigh_ratios(mach)
    d = rayleigh_solver("m", mach, to_dict=True)
    for k_ours, k_pgf in [("tt_over_tt_star", "ttrs"), ("p_over_p_star", "prs"), ("t_over_t_star", "trs"),
                          ("pt_over_pt_star", "tprs")]:
        assert rel(ours[k_ours], float(d[k_pgf])) < 1e-10, k_ours
    # Heat addition on the entry branch: pygasflow inverts Tt/Tt* numerically (bisection, 1e-6).
    target = ours["tt_over_tt_star"] * 1.05
    r = ahv.rayleigh_heat_addition(mach, 1.05)
    if target > 1.0:
        assert r["status"] == "choked" and r["m2"] == 1.0
        return
    branch = "total_temperature_super" if mach > 1 else "total_temperature_sub"
    m2 = float(rayleigh_solver(branch, target, to_dict=True)["m"])
    assert r["status"] == "ok"
    assert rel(r["m2"], m2) < 1e-6
    d2 = rayleigh_solver("m", m2, to_dict=True)
    assert rel(r["p2_p1"], float(d2["prs"]) / float(d["prs"])) < 1e-5


# ---------------------------------------------------------------- panel pressure methods


@pytest.mark.parametrize("mach", [4.0, 6.0, 8.0, 10.0])
def test_flat_plate_tangent_wedge_and_prandtl_meyer(mach):
    """Thin flat plate at α: tangent wedge below, Prandtl–Meyer above = exact oblique shock plus
    expansion (pygasflow), 0.3 % on Cp_lower, Cp_upper, C_N, C_L and C_D (issue 3)."""
    g = 1.4
    for alpha in (2.0, 5.0, 10.0, 15.0, 20.0):
        lower = ahv.pressure_coefficient("tangent-wedge", mach, alpha)
        upper = ahv.pressure_coefficient("prandtl-meyer", mach, -alpha)
        assert not lower["fallback"] and not upper["fallback"]
        pr = float(oblique_shockwave_solver("mu", mach, "theta", alpha, to_dict=True)["pr"])
        cp_lo = (pr - 1) * 2 / (g * mach * mach)
        nu2 = float(prandtl_meyer_angle(mach, g)) + alpha
        m2 = float(m_from_prandtl_meyer_angle(nu2, g))
        p_up = (1 + 0.2 * mach**2) ** 3.5 / (1 + 0.2 * m2**2) ** 3.5
        cp_up = (p_up - 1) * 2 / (g * mach * mach)
        assert rel(lower["cp"], cp_lo) < 3e-3
        assert rel(upper["cp"], cp_up) < 3e-3
        a = math.radians(alpha)
        cn_ours, cn = lower["cp"] - upper["cp"], cp_lo - cp_up
        assert rel(cn_ours, cn) < 3e-3
        assert rel(cn_ours * math.cos(a), cn * math.cos(a)) < 3e-3  # C_L
        assert rel(cn_ours * math.sin(a), cn * math.sin(a)) < 3e-3  # C_D
    # Reference §5 flat plate at M 6, α 10°: C_N 0.13823, C_L 0.13613, C_D 0.02400.
    if mach == 6.0:
        cn = ahv.pressure_coefficient("tangent-wedge", 6.0, 10.0)["cp"] - ahv.pressure_coefficient("prandtl-meyer", 6.0, -10.0)["cp"]
        assert rel(cn, 0.13823) < 1e-4
        assert rel(cn * math.cos(math.radians(10)), 0.13613) < 1e-4
        assert rel(cn * math.sin(math.radians(10)), 0.02400) < 2e-4


@pytest.mark.parametrize("mach", [4.0, 5.0, 6.0, 8.0, 10.0])
def test_tangent_cone_against_taylor_maccoll(mach):
    """HABP tangent cone vs pygasflow's Taylor–Maccoll, 5–20° cones, within 1.5 % (issue 3)."""
    for cone in (5.0, 7.5, 10.0, 12.5, 15.0, 17.5, 20.0):
        d = conical_shockwave_solver(mach, "theta_c", cone, to_dict=True)
        cp_tm = (float(d["pc_pu"]) - 1) * 2 / (1.4 * mach * mach)
        ours = ahv.pressure_coefficient("tangent-cone", mach, cone)
        assert not ours["fallback"]
        assert rel(ours["cp"], cp_tm) < 1.5e-2, (cone, ours["cp"], cp_tm)
        exact = ahv.pressure_coefficient("tangent-cone-exact", mach, cone)
        assert rel(exact["cp"], cp_tm) < 2e-4


def test_methods_names_and_statuses():
    names = ahv.pressure_methods()
    for required in ("newtonian", "dahlem-buck", "tangent-wedge", "tangent-cone", "prandtl-meyer", "vacuum", "zero"):
        assert required in names
    # Modified Newtonian uses Cp_max = stagnation Cp behind a normal shock.
    cp_max = ahv.normal_shock(6.0)["cp_max"]
    assert rel(ahv.pressure_coefficient("newtonian", 6.0, 90.0)["cp"], cp_max) < 1e-12
    # Detached wedge falls back to modified Newtonian and says so.
    w = ahv.pressure_coefficient("tangent-wedge", 6.0, 50.0)
    assert w["fallback"] and rel(w["cp"], cp_max * math.sin(math.radians(50)) ** 2) < 1e-12
    # Expansion past ν_max: vacuum Cp and a fallback flag.
    v = ahv.pressure_coefficient("prandtl-meyer", 6.0, -90.0)
    assert v["fallback"] and rel(v["cp"], -2 / (1.4 * 36)) < 1e-12


def test_bad_input_raises_input_error():
    with pytest.raises(ahv.InputError, match="m1"):
        ahv.oblique_shock(0.8, 5.0)
    with pytest.raises(ahv.InputError, match="expansion"):
        ahv.oblique_shock(6.0, -5.0)
    with pytest.raises(ahv.InputError, match="gamma"):
        ahv.normal_shock(2.0, 1.0)
    with pytest.raises(ahv.InputError, match="dahlem-buck"):
        ahv.pressure_coefficient("dahlem_buck", 6.0, 5.0)
    with pytest.raises(ahv.InputError, match="mach"):
        ahv.pressure_coefficient("newtonian", 0.9, 5.0)
    with pytest.raises(ahv.InputError):
        ahv.isentropic_ratios(float("nan"))
    r = ahv.rayleigh_heat_addition(3.0, 3.0)
    assert r["status"] == "choked" and r["m2"] == 1.0
