"""A simulated mobile manipulator on Cyclone DDS, speaking ROS 2's topics and types: it
publishes /joint_states and /odom, integrates the velocities it is commanded on /cmd_vel and
/joint_velocity_controller/commands, and drives a nominal of its own on safe-mra's nominal
topics. Sampled-data: at every period it publishes its state, waits (briefly) for the command
that state causes, and holds that command for the period, so its motion is exactly the one the
filter certified; the record (trajectory.csv's columns) is what `safe-mra verify` checks.

Only loopback is addressed: run it in a network namespace of its own (`unshare -n`)."""

import math
import os
import time
from dataclasses import dataclass, field

# re-announce this participant every second (Cyclone's default is 30 s): the node, started
# first, then finds the robot at once instead of at the next announcement
os.environ.setdefault(
    "CYCLONEDDS_URI",
    "<CycloneDDS><Domain><Discovery><SPDPInterval>1s</SPDPInterval></Discovery></Domain></CycloneDDS>",
)

from cyclonedds.core import (  # noqa: E402
    InstanceState, Policy, Qos, ReadCondition, SampleState, ViewState, WaitSet)
from cyclonedds.domain import DomainParticipant  # noqa: E402
from cyclonedds.pub import DataWriter  # noqa: E402
from cyclonedds.sub import DataReader  # noqa: E402
from cyclonedds.topic import Topic  # noqa: E402
from cyclonedds.util import duration  # noqa: E402

import ros_types as rt  # noqa: E402


def yaw_quaternion(yaw):
    return rt.Quaternion(x=0.0, y=0.0, z=math.sin(yaw / 2), w=math.cos(yaw / 2))


def stamp(t):
    sec = int(t)
    return rt.Time(sec=sec, nanosec=int((t - sec) * 1e9))


@dataclass
class Received:
    """Every command and status received, with the robot's clock at reception."""

    cmd_vel: list = field(default_factory=list)
    joints: list = field(default_factory=list)
    status: list = field(default_factory=list)
    markers: list = field(default_factory=list)


class Robot:
    """The robot's state: base (x, y, z), yaw, and the arm's joints by name."""

    def __init__(self, base, yaw, joint_names, joints, domain=0):
        self.base = list(base)
        self.yaw = yaw
        self.names = list(joint_names)
        self.q = list(joints)
        dp = DomainParticipant(domain)
        self.dp = dp
        reliable = Qos(Policy.Reliability.Reliable(duration(milliseconds=10)),
                       Policy.History.KeepLast(50))
        latched = Qos(Policy.Reliability.Reliable(duration(milliseconds=10)),
                      Policy.Durability.TransientLocal, Policy.History.KeepLast(1))

        def w(name, ty):
            return DataWriter(dp, Topic(dp, "rt" + name, ty), qos=reliable)

        def r(name, ty, qos=reliable):
            return DataReader(dp, Topic(dp, "rt" + name, ty), qos=qos)

        self.js_w = w("/joint_states", rt.JointState)
        self.odom_w = w("/odom", rt.Odometry)
        self.nom_twist_w = w("/safe_mra/nominal/cmd_vel", rt.Twist)
        self.nom_joints_w = w("/safe_mra/nominal/joint_velocities", rt.Float64MultiArray)
        self.points_w = w("/points", rt.PointCloud2)
        self.cmd_r = r("/cmd_vel", rt.Twist)
        self.joint_cmd_r = r("/joint_velocity_controller/commands", rt.Float64MultiArray)
        self.status_r = r("/safe_mra/status", rt.DiagnosticStatus)
        self.markers_r = r("/safe_mra/regions", rt.MarkerArray, latched)
        # a wait on either command topic, so the robot sleeps rather than spins
        self.waitset = WaitSet(dp)
        mask = SampleState.NotRead | ViewState.Any | InstanceState.Any
        for reader in (self.cmd_r, self.joint_cmd_r):
            self.waitset.attach(ReadCondition(reader, mask))
        self.got = Received()
        # the command in force: base twist (body frame) and joint rates
        self.twist = rt.Twist()
        self.rates = [0.0] * len(self.q)

    def publish_state(self, t):
        """The joint state, then the odometry: returns when the joint state was written (what
        the node answers; it takes the newest odometry it has, a period old at most)."""
        h = rt.Header(stamp=stamp(t), frame_id="odom")
        js = rt.JointState(header=h, name=self.names, position=list(self.q), velocity=[],
                           effort=[])
        odom = rt.Odometry(header=h, child_frame_id="base_link")
        odom.pose.pose.position = rt.Point(x=self.base[0], y=self.base[1], z=self.base[2])
        odom.pose.pose.orientation = yaw_quaternion(self.yaw)
        sent = time.perf_counter()
        self.js_w.write(js)
        self.odom_w.write(odom)
        return sent

    def publish_cloud(self, t, points):
        """A sensor's cloud (world frame): x, y, z as little-endian FLOAT32, 16-byte points."""
        import struct
        data = b"".join(struct.pack("<fffxxxx", *p) for p in points)
        fields = [rt.PointField(name=n, offset=4 * k, datatype=7, count=1)
                  for k, n in enumerate("xyz")]
        self.points_w.write(rt.PointCloud2(
            header=rt.Header(stamp=stamp(t), frame_id="odom"), height=1, width=len(points),
            fields=fields, is_bigendian=False, point_step=16, row_step=16 * len(points),
            data=list(data), is_dense=True))

    def publish_nominal(self, twist, rates):
        self.nom_twist_w.write(twist)
        self.nom_joints_w.write(rt.Float64MultiArray(data=list(rates)))

    def _take_commands(self, now):
        """The commands that arrived: whether a twist and whether joint rates came."""
        twist = joints = False
        for s in self.cmd_r.take(100):
            self.got.cmd_vel.append((now, s))
            self.twist = s
            twist = True
        for s in self.joint_cmd_r.take(100):
            self.got.joints.append((now, s))
            if len(s.data) == len(self.rates):
                self.rates = list(s.data)
            joints = True
        return twist, joints

    def take(self, now):
        """Everything that arrived; whether a new command (both topics) is in."""
        twist, joints = self._take_commands(now)
        for s in self.status_r.take(100):
            self.got.status.append((now, s))
        for s in self.markers_r.take(10):
            self.got.markers.append((now, s))
        return twist and joints

    def wait_command(self, deadline, since=None):
        """Waits until a new command is in or `deadline` (perf_counter) passes: the time from
        `since` (default: now) to its arrival, or None."""
        t0 = time.perf_counter() if since is None else since
        twist = joints = False
        while True:
            now = time.perf_counter()
            t, j = self._take_commands(now)
            twist, joints = twist or t, joints or j
            if twist and joints:
                return now - t0
            if now >= deadline:
                return None
            self.waitset.wait(int((deadline - now) * 1e9))

    def world_velocity(self):
        """The base's velocity in the world, from the body-frame twist at the current yaw."""
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        lx, ly = self.twist.linear.x, self.twist.linear.y
        return c * lx - s * ly, s * lx + c * ly, self.twist.angular.z

    def integrate(self, vx, vy, wz, dt):
        self.base[0] += vx * dt
        self.base[1] += vy * dt
        self.yaw += wz * dt
        self.q = [q + r * dt for q, r in zip(self.q, self.rates)]
