"""Figures with matplotlib (``pip install ahv[plot]``): the paper's figures from the wheel's
results, each function returning a ``matplotlib.figure.Figure`` (made without pyplot, so it
renders with any backend, Agg included: ``fig.savefig("x.png")``).

- :func:`aero_curves`: coefficients against α, one curve per Mach number (Figs. 3–4).
- :func:`engine`: an engine quantity against Mach, one curve per δT (Fig. 6).
- :func:`corridor`: the flight corridor as a filled region in (V, H) (Fig. 7).
- :func:`time_history`: a simulation's histories (commands dashed).
- :func:`scatter_matrix`: every parameter against every metric of a study table.
- :func:`pareto`: two metrics of a study table with their Pareto front.

The inputs are the wheel's own results: a sweep dict or Dataset, a corridor report, a
simulation, a study table (``ahv.study.table``).
"""

from __future__ import annotations

from typing import Any, Optional, Sequence

import numpy as np

from ahv import _ahv

__all__ = ["aero_curves", "engine", "corridor", "time_history", "scatter_matrix", "pareto"]


def _figure(nrows: int = 1, ncols: int = 1, **kw: Any) -> tuple[Any, Any]:
    try:
        from matplotlib.figure import Figure
    except ImportError as e:
        raise ImportError("ahv.plot needs matplotlib: pip install ahv[plot]") from e
    fig = Figure(figsize=kw.pop("figsize", (4.0 * ncols, 3.0 * nrows)), layout="constrained")
    axes = fig.subplots(nrows, ncols, squeeze=False, **kw)
    return fig, axes


def _columns(table: Any) -> dict[str, np.ndarray]:
    """Flat columns of a sweep dict, an xarray Dataset or a DataFrame (masked cells NaN)."""
    if hasattr(table, "to_dataframe") and hasattr(table, "dims"):  # xarray.Dataset
        df = table.to_dataframe().reset_index()
        return {c: df[c].to_numpy() for c in df.columns}
    if hasattr(table, "columns") and hasattr(table, "to_numpy"):  # pandas.DataFrame
        return {c: table[c].to_numpy() for c in table.columns}
    out = {}
    for k, v in table.items():
        if isinstance(v, np.ma.MaskedArray):
            out[k] = np.ma.filled(v.astype(float), np.nan)
        else:
            out[k] = np.asarray(v)
    return out


def _curves(ax: Any, cols: dict[str, np.ndarray], x: str, y: str, by: str,
            fixed: dict[str, float]) -> None:
    keep = np.ones(len(cols[x]), dtype=bool)
    for k, v in fixed.items():
        keep &= np.asarray(cols[k], dtype=float) == v
    for level in np.unique(cols[by][keep]):
        sel = keep & (cols[by] == level)
        order = np.argsort(cols[x][sel], kind="stable")
        ax.plot(cols[x][sel][order], np.asarray(cols[y][sel], dtype=float)[order], marker="o",
                markersize=3, label=f"{by} = {level:g}")
    ax.set_xlabel(x)
    ax.set_ylabel(y)
    ax.grid(True, alpha=0.3)


def aero_curves(
    sweep: Any,
    *,
    coefficients: Sequence[str] = ("c_lift", "c_drag", "c_pitch"),
    x: str = "alpha_deg",
    by: str = "mach",
    at: Optional[dict[str, float]] = None,
) -> Any:
    """Aerodynamic coefficients against α, one curve per Mach number (Figs. 3–4).

    As the paper's Figs. 3–4, one panel per coefficient.

    Parameters
    ----------
    sweep : dict, xarray.Dataset or pandas.DataFrame
        An ``ahv.aero_sweep`` result (any of its forms).
    coefficients : sequence of str
        One panel per coefficient column (dimensionless).
    x, by : str
        The abscissa [deg] and the curve parameter.
    at : dict of str to float, optional
        The other axes' values to plot at (default: the first value of each of β, δe1, δe2,
        δr [deg] present).

    Returns
    -------
    matplotlib.figure.Figure

    Raises
    ------
    ImportError
        Without matplotlib (``pip install ahv[plot]``).
    """
    cols = _columns(sweep)
    fixed = dict(at or {})
    for a in ("beta_deg", "de1_deg", "de2_deg", "dr_deg", "altitude_km"):
        if a in cols and a not in fixed and a not in (x, by):
            fixed[a] = float(np.asarray(cols[a], dtype=float)[0])
    fig, axes = _figure(1, len(coefficients))
    for ax, c in zip(axes[0], coefficients):
        _curves(ax, cols, x, c, by, fixed)
    axes[0][0].legend(fontsize="small")
    return fig


def engine(
    sweep: Any,
    *,
    quantity: str = "c_thrust_c",
    x: str = "mach",
    by: str = "phi",
    at: Optional[dict[str, float]] = None,
) -> Any:
    """An engine quantity against Mach, one curve per δT (Fig. 6).

    As the paper's Fig. 6; rows whose status is not ``ok`` have no value and leave gaps.

    Parameters
    ----------
    sweep : dict, xarray.Dataset or pandas.DataFrame
        An ``ahv.engine_sweep`` result.
    quantity : str
        The column plotted (``c_thrust_c`` [-], ``thrust_n`` [N], ``isp_s`` [s], ...).
    x, by : str
        The abscissa and the curve parameter.
    at : dict of str to float, optional
        The other axes' values (default: the first α [deg], β [deg] and altitude [km]).

    Returns
    -------
    matplotlib.figure.Figure

    Raises
    ------
    ImportError
        Without matplotlib (``pip install ahv[plot]``).
    """
    cols = _columns(sweep)
    fixed = dict(at or {})
    for a in ("alpha_deg", "beta_deg", "altitude_km", "mach", "phi"):
        if a in cols and a not in fixed and a not in (x, by):
            fixed[a] = float(np.asarray(cols[a], dtype=float)[0])
    fig, axes = _figure()
    _curves(axes[0][0], cols, x, quantity, by, fixed)
    axes[0][0].legend(fontsize="small")
    return fig


def corridor(report: dict[str, Any]) -> Any:
    """The flight corridor (Eqs. 44–50) as a filled region in speed and altitude (Fig. 7).

    As the paper's Fig. 7, speed [m/s] against altitude [km]: the grid cells inside
    filled, the others empty.

    Parameters
    ----------
    report : dict
        An ``ahv.corridor`` result (its ``rows``: ``speed_m_s``, ``altitude_km``, ``inside``).

    Returns
    -------
    matplotlib.figure.Figure

    Raises
    ------
    ImportError
        Without matplotlib (``pip install ahv[plot]``).
    """
    rows = report["rows"]
    v = np.array([r["speed_m_s"] for r in rows], dtype=float)
    h = np.array([r["altitude_km"] for r in rows], dtype=float)
    inside = np.array([bool(r["inside"]) for r in rows])
    vs, hs = np.unique(v), np.unique(h)
    grid = np.zeros((len(hs), len(vs)))
    for vi, hi, ok in zip(np.searchsorted(vs, v), np.searchsorted(hs, h), inside):
        grid[hi, vi] = 1.0 if ok else 0.0
    fig, axes = _figure()
    ax = axes[0][0]
    if len(vs) > 1 and len(hs) > 1:
        ax.contourf(vs, hs, grid, levels=[0.5, 1.5], colors=["tab:blue"], alpha=0.5)
        ax.contour(vs, hs, grid, levels=[0.5], colors=["tab:blue"])
    ax.scatter(v[inside], h[inside], s=4, color="tab:blue", label="inside")
    ax.scatter(v[~inside], h[~inside], s=4, color="0.6", label="outside")
    ax.set_xlabel("speed_m_s")
    ax.set_ylabel("altitude_km")
    ax.set_title(f"corridor: {int(inside.sum())} of {len(inside)} grid points inside")
    ax.legend(fontsize="small")
    return fig


def time_history(
    sim: Any,
    *,
    fields: Sequence[str] = ("altitude_m", "speed_m_s", "alpha_deg", "q_deg_s", "de1_deg", "phi"),
) -> Any:
    """A simulation's time histories, one panel per field.

    A commanded step's command (``altitude_cmd_m``, ``speed_cmd_m_s``) is dashed on its
    panel.

    Parameters
    ----------
    sim : ahv.lti.Simulation or dict
        An ``ahv.simulate`` result.
    fields : sequence of str
        Logged fields (units in the names).

    Returns
    -------
    matplotlib.figure.Figure

    Raises
    ------
    ImportError
        Without matplotlib (``pip install ahv[plot]``).
    """
    from ahv.lti import Simulation

    s = sim if isinstance(sim, Simulation) else Simulation(sim)
    fig, axes = _figure(len(fields), 1, sharex=True, figsize=(6.0, 1.8 * len(fields)))
    command = {"altitude_m": "altitude_cmd_m", "speed_m_s": "speed_cmd_m_s"}
    for ax, f in zip(axes[:, 0], fields):
        ax.plot(s.t, s.arrays[f], label=f)
        c = command.get(f)
        if c in s.arrays:
            ax.plot(s.t, s.arrays[c], "--", label=c)
            ax.legend(fontsize="small")
        ax.set_ylabel(f)
        ax.grid(True, alpha=0.3)
    axes[-1][0].set_xlabel("t_s")
    fig.suptitle(f"status {s.get('status')}")
    return fig


def scatter_matrix(table: Any, parameters: Sequence[str], metrics: Sequence[str]) -> Any:
    """Every metric of a study table against every parameter.

    One panel per metric (row) and parameter (column), one marker per design that ran, as
    ``ahv study``'s ``scatter_matrix.svg``.

    Parameters
    ----------
    table : pandas.DataFrame or dict
        A study table (``ahv.study.table(out)``).
    parameters, metrics : sequence of str
        Parameter paths and metric columns.

    Returns
    -------
    matplotlib.figure.Figure

    Raises
    ------
    ImportError
        Without matplotlib (``pip install ahv[plot]``).
    """
    cols = _columns(table)
    ok = np.array([str(s) == "ok" for s in cols["status"]]) if "status" in cols else None
    fig, axes = _figure(len(metrics), len(parameters))
    for i, m in enumerate(metrics):
        for j, p in enumerate(parameters):
            ax = axes[i][j]
            x = np.asarray(cols[p], dtype=float)
            y = np.asarray(cols[m], dtype=float)
            sel = np.isfinite(x) & np.isfinite(y) & (ok if ok is not None else True)
            ax.scatter(x[sel], y[sel], s=8)
            if i == len(metrics) - 1:
                ax.set_xlabel(p)
            if j == 0:
                ax.set_ylabel(m)
            ax.grid(True, alpha=0.3)
    return fig


def pareto(table: Any, x: str, y: str, *, senses: tuple[str, str] = ("maximize", "maximize")) -> Any:
    """Two metrics of a study table with their Pareto front.

    Every design a marker, the non-dominated designs (the library's ``pareto_front``, as
    ``ahv study``'s Pareto plots) joined by a line.

    Parameters
    ----------
    table : pandas.DataFrame or dict
        A study table.
    x, y : str
        Metric columns.
    senses : (str, str)
        ``"maximize"`` or ``"minimize"`` for each.

    Returns
    -------
    matplotlib.figure.Figure

    Raises
    ------
    ImportError
        Without matplotlib (``pip install ahv[plot]``).
    """
    cols = _columns(table)
    px = np.asarray(cols[x], dtype=float)
    py = np.asarray(cols[y], dtype=float)
    front = _ahv._pareto_front(list(zip(px.tolist(), py.tolist())), tuple(senses))
    fig, axes = _figure()
    ax = axes[0][0]
    ax.scatter(px, py, s=10, color="0.5", label="designs")
    ax.plot(px[front], py[front], "-o", color="tab:red", markersize=4, label="Pareto front")
    ax.set_xlabel(f"{x} ({senses[0]})")
    ax.set_ylabel(f"{y} ({senses[1]})")
    ax.legend(fontsize="small")
    ax.grid(True, alpha=0.3)
    return fig
