"""Dynamics from Python: US76 against `ambiance`, trim and linearization against the CLI and the
reference values, MCAP read back with the `mcap` package, a Python controller in closed loop."""

import json
import math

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
    assert max(abs(s["alpha_deg"] - theta0) for s in r["samples"]) < 1.0
    # Open loop the same run diverges in a few seconds (short period +5.5 1/s).


def test_controller_errors_propagate(model):
    def bad(t_s, state):
        raise ValueError("boom")

    with pytest.raises(ValueError, match="boom"):
        ahv.simulate(model, speed_m_s=1788.2, altitude_km=24.4, duration_s=1.0, controller=bad)
