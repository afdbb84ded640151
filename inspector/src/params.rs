//! [`ParamSet`]: the scenario's numeric parameters (seed, time limit, sensor noise, estimator
//! settings) as a flat list of editable values with ranges, applied by re-validating the file.

use crate::InspectorError;
use serde_json::Value;
use std::ops::RangeInclusive;
use swarmslam_envs::scenario::{Scenario, ScenarioFile};

/// The top-level sections offered for editing: the physical world, robot and route are left to
/// the file (moving a wall from a slider makes little sense), everything noisy or tunable is here.
const SECTIONS: [&str; 4] = ["seed", "timing", "sensors", "estimators"];

/// One editable number.
#[derive(Clone, Debug, PartialEq)]
pub struct Param {
    /// Key path as the scenario writes it, e.g. `sensors.odometry.sigma_v` or
    /// `estimators[0].particles`.
    pub path: String,
    /// Location in the JSON form of the scenario file.
    pointer: String,
    /// Current value.
    pub value: f64,
    /// The value the file had.
    pub original: f64,
    /// Whether the value is an integer (particle counts, seeds).
    pub integer: bool,
    /// Slider range, derived from the file's value: `[0, max(10·v, 1)]` for non-negative
    /// numbers (counts at least 1), symmetric for negative ones. Validation on apply has the
    /// last word.
    pub range: RangeInclusive<f64>,
}

impl Param {
    /// True if the value differs from the file's.
    pub fn is_changed(&self) -> bool {
        self.value != self.original
    }
}

/// The editable numbers of a scenario, grouped by section in file order.
#[derive(Clone, Debug, PartialEq)]
pub struct ParamSet {
    file: Value,
    /// The parameters.
    pub params: Vec<Param>,
}

impl ParamSet {
    /// The numeric leaves of `scenario`'s seed, `[timing]`, `[sensors]` and `[[estimators]]`.
    ///
    /// # Errors
    /// [`InspectorError::Parameters`] if the scenario cannot be represented (a bug).
    pub fn of(scenario: &Scenario) -> Result<Self, InspectorError> {
        let file = serde_json::to_value(scenario.file())
            .map_err(|e| InspectorError::Parameters(e.to_string()))?;
        let mut params = Vec::new();
        for section in SECTIONS {
            if let Some(v) = file.get(section) {
                collect(v, section.to_owned(), format!("/{section}"), &mut params);
            }
        }
        Ok(Self { file, params })
    }

    /// True if any value was changed.
    pub fn is_changed(&self) -> bool {
        self.params.iter().any(Param::is_changed)
    }

    /// Sets the parameter at `path` (as [`Param::path`]); false if there is none.
    pub fn set(&mut self, path: &str, value: f64) -> bool {
        match self.params.iter_mut().find(|p| p.path == path) {
            Some(p) => {
                p.value = if p.integer { value.round() } else { value };
                true
            }
            None => false,
        }
    }

    /// The scenario with the edited values, validated like a loaded file (relative data-file
    /// paths resolve against `scenario`'s folder).
    ///
    /// # Errors
    /// [`InspectorError::Parameters`] for a value the schema rejects (e.g. a negative count),
    /// [`InspectorError::Scenario`] for one validation rejects (message naming the key).
    pub fn apply(&self, scenario: &Scenario) -> Result<Scenario, InspectorError> {
        let mut file = self.file.clone();
        for p in &self.params {
            if let Some(slot) = file.pointer_mut(&p.pointer) {
                *slot = number(p.value, p.integer).ok_or_else(|| {
                    InspectorError::Parameters(format!("{}: not a number", p.path))
                })?;
            }
        }
        let file: ScenarioFile =
            serde_json::from_value(file).map_err(|e| InspectorError::Parameters(e.to_string()))?;
        Ok(Scenario::from_file(file, scenario.path())?)
    }
}

/// A JSON number for `v`: an integer if `integer` (negative values stay signed).
fn number(v: f64, integer: bool) -> Option<Value> {
    if integer {
        let r = v.round();
        if r >= 0.0 && r <= u64::MAX as f64 {
            Some(Value::from(r as u64))
        } else if r < 0.0 && r >= i64::MIN as f64 {
            Some(Value::from(r as i64))
        } else {
            None
        }
    } else {
        serde_json::Number::from_f64(v).map(Value::Number)
    }
}

/// Appends every numeric leaf under `v` (key path `path`, JSON pointer `pointer`).
fn collect(v: &Value, path: String, pointer: String, out: &mut Vec<Param>) {
    match v {
        Value::Number(n) => {
            let integer = n.is_u64() || n.is_i64();
            let Some(value) = n.as_f64() else {
                return;
            };
            out.push(Param {
                range: range_for(value, integer),
                path,
                pointer,
                value,
                original: value,
                integer,
            });
        }
        Value::Object(map) => {
            for (k, child) in map {
                collect(
                    child,
                    format!("{path}.{k}"),
                    format!("{pointer}/{}", k.replace('~', "~0").replace('/', "~1")),
                    out,
                );
            }
        }
        Value::Array(items) => {
            for (i, child) in items.iter().enumerate() {
                collect(child, format!("{path}[{i}]"), format!("{pointer}/{i}"), out);
            }
        }
        _ => {}
    }
}

/// The slider range of a parameter whose file value is `v`.
fn range_for(v: f64, integer: bool) -> RangeInclusive<f64> {
    if v >= 0.0 {
        let hi = (10.0 * v).max(if integer { 10.0 } else { 1.0 });
        let lo = if integer && v >= 1.0 { 1.0 } else { 0.0 };
        lo..=hi
    } else {
        (10.0 * v)..=(-10.0 * v)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The bicycle's run through a landmark field, with FastSLAM 1.0.
    fn text() -> String {
        let extra = r#"
            [sensors.landmarks]
            max_range = 10.0
            [[estimators]]
            kind = "fastslam1"
            particles = 20
        "#;
        swarmslam_testkit::bicycle_field("tiny", 4, extra)
    }

    #[test]
    fn edits_apply_and_invalid_values_are_reported() {
        let s = Scenario::from_str(&text(), "tiny.toml").unwrap();
        let mut p = ParamSet::of(&s).unwrap();
        assert!(!p.is_changed());
        let particles = p
            .params
            .iter()
            .find(|q| q.path == "estimators[0].particles")
            .unwrap();
        assert!(particles.integer && particles.value == 20.0);
        assert_eq!(particles.range, 1.0..=200.0);
        assert!(p.set("estimators[0].particles", 7.4));
        assert!(p.set("sensors.odometry.sigma_v", 0.2));
        assert!(p.set("seed", 9.0));
        assert!(!p.set("world.landmarks", 1.0));
        assert!(p.is_changed());
        let edited = p.apply(&s).unwrap();
        assert_eq!(edited.seed(), 9);
        assert_eq!(edited.sim_config().sensors.odometry.sigma_v, 0.2);
        let json = serde_json::to_value(&edited.estimators()[0]).unwrap();
        assert_eq!(json["particles"], 7);
        // The world is not offered, and the untouched values survive the round trip.
        assert!(p.params.iter().all(|q| !q.path.starts_with("world")));
        assert_eq!(edited.sim_config().timing.max_time, 4.0);

        assert!(p.set("sensors.landmarks.max_range", -1.0));
        let e = p.apply(&s).unwrap_err().to_string();
        assert!(e.contains("sensors.landmarks.max_range"), "{e}");
    }

    #[test]
    fn every_shipped_scenario_round_trips_unchanged() {
        let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../scenarios");
        let mut n = 0;
        for entry in std::fs::read_dir(dir).unwrap() {
            let path = entry.unwrap().path();
            if path.extension().is_some_and(|e| e == "toml") {
                let s = Scenario::load(&path).unwrap();
                let back = ParamSet::of(&s).unwrap().apply(&s).unwrap();
                assert_eq!(back.file(), s.file(), "{}", path.display());
                n += 1;
            }
        }
        assert!(n >= 5);
    }
}
