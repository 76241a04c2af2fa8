"""Type stubs for the ahv._ahv extension module (checked with mypy.stubtest)."""

__version__: str

class AhvError(Exception): ...
class ConfigError(AhvError): ...
class InputError(AhvError): ...

# --- fit ---
from os import PathLike
from typing import Any, Mapping, Sequence, final

import numpy as np
import numpy.typing as npt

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
) -> Model: ...
def lstsq(
    design: npt.NDArray[np.float64],
    target: Any,
    *,
    weights: Any | None = None,
    folds: int = 0,
    rcond: float | None = None,
) -> dict[str, Any]: ...
def design_matrix(data: Mapping[str, Any], terms: str) -> npt.NDArray[np.float64]: ...
def fit_terms(
    data: Mapping[str, Any],
    target: str,
    terms: str,
    *,
    weights: Any | None = None,
    folds: int = 0,
) -> dict[str, Any]: ...
def constrained_lstsq(
    design: npt.NDArray[np.float64],
    target: Any,
    *,
    constraints: Sequence[tuple[Sequence[float], str, float]] = ...,
    lasso_lambda: float | None = None,
    unpenalized: Sequence[int] = ...,
    weights: Any | None = None,
) -> dict[str, Any]: ...
