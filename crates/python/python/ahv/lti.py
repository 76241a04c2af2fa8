"""Dynamics in numpy: the linearization as a state-space model and a simulation as arrays.

``ahv.linearize`` and ``ahv.simulate`` return these types. Both are ``dict`` subclasses that keep
every key of ``ahv linearize --json`` / ``ahv simulate --json`` (so ``json.dumps`` of the result
is still the CLI's document, and code written for the dicts keeps working) and add numpy views:

- :class:`Linearization`: ``A``, ``B``, ``C``, ``D`` (numpy float64), ``eigenvalues`` (complex),
  ``states``, ``inputs``, ``outputs`` and their ``units``, ``to_control()`` (a
  ``control.StateSpace``, with python-control installed) and ``to_scipy()`` (a
  ``scipy.signal.StateSpace``).
- :class:`Simulation`: ``t`` and one numpy array per logged field (``arrays``), ``to_dataset()``
  (an ``xarray.Dataset`` over ``t_s``), ``to_pandas()``.

The state-space model is in SI units and radians (the convention of ``scipy.signal`` and
python-control; the rest of the interface is in degrees): x = (V [m/s], μ [rad], χ [rad],
R [m], λ [rad], φ_lat [rad], p, q, r [rad/s], φ, θ, ψ [rad]), u = (δe1, δe2, δr [rad], δT [-]),
both deviations from the trim. The outputs are the twelve states (C = I) and two more rows:
the altitude H = R − R_E [m] (the same row as R) and the angle of attack α [rad], whose
linearization about a wings-level trim (β = φ = 0, ψ = χ) is α ≈ θ − μ (α is even in the
lateral deviations, so they enter at second order only); D = 0.
"""

from __future__ import annotations

from typing import Any

import numpy as np

__all__ = ["Linearization", "Simulation", "STATE_UNITS", "INPUT_UNITS"]

#: Units of the twelve states of :class:`Linearization` (rows and columns of ``A``).
STATE_UNITS = {
    "v_m_s": "m/s",
    "mu_rad": "rad",
    "chi_rad": "rad",
    "radius_m": "m",
    "longitude_rad": "rad",
    "latitude_rad": "rad",
    "p_rad_s": "rad/s",
    "q_rad_s": "rad/s",
    "r_rad_s": "rad/s",
    "phi_rad": "rad",
    "theta_rad": "rad",
    "psi_rad": "rad",
}
#: Units of the four inputs (columns of ``B``).
INPUT_UNITS = {"de1_rad": "rad", "de2_rad": "rad", "dr_rad": "rad", "phi": "1"}
_EXTRA_OUTPUTS = {"altitude_m": "m", "alpha_rad": "rad"}


class Linearization(dict):  # type: ignore[type-arg]
    """The linear model δẋ = A δx + B δu, δy = C δx + D δu about a level trim.

    A ``dict`` with the keys of ``ahv linearize --json`` (``states``, ``inputs``, ``a``, ``b``,
    ``eigenvalues`` as ``[re, im]`` pairs, ``modes``, ``trim``) and these attributes.

    Parameters
    ----------
    report : dict
        The report of ``ahv linearize --json`` (the extension's ``linearize`` result).

    Attributes
    ----------
    A : numpy.ndarray, shape (12, 12)
        State matrix [SI/rad per SI/rad; 1/s on the diagonal].
    B : numpy.ndarray, shape (12, 4)
        Input matrix.
    C : numpy.ndarray, shape (14, 12)
        Output matrix: the twelve states, then ``altitude_m`` and ``alpha_rad``.
    D : numpy.ndarray, shape (14, 4)
        Feedthrough (zero).
    eigenvalues : numpy.ndarray of complex, shape (12,)
        Eigenvalues of ``A`` [1/s], sorted by real part descending.
    states, inputs, outputs : list of str
        Names (units in the names: ``v_m_s``, ``mu_rad``, ...).
    units : dict of str to str
        The unit of every state, input and output name.
    """

    def __init__(self, report: dict[str, Any]) -> None:
        super().__init__(report)
        self.states: list[str] = list(report["states"])
        self.inputs: list[str] = list(report["inputs"])
        self.outputs: list[str] = self.states + list(_EXTRA_OUTPUTS)
        self.A = np.array(report["a"], dtype=float)
        self.B = np.array(report["b"], dtype=float)
        n, m = len(self.states), len(self.inputs)
        c = np.zeros((len(self.outputs), n))
        c[:n, :n] = np.eye(n)
        c[n, self.states.index("radius_m")] = 1.0
        c[n + 1, self.states.index("theta_rad")] = 1.0
        c[n + 1, self.states.index("mu_rad")] = -1.0
        self.C = c
        self.D = np.zeros((len(self.outputs), m))
        self.eigenvalues = np.array([complex(re, im) for re, im in report["eigenvalues"]])
        self.units = {**STATE_UNITS, **INPUT_UNITS, **_EXTRA_OUTPUTS}

    def to_control(self) -> Any:
        """The model as a ``control.StateSpace`` (python-control, ``pip install ahv[control]``).

        Returns
        -------
        control.StateSpace
            ``A``, ``B``, ``C``, ``D`` (SI units and radians, continuous time) with the
            state, input and output names (``v_m_s``, ``de1_rad``, ``altitude_m``, ...).

        Raises
        ------
        ImportError
            Without python-control, naming the extra to install.
        """
        try:
            import control
        except ImportError as e:  # pragma: no cover - exercised by monkeypatching in tests
            raise ImportError(
                "Linearization.to_control needs python-control: pip install ahv[control]"
            ) from e
        return control.ss(
            self.A, self.B, self.C, self.D,
            states=self.states, inputs=self.inputs, outputs=self.outputs,
        )

    def to_scipy(self) -> Any:
        """The model as a ``scipy.signal.StateSpace`` (continuous time).

        Returns
        -------
        scipy.signal.StateSpace
            ``A``, ``B``, ``C``, ``D`` in SI units and radians (the names in ``states``,
            ``inputs``, ``outputs``).
        """
        from scipy import signal

        return signal.StateSpace(self.A, self.B, self.C, self.D)


#: Units of the logged fields of a simulation (the MCAP ``ahv.State`` fields).
def _unit(name: str) -> str:
    for suffix, unit in [
        ("_deg_s", "deg/s"), ("_deg", "deg"), ("_m_s", "m/s"), ("_kg_s", "kg/s"),
        ("_w_m2", "W/m^2"), ("_pa", "Pa"), ("_kg", "kg"), ("_n", "N"), ("_m", "m"), ("_s", "s"),
    ]:
        if name.endswith(suffix):
            return unit
    return "1"


class Simulation(dict):  # type: ignore[type-arg]
    """A simulation: the summary of ``ahv simulate --json`` (``status``, ``t_end_s``,
    ``tracking``, ...; ``history`` one dict per logged sample) with numpy arrays.

    Parameters
    ----------
    summary : dict
        The summary of ``ahv simulate --json`` with ``history`` (the extension's
        ``simulate`` result).

    Attributes
    ----------
    t : numpy.ndarray
        Sample times [s].
    arrays : dict of str to numpy.ndarray
        One array per logged field (``speed_m_s``, ``altitude_m``, ``alpha_deg``, ``mach``,
        ``de1_deg``, ``phi``, ...; the unit in the name), and the command fields
        (``altitude_cmd_m``, ...) of a commanded step.
    """

    def __init__(self, summary: dict[str, Any]) -> None:
        super().__init__(summary)
        hist = summary.get("history", [])
        keys = list(hist[0]) if hist else []
        self.arrays: dict[str, np.ndarray] = {
            k: np.array([h[k] for h in hist], dtype=float) for k in keys
        }
        if summary.get("commands"):
            cmds = summary["commands"]
            for k in cmds[0]:
                if k != "t_s":
                    self.arrays[k] = np.array([c[k] for c in cmds], dtype=float)
        self.t = self.arrays.get("t_s", np.empty(0))

    def __getattr__(self, name: str) -> np.ndarray:
        try:
            return self.__dict__["arrays"][name]
        except KeyError:
            raise AttributeError(name) from None

    def to_dataset(self) -> Any:
        """The time histories as an ``xarray.Dataset`` over ``t_s``.

        Returns
        -------
        xarray.Dataset
            One variable per logged field with its ``units`` attribute (from the name's
            suffix), the coordinate ``t_s`` [s]; the summary's scalars as attributes.

        Raises
        ------
        ImportError
            Without xarray (``pip install ahv[xarray]``).
        """
        try:
            import xarray as xr
        except ImportError as e:
            raise ImportError("Simulation.to_dataset needs xarray: pip install ahv[xarray]") from e
        data = {
            k: ("t_s", v, {"units": _unit(k)}) for k, v in self.arrays.items() if k != "t_s"
        }
        attrs = {k: v for k, v in self.items() if isinstance(v, (str, int, float))}
        if self.get("detail") is not None:
            attrs["detail"] = self["detail"]
        return xr.Dataset(data, coords={"t_s": ("t_s", self.t, {"units": "s"})}, attrs=attrs)

    def to_pandas(self) -> Any:
        """The time histories as a ``pandas.DataFrame`` indexed by ``t_s``.

        Returns
        -------
        pandas.DataFrame
            One column per logged field (units in the names), the index ``t_s`` [s].

        Raises
        ------
        ImportError
            Without pandas (``pip install ahv[pandas]``).
        """
        try:
            import pandas as pd
        except ImportError as e:
            raise ImportError("Simulation.to_pandas needs pandas: pip install ahv[pandas]") from e
        return pd.DataFrame({k: v for k, v in self.arrays.items() if k != "t_s"},
                            index=pd.Index(self.t, name="t_s"))
