//! A 20 × 20 m urban gas-pipeline block `[0, 20]²` with valve wells, regulator boxes and a leak.
//!
//! **Layout `full`** (all lengths in metres):
//!
//! - A perimeter fence on the block's edge.
//! - A street grid: three east–west and three north–south streets, 3 m wide, centred on
//!   `x, y ∈ {2.5, 10, 17.5}`. Between them four 4.5 × 4.5 m blocks, `[4, 8.5]` and `[11.5, 16]`
//!   in each axis; a 1 m pavement runs between the outer streets and the fence.
//! - Buildings: one per block (the north-east one turned by 15°) and a garage in the north-west
//!   block; a fenced yard next to the south-east building; kerb stones (thin boxes) on the
//!   block edges facing the middle north–south street.
//! - Street furniture, all obstacles whose centre is a landmark: 3 regulator boxes
//!   (0.8 × 0.5 m) on the pavements, 4 hydrants (r 0.15) at block corners, 8 lamp posts (r 0.1)
//!   on the outer pavement, 3 bins (r 0.25); and 4 valve wells, flush covers in the streets
//!   (landmarks, no obstacle).
//! - Landmark ids: regulator boxes #1–#3 (0–2), valve wells #1–#4 (3–6), hydrants (7–10), lamp
//!   posts (11–18), bins (19–21). Key landmarks: regulator box #1, regulator box #2, valve well #3.
//! - Every street keeps at least 1.5 m from every obstacle on its centre line, so
//!   [`STREET_LOOP`] is drivable by a quadruped.
//!
//! **Layout `open`**: only the perimeter fence; the landmarks are the same points (now bare
//! features without obstacles), for the P1 routes that cross the whole block.
//!
//! **Overrides**: `landmarks` replaces the landmark list (obstacles stay); `key_landmarks` then
//! indexes into it, and defaults to none. The leak source defaults to the surface of regulator
//! box #2 (centre (6.25, 8.0)) on its downwind side, (6.65, 8.0) with the default wind (towards
//! +x), so that the plume runs east along the pavement south of the middle east–west street and
//! reaches the loop on that street. The concentration is zero inside the buildings and the box
//! (in the open layout, without obstacles, the source is the box's centre point).

use super::parts::{aligned_box, circle, landmarks, obstacle, points, rect_walls, segment};
use crate::config::{DistrictConfig, DistrictLayout};
use crate::geometry::{Obstacle, ObstacleKind, Primitive};
use crate::sensor::Plume;
use crate::world::WorldLayout;
use swarmslam_core::Point2;

/// Side of the block, metres.
pub const DISTRICT_SIZE: f64 = 20.0;

/// The default quadruped route in the full district: a closed loop along the street centre
/// lines, counter-clockwise: east along the south street, north on the east street to the
/// middle crossing row, west to the centre, north on the middle street, west along the north
/// street and back south on the west street (60 m, six 90° turns). Waypoints in metres; the
/// last equals the first.
pub const STREET_LOOP: [[f64; 2]; 7] = [
    [2.5, 2.5],
    [17.5, 2.5],
    [17.5, 10.0],
    [10.0, 10.0],
    [10.0, 17.5],
    [2.5, 17.5],
    [2.5, 2.5],
];

/// The built-in landmark ids of regulator box #1, regulator box #2 and valve well #3.
pub const DISTRICT_KEY_LANDMARKS: [u32; 3] = [0, 1, 5];

/// Regulator boxes: centre and half extents.
const REGULATOR_BOXES: [([f64; 2], [f64; 2]); 3] = [
    ([4.5, 6.25], [0.25, 0.4]),
    ([6.25, 8.0], [0.4, 0.25]),
    ([13.75, 15.6], [0.4, 0.25]),
];
const VALVE_WELLS: [[f64; 2]; 4] = [[2.5, 6.0], [13.0, 2.5], [10.0, 14.0], [17.5, 13.0]];
const HYDRANTS: [[f64; 2]; 4] = [[4.35, 4.35], [8.15, 11.85], [15.65, 4.35], [11.85, 15.65]];
const LAMP_POSTS: [[f64; 2]; 8] = [
    [6.25, 0.5],
    [13.75, 0.5],
    [19.5, 6.25],
    [19.5, 13.75],
    [13.75, 19.5],
    [6.25, 19.5],
    [0.5, 13.75],
    [0.5, 6.25],
];
const BINS: [[f64; 2]; 3] = [[7.5, 4.35], [15.65, 11.85], [4.35, 15.65]];

/// Number of built-in landmarks (when `world.landmarks` is not given).
pub(crate) fn builtin_landmark_count() -> usize {
    REGULATOR_BOXES.len() + VALVE_WELLS.len() + HYDRANTS.len() + LAMP_POSTS.len() + BINS.len()
}

/// Builds a validated district ([`DistrictConfig::validate`]).
pub fn build(cfg: &DistrictConfig) -> WorldLayout {
    let mut layout = WorldLayout {
        kind: "pipeline_district",
        bounds: (Point2::zeros(), Point2::new(DISTRICT_SIZE, DISTRICT_SIZE)),
        ..WorldLayout::default()
    };
    layout.obstacles = rect_walls(
        Point2::zeros(),
        Point2::new(DISTRICT_SIZE, DISTRICT_SIZE),
        ObstacleKind::Wall,
        "perimeter fence",
    );
    if cfg.layout == DistrictLayout::Full {
        layout.obstacles.extend(built_environment());
        layout.obstacles.extend(street_furniture());
    }
    match &cfg.landmarks {
        Some(list) => {
            let pts = points(list);
            layout.landmarks = landmarks(
                pts.into_iter()
                    .enumerate()
                    .map(|(i, p)| (p, format!("landmark {i}"))),
            );
        }
        None => {
            layout.landmarks = landmarks(builtin_landmarks());
            layout.key_landmarks = DISTRICT_KEY_LANDMARKS.to_vec();
        }
    }
    if let Some(keys) = &cfg.key_landmarks {
        // Inside the landmark list (validated).
        layout.key_landmarks = keys.iter().map(|&k| k as u32).collect();
    }
    let (centre, half) = REGULATOR_BOXES[1];
    let (source, solids) = if cfg.layout == DistrictLayout::Full {
        // The gas is not inside the buildings, nor inside the box it leaks from.
        let solids = layout
            .obstacles
            .iter()
            .filter(|o| o.kind == ObstacleKind::Building)
            .map(|o| o.shape.clone())
            .chain(std::iter::once(Primitive::Box {
                center: Point2::new(centre[0], centre[1]),
                half_extents: half,
                yaw: 0.0,
            }))
            .collect();
        let wind = cfg.leak.wind_direction_deg.to_radians();
        (leak_on_box_face(centre, half, wind), solids)
    } else {
        // The open layout has no box: the leak is the bare point.
        (Point2::new(centre[0], centre[1]), Vec::new())
    };
    layout.plume = Plume::from_config(&cfg.leak, source, solids);
    layout
}

/// Where a leak from an axis-aligned box of `centre` and `half` extents starts: the point of the
/// box's surface the ray from its centre in the wind direction `wind` (radians) leaves it at, so
/// the gas is released from the box's downwind side, not from inside the solid.
fn leak_on_box_face(centre: [f64; 2], half: [f64; 2], wind: f64) -> Point2 {
    let (s, c) = wind.sin_cos();
    let reach = |h: f64, d: f64| {
        if d.abs() > 1e-12 {
            h / d.abs()
        } else {
            f64::INFINITY
        }
    };
    let t = reach(half[0], c).min(reach(half[1], s));
    Point2::new(centre[0] + t * c, centre[1] + t * s)
}

/// Buildings, the garage, the yard fence and the kerbs.
fn built_environment() -> Vec<Obstacle> {
    let b = ObstacleKind::Building;
    let f = ObstacleKind::Fence;
    let mut out = vec![
        aligned_box([6.25, 6.25], [1.25, 1.25], b, "building"),
        aligned_box([13.5, 6.25], [1.0, 1.25], b, "building"),
        aligned_box([6.25, 13.75], [1.25, 1.25], b, "building"),
        obstacle(
            Primitive::Box {
                center: Point2::new(13.75, 13.75),
                half_extents: [1.0, 1.0],
                yaw: 15f64.to_radians(),
            },
            b,
            "building",
        ),
        aligned_box([7.95, 14.7], [0.25, 0.5], b, "garage"),
        segment([14.5, 5.0], [15.5, 5.0], f, "yard fence"),
        segment([15.5, 5.0], [15.5, 7.5], f, "yard fence"),
        segment([15.5, 7.5], [14.5, 7.5], f, "yard fence"),
    ];
    for c in [
        [8.425, 6.25],
        [11.575, 6.25],
        [8.425, 13.75],
        [11.575, 13.75],
    ] {
        out.push(aligned_box(c, [0.075, 0.75], f, "kerb"));
    }
    out
}

/// Regulator boxes, hydrants, lamp posts and bins, as obstacles.
fn street_furniture() -> Vec<Obstacle> {
    let o = ObstacleKind::Object;
    let mut out = Vec::new();
    for (i, (c, h)) in REGULATOR_BOXES.iter().enumerate() {
        out.push(aligned_box(*c, *h, o, &format!("regulator box #{}", i + 1)));
    }
    out.extend(HYDRANTS.iter().map(|&c| circle(c, 0.15, o, "hydrant")));
    out.extend(LAMP_POSTS.iter().map(|&c| circle(c, 0.1, o, "lamp post")));
    out.extend(BINS.iter().map(|&c| circle(c, 0.25, o, "bin")));
    out
}

/// The built-in landmarks, in id order.
fn builtin_landmarks() -> Vec<(Point2, String)> {
    let p = |c: [f64; 2]| Point2::new(c[0], c[1]);
    let mut out = Vec::new();
    for (i, (c, _)) in REGULATOR_BOXES.iter().enumerate() {
        out.push((p(*c), format!("regulator box #{}", i + 1)));
    }
    for (i, c) in VALVE_WELLS.iter().enumerate() {
        out.push((p(*c), format!("valve well #{}", i + 1)));
    }
    out.extend(HYDRANTS.iter().map(|&c| (p(c), "hydrant".to_owned())));
    out.extend(LAMP_POSTS.iter().map(|&c| (p(c), "lamp post".to_owned())));
    out.extend(BINS.iter().map(|&c| (p(c), "bin".to_owned())));
    out
}
