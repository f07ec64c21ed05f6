"""safe-mra-ros2 against a Cyclone DDS robot (dds_robot.py), closed loop at 200 Hz for 20 s on
the built-in mobile_arm scenario: the robot's own nominal drives its base at the partition
wall, beside the doorway. The recorded motion goes to `safe-mra verify`.

Runs only where loopback is the sole network interface (`unshare -n`: discovery traffic never
leaves the machine); with SAFE_MRA_REQUIRE_ROS2=1 (CI) it fails instead of skipping.

    unshare -n sh -c 'ip link set lo up && python -m pytest -q crates/ros2/tests'
"""

import csv
import json
import math
import os
import re
import signal
import subprocess
import sys
import time

import pytest

sys.path.insert(0, os.path.dirname(__file__))

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..", ".."))
NODE = os.environ.get("SAFE_MRA_ROS2_BIN", os.path.join(ROOT, "target", "debug", "safe-mra-ros2"))
CLI = os.environ.get("SAFE_MRA_BIN", os.path.join(ROOT, "target", "debug", "safe-mra"))
RATE = 200.0
PERIOD = 1.0 / RATE
SECONDS = 20.0
# the robot's nominal, in its own frame: at the wall below the doorway (y in [2.2, 3.8])
NOMINAL_V = (0.6, -0.35)
NOMINAL_RATES = {"shoulder_pan_joint": 0.2, "elbow_joint": -0.1}
# a box a sensor sees from t = 2 s on, across that course (the scenario does not know it)
CLOUD_BOX = ((3.3, 1.4, -0.6), (3.5, 2.6, 1.2))
CLOUD_FROM = 2.0
# the sensor's spacing, and the node's voxel: each point an occupied 0.1 m cube (600 points:
# one datagram, as a sparse depth camera's cloud)
VOXEL = 0.1


def cloud_points(step=VOXEL):
    (x0, y0, z0), (x1, y1, z1) = CLOUD_BOX
    axis = lambda a, b: [a + k * step for k in range(int(round((b - a) / step)) + 1)]
    return [(x, y, z) for x in axis(x0, x1) for y in axis(y0, y1) for z in axis(z0, z1)]


def scenario_with_the_box(tmp):
    """mobile_arm with the cloud's box as a known obstacle: what the motion is verified in."""
    here = os.path.join(ROOT, "crates", "safe-mra", "scenarios")
    with open(os.path.join(here, "mobile_arm.toml")) as f:
        text = f.read()
    text = text.replace('file = "mobile_arm.urdf"',
                        f'file = "{os.path.join(here, "mobile_arm.urdf")}"')
    (lo, hi) = CLOUD_BOX
    text = text.replace("[robot]", f"[[obstacles]]\nmin = {list(lo)}\nmax = {list(hi)}\n\n[robot]")
    path = os.path.join(tmp, "mobile_arm_box.toml")
    with open(path, "w") as f:
        f.write(text)
    return path


def loopback_only():
    """Whether this process's network namespace has no interface but loopback (/proc/net/dev
    is per namespace; /sys/class/net is not remounted by unshare)."""
    with open("/proc/net/dev") as f:
        names = [line.split(":")[0].strip() for line in f.readlines()[2:]]
    return names == ["lo"]


if not loopback_only():
    if os.environ.get("SAFE_MRA_REQUIRE_ROS2"):
        raise RuntimeError("the ROS 2 test needs a network namespace with loopback only "
                           "(unshare -n); it never runs on a real network")
    pytest.skip("not in a loopback-only network namespace (run under unshare -n)",
                allow_module_level=True)

from dds_robot import Robot  # noqa: E402  (cyclonedds only where the test runs)


def start_state(tmp):
    """The scenario's start and its column names, from a run's trajectory.csv."""
    out = os.path.join(tmp, "run")
    subprocess.run([CLI, "run", "mobile_arm", "--out", out, "--no-figures", "--no-viewer"],
                   check=True, capture_output=True)
    with open(os.path.join(out, "trajectory.csv")) as f:
        row = next(csv.DictReader(f))
    return row


@pytest.fixture(scope="module")
def session(tmp_path_factory):
    tmp = str(tmp_path_factory.mktemp("ros2"))
    start = start_state(tmp)
    joint_cols = [c for c in start if c.startswith("q_")]
    names = [c[2:] for c in joint_cols]
    # SAFE_MRA_ROS2_REALTIME=PRIO: the node under SCHED_FIFO (CI runs this test beside a build)
    realtime = os.environ.get("SAFE_MRA_ROS2_REALTIME")
    extra = ["--realtime", realtime] if realtime else []
    node = subprocess.Popen([NODE, "mobile_arm", "--rate", str(RATE), "--voxel", str(VOXEL),
                             *extra],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    robot = Robot(base=[float(start[c]) for c in ("base_x", "base_y", "base_z")],
                  yaw=float(start["base_yaw"]), joint_names=names,
                  joints=[float(start[c]) for c in joint_cols])
    nominal = robot_twist(*NOMINAL_V)
    rates = [NOMINAL_RATES.get(n, 0.0) for n in names]
    try:
        # until the node has planned and matched: states at the rate, until a command answers
        deadline = time.perf_counter() + 60.0
        while robot.wait_command(time.perf_counter() + PERIOD) is None:
            assert node.poll() is None, node.stderr.read()
            assert time.perf_counter() < deadline, "the node never answered"
            robot.publish_nominal(nominal, rates)
            robot.publish_state(0.0)
        rows, latency, missed = [], [], 0
        cloud = cloud_points()
        steps = int(SECONDS * RATE)
        steal0 = stolen_ticks()
        t0 = time.perf_counter()
        for k in range(steps):
            tick = t0 + k * PERIOD
            time.sleep(max(0.0, tick - time.perf_counter()))
            t = k * PERIOD
            robot.publish_nominal(nominal, rates)
            robot.take(time.perf_counter())
            sent = robot.publish_state(t)
            lat = robot.wait_command(sent + 0.6 * PERIOD, since=sent)
            if lat is None:
                missed += 1
            else:
                latency.append(lat)
            # the sensor's cloud, twice a second, between the robot's states
            if t >= CLOUD_FROM and k % int(RATE / 2) == 0:
                robot.publish_cloud(t, cloud)
            vx, vy, wz = robot.world_velocity()
            rows.append([t, *robot.base, robot.yaw, *robot.q, vx, vy, wz, *robot.rates])
            robot.integrate(vx, vy, wz, PERIOD)
        # the inputs go stale: no more states; the commands must turn zero
        last_state = sent
        stale_until = time.perf_counter() + 20 * PERIOD
        while time.perf_counter() < stale_until:
            robot.waitset.wait(int(PERIOD / 10 * 1e9))
            robot.take(time.perf_counter())
        stolen = stolen_fraction(steal0, stolen_ticks(), time.perf_counter() - t0)
        node.send_signal(signal.SIGINT)
        out, err = node.communicate(timeout=30)
    finally:
        if node.poll() is None:
            node.kill()
    assert node.returncode == 0, err
    summary = json.loads(out.strip().splitlines()[-1])
    m = 3 + len(names)
    motion = os.path.join(tmp, "motion.csv")
    with open(motion, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["t", "base_x", "base_y", "base_z", "base_yaw", *joint_cols]
                   + [f"u_{j}" for j in range(m)])
        w.writerows(rows)
    verify = subprocess.run([CLI, "verify", scenario_with_the_box(tmp), motion],
                            capture_output=True, text=True)
    return dict(robot=robot, rows=rows, latency=latency, missed=missed, summary=summary,
                verify=verify, last_state=last_state, names=names, start=start, stolen=stolen)


# The CPU a virtual machine's host took from this machine (the steal column of /proc/stat):
# deadlines are the node's to meet only on CPU the machine was given. Under SCHED_FIFO nothing
# of ours preempts the node, but one CI machine's host took 14 % of both cores during the loop
# (the node's own p99 then 2.9 ms, against 0.46 ms when it took nothing). Above this fraction
# the deadlines are reported and not judged; everything else is judged as always
STOLEN_LIMIT = 0.02


def stolen_ticks():
    try:
        with open("/proc/stat") as f:
            fields = f.readline().split()
        return int(fields[8]) if fields[0] == "cpu" and len(fields) > 8 else None
    except (OSError, ValueError):
        return None


def stolen_fraction(before, after, seconds):
    if before is None or after is None or seconds <= 0:
        return None
    return (after - before) / os.sysconf("SC_CLK_TCK") / (seconds * (os.cpu_count() or 1))


def deadlines_judged(session):
    stolen = session["stolen"]
    if stolen is None or stolen <= STOLEN_LIMIT:
        return True
    print(f"\ndeadlines reported, not judged: the hypervisor took {stolen:.1%} of the CPU during "
          f"the loop (above {STOLEN_LIMIT:.0%})")
    return False


def robot_twist(vx, vy):
    from ros_types import Twist, Vector3
    return Twist(linear=Vector3(x=vx, y=vy, z=0.0), angular=Vector3())


def percentile(v, q):
    v = sorted(v)
    return v[round((len(v) - 1) * q)]


def test_the_closed_loop_is_verified_safe_and_the_collision_course_stopped(session):
    v = session["verify"]
    assert v.returncode == 0, v.stdout + v.stderr
    verdict = json.loads(v.stdout)
    assert verdict["samples"] == int(SECONDS * RATE)
    assert verdict["verified_safe"] and verdict["collisions"] == 0
    assert verdict["true_geometry_collisions"] == 0 and verdict["self_collision_steps"] == 0
    assert verdict["joint_limit_steps"] == 0
    # the nominal alone hits the partition wall (x = 4.4, solid below y = 2.2) within the run
    s = session["start"]
    x0, y0 = float(s["base_x"]), float(s["base_y"])
    t_wall = (4.4 - x0) / NOMINAL_V[0]
    assert t_wall < SECONDS and y0 + NOMINAL_V[1] * t_wall < 2.2
    # the filtered robot moved along it, and stopped short of the wall
    first, last = session["rows"][0], session["rows"][-1]
    assert last[1] - first[1] > 1.0, "the base hardly moved: the test would prove nothing"
    assert last[1] < CLOUD_BOX[0][0], f"the base went into the cloud's box: x = {last[1]}"
    print(f"\nfinal base ({last[1]:.3f}, {last[2]:.3f}); verifier: {verdict}")


def test_every_state_is_answered_and_the_latency_is_measured(session):
    s = session["summary"]
    lat = session["latency"]
    p50, p99 = percentile(lat, 0.5) * 1e3, percentile(lat, 0.99) * 1e3
    print(f"\nnode (wake to published): p50 {s['latency_us'][0]:.0f} us, "
          f"p99 {s['latency_us'][1]:.0f} us; filter step p50 {s['step_us'][0]:.1f} us; "
          f"end to end (the robot's joint state written to both commands taken): p50 {p50:.3f} ms, "
          f"p99 {p99:.3f} ms; {s['steps']} steps, {s['refused']} refused, "
          f"{session['missed']} unanswered within 3 ms")
    report = os.environ.get("SAFE_MRA_ROS2_REPORT")
    if report:
        with open(report, "w") as f:
            json.dump(dict(node=s, end_to_end_ms=[p50, p99]), f)
    # the loop ran: most states were filtered whatever the machine did
    assert s["steps"] >= 0.5 * SECONDS * RATE, s
    if not deadlines_judged(session):
        return
    # a state unanswered within 3 ms (0.6 periods) counts as missed (the robot holds its last
    # command one more period, inside the three the guard certified): at most 2 %
    assert session["missed"] <= 0.02 * SECONDS * RATE, f"{session['missed']} states unanswered"
    # every state filtered (two arriving together are filtered once, as the newest)
    assert s["steps"] >= 0.98 * SECONDS * RATE
    # the node's own latency, from the wake on a joint state to its commands published: the
    # issue's 1 ms is what BENCHMARKS.md reports (release build, idle machine); here, in the
    # test build on a machine CI shares, twice that, so a busy neighbour does not fail CI
    assert s["latency_us"][1] <= 2000.0


def test_a_cloud_across_the_course_regrows_the_route_and_the_robot_keeps_clear(session):
    s = session["summary"]
    assert s["regrowths"] >= 1, s
    got = session["robot"].got
    held = [m for _, m in got.status if m.level == 2 and "regrowing" in m.message]
    assert held, "the robot was not held while the route was regrown"
    print(f"\nroute regrown {s['regrowths']} time(s) around the cloud: {s['regrow_ms']} ms")
    # the verifier knows the box (scenario_with_the_box): see the closed-loop test


def test_stale_inputs_give_zero_velocities_within_two_periods(session):
    last = session["last_state"]
    got = session["robot"].got
    zero_twist = [t for t, m in got.cmd_vel if t > last and m.linear.x == 0.0
                  and m.linear.y == 0.0 and m.angular.z == 0.0]
    zero_joints = [t for t, m in got.joints if t > last and all(v == 0.0 for v in m.data)]
    assert zero_twist and zero_joints, "no zero command after the states stopped"
    delay = max(zero_twist[0], zero_joints[0]) - last
    print(f"\nzero velocities {delay * 1e3:.2f} ms after the last state (2 periods: "
          f"{2 * PERIOD * 1e3:.0f} ms)")
    stale = [m for t, m in got.status if t > last and m.level == 2 and "stale" in m.message]
    assert stale, "the status never said the inputs were stale"
    assert "joint_states" in stale[0].message
    if not deadlines_judged(session):
        return
    # the node zeroes them the moment the last state is two periods old (its own clock), woken
    # within 2 ms of it (CI's machine, loaded by the checks beside the test, once woke it 1.1 ms
    # late) ...
    age_ms = float(re.search(r"joint_states \(([0-9.]+) ms old\)", stale[0].message).group(1))
    assert 2 * PERIOD * 1e3 < age_ms <= 2 * PERIOD * 1e3 + 2.0, stale[0].message
    # ... and the robot has them within the two periods and both ways' transport (3 ms)
    assert delay <= 2 * PERIOD + 3e-3


def test_every_message_decodes_in_an_independent_reader(session):
    got = session["robot"].got
    names = session["names"]
    assert len(got.cmd_vel) >= SECONDS * RATE and len(got.joints) >= SECONDS * RATE
    for _, m in got.joints:
        assert len(m.data) == len(names) and all(math.isfinite(v) for v in m.data)
    for _, m in got.cmd_vel:
        assert all(math.isfinite(v) for v in (m.linear.x, m.linear.y, m.angular.z))
        assert m.linear.z == 0.0 and m.angular.x == 0.0 and m.angular.y == 0.0
    ok = [m for _, m in got.status if m.level in (0, 1)]
    assert ok, "no status of a filtered step"
    keys = {kv.key: kv.value for kv in ok[-1].values}
    for k in ("region", "regions", "min_barrier", "active_constraints", "qp_status"):
        assert k in keys, keys
    assert keys["qp_status"] == "Optimal" and float(keys["min_barrier"]) >= 0.0
    assert got.markers, "no regions on /safe_mra/regions"
    markers = got.markers[-1][1].markers
    regions = int(keys["regions"])
    assert markers[0].action == 3 and len(markers) == regions + 1
    for mk in markers[1:]:
        assert mk.header.frame_id == "odom"
        q = mk.pose.orientation
        assert abs(q.x ** 2 + q.y ** 2 + q.z ** 2 + q.w ** 2 - 1.0) < 1e-9
        if mk.type == 2:  # an ellipsoid: a scaled sphere
            assert min(mk.scale.x, mk.scale.y, mk.scale.z) > 0.0
        else:  # a polytope: its edges, as pairs of points
            assert mk.type == 5 and len(mk.points) >= 24 and len(mk.points) % 2 == 0
