//! Reading `waypoints = [[x, y], …]` from a TOML data file (e.g. `data/bailey_example_webmap.toml`).

use crate::SimError;
use serde::Deserialize;
use std::path::Path;
use swarmslam_core::Point2;

/// The part of a data file a route reads; other keys (landmarks, provenance) are ignored.
#[derive(Deserialize)]
struct WaypointsFile {
    waypoints: Vec<[f64; 2]>,
}

/// The waypoints of the data file at `path` (already resolved against the scenario folder).
///
/// # Errors
/// [`SimError::DataFile`] (field `route.file`) if the file cannot be read or parsed, or holds a
/// non-finite coordinate.
pub fn read_waypoint_file(path: &Path) -> Result<Vec<Point2>, SimError> {
    let err = |message: String| SimError::DataFile {
        field: "route.file".into(),
        path: path.display().to_string(),
        message,
    };
    let text = std::fs::read_to_string(path).map_err(|e| err(e.to_string()))?;
    let file: WaypointsFile = toml::from_str(&text).map_err(|e| err(e.to_string()))?;
    file.waypoints
        .iter()
        .enumerate()
        .map(|(i, p)| {
            if p[0].is_finite() && p[1].is_finite() {
                Ok(Point2::new(p[0], p[1]))
            } else {
                Err(err(format!("waypoints[{i}] is not finite: {p:?}")))
            }
        })
        .collect()
}
