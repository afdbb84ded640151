//! Open ground with point landmarks (Bailey-style), optional objects and walls.
//!
//! Landmark ids, in order: `landmarks` (the scenario loader has appended those of
//! `landmarks_file`), then the centre of every object with `landmark = true`, in object order. Circles and boxes are
//! [`ObstacleKind::Object`]s, segments and rooms [`ObstacleKind::Wall`]s.
//!
//! Bounds: `bounds` if given; otherwise the box round every landmark and object grown by 10 m
//! (the route builder grows it further to hold the route, see [`super::grow_bounds`]); with
//! neither landmarks nor objects, `[−10, 10]²`.

use super::bounds::content_box;
use super::parts::{self, landmarks, obstacle, rect_walls};
use crate::config::{FieldConfig, ObstacleConfig};
use crate::geometry::{ObstacleKind, Primitive};
use crate::world::WorldLayout;
use swarmslam_core::Point2;

/// Margin round the content when the bounds are not given, metres.
pub const FIELD_BOUNDS_MARGIN: f64 = 10.0;

/// Builds a validated field ([`crate::config::WorldConfig::validate`]: finite landmarks, no
/// unread `landmarks_file`, objects of positive size, non-empty rooms and bounds).
pub fn build(cfg: &FieldConfig) -> WorldLayout {
    debug_assert!(cfg.landmarks_file.is_none(), "unread landmarks_file");
    let mut points: Vec<(Point2, String)> = parts::points(&cfg.landmarks)
        .into_iter()
        .map(|p| (p, "landmark".to_owned()))
        .collect();
    let mut layout = WorldLayout {
        kind: "landmark_field",
        ..WorldLayout::default()
    };
    for o in &cfg.objects {
        add_object(&mut layout, &mut points, o);
    }
    layout.landmarks = landmarks(points);
    layout.bounds = match cfg.bounds {
        Some([lo, hi]) => (Point2::new(lo[0], lo[1]), Point2::new(hi[0], hi[1])),
        None => match content_box(&layout) {
            Some((lo, hi)) => {
                let m = Point2::new(FIELD_BOUNDS_MARGIN, FIELD_BOUNDS_MARGIN);
                (lo - m, hi + m)
            }
            None => (Point2::new(-10.0, -10.0), Point2::new(10.0, 10.0)),
        },
    };
    layout
}

/// Adds one configured object (and its landmark, if asked).
fn add_object(layout: &mut WorldLayout, points: &mut Vec<(Point2, String)>, o: &ObstacleConfig) {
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
            let c = Point2::new(center[0], center[1]);
            let radius = *radius;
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
            let c = Point2::new(center[0], center[1]);
            let [lx, ly] = *size;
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
            let p = parts::points(&[*a, *b]);
            layout.obstacles.push(obstacle(
                Primitive::Segment { a: p[0], b: p[1] },
                ObstacleKind::Wall,
                "wall",
            ));
        }
        ObstacleConfig::Room { min, max } => {
            let p = parts::points(&[*min, *max]);
            layout
                .obstacles
                .extend(rect_walls(p[0], p[1], ObstacleKind::Wall, "room wall"));
        }
    }
}
