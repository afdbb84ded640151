//! [`DrawRole`]: what a drawn thing shows, and the one colour table of every renderer.

use crate::geometry::ObstacleKind;

/// An sRGB colour, `[red, green, blue]`.
pub type Rgb = [u8; 3];

/// What a shape shows, so that a renderer can pick its style; [`DrawRole::rgb`] gives its colour.
///
/// The same table colours the Gym frame, `report.svg` and the inspector; a renderer may add
/// opacity (a plume, a particle cloud) but does not pick colours of its own.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum DrawRole {
    /// Outside the world's bounds.
    Outside,
    /// The floor inside the world's bounds.
    Floor,
    /// The outline of the world's bounds.
    Bounds,
    /// Outer walls, fences, room walls.
    Wall,
    /// Building footprints.
    Building,
    /// Inner fences and kerbs.
    Fence,
    /// Transformer windings.
    Winding,
    /// Core clamps, tap-changer.
    Equipment,
    /// Street furniture, trees, posts, parked cars.
    Object,
    /// A moving obstacle.
    Mover,
    /// A point landmark.
    Landmark,
    /// A key landmark (reported separately).
    KeyLandmark,
    /// An inspection point, or a task's target still to visit.
    Inspection,
    /// A task's target already visited.
    Visited,
    /// The gas-leak source (and its success radius).
    LeakSource,
    /// The methane plume, drawn with an opacity that grows with the concentration.
    Plume,
    /// A route the robot follows.
    Route,
    /// The robot's body at its true pose.
    Robot,
    /// The true path and heading.
    Truth,
    /// Lidar rays and hits.
    LidarHit,
    /// Everything of estimator `i` (scenario order): path, pose, particles, map, grid.
    Estimate(usize),
    /// The highlight of a selected or dragged thing (inspector).
    Selection,
}

/// Tableau 10 (as in matplotlib) without its brown, which is the landmarks' colour: distinct on
/// screen and in print.
const ESTIMATE_CYCLE: [Rgb; 9] = [
    [31, 119, 180],
    [255, 127, 14],
    [44, 160, 44],
    [214, 39, 40],
    [148, 103, 189],
    [227, 119, 194],
    [127, 127, 127],
    [188, 189, 34],
    [23, 190, 207],
];

impl DrawRole {
    /// The role's colour. Estimators cycle through nine colours in scenario order.
    pub const fn rgb(self) -> Rgb {
        match self {
            DrawRole::Outside => [225, 225, 225],
            DrawRole::Floor => [252, 252, 250],
            DrawRole::Bounds => [180, 180, 180],
            DrawRole::Wall => [60, 60, 60],
            DrawRole::Building => [110, 110, 115],
            DrawRole::Fence => [140, 90, 50],
            DrawRole::Winding => [184, 115, 51],
            DrawRole::Equipment => [90, 120, 150],
            DrawRole::Object => [120, 130, 60],
            DrawRole::Mover => [110, 60, 160],
            DrawRole::Landmark => [140, 86, 75],
            DrawRole::KeyLandmark => [200, 30, 120],
            DrawRole::Inspection => [240, 140, 0],
            DrawRole::Visited => [40, 170, 60],
            DrawRole::LeakSource => [220, 20, 20],
            DrawRole::Plume => [255, 120, 0],
            DrawRole::Route => [150, 190, 230],
            DrawRole::Robot => [20, 150, 50],
            DrawRole::Truth => [20, 20, 20],
            DrawRole::LidarHit => [230, 30, 30],
            DrawRole::Estimate(i) => ESTIMATE_CYCLE[i % ESTIMATE_CYCLE.len()],
            DrawRole::Selection => [255, 140, 0],
        }
    }

    /// Whether the role is a solid obstacle (a renderer may fill its closed shapes).
    pub const fn is_obstacle(self) -> bool {
        matches!(
            self,
            DrawRole::Wall
                | DrawRole::Building
                | DrawRole::Fence
                | DrawRole::Winding
                | DrawRole::Equipment
                | DrawRole::Object
                | DrawRole::Mover
        )
    }
}

impl From<ObstacleKind> for DrawRole {
    fn from(k: ObstacleKind) -> Self {
        match k {
            ObstacleKind::Wall => DrawRole::Wall,
            ObstacleKind::Building => DrawRole::Building,
            ObstacleKind::Fence => DrawRole::Fence,
            ObstacleKind::Winding => DrawRole::Winding,
            ObstacleKind::Equipment => DrawRole::Equipment,
            ObstacleKind::Object => DrawRole::Object,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every colour a picture must tell apart: the world's roles and the first estimators.
    const DISTINCT: [DrawRole; 21] = [
        DrawRole::Floor,
        DrawRole::Bounds,
        DrawRole::Wall,
        DrawRole::Building,
        DrawRole::Fence,
        DrawRole::Winding,
        DrawRole::Equipment,
        DrawRole::Object,
        DrawRole::Mover,
        DrawRole::Landmark,
        DrawRole::KeyLandmark,
        DrawRole::Inspection,
        DrawRole::Visited,
        DrawRole::LeakSource,
        DrawRole::Plume,
        DrawRole::Route,
        DrawRole::Robot,
        DrawRole::Truth,
        DrawRole::LidarHit,
        DrawRole::Estimate(0),
        DrawRole::Estimate(1),
    ];

    #[test]
    fn roles_have_distinct_colours_and_estimators_cycle() {
        for (i, a) in DISTINCT.iter().enumerate() {
            for b in &DISTINCT[i + 1..] {
                assert_ne!(a.rgb(), b.rgb(), "{a:?} and {b:?}");
            }
        }
        for i in 0..ESTIMATE_CYCLE.len() {
            assert_ne!(DrawRole::Estimate(i).rgb(), DrawRole::Landmark.rgb());
            assert_eq!(DrawRole::Estimate(i).rgb(), DrawRole::Estimate(i + 9).rgb());
        }
    }
}
