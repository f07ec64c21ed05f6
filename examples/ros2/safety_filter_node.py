"""A ROS 2 (rclpy) node that puts safe_mra's CBF-QP between a controller and a mobile
manipulator. UNTESTED HERE: ROS 2 cannot be installed on the machine this project is built on
(Debian ships only ROS 1); the safe_mra calls are the ones examples/python/closed_loop.py runs
in CI. Adapt the topic names and the robot to yours.

    pip install ./crates/py            # into the Python your ROS 2 uses
    python3 examples/ros2/safety_filter_node.py --ros-args \
        -p urdf:=/path/robot.urdf -p base_link:=base_footprint -p tip_link:=arm_7_link \
        -p regions:=/path/regions.json

Subscribes
  /joint_states (sensor_msgs/JointState)          the arm's joint positions, by name
  /odom (nav_msgs/Odometry)                        the base's x, y, yaw
  /cmd_nominal (std_msgs/Float64MultiArray)        the controller's input u = (vx, vy, wz, q_dot...)
Publishes
  /cmd_safe (std_msgs/Float64MultiArray)           the filtered input (the stop, zeros, when the
                                                   QP is infeasible)

The safe set is the ellipsoid of the route region the robot is in, from a `safe-mra regions
... --json` file (`regions[k].ellipsoid.center` and `.matrix`); a real system switches regions
as Algorithm 1 does (transition states, eq. 8) or runs `safe-mra run` offline and follows it.
Alternatively, without the Python package, start `safe-mra filter --stream` once and write one
JSON request per line to its stdin: the answer comes back on one line, flushed.
"""

import json
import math

import numpy as np
import rclpy
from nav_msgs.msg import Odometry
from rclpy.node import Node
from sensor_msgs.msg import JointState
from std_msgs.msg import Float64MultiArray

import safe_mra


class SafetyFilterNode(Node):
    def __init__(self):
        super().__init__("safe_mra_filter")
        urdf = self.declare_parameter("urdf", "").value
        base_link = self.declare_parameter("base_link", "base_footprint").value
        tip_link = self.declare_parameter("tip_link", "").value
        regions = self.declare_parameter("regions", "").value
        self.z = self.declare_parameter("base_height", 0.0).value
        self.robot = safe_mra.Robot.from_urdf(urdf, base_link, tip_link, base="holonomic_yaw")
        self.filter = safe_mra.SafetyFilter(self.robot, alpha=1.0, margin=0.002)
        with open(regions) as f:
            region = json.load(f)["regions"][0]["ellipsoid"]
        self.center = np.array(region["center"])
        self.matrix = np.array(region["matrix"])
        # q = (x, y, z, base_yaw, joints...) in the robot's joint order
        self.names = self.robot.joint_names[1:]
        self.q = np.zeros(self.robot.n_q)
        self.q[2] = self.z
        self.have_odom = self.have_joints = False
        self.create_subscription(JointState, "/joint_states", self.on_joints, 10)
        self.create_subscription(Odometry, "/odom", self.on_odom, 10)
        self.create_subscription(Float64MultiArray, "/cmd_nominal", self.on_nominal, 10)
        self.pub = self.create_publisher(Float64MultiArray, "/cmd_safe", 10)

    def on_joints(self, msg):
        pos = dict(zip(msg.name, msg.position))
        for i, name in enumerate(self.names):
            if name in pos:
                self.q[4 + i] = pos[name]
        self.have_joints = True

    def on_odom(self, msg):
        p, o = msg.pose.pose.position, msg.pose.pose.orientation
        self.q[0], self.q[1] = p.x, p.y
        self.q[3] = math.atan2(2 * (o.w * o.z + o.x * o.y), 1 - 2 * (o.y * o.y + o.z * o.z))
        self.have_odom = True

    def on_nominal(self, msg):
        nominal = np.asarray(msg.data, dtype=float)
        if not (self.have_odom and self.have_joints) or nominal.shape != (self.robot.n_inputs,):
            u = np.zeros(self.robot.n_inputs)  # no state yet, or a malformed command: stop
        else:
            # the filter's inputs: world-frame base velocity (x, y), then yaw rate and joints
            res = self.filter.filter(self.q, nominal, self.center, self.matrix)
            u = res.u
            if res.status != "optimal":
                self.get_logger().warn(f"safety filter: {res.status}; stopping")
        self.pub.publish(Float64MultiArray(data=list(u)))


def main():
    rclpy.init()
    node = SafetyFilterNode()
    try:
        rclpy.spin(node)
    finally:
        node.destroy_node()
        rclpy.shutdown()


if __name__ == "__main__":
    main()
