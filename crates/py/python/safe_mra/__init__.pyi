"""Type stubs of safe_mra (the extension module safe_mra._safe_mra)."""

from os import PathLike
from typing import Any, List, Optional, Sequence, Tuple, Union, final

import numpy as np
import numpy.typing as npt

_F64 = npt.NDArray[np.float64]
__version__: str
__all__ = [
    "FilterResult",
    "Plan",
    "Region",
    "Robot",
    "RunOutput",
    "SafetyFilter",
    "Scenario",
    "Trajectory",
    "builtin",
    "inflate_region",
    "load_scenario",
    "plan",
    "regions_from_cloud",
    "run",
]

@final
class Robot:
    """A kinematic model. q = (base coordinates, joints); u = (driven base axes, joint rates)."""
    @staticmethod
    def rod(length: float, radius: float = 0.0) -> "Robot": ...
    @staticmethod
    def mra(links: Sequence[float], radius: float = 0.0) -> "Robot": ...
    @staticmethod
    def chain(
        joints: Sequence[Tuple[Sequence[float], Sequence[float]]],
        base_axes: Sequence[int] = ...,
        dim: int = 3,
        radius: float = 0.0,
    ) -> "Robot": ...
    @staticmethod
    def from_urdf(
        file: Union[str, PathLike[str]],
        base_link: str,
        tip_link: str,
        base: str = "holonomic_yaw",
        package_dirs: Sequence[Union[str, PathLike[str]]] = ...,
        radius: Optional[float] = None,
        max_excess: Optional[float] = None,
    ) -> "Robot":
        """The chain base_link -> tip_link of a URDF, collision bodies fitted to its geometry
        (with max_excess, each piece at most that far beyond its element's hull); base
        "fixed", "holonomic" (x, y) or "holonomic_yaw" (x, y, yaw)."""
    @property
    def joint_names(self) -> List[str]:
        """URDF joint names ("base_yaw" for the base's yaw); empty for the other models."""
    @property
    def joint_limits(self) -> List[Tuple[float, float]]:
        """[lower, upper] per joint; infinite where there is none."""
    @property
    def n_q(self) -> int: ...
    @property
    def n_inputs(self) -> int: ...
    @property
    def n_ep(self) -> int: ...
    @property
    def dim(self) -> int: ...
    @property
    def radius(self) -> float: ...
    @property
    def model(self) -> str: ...
    def edge_points(self, q: _F64) -> _F64:
        """Shape (n_ep, dim)."""
    def jacobians(self, q: _F64) -> _F64:
        """Shape (n_ep, dim, n_inputs): dx_i/du."""

@final
class FilterResult:
    @property
    def u(self) -> _F64:
        """The safe input; the stop u = 0 unless status == "optimal"."""
    @property
    def status(self) -> str:
        """"optimal", "infeasible", "iteration_limit" or "numerical_failure"."""
    @property
    def barrier(self) -> _F64: ...
    @property
    def active(self) -> List[int]: ...
    @property
    def infeasible_constraint(self) -> Optional[str]: ...
    @property
    def guard(self) -> Optional[str]:
        """With dt: "full", "scaled" (u halved `halvings` times) or "stopped" (u = 0)."""
    @property
    def halvings(self) -> int: ...

@final
class SafetyFilter:
    """The MRA CBF-QP (eq. 12); keeps its workspace between calls (warm start)."""
    def __new__(
        cls,
        robot: Robot,
        alpha: float = 1.0,
        weights: Optional[_F64] = None,
        lower: Optional[_F64] = None,
        upper: Optional[_F64] = None,
        margin: float = 0.0,
    ) -> "SafetyFilter": ...
    def filter(
        self, q: _F64, u_nominal: _F64, center: _F64, matrix: _F64, dt: Optional[float] = None
    ) -> FilterResult:
        """Against the ellipsoid H(x) = 1 - (x-c)^T B (x-c). With dt (s), u is also certified
        for the whole held step (the step guard: halved until certified, else stopped)."""
    def filter_polytope(
        self, q: _F64, u_nominal: _F64, a: _F64, b: _F64, dt: Optional[float] = None
    ) -> FilterResult:
        """Against the polytope {x : a x <= b}; dt as for filter."""

@final
class Scenario:
    @property
    def name(self) -> str: ...
    @property
    def dim(self) -> int: ...
    @property
    def robot(self) -> Robot: ...
    @property
    def start(self) -> _F64: ...
    @property
    def goal(self) -> _F64: ...

@final
class Region:
    @property
    def A(self) -> _F64: ...
    @property
    def b(self) -> _F64: ...
    @property
    def center(self) -> _F64: ...
    @property
    def matrix(self) -> _F64: ...
    @property
    def seed(self) -> _F64: ...

@final
class Plan:
    @property
    def regions(self) -> List[Region]: ...
    @property
    def route(self) -> List[int]: ...
    @property
    def waypoints(self) -> List[_F64]: ...
    @property
    def safe_set(self) -> str: ...
    @property
    def fallback_reason(self) -> Optional[str]: ...

@final
class Trajectory:
    @property
    def t(self) -> _F64: ...
    @property
    def q(self) -> _F64: ...
    @property
    def points(self) -> _F64: ...
    @property
    def u(self) -> _F64: ...
    def __len__(self) -> int: ...

@final
class RunOutput:
    @property
    def summary(self) -> dict[str, Any]: ...
    @property
    def trajectory(self) -> Trajectory: ...
    @property
    def plan(self) -> Plan: ...

def load_scenario(path: Union[str, PathLike[str]]) -> Scenario: ...
def builtin(name: str, n_ep: Optional[int] = None) -> Scenario: ...
def inflate_region(
    obstacles: List[_F64], seed: _F64, lower: _F64, upper: _F64, radius: float = 0.0
) -> Region: ...
def regions_from_cloud(
    cloud: _F64, voxel: float, seeds: _F64, lower: _F64, upper: _F64, radius: float = 0.0
) -> List[Region]:
    """Regions from a point cloud: each point of `cloud` (N, dim) is an occupied cube of side
    `voxel`; one region per row of `seeds` (s, dim), keeping `radius` from the merged boxes."""
    ...
def plan(scenario: Scenario) -> Plan: ...
def run(
    scenario: Scenario,
    out_dir: Optional[Union[str, PathLike[str]]] = None,
    figures: bool = False,
) -> RunOutput: ...
