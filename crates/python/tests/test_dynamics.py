"""Dynamics from Python: US76 against `ambiance`, trim and linearization against the CLI and the
reference values, MCAP read back with the `mcap` package, a Python controller in closed loop."""

import csv
import json
import math
import pathlib

import pytest

import ahv
from conftest import run_ahv


@pytest.fixture(scope="module")
def model(tmp_path_factory):
    p = tmp_path_factory.mktemp("model") / "paper.json"
    run_ahv("model", "paper", "--out", str(p))
    return str(p)


@pytest.mark.parametrize("h_km", [0.0, 5.0, 11.0, 15.0, 20.0, 24.4, 30.5, 35.0, 47.0, 51.0, 60.0, 71.0, 79.0])
def test_us76_matches_ambiance(h_km):
    ambiance = pytest.importorskip("ambiance")
    ref = ambiance.Atmosphere(h_km * 1000.0)
    got = ahv.atmosphere(h_km)
    # dynamics.md §3: ambiance (ICAO, R = 287.05287) agrees with US76 to < 1e-5 relative.
    for key, attr in [("temperature_k", "temperature"), ("pressure_pa", "pressure"),
                      ("density_kg_m3", "density"), ("speed_of_sound_m_s", "speed_of_sound")]:
        want = float(ref.__getattribute__(attr)[0])
        assert got[key] == pytest.approx(want, rel=1e-5), key


def test_atmosphere_range_error():
    with pytest.raises(ahv.InputError):
        ahv.atmosphere(90.0)


def test_trim_point_1_equals_cli_and_reference(model):
    t = ahv.trim(model, speed_m_s=1788.2, altitude_km=24.4)
    assert t["status"] == "trimmed"
    assert t["alpha_deg"] == pytest.approx(1.941, abs=1e-3)
    assert t["de_deg"] == pytest.approx(-1.995, abs=1e-3)
    assert t["phi"] == pytest.approx(0.3846, abs=1e-4)
    assert t["other_equilibria"] is True
    cli = json.loads(run_ahv("trim", "--model", model, "--speed-m-s", "1788.2", "--altitude-km", "24.4", "--json").stdout)
    for k in ["alpha_deg", "de_deg", "phi", "mach", "dynamic_pressure_pa", "heating_w_m2"]:
        assert t[k] == cli[k], k
    assert ahv.trim(model, speed_m_s=1963.8, altitude_km=30.5)["status"] == "no_equilibrium"


def test_model_object_equals_its_file(model, tmp_path):
    # `model` may be an ahv.Model, a str path, an os.PathLike path or the JSON text: one model,
    # the same trim bit for bit (json.dumps writes shortest round-trip floats, sign of zero too).
    m = ahv.Model.paper()
    saved = tmp_path / "paper.json"
    m.save(saved)
    args = dict(speed_m_s=1788.2, altitude_km=24.4)
    want = json.dumps(ahv.trim(model, **args))  # the CLI's `ahv model paper` file
    for arg in [m, str(saved), saved, pathlib.Path(model), m.to_json(), ahv.Model.load(model)]:
        assert json.dumps(ahv.trim(arg, **args)) == want, type(arg)
    assert json.dumps(ahv.linearize(m, **args)) == json.dumps(ahv.linearize(model, **args))
    grid = dict(speeds_m_s=[1800.0], altitudes_km=[23.0, 27.0], check=[(1788.2, 24.4)])
    assert ahv.corridor(m, **grid) == ahv.corridor(saved, **grid)
    run = dict(args, duration_s=0.2)
    assert json.dumps(ahv.simulate(m, **run)) == json.dumps(ahv.simulate(model, **run))


@pytest.mark.parametrize("fn", ["trim", "linearize", "corridor", "simulate"])
@pytest.mark.parametrize("bad", [42, None, b"paper.json", {"format": "ahv-model/1"}])
def test_model_of_a_wrong_type_is_an_input_error(fn, bad):
    kwargs = {
        "trim": dict(speed_m_s=1788.2, altitude_km=24.4),
        "linearize": dict(speed_m_s=1788.2, altitude_km=24.4),
        "corridor": dict(speeds_m_s=[1800.0], altitudes_km=[24.0]),
        "simulate": dict(speed_m_s=1788.2, altitude_km=24.4, duration_s=0.1),
    }[fn]
    with pytest.raises(ahv.InputError, match=r"^model: expected an ahv.Model") as e:
        getattr(ahv, fn)(bad, **kwargs)
    assert type(bad).__name__ in str(e.value)


def test_model_file_errors_name_the_argument(tmp_path):
    missing = tmp_path / "missing.json"
    with pytest.raises(ahv.InputError, match="^model .*missing.json"):
        ahv.trim(missing, speed_m_s=1788.2, altitude_km=24.4)
    with pytest.raises(ahv.InputError, match=r"^model \(JSON text\)"):
        ahv.trim("{not json", speed_m_s=1788.2, altitude_km=24.4)


def test_linearize_short_period(model):
    lin = ahv.linearize(model, speed_m_s=1788.2, altitude_km=24.4)
    sp = [m["re"] for m in lin["modes"] if m["name"] == "short_period"]
    assert max(sp) == pytest.approx(5.5, rel=0.1)
    assert len(lin["a"]) == 12 and len(lin["b"][0]) == 4


def test_corridor_checks(model):
    c = ahv.corridor(model, speeds_m_s=[1800.0], altitudes_km=[23.0, 25.0, 27.0],
                     check=[(1788.2, 24.4), (1963.8, 30.5)])
    assert [r["inside"] for r in c["rows"]] == [True, True, False]
    assert [x["inside"] for x in c["checks"]] == [True, False]


def test_corridor_engine_equals_cli(model, tmp_path):
    # engine=True is `ahv corridor --engine default`: the same cells inside, the same
    # `engine_operable` (CSV: true/false/empty), and `speed` violated where the engine stops.
    speeds, alts = [1700.0, 1800.0, 1900.0], [23.0, 24.0, 25.0, 26.0]
    c = ahv.corridor(model, speeds_m_s=speeds, altitudes_km=alts, engine=True)
    out = tmp_path / "c.csv"
    run_ahv("corridor", "--model", model, "--speed-m-s", "1700:1900:100", "--altitude-km",
            "23:26:1", "--out", str(out), "--engine", "default")
    rows = list(csv.DictReader(out.open()))
    assert len(rows) == len(c["rows"]) == 12
    word = {True: "true", False: "false", None: ""}
    for py, cl in zip(c["rows"], rows):
        assert word[py["inside"]] == cl["inside"]
        assert word[py["engine_operable"]] == cl["engine_operable"]
        assert ";".join(py["violated"]) == cl["violated"]
        if py["engine_operable"] is False:
            assert "speed" in py["violated"]
    plain = ahv.corridor(model, speeds_m_s=speeds, altitudes_km=alts)
    assert all(r["engine_operable"] is None for r in plain["rows"])
    with pytest.raises(ahv.InputError, match="engine"):
        ahv.corridor(model, speeds_m_s=speeds, altitudes_km=alts, engine=3)


def test_corridor_heating_from_the_vehicle_equals_cli(model, tmp_path):
    # heating="vehicle" is `ahv corridor --heating vehicle`: Fay-Riddell at the default
    # vehicle's 0.3048 m nose, the same rows as the CLI; its rate differs from the power law's
    # and lies within 15 % of Sutton-Graves at the same radius (SG: k sqrt(rho/R) V^3).
    speeds, alts = [1700.0, 1900.0], [24.0, 28.0]
    c = ahv.corridor(model, speeds_m_s=speeds, altitudes_km=alts, heating="vehicle",
                     heating_max_w_m2=4e5)
    out = tmp_path / "c.csv"
    run_ahv("corridor", "--model", model, "--speed-m-s", "1700,1900", "--altitude-km", "24,28",
            "--out", str(out), "--heating", "vehicle", "--heating-max-w-m2", "4e5")
    rows = list(csv.DictReader(out.open()))
    assert len(rows) == len(c["rows"]) == 4
    plain = ahv.corridor(model, speeds_m_s=speeds, altitudes_km=alts)
    for py, cl, pl in zip(c["rows"], rows, plain["rows"]):
        assert py["heating_w_m2"] == pytest.approx(float(cl["heating_w_m2"]), rel=1e-12)
        assert py["heating_w_m2"] != pl["heating_w_m2"]
        rho = ahv.atmosphere(py["altitude_km"])["density_kg_m3"]
        sg = 1.7415e-4 * math.sqrt(rho / 0.3048) * py["speed_m_s"] ** 3
        assert py["heating_w_m2"] == pytest.approx(sg, rel=0.15)
        assert ("heating" in py["violated"]) == (py["heating_w_m2"] > 4e5)
    with pytest.raises(ahv.InputError, match="heating"):
        ahv.corridor(model, speeds_m_s=speeds, altitudes_km=alts, heating="bogus")
    with pytest.raises(ahv.InputError, match="nose_radius_m"):
        ahv.corridor(model, speeds_m_s=speeds, altitudes_km=alts, heating="fay-riddell",
                     nose_radius_m=-1.0)


def test_simulate_mcap_reads_back(model, tmp_path):
    reader_mod = pytest.importorskip("mcap.reader")
    path = tmp_path / "flight.mcap"
    r = ahv.simulate(model, speed_m_s=1788.2, altitude_km=24.4, duration_s=2.0, mcap_path=str(path))
    assert r["status"] == "completed"
    with open(path, "rb") as f:
        reader = reader_mod.make_reader(f)
        summary = reader.get_summary()
        schemas = {ch.topic: summary.schemas[ch.schema_id].name for ch in summary.channels.values()}
        assert schemas == {"/ahv/state": "ahv.State", "/tf": "foxglove.FrameTransform",
                           "/location": "foxglove.LocationFix"}
        counts = summary.statistics.channel_message_counts
        assert sorted(counts.values()) == [101, 101, 101]
        last = -1
        for _schema, channel, message in reader.iter_messages(topics=["/ahv/state"]):
            assert message.log_time > last
            last = message.log_time
            d = json.loads(message.data)
            assert math.isfinite(d["altitude_m"]) and "alpha_deg" in d
        assert last == 2_000_000_000


def test_python_controller_closed_loop(model):
    t = ahv.trim(model, speed_m_s=1788.2, altitude_km=24.4)
    theta0 = t["alpha_deg"]
    calls = []

    def pitch_hold(t_s, state):
        # Minimal loop on pitch rate and pitch attitude (gains from the short-period pole
        # ~5.5 1/s and the elevator effectiveness; degrees in and out).
        calls.append(t_s)
        de = t["de_deg"] + 2.0 * state["q_deg_s"] + 6.0 * (state["pitch_deg"] - theta0)
        return {"de1_deg": de, "de2_deg": de}

    r = ahv.simulate(model, speed_m_s=1788.2, altitude_km=24.4, duration_s=10.0, controller=pitch_hold)
    assert r["status"] == "completed", r["detail"]
    assert len(calls) == 10_001
    assert max(abs(s["alpha_deg"] - theta0) for s in r["history"]) < 1.0
    # Open loop the same run diverges in a few seconds (short period +5.5 1/s).


def test_simulate_samples_are_the_mcap_state(model, tmp_path):
    reader_mod = pytest.importorskip("mcap.reader")
    path = tmp_path / "flight.mcap"
    r = ahv.simulate(ahv.Model.load(model), speed_m_s=1788.2, altitude_km=24.4, duration_s=0.5,
                     mcap_path=path)
    with open(path, "rb") as f:
        msgs = [json.loads(m.data) for _s, _c, m in reader_mod.make_reader(f).iter_messages(topics=["/ahv/state"])]
    assert len(msgs) == len(r["history"]) == r["samples"] == 26
    for s, m in zip(r["history"], msgs):
        del m["timestamp"]
        assert s == m


def test_controller_sees_the_first_state_keys_and_must_return_finite_controls(model):
    seen = []

    def nan_elevon(t_s, state):
        seen.append(list(state))
        return {"de1_deg": math.nan}

    with pytest.raises(ahv.InputError, match="de1_deg"):
        ahv.simulate(model, speed_m_s=1788.2, altitude_km=24.4, duration_s=0.1, controller=nan_elevon)
    run = ahv.simulate(model, speed_m_s=1788.2, altitude_km=24.4, duration_s=0.0)
    # The first fourteen keys of a sample (t_s to yaw_deg), then what the equations give at the
    # state (issue 26: a controller sees alpha, beta and Mach).
    assert seen[0][:14] == list(run["history"][0])[:14] and seen[0][13] == "yaw_deg"
    assert seen[0][14:] == ["alpha_deg", "beta_deg", "bank_deg", "mach", "dynamic_pressure_pa", "heating_w_m2"]
    with pytest.raises(ahv.InputError, match="dict"):
        ahv.simulate(model, speed_m_s=1788.2, altitude_km=24.4, duration_s=0.1, controller=lambda t, x: 1.0)


def test_controller_errors_propagate(model):
    def bad(t_s, state):
        raise ValueError("boom")

    with pytest.raises(ValueError, match="boom"):
        ahv.simulate(model, speed_m_s=1788.2, altitude_km=24.4, duration_s=1.0, controller=bad)


def test_leaving_the_validity_box_warns(model):
    """Issue 26: trim, corridor, linearize and simulate say when they leave the model's box
    (a `warnings` list in the report, a UserWarning in Python), the same words as the CLI."""
    import warnings

    # Inside Table 3's box (30 km, Mach ~6): silent.
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        t = ahv.trim(model, speed_m_s=1810.3, altitude_km=30.0)
    assert t["warnings"] == []
    # Table 6's point 1 flies at 24.4 km, below the 25-35 km the paper fitted.
    want = "altitude_km = 24.4 outside the model's validity 25 to 35"
    with pytest.warns(UserWarning, match=want):
        t = ahv.trim(model, speed_m_s=1788.2, altitude_km=24.4)
    assert t["status"] == "trimmed" and t["warnings"][0].startswith(want)
    cli = run_ahv("trim", "--model", model, "--speed-m-s", "1788.2", "--altitude-km", "24.4", "--json")
    assert json.loads(cli.stdout)["warnings"] == t["warnings"]
    assert f"warning: {t['warnings'][0]}" in cli.stderr
    # 170 m/s (Mach ~0.57): the warning names the Mach number, beside the status.
    with pytest.warns(UserWarning, match=r"mach = 0\.5"):
        ahv.trim(model, speed_m_s=170.0, altitude_km=30.0)
    with pytest.warns(UserWarning, match=want):
        lin = ahv.linearize(model, speed_m_s=1788.2, altitude_km=24.4)
    assert lin["trim"]["warnings"] == t["warnings"]
    with pytest.warns(UserWarning, match=r"from t = 0 s: altitude_km = 24\."):
        sim = ahv.simulate(model, speed_m_s=1788.2, altitude_km=24.4, duration_s=2.0)
    assert sim["warnings"][0] == "trim: " + t["warnings"][0]
    with pytest.warns(UserWarning, match="points inside the corridor have altitude_km outside"):
        c = ahv.corridor(model, speeds_m_s=[1700.0, 1800.0], altitudes_km=[24.0, 26.0])
    assert any("altitude_km" in w for w in c["warnings"])
