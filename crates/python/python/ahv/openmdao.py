"""OpenMDAO: a design study as an ``ExplicitComponent``.

``DesignComponent(study=PATH)`` has one input per study parameter, named by its configuration
path with ``:`` for ``.`` (``vehicle:wing:span_m``, its default the base configuration's value),
and one output per numeric metric column of ``ahv study`` (``max_l_over_d``, ``alpha_deg_1``,
...; by default those that have a value at the base design, or the ``metrics`` option). Its
outputs at the base design equal that design's row of ``ahv study``: ``compute`` runs the same
pipeline call (``ahv._ahv._study_evaluate``). Partials come from the study's central
differences (``ahv study sensitivity``) with the step ``step`` (a fraction of each parameter's
range); they are declared dense.

Statuses. A design whose trim ends at a limit (``limit_throttle``, ``limit_alpha``,
``limit_elevator``) is a design that ran: its trim root (``alpha_deg_k``, ``de_deg_k``,
``phi_k``), geometry, L/D, derivatives and corridor metrics are output as usual, and only the
engine metrics at that cruise point (``isp_s_k``, ``fuel_flow_kg_s_k``) have no value, as in
``designs.csv``. ``compute`` raises ``openmdao.api.AnalysisError`` (which OpenMDAO's drivers
treat as a failed evaluation and step back from) only when one of the component's own
``metrics`` has no value at the design, or the design failed; the message names the metric and
every status word of the design (``trim_status_1 = limit_throttle``, ...). That is the decision
for a status here: OpenMDAO outputs are numbers, so a metric without a value cannot be output,
and NaN is never one; choose metrics that exist across the design space (the trim root rather
than the engine's Isp) or constrain the trim through them to keep a driver away from the limits.

Needs the ``openmdao`` package (``pip install openmdao``).
"""

from __future__ import annotations

import json
import os
from typing import Any

import openmdao.api as om

from ahv import _ahv

__all__ = ["DesignComponent", "input_name"]


def input_name(path: str) -> str:
    """The OpenMDAO name of a configuration path.

    Parameters
    ----------
    path : str
        A configuration path (``vehicle.wing.span_m``).

    Returns
    -------
    str
        The path with ``:`` for ``.`` (``vehicle:wing:span_m``).
    """
    return path.replace(".", ":")


class DesignComponent(om.ExplicitComponent):  # type: ignore[misc]
    """The study's parameters in, its numeric metrics out, partials by central differences.

    Parameters
    ----------
    study : str or os.PathLike
        The study file (TOML).
    metrics : list of str, optional
        The metric columns to output (default: the numeric ones with a value at the base
        design).
    step : float, default 0.05
        The central-difference step, a fraction of each parameter's range [1].

    Raises
    ------
    ahv.InputError
        In ``setup``, for a bad study file or ``metrics`` that are not numeric metric
        columns.
    openmdao.api.AnalysisError
        In ``compute`` / ``compute_partials``, when the design failed or one of the
        ``metrics`` (or a derivative) has no value there.
    """

    def initialize(self) -> None:
        self.options.declare("study", types=(str, os.PathLike), desc="study file (TOML)")
        self.options.declare(
            "metrics", default=None, allow_none=True, desc="metric columns to output"
        )
        self.options.declare(
            "step", default=0.05, desc="central-difference step, fraction of each range"
        )

    def setup(self) -> None:
        plan, _ = _ahv._study_plan(os.fspath(self.options["study"]))
        self._plan = plan
        parsed = json.loads(plan)
        self._paths = [p["path"] for p in parsed["parameters"]]
        base = _ahv._study_base_values(plan)
        self._base = base
        first = json.loads(_ahv._study_evaluate(plan, base))
        if self.options["metrics"] is None:
            self._metrics = [m for m, v in first["numbers"].items() if v is not None]
        else:
            self._metrics = list(self.options["metrics"])
            unknown = [m for m in self._metrics if m not in first["numbers"]]
            if unknown:
                raise _ahv.InputError(
                    f"metrics {unknown}: not numeric metric columns "
                    f"({', '.join(first['numbers'])})"
                )
        self._cache: dict[tuple[float, ...], dict[str, Any]] = {tuple(base): first}
        for path, v in zip(self._paths, base):
            self.add_input(input_name(path), val=v)
        for m in self._metrics:
            self.add_output(m, val=first["numbers"].get(m) or 0.0)
        self.declare_partials(of="*", wrt="*")

    def _values(self, inputs: Any) -> list[float]:
        return [float(inputs[input_name(p)][0]) for p in self._paths]

    def _evaluate(self, values: list[float]) -> dict[str, Any]:
        key = tuple(values)
        if key not in self._cache:
            self._cache = {key: json.loads(_ahv._study_evaluate(self._plan, values))}
        return self._cache[key]

    def compute(self, inputs: Any, outputs: Any) -> None:
        values = self._values(inputs)
        r = self._evaluate(values)
        if r["status"] != "ok":
            raise om.AnalysisError(f"design {values}: {r['status']}: {r['error']}")
        for m in self._metrics:
            v = r["numbers"][m]
            if v is None:
                words = ", ".join(f"{k} = {w}" for k, w in r["words"].items())
                raise om.AnalysisError(f"design {values}: {m} has no value ({words})")
            outputs[m] = v

    def compute_partials(self, inputs: Any, partials: Any) -> None:
        values = self._values(inputs)
        sens = json.loads(
            _ahv._study_sensitivities(
                self._plan, values, self._metrics, [float(self.options["step"])]
            )
        )
        for s in sens:
            d = s["derivative"]
            if d is None:
                raise om.AnalysisError(
                    f"design {values}: d{s['metric']}/d{s['parameter']} has no value"
                )
            partials[s["metric"], input_name(s["parameter"])] = d
