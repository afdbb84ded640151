//! Open ground with point landmarks (Bailey-style), optional objects and walls.
//!
//! Landmark ids, in order: the inline `landmarks`, then those of `landmarks_file`, then the centre
//! of every object with `landmark = true`, in object order. Circles and boxes are
//! [`ObstacleKind::Object`]s, segments and rooms [`ObstacleKind::Wall`]s.
//!
//! Bounds: `bounds` if given; otherwise the box round every landmark and object grown by 10 m
//! (the route builder grows it further to hold the route, see [`super::grow_bounds`]); with
//! neither landmarks nor objects, `[−10, 10]²`.

use super::bounds::content_box;
use super::parts::{finite_points, landmarks, obstacle, positive, rect_walls};
use crate::SimError;
use crate::config::{FieldConfig, ObstacleConfig};
use crate::geometry::{ObstacleKind, Primitive};
use crate::world::WorldLayout;
use serde::Deserialize;
use std::path::Path;
use swarmslam_core::Point2;

/// Margin round the content when the bounds are not given, metres.
pub const FIELD_BOUNDS_MARGIN: f64 = 10.0;

/// The part of a landmarks data file this builder reads; other keys are ignored.
#[derive(Deserialize)]
struct LandmarksFile {
    landmarks: Vec<[f64; 2]>,
}

/// Builds the field.
///
/// # Errors
/// [`SimError::DataFile`] (field `world.landmarks_file`) if the file cannot be read or parsed or
/// holds non-finite coordinates; [`SimError::Invalid`] for non-finite landmarks, objects of
/// non-positive size, zero-length segments, empty rooms or bounds with `min ≥ max`.
pub fn build(cfg: &FieldConfig) -> Result<WorldLayout, SimError> {
    let mut points: Vec<(Point2, String)> = finite_points("world.landmarks", &cfg.landmarks)?
        .into_iter()
        .map(|p| (p, "landmark".to_owned()))
        .collect();
    if let Some(path) = &cfg.landmarks_file {
        points.extend(
            read_landmarks_file(path)?
                .into_iter()
                .map(|p| (p, "landmark".to_owned())),
        );
    }
    let mut layout = WorldLayout {
        kind: "landmark_field",
        ..WorldLayout::default()
    };
    for (i, o) in cfg.objects.iter().enumerate() {
        add_object(&mut layout, &mut points, o, &format!("world.objects[{i}]"))?;
    }
    layout.landmarks = landmarks(points);
    layout.bounds = match cfg.bounds {
        Some([lo, hi]) => {
            let p = finite_points("world.bounds", &[lo, hi])?;
            if p[0].x >= p[1].x || p[0].y >= p[1].y {
                return Err(SimError::invalid(
                    "world.bounds",
                    "needs min < max in x and y",
                ));
            }
            (p[0], p[1])
        }
        None => match content_box(&layout) {
            Some((lo, hi)) => {
                let m = Point2::new(FIELD_BOUNDS_MARGIN, FIELD_BOUNDS_MARGIN);
                (lo - m, hi + m)
            }
            None => (Point2::new(-10.0, -10.0), Point2::new(10.0, 10.0)),
        },
    };
    Ok(layout)
}

/// Reads `landmarks = [[x, y], …]` from a TOML data file.
fn read_landmarks_file(path: &Path) -> Result<Vec<Point2>, SimError> {
    let err = |message: String| SimError::DataFile {
        field: "world.landmarks_file".to_owned(),
        path: path.display().to_string(),
        message,
    };
    let text = std::fs::read_to_string(path).map_err(|e| err(e.to_string()))?;
    let file: LandmarksFile = toml::from_str(&text).map_err(|e| err(e.to_string()))?;
    finite_points("landmarks", &file.landmarks).map_err(|e| err(e.to_string()))
}

/// Adds one configured object (and its landmark, if asked).
fn add_object(
    layout: &mut WorldLayout,
    points: &mut Vec<(Point2, String)>,
    o: &ObstacleConfig,
    field: &str,
) -> Result<(), SimError> {
    let label_or = |l: &str, d: &str| {
        if l.is_empty() {
            d.to_owned()
        } else {
            l.to_owned()
        }
    };
    match o {
        ObstacleConfig::Circle {
            center,
            radius,
            landmark,
            label,
        } => {
            let c = finite_points(&format!("{field}.center"), &[*center])?[0];
            let radius = positive(&format!("{field}.radius"), *radius)?;
            let label = label_or(label, "circle");
            layout.obstacles.push(obstacle(
                Primitive::Circle { center: c, radius },
                ObstacleKind::Object,
                &label,
            ));
            if *landmark {
                points.push((c, label));
            }
        }
        ObstacleConfig::Box {
            center,
            size,
            yaw_deg,
            landmark,
            label,
        } => {
            let c = finite_points(&format!("{field}.center"), &[*center])?[0];
            let lx = positive(&format!("{field}.size[0]"), size[0])?;
            let ly = positive(&format!("{field}.size[1]"), size[1])?;
            if !yaw_deg.is_finite() {
                return Err(SimError::invalid(
                    format!("{field}.yaw_deg"),
                    "must be finite",
                ));
            }
            let label = label_or(label, "box");
            let shape = Primitive::Box {
                center: c,
                half_extents: [lx / 2.0, ly / 2.0],
                yaw: yaw_deg.to_radians(),
            };
            layout
                .obstacles
                .push(obstacle(shape, ObstacleKind::Object, &label));
            if *landmark {
                points.push((c, label));
            }
        }
        ObstacleConfig::Segment { a, b } => {
            let p = finite_points(field, &[*a, *b])?;
            if (p[1] - p[0]).norm() <= 0.0 {
                return Err(SimError::invalid(
                    format!("{field}.b"),
                    "a segment needs a ≠ b",
                ));
            }
            layout.obstacles.push(obstacle(
                Primitive::Segment { a: p[0], b: p[1] },
                ObstacleKind::Wall,
                "wall",
            ));
        }
        ObstacleConfig::Room { min, max } => {
            let p = finite_points(field, &[*min, *max])?;
            if p[0].x >= p[1].x || p[0].y >= p[1].y {
                return Err(SimError::invalid(
                    format!("{field}.max"),
                    "a room needs min < max in x and y",
                ));
            }
            layout
                .obstacles
                .extend(rect_walls(p[0], p[1], ObstacleKind::Wall, "room wall"));
        }
    }
    Ok(())
}
