//! [`ResetOptions`]: per-episode changes of the start, the leak, the wind, the targets and the
//! landmark layout (Gymnasium's `reset(options={...})`).
//!
//! The options are applied to a copy of the environment's scenario configuration and checked the
//! way a scenario file is: the simulator's range checks (`SimConfig::validate`) and the placement
//! checks that need the built world (inside the bounds, the start in free space), so a rejected
//! option names its key and says why, exactly as a scenario error would.

use crate::gym::{EnvError, TaskKind};
use crate::scenario::placement::{check_placement, free_position};
use rand::Rng;
use swarmslam_core::{Point2, stream_rng};
use swarmslam_sim::World;
use swarmslam_sim::config::{RouteConfig, SimConfig, WorldConfig};

/// Name of the RNG stream `randomize` draws from (a stream of the episode seed that neither the
/// simulation nor the estimator uses).
const STREAM: &str = "gym/reset_options";

/// How many draws `randomize` makes for a start (or a leak) in free space before it gives up.
const MAX_DRAWS: usize = 200;

/// Margin kept from the world's bounds by randomized positions, metres.
const MARGIN: f64 = 1.0;

/// Name of the RNG stream a random landmark field is drawn from (a stream of `landmark_seed`, or
/// under `randomize` of the episode seed).
const LANDMARK_STREAM: &str = "gym/reset_options/landmarks";

/// Least distance between two landmarks of a random field, metres.
pub const LANDMARK_SPACING: f64 = 1.0;

/// How many draws a random field makes per landmark before it gives up.
const LANDMARK_DRAWS: usize = 1_000;

/// The `randomize` wind speeds, m/s: uniform in this range.
pub const RANDOM_WIND_SPEED: (f64, f64) = (0.5, 2.0);

/// Changes to one episode's scenario, on top of the environment's configuration.
///
/// With `randomize`, each option not given is drawn: the start position uniformly from the
/// world's bounds shrunk by 1 m, redrawn until it is in free space (at most 200 draws), and its
/// heading uniformly from `[−180°, 180°)`; in a world with a leak, the source uniformly from the
/// same shrunk bounds (buildings included: a leak may be inside one), the wind direction
/// uniformly from `[0°, 360°)` and its speed from [`RANDOM_WIND_SPEED`]; in a landmark field, a
/// random field as `landmark_seed` draws it, from a stream of the episode seed. Targets are not
/// randomized. Every value, given or drawn, is checked as the scenario value it replaces.
///
/// A random field (`landmark_seed`) has as many point landmarks as the scenario's `landmarks`
/// list, each uniform in the world's bounds shrunk by 1 m, in free space and at least
/// [`LANDMARK_SPACING`] from the others; the object landmarks (`landmark = true` objects) stay.
/// The same `landmark_seed` gives the same field whatever the episode seed.
///
/// ```
/// use swarmslam_envs::gym::ResetOptions;
/// let opts = ResetOptions {
///     start: Some([12.0, 10.0, 90.0]),
///     ..ResetOptions::default()
/// };
/// assert!(!opts.is_empty());
/// ```
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ResetOptions {
    /// Start pose `[x m, y m, heading °]` (heading counter-clockwise from +x).
    pub start: Option<[f64; 3]>,
    /// Leak source `[x, y]`, metres (a world with a leak only).
    pub leak_source: Option<[f64; 2]>,
    /// Wind `[speed m/s, direction °]`, the direction the wind blows towards (a leak only).
    pub wind: Option<[f64; 2]>,
    /// The task's targets `[[x, y], …]`: for `TransformerTank-v0` the tank's inspection points,
    /// as many as the tank has; for the other tasks the route's waypoints, as many as the route
    /// has.
    pub targets: Option<Vec<[f64; 2]>>,
    /// The landmark field's point landmarks `[[x, y], …]`, metres, replacing the scenario's
    /// `world.landmarks` (a `landmark_field` world only; any count up to the loader's list
    /// limit, at least one).
    pub landmarks: Option<Vec<[f64; 2]>>,
    /// Draw the landmark field's point landmarks from this seed (see the type's documentation);
    /// not together with `landmarks`.
    pub landmark_seed: Option<u64>,
    /// Draw whatever is not given from the task's default distribution (see the type's
    /// documentation), with an RNG stream of the episode seed.
    pub randomize: bool,
}

impl ResetOptions {
    /// True when the options change nothing.
    pub fn is_empty(&self) -> bool {
        *self == ResetOptions::default()
    }

    /// `base` with the options applied, for the episode of `task` seeded `seed` (the draws of
    /// `randomize` are described on the type).
    ///
    /// # Errors
    /// [`EnvError::InvalidArgument`] naming the option for a non-finite value, a value outside
    /// the ranges a scenario file allows, a position outside the world or (the start) not in
    /// free space, a leak source outside the world, a leak or wind option without a leak,
    /// targets without waypoints or inspection points or with a different count, landmark options outside a
    /// landmark field (or both at once, or landmarks outside the world or inside an obstacle),
    /// no free start found in 200 draws, or no room for a random field.
    pub(crate) fn apply(
        &self,
        base: &SimConfig,
        seed: u64,
        task: TaskKind,
    ) -> Result<SimConfig, EnvError> {
        let mut cfg = base.clone();
        let mut rng = stream_rng(seed, STREAM);
        let probe = swarmslam_sim::Simulation::new(base, 0)?;
        let world = probe.world();
        let bounds = bounds_of(world);
        let has_leak = matches!(&cfg.world, WorldConfig::PipelineDistrict(d) if d.leak.enabled);
        for (name, given) in [
            ("start", self.start.map(|s| s.to_vec())),
            ("leak_source", self.leak_source.map(|s| s.to_vec())),
            ("wind", self.wind.map(|s| s.to_vec())),
        ] {
            if let Some(v) = given
                && v.iter().any(|x| !x.is_finite())
            {
                return Err(option_error(
                    name,
                    format!("must be finite numbers, got {v:?}"),
                ));
            }
        }
        if !has_leak && (self.leak_source.is_some() || self.wind.is_some()) {
            return Err(EnvError::argument(
                "reset options `leak_source` and `wind` need a scenario with a gas leak \
                 (a pipeline_district world with world.leak.enabled = true)",
            ));
        }
        if let Some([x, y]) = self.leak_source {
            let (lo, hi) = bounds;
            if !(lo[0]..=hi[0]).contains(&x) || !(lo[1]..=hi[1]).contains(&y) {
                return Err(option_error(
                    "leak_source",
                    format!(
                        "({x}, {y}) is outside the world, whose bounds are [{}, {}] × [{}, {}] m",
                        lo[0], hi[0], lo[1], hi[1]
                    ),
                ));
            }
        }
        if let Some(targets) = &self.targets {
            set_targets(&mut cfg, world, task, targets)?;
        }
        self.set_landmarks(&mut cfg, world, seed)?;
        if let WorldConfig::PipelineDistrict(d) = &mut cfg.world {
            if let Some([speed, dir]) = self.wind {
                d.leak.wind_speed = speed;
                d.leak.wind_direction_deg = dir;
            } else if self.randomize && has_leak {
                d.leak.wind_speed = rng.random_range(RANDOM_WIND_SPEED.0..=RANDOM_WIND_SPEED.1);
                d.leak.wind_direction_deg = rng.random_range(0.0..360.0);
            }
            if let Some(source) = self.leak_source {
                d.leak.source = Some(source);
            } else if self.randomize && has_leak {
                d.leak.source = Some(draw_point(&mut rng, bounds));
            }
        }
        match self.start {
            Some([x, y, heading]) => {
                cfg.start.position = [x, y];
                cfg.start.heading_deg = heading;
            }
            None if self.randomize => {
                cfg.start.heading_deg = rng.random_range(-180.0..180.0);
                return draw_start(cfg, &mut rng, bounds);
            }
            None => {}
        }
        check(&cfg)?;
        Ok(cfg)
    }
}

/// Checks `cfg` as the scenario loader would (ranges, then placement).
fn check(cfg: &SimConfig) -> Result<(), EnvError> {
    cfg.validate().map_err(|e| {
        let swarmslam_sim::SimError::Invalid { field, message } = e;
        option_error(&field, message)
    })?;
    check_placement(cfg, &[]).map_err(|i| option_error(&i.field, i.message))
}

/// Draws start positions until one passes [`check`].
fn draw_start(
    mut cfg: SimConfig,
    rng: &mut swarmslam_core::SimRng,
    bounds: ([f64; 2], [f64; 2]),
) -> Result<SimConfig, EnvError> {
    let mut last = None;
    for _ in 0..MAX_DRAWS {
        cfg.start.position = draw_point(rng, bounds);
        match check(&cfg) {
            Ok(()) => return Ok(cfg),
            Err(e) => last = Some(e),
        }
    }
    Err(EnvError::argument(format!(
        "randomize found no valid start in {MAX_DRAWS} draws; the last: {}",
        last.map_or_else(String::new, |e| e.to_string())
    )))
}

/// A point uniform in `bounds` shrunk by [`MARGIN`] (the bounds themselves if too small).
fn draw_point(rng: &mut swarmslam_core::SimRng, (lo, hi): ([f64; 2], [f64; 2])) -> [f64; 2] {
    let axis = |rng: &mut swarmslam_core::SimRng, a: f64, b: f64| {
        let (a2, b2) = if b - a > 2.0 * MARGIN {
            (a + MARGIN, b - MARGIN)
        } else {
            (a, b)
        };
        if b2 > a2 {
            rng.random_range(a2..b2)
        } else {
            a2
        }
    };
    [axis(rng, lo[0], hi[0]), axis(rng, lo[1], hi[1])]
}

/// The world's bounds as the simulator builds them (`([x_min, y_min], [x_max, y_max])`).
fn bounds_of(world: &World) -> ([f64; 2], [f64; 2]) {
    let (lo, hi) = world.layout.bounds;
    ([lo.x, lo.y], [hi.x, hi.y])
}

impl ResetOptions {
    /// Applies `landmarks`, `landmark_seed`, or under `randomize` a field drawn from the episode
    /// seed, to a landmark field's point landmarks; `world` is the scenario's built world.
    fn set_landmarks(&self, cfg: &mut SimConfig, world: &World, seed: u64) -> Result<(), EnvError> {
        let asked = self.landmarks.is_some() || self.landmark_seed.is_some();
        let WorldConfig::LandmarkField(field) = &mut cfg.world else {
            if asked {
                return Err(EnvError::argument(
                    "reset options `landmarks` and `landmark_seed` need a landmark_field world",
                ));
            }
            return Ok(());
        };
        let points = match (&self.landmarks, self.landmark_seed) {
            (Some(_), Some(_)) => {
                return Err(EnvError::argument(
                    "reset options `landmarks` and `landmark_seed` exclude each other",
                ));
            }
            (Some(given), None) => {
                check_landmarks(world, given)?;
                given.clone()
            }
            (None, Some(s)) => random_field(world, field.landmarks.len(), s)?,
            (None, None) if self.randomize => random_field(world, field.landmarks.len(), seed)?,
            (None, None) => return Ok(()),
        };
        field.landmarks = points;
        Ok(())
    }
}

/// Checks explicit landmarks: at least one, within the loader's list limit, each a free point.
fn check_landmarks(world: &World, given: &[[f64; 2]]) -> Result<(), EnvError> {
    let limit = swarmslam_sim::config::MAX_LIST;
    if given.is_empty() || given.len() > limit {
        return Err(option_error(
            "landmarks",
            format!("needs 1 to {limit} points, got {}", given.len()),
        ));
    }
    free_points(world, "landmarks", given)
}

/// Checks that every point of option `name` is inside the world's bounds (so finite) and
/// outside every static obstacle, as the scenario loader places a start.
fn free_points(world: &World, name: &str, points: &[[f64; 2]]) -> Result<(), EnvError> {
    for (i, &[x, y]) in points.iter().enumerate() {
        free_position(world, &format!("{name}[{i}]"), Point2::new(x, y))
            .map_err(|issue| option_error(&issue.field, issue.message))?;
    }
    Ok(())
}

/// `count` landmarks drawn from the stream [`LANDMARK_STREAM`] of `seed`: each uniform in the
/// bounds shrunk by [`MARGIN`], in free space and at least [`LANDMARK_SPACING`] from the others.
fn random_field(world: &World, count: usize, seed: u64) -> Result<Vec<[f64; 2]>, EnvError> {
    let mut rng = stream_rng(seed, LANDMARK_STREAM);
    let bounds = bounds_of(world);
    let mut points: Vec<[f64; 2]> = Vec::with_capacity(count);
    for _ in 0..count {
        let fits = |q: &[f64; 2]| {
            world.is_free(Point2::new(q[0], q[1]), 0.0)
                && points
                    .iter()
                    .all(|o| (o[0] - q[0]).hypot(o[1] - q[1]) >= LANDMARK_SPACING)
        };
        let found = (0..LANDMARK_DRAWS)
            .map(|_| draw_point(&mut rng, bounds))
            .find(fits);
        match found {
            Some(q) => points.push(q),
            None => {
                return Err(option_error(
                    "landmark_seed",
                    format!(
                        "found room for only {} of {count} landmarks {LANDMARK_SPACING} m apart \
                         in free space ({LANDMARK_DRAWS} draws for the next)",
                        points.len()
                    ),
                ));
            }
        }
    }
    Ok(points)
}

/// Replaces the task's targets by `targets` (same count: the observation's size):
/// `TransformerTank-v0`'s inspection points, otherwise the route's waypoints; `world` is the
/// scenario's built world.
fn set_targets(
    cfg: &mut SimConfig,
    world: &World,
    task: TaskKind,
    targets: &[[f64; 2]],
) -> Result<(), EnvError> {
    if task == TaskKind::TransformerTank {
        let WorldConfig::TransformerTank(tank) = &mut cfg.world else {
            return Err(option_error(
                "targets",
                "this task's targets are a transformer tank's inspection points".to_owned(),
            ));
        };
        let n = world.layout.inspection_points.len();
        if targets.len() != n {
            return Err(option_error(
                "targets",
                format!(
                    "needs {n} points (the tank's inspection points, the observation's size), \
                     got {}",
                    targets.len()
                ),
            ));
        }
        free_points(world, "targets", targets)?;
        tank.inspection_points = Some(targets.to_vec());
        return Ok(());
    }
    let RouteConfig::Waypoints { points, .. } = &mut cfg.route else {
        return Err(option_error(
            "targets",
            "this task's targets are not route waypoints".to_owned(),
        ));
    };
    if targets.len() != points.len() {
        return Err(option_error(
            "targets",
            format!(
                "needs {} points (the observation's size), got {}",
                points.len(),
                targets.len()
            ),
        ));
    }
    if targets.iter().flatten().any(|x| !x.is_finite()) {
        return Err(option_error("targets", "must be finite numbers".to_owned()));
    }
    points.clone_from_slice(targets);
    Ok(())
}

fn option_error(field: &str, message: String) -> EnvError {
    EnvError::argument(format!("reset option `{field}`: {message}"))
}
