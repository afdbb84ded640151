//! The messages of [`super::Schema`] as JSON values: Foxglove's field names, the simulated time as
//! the timestamp, poses in the plane (z = 0, a rotation about z).

use serde_json::{Value, json};
use swarmslam_core::{Point2, Pose2};

/// Simulated time `t` (seconds) in nanoseconds, the MCAP log time; a negative or non-finite `t`
/// gives 0.
pub fn nanos(t: f64) -> u64 {
    if t.is_finite() && t > 0.0 {
        // Saturating: a time past u64::MAX ns (585 years) is clamped.
        (t * 1e9).round() as u64
    } else {
        0
    }
}

/// `{sec, nsec}` of `ns` nanoseconds.
fn timestamp(ns: u64) -> Value {
    json!({"sec": ns / 1_000_000_000, "nsec": ns % 1_000_000_000})
}

fn position(x: f64, y: f64) -> Value {
    json!({"x": x, "y": y, "z": 0.0})
}

/// `p` as a Foxglove `Pose`: position and the heading as a quaternion about z.
fn pose(p: &Pose2) -> Value {
    json!({"position": position(p.x, p.y), "orientation": rotation(p.theta)})
}

fn rotation(theta: f64) -> Value {
    let half = 0.5 * theta;
    json!({"x": 0.0, "y": 0.0, "z": half.sin(), "w": half.cos()})
}

/// A colour as `[r, g, b]` bytes and an opacity.
fn colour([r, g, b]: [u8; 3], a: f64) -> Value {
    json!({
        "r": f64::from(r) / 255.0,
        "g": f64::from(g) / 255.0,
        "b": f64::from(b) / 255.0,
        "a": a,
    })
}

/// A `foxglove.FrameTransform`: `child` at `p` in `parent` at time `ns`.
pub fn frame_transform(ns: u64, parent: &str, child: &str, p: &Pose2) -> Value {
    json!({
        "timestamp": timestamp(ns),
        "parent_frame_id": parent,
        "child_frame_id": child,
        "translation": position(p.x, p.y),
        "rotation": rotation(p.theta),
    })
}

/// A `foxglove.PoseInFrame`: `p` in `frame` at time `ns`.
pub fn pose_in_frame(ns: u64, frame: &str, p: &Pose2) -> Value {
    json!({"timestamp": timestamp(ns), "frame_id": frame, "pose": pose(p)})
}

/// A planar scan's geometry: the bearing of beam 0 and the step between beams, rad.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ScanGeometry {
    /// Bearing of the first beam in the sensor frame, rad.
    pub angle_min: f64,
    /// Angle between neighbouring beams, rad.
    pub angle_increment: f64,
}

/// A `foxglove.LaserScan` in `frame`, from the sensor mounted at `mount` in that frame, at time
/// `ns`. A beam without a return (`inf`, or any non-finite range) is written as 0 m: JSON has no
/// infinity, and 0 is below every lidar's minimum range.
pub fn laser_scan(
    ns: u64,
    frame: &str,
    mount: &Pose2,
    geometry: ScanGeometry,
    ranges: &[f64],
) -> Value {
    let last = ranges.len().saturating_sub(1) as f64;
    let ranges: Vec<f64> = ranges
        .iter()
        .map(|&r| if r.is_finite() { r } else { 0.0 })
        .collect();
    json!({
        "timestamp": timestamp(ns),
        "frame_id": frame,
        "pose": pose(mount),
        "start_angle": geometry.angle_min,
        "end_angle": geometry.angle_min + last * geometry.angle_increment,
        "ranges": ranges,
        "intensities": [],
    })
}

/// One labelled point of a [`scene_update`]: a position and, when known, its id.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Marker {
    /// Position in the entity's frame, m.
    pub at: Point2,
    /// Landmark id written beside it, if any.
    pub id: Option<u64>,
}

/// How a [`scene_update`] draws its markers.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MarkerStyle {
    /// Sphere diameter, m.
    pub diameter: f64,
    /// Colour `[r, g, b]`.
    pub rgb: [u8; 3],
}

/// A `foxglove.SceneUpdate` of one entity `id` in `frame` at time `ns`: a sphere per marker and
/// its id as a label. The entity lasts until one of the same id replaces it.
pub fn scene_update(
    ns: u64,
    frame: &str,
    id: &str,
    style: MarkerStyle,
    markers: &[Marker],
) -> Value {
    let d = style.diameter;
    let spheres: Vec<Value> = markers
        .iter()
        .map(|m| {
            json!({
                "pose": pose(&Pose2::new(m.at.x, m.at.y, 0.0)),
                "size": {"x": d, "y": d, "z": d},
                "color": colour(style.rgb, 0.9),
            })
        })
        .collect();
    let texts: Vec<Value> = markers
        .iter()
        .filter_map(|m| {
            let label = m.id?;
            Some(json!({
                "pose": pose(&Pose2::new(m.at.x + d, m.at.y + d, 0.0)),
                "billboard": true,
                "font_size": 14.0,
                "scale_invariant": true,
                "color": colour(style.rgb, 1.0),
                "text": label.to_string(),
            }))
        })
        .collect();
    json!({
        "deletions": [],
        "entities": [{
            "timestamp": timestamp(ns),
            "frame_id": frame,
            "id": id,
            "lifetime": {"sec": 0, "nsec": 0},
            "frame_locked": false,
            "metadata": [],
            "arrows": [],
            "cubes": [],
            "spheres": spheres,
            "cylinders": [],
            "lines": [],
            "triangles": [],
            "texts": texts,
            "models": [],
        }],
    })
}

/// A `swarmslam.MethaneSample`: `concentration` mg/m³ at time `ns`.
pub fn methane_sample(ns: u64, concentration: f64) -> Value {
    json!({"timestamp": timestamp(ns), "concentration": concentration})
}
