//! Checks that need the built world: the route inside the world's bounds and clear of its
//! obstacles, the start and every kidnap destination inside the bounds and in free space.
//!
//! The world, robot and route are built exactly as `Simulation::new` builds them
//! ([`build_layout`], [`Drive::from_config`], [`Route::from_config`], the bounds of a
//! `landmark_field` without `bounds` grown round the route), so an error here is an error the
//! simulator would otherwise hit, or a run that would start inside a wall. Finally
//! `Simulation::new` itself is run once (trial seed 0), so that a scenario that validates builds.
//!
//! **Clearance** (decision): the start and kidnap destinations must be free by the robot's
//! bounding radius in physics mode, where the body is a collider that a wall would expel
//! violently; the bicycle is exempt (its reference point is the front axle, not the body centre),
//! and so is kinematic truth (no body). Waypoints only need to lie outside every obstacle: the
//! controller cuts corners, so a clearance test on them would say little.

use super::data_file::DataFileOrigin;
use super::validate::Issue;
use swarmslam_core::Point2;
use swarmslam_sim::config::{EventConfig, RouteConfig, SimConfig, TruthMode, WorldConfig};
use swarmslam_sim::robot::Drive;
use swarmslam_sim::worlds::{FIELD_BOUNDS_MARGIN, grow_bounds};
use swarmslam_sim::{Obstacle, Route, Simulation, World, build_layout};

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
    let obstacles = layout.obstacles.clone();
    let world = World::new(layout, cfg.timing.physics_hz);
    let clearance = match (&drive, cfg.truth) {
        (Drive::Bicycle(_), _) | (_, TruthMode::Kinematic) => 0.0,
        (_, TruthMode::Physics) => drive.bounding_radius(),
    };
    let place = Place {
        world: &world,
        obstacles: &obstacles,
    };

    place.free_position("start.position", start, clearance)?;
    let from_file = data_files
        .iter()
        .find(|d| d.field == "route.file")
        .map(|d| d.first);
    route_inside(&place, cfg, &route, from_file)?;
    for (i, e) in cfg.events.iter().enumerate() {
        match e {
            EventConfig::Kidnap { to, .. } => {
                let p = Point2::new(to[0], to[1]);
                place.free_position(&format!("events[{i}].to"), p, clearance)?;
            }
        }
    }
    // Last, the simulator's own construction (sensor suite, odometry, events): whatever it would
    // reject at run time is rejected here, so a scenario that validates also builds.
    Simulation::new(cfg, 0)?;
    Ok(())
}

/// The built world and its obstacles (for naming the one a point falls in).
struct Place<'a> {
    world: &'a World,
    obstacles: &'a [Obstacle],
}

impl Place<'_> {
    fn inside(&self, field: &str, p: Point2) -> Result<(), Issue> {
        if self.world.contains(p) {
            return Ok(());
        }
        let (lo, hi) = self.world.layout.bounds;
        Err(Issue::new(
            field,
            format!(
                "({}, {}) is outside the world, whose bounds are [{}, {}] × [{}, {}] m",
                p.x, p.y, lo.x, hi.x, lo.y, hi.y
            ),
        ))
    }

    /// Inside the bounds and `clearance` metres clear of every static obstacle.
    fn free_position(&self, field: &str, p: Point2, clearance: f64) -> Result<(), Issue> {
        self.inside(field, p)?;
        if self.world.is_free(p, clearance) {
            return Ok(());
        }
        let nearest = self
            .obstacles
            .iter()
            .map(|o| (o.shape.distance(&p), o))
            .min_by(|a, b| a.0.total_cmp(&b.0));
        let what = match nearest {
            Some((d, o)) if d <= 0.0 => format!("inside the {}", name(o)),
            Some((d, o)) => format!(
                "{d:.3} m from the {}, closer than the robot's clearance of {clearance:.3} m",
                name(o)
            ),
            None => "not in free space".to_owned(),
        };
        Err(Issue::new(field, format!("({}, {}) is {what}", p.x, p.y)))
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
                    Some(first) => place.free_position("route.file", *p, 0.0).map_err(|e| {
                        Issue::new(
                            e.field,
                            format!("waypoint {} of the file: {}", i - first, e.message),
                        )
                    })?,
                    None => place.free_position(&format!("route.points[{i}]"), *p, 0.0)?,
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
