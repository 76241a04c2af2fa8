"""Labelled results: the sweeps and databases as ``xarray.Dataset`` and ``pandas.DataFrame``.

``ahv.aero_sweep`` and ``ahv.engine_sweep`` return a dict of flat columns (the CSV columns of
``ahv aero sweep`` / ``ahv engine sweep``; ``ahv.fit`` takes them as they are). With
``as_dataset=True`` they return an ``xarray.Dataset`` instead (needs ``pip install ahv[xarray]``),
and :func:`to_dataset` / :func:`to_pandas` convert any such table:

- dimensions named after the axes (``mach``, ``alpha_deg``, ``beta_deg``, ``de1_deg``,
  ``de2_deg``, ``dr_deg`` for the aerodynamics, ``altitude_km`` first with ``viscous=True``;
  ``mach``, ``alpha_deg``, ``beta_deg``, ``altitude_km``, ``phi`` for the engine), coordinates in
  the interface units (degrees, km, SI) with a ``units`` attribute;
- every other column a variable over those dimensions with its ``units`` (from the name's unit
  suffix; coefficients ``1``); a value a status leaves undefined (a masked cell of the dict, an
  empty CSV cell) is NaN, xarray's missing value, always beside its reason;
- the status columns (``status``, ``mode``) string variables (``""`` where the dict has
  ``None``);
- provenance as attributes: ``ahv_version``, ``source`` (the function), ``axes`` and, given
  through :func:`to_dataset`'s ``vehicle``, the vehicle's configuration (``vehicle_toml``: every
  parameter value, so a table can be traced to its vehicle).

Without xarray (or pandas) the dict forms work unchanged; the conversions raise an
``ImportError`` naming the extra to install.
"""

from __future__ import annotations

from typing import Any, Optional, Sequence

import numpy as np

from ahv import _ahv

__all__ = ["to_dataset", "to_pandas", "AERO_AXES", "ENGINE_AXES", "units_of"]

#: The axes of an aero sweep, outermost first (``altitude_km`` before them for a viscous one).
AERO_AXES = ("mach", "alpha_deg", "beta_deg", "de1_deg", "de2_deg", "dr_deg")
#: The axes of an engine sweep, outermost first.
ENGINE_AXES = ("mach", "alpha_deg", "beta_deg", "altitude_km", "phi")

_WORDS = ("status", "mode")
_SUFFIX_UNITS = [
    ("_deg_s", "deg/s"), ("_deg", "deg"), ("_m_s", "m/s"), ("_kg_s", "kg/s"), ("_w_m2", "W/m^2"),
    ("_m2", "m^2"), ("_pa", "Pa"), ("_km", "km"), ("_kg", "kg"), ("_n", "N"), ("_s", "s"),
    ("_m", "m"), ("_k", "K"),
]


def units_of(name: str) -> str:
    """The unit of a column from its name's suffix.

    Parameters
    ----------
    name : str
        A column name (``alpha_deg``, ``thrust_n``, ``isp_s``, ...).

    Returns
    -------
    str
        The unit (``alpha_deg`` → ``deg``, ``thrust_n`` → ``N``, ``isp_s`` → ``s``,
        ``heat_flux_w_m2`` → ``W/m^2``); ``1`` for the dimensionless (``mach``, ``phi``,
        coefficients, counts).

    Examples
    --------
    >>> ahv.labelled.units_of("alpha_deg")
    'deg'
    """
    for suffix, unit in _SUFFIX_UNITS:
        if name.endswith(suffix):
            return unit
    return "1"


def _axes_of(table: dict[str, Any]) -> tuple[str, ...]:
    if "c_thrust_c" in table and "phi" in table:
        return ENGINE_AXES
    if "altitude_km" in table:
        return ("altitude_km",) + AERO_AXES
    return AERO_AXES


def _grid(table: dict[str, Any], axes: Sequence[str]) -> tuple[list[np.ndarray], tuple[int, ...]]:
    """The coordinates of a tensor grid whose rows nest ``axes`` (first outermost)."""
    n = len(np.asarray(table[axes[0]]))
    coords: list[np.ndarray] = []
    stride = n
    for a in axes:
        col = np.asarray(table[a], dtype=float)
        if len(col) != n:
            raise _ahv.InputError(f"column {a!r}: {len(col)} rows, {axes[0]!r} has {n}")
        # The values of this axis: distinct in row order.
        _, first = np.unique(col, return_index=True)
        values = col[np.sort(first)]
        if len(values) == 0 or stride % len(values):
            raise _ahv.InputError(f"axis {a!r}: the rows are not a tensor grid of {list(axes)}")
        stride //= len(values)
        coords.append(values)
    shape = tuple(len(c) for c in coords)
    # Check: row k has the axis values of its index in C order.
    idx = np.indices(shape).reshape(len(axes), -1)
    for a, c, i in zip(axes, coords, idx):
        if not np.array_equal(np.asarray(table[a], dtype=float), c[i]):
            raise _ahv.InputError(f"axis {a!r}: the rows are not a tensor grid of {list(axes)} "
                                  "(nested, first axis outermost)")
    return coords, shape


def _values(v: Any) -> np.ndarray:
    if isinstance(v, np.ma.MaskedArray):
        return np.ma.filled(v.astype(float), np.nan)
    return np.asarray(v)


def _words(v: Any) -> np.ndarray:
    return np.array(["" if w is None else str(w) for w in v], dtype=str)


def _vehicle_toml(vehicle: Any) -> Optional[str]:
    if vehicle is None:
        return str(_ahv.Vehicle.default().to_toml())
    if isinstance(vehicle, _ahv.Vehicle):
        return str(vehicle.to_toml())
    try:
        import os

        text = os.fspath(vehicle)
        if "\n" in text or "[" in text:
            return str(_ahv.Vehicle.from_toml_str(text).to_toml())
        return str(_ahv.Vehicle.from_toml(text).to_toml())
    except (TypeError, _ahv.AhvError):
        return None


def to_dataset(
    table: dict[str, Any],
    *,
    axes: Optional[Sequence[str]] = None,
    source: str = "",
    vehicle: Any = "unknown",
) -> Any:
    """A table of flat columns as an ``xarray.Dataset``.

    The table: an ``aero_sweep``/``engine_sweep`` result, or any dict of columns over a
    tensor grid.

    Parameters
    ----------
    table : dict of str to array-like
        The columns; the axis columns must nest (first axis outermost) as the sweeps' rows do.
    axes : sequence of str, optional
        The axis columns, outermost first (default: those of an engine sweep when the table has
        ``c_thrust_c`` and ``phi``, else those of an aero sweep, with ``altitude_km`` first
        when present).
    source : str
        The function that made the table (attribute ``source``).
    vehicle : ahv.Vehicle, str, os.PathLike or None
        The vehicle the table was computed for (``None``: the default vehicle); its
        configuration becomes the attribute ``vehicle_toml``. The default ``"unknown"`` records
        nothing.

    Returns
    -------
    xarray.Dataset

    Raises
    ------
    ImportError
        Without xarray (``pip install ahv[xarray]``).
    ahv.InputError
        When the axis columns are not a tensor grid.
    """
    try:
        import xarray as xr
    except ImportError as e:
        raise ImportError("ahv.labelled.to_dataset needs xarray: pip install ahv[xarray]") from e
    axes = tuple(axes) if axes is not None else _axes_of(table)
    coords, shape = _grid(table, axes)
    data = {}
    for name, col in table.items():
        if name in axes:
            continue
        if name in _WORDS:
            arr = _words(col)
            attrs = {"units": "1", "description": "status word (empty where none)"}
        else:
            arr = _values(col)
            attrs = {"units": units_of(name)}
        data[name] = (axes, arr.reshape(shape), attrs)
    attrs: dict[str, Any] = {"ahv_version": _ahv.__version__, "axes": ",".join(axes)}
    if source:
        attrs["source"] = source
    if vehicle != "unknown":
        toml = _vehicle_toml(vehicle)
        if toml is not None:
            attrs["vehicle_toml"] = toml
    return xr.Dataset(
        data,
        coords={a: (a, c, {"units": units_of(a)}) for a, c in zip(axes, coords)},
        attrs=attrs,
    )


def to_pandas(table: dict[str, Any]) -> Any:
    """A table of flat columns (a sweep's dict, a study's rows) as a ``pandas.DataFrame``.

    Parameters
    ----------
    table : dict of str to array-like
        The columns (numpy arrays, masked arrays or lists; ``status`` and ``mode`` words).

    Returns
    -------
    pandas.DataFrame
        One row per table row, the columns under their names (units in the names); masked
        cells are missing (NaN for numbers, ``None`` for words).

    Raises
    ------
    ImportError
        Without pandas (``pip install ahv[pandas]``).
    """
    try:
        import pandas as pd
    except ImportError as e:
        raise ImportError("ahv.labelled.to_pandas needs pandas: pip install ahv[pandas]") from e
    cols = {}
    for name, col in table.items():
        cols[name] = list(col) if name in _WORDS else _values(col)
    return pd.DataFrame(cols)
