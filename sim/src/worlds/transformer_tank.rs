//! The inside of an oil-filled power-transformer tank, seen from above (docs/models.md#transformer-tank).
//!
//! The floor spans `[0, L] × [0, W]` (default 4 × 2.5 m). Geometry, with `r` the winding radius
//! (default 0.3 m) and every other length fixed in metres:
//!
//! - **Walls:** the four sides of the floor.
//! - **Windings:** three columns of radius `r` on the long axis `y = W/2`, centred at
//!   `x = L/2 + k·p`, `k ∈ {−1, 0, 1}`, pitch `p = 2r + 0.2` (a 0.2 m gap between columns, as on a
//!   three-limb core). Default centres 1.2, 2.0, 2.8.
//! - **Core clamps** (if `clamps_and_tap_changer`): the clamping plates at the two ends of the core,
//!   boxes 0.08 × (2r + 0.1) m at `x = L/2 ± (p + r + 0.1)`.
//! - **Tap-changer** (same switch): a 0.2 × 0.6 m box against the end wall `x = L`.
//! - **Point features** (unless `landmarks` replaces them), many alike as in a real tank:
//!   wall bolts on the rectangle 0.25 m inside the walls, 1 m apart along each side and centred on
//!   it (12 by default); 4 winding-support feet at `(L/2 ± p, W/2 ± (r + 0.15))`; 4 clamping bolts
//!   round each winding at 45°, 135°, 225°, 315° on radius `r + 0.05`. Default total 28.
//!   docs/models.md#transformer-tank asks for 16 features "0.5 m inside the walls, 1 m apart"; the rectangle 0.5 m inside
//!   the walls is the docs/models.md#transformer-tank route itself (3.0 × 1.5 m centred), and 16 features 1 m apart do not
//!   fit on its 9 m perimeter, so the wall features sit half-way between the wall and the route
//!   and the winding supports and bolts complete the set.
//! - **Inspection points:** one 0.2 m in front of each winding on the `y < W/2` side, and one
//!   0.2 m in front of the tap-changer.
//!
//! The docs/models.md#transformer-tank route rectangle `[0.5, L − 0.5] × [0.5, W − 0.5]` stays free: with the defaults a
//! 0.2 m sphere on it keeps at least 0.16 m from every obstacle (the clamps; the windings and the
//! tap-changer are 0.2 m or more away).

use super::parts::{aligned_box, circle, landmarks, points, rect_walls};
use crate::SimError;
use crate::config::{OilConfig, TankConfig};
use crate::geometry::ObstacleKind;
use crate::world::{Oil, WorldLayout};
use swarmslam_core::Point2;

/// Gap between neighbouring winding columns, metres.
const WINDING_GAP: f64 = 0.2;
/// Inset of the wall-bolt rectangle from the walls, metres.
const WALL_FEATURE_INSET: f64 = 0.25;
/// Spacing of the wall bolts, metres.
const WALL_FEATURE_SPACING: f64 = 1.0;
/// Depth (along x) and width (along y) of the tap-changer, metres.
const TAP_CHANGER: [f64; 2] = [0.2, 0.6];

/// Builds a validated tank ([`TankConfig::validate`]).
///
/// # Errors
/// [`SimError::Invalid`] if the core (windings and clamps) and the tap-changer do not fit the
/// floor with 0.1 m to spare.
pub fn build(cfg: &TankConfig) -> Result<WorldLayout, SimError> {
    let (l, w, r) = (cfg.length, cfg.width, cfg.winding_radius);
    let pitch = 2.0 * r + WINDING_GAP;
    let (cx, cy) = (l / 2.0, w / 2.0);
    let clamp_x = pitch + r + 0.1;
    let core_half = if cfg.clamps_and_tap_changer {
        clamp_x + 0.04
    } else {
        pitch + r
    };
    let tap = if cfg.clamps_and_tap_changer {
        TAP_CHANGER[0]
    } else {
        0.0
    };
    if cx - core_half < 0.1 || cx + core_half > l - tap - 0.1 {
        return Err(SimError::invalid(
            "world.length",
            format!(
                "the core ({:.2} m long with winding radius {r} m) and the tap-changer do not fit a {l} m tank",
                2.0 * core_half
            ),
        ));
    }
    if r + 0.15 > cy - 0.1 || (cfg.clamps_and_tap_changer && TAP_CHANGER[1] / 2.0 > cy - 0.1) {
        return Err(SimError::invalid(
            "world.width",
            format!("the windings (radius {r} m) do not fit a {w} m wide tank"),
        ));
    }

    let mut layout = WorldLayout {
        kind: "transformer_tank",
        bounds: (Point2::zeros(), Point2::new(l, w)),
        oil: Some(oil(&cfg.oil)),
        ..WorldLayout::default()
    };
    layout.obstacles = rect_walls(
        Point2::zeros(),
        Point2::new(l, w),
        ObstacleKind::Wall,
        "tank wall",
    );
    let windings: Vec<Point2> = (-1..=1)
        .map(|k| Point2::new(cx + f64::from(k) * pitch, cy))
        .collect();
    for c in &windings {
        layout
            .obstacles
            .push(circle([c.x, c.y], r, ObstacleKind::Winding, "winding"));
    }
    if cfg.clamps_and_tap_changer {
        for s in [-1.0, 1.0] {
            layout.obstacles.push(aligned_box(
                [cx + s * clamp_x, cy],
                [0.04, r + 0.05],
                ObstacleKind::Equipment,
                "core clamp",
            ));
        }
        layout.obstacles.push(aligned_box(
            [l - TAP_CHANGER[0] / 2.0, cy],
            [TAP_CHANGER[0] / 2.0, TAP_CHANGER[1] / 2.0],
            ObstacleKind::Equipment,
            "tap-changer",
        ));
    }

    let features = match &cfg.landmarks {
        Some(list) => points(list)
            .into_iter()
            .map(|p| (p, "point feature".to_owned()))
            .collect(),
        None => builtin_features(l, w, r, pitch, &windings),
    };
    layout.landmarks = landmarks(features);
    if let Some(list) = &cfg.inspection_points {
        layout.inspection_points = points(list);
    } else {
        layout.inspection_points = windings
            .iter()
            .map(|c| Point2::new(c.x, cy - r - 0.2))
            .collect();
        if cfg.clamps_and_tap_changer {
            layout
                .inspection_points
                .push(Point2::new(l - tap - 0.2, cy));
        }
    }
    Ok(layout)
}

/// Wall bolts, winding-support feet and winding bolts, in that order.
fn builtin_features(
    l: f64,
    w: f64,
    r: f64,
    pitch: f64,
    windings: &[Point2],
) -> Vec<(Point2, String)> {
    let mut out = Vec::new();
    let (cx, cy) = (l / 2.0, w / 2.0);
    let row = |len: f64| -> Vec<f64> {
        // Features 1 m apart, centred on the side, kept 0.25 m from the corners of the inset rectangle.
        let usable = len - 2.0 * WALL_FEATURE_INSET - 2.0 * WALL_FEATURE_INSET;
        if usable < 0.0 {
            return Vec::new();
        }
        let n = (usable / WALL_FEATURE_SPACING).floor() as usize + 1;
        (0..n)
            .map(|i| len / 2.0 + (i as f64 - (n as f64 - 1.0) / 2.0) * WALL_FEATURE_SPACING)
            .collect()
    };
    let inset = WALL_FEATURE_INSET;
    for x in row(l) {
        out.push((Point2::new(x, inset), "wall bolt".to_owned()));
    }
    for y in row(w) {
        out.push((Point2::new(l - inset, y), "wall bolt".to_owned()));
    }
    for x in row(l).into_iter().rev() {
        out.push((Point2::new(x, w - inset), "wall bolt".to_owned()));
    }
    for y in row(w).into_iter().rev() {
        out.push((Point2::new(inset, y), "wall bolt".to_owned()));
    }
    for (sx, sy) in [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
        let p = Point2::new(cx + sx * pitch, cy + sy * (r + 0.15));
        out.push((p, "winding support".to_owned()));
    }
    for c in windings {
        for k in 0..4 {
            let a = std::f64::consts::FRAC_PI_4 + f64::from(k) * std::f64::consts::FRAC_PI_2;
            let p = c + Point2::new(a.cos(), a.sin()) * (r + 0.05);
            out.push((p, "winding bolt".to_owned()));
        }
    }
    out
}

/// The oil of a validated `world.oil`.
fn oil(cfg: &OilConfig) -> Oil {
    Oil {
        density: cfg.density,
        viscosity: cfg.viscosity,
        drag_coefficient: cfg.drag_coefficient,
        current_sigma: cfg.current_sigma,
        current_tau: cfg.current_tau,
    }
}
