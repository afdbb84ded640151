//! Point lists read from the TOML data files a scenario names (`world.landmarks_file`,
//! `route.file`), for validation: the simulator reads them again when it builds the world.

use super::validate::Issue;
use serde::Deserialize;
use std::path::Path;
use swarmslam_sim::validate::MAX_LIST;

/// The keys a data file may hold; any other key (source, licence, units) is metadata and ignored.
#[derive(Deserialize)]
struct DataFile {
    #[serde(default)]
    landmarks: Option<Vec<[f64; 2]>>,
    #[serde(default)]
    waypoints: Option<Vec<[f64; 2]>>,
}

/// Which list of a data file to read.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum PointList {
    /// `landmarks = [[x, y], …]`.
    Landmarks,
    /// `waypoints = [[x, y], …]`.
    Waypoints,
}

impl PointList {
    fn key(self) -> &'static str {
        match self {
            PointList::Landmarks => "landmarks",
            PointList::Waypoints => "waypoints",
        }
    }
}

/// Reads list `which` of the data file at `path`, named by scenario key `field`.
///
/// # Errors
/// An [`Issue`] on `field` if the file cannot be read or parsed, lacks the list, holds more than
/// [`MAX_LIST`] points, or holds a non-finite coordinate.
pub(crate) fn read_points(
    path: &Path,
    which: PointList,
    field: &str,
) -> Result<Vec<[f64; 2]>, Issue> {
    let fail = |m: String| Issue::new(field, format!("data file {}: {m}", path.display()));
    let text = super::load::read_text(path).map_err(|e| fail(super::error::io_message(&e)))?;
    let data: DataFile = toml::from_str(&text).map_err(|e| {
        let at = e
            .span()
            .map(|s| {
                let (l, c) = super::source_map::SourceMap::unindexed(&text).line_column(s.start);
                format!("{l}:{c}: ")
            })
            .unwrap_or_default();
        fail(format!("{at}{}", super::error::one_line(e.message())))
    })?;
    let key = which.key();
    let points = match which {
        PointList::Landmarks => data.landmarks,
        PointList::Waypoints => data.waypoints,
    }
    .ok_or_else(|| fail(format!("has no `{key}` list")))?;
    if points.len() > MAX_LIST {
        return Err(fail(format!(
            "{} {key} exceed the limit of {MAX_LIST}",
            points.len()
        )));
    }
    for (i, p) in points.iter().enumerate() {
        if let Some(j) = p.iter().position(|x| !x.is_finite()) {
            return Err(fail(format!(
                "{key}[{i}][{j}] must be a finite number, got {}",
                p[j]
            )));
        }
    }
    Ok(points)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_lists_and_rejects_bad_files() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("d.toml");
        std::fs::write(&p, "units = \"m\"\nwaypoints = [[1.0, 2.0], [3, 4]]\n").unwrap();
        assert_eq!(
            read_points(&p, PointList::Waypoints, "route.file").unwrap(),
            vec![[1.0, 2.0], [3.0, 4.0]]
        );
        let e = read_points(&p, PointList::Landmarks, "world.landmarks_file").unwrap_err();
        assert_eq!(e.field, "world.landmarks_file");
        assert!(
            e.message.ends_with("has no `landmarks` list"),
            "{}",
            e.message
        );
        std::fs::write(&p, "waypoints = [[1.0, nan]]\n").unwrap();
        let e = read_points(&p, PointList::Waypoints, "route.file").unwrap_err();
        assert!(
            e.message
                .ends_with("waypoints[0][1] must be a finite number, got NaN"),
            "{}",
            e.message
        );
        let e = read_points(
            &dir.path().join("none.toml"),
            PointList::Waypoints,
            "route.file",
        )
        .unwrap_err();
        assert!(
            e.message.ends_with("No such file or directory"),
            "{}",
            e.message
        );
    }
}
