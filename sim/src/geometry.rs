//! Analytic static geometry: the shapes a world is made of, in f64 world coordinates.
//!
//! Every static obstacle exists twice: as one of these primitives (what the lidar sweep, the
//! occlusion test and the debug drawing read) and as a Rapier collider built from it (what the
//! physics and the reference ray casts see). [`crate::World::new`] builds the colliders from the
//! primitives, so the two never disagree.

use swarmslam_core::Point2;

/// A static shape.
#[derive(Clone, Debug, PartialEq)]
pub enum Primitive {
    /// A line segment (a wall), zero thickness.
    Segment {
        /// Start point.
        a: Point2,
        /// End point.
        b: Point2,
    },
    /// A solid circle (post, tree, winding column).
    Circle {
        /// Centre.
        center: Point2,
        /// Radius, metres.
        radius: f64,
    },
    /// A solid rectangle, stored as its centre, half extents and yaw.
    Box {
        /// Centre.
        center: Point2,
        /// Half length and half width, metres.
        half_extents: [f64; 2],
        /// Yaw, radians.
        yaw: f64,
    },
}

impl Primitive {
    /// The four corners of a box, counter-clockwise; `None` for other shapes.
    pub fn box_corners(&self) -> Option<[Point2; 4]> {
        let Primitive::Box {
            center,
            half_extents: [hx, hy],
            yaw,
        } = *self
        else {
            return None;
        };
        let (s, c) = yaw.sin_cos();
        let corner =
            |x: f64, y: f64| Point2::new(center.x + c * x - s * y, center.y + s * x + c * y);
        Some([
            corner(-hx, -hy),
            corner(hx, -hy),
            corner(hx, hy),
            corner(-hx, hy),
        ])
    }
}

/// What an obstacle is, for drawing and for the world's description.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ObstacleKind {
    /// An outer wall: tank wall, perimeter fence, room wall.
    Wall,
    /// A building footprint.
    Building,
    /// A fence or kerb inside the world.
    Fence,
    /// A transformer winding column.
    Winding,
    /// A core clamp or the tap-changer.
    Equipment,
    /// Street furniture, trees, posts, parked cars, boxes.
    Object,
}

/// One static obstacle.
#[derive(Clone, Debug, PartialEq)]
pub struct Obstacle {
    /// Its shape.
    pub shape: Primitive,
    /// What it is.
    pub kind: ObstacleKind,
    /// Free-text label ("regulator box #1", "tree").
    pub label: String,
}

/// The 2-D cross product `a.x·b.y − a.y·b.x`.
#[inline]
pub fn cross(a: &Point2, b: &Point2) -> f64 {
    a.x * b.y - a.y * b.x
}

/// Distance from `p` to the closed segment `ab`, metres.
pub fn point_segment_distance(p: &Point2, a: &Point2, b: &Point2) -> f64 {
    let ab = b - a;
    let len2 = ab.norm_squared();
    let t = if len2 > 0.0 {
        ((p - a).dot(&ab) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (p - (a + ab * t)).norm()
}

/// Whether the closed segments `pq` and `ab` share a point (touching counts).
pub fn segments_intersect(p: &Point2, q: &Point2, a: &Point2, b: &Point2) -> bool {
    let d1 = cross(&(b - a), &(p - a));
    let d2 = cross(&(b - a), &(q - a));
    let d3 = cross(&(q - p), &(a - p));
    let d4 = cross(&(q - p), &(b - p));
    if ((d1 > 0.0 && d2 < 0.0) || (d1 < 0.0 && d2 > 0.0))
        && ((d3 > 0.0 && d4 < 0.0) || (d3 < 0.0 && d4 > 0.0))
    {
        return true;
    }
    // Collinear or touching cases: an endpoint lies on the other segment.
    let on = |d: f64, x: &Point2, s: &Point2, e: &Point2| {
        d == 0.0 && point_segment_distance(x, s, e) <= 1e-12 * (1.0 + (e - s).norm())
    };
    on(d1, p, a, b) || on(d2, q, a, b) || on(d3, a, p, q) || on(d4, b, p, q)
}

/// First hit of the ray `origin + t·dir`, `t ≥ 0`, with the segment `ab`, if any.
/// `dir` need not be unit; `t` is in units of `|dir|`. Parallel rays never hit.
#[inline]
pub fn ray_segment(origin: &Point2, dir: &Point2, a: &Point2, b: &Point2) -> Option<f64> {
    let e = b - a;
    let den = cross(dir, &e);
    if den == 0.0 {
        return None;
    }
    let w = a - origin;
    let t = cross(&w, &e) / den;
    let s = cross(&w, dir) / den;
    (t >= 0.0 && (0.0..=1.0).contains(&s)).then_some(t)
}

/// First hit of the ray `origin + t·dir` (unit `dir`), `t ≥ 0`, with the solid disc; 0 if the
/// origin is inside.
#[inline]
pub fn ray_circle(origin: &Point2, dir: &Point2, center: &Point2, radius: f64) -> Option<f64> {
    let w = center - origin;
    let w2 = w.norm_squared();
    let r2 = radius * radius;
    if w2 <= r2 {
        return Some(0.0);
    }
    let tc = w.dot(dir);
    let disc = r2 - (w2 - tc * tc);
    if tc <= 0.0 || disc < 0.0 {
        return None;
    }
    Some(tc - disc.sqrt())
}

impl Primitive {
    /// Signed distance from `p` to the shape, metres: negative inside a circle or box, never
    /// negative for a segment.
    pub fn distance(&self, p: &Point2) -> f64 {
        match *self {
            Primitive::Segment { a, b } => point_segment_distance(p, &a, &b),
            Primitive::Circle { center, radius } => (p - center).norm() - radius,
            Primitive::Box {
                center,
                half_extents: [hx, hy],
                yaw,
            } => {
                let (s, c) = yaw.sin_cos();
                let d = p - center;
                let lx = (c * d.x + s * d.y).abs() - hx;
                let ly = (-s * d.x + c * d.y).abs() - hy;
                let outside = Point2::new(lx.max(0.0), ly.max(0.0)).norm();
                outside + lx.max(ly).min(0.0)
            }
        }
    }

    /// Whether the closed segment `pq` touches the shape (solid for circles and boxes).
    pub fn intersects_segment(&self, p: &Point2, q: &Point2) -> bool {
        match *self {
            Primitive::Segment { a, b } => segments_intersect(p, q, &a, &b),
            Primitive::Circle { center, radius } => point_segment_distance(&center, p, q) <= radius,
            Primitive::Box { .. } => {
                if self.distance(p) <= 0.0 || self.distance(q) <= 0.0 {
                    return true;
                }
                let k = self.box_corners().expect("a box has corners");
                (0..4).any(|i| segments_intersect(p, q, &k[i], &k[(i + 1) % 4]))
            }
        }
    }

    /// First hit of the ray `origin + t·dir` (unit `dir`) with the shape: the distance in metres,
    /// 0 if the origin is inside a circle or box, `None` if it misses.
    pub fn ray_cast(&self, origin: &Point2, dir: &Point2) -> Option<f64> {
        match *self {
            Primitive::Segment { a, b } => ray_segment(origin, dir, &a, &b),
            Primitive::Circle { center, radius } => ray_circle(origin, dir, &center, radius),
            Primitive::Box { .. } => {
                if self.distance(origin) <= 0.0 {
                    return Some(0.0);
                }
                let k = self.box_corners().expect("a box has corners");
                (0..4)
                    .filter_map(|i| ray_segment(origin, dir, &k[i], &k[(i + 1) % 4]))
                    .min_by(f64::total_cmp)
            }
        }
    }

    /// Axis-aligned bounding box `(min, max)`.
    pub fn aabb(&self) -> (Point2, Point2) {
        match *self {
            Primitive::Segment { a, b } => (a.inf(&b), a.sup(&b)),
            Primitive::Circle { center, radius } => {
                let r = Point2::new(radius, radius);
                (center - r, center + r)
            }
            Primitive::Box { .. } => {
                let k = self.box_corners().expect("a box has corners");
                let lo = k[1..].iter().fold(k[0], |m, c| m.inf(c));
                let hi = k[1..].iter().fold(k[0], |m, c| m.sup(c));
                (lo, hi)
            }
        }
    }

    /// The shape's reference point: the centre of a circle or box, the midpoint of a segment.
    pub fn center(&self) -> Point2 {
        match *self {
            Primitive::Segment { a, b } => (a + b) * 0.5,
            Primitive::Circle { center, .. } | Primitive::Box { center, .. } => center,
        }
    }
}

/// Conservative test whether the closed segment `pq` can touch the axis-aligned box `[lo, hi]`
/// grown by `margin` metres on every side: `false` only if it certainly does not (separating-axis
/// test on x, y and the segment's normal). With `margin` far above the rounding of the exact
/// tests (1e-6 m against their ~1e-14 m in a world of tens of metres) it never rejects a pair an
/// exact test would accept, so it can prefilter them without changing any result.
#[inline]
pub fn segment_may_touch_aabb(
    p: &Point2,
    q: &Point2,
    lo: &Point2,
    hi: &Point2,
    margin: f64,
) -> bool {
    if p.x.max(q.x) < lo.x - margin
        || p.x.min(q.x) > hi.x + margin
        || p.y.max(q.y) < lo.y - margin
        || p.y.min(q.y) > hi.y + margin
    {
        return false;
    }
    let d = q - p;
    let c = (lo + hi) * 0.5 - p;
    let e = (hi - lo) * 0.5 + Point2::new(margin, margin);
    // Signed distance (times |d|) of the box centre from the segment's line, against the box's
    // half-width along the normal (−d.y, d.x).
    cross(&d, &c).abs() <= d.y.abs() * e.x + d.x.abs() * e.y
}

#[cfg(test)]
mod tests {
    use super::*;

    fn unit_box() -> Primitive {
        Primitive::Box {
            center: Point2::new(1.0, 2.0),
            half_extents: [1.0, 0.5],
            yaw: std::f64::consts::FRAC_PI_2,
        }
    }

    #[test]
    fn box_distance_and_ray() {
        let b = unit_box();
        // Rotated by 90°: spans x ∈ [0.5, 1.5], y ∈ [1, 3].
        assert!((b.distance(&Point2::new(1.0, 2.0)) + 0.5).abs() < 1e-12);
        assert!((b.distance(&Point2::new(3.5, 2.0)) - 2.0).abs() < 1e-12);
        assert!((b.distance(&Point2::new(2.5, 4.0)) - 2f64.sqrt()).abs() < 1e-12);
        let t = b
            .ray_cast(&Point2::new(-1.0, 2.5), &Point2::new(1.0, 0.0))
            .unwrap();
        assert!((t - 1.5).abs() < 1e-12);
        assert!(
            b.ray_cast(&Point2::new(-1.0, 3.5), &Point2::new(1.0, 0.0))
                .is_none()
        );
        let (lo, hi) = b.aabb();
        assert!((lo - Point2::new(0.5, 1.0)).norm() < 1e-12);
        assert!((hi - Point2::new(1.5, 3.0)).norm() < 1e-12);
    }

    #[test]
    fn segment_tests() {
        let p = Point2::new(0.0, 0.0);
        let q = Point2::new(2.0, 0.0);
        assert!(segments_intersect(
            &p,
            &q,
            &Point2::new(1.0, -1.0),
            &Point2::new(1.0, 1.0)
        ));
        assert!(!segments_intersect(
            &p,
            &q,
            &Point2::new(3.0, -1.0),
            &Point2::new(3.0, 1.0)
        ));
        // Touching at an endpoint counts.
        assert!(segments_intersect(
            &p,
            &q,
            &Point2::new(2.0, 0.0),
            &Point2::new(2.0, 1.0)
        ));
        let c = Primitive::Circle {
            center: Point2::new(1.0, 0.5),
            radius: 0.4,
        };
        assert!(!c.intersects_segment(&p, &q));
        assert!(c.intersects_segment(&p, &Point2::new(2.0, 0.4)));
        let t = ray_circle(&p, &Point2::new(1.0, 0.0), &Point2::new(5.0, 0.0), 1.0).unwrap();
        assert!((t - 4.0).abs() < 1e-12);
        assert!(ray_circle(&p, &Point2::new(-1.0, 0.0), &Point2::new(5.0, 0.0), 1.0).is_none());
    }

    /// The prefilter never rejects a pair the exact test accepts (random segments against random
    /// circles, boxes and segments, including touching, grazing and degenerate ones), and rejects
    /// most of the pairs that miss.
    #[test]
    fn aabb_prefilter_is_conservative_and_selective() {
        use rand::Rng;
        let mut rng = swarmslam_core::stream_rng(11, "prefilter");
        let pt = |rng: &mut swarmslam_core::SimRng| {
            // Snap half the coordinates to a 0.5 m grid so exact touches and collinear cases occur.
            let v: f64 = rng.random_range(-5.0..5.0);
            if rng.random::<bool>() {
                (v * 2.0).round() / 2.0
            } else {
                v
            }
        };
        let (mut misses, mut rejected) = (0_u32, 0_u32);
        for i in 0..20_000 {
            let shape = match i % 3 {
                0 => Primitive::Circle {
                    center: Point2::new(pt(&mut rng), pt(&mut rng)),
                    radius: rng.random_range(0.0..1.5),
                },
                1 => Primitive::Box {
                    center: Point2::new(pt(&mut rng), pt(&mut rng)),
                    half_extents: [rng.random_range(0.01..1.5), rng.random_range(0.01..1.5)],
                    yaw: if rng.random::<bool>() {
                        0.0
                    } else {
                        rng.random_range(-3.2..3.2)
                    },
                },
                _ => Primitive::Segment {
                    a: Point2::new(pt(&mut rng), pt(&mut rng)),
                    b: Point2::new(pt(&mut rng), pt(&mut rng)),
                },
            };
            let p = Point2::new(pt(&mut rng), pt(&mut rng));
            let q = if i % 50 == 0 {
                p
            } else {
                Point2::new(pt(&mut rng), pt(&mut rng))
            };
            let (lo, hi) = shape.aabb();
            let may = segment_may_touch_aabb(&p, &q, &lo, &hi, 1e-6);
            if shape.intersects_segment(&p, &q) {
                assert!(may, "{shape:?} touches {p:?}–{q:?} but was rejected");
            } else {
                misses += 1;
                rejected += u32::from(!may);
            }
        }
        assert!(
            rejected * 10 > misses * 7,
            "rejected {rejected} of {misses} misses"
        );
    }
}
