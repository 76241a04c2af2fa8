"""Type stubs for the ahv._ahv extension module (checked with mypy.stubtest)."""

# All imports live here (one block for every area's section below).
import os
from collections.abc import Callable
from os import PathLike
from typing import Any, Mapping, Optional, Sequence, final

import numpy as np
import numpy.typing as npt

__version__: str
DEFAULTS: dict[str, Any]
# pyo3 lists every registered name in the module's `__all__`, and stubtest compares that list
# with this one: each area's section below extends it with the names it defines.
__all__ = ["AhvError", "ConfigError", "InputError", "DEFAULTS", "__version__"]

class AhvError(Exception): ...
class ConfigError(AhvError): ...
class InputError(AhvError): ...

# --- gas ---
__all__ += [
    "oblique_shock",
    "oblique_theta_max_deg",
    "normal_shock",
    "isentropic_ratios",
    "mach_from_area_ratio",
    "prandtl_meyer_nu_deg",
    "prandtl_meyer_mach",
    "prandtl_meyer_expand",
    "taylor_maccoll",
    "cone_table_cp",
    "rayleigh_heat_addition",
    "rayleigh_ratios",
    "pressure_methods",
    "pressure_coefficient",
    "gas_cases",
]

def oblique_shock(mach: float, theta_deg: float, gamma: float = 1.4) -> dict[str, Any]: ...
def oblique_theta_max_deg(mach: float, gamma: float = 1.4) -> tuple[float, float]: ...
def normal_shock(mach: float, gamma: float = 1.4) -> dict[str, float]: ...
def isentropic_ratios(mach: float, gamma: float = 1.4) -> dict[str, Optional[float]]: ...
def mach_from_area_ratio(area_ratio: float, gamma: float = 1.4, branch: str = "supersonic") -> float: ...
def prandtl_meyer_nu_deg(mach: float, gamma: float = 1.4) -> float: ...
def prandtl_meyer_mach(nu_deg: float, gamma: float = 1.4) -> Optional[float]: ...
def prandtl_meyer_expand(mach: float, turn_deg: float, gamma: float = 1.4) -> dict[str, Any]: ...
def taylor_maccoll(mach: float, cone_deg: float, gamma: float = 1.4) -> dict[str, Any]: ...
def cone_table_cp(mach: float, cone_deg: Sequence[float], gamma: float = 1.4) -> list[Optional[float]]: ...
def rayleigh_heat_addition(mach: float, tt2_over_tt1: float, gamma: float = 1.4) -> dict[str, Any]: ...
def rayleigh_ratios(mach: float, gamma: float = 1.4) -> dict[str, float]: ...
def pressure_methods() -> list[str]: ...
def pressure_coefficient(method: str, mach: float, delta_deg: float, gamma: float = 1.4) -> dict[str, Any]: ...
def gas_cases() -> list[dict[str, Any]]: ...

# --- thermo (thermally perfect species, H2-air equilibrium) ---
__all__ += ["thermo_species", "thermo_mixture", "equilibrium_tp", "h2_air_flame", "rayleigh_h2_air"]

def thermo_species(name: str, t_k: float) -> dict[str, float]: ...
def thermo_mixture(moles: Mapping[str, float], *, t_k: float, p_pa: float) -> dict[str, float]: ...
def equilibrium_tp(
    moles: Mapping[str, float], *, t_k: float, p_pa: float, eta_c: float = 1.0
) -> dict[str, Any]: ...
def h2_air_flame(*, phi: float, t_k: float, p_pa: float, eta_c: float = 1.0) -> dict[str, Any]: ...
def rayleigh_h2_air(
    *,
    air_t_k: float,
    air_p_pa: float,
    air_velocity_m_s: float,
    phi: float,
    fuel_t_k: float = 300.0,
    eta_c: float = 1.0,
) -> dict[str, Any]: ...

# --- geometry ---
__all__ += ["Vehicle"]

@final
class Vehicle:
    """A validated vehicle (the paper's Tables 1-2 plus the documented open choices by default):
    the whole configuration file, `[vehicle]` with its `[aero]` methods and `[engine]` model."""

    @staticmethod
    def default() -> Vehicle: ...
    @staticmethod
    def preset(name: str) -> Vehicle: ...
    @property
    def has_engine(self) -> bool: ...
    @staticmethod
    def from_toml(path: str | os.PathLike[str]) -> Vehicle: ...
    @staticmethod
    def from_toml_str(text: str) -> Vehicle: ...
    def to_toml(self, components: bool = False) -> str: ...
    @property
    def length_m(self) -> float: ...
    def reference(self) -> dict[str, Any]: ...
    def mesh(
        self,
        de1_deg: float = 0.0,
        de2_deg: float = 0.0,
        dr_deg: float = 0.0,
        *,
        target_panels: int | None = None,
    ) -> dict[str, Any]: ...
    def summary_json(self, de1_deg: float = 0.0, de2_deg: float = 0.0, dr_deg: float = 0.0) -> str: ...

__all__ += ["presets"]

def presets() -> dict[str, Any]: ...

# --- fit ---
__all__ += ["Model", "fit", "fit_with_report", "lstsq", "design_matrix", "fit_terms", "constrained_lstsq", "search_library", "omp"]

@final
class Model:
    @staticmethod
    def paper(**readings: Any) -> Model: ...
    @staticmethod
    def load(path: str | PathLike[str]) -> Model: ...
    @staticmethod
    def from_json(text: str) -> Model: ...
    def save(self, path: str | PathLike[str]) -> None: ...
    def to_json(self) -> str: ...
    def to_dict(self) -> Any: ...
    @property
    def format(self) -> str: ...
    @property
    def source(self) -> str: ...
    @property
    def warnings(self) -> list[str]: ...
    @property
    def vehicle(self) -> Any: ...
    def eval(
        self,
        *,
        mach: float,
        alpha_deg: float,
        altitude_km: float,
        beta_deg: float = 0.0,
        de1_deg: float = 0.0,
        de2_deg: float = 0.0,
        dr_deg: float = 0.0,
        phi: float = 0.0,
    ) -> dict[str, Any]: ...

def fit(
    aero_table: Mapping[str, Any],
    engine_table: Mapping[str, Any],
    *,
    folds: int = 5,
    fits_toml: str | None = None,
    search: bool = False,
    max_terms: int = 14,
    degree: int = 3,
) -> Model: ...
def fit_with_report(
    aero_table: Mapping[str, Any],
    engine_table: Mapping[str, Any],
    *,
    folds: int = 5,
    fits_toml: str | None = None,
    search: bool = False,
    max_terms: int = 14,
    degree: int = 3,
) -> tuple[Model, dict[str, Any]]:
    """`fit` and its report: the keys of `ahv fit --json` (re_percent, cv_re_percent, rows,
    warnings; with search=True, search), without the CLI's `out`."""

def search_library(
    aero_table: Mapping[str, Any],
    engine_table: Mapping[str, Any],
    coefficient: str,
    *,
    degree: int = 3,
) -> list[str]:
    """The candidate library of one coefficient in the structure search (term texts)."""

def omp(
    design: npt.NDArray[np.float64],
    target: Any,
    n_nonzero_coefs: int,
) -> list[tuple[list[int], list[float]]]:
    """Orthogonal matching pursuit path (Gram form): (support, coefficients) per step."""

def lstsq(
    design: npt.NDArray[np.float64],
    target: Any,
    *,
    weights: Any | None = None,
    folds: int = 5,
    rcond: float | None = None,
) -> dict[str, Any]: ...
def design_matrix(data: Mapping[str, Any], terms: str) -> npt.NDArray[np.float64]: ...
def fit_terms(
    data: Mapping[str, Any],
    target: str,
    terms: str,
    *,
    weights: Any | None = None,
    folds: int = 5,
) -> dict[str, Any]: ...
def constrained_lstsq(
    design: npt.NDArray[np.float64],
    target: Any,
    *,
    constraints: Sequence[tuple[Sequence[float], str, float]] = (),
    lasso_lambda: float | None = None,
    unpenalized: Sequence[int] = (),
    weights: Any | None = None,
) -> dict[str, Any]: ...

# --- dynamics ---
# `model`: an ahv.Model (ahv.fit, Model.paper, Model.load), the path of a model file of any
# format (ahv-model/1, ahv-model/2, ahv-table/1) or its JSON text (a str starting with "{");
# anything else raises InputError.
__all__ += ["atmosphere", "trim", "corridor", "linearize", "simulate"]

def atmosphere(altitude_km: float) -> dict[str, float]: ...
def trim(
    model: Model | str | PathLike[str],
    *,
    speed_m_s: float,
    altitude_km: float,
    ixz_kg_m2: float | None = None,
    allow_nonphysical_inertia: bool = False,
    axes: str = "full",
) -> dict[str, Any]: ...
def corridor(
    model: Model | str | PathLike[str],
    *,
    speeds_m_s: list[float],
    altitudes_km: list[float],
    check: Sequence[tuple[float, float]] = (),
    engine: bool | Vehicle | str | PathLike[str] | None = None,
    heating: str = "power-law",
    nose_radius_m: float | None = None,
    heating_vehicle: Vehicle | str | PathLike[str] | None = None,
    q_max_pa: float = 90000.0,
    heating_max_w_m2: float = 790000.0,
) -> dict[str, Any]:
    """The keys of `ahv corridor --json` (cells, inside, constraints, checks) without the CLI's
    `out`, plus `rows`: one dict per grid point (the CLI's CSV rows). `heating`: power-law
    (eq50), sutton-graves, fay-riddell or vehicle, as `ahv corridor --heating`."""
def linearize(
    model: Model | str | PathLike[str],
    *,
    speed_m_s: float,
    altitude_km: float,
    ixz_kg_m2: float | None = None,
    allow_nonphysical_inertia: bool = False,
) -> dict[str, Any]: ...
def simulate(
    model: Model | str | PathLike[str],
    *,
    speed_m_s: float,
    altitude_km: float,
    duration_s: float,
    controller: Callable[[float, dict[str, float]], dict[str, float]] | str | None = None,
    mcap_path: str | PathLike[str] | None = None,
    dt_s: float = 0.001,
    rate_hz: float = 50.0,
    altitude_step_m: float | None = None,
    speed_step_m_s: float | None = None,
    step_time_s: float = 5.0,
    ramp_s: float = 20.0,
    gusts: Sequence[tuple[float, float, float]] = (),
    steps: Sequence[tuple[str, float, float, float]] = (),
    doublets: Sequence[tuple[str, float, float, float]] = (),
    monte_carlo: int | None = None,
    seed: int = 1,
    sigma_lift: float = 0.05,
    sigma_drag: float = 0.05,
    sigma_thrust: float = 0.05,
    sigma_pitch: float = 0.0002,
    q_max_pa: float = 90000.0,
    heating_max_w_m2: float = 790000.0,
) -> dict[str, Any]:
    """The keys of `ahv simulate --json` (status, t_end_s, steps, samples (a count), ..., trim,
    tracking) without the CLI's `out`, plus `history`: one dict per logged sample (the MCAP
    `/ahv/state` fields), and with a commanded step `commands`: one dict per logged sample (the
    MCAP `/ahv/command` fields). `controller`: None or "lqr" (built in), "none" (open loop at
    the trim controls) or a callable that sees the state with alpha_deg, beta_deg, mach, ...;
    `steps`/`doublets`: (channel, start_s, duration_s, amplitude_deg; phi in δT) as --step.
    A commanded step that ends off its command has status "not_tracked" (reason in detail)."""

# --- aero ---
# `vehicle`: an ahv.Vehicle, a configuration TOML text (a str with a newline or "=", or starting
# with "["), the path of a configuration file (str or os.PathLike), or None (the default vehicle).
__all__ += ["aero_point", "aero_surface", "aero_sweep"]

def aero_point(
    vehicle: Vehicle | str | PathLike[str] | None = None,
    *,
    mach: float,
    alpha_deg: float,
    beta_deg: float = 0.0,
    de1_deg: float = 0.0,
    de2_deg: float = 0.0,
    dr_deg: float = 0.0,
    viscous: bool = False,
    altitude_km: float | None = None,
    boundary_layer: str = "transition",
    wall_temperature_k: float | None = None,
    emissivity: float | None = None,
    nose_radius_m: float | None = None,
    transition_re_theta_over_mach: float = 200.0,
    axisymmetric: str = "mangler",
    rates: bool = False,
    rate_step: float = 0.0001,
) -> dict[str, Any]: ...
def aero_surface(
    vehicle: Vehicle | str | PathLike[str] | None = None,
    *,
    mach: float,
    alpha_deg: float,
    beta_deg: float = 0.0,
    de1_deg: float = 0.0,
    de2_deg: float = 0.0,
    dr_deg: float = 0.0,
    viscous: bool = False,
    altitude_km: float | None = None,
    boundary_layer: str = "transition",
    wall_temperature_k: float | None = None,
    emissivity: float | None = None,
    nose_radius_m: float | None = None,
    transition_re_theta_over_mach: float = 200.0,
    axisymmetric: str = "mangler",
) -> dict[str, Any]: ...
def aero_sweep(
    vehicle: Vehicle | str | PathLike[str] | None = None,
    *,
    mach: Sequence[float],
    alpha_deg: Sequence[float],
    beta_deg: Sequence[float] = [0.0],
    de1_deg: Sequence[float] = [0.0],
    de2_deg: Sequence[float] = [0.0],
    dr_deg: Sequence[float] = [0.0],
    viscous: bool = False,
    altitude_km: Sequence[float] | None = None,
    boundary_layer: str = "transition",
    wall_temperature_k: float | None = None,
    emissivity: float | None = None,
    nose_radius_m: float | None = None,
    transition_re_theta_over_mach: float = 200.0,
    axisymmetric: str = "mangler",
    rates: bool = False,
    rate_step: float = 0.0001,
) -> dict[str, npt.NDArray[Any]]: ...

# --- scramjet ---
__all__ += ["engine_point", "engine_sweep"]

def engine_point(
    vehicle: Vehicle | str | PathLike[str] | None = None,
    *,
    mach: float,
    alpha_deg: float = 0.0,
    beta_deg: float = 0.0,
    altitude_km: float,
    phi: float,
) -> dict[str, Any]: ...
def engine_sweep(
    vehicle: Vehicle | str | PathLike[str] | None = None,
    *,
    mach: Sequence[float],
    alpha_deg: Sequence[float],
    beta_deg: Sequence[float],
    altitude_km: Sequence[float],
    phi: Sequence[float],
) -> dict[str, Any]:
    """Columns in the CSV order of `ahv engine sweep`: the inputs and `dynamic_pressure_pa` are
    float64 arrays, `status` a list of str, `mode` a list of `"scram"`, `"ram"` or None (rows
    that do not run), every other column a `numpy.ma.MaskedArray` masked where the CSV cell is
    empty (no value for that status; never NaN)."""

# --- study (the chunk-level calls under the pure-Python `ahv.study`) ---
__all__ += [
    "_check_threads",
    "_study_plan",
    "_study_run_chunk",
    "_study_chunk_ok",
    "_study_chunk_file_name",
    "_study_outputs",
    "_study_base_values",
    "_study_evaluate",
    "_study_sensitivities",
    "_study_optimize",
    "_pareto_front",
]

def _check_threads(threads: object) -> int:
    """A thread count, checked as every front end checks it: an integer 1 to 1024."""
def _study_plan(path: str | PathLike[str]) -> tuple[str, int]:
    """Reads and validates a study file: its plan (JSON text) and number of chunks."""
def _study_run_chunk(plan_json: str, chunk: int, threads: int | None = None) -> str:
    """Runs one chunk of designs on a pool of `threads` (None: every core); its JSON document."""
def _study_chunk_ok(plan_json: str, chunk: int, text: str) -> bool:
    """Whether `text` is that chunk of this study (a finished chunk to reuse)."""
def _study_chunk_file_name(chunk: int) -> str: ...
def _study_outputs(plan_json: str, chunks: Sequence[str]) -> tuple[str, str]:
    """`designs.csv` and `study.json` text from every chunk's document, in chunk order."""
def _study_base_values(plan_json: str) -> list[float]: ...
def _study_evaluate(plan_json: str, values: Sequence[float]) -> str:
    """One design at `values`: JSON with status, error, numbers and words by metric column."""
def _study_sensitivities(
    plan_json: str, values: Sequence[float], metrics: Sequence[str], fractions: Sequence[float]
) -> str:
    """Central-difference sensitivities (JSON, as `ahv study sensitivity`)."""
def _study_optimize(plan_json: str, threads: int | None = None) -> tuple[str, str]:
    """The compass search of the study's [optimize] section: optimize.json and optimize.md text."""
def _pareto_front(points: Sequence[tuple[float, float]], senses: tuple[str, str]) -> list[int]:
    """Indices of the non-dominated points under ("maximize"|"minimize", ...), in increasing x."""

# --- export (JSBSim aircraft, C99) ---
__all__ += ["export_jsbsim", "export_c"]

def export_jsbsim(
    model: Model | str | PathLike[str],
    out: str | PathLike[str],
    *,
    name: str = "ahv_model",
    speed_m_s: float | None = None,
    altitude_km: float | None = None,
) -> dict[str, Any]:
    """The JSBSim root folder of `ahv export jsbsim`; the keys of its --json report."""
def export_c(
    model: Model | str | PathLike[str],
    out: str | PathLike[str],
    *,
    name: str = "ahv_model",
) -> dict[str, Any]:
    """`NAME.h` and `NAME.c` of `ahv export c`; {"header", "source", "name"}."""

# --- reproduce (the whole paper into a folder, as `ahv reproduce`) ---
__all__ += ["reproduce"]

def reproduce(
    out: str | PathLike[str],
    preset: str | None = None,
    quick: bool = False,
    config: str | PathLike[str] | None = None,
    threads: int | None = None,
) -> dict[str, Any]:
    """The files and report.md of `ahv reproduce` in `out` (GIL released);
    {"out", "markdown", "files", "kind", "steps", "total_secs"}."""
