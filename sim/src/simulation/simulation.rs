//! [`Simulation`]: world, robot, route, odometry and sensors of one trial, one control step at a time.

use super::StepStatus;
use super::events::{Kidnap, kidnaps};
use super::sensors::{SensorSuite, gas_concentration};
use crate::config::{OdometryConfig, RouteConfig, SimConfig, TruthMode, WorldConfig};
use crate::robot::{Drive, Robot, step_robots};
use crate::route::Route;
use crate::sensor::{MeanderingPlume, Odometry};
use crate::worlds::{FIELD_BOUNDS_MARGIN, build_layout, grow_bounds};
use crate::{SimError, World};
use std::sync::Arc;
use swarmslam_core::{
    Control, MotionModel, Point2, Pose2, ScanLayout, SensorFrame, SimRng, stream_rng,
};

/// One trial of the physical side: builds the world, the robot, its route and its sensors from a
/// [`SimConfig`], then advances one control step per [`Simulation::step`].
///
/// Each step: the route's controller runs on the true (sensor) pose, or the caller's command is
/// used; the command is limited to the robot's range; the robot moves ([`step_robots`] with this
/// one robot: `n = dt_controls · physics_hz` physics steps of the world, each applying its actuator
/// forces and then stepping the physics once, or one step of the kinematic truth);
/// scripted events (kidnaps) apply; a meandering plume advances one step
/// (docs/models.md#meandering-plume); then the odometry and the sensors due this step fill the
/// [`SensorFrame`]. Sensors fire on integer step counters (D2) and measure from the sensor pose
/// [`Simulation::sensor_pose`], the truth composed with the mount offset `sensors.offset`.
///
/// Random streams, all from the trial seed `s`: `(s, "world/robot")` actuator noise (stride errors,
/// slip, oil current), `(s, "world/odometry")`, `(s, "world/landmarks")`, `(s, "world/lidar")`,
/// `(s, "world/methane")`, and for a meandering plume `(s, "world/plume")` (the wind direction;
/// the steady plume draws nothing). Two simulations with the same config and seed produce
/// bit-identical frames and truths; a new trial (a new seed) is a new `Simulation`, so the
/// plume's state starts afresh with it.
///
/// ```
/// use swarmslam_sim::config::*;
/// use swarmslam_sim::{Simulation, StepStatus};
/// let cfg: SimConfig = toml::from_str(r#"
///     truth = "kinematic"
///     [robot]
///     kind = "bicycle"
///     [world]
///     kind = "landmark_field"
///     landmarks = [[10.0, 5.0]]
///     [route]
///     kind = "waypoints"
///     points = [[0.0, 0.0], [20.0, 0.0]]
/// "#).unwrap();
/// let mut sim = Simulation::new(&cfg, 7).unwrap();
/// while sim.step(None) == StepStatus::Running {}
/// assert!((sim.truth().x - 20.0).abs() < 1.0);
/// ```
pub struct Simulation {
    world: World,
    robot: Robot,
    route: Route,
    truth_mode: TruthMode,
    odometry: Odometry,
    sensors: SensorSuite,
    /// The plume's time-varying state, if the world's plume meanders.
    meander: Option<MeanderingPlume>,
    kidnaps: Vec<Kidnap>,
    next_kidnap: usize,
    frame: SensorFrame,
    truth: Pose2,
    /// The sensor mount `(l_x, l_y, l_θ)` in the robot frame.
    offset: Pose2,
    initial: Pose2,
    dt: f64,
    substeps: u32,
    max_steps: u64,
    steps: u64,
    done: Option<StepStatus>,
    rng_odometry: SimRng,
}

impl Simulation {
    /// Builds trial `trial_seed` of `cfg`, which is validated first ([`SimConfig::validate`]):
    /// the builders below trust it.
    ///
    /// # Errors
    /// [`SimError`] naming the scenario key of the first invalid value (timing, world, robot,
    /// route, sensors, events), or of values that contradict each other.
    pub fn new(cfg: &SimConfig, trial_seed: u64) -> Result<Self, SimError> {
        cfg.validate()?;
        let t = &cfg.timing;
        let (dt, hz, max_time) = (t.dt_controls, t.physics_hz, t.max_time);
        let per_step = dt * hz;
        let substeps = match cfg.truth {
            // A whole number ≥ 1 (validated).
            TruthMode::Physics => per_step.round() as u32,
            // Only movers are stepped in kinematic mode, at the nearest whole rate.
            TruthMode::Kinematic => (per_step.round().max(1.0)).min(f64::from(u32::MAX)) as u32,
        };
        let start = Pose2::new(
            cfg.start.position[0],
            cfg.start.position[1],
            cfg.start.heading_deg.to_radians(),
        );

        let mut layout = build_layout(&cfg.world)?;
        let drive = Drive::from_config(&cfg.robot, layout.oil.as_ref());
        let route = Route::from_config(&cfg.route, &drive, dt)?;
        if let WorldConfig::LandmarkField(f) = &cfg.world
            && f.bounds.is_none()
        {
            let mut pts = route.waypoints().to_vec();
            pts.push(start.position());
            if let RouteConfig::Circle { center, radius, .. } = &cfg.route {
                let c = Point2::new(center[0], center[1]);
                let r = Point2::new(*radius, *radius);
                pts.extend([c - r, c + r]);
            }
            grow_bounds(&mut layout, &pts, FIELD_BOUNDS_MARGIN);
        }

        let world_hz = match cfg.truth {
            TruthMode::Physics => hz,
            TruthMode::Kinematic => f64::from(substeps) / dt,
        };
        let mut world = World::new(layout, world_hz);
        let rng_robot = stream_rng(trial_seed, "world/robot");
        let robot = Robot::new(drive, cfg.truth, &mut world, &start, dt, rng_robot);
        world.sync_queries();
        let odometry = Odometry::new(&cfg.sensors.odometry);
        let sensors = SensorSuite::new(&cfg.sensors, cfg.truth, &world, dt, trial_seed);
        let meander = world.layout.plume.as_ref().and_then(|p| {
            MeanderingPlume::new(
                p,
                world.layout.bounds,
                dt,
                stream_rng(trial_seed, "world/plume"),
            )
        });
        let initial = robot.sensor_pose(&world);
        Ok(Self {
            kidnaps: kidnaps(&cfg.events, dt),
            next_kidnap: 0,
            frame: SensorFrame {
                dt,
                ..SensorFrame::default()
            },
            truth: initial,
            offset: cfg.sensors.offset.pose(),
            initial,
            dt,
            substeps,
            max_steps: ((max_time / dt - 1e-9).ceil() as u64).max(1),
            steps: 0,
            done: None,
            rng_odometry: stream_rng(trial_seed, "world/odometry"),
            truth_mode: cfg.truth,
            world,
            robot,
            route,
            odometry,
            sensors,
            meander,
        })
    }

    /// Advances one control step. `command` (native units: `(V, G)` for the bicycle, `(v, ω)`
    /// otherwise; limited to the robot's range, non-finite parts read as 0) replaces the route's
    /// controller for this step when given; an external route with no command stops the robot
    /// (command 0). After the episode has ended it does nothing and returns the same status.
    pub fn step(&mut self, command: Option<Control>) -> StepStatus {
        if let Some(status) = self.done {
            return status;
        }
        let (u, last) = match command {
            Some(c) => (c, false),
            None => match self.route.next(&self.truth) {
                Some(r) => (r.command, r.last),
                None => (Control::default(), false),
            },
        };
        let u = self.robot.limit_command(u);
        step_robots(&mut self.world, &mut [&mut self.robot], &[u], self.substeps);
        let k = self.steps;
        self.steps += 1;
        while let Some(kid) = self.kidnaps.get(self.next_kidnap)
            && kid.step <= k
        {
            let to = kid.to;
            self.robot.teleport(&mut self.world, &to);
            self.next_kidnap += 1;
        }
        self.truth = self.robot.sensor_pose(&self.world);
        if let Some(m) = &mut self.meander {
            m.advance();
        }

        self.frame.step = k;
        self.frame.t = self.time();
        self.frame.dt = self.dt;
        self.frame.control = self
            .odometry
            .measure(self.robot.reported(), &mut self.rng_odometry);
        let exclude = self.robot.body_handle();
        let sensor = self.sensor_pose();
        self.sensors.fill(
            &mut self.frame,
            &self.world,
            self.meander.as_ref(),
            &sensor,
            exclude,
            k,
        );

        let status = if last {
            StepStatus::RouteComplete
        } else if self.steps >= self.max_steps {
            StepStatus::TimeLimit
        } else {
            StepStatus::Running
        };
        if status.is_terminal() {
            self.done = Some(status);
        }
        status
    }

    /// This step's noisy control and measurements (a default frame before the first step).
    pub fn frame(&self) -> &SensorFrame {
        &self.frame
    }

    /// The ground-truth robot pose at the end of the last step (the initial pose before it): the
    /// reference point (front axle for the bicycle, body centre otherwise) with the quadruped's
    /// gait sway and yaw wobble. With a zero `sensors.offset` (the default) this is also the
    /// sensor pose.
    pub fn truth(&self) -> Pose2 {
        self.truth
    }

    /// The sensor mount offset `(l_x, l_y, l_θ)` (metres, radians) in the robot frame
    /// (`sensors.offset`, docs/models.md#frames-poses-and-angles). Estimators compose it into their observation
    /// models: `h(x ⊕ offset, m)`.
    pub fn sensor_offset(&self) -> Pose2 {
        self.offset
    }

    /// The ground-truth sensor pose `truth() ⊕ sensor_offset()` the lidar, landmark detector and
    /// methane sensor measured from at the end of the last step; with a zero offset, the truth
    /// itself, bit for bit.
    pub fn sensor_pose(&self) -> Pose2 {
        if self.offset == Pose2::default() {
            self.truth
        } else {
            self.truth.compose(&self.offset)
        }
    }

    /// Simulated time at the end of the last step, seconds.
    pub fn time(&self) -> f64 {
        self.steps as f64 * self.dt
    }

    /// Control steps completed so far (the index the next step's frame will carry).
    pub fn step_index(&self) -> u64 {
        self.steps
    }

    /// Whether the episode has ended (route complete or time limit).
    pub fn is_done(&self) -> bool {
        self.done.is_some()
    }

    /// The terminal status, once the episode has ended.
    pub fn status(&self) -> StepStatus {
        self.done.unwrap_or(StepStatus::Running)
    }

    /// The world (layout, landmarks, Rapier state).
    pub fn world(&self) -> &World {
        &self.world
    }

    /// The robot.
    pub fn robot(&self) -> &Robot {
        &self.robot
    }

    /// The route.
    pub fn route(&self) -> &Route {
        &self.route
    }

    /// Where the truth comes from.
    pub fn truth_mode(&self) -> TruthMode {
        self.truth_mode
    }

    /// The ground-truth robot pose ([`Self::truth`]) at t = 0, the estimators' shared initial pose.
    pub fn initial_pose(&self) -> Pose2 {
        self.initial
    }

    /// The filter-form motion model: `Bicycle { wheelbase }` or `Unicycle`.
    pub fn motion_model(&self) -> MotionModel {
        self.robot.drive().motion_model()
    }

    /// The control step, seconds.
    pub fn dt(&self) -> f64 {
        self.dt
    }

    /// The odometry noise (the estimators' default Q).
    pub fn odometry_noise(&self) -> &OdometryConfig {
        self.odometry.config()
    }

    /// `(max_range, fov_rad, sigma_r, sigma_b_rad)` of the landmark detector, if any.
    pub fn landmark_spec(&self) -> Option<(f64, f64, f64, f64)> {
        self.sensors.landmark_spec()
    }

    /// The lidar's beam layout, if any.
    pub fn lidar_layout(&self) -> Option<Arc<ScanLayout>> {
        self.sensors.lidar_layout()
    }

    /// Distinct obstacles (static or moving) the robot touched during the last step (0 with
    /// kinematic truth).
    pub fn collisions_this_step(&self) -> u32 {
        self.robot.collisions()
    }

    /// `(v_max, w_max)` of commands, native units (w: steering angle rad for the bicycle, yaw
    /// rate rad/s otherwise).
    pub fn command_limits(&self) -> (f64, f64) {
        self.robot.drive().command_limits()
    }

    /// The methane leak's source, if the world has a plume.
    pub fn methane_source(&self) -> Option<Point2> {
        self.world.layout.plume.as_ref().map(|p| p.source)
    }

    /// The true methane concentration at `p` now, mg/m³ (what the methane sensor samples before
    /// its noise): the meandering plume at the end of the last step (at t = 0 before it), else
    /// the steady plume, else 0 without a leak.
    pub fn methane_concentration(&self, p: Point2) -> f64 {
        gas_concentration(&self.world, self.meander.as_ref(), p)
    }

    /// The plume's time-varying state, if the world's plume meanders
    /// (`world.leak.plume.model = "meandering"`).
    pub fn meandering_plume(&self) -> Option<&MeanderingPlume> {
        self.meander.as_ref()
    }

    /// Kidnaps the robot now: its reference pose (front axle for the bicycle, body centre
    /// otherwise) jumps to `pose` with zero velocity. Odometry does not see it; [`Self::truth`]
    /// is updated at once.
    pub fn kidnap(&mut self, pose: Pose2) {
        self.robot.teleport(&mut self.world, &pose);
        self.truth = self.robot.sensor_pose(&self.world);
    }
}
