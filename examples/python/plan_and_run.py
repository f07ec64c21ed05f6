"""Plan and run a scenario from Python: regions, route, transition states, then Algorithm 1
with independent verification, all in Rust with the GIL released.

    python examples/python/plan_and_run.py [scenario.toml | builtin name] [--out DIR]
"""

import argparse
import os

import safe_mra


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("scenario", nargs="?", default="mra3d")
    ap.add_argument("--out", default=None)
    args = ap.parse_args()
    sc = (safe_mra.load_scenario(args.scenario) if os.path.exists(args.scenario)
          else safe_mra.builtin(args.scenario))
    plan = safe_mra.plan(sc)
    print(f"{sc.name}: {len(plan.regions)} regions, route {plan.route} ({plan.safe_set} safe sets)")
    for k, (r, w) in enumerate(zip(plan.route, plan.waypoints)):
        reg = plan.regions[r]
        print(f"  region {r}: {len(reg.b)} faces, ellipsoid centre {reg.center.round(2)}; waypoint {k}: {w.round(2)}")
    out = safe_mra.run(sc, out_dir=args.out, figures=args.out is not None)
    s = out.summary
    print(f"reached the goal: {s['reached_goal']} in {s['steps']} steps; "
          f"collisions {s['collisions']}; min clearance {s['min_clearance']}")
    print(f"trajectory: q {out.trajectory.q.shape}, edge points {out.trajectory.points.shape}")


if __name__ == "__main__":
    main()
