"""Scenarios over a Ray cluster: one Ray task per scenario file (or built-in name), each
planned, simulated and verified by the safe_mra package on whichever node runs it; the rows
are gathered into DIR/batch.jsonl in the same form `safe-mra batch` writes (the summary, plus
`file`, and `error` when the scenario could not be planned or loaded), and the same exit code
(1 if any scenario failed).

    pip install ./crates/py ray
    python examples/python/ray_suite.py --out out/ray scenes/*.toml mobile_arm
    python examples/python/ray_suite.py --address auto ...   # an existing cluster

On a real cluster: start it (`ray start --head` on one machine, `ray start --address HEAD:6379`
on the others, or a cluster launcher / KubeRay), install safe_mra into the same Python on every
node, give scenario paths every node can read (a shared file system; URDF and mesh files named
by the scenarios likewise), and run this script with `--address auto` on a node of the
cluster. Without `--address` it starts a local Ray runtime on this machine (as CI does).
"""

import argparse
import json
import os
import sys

import ray

import safe_mra


@ray.remote
def run_one(spec):
    """One scenario; never raises: an error becomes the row's `error`."""
    row = {"file": spec}
    try:
        scenario = safe_mra.load_scenario(spec) if os.path.exists(spec) else safe_mra.builtin(spec)
        row.update(safe_mra.run(scenario).summary)
        row["error"] = None
    except Exception as e:  # noqa: BLE001 - every failure is reported in the row
        row["error"] = f"{type(e).__name__}: {e}"
    return row


def ok(row):
    return row.get("error") is None and row.get("reached_goal") and row.get("collisions") == 0 and row.get("joint_limit_steps", 0) == 0


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("files", nargs="+", help="scenario files or built-in names")
    ap.add_argument("--out", default="out/ray", help="directory for batch.jsonl")
    ap.add_argument("--address", default=None, help="Ray cluster address (default: a local runtime)")
    ap.add_argument("--cpus", type=int, default=None, help="CPUs of the local runtime")
    args = ap.parse_args()
    if args.address:
        ray.init(address=args.address)
    else:
        ray.init(num_cpus=args.cpus, include_dashboard=False, log_to_driver=False)
    rows = ray.get([run_one.remote(f) for f in args.files])
    os.makedirs(args.out, exist_ok=True)
    path = os.path.join(args.out, "batch.jsonl")
    with open(path, "w") as f:
        for r in rows:
            f.write(json.dumps(r) + "\n")
    failed = [r for r in rows if not ok(r)]
    for r in rows:
        print(f"{r.get('scenario', r['file']):32} {'ok' if ok(r) else 'FAILED ' + str(r.get('error') or r.get('message'))}")
    print(f"{len(rows) - len(failed)} passed, {len(failed)} failed; rows in {path}")
    ray.shutdown()
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
