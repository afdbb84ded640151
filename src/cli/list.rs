//! `swarmslam list`: what a scenario can be made of, with one-line descriptions.

use super::{CliError, print_out};
use std::path::{Path, PathBuf};
use swarmslam_envs::scenario::Scenario;
use swarmslam_estimators::EstimatorKind;

/// `world.kind` values (`swarmslam_sim::config::WorldConfig`).
pub const WORLDS: &[(&str, &str)] = &[
    (
        "transformer_tank",
        "inside of an oil-filled power-transformer tank: winding columns, clamps, bolts (spherical robot)",
    ),
    (
        "pipeline_district",
        "20 × 20 m urban gas-pipeline block: valve wells, regulator boxes, street furniture, a methane leak",
    ),
    (
        "landmark_field",
        "open ground with point landmarks (Bailey-style), optional objects and walls",
    ),
    (
        "building_loop",
        "closed loop round a building with trees, lamp posts and parked cars; sunny or busy weather",
    ),
];

/// `robot.kind` values (`swarmslam_sim::config::RobotConfig`).
pub const ROBOTS: &[(&str, &str)] = &[
    (
        "bicycle",
        "Bailey's car-like vehicle: speed and steering angle, front-axle reference",
    ),
    (
        "diff_drive",
        "two driven wheels with lateral grip limits (Pioneer 3-DX, Roomba presets)",
    ),
    (
        "sphere",
        "pendulum-driven sphere rolling in transformer oil, with drag and oil current",
    ),
    (
        "quadruped",
        "trotting quadruped whose base is driven by its feet (slip, gait sway)",
    ),
];

/// `[sensors.*]` sections (`swarmslam_sim::config::SensorsConfig`).
pub const SENSORS: &[(&str, &str)] = &[
    (
        "odometry",
        "noisy controls / wheel odometry, always present",
    ),
    (
        "lidar",
        "2-D ray-casting scanner; presets generic360, utm30lx, pioneer520; noise, dropouts, spurious returns",
    ),
    (
        "landmarks",
        "range–bearing point-feature detector with FOV, occlusion and false detections",
    ),
    (
        "methane",
        "methane concentration at the robot from the leak's plume",
    ),
];

/// Prints the catalogue, then the scenario files of the `scenarios` folder.
pub fn list() -> Result<(), CliError> {
    let mut text = String::new();
    section(&mut text, "worlds (world.kind)", WORLDS);
    section(&mut text, "robots (robot.kind)", ROBOTS);
    section(&mut text, "sensors ([sensors.*])", SENSORS);
    section(
        &mut text,
        "estimators ([[estimators]] kind)",
        EstimatorKind::catalogue(),
    );
    if let Some(dir) = scenarios_dir() {
        text.push_str(&scenarios(&dir));
    }
    print_out(&text)
}

fn section(out: &mut String, title: &str, items: &[(&str, &str)]) {
    let width = items.iter().map(|(n, _)| n.len()).max().unwrap_or(0);
    out.push_str(title);
    out.push_str(":\n");
    for (name, description) in items {
        out.push_str(&format!("  {name:width$}  {description}\n"));
    }
    out.push('\n');
}

/// The source tree's `scenarios/` when it exists, else `./scenarios`, if that exists.
fn scenarios_dir() -> Option<PathBuf> {
    [
        Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios"),
        PathBuf::from("scenarios"),
    ]
    .into_iter()
    .find(|d| d.is_dir())
}

/// One line per `*.toml` in `dir`, sorted by file name: its name and description, or why it
/// does not load.
fn scenarios(dir: &Path) -> String {
    let mut files: Vec<PathBuf> = std::fs::read_dir(dir)
        .map(|entries| {
            entries
                .filter_map(Result::ok)
                .map(|e| e.path())
                .filter(|p| p.extension().is_some_and(|x| x == "toml"))
                .collect()
        })
        .unwrap_or_default();
    files.sort();
    let rows: Vec<(String, String)> = files
        .iter()
        .map(|p| {
            let file = p
                .file_name()
                .map(|n| n.to_string_lossy().into_owned())
                .unwrap_or_default();
            let description = match Scenario::load(p) {
                Ok(s) if s.file().description.is_empty() => s.name().to_owned(),
                Ok(s) => s.file().description.clone(),
                Err(e) => format!("(invalid: {e})"),
            };
            (file, description)
        })
        .collect();
    let items: Vec<(&str, &str)> = rows.iter().map(|(a, b)| (a.as_str(), b.as_str())).collect();
    let mut out = String::new();
    section(&mut out, &format!("scenarios ({})", dir.display()), &items);
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use swarmslam_sim::config::{RobotConfig, SensorsConfig, WorldConfig};

    /// The hand-written lists stay in step with the schema: every listed kind is a known variant.
    #[test]
    fn listed_kinds_are_schema_kinds() {
        for (kind, _) in WORLDS {
            if let Err(e) = toml::from_str::<WorldConfig>(&format!("kind = \"{kind}\"")) {
                assert!(!e.to_string().contains("unknown variant"), "{kind}: {e}");
            }
        }
        for (kind, _) in ROBOTS {
            if let Err(e) = toml::from_str::<RobotConfig>(&format!("kind = \"{kind}\"")) {
                assert!(!e.to_string().contains("unknown variant"), "{kind}: {e}");
            }
        }
        for (name, _) in SENSORS {
            toml::from_str::<SensorsConfig>(&format!("[{name}]"))
                .unwrap_or_else(|e| panic!("{name}: {e}"));
        }
        assert!(toml::from_str::<WorldConfig>("kind = \"no_such_world\"").is_err());
    }

    #[test]
    fn sections_align_names() {
        let mut s = String::new();
        section(&mut s, "t", &[("a", "one"), ("long_name", "two")]);
        assert_eq!(s, "t:\n  a          one\n  long_name  two\n\n");
    }
}
