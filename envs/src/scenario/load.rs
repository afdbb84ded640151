//! Reading a scenario file: overrides, TOML parse, schema version, data files, default name,
//! validation.

use super::data_file::{DataFileOrigin, resolve_data_files};
use super::error::{Origin, ScenarioError, one_line};
use super::overrides::{Override, apply_overrides};
use super::source_map::{SourceMap, join_key};
use super::validate::{Issue, validate};
use super::{SCHEMA_VERSION, ScenarioFile};
use serde::Deserialize;
use std::collections::BTreeSet;
use std::path::{Path, PathBuf};
use swarmslam_estimators::EstimatorConfig;
use swarmslam_sim::config::SimConfig;

/// A loaded, validated scenario: the file's contents with the data files it names read into its
/// inline lists, its path and its name.
///
/// ```
/// use swarmslam_envs::scenario::Scenario;
/// let text = r#"
///     schema_version = 1
///     [world]
///     kind = "landmark_field"
///     landmarks = [[5.0, 0.0]]
///     [robot]
///     kind = "bicycle"
///     [route]
///     kind = "waypoints"
///     points = [[20.0, 0.0]]
/// "#;
/// let s = Scenario::from_str(text, "scenarios/tiny.toml").unwrap();
/// assert_eq!(s.name(), "tiny");
/// assert_eq!(s.sim_config().timing.dt_controls, 0.1);
/// let e = Scenario::from_str(&text.replace("[[5.0, 0.0]]", "[[5.0, nan]]"), "tiny.toml");
/// assert_eq!(e.unwrap_err().to_string(),
///            "tiny.toml:5:24: world.landmarks[0][1]: must be a finite number, got nan");
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Scenario {
    file: ScenarioFile,
    path: PathBuf,
    name: String,
    data_files: Vec<DataFileOrigin>,
}

/// Only the version key, read before the full schema so that a file written for another version
/// gets a version error rather than a confusing schema error.
#[derive(Deserialize)]
struct VersionProbe {
    schema_version: Option<toml::Value>,
}

impl Scenario {
    /// Reads, parses and validates the scenario file at `path`: [`Self::load_with`] without
    /// overrides.
    ///
    /// # Errors
    /// As [`Self::load_with`].
    pub fn load(path: impl AsRef<Path>) -> Result<Self, ScenarioError> {
        Self::load_with(path, &[])
    }

    /// The one way a scenario file is loaded: reads the file at `path` (at most
    /// [`MAX_FILE_BYTES`]), writes the `overrides` into its text ([`apply_overrides`]), then
    /// parses and validates it as [`Self::from_str_with`].
    ///
    /// # Errors
    /// [`ScenarioError::Read`] if the file cannot be read, else as [`Self::from_str_with`].
    pub fn load_with(
        path: impl AsRef<Path>,
        overrides: &[Override],
    ) -> Result<Self, ScenarioError> {
        let path = path.as_ref();
        let text = read_text(path).map_err(|source| ScenarioError::Read {
            path: path.to_owned(),
            source,
        })?;
        Self::from_str_with(&text, path, overrides)
    }

    /// Parses and validates scenario `text` that was read from `origin`: [`Self::from_str_with`]
    /// without overrides.
    ///
    /// # Errors
    /// As [`Self::from_str_with`].
    pub fn from_str(text: &str, origin: impl AsRef<Path>) -> Result<Self, ScenarioError> {
        Self::from_str_with(text, origin, &[])
    }

    /// Writes `overrides` into scenario `text` read from `origin` (used in messages, for
    /// resolving relative data-file paths against its folder, and for the default name), then
    /// parses and validates it.
    ///
    /// Checks, in order: the overrides' key paths, TOML syntax, `schema_version`, the schema
    /// (unknown keys, types, missing keys), non-finite numbers anywhere, then the data files and
    /// the values (see [`Self::from_file`]). The first problem is returned.
    ///
    /// # Errors
    /// [`ScenarioError::Override`] for an override that cannot be written,
    /// [`ScenarioError::Parse`] or [`ScenarioError::Invalid`], located at a line and column.
    pub fn from_str_with(
        text: &str,
        origin: impl AsRef<Path>,
        overrides: &[Override],
    ) -> Result<Self, ScenarioError> {
        let origin = origin.as_ref();
        let edited;
        let text = if overrides.is_empty() {
            text
        } else {
            edited = apply_overrides(text, overrides, origin)?;
            &edited
        };
        let map = SourceMap::parse(text).map_err(|e| syntax_error(&e, text, origin))?;
        check_version(text, &map, origin)?;
        let file: ScenarioFile =
            toml::from_str(text).map_err(|e| schema_error(&e, &map, origin))?;
        if let Some(path) = ignored_key(&file, &map) {
            let key = path.rsplit('.').next().unwrap_or(&path).to_owned();
            return Err(ScenarioError::Parse {
                origin: Origin {
                    file: origin.to_owned(),
                    position: map.locate_key(&path),
                },
                field: Some(path),
                message: format!("unknown field `{key}`: this table has no such key"),
            });
        }
        if let Some(path) = map.first_non_finite() {
            let value = path_value(text, &map, path);
            return Err(invalid(
                &map,
                origin,
                Issue::new(path, format!("must be a finite number, got {value}")),
            ));
        }
        Self::build(file, origin).map_err(|issue| invalid(&map, origin, issue))
    }

    /// Validates an in-memory scenario (for instance one read and then modified by a caller),
    /// reading the data files it names, if any, relative to `origin`'s folder. Errors carry no
    /// line numbers.
    ///
    /// Validation covers every physical value ([`SimConfig::validate`]), the scenario's own keys
    /// (`trials`, `name`, estimator ids), each estimator entry's [`EstimatorConfig::validate`],
    /// and the checks that need the world (waypoints and events inside the bounds, the start in
    /// free space).
    ///
    /// # Errors
    /// [`ScenarioError::Invalid`] naming the key path.
    pub fn from_file(file: ScenarioFile, origin: impl AsRef<Path>) -> Result<Self, ScenarioError> {
        let origin = origin.as_ref();
        Self::build(file, origin).map_err(|issue| ScenarioError::Invalid {
            origin: Origin::file(origin),
            field: issue.field,
            message: issue.message,
        })
    }

    fn build(mut file: ScenarioFile, origin: &Path) -> Result<Self, Issue> {
        if file.schema_version != SCHEMA_VERSION {
            return Err(Issue::new(
                "schema_version",
                format!(
                    "this build reads version {SCHEMA_VERSION}, got {}",
                    file.schema_version
                ),
            ));
        }
        let data_files = resolve_data_files(&mut file, origin)?;
        let name = match &file.name {
            Some(n) => n.clone(),
            None => origin
                .file_stem()
                .map(|s| s.to_string_lossy().into_owned())
                .unwrap_or_else(|| "scenario".to_owned()),
        };
        validate(&file, &name, &data_files)?;
        file.name = Some(name.clone());
        Ok(Self {
            file,
            path: origin.to_owned(),
            name,
            data_files,
        })
    }

    /// The scenario's name: `name` from the file, else the file stem.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// The file the scenario was read from.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// The data files read at load, whose points are now in the inline lists of [`Self::file`]
    /// (none for a scenario re-validated by [`Self::from_file`] from an already loaded file).
    pub fn data_files(&self) -> &[DataFileOrigin] {
        &self.data_files
    }

    /// The parsed file, with the data files' points in the inline lists (`landmarks_file` and
    /// `route.file` cleared) and `name` filled in.
    pub fn file(&self) -> &ScenarioFile {
        &self.file
    }

    /// The parsed file, consumed (to modify and re-validate with [`Self::from_file`]).
    pub fn into_file(self) -> ScenarioFile {
        self.file
    }

    /// The `[[estimators]]` entries, in file order.
    pub fn estimators(&self) -> &[EstimatorConfig] {
        &self.file.estimators
    }

    /// Number of Monte Carlo trials.
    pub fn trials(&self) -> u32 {
        self.file.trials
    }

    /// Base seed: trial `m` uses `seed + m` (docs/models.md#seeding-and-monte-carlo-trials).
    pub fn seed(&self) -> u64 {
        self.file.seed
    }

    /// A copy of the physical sections, for `swarmslam_sim::Simulation::new`.
    pub fn sim_config(&self) -> SimConfig {
        sim_config(&self.file)
    }
}

/// Largest scenario or data file read, bytes (64 MiB): far above any real scenario, and a guard
/// against pointing the loader at a huge file by mistake.
pub const MAX_FILE_BYTES: u64 = 64 << 20;

/// Reads a text file of at most [`MAX_FILE_BYTES`].
pub(crate) fn read_text(path: &Path) -> std::io::Result<String> {
    let len = std::fs::metadata(path)?.len();
    if len > MAX_FILE_BYTES {
        return Err(std::io::Error::other(format!(
            "the file is {len} bytes, over the limit of {} MiB",
            MAX_FILE_BYTES >> 20
        )));
    }
    std::fs::read_to_string(path)
}

/// The physical sections of `file`.
pub(crate) fn sim_config(file: &ScenarioFile) -> SimConfig {
    SimConfig {
        timing: file.timing.clone(),
        truth: file.truth,
        start: file.start.clone(),
        world: file.world.clone(),
        robot: file.robot.clone(),
        route: file.route.clone(),
        sensors: file.sensors.clone(),
        events: file.events.clone(),
    }
}

fn check_version(text: &str, map: &SourceMap, origin: &Path) -> Result<(), ScenarioError> {
    let probe: VersionProbe = toml::from_str(text).map_err(|e| schema_error(&e, map, origin))?;
    let message = match probe.schema_version {
        None => format!("missing; add `schema_version = {SCHEMA_VERSION}` at the top of the file"),
        Some(toml::Value::Integer(v)) if v == i64::from(SCHEMA_VERSION) => return Ok(()),
        Some(toml::Value::Integer(v)) => {
            format!("this build reads version {SCHEMA_VERSION}, got {v}")
        }
        Some(other) => format!(
            "must be the integer {SCHEMA_VERSION}, got {}",
            other.type_str()
        ),
    };
    Err(invalid(map, origin, Issue::new("schema_version", message)))
}

fn syntax_error(e: &toml_edit::TomlError, text: &str, origin: &Path) -> ScenarioError {
    let map = SourceMap::unindexed(text);
    ScenarioError::Parse {
        origin: Origin {
            file: origin.to_owned(),
            position: e.span().map(|s| map.line_column(s.start)),
        },
        field: None,
        message: format!("TOML syntax error: {}", one_line(e.message())),
    }
}

/// Maps a serde error (unknown key, wrong type, missing key) to its key path and position.
///
/// Internally tagged enums (`robot`, `world`, `route`, `events`, `estimators`) buffer their
/// content, so serde reports errors inside them at the table header; the unknown key or variant
/// named in the message is then looked up in that table.
fn schema_error(e: &toml::de::Error, map: &SourceMap, origin: &Path) -> ScenarioError {
    let message = one_line(e.message());
    let mut field = None;
    let mut position = None;
    if let Some(span) = e.span() {
        position = Some(map.line_column(span.start));
        if let Some(path) = map.path_at(span.start) {
            let mut path = path.to_owned();
            if let Some(key) = quoted_after(&message, "unknown field `") {
                let expected = expected_fields(&message);
                if let Some(child) = map.descendant_key(&path, key, &expected) {
                    path = child.to_owned();
                    position = map.locate_key(&path);
                }
            } else if let Some(variant) = quoted_after(&message, "unknown variant `")
                && let Some(child) = map.descendant_with_string(&path, variant)
            {
                path = child.to_owned();
                position = map.locate(&path);
            } else if let Some(raw) = invalid_type_value(&message)
                && let Some(child) = map.descendant_with_raw(&path, &raw)
            {
                path = child.to_owned();
                position = map.locate(&path);
            }
            field = Some(path);
        }
    }
    ScenarioError::Parse {
        origin: Origin {
            file: origin.to_owned(),
            position,
        },
        field,
        message,
    }
}

/// A key written in the source that serde accepted without using it, if any.
///
/// `deny_unknown_fields` does not reach every corner of serde: the unit variant of an internally
/// tagged enum (`route.kind = "external"`) silently ignores the rest of its table. So the parsed
/// file is serialised again and every key of the source must reappear in it.
fn ignored_key(file: &ScenarioFile, map: &SourceMap) -> Option<String> {
    let value = toml::Value::try_from(file).ok()?;
    let mut known = BTreeSet::new();
    collect_paths(&value, String::new(), &mut known);
    map.key_paths()
        .find(|p| !known.contains(*p))
        .map(str::to_owned)
}

fn collect_paths(value: &toml::Value, path: String, out: &mut BTreeSet<String>) {
    match value {
        toml::Value::Table(t) => {
            for (k, v) in t {
                collect_paths(v, join_key(&path, k), out);
            }
        }
        toml::Value::Array(a) => {
            for (i, v) in a.iter().enumerate() {
                collect_paths(v, format!("{path}[{i}]"), out);
            }
        }
        _ => {}
    }
    out.insert(path);
}

/// The value serde quotes in an `invalid type` message, as it is written in TOML:
/// ``invalid type: integer `3`, expected …`` → `3`; `invalid type: string "x", …` → `"x"`.
fn invalid_type_value(message: &str) -> Option<String> {
    let rest = message.strip_prefix("invalid type: ")?;
    if let Some(s) = rest.strip_prefix("string \"") {
        let end = s.find("\", expected")?;
        return Some(format!("\"{}\"", &s[..end]));
    }
    let start = rest.find('`')? + 1;
    let len = rest[start..].find('`')?;
    Some(rest[start..start + len].to_owned())
}

/// The field names after "expected one of" in a serde unknown-field message.
fn expected_fields(message: &str) -> Vec<&str> {
    let Some(i) = message.find("expected ") else {
        return Vec::new();
    };
    message[i..].split('`').skip(1).step_by(2).collect()
}

/// The text between `prefix` and the next backtick in `message`.
fn quoted_after<'a>(message: &'a str, prefix: &str) -> Option<&'a str> {
    let start = message.find(prefix)? + prefix.len();
    let len = message[start..].find('`')?;
    Some(&message[start..start + len])
}

/// The source text of the value at `path` (for quoting a NaN as the user wrote it).
fn path_value<'a>(text: &'a str, map: &SourceMap, path: &str) -> &'a str {
    map.value_span(path)
        .map_or("a non-finite value", |s| &text[s])
}

fn invalid(map: &SourceMap, origin: &Path, issue: Issue) -> ScenarioError {
    ScenarioError::Invalid {
        origin: Origin {
            file: origin.to_owned(),
            position: map.locate(&issue.field),
        },
        field: issue.field,
        message: issue.message,
    }
}
