//! The node's loop: the newest joint state, with the odometry and the nominal received before
//! it, goes through the filter ([`safe_mra::online::OnlineFilter`]) the moment it arrives, and
//! the command goes out at once (the latency is one filter step plus DDS). A watchdog zeroes
//! the commands when the inputs go stale.
//!
//! # Topics (each remappable with `--ros-args -r from:=to`)
//! | in/out | topic | type |
//! |---|---|---|
//! | in | `/joint_states` | sensor_msgs/JointState |
//! | in | `/odom` (moving bases) | nav_msgs/Odometry |
//! | in | `/safe_mra/nominal/cmd_vel` | geometry_msgs/Twist |
//! | in | `/safe_mra/nominal/joint_velocities` | std_msgs/Float64MultiArray |
//! | in | `/points` (optional) | sensor_msgs/PointCloud2, in the world frame |
//! | out | `/cmd_vel` (moving bases) | geometry_msgs/Twist |
//! | out | `/joint_velocity_controller/commands` | std_msgs/Float64MultiArray |
//! | out | `/safe_mra/status` | diagnostic_msgs/DiagnosticStatus |
//! | out | `/safe_mra/regions` (transient local) | visualization_msgs/MarkerArray |
//!
//! Subscriptions are best effort (they match reliable and best-effort publishers alike);
//! commands and status are reliable, never blocking the loop (a full send window drops the
//! sample rather than wait), volatile, depth 10.
//!
//! # Fail closed
//! Zero velocities, and the reason on the status topic (level ERROR), when the joint states or
//! the odometry are older than two periods (by the node's clock at reception: no clock
//! synchronization with the robot is assumed), when a message lacks a joint or holds a
//! non-finite value, and whenever the filter refuses a step ([`safe_mra::online::Refusal`]).
//! A nominal older than `nominal_timeout` counts as zero (the planner went quiet: stop).
//! A cloud on `/points` whose voxels may meet a safe set of the route stops the robot (level
//! ERROR, "regrowing") while the route is regrown in the background from where the robot is,
//! around the scenario's obstacles and the cloud's ([`Problem::with_boxes`]); the new route
//! replaces the old when it is ready. A cloud whose voxels meet none of the sets changes
//! nothing (the sets are still obstacle-free); a cloud in another frame than `--frame` stops
//! the robot until one in the right frame comes (the node does not read tf).
//!
//! Each command is certified for three periods: the two the watchdog waits and one for the
//! state's age and the transport.

use crate::bridge::Layout;
use crate::msg::{
    DiagnosticStatus, Float64MultiArray, JointState, KeyValue, MarkerArray, Odometry, PointCloud2,
    Twist,
};
use crate::remap::RosArgs;
use ros2_client::dds::rustdds::mio1::{Events, Interest, Poll, Token};
use ros2_client::qos::{Durability, History, WhenFull};
use ros2_client::{
    Context, ContextOptions, MessageTypeName, Name, Node, NodeName, NodeOptions, Publisher,
    QosProfile, Subscription,
};
use safe_mra::geometry::Vector;
use safe_mra::kinematics::Config;
use safe_mra::online::OnlineFilter;
use safe_mra::scenario::Problem;
use std::sync::mpsc::Receiver;
use std::time::{Duration, Instant};

/// The topics, before remapping.
pub mod topics {
    /// Joint positions in.
    pub const JOINT_STATES: &str = "/joint_states";
    /// The base's pose in.
    pub const ODOM: &str = "/odom";
    /// The nominal base velocity in.
    pub const NOMINAL_CMD_VEL: &str = "/safe_mra/nominal/cmd_vel";
    /// The nominal joint velocities in.
    pub const NOMINAL_JOINTS: &str = "/safe_mra/nominal/joint_velocities";
    /// The filtered base velocity out.
    pub const CMD_VEL: &str = "/cmd_vel";
    /// The filtered joint velocities out.
    pub const JOINT_COMMANDS: &str = "/joint_velocity_controller/commands";
    /// The status out.
    pub const STATUS: &str = "/safe_mra/status";
    /// The safe sets out.
    pub const REGIONS: &str = "/safe_mra/regions";
    /// A point cloud in (obstacles; the route regrown around them).
    pub const POINTS: &str = "/points";
}

/// How the node runs.
#[derive(Clone, Debug)]
pub struct Options {
    /// The control rate (Hz): the watchdog's period and the step guard's hold.
    pub rate: f64,
    /// Stop after this long (s), with zero commands and a summary on stdout; `None`: run until
    /// killed.
    pub duration: Option<f64>,
    /// The frame of the odometry's pose and of the markers (the scenario's world).
    pub frame: String,
    /// A nominal older than this (s) counts as zero.
    pub nominal_timeout: f64,
    /// Follow the scenario's own route (its proportional nominal) instead of the nominal
    /// topics.
    pub follow_route: bool,
    /// DDS domain (ROS_DOMAIN_ID).
    pub domain: u16,
    /// Run the loop and the DDS threads under SCHED_FIFO at this priority.
    pub realtime: Option<i32>,
    /// A cloud's voxel (m): every point an occupied cube of this side.
    pub voxel: f64,
    /// Remappings, node name and namespace.
    pub ros: RosArgs,
}

impl Options {
    /// Refuses a rate or timeout that is no rate or timeout.
    pub fn validate(&self) -> Result<(), String> {
        if !(self.rate > 0.0 && self.rate <= 10_000.0) {
            return Err(format!(
                "--rate must be in (0, 10000] Hz, got {}",
                self.rate
            ));
        }
        if !(self.nominal_timeout > 0.0 && self.nominal_timeout.is_finite()) {
            return Err(format!(
                "--nominal-timeout must be > 0 s, got {}",
                self.nominal_timeout
            ));
        }
        if self.realtime.is_some_and(|p| !(1..=99).contains(&p)) {
            return Err(format!(
                "--realtime {:?}: a SCHED_FIFO priority is 1 to 99",
                self.realtime
            ));
        }
        if !(self.voxel > 0.0 && self.voxel.is_finite()) {
            return Err(format!("--voxel must be > 0 m, got {}", self.voxel));
        }
        if self.duration.is_some_and(|d| !(d > 0.0 && d.is_finite())) {
            return Err(format!("--duration must be > 0 s, got {:?}", self.duration));
        }
        Ok(())
    }
}

/// What went wrong setting the node up.
#[derive(Debug)]
pub struct NodeError(pub String);

impl std::fmt::Display for NodeError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

fn ros<E: std::fmt::Debug>(what: &str) -> impl FnOnce(E) -> NodeError + '_ {
    move |e| NodeError(format!("{what}: {e:?}"))
}

/// What a run did (printed as JSON at the end of a `--duration` run).
#[derive(Clone, Debug, Default, serde::Serialize)]
pub struct RunSummary {
    /// Joint states filtered.
    pub steps: usize,
    /// Steps whose command the filter refused (zero).
    pub refused: usize,
    /// Watchdog periods that published zero for stale inputs.
    pub stale_periods: usize,
    /// Steps whose command the step guard scaled or stopped.
    pub guarded: usize,
    /// The smallest barrier over the steps.
    pub min_barrier: f64,
    /// From the wake-up on a joint state to its commands published (µs): median, 99th
    /// percentile, largest.
    pub latency_us: [f64; 3],
    /// The filter step alone (µs): median, 99th percentile, largest.
    pub step_us: [f64; 3],
    /// Routes regrown around a cloud.
    pub regrowths: usize,
    /// The time each took, from the cloud to the new route in force (ms).
    pub regrow_ms: Vec<f64>,
}

fn percentiles(v: &mut [f64]) -> [f64; 3] {
    if v.is_empty() {
        return [f64::NAN; 3];
    }
    v.sort_by(f64::total_cmp);
    let at = |q: f64| v[((v.len() - 1) as f64 * q).round() as usize];
    [at(0.5), at(0.99), v[v.len() - 1]]
}

/// Most latency samples kept (a day at 200 Hz would be 17 M; the first ones are enough).
const MAX_SAMPLES: usize = 1 << 20;

struct Ports {
    joint_states: Subscription<JointState>,
    odom: Subscription<Odometry>,
    nominal_twist: Subscription<Twist>,
    nominal_joints: Subscription<Float64MultiArray>,
    points: Subscription<PointCloud2>,
    cmd_vel: Publisher<Twist>,
    joint_commands: Publisher<Float64MultiArray>,
    status: Publisher<DiagnosticStatus>,
    regions: Publisher<MarkerArray>,
}

fn open(node: &mut Node, ros_args: &RosArgs) -> Result<Ports, NodeError> {
    let listen = QosProfile::subscription_default()
        .reliability_best_effort()
        .durability(Durability::Volatile)
        .history(History::KeepLast { depth: 10 });
    let talk = QosProfile::publisher_default()
        .reliability_reliable(WhenFull::Fail)
        .durability(Durability::Volatile)
        .history(History::KeepLast { depth: 10 });
    let latched = QosProfile::publisher_default()
        .reliability_reliable(WhenFull::Fail)
        .durability(Durability::TransientLocal)
        .history(History::KeepLast { depth: 1 });
    let topic = |node: &mut Node, name: &str, pkg: &str, ty: &str, qos: &QosProfile| {
        let resolved = ros_args.resolve(name);
        let n = Name::parse(&resolved).map_err(ros(name))?;
        node.create_topic(&n, MessageTypeName::new(pkg, ty), qos)
            .map_err(ros(name))
    };
    use topics::*;
    let t = topic(node, JOINT_STATES, "sensor_msgs", "JointState", &listen)?;
    let joint_states = node
        .create_subscription(&t, None)
        .map_err(ros(JOINT_STATES))?;
    let t = topic(node, ODOM, "nav_msgs", "Odometry", &listen)?;
    let odom = node.create_subscription(&t, None).map_err(ros(ODOM))?;
    let t = topic(node, NOMINAL_CMD_VEL, "geometry_msgs", "Twist", &listen)?;
    let nominal_twist = node
        .create_subscription(&t, None)
        .map_err(ros(NOMINAL_CMD_VEL))?;
    let t = topic(
        node,
        NOMINAL_JOINTS,
        "std_msgs",
        "Float64MultiArray",
        &listen,
    )?;
    let nominal_joints = node
        .create_subscription(&t, None)
        .map_err(ros(NOMINAL_JOINTS))?;
    let t = topic(node, POINTS, "sensor_msgs", "PointCloud2", &listen)?;
    let points = node.create_subscription(&t, None).map_err(ros(POINTS))?;
    let t = topic(node, CMD_VEL, "geometry_msgs", "Twist", &talk)?;
    let cmd_vel = node.create_publisher(&t, None).map_err(ros(CMD_VEL))?;
    let t = topic(node, JOINT_COMMANDS, "std_msgs", "Float64MultiArray", &talk)?;
    let joint_commands = node
        .create_publisher(&t, None)
        .map_err(ros(JOINT_COMMANDS))?;
    let t = topic(node, STATUS, "diagnostic_msgs", "DiagnosticStatus", &talk)?;
    let status = node.create_publisher(&t, None).map_err(ros(STATUS))?;
    let t = topic(node, REGIONS, "visualization_msgs", "MarkerArray", &latched)?;
    let regions = node.create_publisher(&t, None).map_err(ros(REGIONS))?;
    Ok(Ports {
        joint_states,
        odom,
        nominal_twist,
        nominal_joints,
        points,
        cmd_vel,
        joint_commands,
        status,
        regions,
    })
}

/// The newest sample of a topic and when it arrived.
struct Latest<M> {
    msg: Option<M>,
    at: Option<Instant>,
}

impl<M> Latest<M> {
    fn new() -> Self {
        Latest {
            msg: None,
            at: None,
        }
    }

    /// Takes everything that arrived, keeping the newest; whether anything did.
    fn drain(&mut self, sub: &Subscription<M>, now: Instant) -> bool
    where
        M: 'static + serde::de::DeserializeOwned,
    {
        let mut got = false;
        while let Ok(Some((m, _))) = sub.take() {
            self.msg = Some(m);
            got = true;
        }
        if got {
            self.at = Some(now);
        }
        got
    }

    fn age(&self, now: Instant) -> Option<Duration> {
        self.at.map(|t| now.saturating_duration_since(t))
    }

    /// The sample if it is at most `max` old.
    fn fresh(&self, now: Instant, max: Duration) -> Option<&M> {
        self.msg
            .as_ref()
            .filter(|_| self.age(now).is_some_and(|a| a <= max))
    }
}

/// The filter, the topics and the state of one run.
struct Loop<'a, const D: usize> {
    filter: OnlineFilter<D>,
    layout: Layout<D>,
    ports: Ports,
    opt: &'a Options,
    name: String,
    period: Duration,
    q: Config<D>,
    nominal: Vec<f64>,
    joints_out: Vec<f64>,
    joint_states: Latest<JointState>,
    odom: Latest<Odometry>,
    twist: Latest<Twist>,
    joint_rates: Latest<Float64MultiArray>,
    summary: RunSummary,
    latency: Vec<f64>,
    step_time: Vec<f64>,
    shown_region: usize,
    /// The route's markers (`None`: to be computed for a new route).
    markers: Option<MarkerArray>,
    /// The scenario as loaded: what a route is regrown from.
    base: Problem<D>,
    /// The plan in force: what a regrowth repairs.
    in_force: safe_mra::route::Plan<D>,
    started: Instant,
    hold: f64,
    /// The newest cloud's boxes, and whether a route is being regrown around them.
    boxes: Vec<(Vector<D>, Vector<D>)>,
    regrowing: Option<(Instant, Receiver<Regrown<D>>)>,
    /// A cloud that came while a route was being regrown: regrown around next.
    pending: bool,
    /// Why the robot is held still (a route being regrown, a cloud that cannot be placed).
    blocked: Option<String>,
    /// To the cloud worker, and its boxes back.
    clouds: std::sync::mpsc::Sender<PointCloud2>,
    boxes_in: Receiver<CloudBoxes<D>>,
}

/// The cloud worker: reads each cloud's points and voxelizes them into boxes within
/// `[lo, hi]`, the newest first (older ones waiting are dropped).
fn cloud_worker<const D: usize>(
    voxel: f64,
    lo: Vector<D>,
    hi: Vector<D>,
) -> (
    std::sync::mpsc::Sender<PointCloud2>,
    Receiver<CloudBoxes<D>>,
) {
    let (tx, rx) = std::sync::mpsc::channel::<PointCloud2>();
    let (btx, brx) = std::sync::mpsc::channel();
    std::thread::spawn(move || {
        crate::realtime::background();
        while let Ok(mut msg) = rx.recv() {
            while let Ok(newer) = rx.try_recv() {
                msg = newer;
            }
            let boxes = crate::cloud::points(&msg).and_then(|p| {
                safe_mra::scenario::live_cloud_boxes(&p, voxel, &lo, &hi).map_err(|e| e.to_string())
            });
            if btx.send(boxes).is_err() {
                break;
            }
        }
    });
    (tx, brx)
}

/// A cloud's boxes (lower and upper corners), or why it cannot be used.
type CloudBoxes<const D: usize> = Result<Vec<(Vector<D>, Vector<D>)>, String>;

/// A regrown route: the problem with the cloud's obstacles and its plan, or why not.
type Regrown<const D: usize> = Result<(Problem<D>, safe_mra::route::Plan<D>), String>;

impl<const D: usize> Loop<'_, D> {
    /// A cloud arrived: checked for its frame here, read and voxelized by the cloud worker
    /// (off the control loop: a large cloud must not delay a joint state's command).
    fn on_cloud(&mut self, msg: PointCloud2) {
        if !msg.header.frame_id.is_empty() && msg.header.frame_id != self.opt.frame {
            self.blocked = Some(format!(
                "a cloud in frame {:?}, not {:?}: its obstacles cannot be placed (the node does not read tf)",
                msg.header.frame_id, self.opt.frame
            ));
            return;
        }
        let _ = self.clouds.send(msg);
    }

    /// The cloud worker's boxes: a new route around them when they may meet a set of the route
    /// in force.
    fn poll_clouds(&mut self, now: Instant) {
        let mut newest = None;
        while let Ok(b) = self.boxes_in.try_recv() {
            newest = Some(b);
        }
        let boxes = match newest {
            None => return,
            Some(Err(e)) => {
                self.blocked = Some(format!("a cloud that cannot be used: {e}"));
                return;
            }
            Some(Ok(b)) => b,
        };
        if self
            .blocked
            .as_deref()
            .is_some_and(|b| b.starts_with("a cloud"))
        {
            self.blocked = None;
        }
        let same = boxes == self.boxes;
        self.boxes = boxes;
        if same && self.regrowing.is_none() {
            return;
        }
        let touches = self
            .boxes
            .iter()
            .any(|(lo, hi)| self.filter.sets().iter().any(|s| s.may_touch_box(lo, hi)));
        if !touches {
            return;
        }
        if self.regrowing.is_some() {
            self.pending = true;
            return;
        }
        self.regrow(now);
    }

    /// Regrows the route around the newest boxes from where the robot is, in the background;
    /// the robot is held still meanwhile.
    fn regrow(&mut self, now: Instant) {
        self.blocked = Some("regrowing the route around a cloud".to_string());
        let (tx, rx) = std::sync::mpsc::channel();
        let base = self.base.clone();
        let in_force = self.in_force.clone();
        let boxes = self.boxes.clone();
        let start = self.q.clone();
        std::thread::spawn(move || {
            crate::realtime::background();
            // the route ahead repaired where the boxes leave it, else planned anew
            let out = safe_mra::pipeline::regrowth::regrow_plan(&base, &in_force, &boxes, &start)
                .map(|(p, plan, _)| (p, plan))
                .map_err(|e| e.to_string());
            let _ = tx.send(out);
        });
        self.regrowing = Some((now, rx));
    }

    /// A regrown route, when one is ready, replaces the one in force.
    fn poll_regrowth(&mut self, now: Instant) {
        let Some((since, rx)) = &self.regrowing else {
            return;
        };
        let since = *since;
        let got = match rx.try_recv() {
            Ok(g) => g,
            Err(std::sync::mpsc::TryRecvError::Empty) => return,
            Err(std::sync::mpsc::TryRecvError::Disconnected) => {
                Err("the planner stopped without an answer".to_string())
            }
        };
        self.regrowing = None;
        match got.and_then(|(p, plan)| {
            OnlineFilter::new(&p, &plan, self.hold)
                .map(|f| (f, plan))
                .map_err(|e| e.to_string())
        }) {
            Ok((f, plan)) => {
                self.filter = f;
                self.in_force = plan;
                self.markers = None;
                self.blocked = None;
                self.summary.regrowths += 1;
                self.summary
                    .regrow_ms
                    .push(now.saturating_duration_since(since).as_secs_f64() * 1e3);
                self.publish_regions();
            }
            Err(e) => self.blocked = Some(format!("no route around the cloud: {e}")),
        }
        if self.pending {
            self.pending = false;
            self.regrow(now);
        }
    }

    fn publish_commands(&mut self, u_zero: bool, yaw: f64) {
        let twist = if u_zero {
            self.joints_out.clear();
            self.joints_out.resize(self.layout.arm_names().count(), 0.0);
            Twist::default()
        } else {
            self.layout
                .commands(self.filter.command(), yaw, &mut self.joints_out)
        };
        if self.layout.has_base() {
            let _ = self.ports.cmd_vel.publish(twist);
        }
        let _ = self.ports.joint_commands.publish(Float64MultiArray {
            data: self.joints_out.clone(),
            ..Default::default()
        });
    }

    fn status(&self, level: u8, message: String, values: Vec<(&str, String)>) {
        let _ = self.ports.status.publish(DiagnosticStatus {
            level,
            name: self.name.clone(),
            message,
            hardware_id: self.opt.frame.clone(),
            values: values
                .into_iter()
                .map(|(k, v)| KeyValue {
                    key: k.to_string(),
                    value: v,
                })
                .collect(),
        });
    }

    /// Zero velocities and why (level ERROR).
    fn stop(&mut self, why: String, stale: &str) {
        self.publish_commands(true, 0.0);
        self.status(
            2,
            why,
            vec![
                ("stale", stale.to_string()),
                ("region", self.filter.region().to_string()),
            ],
        );
    }

    /// Which inputs are older than two periods, with their ages.
    fn stale(&self, now: Instant) -> Option<String> {
        let limit = 2 * self.period;
        let mut out = Vec::new();
        let mut check = |name: &str, age: Option<Duration>| match age {
            None => out.push(format!("{name} (none yet)")),
            Some(a) if a > limit => out.push(format!("{name} ({:.1} ms old)", ms(a))),
            _ => {}
        };
        check(topics::JOINT_STATES, self.joint_states.age(now));
        if self.layout.has_base() {
            check(topics::ODOM, self.odom.age(now));
        }
        (!out.is_empty()).then(|| out.join(", "))
    }

    /// One filter step on the newest joint state.
    fn control(&mut self, woke: Instant) {
        if let Some(s) = self.stale(woke) {
            self.summary.stale_periods += 1;
            self.stop(format!("stale inputs: {s}"), &s);
            return;
        }
        let Some(js) = self.joint_states.msg.as_ref() else {
            return;
        };
        if let Some(why) = self.blocked.clone() {
            // the measured state still goes in, so a route is regrown from where the robot is
            let odom = self.odom.msg.as_ref().filter(|_| self.layout.has_base());
            let _ = self.layout.config(js, odom, &mut self.q);
            self.summary.refused += 1;
            self.stop(why, "");
            return;
        }
        let odom = self.odom.msg.as_ref().filter(|_| self.layout.has_base());
        if let Err(e) = self.layout.config(js, odom, &mut self.q) {
            self.summary.refused += 1;
            self.stop(e.to_string(), "");
            return;
        }
        let yaw = self.layout.yaw(&self.q);
        let fresh = Duration::from_secs_f64(self.opt.nominal_timeout);
        let nominal = if self.opt.follow_route {
            self.filter.route_nominal(&self.q, &mut self.nominal);
            Ok(())
        } else {
            let twist = self.twist.fresh(woke, fresh);
            let rates = self.joint_rates.fresh(woke, fresh);
            self.layout.nominal(twist, rates, yaw, &mut self.nominal)
        };
        if let Err(e) = nominal {
            self.summary.refused += 1;
            self.stop(e.to_string(), "");
            return;
        }
        // a scenario's moving obstacles move in the node's time, from its start
        self.filter
            .set_time(woke.saturating_duration_since(self.started).as_secs_f64());
        let t0 = Instant::now();
        let rep = self.filter.step(&self.q, &self.nominal);
        let step_us = t0.elapsed().as_secs_f64() * 1e6;
        self.publish_commands(rep.refusal.is_some(), yaw);
        let latency_us = woke.elapsed().as_secs_f64() * 1e6;
        self.summary.steps += 1;
        if self.latency.len() < MAX_SAMPLES {
            self.latency.push(latency_us);
            self.step_time.push(step_us);
        }
        if rep.min_barrier.is_finite() {
            self.summary.min_barrier = self.summary.min_barrier.min(rep.min_barrier);
        }
        let guarded = !matches!(rep.guard, safe_mra::control::StepOutcome::Full);
        self.summary.guarded += usize::from(guarded && rep.refusal.is_none());
        let (level, message) = match rep.refusal {
            Some(r) => {
                self.summary.refused += 1;
                (2, r.to_string())
            }
            None if guarded => (1, format!("step guard: {:?}", rep.guard)),
            None => (0, "ok".to_string()),
        };
        self.status(
            level,
            message,
            vec![
                ("region", rep.region.to_string()),
                ("regions", self.filter.sets().len().to_string()),
                ("min_barrier", format!("{:.6}", rep.min_barrier)),
                ("active_constraints", rep.active.to_string()),
                ("qp_status", format!("{:?}", rep.status)),
                ("guard", format!("{:?}", rep.guard)),
                ("step_us", format!("{step_us:.1}")),
                ("latency_us", format!("{latency_us:.1}")),
                ("stale", String::new()),
            ],
        );
        if rep.region != self.shown_region {
            self.publish_regions();
        }
    }

    /// The route's markers: their geometry computed when the route changes (vertex
    /// enumeration takes milliseconds), coloured for the set in force.
    fn publish_regions(&mut self) {
        self.shown_region = self.filter.region();
        let m = match self.markers.as_mut() {
            Some(m) => m,
            None => self.markers.insert(crate::markers::regions(
                self.filter.sets(),
                self.shown_region,
                &self.opt.frame,
            )),
        };
        crate::markers::highlight(m, self.shown_region);
        let _ = self.ports.regions.publish(m.clone());
    }
}

fn ms(d: Duration) -> f64 {
    d.as_secs_f64() * 1e3
}

/// Runs the node for `p` along `plan` until killed or `opt.duration` passes.
pub fn run<const D: usize>(
    p: &Problem<D>,
    plan: &safe_mra::route::Plan<D>,
    opt: &Options,
) -> Result<RunSummary, NodeError> {
    opt.validate().map_err(NodeError)?;
    let period = Duration::from_secs_f64(1.0 / opt.rate);
    let hold = 3.0 * period.as_secs_f64();
    let filter =
        OnlineFilter::new(p, plan, hold).map_err(|e| NodeError(format!("the filter: {e}")))?;
    // before the DDS participant, so its threads inherit the policy
    if let Some(prio) = opt.realtime {
        crate::realtime::fifo(prio).map_err(NodeError)?;
    }
    let context = Context::with_options(ContextOptions::new().domain_id(opt.domain))
        .map_err(ros("DDS participant"))?;
    let node_name = NodeName::new(&opt.ros.namespace, &opt.ros.node).map_err(ros("node name"))?;
    let mut node = context
        .new_node(
            node_name,
            NodeOptions::new()
                .enable_rosout(false)
                .start_parameter_services(false),
        )
        .map_err(ros("node"))?;
    let mut ports = open(&mut node, &opt.ros)?;
    let mut poll = Poll::new().map_err(ros("poll"))?;
    let reg = poll.registry();
    reg.register(&mut ports.joint_states, Token(0), Interest::READABLE)
        .map_err(ros("poll"))?;
    reg.register(&mut ports.odom, Token(1), Interest::READABLE)
        .map_err(ros("poll"))?;
    reg.register(&mut ports.nominal_twist, Token(2), Interest::READABLE)
        .map_err(ros("poll"))?;
    reg.register(&mut ports.nominal_joints, Token(3), Interest::READABLE)
        .map_err(ros("poll"))?;
    reg.register(&mut ports.points, Token(4), Interest::READABLE)
        .map_err(ros("poll"))?;
    let layout = Layout::new(&p.robot, &p.joint_names, &p.start);
    let m = layout.inputs();
    let (clouds, boxes_in) = cloud_worker(opt.voxel, p.scene.lower, p.scene.upper);
    let mut lp = Loop {
        filter,
        layout,
        ports,
        opt,
        name: format!(
            "{}/{}",
            opt.ros.namespace.trim_end_matches('/'),
            opt.ros.node
        ),
        period,
        q: p.start.clone(),
        nominal: vec![0.0; m],
        joints_out: Vec::new(),
        joint_states: Latest::new(),
        odom: Latest::new(),
        twist: Latest::new(),
        joint_rates: Latest::new(),
        summary: RunSummary {
            min_barrier: f64::INFINITY,
            ..Default::default()
        },
        latency: Vec::new(),
        step_time: Vec::new(),
        shown_region: usize::MAX,
        markers: None,
        base: p.clone(),
        in_force: plan.clone(),
        started: Instant::now(),
        hold,
        boxes: Vec::new(),
        regrowing: None,
        pending: false,
        blocked: None,
        clouds,
        boxes_in,
    };
    lp.publish_regions();
    let stop = std::sync::Arc::new(std::sync::atomic::AtomicBool::new(false));
    {
        let stop = stop.clone();
        ctrlc::set_handler(move || stop.store(true, std::sync::atomic::Ordering::SeqCst))
            .map_err(ros("signal handler"))?;
    }
    let start = Instant::now();
    let end = opt.duration.map(|d| start + Duration::from_secs_f64(d));
    let mut tick = start + period;
    let mut regions_at = start + Duration::from_secs(1);
    let mut events = Events::with_capacity(16);
    loop {
        let now = Instant::now();
        if end.is_some_and(|e| now >= e) || stop.load(std::sync::atomic::Ordering::SeqCst) {
            break;
        }
        // wake at the watchdog's tick, or when the newest joint state turns stale
        let mut wake = tick;
        if let Some(t) = lp.joint_states.at {
            let stale_at = t + 2 * period + Duration::from_micros(50);
            if stale_at > now {
                wake = wake.min(stale_at);
            }
        }
        if let Some(e) = end {
            wake = wake.min(e);
        }
        let timeout = wake.saturating_duration_since(now);
        match poll.poll(&mut events, Some(timeout)) {
            // a signal (the shutdown handler's) interrupts the wait: the loop checks it above
            Err(e) if e.kind() == std::io::ErrorKind::Interrupted => continue,
            other => other.map_err(ros("poll"))?,
        }
        let woke = Instant::now();
        // the odometry and the nominals first, so the step uses the newest of each
        lp.odom.drain(&lp.ports.odom, woke);
        lp.twist.drain(&lp.ports.nominal_twist, woke);
        lp.joint_rates.drain(&lp.ports.nominal_joints, woke);
        if lp.joint_states.drain(&lp.ports.joint_states, woke) {
            lp.control(woke);
            tick = woke + period;
        } else if woke >= wake {
            // no joint state for a period: stale ones get zero velocities
            if let Some(s) = lp.stale(woke) {
                lp.summary.stale_periods += 1;
                lp.stop(format!("stale inputs: {s}"), &s);
            }
            tick = woke + period;
        }
        // clouds after the joint state's command: a large one must not delay it
        let mut cloud = Latest::new();
        if cloud.drain(&lp.ports.points, woke)
            && let Some(c) = cloud.msg.take()
        {
            lp.on_cloud(c);
        }
        lp.poll_clouds(woke);
        lp.poll_regrowth(woke);
        if woke >= regions_at {
            lp.publish_regions();
            regions_at = woke + Duration::from_secs(1);
        }
    }
    lp.publish_commands(true, 0.0);
    lp.status(2, "stopped: the node is shutting down".into(), vec![]);
    let mut s = lp.summary;
    s.latency_us = percentiles(&mut lp.latency);
    s.step_us = percentiles(&mut lp.step_time);
    Ok(s)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn percentiles_of_a_sample() {
        let mut v: Vec<f64> = (1..=100).rev().map(f64::from).collect();
        assert_eq!(percentiles(&mut v), [51.0, 99.0, 100.0]);
        assert!(percentiles(&mut []).iter().all(|x| x.is_nan()));
    }

    #[test]
    fn a_sample_is_fresh_for_its_timeout_only() {
        let mut l = Latest::<u8>::new();
        let t = Instant::now();
        assert!(l.fresh(t, Duration::from_millis(10)).is_none(), "none yet");
        l.msg = Some(1);
        l.at = Some(t);
        assert_eq!(
            l.fresh(t + Duration::from_millis(10), Duration::from_millis(10)),
            Some(&1)
        );
        assert!(
            l.fresh(t + Duration::from_millis(11), Duration::from_millis(10))
                .is_none()
        );
    }
}
