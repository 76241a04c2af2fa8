"""Issue 24: models that leave ahv. The C export against Model.eval, and the JSBSim export flown
by JSBSim (the `jsbsim` package from PyPI, an independent 6-DOF with its own trim and
integrators) against ahv's trim and simulation, for the paper's published model, a fitted model
of the default vehicle and the Wang-Stengel example (docs/models/wang-stengel-2000.json)."""

import ctypes
import json
import math
import os
import pathlib
import shutil
import subprocess

import jsbsim
import numpy as np
import pytest

import ahv
from conftest import ROOT, ahv_json, run_ahv

WS = ROOT / "docs" / "models" / "wang-stengel-2000.json"
INPUTS = ["mach", "alpha_deg", "beta_deg", "de1_deg", "de2_deg", "dr_deg", "altitude_km", "phi",
          "p_hat", "q_hat", "r_hat", "speed_m_s", "dynamic_pressure_pa"]
OUTPUTS = ["c_lift_a", "c_drag_a", "c_side", "c_roll", "c_pitch_a", "c_yaw", "c_thrust_c",
           "c_thrust_n", "c_lift_e", "c_drag_e", "c_pitch_e", "fuel_flow"]
FT = 0.3048


@pytest.fixture(scope="module")
def fitted(tmp_path_factory):
    """`ahv fit` of the default vehicle on the quick grids of `ahv reproduce --quick`."""
    d = tmp_path_factory.mktemp("fitted")
    run_ahv("aero", "sweep", "--mach", "5:7:1", "--alpha", "-2:10:2", "--beta", "-6:6:3", "--de1",
            "-20:20:10", "--de2", "-20:20:10", "--dr", "-10:10:10", "--out", str(d / "aero.csv"))
    run_ahv("engine", "sweep", "--mach", "5:7:0.5", "--alpha", "-2:10:2", "--beta", "-6:6:6",
            "--altitude-km", "20:35:5", "--phi", "0:1:0.25", "--out", str(d / "engine.csv"))
    run_ahv("fit", "--aero", str(d / "aero.csv"), "--engine", str(d / "engine.csv"), "--out",
            str(d / "model.json"))
    return d / "model.json"


@pytest.fixture(scope="module")
def paper(tmp_path_factory):
    p = tmp_path_factory.mktemp("paper") / "paper.json"
    ahv.Model.paper().save(p)
    return p


# --- C ---------------------------------------------------------------------------------------

class CInputs(ctypes.Structure):
    _fields_ = [(n, ctypes.c_double) for n in INPUTS]


class COutputs(ctypes.Structure):
    _fields_ = [(n, ctypes.c_double) for n in OUTPUTS]


def compiled(model, out, name):
    """The C export of `model`, compiled as C99 with every warning an error, loaded."""
    r = ahv.export_c(model, out, name=name)
    assert r == {"header": str(out / f"{name}.h"), "source": str(out / f"{name}.c"), "name": name}
    src = (out / f"{name}.c").read_text()
    assert "#include <math.h>" in src and src.count("#include") == 2
    cc = os.environ.get("CC") or shutil.which("cc") or shutil.which("gcc")
    lib = out / f"lib{name}.so"
    subprocess.run([cc, "-std=c99", "-O2", "-Wall", "-Wextra", "-pedantic", "-Werror", "-shared",
                    "-fPIC", "-o", str(lib), str(out / f"{name}.c"), "-lm"], check=True)
    so = ctypes.CDLL(str(lib))
    f = getattr(so, f"{name}_eval")
    f.argtypes = [ctypes.POINTER(CInputs), ctypes.POINTER(COutputs)]
    f.restype = ctypes.c_int

    def call(**kw):
        x = CInputs(**{k: kw.get(k, 0.0) for k in INPUTS})
        o = COutputs()
        rc = f(ctypes.byref(x), ctypes.byref(o))
        return rc, {k: getattr(o, k) for k in OUTPUTS}
    return call


def random_points(n, seed):
    """In and around the Table 3 box (some points outside it, to test the flag)."""
    rng = np.random.default_rng(seed)
    u = lambda lo, hi: rng.uniform(lo, hi, n)  # noqa: E731
    return zip(u(4.5, 7.5), u(-3.0, 11.0), u(-7.0, 7.0), u(-22.0, 22.0), u(-22.0, 22.0),
               u(-11.0, 11.0), u(24.0, 36.0), u(0.0, 1.05))


@pytest.mark.parametrize("which", ["paper", "fitted"])
def test_c_export_equals_model_eval(which, paper, fitted, tmp_path):
    """3000 random points: every coefficient equals Model.eval to 1e-12 relative (the generated
    arithmetic is the model's, in its order: measured bit-identical with gcc and glibc), and the
    return value is 1 exactly where Model.eval reports an input outside the validity box."""
    path = paper if which == "paper" else fitted
    m = ahv.Model.load(path)
    call = compiled(path, tmp_path, f"hsv_{which}")
    worst, identical, total, outside = 0.0, 0, 0, 0
    for mach, a, b, d1, d2, dr, h, t in random_points(3000, 24):
        want = m.eval(mach=mach, alpha_deg=a, beta_deg=b, de1_deg=d1, de2_deg=d2, dr_deg=dr,
                      altitude_km=h, phi=t)
        rc, got = call(mach=mach, alpha_deg=a, beta_deg=b, de1_deg=d1, de2_deg=d2, dr_deg=dr,
                       altitude_km=h, phi=t)
        assert rc == (1 if want["outside_validity"] else 0)
        outside += rc
        for k in OUTPUTS:
            r = want[k]
            total += 1
            identical += got[k] == r
            worst = max(worst, abs(got[k] - r) / max(abs(r), 1e-300))
    assert worst <= 1e-12, worst
    assert 0 < outside < 3000
    print(f"{which}: {identical}/{total} bit-identical, worst relative {worst:.2e}")


def test_c_export_of_wang_stengel_equals_the_source_equations(tmp_path):
    """The ahv-model/2 example (angles in radians inside): the C function, which takes degrees,
    against the source's equations written here (Wang & Stengel 2000, docs/external-models.md),
    to 1e-12 of the sum of the magnitudes of the terms (the orders of the sums differ)."""
    call = compiled(WS, tmp_path, "ws")
    rng = np.random.default_rng(7)
    worst = 0.0
    for _ in range(3000):
        a_deg, de_deg, phi = rng.uniform(-10, 10), rng.uniform(-20, 20), rng.uniform(0, 2)
        q_hat = rng.uniform(-1e-3, 1e-3)
        rc, got = call(mach=15.0, alpha_deg=a_deg, de1_deg=de_deg, de2_deg=de_deg, phi=phi,
                       q_hat=q_hat, altitude_km=33.5)
        a, de = math.radians(a_deg), math.radians(de_deg)
        terms = {
            "c_lift_a": [0.6203 * a],
            "c_drag_a": [0.645 * a * a, 0.0043378 * a, 0.003772],
            "c_thrust_c": [0.02576 * min(phi, 1.0), 0.00336 * max(phi - 1.0, 0.0)],
            "c_pitch_a": [-0.035 * a * a, 0.036617 * a, 5.3261e-6,
                          q_hat * (-6.796 * a * a + 0.3015 * a - 0.2289), 0.0292 * (de - a)],
        }
        for k in OUTPUTS:
            t = terms.get(k, [0.0])
            worst = max(worst, abs(got[k] - sum(t)) / max(sum(abs(x) for x in t), 1e-300))
    assert worst <= 1e-12, worst


def test_table_models_and_bad_names_are_refused(tmp_path, paper):
    aero = tmp_path / "aero.csv"
    run_ahv("aero", "sweep", "--mach", "5:6:1", "--alpha", "0:2:2", "--beta", "0", "--de1", "0",
            "--de2", "0", "--dr", "0", "--out", str(aero))
    run_ahv("model", "table", "--aero", str(aero), "--out", str(tmp_path / "table.json"))
    for sub in (["jsbsim"], ["c"]):
        p = run_ahv("export", *sub, "--model", str(tmp_path / "table.json"), "--out",
                    str(tmp_path / "x"), check=False)
        assert p.returncode == 2 and "ahv-table/1" in p.stderr and "not exported" in p.stderr
    with pytest.raises(ahv.InputError, match="ahv-table/1"):
        ahv.export_c(tmp_path / "table.json", tmp_path / "x")
    p = run_ahv("export", "c", "--model", str(paper), "--out", str(tmp_path / "x"), "--name",
                "9lives", check=False)
    assert p.returncode == 2 and "name" in p.stderr
    assert not (tmp_path / "x").exists()


# --- JSBSim ----------------------------------------------------------------------------------

# (model, trim point): Table 6 point 1 for the paper vehicle, the source's Mach 15 cruise for
# Wang-Stengel.
CASES = {"paper": (1788.2, 24.4), "fitted": (1788.2, 24.4), "wang_stengel": (4590.288, 33.528)}


def model_path(which, paper, fitted):
    return {"paper": paper, "fitted": fitted, "wang_stengel": WS}[which]


def load(report, ic=True):
    """JSBSim on the exported root folder, at the exported initial state and controls."""
    fdm = jsbsim.FGFDMExec(report["root_dir"])
    fdm.set_debug_level(0)
    assert fdm.load_model(report["aircraft"])
    if ic:
        assert fdm.load_ic(report["init"], True)
        for k, v in report["properties"].items():
            fdm[k] = v
        fdm.run_ic()
    return fdm


def accelerations(fdm):
    return [fdm[f"accelerations/{k}"] for k in
            ("udot-ft_sec2", "vdot-ft_sec2", "wdot-ft_sec2", "pdot-rad_sec2", "qdot-rad_sec2",
             "rdot-rad_sec2")]


@pytest.mark.parametrize("which", list(CASES))
def test_jsbsim_flies_the_exported_trim_as_an_equilibrium(which, paper, fitted, tmp_path):
    """The exported initial state (ahv trim, q = -V/R in JSBSim's frame) is an equilibrium of
    JSBSim's equations: every body acceleration below 1e-8 ft/s^2 (1e-12 rad/s^2), round-off
    of the unit conversions; JSBSim's planet and atmosphere give ahv's gravity, Mach and
    dynamic pressure to 1e-12. Then JSBSim's own equilibrium with this rate, solved by Newton on
    JSBSim's accelerations from 0.3 deg of alpha, 1 deg of elevator and 0.03 of throttle away,
    is ahv's trim to 1e-7 deg and 1e-9 in dT."""
    v, h = CASES[which]
    r = ahv.export_jsbsim(model_path(which, paper, fitted), tmp_path / "jsb", speed_m_s=v,
                          altitude_km=h)
    t = r["trim"]
    assert t["status"] == "trimmed"
    fdm = load(r)
    acc = accelerations(fdm)
    assert max(abs(x) for x in acc[:3]) < 1e-8 and max(abs(x) for x in acc[3:]) < 1e-12, acc
    radius = fdm["position/radius-to-vehicle-ft"] * FT
    assert fdm["velocities/q-rad_sec"] == pytest.approx(-v / radius, rel=1e-12)
    assert fdm["ahv/inputs/mach"] == pytest.approx(t["mach"], rel=1e-12)
    assert fdm["ahv/inputs/dynamic_pressure_pa"] == pytest.approx(t["dynamic_pressure_pa"],
                                                                  rel=1e-12)
    env = json.loads(pathlib.Path(model_path(which, paper, fitted)).read_text()).get("environment", {})
    mu = env.get("mu_m3_s2", 3.986004418e14)
    assert fdm["accelerations/gravity-ft_sec2"] * FT == pytest.approx(mu / radius**2, rel=1e-12)

    # Newton on (alpha, elevator, throttle) for (udot, wdot, qdot) = 0, q kept at -V/R.
    z0 = np.array([t["alpha_deg"] + 0.3, t["de_deg"] + 1.0, t["phi"] + 0.03])
    z = newton(newton_residual(fdm), z0)
    assert abs(z[0] - t["alpha_deg"]) < 1e-7 and abs(z[1] - t["de_deg"]) < 1e-7
    assert abs(z[2] - t["phi"]) < 1e-9
    print(f"{which}: JSBSim level equilibrium - ahv trim: alpha {z[0] - t['alpha_deg']:.1e} deg, "
          f"de {z[1] - t['de_deg']:.1e} deg, dT {z[2] - t['phi']:.1e}")


@pytest.mark.parametrize("which", list(CASES))
def test_jsbsim_trim_converges_to_ahv_trim(which, paper, fitted, tmp_path):
    """JSBSim's own trim (simulation/do_simple_trim = 1, full) from the exported initial state.
    JSBSim 1.3's trim sets p = q = r = 0 before it iterates (FGTrim::DoTrim), so what it finds is
    the straight-line equilibrium (lift carries the full weight m g), not the level flight over
    the sphere (m (g - V^2/r)): about 0.2 deg of alpha away at Table 6 point 1. That problem is
    ahv's level trim of the same model with the mass scaled by g/(g - V^2/r) (V-dot, q-dot do not
    see the mass at mu = 0): JSBSim's trim converges to that ahv trim within its own stopping
    tolerances (|udot|, |wdot| < 1e-3 ft/s^2, |qdot| < 1e-4 rad/s^2) mapped to (alpha, de, dT)
    through the inverse Jacobian of JSBSim's accelerations (at the paper's point 1e-4 deg of
    alpha; for the heavy Wang-Stengel vehicle the qdot tolerance is 2e-2 deg of elevator), and
    Newton on JSBSim's accelerations from there reaches that ahv trim to 1e-7 deg and 1e-9
    (Wang-Stengel: after the closed-form shift of its q_hat term, see below)."""
    v, h = CASES[which]
    path = model_path(which, paper, fitted)
    r = ahv.export_jsbsim(path, tmp_path / "jsb", speed_m_s=v, altitude_km=h)
    fdm = load(r)
    fdm["simulation/do_simple_trim"] = 1
    z_jsb = np.array([fdm["aero/alpha-deg"], fdm["fcs/elevator-pos-deg"],
                      fdm["fcs/throttle-pos-norm"]])
    assert fdm["velocities/q-rad_sec"] == 0.0
    m = json.loads(pathlib.Path(path).read_text())
    env = m.get("environment", {})
    mu, radius = env.get("mu_m3_s2", 3.986004418e14), env.get("radius_m", 6371000.0)
    rr = radius + h * 1000.0
    g = mu / rr**2
    m["vehicle"]["mass_kg"] *= g / (g - v * v / rr)
    heavy = tmp_path / "straight_line.json"
    heavy.write_text(json.dumps(m))
    t = ahv_json("trim", "--model", str(heavy), "--speed-m-s", str(v), "--altitude-km", str(h))
    z_ahv = np.array([t["alpha_deg"], t["de_deg"], t["phi"]])
    # JSBSim's stopping tolerances, through the Jacobian of its accelerations at q = 0 (the
    # initial condition still holds the level rate q = -V/R: the straight-line problem has 0).
    fdm["ic/q-rad_sec"] = 0.0
    residual = newton_residual(fdm)
    jac = jacobian(residual, z_ahv)
    bound = np.abs(np.linalg.inv(jac)) @ np.array([1e-3, 1e-3, 1e-4 * 1e3])
    # The same problem solved tightly by Newton on JSBSim's accelerations.
    z_newton = newton(residual, z_jsb)
    level = r["trim"]
    print(f"{which}: JSBSim trim - ahv straight-line trim: {z_jsb - z_ahv} (bound {bound}); "
          f"Newton on JSBSim - ahv: {z_newton - z_ahv}; level - straight alpha "
          f"{level['alpha_deg'] - t['alpha_deg']:.3f} deg")
    assert np.all(np.abs(z_jsb - z_ahv) <= bound), (z_jsb - z_ahv, bound)
    shift = np.zeros(3)
    if which == "wang_stengel":
        # The one term that sees the frame: at q = 0 in JSBSim (inertial) the body turns at +V/r
        # relative to the local frame, so q_hat = c/2r where ahv's straight-line trim has 0:
        # C_m,q q_hat = -(-6.796 a^2 + 0.3015 a - 0.2289) c/2r more elevator over C_m,de = 0.0292.
        a = math.radians(z_ahv[0])
        q_hat = m["vehicle"]["c_m"] / (2.0 * rr)
        shift[1] = math.degrees(-(-6.796 * a * a + 0.3015 * a - 0.2289) * q_hat / 0.0292)
    assert np.all(np.abs(z_newton - z_ahv - shift) <= [1e-7, 1e-7, 1e-9]), (z_newton - z_ahv, shift)
    # The frame matters: the level trim is far outside these tolerances.
    assert abs(level["alpha_deg"] - t["alpha_deg"]) > 100 * bound[0]


def newton_residual(fdm):
    """(udot [ft/s^2], wdot [ft/s^2], 1000 qdot [rad/s^2]) of JSBSim at (alpha [deg], de [deg],
    dT), the initial condition's other states (and body rates) kept."""
    def residual(z):
        fdm["ic/alpha-deg"] = z[0]
        fdm["fcs/elevator-cmd-norm"] = z[1] / 20.0
        fdm["fcs/pitch-trim-cmd-norm"] = 0.0
        fdm["fcs/throttle-cmd-norm"] = z[2]
        fdm.run_ic()
        a = accelerations(fdm)
        return np.array([a[0], a[2], a[4] * 1e3])
    return residual


def jacobian(residual, z):
    f0 = residual(z)
    return np.column_stack([(residual(z + dz) - f0) / dz[k]
                            for k, dz in enumerate(np.diag([1e-4, 1e-4, 1e-6]))])


def newton(residual, z):
    for _ in range(10):
        f0 = residual(z)
        if np.max(np.abs(f0)) < 1e-10:
            break
        z = z - np.linalg.solve(jacobian(residual, z), f0)
    assert np.max(np.abs(residual(z))) < 1e-9
    return z


@pytest.mark.parametrize("which", list(CASES))
def test_an_elevator_pulse_flies_the_same_in_both_codes(which, paper, fitted, tmp_path):
    """From trim, a 0.01 deg elevator pulse from 0.1 s to 0.2 s, 1 s of flight, dt = 1e-4 s in
    both codes (ahv: RK4; JSBSim: Adams-Bashforth 4), controls held over each step. alpha, q
    (relative to the local frame, as ahv's), H and V agree to 2e-3 of each one's excursion from
    trim (plus 1e-9): the airframe is unstable (the paper's alpha moves by 0.23 deg in that
    second, the fitted model's by more), and JSBSim's multistep integrators move the edges of a discontinuous input by about
    half a step, which the instability amplifies (measured 2.7e-4 to 1.1e-3 of the excursion at
    dt = 1e-4, ten times that at 1e-3; the two edge conventions give +-the same number)."""
    v, h = CASES[which]
    path = model_path(which, paper, fitted)
    r = ahv.export_jsbsim(path, tmp_path / "jsb", speed_m_s=v, altitude_km=h)
    t0 = r["trim"]
    dt, n, amp = 1e-4, 10000, 0.01

    def pulse(k):
        return amp if 1000 <= k < 2000 else 0.0

    def controller(t, _x):
        d = pulse(round(t / dt))
        return {"de1_deg": t0["de1_deg"] + d, "de2_deg": t0["de2_deg"] + d}
    limits = {"q_max_pa": 1e6, "heating_max_w_m2": 1e9}
    s = ahv.simulate(path, speed_m_s=v, altitude_km=h, duration_s=1.0, controller=controller,
                     dt_s=dt, rate_hz=100.0, **limits)
    assert s["status"] == "completed", s
    hist = s["history"]
    fdm = load(r)
    fdm.set_dt(dt)
    for k in ("rate/rotational", "rate/translational", "position/rotational",
              "position/translational"):
        fdm[f"simulation/integrator/{k}"] = 5
    e0 = r["properties"]["fcs/elevator-cmd-norm"]
    js = []
    for k in range(n + 1):
        if k % 100 == 0:
            js.append((fdm["aero/alpha-deg"], math.degrees(fdm["ahv/frame/q-local-rad_sec"]),
                       fdm["position/h-sl-meters"], fdm["velocities/vt-fps"] * FT))
        # JSBSim integrates the step from k with the derivatives of the previous run: the
        # control of step k is set one run ahead.
        fdm["fcs/elevator-cmd-norm"] = e0 + pulse(k + 1) / 20.0
        fdm.run()
    assert len(js) == len(hist) == 101
    a = np.array([[x["alpha_deg"], x["q_deg_s"], x["altitude_m"], x["speed_m_s"]] for x in hist])
    b = np.array(js)
    excursion = np.max(np.abs(a - a[0]), axis=0)
    err = np.max(np.abs(a - b), axis=0)
    print(f"{which}: max |ahv - JSBSim| alpha {err[0]:.2e} deg, q {err[1]:.2e} deg/s, "
          f"H {err[2]:.2e} m, V {err[3]:.2e} m/s; excursions {excursion}")
    assert np.all(err <= 2e-3 * excursion + 1e-9), (err, excursion)
    assert excursion[0] > 1e-3  # the pulse did something


def test_cli_json_and_files(tmp_path, paper):
    out = tmp_path / "jsb"
    r = ahv_json("export", "jsbsim", "--model", str(paper), "--out", str(out), "--name", "hsv",
                 "--speed-m-s", "1788.2", "--altitude-km", "24.4")
    assert {"root_dir", "aircraft", "init", "planet", "properties"} <= set(r)
    assert r["aircraft"] == "hsv" and r["init"] == "trim" and r["planet"] == "planet.xml"
    for f in r["files"]:
        assert (out / f).is_file(), f
    assert set(r["properties"]) == {"fcs/elevator-cmd-norm", "fcs/aileron-cmd-norm",
                                    "fcs/rudder-cmd-norm", "fcs/throttle-cmd-norm"}
    assert r["properties"]["fcs/elevator-cmd-norm"] == pytest.approx(r["trim"]["de_deg"] / 20)
    out2 = tmp_path / "jsb_wheel"
    assert r == {**ahv.export_jsbsim(paper, out2, name="hsv", speed_m_s=1788.2, altitude_km=24.4),
                 "root_dir": str(out)}
    for f in r["files"]:
        assert (out / f).read_bytes() == (out2 / f).read_bytes(), f
    # Without a trim point: no initial state; the contract's FCS scales.
    r2 = ahv_json("export", "jsbsim", "--model", str(paper), "--out", str(tmp_path / "j2"))
    assert r2["init"] is None and all(v is None for v in r2["properties"].values())
    fdm = load(r2, ic=False)
    fdm["ic/h-sl-ft"] = 24400 / FT
    fdm["ic/u-fps"] = 1788.2 / FT
    fdm.run_ic()
    for cmd, pos, k in [("elevator", "elevator", 20), ("aileron", "aileron", 20),
                        ("rudder", "rudder", 10)]:
        fdm[f"fcs/{cmd}-cmd-norm"] = 0.25
        fdm.run()
        assert fdm[f"fcs/{pos}-pos-deg"] == pytest.approx(0.25 * k)
    fdm["fcs/throttle-cmd-norm"] = 0.4
    fdm.run()
    assert fdm["fcs/throttle-pos-norm"] == pytest.approx(0.4)
    assert fdm["ahv/inputs/de1_deg"] == pytest.approx(5.0 + 5.0)
    assert fdm["ahv/inputs/de2_deg"] == pytest.approx(5.0 - 5.0)
    # The script flies from the trim (JSBSim's own script runner).
    script = jsbsim.FGFDMExec(r["root_dir"])
    script.set_debug_level(0)
    assert script.load_script(r["script"])
    script.run_ic()
    while script["simulation/sim-time-sec"] < 0.05:
        script.run()
    assert script["aero/alpha-deg"] == pytest.approx(r["trim"]["alpha_deg"], abs=1e-6)
    p = run_ahv("export", "jsbsim", "--model", str(paper), "--out", str(out), "--speed-m-s", "1788",
                check=False)
    assert p.returncode == 2
