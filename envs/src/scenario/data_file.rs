//! The TOML data files a scenario names (`world.landmarks_file`, `route.file`), read once, at
//! load: their points are appended to the inline list (`world.landmarks`, `route.points`) and the
//! file key is cleared, so the loaded scenario is self-contained and the simulator reads no file.

use super::ScenarioFile;
use super::validate::Issue;
use serde::Deserialize;
use std::path::{Path, PathBuf};
use swarmslam_sim::config::{MAX_LIST, RouteConfig, WorldConfig};

/// A data file read at load and resolved into an inline list.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct DataFileOrigin {
    /// The scenario key that named the file: `world.landmarks_file` or `route.file`.
    pub field: &'static str,
    /// The file, absolute (resolved against the scenario's folder).
    pub path: PathBuf,
    /// Index in the inline list (`world.landmarks` or `route.points`) of the file's first point.
    pub first: usize,
    /// Number of points the file holds.
    pub count: usize,
}

/// Reads the data files `file` names (relative paths resolved against `origin`'s folder),
/// appends their points to the inline lists and clears the file keys.
///
/// # Errors
/// An [`Issue`] on the file key, as [`read_points`].
pub(crate) fn resolve_data_files(
    file: &mut ScenarioFile,
    origin: &Path,
) -> Result<Vec<DataFileOrigin>, Issue> {
    let folder = origin.parent().unwrap_or(Path::new(""));
    let read = |path: &Path, which: PointList, list: &mut Vec<[f64; 2]>| {
        let path = if path.is_relative() {
            let joined = folder.join(path);
            std::path::absolute(&joined).unwrap_or(joined)
        } else {
            path.to_owned()
        };
        let points = read_points(&path, which, which.field())?;
        let record = DataFileOrigin {
            field: which.field(),
            path,
            first: list.len(),
            count: points.len(),
        };
        list.extend(points);
        Ok::<_, Issue>(record)
    };
    let mut origins = Vec::new();
    if let WorldConfig::LandmarkField(f) = &mut file.world
        && let Some(p) = f.landmarks_file.take()
    {
        origins.push(read(&p, PointList::Landmarks, &mut f.landmarks)?);
    }
    if let RouteConfig::Waypoints {
        points, file: path, ..
    } = &mut file.route
        && let Some(p) = path.take()
    {
        origins.push(read(&p, PointList::Waypoints, points)?);
    }
    Ok(origins)
}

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

    /// The scenario key that names a file of this list.
    fn field(self) -> &'static str {
        match self {
            PointList::Landmarks => "world.landmarks_file",
            PointList::Waypoints => "route.file",
        }
    }
}

/// Reads list `which` of the data file at `path`, named by scenario key `field`. The file goes
/// through the same size guard as a scenario ([`super::MAX_FILE_BYTES`]).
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
