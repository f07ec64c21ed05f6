"""safe-mra: safe control of a structured mobile robotic arm with control barrier functions.

The Rust library does the work; this package converts numpy arrays in and out. Every array is
a float64 numpy array of the documented shape; a wrong shape or dtype raises ValueError.

    import numpy as np, safe_mra
    robot = safe_mra.Robot.mra(links=[1.0, 0.6, 0.6])
    f = safe_mra.SafetyFilter(robot, alpha=1.0)
    q = np.array([0.0, 0.0, 0.2, 0.1, 0.5, 0.6])        # base x, y, z, then theta_1..3
    res = f.filter(q, np.ones(robot.n_inputs), center=np.array([0.0, 0.0, 1.0]),
                   matrix=np.eye(3) * 0.25)
    res.u, res.status
"""

from ._safe_mra import (  # noqa: F401
    FilterResult,
    Plan,
    Region,
    Robot,
    RunOutput,
    SafetyFilter,
    Scenario,
    Trajectory,
    __version__,
    builtin,
    inflate_region,
    load_scenario,
    plan,
    regions_from_cloud,
    run,
)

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
