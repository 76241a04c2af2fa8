"""Viscous forces and heating (issue 16): the wheel's `aero_point(viscous=True)` against the
CLI, the VTK surface file read back with meshio, and the free stream against `ambiance`'s
independent US76 (density, speed of sound, Sutherland viscosity)."""

import json
import pathlib
import subprocess

import meshio
import numpy as np
import pytest
from ambiance import Atmosphere

import ahv
from conftest import ahv_bin

GAMMA = 1.4
ARRAYS = ["cp", "p_pa", "cf", "tau_w_pa", "heat_flux_w_m2", "t_wall_k"]


def have_cli() -> bool:
    return pathlib.Path(ahv_bin()).exists()


needs_cli = pytest.mark.skipif(not have_cli(), reason="ahv binary not built (set AHV_BIN)")


def cli_json(*args: str) -> dict:
    out = subprocess.run([ahv_bin(), *args, "--json"], capture_output=True, text=True, check=True)
    return json.loads(out.stdout)


def test_viscous_point_keys_and_free_stream_vs_ambiance():
    p = ahv.aero_point(ahv.Vehicle.default(), mach=6.0, alpha_deg=2.0, viscous=True,
                       altitude_km=26.0)
    for k in ("c_drag_friction", "stagnation_heat_flux_w_m2", "max_heat_flux_w_m2",
              "friction", "friction_components"):
        assert k in p, k
    assert 0.0 < p["c_drag_friction"] < p["c_drag"]
    # Free stream: ambiance's US76 (independent implementation), 1e-4 relative.
    atm = Atmosphere(26_000.0)
    rho, a, mu = float(atm.density[0]), float(atm.speed_of_sound[0]), float(atm.dynamic_viscosity[0])
    v = 6.0 * a
    assert p["dynamic_pressure_pa"] == pytest.approx(0.5 * rho * v * v, rel=1e-4)
    assert p["reynolds_per_m"] == pytest.approx(rho * v / mu, rel=1e-3)
    # Sutton-Graves at the vehicle's nose radius (1 ft), k = 1.7415e-4.
    rn = 0.3048
    assert p["stagnation_heat_flux_sutton_graves_w_m2"] == pytest.approx(
        1.7415e-4 * np.sqrt(rho / rn) * v**3, rel=1e-3)


def test_viscous_bad_input_raises():
    v = ahv.Vehicle.default()
    with pytest.raises(ahv.InputError, match="altitude_km"):
        ahv.aero_point(v, mach=6.0, alpha_deg=2.0, viscous=True)
    with pytest.raises(ahv.InputError, match="emissivity"):
        ahv.aero_point(v, mach=6.0, alpha_deg=2.0, viscous=True, altitude_km=26.0, emissivity=2.0)
    with pytest.raises(ahv.InputError, match="emissivity"):
        ahv.aero_point(v, mach=6.0, alpha_deg=2.0, viscous=True, altitude_km=26.0,
                       wall_temperature_k=300.0, emissivity=0.8)
    with pytest.raises(ahv.InputError, match="allowed only with viscous"):
        ahv.aero_point(v, mach=6.0, alpha_deg=2.0, altitude_km=26.0)
    with pytest.raises(ahv.InputError, match="altitude_km"):
        ahv.aero_sweep(v, mach=[6.0], alpha_deg=[0.0], viscous=True)
    with pytest.raises(ahv.InputError, match="boundary_layer"):
        ahv.aero_point(v, mach=6.0, alpha_deg=2.0, viscous=True, altitude_km=26.0,
                       boundary_layer="sticky")
    with pytest.raises(ahv.InputError, match="axisymmetric"):
        ahv.aero_point(v, mach=6.0, alpha_deg=2.0, viscous=True, altitude_km=26.0,
                       axisymmetric="cone")


@needs_cli
def test_viscous_point_equals_cli_bit_for_bit():
    py = ahv.aero_point(ahv.Vehicle.default(), mach=6.5, alpha_deg=3.0, viscous=True,
                        altitude_km=28.0, boundary_layer="turbulent", wall_temperature_k=800.0)
    cli = cli_json("aero", "point", "--mach", "6.5", "--alpha", "3", "--viscous", "--altitude-km",
                   "28", "--boundary-layer", "turbulent", "--wall-temperature-k", "800")
    for k in ("c_lift", "c_drag", "c_pitch", "c_drag_friction", "max_heat_flux_w_m2",
              "stagnation_heat_flux_w_m2"):
        assert py[k] == cli[k], k
    assert py["friction_components"] == cli["friction_components"]


@needs_cli
def test_surface_vtu_reads_in_meshio(tmp_path):
    out = tmp_path / "surface.vtu"
    info = cli_json("aero", "surface", "--mach", "6", "--alpha", "2", "--viscous",
                    "--altitude-km", "26", "--out", str(out))
    mesh = meshio.read(out)
    assert len(mesh.cells) == 1 and mesh.cells[0].type == "triangle"
    n = len(mesh.cells[0].data)
    assert n == info["cells"]
    for name in ARRAYS:
        data = np.asarray(mesh.cell_data[name][0])
        assert data.shape == (n,), name
        assert np.all(np.isfinite(data)), name
    cp = np.asarray(mesh.cell_data["cp"][0])
    p = np.asarray(mesh.cell_data["p_pa"][0])
    # p = p_inf (1 + gamma/2 M^2 Cp), p_inf from ambiance's US76: 1e-4 relative.
    p_inf = float(Atmosphere(26_000.0).pressure[0])
    np.testing.assert_allclose(p, np.maximum(p_inf * (1 + 0.5 * GAMMA * 36.0 * cp), 0.0),
                               rtol=1e-4, atol=1e-9 * p_inf)
    # The file's arrays are the wheel's per-panel values, bit for bit (the same library call;
    # the VTU holds shortest round-trip floats).
    py = ahv.aero_surface(mach=6.0, alpha_deg=2.0, viscous=True, altitude_km=26.0)
    assert py["cells"] == n and py["cell_data"] == info["cell_data"]
    # The component index (issue 26): integers into component_names, contiguous blocks in
    # panel order, one block per aerodynamic component of the point report.
    comp = np.asarray(mesh.cell_data["component"][0])
    names = info["component_names"]
    assert sorted(names) == sorted(info["components"]) and len(set(names)) == len(names)
    assert np.array_equal(comp, np.round(comp)) and np.all(np.diff(comp) >= 0)
    assert set(comp.astype(int)) == set(range(len(names)))
    for name in info["cell_data"]:
        np.testing.assert_array_equal(np.asarray(mesh.cell_data[name][0]), py["panels"][name],
                                      err_msg=name)
    cf = np.asarray(mesh.cell_data["cf"][0])
    assert np.all(cf >= 0.0) and cf.max() > 0.0
    # Radiative equilibrium (default): eps sigma T^4 = q on every panel with a boundary layer.
    q = np.asarray(mesh.cell_data["heat_flux_w_m2"][0])
    t = np.asarray(mesh.cell_data["t_wall_k"][0])
    has = q > 0
    np.testing.assert_allclose(0.8 * 5.670374419e-8 * t[has] ** 4, q[has], rtol=1e-6)
    # The largest panel heating is at most the reported maximum.
    assert q.max() <= info["max_heat_flux_w_m2"] * (1 + 1e-12)


def test_viscous_sweep_rows_equal_points_and_winged_cone():
    # A sweep row is the point at the same inputs (superposition of local friction is exact):
    # 1e-12 relative; and the winged-cone preset runs viscous too.
    s = ahv.aero_sweep(None, mach=[6.0], alpha_deg=[0.0, 4.0], de1_deg=[0.0, 5.0], viscous=True,
                       altitude_km=[25.0, 30.0], boundary_layer="laminar")
    for i in range(len(s["mach"])):
        p = ahv.aero_point(None, mach=6.0, alpha_deg=float(s["alpha_deg"][i]),
                           de1_deg=float(s["de1_deg"][i]), viscous=True,
                           altitude_km=float(s["altitude_km"][i]), boundary_layer="laminar")
        assert s["c_drag"][i] == pytest.approx(p["c_drag"], rel=1e-12, abs=1e-15)
        assert s["c_drag_friction"][i] == pytest.approx(p["c_drag_friction"], rel=1e-12)
    p = ahv.aero_point(ahv.Vehicle.preset("winged-cone"), mach=6.0, alpha_deg=2.0, viscous=True,
                       altitude_km=26.0)
    assert 0.0 < p["c_drag_friction"] < p["c_drag"]
    assert p["stagnation_heat_flux_w_m2"] > 0.0


@needs_cli
def test_axisymmetric_keyword_matches_cli_and_raises_the_fuselage_friction(tmp_path):
    # Issue 16: Mangler's equivalent length (the default) on the winged-cone's fuselage; the
    # wheel's keyword equals the CLI's flag (bits); the wings are unchanged by it.
    wc = ahv.Vehicle.preset("winged-cone")
    kw = dict(mach=6.0, alpha_deg=2.0, viscous=True, altitude_km=26.0)
    mangler = ahv.aero_point(wc, **kw)
    flat = ahv.aero_point(wc, axisymmetric="flat-plate", **kw)
    assert mangler["viscous_model"]["axisymmetric"] == "mangler"
    assert flat["viscous_model"]["axisymmetric"] == "flat_plate"
    fm, ff = mangler["friction_components"], flat["friction_components"]
    assert fm["fuselage"]["c_drag_friction"] > 1.05 * ff["fuselage"]["c_drag_friction"]
    assert fm["right_wing"] == ff["right_wing"]
    toml = subprocess.run([ahv_bin(), "config", "default", "--preset", "winged-cone"],
                          capture_output=True, text=True, check=True).stdout
    path = tmp_path / "wc.toml"
    path.write_text(toml)
    cli = cli_json("aero", "point", "--config", str(path), "--mach", "6", "--alpha", "2",
                   "--viscous", "--altitude-km", "26", "--axisymmetric", "flat-plate")
    assert cli["c_drag_friction"] == flat["c_drag_friction"]
    assert cli["friction_components"] == flat["friction_components"]
