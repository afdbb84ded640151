//! [`LandmarkDetector`]: the range–bearing point-feature sensor (docs/models.md#landmark-detector).

use crate::World;
use crate::config::LandmarkSensorConfig;
use crate::convert::f32_of;
use crate::geometry::segment_may_touch_aabb;
use rand::Rng;
use rand_distr::{Distribution, Poisson, StandardNormal};
use rapier2d::prelude::{QueryFilter, Ray, RigidBodyHandle, Vector};
use std::f64::consts::{PI, TAU};
use swarmslam_core::{
    LandmarkObservations, Point2, Pose2, RangeBearing, SimRng, TrueIds, wrap_angle,
};

/// A primitive within this distance of a landmark (metres) is the landmark's own object and does
/// not occlude it.
pub const OWN_OBJECT_TOLERANCE: f64 = 1e-3;

/// Growth of the obstacles' bounding boxes in the occlusion prefilter, metres: far above the
/// rounding of the exact segment tests, so the prefilter never drops a blocking obstacle.
pub const OCCLUSION_PREFILTER_MARGIN: f64 = 1e-6;

/// Detects the world's point landmarks from a pose.
///
/// For each landmark `m` (in increasing id order), with `d` and `b` its true range and bearing:
///
/// 1. **Visibility:** `d < max_range` and `|b| ≤ FOV/2` (FOV = 360° disables the angular test).
/// 2. **Occlusion** (if on): `m` is hidden if the segment from the sensor to `m` touches a static
///    primitive (wall, circle, box) that does not contain `m`. A primitive within
///    [`OWN_OBJECT_TOLERANCE`] of `m` is `m`'s own object and ignored: the tree whose centre the
///    landmark is, the regulator box round it, the wall a bolt is mounted on. The bodies that
///    are not fixed (pedestrians, moving cars, other robots), where the last physics step left
///    them, occlude too: a Rapier ray cast on the world's query pipeline, as the lidar sees them,
///    stopping [`OWN_OBJECT_TOLERANCE`] short of `m`. The observing robot's own body is left out.
/// 3. **Noise:** `z = (d + N(0, σ_r²), wrap(b + N(0, σ_b²)))`, range then bearing draw. As in
///    Bailey's simulator the range is not clipped at zero.
///
/// Then `n ~ Poisson(false_rate)` false detections, each uniform in range `[0, max_range)` and in
/// bearing over the FOV, with id [`TrueIds::CLUTTER`], appended after the real ones.
#[derive(Clone, Debug)]
pub struct LandmarkDetector {
    max_range: f64,
    fov: f64,
    sigma_r: f64,
    sigma_b: f64,
    false_rate: f64,
    occlusion: bool,
}

impl LandmarkDetector {
    /// A detector with the parameters of `cfg` (angles converted to radians). `occlusion` is the
    /// resolved switch (`cfg.occlusion`, or the truth-mode default). Never panics; check the
    /// config with [`LandmarkSensorConfig::validate`] first.
    pub fn new(cfg: &LandmarkSensorConfig, occlusion: bool) -> Self {
        Self {
            max_range: cfg.max_range,
            fov: cfg.fov_deg.to_radians(),
            sigma_r: cfg.sigma_r,
            sigma_b: cfg.sigma_b_deg.to_radians(),
            false_rate: cfg.false_rate,
            occlusion,
        }
    }

    /// `(max_range m, fov rad, σ_r m, σ_b rad)`.
    pub fn spec(&self) -> (f64, f64, f64, f64) {
        (self.max_range, self.fov, self.sigma_r, self.sigma_b)
    }

    /// Whether occlusion is checked.
    pub fn occlusion(&self) -> bool {
        self.occlusion
    }

    /// Whether `m` is in range and inside the FOV of `pose` (no occlusion test).
    pub fn in_view(&self, pose: &Pose2, m: &Point2) -> bool {
        let d = m - pose.position();
        let r = d.norm();
        r < self.max_range
            && (self.fov >= TAU || wrap_angle(d.y.atan2(d.x) - pose.theta).abs() <= self.fov / 2.0)
    }

    /// Whether the line of sight from `from` to landmark `m` is blocked by a static obstacle
    /// that is not `m`'s own, or by a body that is not fixed other than `exclude` (the
    /// observer's own; see the type doc).
    ///
    /// Obstacles whose bounding box the sight line cannot touch ([`segment_may_touch_aabb`] with
    /// [`OCCLUSION_PREFILTER_MARGIN`]) are skipped before the exact test, which leaves the answer
    /// unchanged. The static test is exact in f64; the bodies' is Rapier's, in f32.
    pub fn occluded(
        world: &World,
        from: &Point2,
        m: &Point2,
        exclude: Option<RigidBodyHandle>,
    ) -> bool {
        Self::occluded_by_obstacles(world, from, m)
            || Self::occluded_by_bodies(world, from, m, exclude)
    }

    /// The static half of [`Self::occluded`].
    fn occluded_by_obstacles(world: &World, from: &Point2, m: &Point2) -> bool {
        let bounds = world.obstacle_bounds();
        debug_assert_eq!(bounds.len(), world.layout.obstacles.len());
        world
            .layout
            .obstacles
            .iter()
            .zip(bounds)
            .any(|(o, (lo, hi))| {
                segment_may_touch_aabb(from, m, lo, hi, OCCLUSION_PREFILTER_MARGIN)
                    && o.shape.intersects_segment(from, m)
                    && o.shape.distance(m) > OWN_OBJECT_TOLERANCE
            })
    }

    /// The moving half of [`Self::occluded`]: a solid ray cast from `from` towards `m` through
    /// the colliders of non-fixed bodies (sensors and `exclude` left out). Static obstacles are
    /// colliders without a body, so a world whose only body is the observer casts nothing.
    fn occluded_by_bodies(
        world: &World,
        from: &Point2,
        m: &Point2,
        exclude: Option<RigidBodyHandle>,
    ) -> bool {
        let own = exclude.is_some_and(|h| world.physics.bodies.contains(h));
        if world.physics.bodies.len() <= usize::from(own) {
            return false;
        }
        let d = m - from;
        let dist = d.norm();
        if dist.is_nan() || dist <= OWN_OBJECT_TOLERANCE {
            return false;
        }
        let mut filter = QueryFilter::exclude_fixed().exclude_sensors();
        if let Some(h) = exclude {
            filter = filter.exclude_rigid_body(h);
        }
        let ray = Ray::new(
            Vector::new(f32_of(from.x), f32_of(from.y)),
            Vector::new(f32_of(d.x / dist), f32_of(d.y / dist)),
        );
        world
            .physics
            .query_pipeline_with_filter(filter)
            .cast_ray(&ray, f32_of(dist - OWN_OBJECT_TOLERANCE), true)
            .is_some()
    }

    /// Fills `out` (cleared first) with this step's noisy observations from `pose`, ordered by
    /// increasing true id, clutter last. `exclude` is the observer's own body (it does not hide
    /// landmarks from itself).
    pub fn observe(
        &self,
        world: &World,
        pose: &Pose2,
        exclude: Option<RigidBodyHandle>,
        rng: &mut SimRng,
        out: &mut LandmarkObservations,
    ) {
        out.clear();
        // Room for every landmark once, so that after the first call only a burst of clutter
        // larger than any before can make the buffers grow.
        let n = world.layout.landmarks.len();
        out.z.reserve(n);
        out.ids.buffer_mut().reserve(n);
        let p = pose.position();
        for lm in &world.layout.landmarks {
            if !self.in_view(pose, &lm.position)
                || (self.occlusion && Self::occluded(world, &p, &lm.position, exclude))
            {
                continue;
            }
            let d = lm.position - p;
            let nr: f64 = rng.sample(StandardNormal);
            let nb: f64 = rng.sample(StandardNormal);
            out.z.push(RangeBearing {
                range: d.norm() + self.sigma_r * nr,
                bearing: wrap_angle(d.y.atan2(d.x) - pose.theta + self.sigma_b * nb),
            });
            out.ids.buffer_mut().push(lm.id);
        }
        if self.false_rate > 0.0 && self.false_rate.is_finite() {
            let n = Poisson::new(self.false_rate).map_or(0.0, |d| d.sample(rng)) as usize;
            let half = self.fov.min(TAU) / 2.0;
            for _ in 0..n {
                let range = rng.random_range(0.0..self.max_range.max(f64::MIN_POSITIVE));
                let bearing = if half >= PI {
                    rng.random_range(-PI..PI)
                } else {
                    rng.random_range(-half..=half)
                };
                out.z.push(RangeBearing { range, bearing });
                out.ids.buffer_mut().push(TrueIds::CLUTTER);
            }
        }
    }
}
