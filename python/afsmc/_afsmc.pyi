# Type stubs of the C++ extension afsmc._afsmc (python/src/afsmc_module.cpp). Use the afsmc
# package (python/afsmc/__init__.py), which wraps these.
from typing import Any

import numpy as np
import numpy.typing as npt

__version__: str

class ScenarioError(ValueError):
    file: str
    line: int
    column: int
    key: str
    message: str

class CampaignError(ValueError): ...
class ParameterError(ValueError): ...

class ScenarioHandle:
    name: str
    file: str
    def to_toml(self) -> str: ...

class RunHandle:
    columns: list[str]
    rows: int
    status: str
    t_end: float
    reason: str
    acceptance_passed: bool
    def column(self, name: str) -> npt.NDArray[np.float64]: ...
    def metrics_json(self) -> str: ...

class CampaignHandle:
    runs: int
    seed: int
    interrupted: bool
    wall_time_s: float
    def columns(self) -> dict[str, Any]: ...
    def runs_csv(self) -> str: ...
    def summary_json(self) -> str: ...

def read_scenario(text: str, source: str, overrides: list[str]) -> ScenarioHandle: ...
def read_scenario_file(path: str, overrides: list[str]) -> ScenarioHandle: ...
def channel_names(scenario: ScenarioHandle) -> list[str]: ...
def run(scenario: ScenarioHandle) -> RunHandle: ...
def set_law(name: str, function: Any) -> None: ...
def campaign(file: str, runs: int, vary: list[str], sets: list[str], seed: int | None,
             threads: int, grid: list[str], realizations: int) -> CampaignHandle: ...

class core:
    class GaussianPartition:
        centres: list[float]
        widths: list[float]
        def __init__(self, centres: list[float], widths: list[float]) -> None: ...
        @staticmethod
        def evenly_spaced(rules: int, s_max: float) -> "core.GaussianPartition": ...
        def __len__(self) -> int: ...
        def membership(self, rule: int, s: float) -> float: ...
        def firing_strengths(self, s: float) -> npt.NDArray[np.float64]: ...

    class AfsmcChannel:
        b_hat: list[float]
        kappa_hat: float
        u: float
        def __init__(self, partition: "core.GaussianPartition", b0: list[float],
                     alpha1: float = 10.0, alpha2: float = 8.0, kappa0: float = 0.0,
                     direction: float = 1.0, u_max: float = ..., boundary_layer: float = 0.0,
                     b_min: float = ..., b_max: float = ...,
                     freeze_on_saturation: bool = False) -> None: ...
        def step(self, s: float, Ts: float) -> dict[str, float | bool]: ...

    class Remus100:
        mass_matrix: npt.NDArray[np.float64]
        def __init__(self, fin_coefficient_factor: float = 1.0) -> None: ...
        def derivative(self, x: npt.ArrayLike, fins: npt.ArrayLike,
                       current_ned: npt.ArrayLike = ...) -> npt.NDArray[np.float64]: ...
        def trim(self, heading: float = 0.0) -> dict[str, Any]: ...

    class OceanCurrent:
        velocity_ned: npt.NDArray[np.float64]
        speed: float
        horizontal_angle: float
        vertical_angle: float
        @staticmethod
        def constant(speed: float, horizontal_angle: float = 0.0,
                     vertical_angle: float = 0.0) -> "core.OceanCurrent": ...
        @staticmethod
        def gauss_markov(mu0: float, noise_intensity: float, mean: float = 0.0,
                         initial: float = 0.0, minimum: float = ..., maximum: float = ...,
                         horizontal_angle: float = 0.0, vertical_angle: float = 0.0,
                         seed: int = 0) -> "core.OceanCurrent": ...
        def advance(self, h: float) -> None: ...

    @staticmethod
    def pitch_surface(k1: float, k2: float, u0: float) -> npt.NDArray[np.float64]: ...
    @staticmethod
    def yaw_surface(lam: float) -> npt.NDArray[np.float64]: ...
