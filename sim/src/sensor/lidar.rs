//! [`Lidar`]: a 2-D ray-casting scanner (docs/models.md#lidar).
//!
//! Two ways to get the true (noiseless) ranges of a scan, which agree to 1e-4 m:
//!
//! - [`Lidar::cast_reference`]: one Rapier ray cast per beam through the world's query
//!   pipeline. Slow but generic: the correctness reference.
//! - [`Lidar::cast_sweep`]: the angular sweep of [`super::lidar_sweep`] over the static
//!   primitives in f64, plus Rapier ray casts (per collider, only for the beams its bounding
//!   circle covers) for the bodies that are not fixed: movers and other robots. This is what the
//!   simulation uses.
//!
//! Both exclude sensor colliders and the given body (the robot carrying the lidar, whose collider
//! holds the lidar origin), treat circles and boxes as solid, and report hits at or beyond
//! [`LidarSpec::cast_limit`] as no hit (+∞). The sweep knows the static obstacles of the world
//! it was built for ([`Lidar::new`]); colliders added later must belong to non-fixed bodies.
//! Both see movers and robots where the last physics step left them.
//!
//! [`Lidar::measure`] then applies the noise model.

use super::lidar_spec::LidarSpec;
use super::lidar_sweep::{BeamFan, Rays, SweepShapes, span_atan2, sweep_static};
use crate::World;
use crate::convert::f32_of;
use rand::Rng;
use rand_distr::StandardNormal;
use rapier2d::prelude::*;
use std::sync::Arc;
use swarmslam_core::{Point2, Pose2, ScanLayout, SimRng};

/// How far before a first hit [`Lidar::cast_reference`] casts again to refine it, metres.
pub const REFERENCE_BACKOFF: f64 = 0.05;

/// A lidar bound to a world: beam tables, the world's static primitives and scratch buffers.
pub struct Lidar {
    spec: LidarSpec,
    layout: Arc<ScanLayout>,
    fan: BeamFan,
    shapes: SweepShapes,
    /// cos/sin of each beam's sensor-frame angle.
    cos_phi: Vec<f64>,
    sin_phi: Vec<f64>,
    /// World-frame beam directions of the current scan.
    dx: Vec<f64>,
    dy: Vec<f64>,
}

impl Lidar {
    /// Precomputes the beam tables and the sweep form of `world`'s static obstacles.
    pub fn new(spec: LidarSpec, world: &World) -> Lidar {
        let layout = spec.layout();
        let (sin_phi, cos_phi) = (0..layout.beams).map(|j| layout.angle(j).sin_cos()).unzip();
        Lidar {
            fan: BeamFan::new(&layout, spec.full_circle),
            shapes: SweepShapes::new(&world.layout.obstacles),
            dx: vec![0.0; layout.beams],
            dy: vec![0.0; layout.beams],
            cos_phi,
            sin_phi,
            layout,
            spec,
        }
    }

    /// The resolved sensor parameters.
    pub fn spec(&self) -> &LidarSpec {
        &self.spec
    }

    /// The beam layout.
    pub fn layout(&self) -> Arc<ScanLayout> {
        Arc::clone(&self.layout)
    }

    /// Number of beams.
    pub fn beams(&self) -> usize {
        self.layout.beams
    }

    /// True ranges by the angular sweep (see the module doc), metres, `+∞` for no hit.
    /// `out.len()` must equal [`Lidar::beams`]. Allocates nothing.
    ///
    /// # Panics
    /// If `out` has the wrong length (a caller bug).
    pub fn cast_sweep(
        &mut self,
        world: &World,
        pose: &Pose2,
        exclude: Option<RigidBodyHandle>,
        out: &mut [f64],
    ) {
        assert_eq!(out.len(), self.layout.beams, "one output per beam");
        let limit = self.spec.cast_limit();
        let (st, ct) = pose.theta.sin_cos();
        for j in 0..out.len() {
            let (c, s) = (self.cos_phi[j], self.sin_phi[j]);
            self.dx[j] = ct * c - st * s;
            self.dy[j] = st * c + ct * s;
        }
        out.fill(limit);
        let rays = Rays {
            origin: pose.position(),
            theta: pose.theta,
            dx: &self.dx,
            dy: &self.dy,
        };
        sweep_static(&self.shapes, &self.fan, &rays, limit, out);
        self.cast_bodies(world, &rays, exclude, limit, out);
        for r in out.iter_mut() {
            if *r >= limit {
                *r = f64::INFINITY;
            }
        }
    }

    /// Lowers `out` to the hits on the colliders of non-fixed bodies other than `exclude`.
    ///
    /// Each collider is tested only on the beams its bounding circle covers, by Rapier's own ray
    /// cast in the collider's frame. The ray starts where it enters the bounding circle (less
    /// [`REFERENCE_BACKOFF`]), computed in f64, so that the f32 cast does not lose precision
    /// to the distance.
    fn cast_bodies(
        &self,
        world: &World,
        rays: &Rays<'_>,
        exclude: Option<RigidBodyHandle>,
        limit: f64,
        out: &mut [f64],
    ) {
        for (handle, body) in world.physics.bodies.iter() {
            if body.is_fixed() || Some(handle) == exclude {
                continue;
            }
            for &ch in body.colliders() {
                let Some(co) = world.physics.colliders.get(ch) else {
                    continue;
                };
                if co.is_sensor() || !co.is_enabled() {
                    continue;
                }
                let pos = co.position();
                let center =
                    Point2::new(f64::from(pos.translation.x), f64::from(pos.translation.y));
                let (cos, sin) = (f64::from(pos.rotation.cos()), f64::from(pos.rotation.sin()));
                let sphere = co.shape().compute_local_bounding_sphere();
                let c = center
                    + Point2::new(
                        cos * f64::from(sphere.center.x) - sin * f64::from(sphere.center.y),
                        sin * f64::from(sphere.center.x) + cos * f64::from(sphere.center.y),
                    );
                let radius = f64::from(sphere.radius) + 1e-6;
                let w = c - rays.origin;
                let d = w.norm();
                if d - radius >= limit {
                    continue;
                }
                let (lo, width) = if d <= radius {
                    (0.0, std::f64::consts::TAU)
                } else {
                    let half = (radius / d).asin();
                    (span_atan2(w.y, w.x) - half, 2.0 * half)
                };
                let (ranges, n) = self.fan.ranges(lo, width, rays.theta);
                for &(s, e) in &ranges[..n] {
                    let beams = out[s..=e]
                        .iter_mut()
                        .zip(&rays.dx[s..=e])
                        .zip(&rays.dy[s..=e]);
                    for ((o, &dx), &dy) in beams {
                        let start = (w.x * dx + w.y * dy - radius - REFERENCE_BACKOFF).max(0.0);
                        // Ray start relative to the collider, rotated into its frame.
                        let ox = rays.origin.x + start * dx - center.x;
                        let oy = rays.origin.y + start * dy - center.y;
                        let ray = Ray::new(
                            Vector::new(f32_of(cos * ox + sin * oy), f32_of(-sin * ox + cos * oy)),
                            Vector::new(f32_of(cos * dx + sin * dy), f32_of(-sin * dx + cos * dy)),
                        );
                        if let Some(t) =
                            co.shape().cast_local_ray(&ray, f32_of(limit - start), true)
                        {
                            let t = start + f64::from(t);
                            if t < *o {
                                *o = t;
                            }
                        }
                    }
                }
            }
        }
    }

    /// True ranges by Rapier ray casts only (solid shapes, sensors and `exclude` left out),
    /// metres, `+∞` for no hit: the correctness reference of [`Lidar::cast_sweep`].
    ///
    /// Each beam is cast once; a hit at `t₀` is then refined by a second cast from
    /// `t₀ − REFERENCE_BACKOFF` along the same ray. Rapier computes in f32, and its ray–ball
    /// test loses about `ε·d²/r` to cancellation (3·10⁻⁴ m for a 0.1 m post 10 m away); cast
    /// from close by, the loss is negligible. The refinement cannot fix grazing incidence on a
    /// long wall, where Rapier's line–line solve loses about `ε·L/sin²α` (α the angle between ray
    /// and wall, L the wall's scale).
    ///
    /// # Panics
    /// If `out` has the wrong length (a caller bug).
    pub fn cast_reference(
        &self,
        world: &World,
        pose: &Pose2,
        exclude: Option<RigidBodyHandle>,
        out: &mut [f64],
    ) {
        assert_eq!(out.len(), self.layout.beams, "one output per beam");
        let mut filter = QueryFilter::default().exclude_sensors();
        if let Some(h) = exclude {
            filter = filter.exclude_rigid_body(h);
        }
        let query = world.physics.query_pipeline_with_filter(filter);
        let limit = self.spec.cast_limit();
        let cast = |o: Point2, d: &Vector, max: f64| {
            let ray = Ray::new(Vector::new(f32_of(o.x), f32_of(o.y)), *d);
            query
                .cast_ray(&ray, f32_of(max), true)
                .map(|(_, t)| f64::from(t))
        };
        let p = pose.position();
        for (j, r) in out.iter_mut().enumerate() {
            let (s, c) = (pose.theta + self.layout.angle(j)).sin_cos();
            let d = Vector::new(f32_of(c), f32_of(s));
            let t = cast(p, &d, limit).map(|t0| {
                let back = t0 - REFERENCE_BACKOFF;
                if back <= 0.0 {
                    return t0;
                }
                let o = p + Point2::new(f64::from(d.x), f64::from(d.y)) * back;
                match cast(o, &d, 2.0 * REFERENCE_BACKOFF) {
                    Some(t1) if t1 > 0.0 => back + t1,
                    _ => t0,
                }
            });
            *r = match t {
                Some(t) if t < limit => t,
                _ => f64::INFINITY,
            };
        }
    }

    /// Applies the docs/models.md#lidar noise model to true ranges `r*` (metres, `+∞` = no hit), writing one
    /// reading per beam into `out` (cleared first, its allocation reused). Per beam, in order:
    /// with probability `p_drop` no return; otherwise `r = r* + N(0, (σ₀ + σ₁ r*)²)`; with
    /// probability `p_rand` `r` is replaced by `U(r_min, min(r*, r_max))` (when that interval is
    /// not empty); a reading outside `[r_min, r_max)` is invalid. Invalid readings are `+∞`.
    /// Random draws are made only for the non-zero terms, in that order.
    pub fn measure(&self, true_ranges: &[f64], rng: &mut SimRng, out: &mut Vec<f64>) {
        let s = &self.spec;
        out.clear();
        out.extend(true_ranges.iter().map(|&truth| {
            if s.p_drop > 0.0 && rng.random::<f64>() < s.p_drop {
                return f64::INFINITY;
            }
            let mut r = truth;
            let sigma = s.sigma0 + s.sigma1 * truth;
            if truth.is_finite() && sigma > 0.0 {
                r += sigma * rng.sample::<f64, _>(StandardNormal);
            }
            if s.p_rand > 0.0 && rng.random::<f64>() < s.p_rand {
                let hi = truth.min(s.range_max);
                if hi > s.range_min {
                    r = rng.random_range(s.range_min..hi);
                }
            }
            if r >= s.range_min && r < s.range_max {
                r
            } else {
                f64::INFINITY
            }
        }));
    }
}
