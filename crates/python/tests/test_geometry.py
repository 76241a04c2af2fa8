"""ahv.Vehicle and `ahv geometry` against independent references: trimesh (watertight,
consistent winding, volume, extents) and the `plot3d` package (PLOT3D reading)."""

import json
import math
import pathlib

import numpy as np
import pytest
import trimesh
from plot3d import read_plot3D

import ahv
from conftest import run_ahv

L_BODY = 4.27
W_BODY = 0.5842


def default_extents():
    """Bounding box of the default vehicle from its TOML values alone (no mesh)."""
    wing_span, gap = 0.33, 0.002
    tail_top = 0.2 + 0.002 + 0.45  # default tail height (config [vehicle.tail] height_m)
    return (
        np.array([0.0, -(W_BODY / 2 + gap + wing_span), -0.4]),
        np.array([L_BODY, W_BODY / 2 + gap + wing_span, tail_top]),
    )


def to_trimesh(m):
    return trimesh.Trimesh(vertices=m["vertices"], faces=m["faces"], process=False)


def test_default_mesh_is_closed_and_outward():
    m = ahv.Vehicle.default().mesh()
    n = len(m["faces"])
    assert m["normals"].shape == (n, 3) and m["areas"].shape == (n,) and m["component"].shape == (n,)
    tm = to_trimesh(m)
    assert tm.is_watertight
    assert tm.is_winding_consistent
    # trimesh's own volume (divergence theorem, its implementation) vs the cross-section volume.
    assert tm.volume > 0
    assert tm.volume == pytest.approx(m["volume_m3"], rel=1e-9)
    # trimesh face normals (from the winding) agree with ours.
    assert np.allclose(tm.face_normals, m["normals"], atol=1e-9)
    assert np.allclose(tm.area_faces, m["areas"], rtol=1e-9)
    lo, hi = default_extents()
    assert np.allclose(tm.bounds[0], lo, atol=1e-12)
    assert np.allclose(tm.bounds[1], hi, atol=1e-12)
    # Σ A n = 0 for a closed surface (1e-12 relative to the wetted area).
    assert np.linalg.norm((m["normals"] * m["areas"][:, None]).sum(axis=0)) < 1e-12 * m["areas"].sum()


def test_body_volume_matches_closed_form():
    """Body prism volume from Table 1 by hand (trapezoid rule on the piecewise-linear profile)."""
    m = ahv.Vehicle.default().mesh()
    names = m["component_names"]
    assert names[:3] == ["forebody", "upper_surface", "sides"]
    t5, t10, t11 = (math.tan(math.radians(a)) for a in (5, 10, 11))
    xs = [0.0, 0.854, 1.708, 3.2025, 4.27]
    z1 = -0.854 * t5
    z2 = z1 - 0.854 * t10
    zl = [0.0, z1, z2, z2, z2 + (4.27 - 3.2025) * t11]
    zu = [min(x / 1.708, 1.0) * 0.2 for x in xs]
    body = sum(
        W_BODY * 0.5 * ((zu[i] - zl[i]) + (zu[i + 1] - zl[i + 1])) * (xs[i + 1] - xs[i]) for i in range(4)
    )
    # Wing volume: diamond section area t c^2 / 2, chord linear in span.
    cr, ct, s = 0.94, 0.5589, 0.33
    wing = 0.02 / 2 * s * (cr * cr + cr * ct + ct * ct) / 3
    assert m["volume_m3"] > body + 2 * wing
    assert m["volume_m3"] < body + 2 * wing + 0.05  # + tail and engine walls (< 0.05 m³)


@pytest.mark.parametrize("de", [(20.0, -20.0, 20.0), (-20.0, 5.0, -10.0)])
def test_deflected_meshes_stay_valid(de):
    v = ahv.Vehicle.default()
    m0 = v.mesh()
    m = v.mesh(*de)
    tm = to_trimesh(m)
    assert tm.is_watertight and tm.is_winding_consistent
    # Rigid rotations keep the volume.
    assert tm.volume == pytest.approx(m0["volume_m3"], rel=1e-9)
    # The port wing's trailing edge moves down for positive de1.
    port = m["component_names"].index("left_wing")
    sel = m["component"] == port
    c0 = m0["centroids"][m0["component"] == port]
    c1 = m["centroids"][sel]
    aft = c0[:, 0] > np.median(c0[:, 0])
    dz = (c1[aft, 2] - c0[aft, 2]).mean()
    assert np.sign(dz) == -np.sign(de[0])


def test_component_systems():
    m = ahv.Vehicle.default().mesh()
    sys = dict(zip(m["component_names"], m["component_systems"]))
    assert sys["engine_internal"] == "propulsion" and sys["afterbody"] == "propulsion"
    for name in ("forebody", "upper_surface", "sides", "cowl", "left_wing", "right_wing", "tail", "base"):
        assert sys[name] == "aerodynamic"


def test_toml_round_trip_and_errors(tmp_path):
    v = ahv.Vehicle.default()
    p = tmp_path / "v.toml"
    p.write_text(v.to_toml())
    assert ahv.Vehicle.from_toml(str(p)).to_toml() == v.to_toml()
    p.write_text("[vehicle]\nl_body_m = -1.0\n")
    with pytest.raises(ahv.ConfigError, match="vehicle.l_body_m"):
        ahv.Vehicle.from_toml(str(p))
    with pytest.raises(ahv.ConfigError):
        ahv.Vehicle.from_toml_str("not = = toml")
    with pytest.raises(ahv.InputError):
        v.mesh(float("nan"))


def test_cli_files_read_by_trimesh_and_plot3d(tmp_path):
    out = tmp_path / "g"
    run_ahv("geometry", "--out", str(out))
    summary = json.loads((out / "geometry.json").read_text())
    tm = trimesh.load(str(out / "vehicle.stl"), force="mesh")
    assert tm.is_watertight and tm.is_winding_consistent
    # STL stores f32: volume to single precision.
    assert tm.volume == pytest.approx(summary["volume_m3"], rel=1e-5)
    assert len(tm.faces) == summary["panel_count"]
    assert summary["length_m"] == pytest.approx(tm.extents[0], abs=1e-6)
    assert summary["span_m"] == pytest.approx(tm.extents[1], abs=1e-6)
    assert summary["height_m"] == pytest.approx(tm.extents[2], abs=1e-6)
    blocks = read_plot3D(str(out / "vehicle.xyz"), binary=False)
    assert len(blocks) == summary["patch_count"]
    pts = np.concatenate([np.stack([b.X.ravel(), b.Y.ravel(), b.Z.ravel()], axis=1) for b in blocks])
    assert all(b.KMAX == 1 for b in blocks)
    assert np.allclose(pts.min(axis=0), summary["bbox_min_m"], atol=1e-12)
    assert np.allclose(pts.max(axis=0), summary["bbox_max_m"], atol=1e-12)
    # The Python mesh and the CLI agree.
    m = ahv.Vehicle.default().mesh()
    assert len(m["faces"]) == summary["panel_count"]
    assert json.loads(ahv.Vehicle.default().summary_json()) == summary
