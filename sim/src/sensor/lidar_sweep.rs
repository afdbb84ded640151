//! The lidar-specific angular sweep over the static primitives of a world.
//!
//! Each primitive is tested only against the beams its angular span covers as seen from the
//! sensor: the span is computed from the sensor position (two fast `atan2` for a segment or a
//! box edge, one fast `atan2` and one `asin` for a circle), mapped to at most two contiguous beam-index
//! ranges, and the beams in them are intersected analytically in f64 (ray–segment, ray–circle;
//! a box is its front-facing edges, which are the only ones a ray from outside can hit first).
//! Primitives farther than the cast limit are skipped. Nothing here allocates.

use crate::geometry::{Obstacle, Primitive, point_segment_distance};
use std::f64::consts::{PI, TAU};
use swarmslam_core::{Point2, ScanLayout, wrap_angle};

/// Angular margin added on both sides of every span, radians. Spans are computed with
/// [`span_atan2`] (error below 2·10⁻⁶ rad); the margin makes sure a beam on the edge of a span is
/// tested, and the exact intersection test decides.
const SPAN_MARGIN: f64 = 1e-5;

/// `atan2(y, x)` to within 2·10⁻⁶ rad (1.7·10⁻⁶ measured), for span bounds only: an odd minimax polynomial for atan on
/// [0, 1] with octant reduction, several times cheaper than the libm call.
#[inline]
pub(crate) fn span_atan2(y: f64, x: f64) -> f64 {
    let (ax, ay) = (x.abs(), y.abs());
    let (num, den) = if ay > ax { (ax, ay) } else { (ay, ax) };
    if den == 0.0 {
        return 0.0;
    }
    let t = num / den;
    let t2 = t * t;
    let mut a = t
        * (0.999_977_26
            + t2 * (-0.332_623_47
                + t2 * (0.193_543_46
                    + t2 * (-0.116_432_87 + t2 * (0.052_653_32 - t2 * 0.011_721_20)))));
    if ay > ax {
        a = std::f64::consts::FRAC_PI_2 - a;
    }
    if x < 0.0 {
        a = PI - a;
    }
    if y < 0.0 { -a } else { a }
}

/// A two-sided wall segment.
#[derive(Clone, Debug)]
struct Wall {
    a: Point2,
    b: Point2,
}

/// A solid box: corners counter-clockwise and the frame for the inside test.
#[derive(Clone, Debug)]
struct SolidBox {
    corners: [Point2; 4],
    center: Point2,
    cos: f64,
    sin: f64,
    half: [f64; 2],
    bounding_radius: f64,
}

/// A solid circle.
#[derive(Clone, Debug)]
struct Disc {
    center: Point2,
    radius: f64,
}

/// The static primitives of a world in the form the sweep reads.
#[derive(Clone, Debug, Default)]
pub(crate) struct SweepShapes {
    walls: Vec<Wall>,
    boxes: Vec<SolidBox>,
    discs: Vec<Disc>,
}

impl SweepShapes {
    /// Sorts the obstacles of a world by shape.
    pub(crate) fn new(obstacles: &[Obstacle]) -> Self {
        let mut s = Self::default();
        for o in obstacles {
            match o.shape {
                Primitive::Segment { a, b } => s.walls.push(Wall { a, b }),
                Primitive::Circle { center, radius } => s.discs.push(Disc { center, radius }),
                Primitive::Box {
                    center,
                    half_extents,
                    yaw,
                } => s.boxes.push(SolidBox {
                    corners: o.shape.box_corners().expect("a box has corners"),
                    center,
                    cos: yaw.cos(),
                    sin: yaw.sin(),
                    half: half_extents,
                    bounding_radius: half_extents[0].hypot(half_extents[1]),
                }),
            }
        }
        s
    }
}

/// Maps angular spans to beam-index ranges.
#[derive(Clone, Debug)]
pub(crate) struct BeamFan {
    beams: usize,
    full_circle: bool,
    angle_min: f64,
    inv_increment: f64,
    /// Angle of the last beam relative to the first, `(B − 1)·Δφ`.
    extent: f64,
}

/// Up to two inclusive index ranges.
type Ranges = ([(usize, usize); 2], usize);

impl BeamFan {
    /// The fan of a scan layout; `full_circle` when the beams close the circle.
    pub(crate) fn new(layout: &ScanLayout, full_circle: bool) -> Self {
        Self {
            beams: layout.beams,
            full_circle,
            angle_min: layout.angle_min,
            inv_increment: 1.0 / layout.angle_increment,
            extent: (layout.beams - 1) as f64 * layout.angle_increment,
        }
    }

    /// The beams whose world angle `θ + φ_j` lies in `[lo, lo + width]` (radians, `width ≥ 0`).
    #[inline]
    pub(crate) fn ranges(&self, lo: f64, width: f64, theta: f64) -> Ranges {
        let mut out = ([(0, 0); 2], 0);
        let b = self.beams as i64;
        let mut a = lo - theta - self.angle_min;
        a -= TAU * (a / TAU).floor();
        if self.full_circle {
            if width + 2.0 * SPAN_MARGIN >= TAU {
                out.0[0] = (0, self.beams - 1);
                out.1 = 1;
                return out;
            }
            let mut k0 = ((a - SPAN_MARGIN) * self.inv_increment).ceil() as i64;
            let mut k1 = ((a + width + SPAN_MARGIN) * self.inv_increment).floor() as i64;
            if k1 < k0 {
                return out;
            }
            if k1 - k0 + 1 >= b {
                out.0[0] = (0, self.beams - 1);
                out.1 = 1;
                return out;
            }
            if k0 >= b {
                k0 -= b;
                k1 -= b;
            }
            let k0 = k0.max(0);
            if k1 < b {
                out.0[0] = (k0 as usize, k1 as usize);
                out.1 = 1;
            } else {
                out.0[0] = (k0 as usize, self.beams - 1);
                out.0[1] = (0, (k1 - b) as usize);
                out.1 = 2;
            }
        } else {
            for (s, e) in [(a, a + width), (a - TAU, a + width - TAU)] {
                let s = (s - SPAN_MARGIN).max(0.0);
                let e = (e + SPAN_MARGIN).min(self.extent);
                if e < s {
                    continue;
                }
                let k0 = (s * self.inv_increment).ceil() as i64;
                let k1 = ((e * self.inv_increment).floor() as i64).min(b - 1);
                if k0 <= k1 {
                    out.0[out.1] = (k0 as usize, k1 as usize);
                    out.1 += 1;
                }
            }
        }
        out
    }
}

/// The world-frame ray directions of one scan and the sensor position.
pub(crate) struct Rays<'a> {
    /// Sensor position, metres.
    pub origin: Point2,
    /// Sensor heading, radians.
    pub theta: f64,
    /// Unit direction x of each beam.
    pub dx: &'a [f64],
    /// Unit direction y of each beam.
    pub dy: &'a [f64],
}

/// Lowers `out[j]` to the distance of the first static hit of every beam, for hits nearer than
/// the value already in `out[j]` (the caller fills it with the cast limit). If the sensor is
/// inside a solid circle or box every beam reads 0, as a solid ray cast does.
pub(crate) fn sweep_static(
    shapes: &SweepShapes,
    fan: &BeamFan,
    rays: &Rays<'_>,
    limit: f64,
    out: &mut [f64],
) {
    let p = rays.origin;
    if shapes
        .discs
        .iter()
        .any(|c| (c.center - p).norm_squared() <= c.radius * c.radius)
        || shapes.boxes.iter().any(|b| inside_box(b, &p))
    {
        out.fill(0.0);
        return;
    }
    for w in &shapes.walls {
        if point_segment_distance(&p, &w.a, &w.b) >= limit {
            continue;
        }
        sweep_segment(fan, rays, &w.a, &w.b, out);
    }
    for b in &shapes.boxes {
        if (b.center - p).norm() - b.bounding_radius >= limit {
            continue;
        }
        for i in 0..4 {
            let a = b.corners[i];
            let e = b.corners[(i + 1) % 4] - a;
            // Counter-clockwise corners: the outward normal is the edge turned by −90°; only
            // edges facing the sensor can be hit first.
            if e.y * (p.x - a.x) - e.x * (p.y - a.y) > 0.0 {
                sweep_segment(fan, rays, &a, &b.corners[(i + 1) % 4], out);
            }
        }
    }
    for c in &shapes.discs {
        let w = c.center - p;
        let d2 = w.norm_squared();
        let d = d2.sqrt();
        if d - c.radius >= limit {
            continue;
        }
        let half = (c.radius / d).asin();
        let mid = span_atan2(w.y, w.x);
        let r2 = c.radius * c.radius;
        let (ranges, n) = fan.ranges(mid - half, 2.0 * half, rays.theta);
        for &(s, e) in &ranges[..n] {
            let beams = out[s..=e]
                .iter_mut()
                .zip(&rays.dx[s..=e])
                .zip(&rays.dy[s..=e]);
            for ((o, &x), &y) in beams {
                let tc = w.x * x + w.y * y;
                let disc = r2 - d2 + tc * tc;
                if disc >= 0.0 {
                    let t = tc - disc.sqrt();
                    if t >= 0.0 && t < *o {
                        *o = t;
                    }
                }
            }
        }
    }
}

/// Whether `p` is inside (or on) a box.
#[inline]
fn inside_box(b: &SolidBox, p: &Point2) -> bool {
    let d = p - b.center;
    (b.cos * d.x + b.sin * d.y).abs() <= b.half[0]
        && (-b.sin * d.x + b.cos * d.y).abs() <= b.half[1]
}

/// Intersects the beams in the angular span of segment `ab` with it.
#[inline]
fn sweep_segment(fan: &BeamFan, rays: &Rays<'_>, a: &Point2, b: &Point2, out: &mut [f64]) {
    let wa = a - rays.origin;
    let wb = b - rays.origin;
    let alpha_a = span_atan2(wa.y, wa.x);
    let alpha_b = span_atan2(wb.y, wb.x);
    let delta = wrap_angle(alpha_b - alpha_a);
    // A sensor on the segment's line between its ends sees it edge-on: a span of π either way.
    let (lo, width) = if delta >= 0.0 {
        (alpha_a, delta)
    } else {
        (alpha_b, -delta)
    };
    let width = if width >= PI - 1e-12 { PI } else { width };
    let e = b - a;
    let we = wa.x * e.y - wa.y * e.x;
    let (ranges, n) = fan.ranges(lo, width, rays.theta);
    for &(s, end) in &ranges[..n] {
        let beams = out[s..=end]
            .iter_mut()
            .zip(&rays.dx[s..=end])
            .zip(&rays.dy[s..=end]);
        for ((o, &x), &y) in beams {
            let inv = 1.0 / (x * e.y - y * e.x);
            let t = we * inv;
            let u = (wa.x * y - wa.y * x) * inv;
            if t >= 0.0 && t < *o && (0.0..=1.0).contains(&u) {
                *o = t;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn fan(beams: usize, fov_deg: f64) -> BeamFan {
        let full = fov_deg == 360.0;
        let fov = fov_deg.to_radians();
        let (angle_min, angle_increment) = if full {
            (-PI, TAU / beams as f64)
        } else {
            (-fov / 2.0, fov / (beams - 1) as f64)
        };
        let layout = ScanLayout {
            angle_min,
            angle_increment,
            beams,
            range_min: 0.1,
            range_max: 10.0,
        };
        BeamFan::new(&layout, full)
    }

    /// Brute-force list of the beams whose angle is in the span.
    fn brute(f: &BeamFan, inc: f64, lo: f64, w: f64, theta: f64) -> Vec<usize> {
        (0..f.beams)
            .filter(|&j| {
                let phi = theta + f.angle_min + j as f64 * inc;
                let rel = (phi - lo).rem_euclid(TAU);
                rel <= w + 1e-12 || rel >= TAU - 1e-12
            })
            .collect()
    }

    fn listed(r: Ranges) -> Vec<usize> {
        let mut v: Vec<usize> = r.0[..r.1].iter().flat_map(|&(s, e)| s..=e).collect();
        v.sort_unstable();
        v.dedup();
        v
    }

    #[test]
    fn span_atan2_is_within_two_microradians() {
        let mut worst: f64 = 0.0;
        for k in 0..200_000 {
            let a = -PI + TAU * f64::from(k) / 200_000.0;
            let r = 0.01 + f64::from(k % 97);
            let (y, x) = (r * a.sin(), r * a.cos());
            worst = worst.max(wrap_angle(span_atan2(y, x) - y.atan2(x)).abs());
        }
        assert!(worst < 2e-6, "{worst}");
        assert_eq!(span_atan2(0.0, 0.0), 0.0);
    }

    #[test]
    fn ranges_match_brute_force() {
        for (beams, fov) in [
            (360, 360.0),
            (7, 360.0),
            (520, 180.0),
            (1081, 270.0),
            (5, 90.0),
        ] {
            let f = fan(beams, fov);
            let inc = if fov == 360.0 {
                TAU / beams as f64
            } else {
                fov.to_radians() / (beams - 1) as f64
            };
            for k in 0..400 {
                let lo = -7.0 + 0.0731 * k as f64;
                let w = (0.37 * k as f64).rem_euclid(3.0);
                let theta = 0.013 * k as f64 - 2.0;
                let got = listed(f.ranges(lo, w, theta));
                let want = brute(&f, inc, lo, w, theta);
                // The fan may add beams within the margin, never miss one.
                assert!(
                    want.iter().all(|j| got.contains(j)),
                    "{beams} {fov} {lo} {w}: {got:?} vs {want:?}"
                );
                assert!(
                    got.len() <= want.len() + 2,
                    "{beams} {fov}: {} vs {}",
                    got.len(),
                    want.len()
                );
            }
        }
    }
}
