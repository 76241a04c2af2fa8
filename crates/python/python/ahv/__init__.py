"""ahv: control-oriented modeling of air-breathing hypersonic vehicles.

The Rust toolchain (geometry, panel aerodynamics, scramjet, fits, 6-DOF dynamics) from Python,
with the same numbers as the ``ahv`` command line. Angles are in degrees at this interface
(``_deg`` keyword arguments), everything else SI with the unit in the name.
"""

from ahv._ahv import *  # noqa: F401,F403
from ahv._ahv import AhvError, ConfigError, InputError, __version__
from ahv._ahv import atmosphere, corridor, linearize, simulate, trim

__all__ = [
    "AhvError",
    "ConfigError",
    "InputError",
    "__version__",
    # dynamics
    "atmosphere",
    "trim",
    "corridor",
    "linearize",
    "simulate",
]
