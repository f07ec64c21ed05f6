"""Type stubs of safe_mra (the extension module safe_mra._safe_mra)."""

from os import PathLike
from typing import Any, List, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

F64 = npt.NDArray[np.float64]
__version__: str

class Robot:
    """A kinematic model. q = (base coordinates, joints); u = (driven base axes, joint rates)."""
    @staticmethod
    def rod(length: float, radius: float = 0.0) -> "Robot": ...
    @staticmethod
    def mra(links: Sequence[float], radius: float = 0.0) -> "Robot": ...
    @staticmethod
    def chain(
        joints: Sequence[Tuple[Sequence[float], Sequence[float]]],
        base_axes: Sequence[int] = (0, 1),
        dim: int = 3,
        radius: float = 0.0,
    ) -> "Robot": ...
    @staticmethod
    def from_urdf(
        file: Union[str, PathLike[str]],
        base_link: str,
        tip_link: str,
        base: str = "holonomic_yaw",
        package_dirs: Sequence[Union[str, PathLike[str]]] = (),
        radius: Optional[float] = None,
    ) -> "Robot":
        """The chain base_link -> tip_link of a URDF, collision bodies fitted to its geometry;
        base "fixed", "holonomic" (x, y) or "holonomic_yaw" (x, y, yaw)."""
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
    def edge_points(self, q: F64) -> F64:
        """Shape (n_ep, dim)."""
    def jacobians(self, q: F64) -> F64:
        """Shape (n_ep, dim, n_inputs): dx_i/du."""

class FilterResult:
    @property
    def u(self) -> F64:
        """The safe input; the stop u = 0 unless status == "optimal"."""
    @property
    def status(self) -> str:
        """"optimal", "infeasible", "iteration_limit" or "numerical_failure"."""
    @property
    def barrier(self) -> F64: ...
    @property
    def active(self) -> List[int]: ...
    @property
    def infeasible_constraint(self) -> Optional[str]: ...

class SafetyFilter:
    """The MRA CBF-QP (eq. 12); keeps its workspace between calls (warm start)."""
    def __init__(
        self,
        robot: Robot,
        alpha: float = 1.0,
        weights: Optional[F64] = None,
        lower: Optional[F64] = None,
        upper: Optional[F64] = None,
        margin: float = 0.0,
    ) -> None: ...
    def filter(self, q: F64, u_nominal: F64, center: F64, matrix: F64) -> FilterResult:
        """Against the ellipsoid H(x) = 1 - (x-c)^T B (x-c)."""
    def filter_polytope(self, q: F64, u_nominal: F64, A: F64, b: F64) -> FilterResult:
        """Against the polytope {x : A x <= b}."""

class Scenario:
    @property
    def name(self) -> str: ...
    @property
    def dim(self) -> int: ...
    @property
    def robot(self) -> Robot: ...
    @property
    def start(self) -> F64: ...
    @property
    def goal(self) -> F64: ...

class Region:
    @property
    def A(self) -> F64: ...
    @property
    def b(self) -> F64: ...
    @property
    def center(self) -> F64: ...
    @property
    def matrix(self) -> F64: ...
    @property
    def seed(self) -> F64: ...

class Plan:
    @property
    def regions(self) -> List[Region]: ...
    @property
    def route(self) -> List[int]: ...
    @property
    def waypoints(self) -> List[F64]: ...
    @property
    def safe_set(self) -> str: ...
    @property
    def fallback_reason(self) -> Optional[str]: ...

class Trajectory:
    @property
    def t(self) -> F64: ...
    @property
    def q(self) -> F64: ...
    @property
    def points(self) -> F64: ...
    @property
    def u(self) -> F64: ...
    def __len__(self) -> int: ...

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
    obstacles: List[F64], seed: F64, lower: F64, upper: F64, radius: float = 0.0
) -> Region: ...
def regions_from_cloud(
    cloud: F64, voxel: float, seeds: F64, lower: F64, upper: F64, radius: float = 0.0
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
