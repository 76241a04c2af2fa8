"""Seeded fuzz of the `ahv` CLI with hostile input (issue 28; `docs/reliability.md`).

Each case runs one command with numbers, model files, configurations, meshes or study files made
hostile (NaN, infinities, 5e-324, +-1e308, zero, negative, cut files, flipped bytes) and checks
what every run must do, whatever its input:

- exit 0, 1 or 2: never a panic (101) or a signal (stack overflow, abort);
- exit 2 with a message on stderr that starts with `error:`;
- exit 0 with no NaN or infinity in the output (text or JSON), and finite aero coefficients;
- a failed run leaves no output file and no temporary file.

Bounded by time: `AHV_FUZZ_SECONDS` (default 50), seed `AHV_FUZZ_SEED` (default 28). The same
seed gives the same cases in the same order; a longer run is `AHV_FUZZ_SECONDS=3600`.
"""

from __future__ import annotations

import json
import math
import os
import pathlib
import random
import re
import subprocess
import time

import pytest

from conftest import ahv_bin

SECONDS = float(os.environ.get("AHV_FUZZ_SECONDS", "50"))
SEED = int(os.environ.get("AHV_FUZZ_SEED", "28"))

HOSTILE = [
    "nan", "inf", "-inf", "1e309", "-1e309", "5e-324", "-5e-324", "1e-300", "1e308", "-1e308",
    "0", "-0", "-1", "1e9", "-1e9", "3", "0.5", "24.4", "1788.2", "6", "", "x", "1,2", "1e",
]

TET = (
    "solid t\n"
    "facet normal 0 0 -1\n outer loop\n vertex 0 0 0\n vertex 0 1 0\n vertex 1 0 0\n endloop\n endfacet\n"
    "facet normal 0 -1 0\n outer loop\n vertex 0 0 0\n vertex 1 0 0\n vertex 0 0 1\n endloop\n endfacet\n"
    "facet normal -1 0 0\n outer loop\n vertex 0 0 0\n vertex 0 0 1\n vertex 0 1 0\n endloop\n endfacet\n"
    "facet normal 1 1 1\n outer loop\n vertex 1 0 0\n vertex 0 1 0\n vertex 0 0 1\n endloop\n endfacet\n"
    "endsolid t\n"
)

NUMBER = re.compile(r"(?<=[\s\[:=,])-?\d+(\.\d+)?([eE][-+]?\d+)?(?=[\s,\]}])")
NON_FINITE = re.compile(r"\b(NaN|nan|inf|-inf|Infinity)\b")


def hostile(rng: random.Random) -> str:
    return rng.choice(HOSTILE)


def mutate_numbers(rng: random.Random, text: str, json_safe: bool) -> str:
    """Replaces one to three numbers of `text` with hostile ones (JSON: no nan/inf literals)."""
    spans = [m.span() for m in NUMBER.finditer(text)]
    for _ in range(rng.randint(1, 3)):
        if not spans:
            break
        s, e = rng.choice(spans)
        v = hostile(rng)
        if json_safe:
            v = {"nan": "1e999", "inf": "1e999", "-inf": "-1e999", "": "0", "x": "0", "1,2": "1",
                 "1e": "1"}.get(v, v)
        else:
            v = {"": "0", "x": "0", "1,2": "1", "1e": "1", "1e309": "inf", "-1e309": "-inf"}.get(v, v)
        text = text[:s] + v + text[e:]
        spans = [m.span() for m in NUMBER.finditer(text)]
    return text


class World:
    """The files every case starts from, in a temporary folder."""

    def __init__(self, tmp: pathlib.Path):
        self.tmp = tmp
        self.run(["model", "paper", "--out", str(tmp / "paper.json")], must=True)
        self.paper_json = (tmp / "paper.json").read_text()
        self.paper_toml = self.run(["config", "default"], must=True).stdout
        self.wc_toml = self.run(["config", "default", "--preset", "winged-cone"], must=True).stdout
        self.n = 0

    def run(self, args: list[str], must: bool = False) -> subprocess.CompletedProcess:
        p = subprocess.run([ahv_bin(), *args], capture_output=True, text=True, timeout=120,
                           cwd=self.tmp)
        if must:
            assert p.returncode == 0, p.stderr
        return p

    def file(self, name: str, data: str | bytes) -> str:
        self.n += 1
        p = self.tmp / f"{self.n}-{name}"
        if isinstance(data, bytes):
            p.write_bytes(data)
        else:
            p.write_text(data)
        return str(p)

    def out(self, name: str) -> str:
        self.n += 1
        return str(self.tmp / f"{self.n}-{name}")


def case_aero_point(rng: random.Random, w: World):
    args = ["aero", "point", "--mach", rng.choice(["6", "5", hostile(rng)]),
            "--alpha", rng.choice(["2", hostile(rng)])]
    if rng.random() < 0.3:
        args += ["--beta", hostile(rng)]
    if rng.random() < 0.6:
        args += ["--altitude-km", rng.choice(["25", hostile(rng)]), "--viscous"]
        flag = rng.choice(["--wall-temperature-k", "--emissivity", "--nose-radius-m",
                           "--transition-re-theta-over-mach"])
        args += [flag, hostile(rng)]
    return args + ["--json"], []


def case_config(rng: random.Random, w: World):
    text = mutate_numbers(rng, rng.choice([w.paper_toml, w.wc_toml]), json_safe=False)
    cfg = w.file("vehicle.toml", text)
    return ["aero", "point", "--config", cfg, "--mach", "6", "--alpha", "2", "--json"], []


def case_geometry(rng: random.Random, w: World):
    text = mutate_numbers(rng, rng.choice([w.paper_toml, w.wc_toml]), json_safe=False)
    # A small mesh: the fuzz is about values, not size.
    text = re.sub(r"(?m)^target_panels\s*=.*$", "target_panels = 400", text)
    out = w.out("geom")
    return ["geometry", "--config", w.file("vehicle.toml", text), "--out", out], [out]


def case_model(rng: random.Random, w: World):
    model = w.file("model.json", mutate_numbers(rng, w.paper_json, json_safe=True))
    if rng.random() < 0.5:
        return ["model", "eval", "--model", model, "--mach", rng.choice(["6", hostile(rng)]),
                "--alpha", "2", "--json"], []
    return ["trim", "--model", model, "--speed-m-s", rng.choice(["1788.2", hostile(rng)]),
            "--altitude-km", rng.choice(["24.4", hostile(rng)]), "--json"], []


def case_simulate(rng: random.Random, w: World):
    out = w.out("s.mcap")
    args = ["simulate", "--model", str(w.tmp / "paper.json"), "--speed-m-s", "1788.2",
            "--altitude-km", "24.4", "--duration-s", rng.choice(["0.2", "0.5", hostile(rng)]),
            "--out", out]
    for flag in rng.sample(["--step-time-s", "--ramp-s", "--q-max-pa", "--heating-max-w-m2",
                            "--dt-s", "--rate-hz", "--altitude-step-m", "--monte-carlo",
                            "--sigma-lift"], rng.randint(1, 3)):
        args += [flag, hostile(rng)]
    return args + ["--json"], [out]


def case_corridor(rng: random.Random, w: World):
    out = w.out("c.csv")
    args = ["corridor", "--model", str(w.tmp / "paper.json"), "--speed-m-s", "1700:1800:100",
            "--altitude-km", "24:25:1", "--out", out]
    if rng.random() < 0.7:
        args += ["--check", f"{hostile(rng)},{rng.choice(['24', hostile(rng)])}"]
    if rng.random() < 0.5:
        args += [rng.choice(["--q-max-pa", "--heating-max-w-m2"]), hostile(rng)]
    return args + ["--json"], [out]


def case_mesh(rng: random.Random, w: World):
    data = TET.encode()
    r = rng.random()
    if r < 0.3:
        data = data[: rng.randint(0, len(data) - 1)]
    elif r < 0.6:
        b = bytearray(data)
        for _ in range(rng.randint(1, 4)):
            b[rng.randrange(len(b))] = rng.randrange(256)
        data = bytes(b)
    else:
        data = mutate_numbers(rng, TET, json_safe=False).encode()
    args = ["aero", "point", "--mesh", w.file("m.stl", data), "--mach", "6", "--alpha", "2"]
    if rng.random() < 0.4:
        args += [rng.choice(["--sref", "--cref", "--bref"]), hostile(rng)]
    return args + ["--json"], []


def case_study(rng: random.Random, w: World):
    lo, hi = hostile(rng), hostile(rng)
    lo = {"": "0", "x": "0", "1,2": "1", "1e": "1", "1e309": "inf", "-1e309": "-inf"}.get(lo, lo)
    hi = {"": "0", "x": "0", "1,2": "1", "1e": "1", "1e309": "inf", "-1e309": "-inf"}.get(hi, hi)
    study = w.file("study.toml", "[study]\nbase = \"paper\"\nsampling = \"lhs\"\ndesigns = 1\n"
                   "fidelity = \"quick\"\n[[parameter]]\npath = \"vehicle.wing.span_m\"\n"
                   f"range = [{lo}, {hi}]\n")
    out = w.out("study")
    return ["study", "--study", study, "--out", out], [out]


CASES = [case_aero_point, case_config, case_geometry, case_model, case_simulate, case_corridor,
         case_mesh, case_study]
WEIGHTS = [3, 2, 1, 3, 3, 2, 3, 1]


def check(args: list[str], outs: list[str], p: subprocess.CompletedProcess, w: World) -> str | None:
    """The first broken rule of one run, or None."""
    rc = p.returncode
    if rc not in (0, 1, 2):
        return f"exit {rc}"
    if "panicked" in p.stderr or "overflow" in p.stderr:
        return "panic"
    if rc != 0:
        if not p.stderr.startswith("error:"):
            return "an error without `error:`"
        if "invalid type: null" in p.stderr:
            return "a non-finite value reached a file"
        for o in outs:
            if os.path.exists(o):
                return f"a failed run left {o}"
    if rc == 0:
        if NON_FINITE.search(p.stdout):
            return "a non-finite number in the output"
        if "--json" in args and p.stdout.strip():
            try:
                v = json.loads(p.stdout, parse_constant=lambda c: (_ for _ in ()).throw(ValueError(c)))
            except ValueError as e:
                return f"bad JSON: {e}"
            if args[:2] == ["aero", "point"]:
                for k in ("c_lift", "c_drag", "c_side", "c_roll", "c_pitch", "c_yaw"):
                    if not isinstance(v.get(k), (int, float)) or not math.isfinite(v[k]):
                        return f"{k} = {v.get(k)!r}"
    stale = [f.name for f in w.tmp.iterdir() if ".tmp-" in f.name]
    if stale:
        return f"temporary files left: {stale}"
    return None


def test_hostile_cli_input_never_breaks_the_rules(tmp_path):
    if not os.path.exists(ahv_bin()):
        pytest.skip("no ahv binary (AHV_BIN)")
    rng = random.Random(SEED)
    w = World(tmp_path)
    end = time.monotonic() + SECONDS
    failures, runs = [], 0
    while time.monotonic() < end and len(failures) < 10:
        make = rng.choices(CASES, WEIGHTS)[0]
        args, outs = make(rng, w)
        try:
            p = w.run(args)
        except subprocess.TimeoutExpired:
            failures.append(("timeout", args))
            continue
        runs += 1
        broken = check(args, outs, p, w)
        if broken:
            failures.append((broken, args, p.stderr[-300:]))
    assert runs > 20, f"only {runs} runs in {SECONDS} s"
    assert not failures, "\n".join(map(str, failures))
