"""One request layer under both front ends (issue 25): the same bad input gives the same message
from the CLI and the wheel, and both show the library's defaults (`ahv::request`).

Every option here is taken by both front ends. The CLI prints `error: MESSAGE` (exit code 2);
the wheel raises `ahv.InputError(MESSAGE)`; MESSAGE is the library's, naming the field as the
interface does (`nose_radius_m`, the flag `--nose-radius-m`).
"""

import inspect
import math
import re

import pytest

import ahv
from conftest import run_ahv

POINT = ["aero", "point", "--mach", "6", "--alpha", "2"]
VISC = [*POINT, "--viscous", "--altitude-km", "30"]
VISC_KW = dict(mach=6.0, alpha_deg=2.0, viscous=True, altitude_km=30.0)


@pytest.fixture(scope="module")
def model_path(tmp_path_factory):
    p = tmp_path_factory.mktemp("req") / "paper.json"
    run_ahv("model", "paper", "--out", str(p))
    return str(p)


def cli_message(args):
    out = run_ahv(*args, check=False)
    assert out.returncode == 2, (args, out.returncode, out.stderr)
    lines = [line for line in out.stderr.splitlines() if line.startswith("error: ")]
    assert lines, out.stderr
    return lines[-1][len("error: "):]


def wheel_message(call):
    with pytest.raises(ahv.InputError) as e:
        call()
    return str(e.value)


AERO_CASES = [
    # (CLI arguments, wheel call, text the message must contain)
    ([*POINT, "--viscous"], lambda: ahv.aero_point(mach=6.0, alpha_deg=2.0, viscous=True),
     "viscous needs altitude_km"),
    ([*POINT, "--altitude-km", "30"], lambda: ahv.aero_point(mach=6.0, alpha_deg=2.0, altitude_km=30.0),
     "altitude_km is the viscous model's free stream"),
    ([*VISC, "--boundary-layer", "wavy"], lambda: ahv.aero_point(**VISC_KW, boundary_layer="wavy"),
     'boundary_layer = "wavy"'),
    ([*VISC, "--axisymmetric", "cone"], lambda: ahv.aero_point(**VISC_KW, axisymmetric="cone"),
     'axisymmetric = "cone"'),
    ([*VISC, "--emissivity", "1.5"], lambda: ahv.aero_point(**VISC_KW, emissivity=1.5),
     "emissivity"),
    ([*VISC, "--nose-radius-m", "-1"], lambda: ahv.aero_point(**VISC_KW, nose_radius_m=-1.0),
     "nose_radius_m = -1"),
    ([*VISC, "--transition-re-theta-over-mach", "0"],
     lambda: ahv.aero_point(**VISC_KW, transition_re_theta_over_mach=0.0),
     "transition_re_theta_over_mach"),
    ([*VISC, "--wall-temperature-k", "300", "--emissivity", "0.8"],
     lambda: ahv.aero_point(**VISC_KW, wall_temperature_k=300.0, emissivity=0.8),
     "emissivity"),
    ([*POINT, "--viscous", "--altitude-km", "120"], lambda: ahv.aero_point(**{**VISC_KW, "altitude_km": 120.0}),
     "altitude_km"),
    ([*POINT, "--rates", "--rate-step", "0.5"], lambda: ahv.aero_point(mach=6.0, alpha_deg=2.0, rates=True, rate_step=0.5),
     "rate_step = 0.5"),
]


AERO_CASES += [
    (["aero", "point", "--mach", "0.5", "--alpha", "0"], lambda: ahv.aero_point(mach=0.5, alpha_deg=0.0),
     "mach = 0.5"),
    (["aero", "point", "--mach", "6", "--alpha", "95"], lambda: ahv.aero_point(mach=6.0, alpha_deg=95.0),
     "alpha"),
    (["engine", "point", "--mach", "6", "--alpha", "0", "--altitude-km", "30", "--phi", "-1"],
     lambda: ahv.engine_point(mach=6.0, alpha_deg=0.0, altitude_km=30.0, phi=-1.0), "phi = -1"),
    (["engine", "point", "--mach", "6", "--alpha", "0", "--altitude-km", "120", "--phi", "0.5"],
     lambda: ahv.engine_point(mach=6.0, alpha_deg=0.0, altitude_km=120.0, phi=0.5), "altitude"),
]


@pytest.mark.parametrize("args,call,needle", AERO_CASES, ids=[c[2][:30] for c in AERO_CASES])
def test_aero_options_same_message(args, call, needle):
    a, b = cli_message(args), wheel_message(call)
    assert a == b, (a, b)
    assert needle in a


def dyn_cases(model, out):
    corridor = ["corridor", "--model", model, "--speed-m-s", "1800", "--altitude-km", "25", "--out", str(out / "c.csv")]
    simulate = ["simulate", "--model", model, "--speed-m-s", "1788.2", "--altitude-km", "24.4", "--duration-s", "1", "--out", str(out / "s.mcap")]
    cor = dict(speeds_m_s=[1800.0], altitudes_km=[25.0])
    sim = dict(speed_m_s=1788.2, altitude_km=24.4, duration_s=1.0)
    return [
        ([*corridor, "--heating", "hot"], lambda: ahv.corridor(model, **cor, heating="hot"), 'heating = "hot"'),
        ([*corridor, "--heating", "fay-riddell", "--nose-radius-m", "5000"],
         lambda: ahv.corridor(model, **cor, heating="fay-riddell", nose_radius_m=5000.0),
         "nose_radius_m = 5000: allowed 0.0001 to 10 m"),
        ([*corridor, "--q-max-pa", "-1"], lambda: ahv.corridor(model, **cor, q_max_pa=-1.0), "q_max_pa = -1"),
        ([*corridor, "--heating-max-w-m2", "0"], lambda: ahv.corridor(model, **cor, heating_max_w_m2=0.0),
         "heating_max_w_m2 = 0"),
        ([*simulate, "--controller", "pid"], lambda: ahv.simulate(model, **sim, controller="pid"), 'controller = "pid"'),
        ([*simulate, "--controller", "none", "--altitude-step-m", "100"],
         lambda: ahv.simulate(model, **sim, controller="none", altitude_step_m=100.0), "commanded step"),
        ([*simulate, "--dt-s", "0"], lambda: ahv.simulate(model, **sim, dt_s=0.0), "dt_s"),
        ([*simulate, "--rate-hz", "0"], lambda: ahv.simulate(model, **sim, rate_hz=0.0), "log_rate_hz"),
        ([*simulate, "--gust", "1:0:2"], lambda: ahv.simulate(model, **sim, gusts=[(1.0, 0.0, 2.0)]),
         "gust duration_s = 0"),
        ([*simulate, "--step", "dx:1:0.5:0.2"], lambda: ahv.simulate(model, **sim, steps=[("dx", 1.0, 0.5, 0.2)]),
         'step channel = "dx"'),
        ([*simulate, "--doublet", "de:1:0.5:1e5"], lambda: ahv.simulate(model, **sim, doublets=[("de", 1.0, 0.5, 1e5)]),
         "input amplitude"),
        ([*simulate, "--step-time-s", "-1"], lambda: ahv.simulate(model, **sim, step_time_s=-1.0), "step_time_s"),
        ([*simulate, "--monte-carlo", "0"], lambda: ahv.simulate(model, **sim, monte_carlo=0), "runs"),
        ([*simulate, "--monte-carlo", "2", "--sigma-lift", "-0.1"],
         lambda: ahv.simulate(model, **sim, monte_carlo=2, sigma_lift=-0.1), "sigma"),
        (["trim", "--model", model, "--speed-m-s", "1788.2", "--altitude-km", "24.4", "--axes", "lateral"],
         lambda: ahv.trim(model, speed_m_s=1788.2, altitude_km=24.4, axes="lateral"), 'axes = "lateral"'),
        (["trim", "--model", model, "--speed-m-s", "1788.2", "--altitude-km", "90"],
         lambda: ahv.trim(model, speed_m_s=1788.2, altitude_km=90.0), "altitude"),
    ]


def test_dynamics_options_same_message(model_path, tmp_path):
    for args, call, needle in dyn_cases(model_path, tmp_path):
        a, b = cli_message(args), wheel_message(call)
        assert a == b, (args, a, b)
        assert needle in a, (args, a)
    assert not list(tmp_path.iterdir()), "a refused option writes no file"


def test_fit_options_same_message(tmp_path):
    """The search's options are checked by the library for both front ends."""
    import csv

    q = ahv.engine_sweep(mach=[5.0, 6.0], alpha_deg=[0.0, 2.0], beta_deg=[0.0], altitude_km=[28.0],
                         phi=[0.2, 0.6])
    a = ahv.aero_sweep(mach=[5.0, 6.0], alpha_deg=[0.0, 2.0])
    paths = {}
    for name, t in (("aero", a), ("engine", q)):
        p = tmp_path / f"{name}.csv"
        keys = list(t)
        with open(p, "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(keys)
            for i in range(len(t[keys[0]])):
                w.writerow(["" if hasattr(t[k], "mask") and t[k].mask is not False and bool(t[k].mask[i])
                            else t[k][i] for k in keys])
        paths[name] = str(p)
    base = ["fit", "--aero", paths["aero"], "--engine", paths["engine"], "--out", str(tmp_path / "m.json"), "--search"]
    for flags, kw, needle in [
        (["--max-terms", "0"], dict(max_terms=0), "max_terms"),
        (["--degree", "9"], dict(degree=9), "degree"),
        (["--folds", "1"], dict(folds=1), "folds"),
    ]:
        c = cli_message([*base, *flags])
        w = wheel_message(lambda: ahv.fit(a, q, search=True, **kw))
        assert c == w and needle in c, (c, w)


def test_trim_axes_same_result(model_path):
    """`axes` means the same from both front ends (the longitudinal trim of the paper's point)."""
    import json

    for axes in ["full", "longitudinal"]:
        cli = json.loads(run_ahv("trim", "--model", model_path, "--speed-m-s", "1788.2",
                                 "--altitude-km", "24.4", "--axes", axes, "--json").stdout)
        py = ahv._ahv.trim(model_path, speed_m_s=1788.2, altitude_km=24.4, axes=axes)
        assert cli["status"] == py["status"] == "trimmed"
        assert cli["alpha_deg"] == py["alpha_deg"] and cli["de_deg"] == py["de_deg"]


def test_threads_and_config_same_message(tmp_path):
    for n in ["0", "1025"]:
        a = cli_message(["reproduce", "--out", str(tmp_path / "r"), "--quick", "--threads", n])
        b = wheel_message(lambda: ahv.reproduce(tmp_path / "r", quick=True, threads=int(n)))
        assert a == b and a.startswith(f"threads = {n}: allowed 1 to 1024"), (a, b)
    assert not (tmp_path / "r").exists(), "a refused thread count leaves no folder"
    missing = str(tmp_path / "missing.toml")
    a = cli_message(["reproduce", "--out", str(tmp_path / "r"), "--config", missing])
    b = wheel_message(lambda: ahv.reproduce(tmp_path / "r", config=missing))
    assert a == b and a.startswith(missing), (a, b)
    # The study chunk pool refuses the same counts with the same words.
    with pytest.raises(ahv.InputError, match=r"^threads = 0: allowed 1 to 1024"):
        ahv._ahv._study_run_chunk("{}", 0, 0)


def help_defaults(args):
    """`[default: V]` of each `--flag` of a subcommand's --help, by the field name (`_` for `-`)."""
    text = run_ahv(*args, "--help").stdout
    out, name, block = {}, None, []

    def flush():
        m = re.search(r"\[default: ([^\]]+)\]", " ".join(block))
        if name and m:
            out[name.replace("-", "_")] = m.group(1).strip()

    for line in text.splitlines():
        m = re.match(r"^\s+(?:-\w, )?--([a-z0-9-]+)", line)
        if m:
            flush()
            name, block = m.group(1), [line]
        else:
            block.append(line.strip())
    flush()
    return out


def same(shown, value):
    if isinstance(value, str):
        return shown == value
    return math.isclose(float(shown), float(value), rel_tol=0, abs_tol=0)


def test_defaults_are_one_list():
    d = ahv.DEFAULTS
    assert d["boundary_layer"] == "transition" and d["transition_re_theta_over_mach"] == 200.0
    assert d["axisymmetric"] == "mangler" and d["rate_step"] == 1e-4
    # The wheel's signatures show the library's defaults.
    checked = 0
    for name in dir(ahv._ahv):
        f = getattr(ahv._ahv, name)
        if not callable(f) or isinstance(f, type):
            continue
        try:
            sig = inspect.signature(f)
        except (ValueError, TypeError):
            continue
        for p in sig.parameters.values():
            if p.name in d and p.default is not inspect.Parameter.empty and p.default is not None:
                assert same(str(p.default), d[p.name]), (name, p.name, p.default, d[p.name])
                checked += 1
    assert checked >= 20, checked
    # And the CLI's --help shows the same.
    shown = 0
    for args in (["aero", "point"], ["aero", "sweep"], ["aero", "surface"], ["corridor"], ["simulate"], ["fit"]):
        for field, v in help_defaults(args).items():
            if field in d:
                assert same(v, d[field]), (args, field, v, d[field])
                shown += 1
    assert shown >= 15, shown


@pytest.mark.parametrize("extra,kw", [
    ([], {}),
    (["--controller", "none"], {"controller": "none"}),
    (["--altitude-step-m", "100"], {"altitude_step_m": 100.0}),
])
def test_one_simulation_driver(model_path, tmp_path, extra, kw):
    """`ahv simulate` and `ahv.simulate` run one driver (`ahv::outputs::dynamics::simulate_logged`):
    the same MCAP messages and metadata (but the model's label) and the same summary."""
    import json

    reader_mod = pytest.importorskip("mcap.reader")
    a, b = tmp_path / "cli.mcap", tmp_path / "py.mcap"
    args = ["--model", model_path, "--speed-m-s", "1788.2", "--altitude-km", "24.4", "--duration-s", "3"]
    cli = json.loads(run_ahv("simulate", *args, *extra, "--out", str(a), "--json").stdout)
    py = ahv._ahv.simulate(model_path, speed_m_s=1788.2, altitude_km=24.4, duration_s=3.0, mcap_path=b, **kw)
    assert cli["status"] == py["status"] and cli["samples"] == py["samples"]
    assert cli["max_altitude_deviation_m"] == py["max_altitude_deviation_m"]

    def read(p):
        with open(p, "rb") as f:
            r = reader_mod.make_reader(f)
            meta = {m.name: dict(m.metadata) for m in r.iter_metadata()}
        with open(p, "rb") as f:
            r = reader_mod.make_reader(f)
            msgs = [(c.topic, m.log_time, m.data) for _, c, m in r.iter_messages()]
        return meta, msgs

    (ma, xa), (mb, xb) = read(a), read(b)
    assert xa == xb and len(xa) > 100
    for meta in (ma, mb):
        for m in meta.values():
            m.pop("model", None)
    assert ma == mb


def test_no_start_trim_same_message(model_path, tmp_path):
    """A point without an equilibrium stops linearize and simulate with the pipeline's one
    message (a failure: exit code 1, `ahv.AhvError`), from both front ends."""
    where = ["--model", model_path, "--speed-m-s", "1000", "--altitude-km", "34"]
    for cmd, call, extra in [
        ("linearize", lambda: ahv._ahv.linearize(model_path, speed_m_s=1000.0, altitude_km=34.0), []),
        ("simulate", lambda: ahv._ahv.simulate(model_path, speed_m_s=1000.0, altitude_km=34.0, duration_s=1.0),
         ["--duration-s", "1", "--out", str(tmp_path / "s.mcap")]),
    ]:
        out = run_ahv(cmd, *where, *extra, check=False)
        assert out.returncode == 1, out.stderr
        a = [line for line in out.stderr.splitlines() if line.startswith("error: ")][-1][len("error: "):]
        with pytest.raises(ahv.AhvError) as e:
            call()
        assert not isinstance(e.value, ahv.InputError)
        assert str(e.value) == a and "no equilibrium to start from at 1000 m/s, 34 km" in a, (a, str(e.value))
    assert not list(tmp_path.iterdir())
