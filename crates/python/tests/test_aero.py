"""Panel aerodynamics: the wheel against the CLI (bit for bit), sweep columns, errors, and the
panel methods on user meshes against pygasflow's exact gas dynamics (through `ahv aero point
--mesh`)."""

import json
import math
import os
import pathlib
import subprocess

import numpy as np
import pytest
from pygasflow.solvers import conical_shockwave_solver, oblique_shockwave_solver
from pygasflow.isentropic import m_from_prandtl_meyer_angle, prandtl_meyer_angle, pressure_ratio

import ahv
from conftest import ahv_bin

SIX = ["c_lift", "c_drag", "c_side", "c_roll", "c_pitch", "c_yaw"]
COLUMNS = ["mach", "alpha_deg", "beta_deg", "de1_deg", "de2_deg", "dr_deg", *SIX, "fallback_panels"]
GAMMA = 1.4


def have_cli() -> bool:
    return pathlib.Path(ahv_bin()).exists()


needs_cli = pytest.mark.skipif(not have_cli(), reason="ahv binary not built (set AHV_BIN)")


def cli_json(*args: str) -> dict:
    out = subprocess.run([ahv_bin(), *args, "--json"], capture_output=True, text=True, check=True)
    return json.loads(out.stdout)


@needs_cli
def test_point_equals_cli_bit_for_bit():
    v = ahv.Vehicle.default()
    kw = dict(mach=6.0, alpha_deg=3.0, beta_deg=1.5, de1_deg=5.0, de2_deg=-10.0, dr_deg=4.0)
    py = ahv.aero_point(v, **kw)
    cli = cli_json("aero", "point", "--mach", "6", "--alpha", "3", "--beta", "1.5", "--de1", "5",
                   "--de2", "-10", "--dr", "4")
    for k in SIX + ["c_x", "c_y", "c_z", "fallback_panels"]:
        assert py[k] == cli[k], k  # exact: same code, shortest round-trip floats both ways
    assert py["components"] == cli["components"]


def test_point_symmetry_and_components():
    p = ahv.aero_point(ahv.Vehicle.default(), mach=6.0, alpha_deg=2.0)
    assert set(SIX) <= set(p)
    for k in ("c_side", "c_roll", "c_yaw"):
        assert abs(p[k]) < 1e-9 * (1 + abs(p["c_lift"]))
    total = {k: sum(c[k] for c in p["components"].values()) for k in SIX}
    for k in SIX:
        assert total[k] == pytest.approx(p[k], rel=1e-12, abs=1e-15)
    assert "engine_internal" not in p["components"]


def test_sweep_columns_and_order():
    v = ahv.Vehicle.default()
    axes = dict(mach=[5.0, 7.0], alpha_deg=[-2.0, 4.0, 10.0], beta_deg=[-3.0, 3.0],
                de1_deg=[0.0, 10.0], de2_deg=[-5.0], dr_deg=[0.0, 5.0])
    s = ahv.aero_sweep(v, **axes)
    assert list(s) == COLUMNS
    n = 2 * 3 * 2 * 2 * 1 * 2
    for c in COLUMNS:
        assert isinstance(s[c], np.ndarray) and s[c].shape == (n,), c
    assert s["fallback_panels"].dtype == np.int64
    # Nested order, Mach outermost, dr innermost.
    assert list(s["mach"][:4]) == [5.0] * 4 and s["mach"][-1] == 7.0
    assert list(s["dr_deg"][:4]) == [0.0, 5.0, 0.0, 5.0]
    assert list(s["de1_deg"][:4]) == [0.0, 0.0, 10.0, 10.0]
    # A superposed row equals the direct point to 1e-12.
    for i in (0, 7, n - 1):
        p = ahv.aero_point(v, mach=s["mach"][i], alpha_deg=s["alpha_deg"][i], beta_deg=s["beta_deg"][i],
                           de1_deg=s["de1_deg"][i], de2_deg=s["de2_deg"][i], dr_deg=s["dr_deg"][i])
        for k in SIX:
            assert s[k][i] == pytest.approx(p[k], rel=1e-12, abs=1e-14), (i, k)


def test_bad_input_raises():
    v = ahv.Vehicle.default()
    with pytest.raises(ahv.InputError, match="mach"):
        ahv.aero_point(v, mach=0.5, alpha_deg=0.0)
    with pytest.raises(ahv.AhvError):
        ahv.aero_sweep(v, mach=[6.0], alpha_deg=[])


def write_stl(path: pathlib.Path, tris: np.ndarray) -> None:
    """Binary STL from an (n, 3, 3) array of triangles wound counter-clockwise from outside."""
    tris = np.asarray(tris, dtype=np.float32)
    rec = np.zeros(len(tris), dtype=[("n", "<f4", 3), ("v", "<f4", (3, 3)), ("a", "<u2")])
    rec["v"] = tris
    with open(path, "wb") as f:
        f.write(b"\0" * 80)
        f.write(np.uint32(len(tris)).tobytes())
        f.write(rec.tobytes())


def cone_tris(theta_c: float, length: float, n_phi: int) -> np.ndarray:
    """Sharp cone along +x (nose at 0) with a closed base; outward winding."""
    r = length * math.tan(theta_c)
    phi = np.linspace(0.0, 2 * math.pi, n_phi + 1)
    tris = []
    for a, b in zip(phi[:-1], phi[1:]):
        pa = [length, r * math.cos(a), r * math.sin(a)]
        pb = [length, r * math.cos(b), r * math.sin(b)]
        tris.append([[0.0, 0.0, 0.0], pb, pa])  # outward: (pb - 0) x (pa - 0) points away from the axis
        tris.append([[length, 0.0, 0.0], pa, pb])  # base, facing +x
    return np.array(tris)


@needs_cli
@pytest.mark.parametrize("mach", [4.0, 6.0, 8.0, 10.0])
@pytest.mark.parametrize("theta_deg", [5.0, 10.0, 15.0, 20.0])
def test_tangent_cone_vs_pygasflow_taylor_maccoll(tmp_path, mach, theta_deg):
    # The HABP improved tangent cone on a faceted cone at zero incidence: C_D on the base area
    # equals the surface Cp; Taylor-Maccoll (pygasflow) within 1.5 %.
    stl = tmp_path / "cone.stl"
    theta = math.radians(theta_deg)
    write_stl(stl, cone_tris(theta, 1.0, 360))
    area = math.pi * math.tan(theta) ** 2
    p = cli_json("aero", "point", "--mesh", str(stl), "--sref", repr(area), "--windward", "tangent-cone",
                 "--leeward", "zero", "--mach", repr(mach), "--alpha", "0")
    tm = conical_shockwave_solver(mach, "theta_c", theta_deg, gamma=GAMMA, to_dict=True)
    cp_tm = 2.0 * (float(tm["pc_pu"]) - 1.0) / (GAMMA * mach**2)
    assert p["c_drag"] == pytest.approx(cp_tm, rel=0.015)


def plate_tris(n: int) -> np.ndarray:
    """A thin unit-square plate in z = 0: lower face (normal -z) and upper face (normal +z)."""
    xs = np.linspace(0.0, 1.0, n + 1)
    ys = np.linspace(-0.5, 0.5, n + 1)
    tris = []
    for i in range(n):
        for j in range(n):
            a = [xs[i], ys[j], 0.0]
            b = [xs[i + 1], ys[j], 0.0]
            c = [xs[i + 1], ys[j + 1], 0.0]
            d = [xs[i], ys[j + 1], 0.0]
            tris += [[a, b, c], [a, c, d]]  # upper, normal +z
            tris += [[a, c, b], [a, d, c]]  # lower, normal -z
    return np.array(tris)


@needs_cli
@pytest.mark.parametrize("mach,alpha_deg", [(3.0, 5.0), (6.0, 10.0), (8.0, 15.0), (10.0, 3.0)])
def test_flat_plate_vs_pygasflow_shock_expansion(tmp_path, mach, alpha_deg):
    # Tangent wedge below (exact oblique shock) and Prandtl-Meyer above: exact shock-expansion
    # theory for a thin plate; pygasflow within 0.3 %.
    stl = tmp_path / "plate.stl"
    write_stl(stl, plate_tris(4))
    p = cli_json("aero", "point", "--mesh", str(stl), "--windward", "tangent-wedge", "--leeward",
                 "prandtl-meyer", "--mach", repr(mach), "--alpha", repr(alpha_deg))
    ob = oblique_shockwave_solver("mu", mach, "theta", alpha_deg, gamma=GAMMA, to_dict=True)
    cp_lower = 2.0 * (float(ob["pr"]) - 1.0) / (GAMMA * mach**2)
    nu2 = float(prandtl_meyer_angle(mach, GAMMA)) + alpha_deg
    m2 = float(m_from_prandtl_meyer_angle(nu2, GAMMA))
    p_upper = float(pressure_ratio(m2, GAMMA)) / float(pressure_ratio(mach, GAMMA))
    cp_upper = 2.0 * (p_upper - 1.0) / (GAMMA * mach**2)
    cn = cp_lower - cp_upper
    a = math.radians(alpha_deg)
    assert p["c_lift"] == pytest.approx(cn * math.cos(a), rel=3e-3)
    assert p["c_drag"] == pytest.approx(cn * math.sin(a), rel=3e-3)
