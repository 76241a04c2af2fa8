"""Type stubs for the ahv._ahv extension module (checked with mypy.stubtest)."""

__version__: str

class AhvError(Exception): ...
class ConfigError(AhvError): ...
class InputError(AhvError): ...

# --- dynamics ---
from collections.abc import Callable
from os import PathLike
from typing import Any

def atmosphere(altitude_km: float) -> dict[str, float]: ...
def trim(
    model: str,
    *,
    speed_m_s: float,
    altitude_km: float,
    ixz_kg_m2: float | None = None,
    allow_nonphysical_inertia: bool = False,
) -> dict[str, Any]: ...
def corridor(
    model: str,
    *,
    speeds_m_s: list[float],
    altitudes_km: list[float],
    check: list[tuple[float, float]] = ...,
) -> dict[str, Any]: ...
def linearize(
    model: str,
    *,
    speed_m_s: float,
    altitude_km: float,
    ixz_kg_m2: float | None = None,
    allow_nonphysical_inertia: bool = False,
) -> dict[str, Any]: ...
def simulate(
    model: str,
    *,
    speed_m_s: float,
    altitude_km: float,
    duration_s: float,
    controller: Callable[[float, dict[str, float]], dict[str, float]] | None = None,
    mcap_path: str | PathLike[str] | None = None,
    dt_s: float = 0.001,
    rate_hz: float = 50.0,
) -> dict[str, Any]: ...
