//! Why a scenario could not be loaded: one message naming the file, the line and column where
//! known, and the offending key path.

use std::fmt;
use std::path::{Path, PathBuf};
use thiserror::Error;

/// Where in a scenario file an error sits: the file and, when known, a 1-based line and column.
///
/// Displays as `file:line:column` or, without a position, `file`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Origin {
    /// The scenario file, as the user named it.
    pub file: PathBuf,
    /// 1-based line and column (in characters), when the error could be located in the source.
    pub position: Option<(usize, usize)>,
}

impl Origin {
    /// An origin without a position.
    pub fn file(file: impl Into<PathBuf>) -> Self {
        Self {
            file: file.into(),
            position: None,
        }
    }
}

impl fmt::Display for Origin {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.file.display())?;
        if let Some((line, column)) = self.position {
            write!(f, ":{line}:{column}")?;
        }
        Ok(())
    }
}

/// Why a scenario could not be loaded.
///
/// Every variant displays as a single line, e.g.
/// `scenarios/x.toml:12:10: sensors.lidar.sigma0: must be ≥ 0, got -0.1`, so a CLI can print
/// `error: {e}` and nothing else.
#[derive(Debug, Error)]
pub enum ScenarioError {
    /// The scenario file could not be read.
    #[error("cannot read {}: {}", path.display(), io_message(source))]
    Read {
        /// The file.
        path: PathBuf,
        /// The underlying I/O error.
        #[source]
        source: std::io::Error,
    },
    /// The text is not TOML, or does not match the scenario schema (unknown key, wrong type,
    /// missing key). `field` is the key path when it could be determined.
    #[error("{origin}: {}{message}", field_prefix(field.as_deref()))]
    Parse {
        /// File and position.
        origin: Origin,
        /// Key path such as `robot.wheelbase` or `estimators[1]`, when known.
        field: Option<String>,
        /// What is wrong (one line).
        message: String,
    },
    /// An override (`key = value` written into the text before parsing, see
    /// [`super::apply_overrides`]) cannot be applied: a malformed key, an index past the end of
    /// an array, or a path through a plain value.
    #[error("{}: override `{key}`: {message}", file.display())]
    Override {
        /// The scenario file the override was meant for.
        file: PathBuf,
        /// The override's key path as given.
        key: String,
        /// Why it cannot be applied (one line).
        message: String,
    },
    /// A value is out of its valid range, or values contradict each other.
    #[error("{origin}: {field}: {message}")]
    Invalid {
        /// File and position of the value (or of its nearest enclosing table).
        origin: Origin,
        /// Key path such as `sensors.lidar.sigma0` or `estimators[1].particles`.
        field: String,
        /// What is wrong (one line).
        message: String,
    },
}

impl ScenarioError {
    /// The key path the error names, if any.
    pub fn field(&self) -> Option<&str> {
        match self {
            ScenarioError::Read { .. } => None,
            ScenarioError::Override { key, .. } => Some(key),
            ScenarioError::Parse { field, .. } => field.as_deref(),
            ScenarioError::Invalid { field, .. } => Some(field),
        }
    }

    /// The scenario file the error is about.
    pub fn file(&self) -> &Path {
        match self {
            ScenarioError::Read { path, .. } | ScenarioError::Override { file: path, .. } => path,
            ScenarioError::Parse { origin, .. } | ScenarioError::Invalid { origin, .. } => {
                &origin.file
            }
        }
    }

    /// The 1-based `(line, column)` of the error, when known.
    pub fn position(&self) -> Option<(usize, usize)> {
        match self {
            ScenarioError::Read { .. } | ScenarioError::Override { .. } => None,
            ScenarioError::Parse { origin, .. } | ScenarioError::Invalid { origin, .. } => {
                origin.position
            }
        }
    }
}

fn field_prefix(field: Option<&str>) -> String {
    field.map(|f| format!("{f}: ")).unwrap_or_default()
}

/// The I/O error's description without the `(os error N)` suffix the standard library appends,
/// so a missing file reads `No such file or directory`.
pub(crate) fn io_message(e: &std::io::Error) -> String {
    let text = e.to_string();
    match text.rfind(" (os error ") {
        Some(i) if text.ends_with(')') => text[..i].to_owned(),
        _ => text,
    }
}

/// Replaces line breaks by `; ` so that a message stays on one line.
pub(crate) fn one_line(message: &str) -> String {
    message
        .trim()
        .lines()
        .map(str::trim)
        .filter(|l| !l.is_empty())
        .collect::<Vec<_>>()
        .join("; ")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn messages_name_file_position_and_field_on_one_line() {
        let e = ScenarioError::Invalid {
            origin: Origin {
                file: "scenarios/x.toml".into(),
                position: Some((12, 10)),
            },
            field: "sensors.lidar.sigma0".into(),
            message: "must be ≥ 0, got -0.1".into(),
        };
        assert_eq!(
            e.to_string(),
            "scenarios/x.toml:12:10: sensors.lidar.sigma0: must be ≥ 0, got -0.1"
        );
        let e = ScenarioError::Parse {
            origin: Origin::file("a.toml"),
            field: None,
            message: one_line("bad\n  thing\n"),
        };
        assert_eq!(e.to_string(), "a.toml: bad; thing");
        let io = std::io::Error::from_raw_os_error(2);
        let e = ScenarioError::Read {
            path: "nope.toml".into(),
            source: io,
        };
        assert_eq!(
            e.to_string(),
            "cannot read nope.toml: No such file or directory"
        );
    }
}
