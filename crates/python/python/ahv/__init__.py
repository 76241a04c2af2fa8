"""ahv: control-oriented modeling of air-breathing hypersonic vehicles.

The Rust toolchain (geometry, panel aerodynamics, scramjet, fits, 6-DOF dynamics) from Python,
with the same numbers as the ``ahv`` command line. Angles are in degrees at this interface
(``_deg`` keyword arguments), everything else SI with the unit in the name.
"""

from ahv._ahv import *  # noqa: F401,F403
from ahv._ahv import DEFAULTS, AhvError, ConfigError, InputError, __version__
from ahv._ahv import Model, constrained_lstsq, design_matrix, fit, fit_terms, fit_with_report, lstsq
from ahv._ahv import atmosphere, corridor, linearize, simulate, trim
from ahv import study  # noqa: E402  (design studies, pure Python on the extension)
from ahv import labelled, lti  # noqa: E402  (numpy/xarray/pandas forms of the results)
from ahv._wrappers import aero_sweep, corridor, engine_sweep, linearize, simulate, trim  # noqa: E402,F811

__all__ = [
    "AhvError",
    "ConfigError",
    "InputError",
    "DEFAULTS",
    "__version__",
    # --- gas ---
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
    # --- thermo ---
    "thermo_species",
    "thermo_mixture",
    "equilibrium_tp",
    "h2_air_flame",
    "rayleigh_h2_air",
    # --- geometry ---
    "Vehicle",
    "presets",
    # --- fit ---
    "Model",
    "fit",
    "fit_with_report",
    "lstsq",
    "design_matrix",
    "fit_terms",
    "constrained_lstsq",
    "search_library",
    "omp",
    # --- dynamics ---
    "atmosphere",
    "trim",
    "corridor",
    "linearize",
    "simulate",
    # --- aero ---
    "aero_point",
    "aero_surface",
    "aero_sweep",
    # --- scramjet ---
    "engine_point",
    "engine_sweep",
    # --- export ---
    "export_jsbsim",
    "export_c",
    # --- the whole paper into a folder (`ahv reproduce`) ---
    "reproduce",
    # --- design studies ---
    "study",
    # --- labelled results, state space, figures (ahv.plot: import it, needs matplotlib) ---
    "labelled",
    "lti",
]
