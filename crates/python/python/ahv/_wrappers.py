"""The public forms of six extension functions: ``linearize`` and ``simulate`` return the
numpy-bearing :class:`ahv.lti.Linearization` / :class:`ahv.lti.Simulation` (``dict``
subclasses: every key of the CLI's JSON stays), the sweeps take ``as_dataset=True`` for an
``xarray.Dataset`` (:mod:`ahv.labelled`), and ``trim``, ``corridor``, ``linearize`` and
``simulate`` raise a :class:`UserWarning` for each of their ``warnings`` (where the point, the
corridor or the run leaves the model's validity box: the model extrapolates there; the
report's ``warnings`` list keeps them too). The signatures and the rest of the documentation
are the extension's (``help(ahv.simulate)``)."""

from __future__ import annotations

import functools
import warnings
from typing import Any

from ahv import _ahv
from ahv.labelled import to_dataset
from ahv.lti import Linearization, Simulation

__all__ = ["aero_sweep", "engine_sweep", "linearize", "simulate", "trim", "corridor"]

_VALIDITY_DOC = (
    "\n\nWarns: a ``UserWarning`` for each entry of ``warnings`` (the quantities that leave "
    "the model's validity box, named with their value and the range: the model extrapolates "
    "there); the list stays in the result. Silence with ``warnings.simplefilter('ignore', "
    "UserWarning)``."
)


def _warn(report: dict[str, Any]) -> dict[str, Any]:
    for w in report.get("warnings") or ():
        warnings.warn(w, UserWarning, stacklevel=3)
    return report


@functools.wraps(_ahv.trim)
def trim(*args: Any, **kwargs: Any) -> Any:
    return _warn(_ahv.trim(*args, **kwargs))


trim.__doc__ = (_ahv.trim.__doc__ or "") + _VALIDITY_DOC


@functools.wraps(_ahv.corridor)
def corridor(*args: Any, **kwargs: Any) -> Any:
    return _warn(_ahv.corridor(*args, **kwargs))


corridor.__doc__ = (_ahv.corridor.__doc__ or "") + _VALIDITY_DOC


@functools.wraps(_ahv.linearize)
def linearize(*args: Any, **kwargs: Any) -> Linearization:
    r = _ahv.linearize(*args, **kwargs)
    _warn(r.get("trim") or {})
    return Linearization(r)


linearize.__doc__ = (
    (_ahv.linearize.__doc__ or "")
    + "\n\nReturns an :class:`ahv.lti.Linearization`: the dict above with ``A``, ``B``, ``C``, "
    "``D`` (numpy, SI/rad), complex ``eigenvalues`` [1/s], ``states``, ``inputs``, "
    "``outputs``, ``units`` and ``to_control()`` / ``to_scipy()``."
    + _VALIDITY_DOC
)


@functools.wraps(_ahv.simulate)
def simulate(*args: Any, **kwargs: Any) -> Simulation:
    return Simulation(_warn(_ahv.simulate(*args, **kwargs)))


simulate.__doc__ = (
    (_ahv.simulate.__doc__ or "")
    + "\n\nReturns an :class:`ahv.lti.Simulation`: the dict above with ``t`` [s] and "
    "``arrays`` (one numpy array per logged field), ``to_dataset()`` (xarray) and "
    "``to_pandas()``."
    + _VALIDITY_DOC
)


def _sweep(fn: Any, name: str) -> Any:
    @functools.wraps(fn)
    def sweep(*args: Any, as_dataset: bool = False, **kwargs: Any) -> Any:
        table = fn(*args, **kwargs)
        if not as_dataset:
            return table
        vehicle = args[0] if args else kwargs.get("vehicle")
        return to_dataset(table, source=f"ahv.{name}", vehicle=vehicle)

    sweep.__doc__ = (fn.__doc__ or "") + (
        "\n\n``as_dataset=True`` returns an ``xarray.Dataset`` instead of the dict (dimensions "
        "named after the axes, ``units`` attributes, statuses as string variables, the "
        "vehicle's configuration as the attribute ``vehicle_toml``; needs ``pip install "
        "ahv[xarray]``; see :mod:`ahv.labelled`)."
    )
    return sweep


aero_sweep = _sweep(_ahv.aero_sweep, "aero_sweep")
engine_sweep = _sweep(_ahv.engine_sweep, "engine_sweep")
