"""Every public callable of the wheel has a numpydoc docstring (issue 26, item 6).

The callables: those of ``ahv.__all__``, the public methods of ``ahv.Model`` and
``ahv.Vehicle``, and the public functions and methods of ``ahv.study``, ``ahv.labelled``,
``ahv.lti`` and ``ahv.plot`` (with matplotlib) and ``ahv.openmdao`` (with openmdao). Each
docstring has a one-line summary, a ``Parameters`` section that names every parameter of the
signature (for callables that take any besides ``self``) and a ``Returns`` section (for those
that return something other than ``None``). Every extension function has a signature that
``inspect.signature`` reads, with real defaults (no ``...``). A hand-written section check,
not ``numpydoc.validate`` (no extra test dependency).
"""

from __future__ import annotations

import importlib
import inspect
import re
from typing import Any, Callable, Iterator

import pytest

import ahv
from ahv import _ahv

# Callables whose return value is None although the extension gives no annotation to say so.
RETURNS_NONE = {"ahv.Model.save"}
# Sections whose entries are ``name : type`` lines (numpydoc), for the parameter check.
_HEADER = re.compile(r"^[A-Z][A-Za-z ]*$")
_ENTRY = re.compile(r"^(\*{0,2}[A-Za-z_]\w*(?:, \*{0,2}[A-Za-z_]\w*)*)(?: :.*)?$")


def sections(doc: str) -> dict[str, list[str]]:
    """The numpydoc sections of a (cleaned) docstring: header -> its lines."""
    lines = doc.splitlines()
    out: dict[str, list[str]] = {}
    current: list[str] | None = None
    i = 0
    while i < len(lines):
        line = lines[i]
        nxt = lines[i + 1] if i + 1 < len(lines) else ""
        if _HEADER.match(line) and re.fullmatch(r"-{3,}", nxt) and len(nxt) == len(line):
            current = out.setdefault(line, [])
            i += 2
            continue
        if current is not None:
            current.append(line)
        i += 1
    return out


def documented_parameters(section: list[str]) -> set[str]:
    """The parameter names of a ``Parameters`` section (``a, b : float`` names two)."""
    names: set[str] = set()
    for line in section:
        if not line or line[0].isspace():
            continue
        m = _ENTRY.match(line)
        if m:
            names.update(n.strip().lstrip("*") for n in m.group(1).split(","))
    return names


def _returns_none(qualname: str, fn: Callable[..., Any]) -> bool:
    if qualname in RETURNS_NONE:
        return True
    try:
        ann = inspect.signature(fn).return_annotation
    except (TypeError, ValueError):
        return False
    return ann is None or ann == "None"


def _public_members(cls: type, own_only: bool) -> Iterator[tuple[str, Any]]:
    names = vars(cls) if own_only else dir(cls)
    for name in sorted(names):
        if name.startswith("_"):
            continue
        yield name, inspect.getattr_static(cls, name)


def _callables_of_class(prefix: str, cls: type, own_only: bool) -> Iterator[tuple[str, Any]]:
    for name, raw in _public_members(cls, own_only):
        obj = getattr(cls, name)
        if isinstance(raw, property) or type(raw).__name__ == "getset_descriptor":
            continue
        if callable(obj):
            yield f"{prefix}.{name}", obj


def _module_callables(mod: Any) -> Iterator[tuple[str, Any]]:
    for name, obj in sorted(vars(mod).items()):
        if name.startswith("_") or getattr(obj, "__module__", None) != mod.__name__:
            continue
        if inspect.isclass(obj):
            yield from _callables_of_class(f"{mod.__name__}.{name}", obj, own_only=True)
        elif inspect.isfunction(obj):
            yield f"{mod.__name__}.{name}", obj


def public_callables() -> list[tuple[str, Any]]:
    out: list[tuple[str, Any]] = []
    for name in ahv.__all__:
        obj = getattr(ahv, name)
        if inspect.ismodule(obj) or not callable(obj):
            continue
        if inspect.isclass(obj):
            if not issubclass(obj, BaseException):
                out.extend(_callables_of_class(f"ahv.{name}", obj, own_only=False))
            continue
        out.append((f"ahv.{name}", obj))
    for mod in (ahv.study, ahv.labelled, ahv.lti):
        out.extend(_module_callables(mod))
    return out


def _check(qualname: str, fn: Callable[..., Any]) -> list[str]:
    doc = inspect.getdoc(fn) or ""
    problems = []
    if not doc.strip():
        return [f"{qualname}: no docstring"]
    paragraphs = doc.strip().split("\n\n")
    summary = paragraphs[0]
    if "\n" in summary or not summary.rstrip().endswith("."):
        problems.append(f"{qualname}: the summary is not one line ending in '.': {summary!r}")
    secs = sections(doc)
    try:
        sig = inspect.signature(fn)
    except (TypeError, ValueError) as e:
        return problems + [f"{qualname}: no signature ({e})"]
    params = [p for p in sig.parameters if p not in ("self", "cls")]
    if params:
        if "Parameters" not in secs:
            problems.append(f"{qualname}: no Parameters section")
        else:
            missing = set(params) - documented_parameters(secs["Parameters"])
            if missing:
                problems.append(f"{qualname}: Parameters misses {sorted(missing)}")
    if not _returns_none(qualname, fn) and "Returns" not in secs:
        problems.append(f"{qualname}: no Returns section")
    return problems


def _assert_documented(items: list[tuple[str, Any]]) -> None:
    assert items
    problems = [p for name, fn in items for p in _check(name, fn)]
    assert not problems, "\n".join(problems)


def test_public_callables_have_numpydoc_docstrings() -> None:
    items = public_callables()
    names = {n for n, _ in items}
    # The walk finds what it should (the extension functions, the classes' methods, the
    # pure-Python modules).
    for expected in ("ahv.trim", "ahv.oblique_shock", "ahv.Model.eval", "ahv.Vehicle.mesh",
                     "ahv.study.run", "ahv.labelled.to_dataset",
                     "ahv.lti.Linearization.to_control", "ahv.lti.Simulation.to_pandas"):
        assert expected in names, expected
    _assert_documented(items)


def test_plot_functions_have_numpydoc_docstrings() -> None:
    pytest.importorskip("matplotlib")
    plot = importlib.import_module("ahv.plot")
    _assert_documented(list(_module_callables(plot)))


def test_openmdao_functions_have_numpydoc_docstrings() -> None:
    pytest.importorskip("openmdao")
    mod = importlib.import_module("ahv.openmdao")
    _assert_documented([("ahv.openmdao.input_name", mod.input_name)])
    assert "Parameters" in sections(inspect.getdoc(mod.DesignComponent) or "")


def test_properties_have_docstrings() -> None:
    for cls in (ahv.Model, ahv.Vehicle):
        for name, raw in _public_members(cls, own_only=False):
            if type(raw).__name__ == "getset_descriptor":
                assert (raw.__doc__ or "").strip(), f"{cls.__name__}.{name}: no docstring"


def _extension_callables() -> Iterator[tuple[str, Any]]:
    for name, obj in sorted(vars(_ahv).items()):
        if inspect.isclass(obj):
            if issubclass(obj, BaseException):
                continue
            yield from _callables_of_class(f"_ahv.{name}", obj, own_only=True)
        elif callable(obj):
            yield f"_ahv.{name}", obj


def test_extension_signatures_have_real_defaults() -> None:
    items = list(_extension_callables())
    assert len(items) > 40
    for name, fn in items:
        sig = inspect.signature(fn)  # raises for a callable without a text signature
        for p in sig.parameters.values():
            assert p.default is not Ellipsis, f"{name}{sig}: parameter {p.name} shows '...'"
    # The public wrappers show the extension's signature (functools.wraps).
    for name in ("trim", "corridor", "linearize", "simulate", "aero_sweep", "engine_sweep"):
        wrapped = inspect.signature(getattr(ahv, name))
        assert wrapped == inspect.signature(getattr(_ahv, name)), name


def test_wrapped_docstrings_keep_the_extension_text() -> None:
    # The wrappers append their paragraphs after the extension's last section.
    for name in ("trim", "corridor", "linearize", "simulate"):
        doc = getattr(ahv, name).__doc__
        ext = getattr(_ahv, name).__doc__
        assert doc.startswith(ext) and "UserWarning" in doc[len(ext):], name
        assert "Parameters\n----------" in ext and "Returns\n-------" in ext, name


def _entry_text(section: list[str], name: str) -> str | None:
    """The description lines of the entry that documents ``name`` (``None``: no entry)."""
    found = False
    lines: list[str] = []
    for line in section:
        if line and not line[0].isspace():
            if found:
                break
            m = _ENTRY.match(line)
            found = bool(m) and name in {n.strip().lstrip("*") for n in m.group(1).split(",")}
        elif found:
            lines.append(line)
    return "\n".join(lines) if found else None


# The unit a parameter's name ends in, and how its description writes it.
_UNITS = [("_w_m2", "[W/m²]"), ("_m_s", "[m/s]"), ("_deg", "[deg]"), ("_km", "[km]"),
          ("_pa", "[Pa]"), ("_k", "[K]"), ("_m", "[m]"), ("_s", "[s]")]


def test_unit_suffixed_parameters_state_their_unit() -> None:
    problems = []
    for qualname, fn in public_callables():
        params = sections(inspect.getdoc(fn) or "").get("Parameters", [])
        for p in inspect.signature(fn).parameters:
            unit = next((u for suffix, u in _UNITS if p.endswith(suffix)), None)
            text = _entry_text(params, p)
            if unit is not None and text is not None and unit not in text:
                problems.append(f"{qualname}: parameter {p} does not state its unit {unit}")
    assert not problems, "\n".join(problems)


def test_examples_run() -> None:
    # The ``Examples`` sections are doctests (``ahv`` imported); ``+SKIP`` marks the ones that
    # need files.
    import doctest
    import warnings

    runner = doctest.DocTestRunner(optionflags=doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE)
    parser = doctest.DocTestParser()
    ran = 0
    for qualname, fn in public_callables():
        doc = inspect.getdoc(fn) or ""
        if ">>>" not in doc:
            continue
        test = parser.get_doctest(doc, {"ahv": ahv}, qualname, None, 0)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")  # validity warnings of the example points
            runner.run(test)
        ran += 1
    assert ran >= 5
    assert runner.summarize(verbose=False).failed == 0
