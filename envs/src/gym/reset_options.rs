//! [`ResetOptions`]: per-episode changes of the start, the leak, the wind and the targets
//! (Gymnasium's `reset(options={...})`).
//!
//! The options are applied to a copy of the environment's scenario configuration and checked the
//! way a scenario file is: the simulator's range checks (`SimConfig::validate`) and the placement
//! checks that need the built world (inside the bounds, the start in free space), so a rejected
//! option names its key and says why, exactly as a scenario error would.

use crate::gym::EnvError;
use crate::scenario::placement::check_placement;
use rand::Rng;
use swarmslam_core::stream_rng;
use swarmslam_sim::config::{RouteConfig, SimConfig, WorldConfig};

/// Name of the RNG stream `randomize` draws from (a stream of the episode seed that neither the
/// simulation nor the estimator uses).
const STREAM: &str = "gym/reset_options";

/// How many draws `randomize` makes for a start (or a leak) in free space before it gives up.
const MAX_DRAWS: usize = 200;

/// Margin kept from the world's bounds by randomized positions, metres.
const MARGIN: f64 = 1.0;

/// The `randomize` wind speeds, m/s: uniform in this range.
pub const RANDOM_WIND_SPEED: (f64, f64) = (0.5, 2.0);

/// Changes to one episode's scenario, on top of the environment's configuration.
///
/// With `randomize`, each option not given is drawn: the start position uniformly from the
/// world's bounds shrunk by 1 m, redrawn until it is in free space (at most 200 draws), and its
/// heading uniformly from `[−180°, 180°)`; in a world with a leak, the source uniformly from the
/// same shrunk bounds (buildings included: a leak may be inside one), the wind direction
/// uniformly from `[0°, 360°)` and its speed from [`RANDOM_WIND_SPEED`]. Targets are not
/// randomized. Every value, given or drawn, is checked as the scenario value it replaces.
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
    /// The route's waypoints `[[x, y], …]`, as many as the scenario's route has (tasks whose
    /// targets are waypoints only).
    pub targets: Option<Vec<[f64; 2]>>,
    /// Draw whatever is not given from the task's default distribution (see the type's
    /// documentation), with an RNG stream of the episode seed.
    pub randomize: bool,
}

impl ResetOptions {
    /// True when the options change nothing.
    pub fn is_empty(&self) -> bool {
        *self == ResetOptions::default()
    }

    /// `base` with the options applied, for the episode seeded `seed` (the draws of
    /// `randomize` are described on the type).
    ///
    /// # Errors
    /// [`EnvError::InvalidArgument`] naming the option for a non-finite value, a value outside
    /// the ranges a scenario file allows, a position outside the world or (the start) not in
    /// free space, a leak source outside the world, a leak or wind option without a leak,
    /// targets without waypoints or with a different count, or no free start found in 200 draws.
    pub(crate) fn apply(&self, base: &SimConfig, seed: u64) -> Result<SimConfig, EnvError> {
        let mut cfg = base.clone();
        let mut rng = stream_rng(seed, STREAM);
        let bounds = world_bounds(base)?;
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
            set_targets(&mut cfg, targets)?;
        }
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
fn world_bounds(cfg: &SimConfig) -> Result<([f64; 2], [f64; 2]), EnvError> {
    let sim = swarmslam_sim::Simulation::new(cfg, 0)?;
    let (lo, hi) = sim.world().layout.bounds;
    Ok(([lo.x, lo.y], [hi.x, hi.y]))
}

/// Replaces the route's waypoints by `targets` (same count).
fn set_targets(cfg: &mut SimConfig, targets: &[[f64; 2]]) -> Result<(), EnvError> {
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
