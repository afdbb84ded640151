//! Checks that need the built world: the route inside the world's bounds and clear of its
//! obstacles, the start and every kidnap destination inside the bounds and in free space.
//!
//! The world, robot and route are built exactly as `Simulation::new` builds them
//! ([`build_layout`], [`Drive::from_config`], [`Route::from_config`], the bounds of a
//! `landmark_field` without `bounds` grown round the route), so an error here is an error the
//! simulator would otherwise hit, or a run that would start inside a wall. Finally
//! `Simulation::new` itself is run once (trial seed 0), so that a scenario that validates builds.
//!
//! **The body** (decision): at the start and at every kidnap destination, with physics truth, the
//! robot's whole body (its collider's outline, [`Drive::footprint`], at the given position and
//! heading) must be clear of every static obstacle, measured exactly ([`World::overlap`]): a
//! body placed overlapping a wall would be expelled violently, or stuck inside it. With
//! kinematic truth there is no body, and only the reference point must lie outside the obstacles.
//! Waypoints only need to lie outside every obstacle: the controller cuts corners, so a clearance
//! test on them would say little.

use super::data_file::DataFileOrigin;
use super::validate::Issue;
use swarmslam_core::{Point2, Pose2};
use swarmslam_sim::config::{EventConfig, RouteConfig, SimConfig, TruthMode, WorldConfig};
use swarmslam_sim::robot::Drive;
use swarmslam_sim::worlds::{FIELD_BOUNDS_MARGIN, grow_bounds};
use swarmslam_sim::{Obstacle, Route, Simulation, World, build_layout};

/// Penetration of the body at a start or kidnap pose tolerated as touching, metres (the
/// colliders are single precision).
const BODY_TOLERANCE: f64 = 1e-4;

/// Builds the world of `cfg` and checks where the robot starts, goes and is moved to;
/// `data_files` says which waypoints came from `route.file`, for the messages.
pub(crate) fn check_placement(cfg: &SimConfig, data_files: &[DataFileOrigin]) -> Result<(), Issue> {
    let mut layout = build_layout(&cfg.world)?;
    let drive = Drive::from_config(&cfg.robot, layout.oil.as_ref());
    let route = Route::from_config(&cfg.route, &drive, cfg.timing.dt_controls)?;
    let start = Point2::new(cfg.start.position[0], cfg.start.position[1]);
    let grown = matches!(&cfg.world, WorldConfig::LandmarkField(f) if f.bounds.is_none());
    if grown {
        let mut pts = route.waypoints().to_vec();
        pts.push(start);
        if let RouteConfig::Circle { center, radius, .. } = &cfg.route {
            let c = Point2::new(center[0], center[1]);
            let r = Point2::new(*radius, *radius);
            pts.extend([c - r, c + r]);
        }
        grow_bounds(&mut layout, &pts, FIELD_BOUNDS_MARGIN);
    }
    let world = World::new(layout, cfg.timing.physics_hz);
    let body = matches!(cfg.truth, TruthMode::Physics).then_some(&drive);
    let place = Place { world: &world };

    let heading = cfg.start.heading_deg.to_radians();
    place.free_pose(
        "start.position",
        Pose2::new(start.x, start.y, heading),
        body,
    )?;
    let from_file = data_files
        .iter()
        .find(|d| d.field == "route.file")
        .map(|d| d.first);
    route_inside(&place, cfg, &route, from_file)?;
    if let WorldConfig::TransformerTank(tank) = &cfg.world
        && let Some(list) = &tank.inspection_points
    {
        for (i, &[x, y]) in list.iter().enumerate() {
            place.free_position(&format!("world.inspection_points[{i}]"), Point2::new(x, y))?;
        }
    }
    for (i, e) in cfg.events.iter().enumerate() {
        match e {
            EventConfig::Kidnap {
                to, heading_deg, ..
            } => {
                let pose = Pose2::new(to[0], to[1], heading_deg.to_radians());
                place.free_pose(&format!("events[{i}].to"), pose, body)?;
            }
        }
    }
    // Last, the simulator's own construction (sensor suite, odometry, events): whatever it would
    // reject at run time is rejected here, so a scenario that validates also builds.
    Simulation::new(cfg, 0)?;
    Ok(())
}

/// The built world (its layout's obstacles name the one a point falls in).
struct Place<'a> {
    world: &'a World,
}

/// `p` inside `world`'s bounds; the error names `field` and gives the bounds.
fn inside(world: &World, field: &str, p: Point2) -> Result<(), Issue> {
    if world.contains(p) {
        return Ok(());
    }
    let (lo, hi) = world.layout.bounds;
    Err(Issue::new(
        field,
        format!(
            "({}, {}) is outside the world, whose bounds are [{}, {}] × [{}, {}] m",
            p.x, p.y, lo.x, hi.x, lo.y, hi.y
        ),
    ))
}

/// `p` inside `world`'s bounds and outside every static obstacle; the error names `field` and the
/// obstacle `p` falls in (the scenario loader's placement checks, and the Gym reset options').
pub(crate) fn free_position(world: &World, field: &str, p: Point2) -> Result<(), Issue> {
    inside(world, field, p)?;
    if world.is_free(p, 0.0) {
        return Ok(());
    }
    let nearest = world
        .layout
        .obstacles
        .iter()
        .map(|o| (o.shape.distance(&p), o))
        .min_by(|a, b| a.0.total_cmp(&b.0));
    let what = match nearest {
        Some((_, o)) => format!("inside the {}", name(o)),
        None => "not in free space".to_owned(),
    };
    Err(Issue::new(field, format!("({}, {}) is {what}", p.x, p.y)))
}

impl Place<'_> {
    fn inside(&self, field: &str, p: Point2) -> Result<(), Issue> {
        inside(self.world, field, p)
    }

    /// Inside the bounds and outside every static obstacle ([`free_position`]).
    fn free_position(&self, field: &str, p: Point2) -> Result<(), Issue> {
        free_position(self.world, field, p)
    }

    /// [`Place::free_position`] for the reference point of `pose`, and, when the robot has a
    /// `body`, its whole outline at `pose` clear of every static obstacle (touching is allowed).
    fn free_pose(&self, field: &str, pose: Pose2, body: Option<&Drive>) -> Result<(), Issue> {
        let p = Point2::new(pose.x, pose.y);
        self.free_position(field, p)?;
        let Some(drive) = body else {
            return Ok(());
        };
        let overlap = self.world.overlap(&drive.footprint(&pose));
        match overlap.static_obstacle {
            Some(i) if overlap.static_depth > BODY_TOLERANCE => Err(Issue::new(
                field,
                format!(
                    "the robot's body at ({}, {}), heading {:.1}°, reaches {:.3} m into the {}",
                    p.x,
                    p.y,
                    pose.theta.to_degrees(),
                    overlap.static_depth,
                    name(&self.world.layout.obstacles[i])
                ),
            )),
            _ => Ok(()),
        }
    }
}

/// The obstacle's label, else its kind, e.g. `building` or `wall`.
fn name(o: &Obstacle) -> String {
    if o.label.is_empty() {
        format!("{:?}", o.kind).to_lowercase()
    } else {
        o.label.clone()
    }
}

/// Waypoints (or the generated route's extent) inside the bounds and outside every obstacle;
/// the waypoints from index `from_file` on were read from `route.file`.
fn route_inside(
    place: &Place<'_>,
    cfg: &SimConfig,
    route: &Route,
    from_file: Option<usize>,
) -> Result<(), Issue> {
    match &cfg.route {
        RouteConfig::Waypoints { .. } => {
            for (i, p) in route.waypoints().iter().enumerate() {
                match from_file.filter(|first| i >= *first) {
                    // Say which waypoint of the file it is.
                    Some(first) => place.free_position("route.file", *p).map_err(|e| {
                        Issue::new(
                            e.field,
                            format!("waypoint {} of the file: {}", i - first, e.message),
                        )
                    })?,
                    None => place.free_position(&format!("route.points[{i}]"), *p)?,
                }
            }
        }
        RouteConfig::Circle { center, radius, .. } => {
            for (dx, dy) in [(1.0, 0.0), (0.0, 1.0), (-1.0, 0.0), (0.0, -1.0)] {
                let p = Point2::new(center[0] + dx * radius, center[1] + dy * radius);
                place.inside("route.radius", p).map_err(|e| {
                    Issue::new(
                        e.field,
                        format!("the circle leaves the world: {}", e.message),
                    )
                })?;
            }
        }
        RouteConfig::Loop { min, max, .. } | RouteConfig::Lawnmower { min, max, .. } => {
            place.inside("route.min", Point2::new(min[0], min[1]))?;
            place.inside("route.max", Point2::new(max[0], max[1]))?;
        }
        RouteConfig::Script { .. } | RouteConfig::External => {}
    }
    Ok(())
}
