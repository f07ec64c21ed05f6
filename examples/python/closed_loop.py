"""A closed loop in pure Python around safe_mra.SafetyFilter: a proportional nominal
controller drives the paper's 5-edge-point MRA towards a pose outside its safe ellipsoid; the
filter keeps every edge point inside; the loop integrates the filtered input. Plots the
barrier values with matplotlib when it is installed.

    python examples/python/closed_loop.py [--steps 10000] [--plot out.png]
"""

import argparse
import time

import numpy as np

import safe_mra


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--steps", type=int, default=10_000)
    ap.add_argument("--plot", default=None, help="write a figure of H over time here")
    args = ap.parse_args()

    robot = safe_mra.Robot.mra(links=[1.0, 0.6, 0.6, 0.6])
    # a small barrier margin (so the arm settles inside, not on the boundary), and dt below:
    # the library's step guard certifies each held step, so nothing leaves the set between
    # samples
    f = safe_mra.SafetyFilter(robot, alpha=1.0, margin=0.01)
    center = np.array([0.5, 0.0, 1.0])
    matrix = np.diag([1 / 2.5**2, 1 / 1.5**2, 1 / 1.6**2])  # the safe ellipsoid
    q = np.array([0.0, 0.0, 0.2, 0.0, 0.8, -0.6, -0.2])  # x, y, z, theta_1..4
    goal = np.array([4.0, 1.0, 0.2, 1.0, 0.2, -0.3, 0.0])  # outside: the filter must stop short
    dt, gain = 0.01, 1.0
    nb = robot.n_inputs - (robot.n_q - robot.dim)  # driven base axes (x, y)
    H = np.empty((args.steps, robot.n_ep))
    t0 = time.perf_counter()
    for k in range(args.steps):
        nominal = gain * np.concatenate([(goal - q)[:nb], (goal - q)[robot.dim:]])
        res = f.filter(q, nominal, center, matrix, dt=dt)
        u = res.u
        q[:nb] += dt * u[:nb]
        q[robot.dim:] += dt * u[nb:]
        H[k] = res.barrier
    wall = time.perf_counter() - t0
    print(f"{args.steps} steps in {wall:.3f} s: {args.steps / wall:,.0f} steps/s; "
          f"smallest barrier {H.min():.4f} (>= 0: every edge point stayed inside)")
    assert H[0].min() > 0 and H.min() >= 0.0
    if args.plot:
        try:
            import matplotlib

            matplotlib.use("Agg")
            import matplotlib.pyplot as plt
        except ImportError:
            print("matplotlib is not installed: no figure")
            return
        t = np.arange(args.steps) * dt
        for i in range(robot.n_ep):
            plt.plot(t, H[:, i], label=f"edge point {i + 1}")
        plt.axhline(0.0, color="k", lw=0.8)
        plt.xlabel("time [s]")
        plt.ylabel("H(x_i)")
        plt.legend()
        plt.savefig(args.plot, dpi=120)
        print(f"figure: {args.plot}")


if __name__ == "__main__":
    main()
