//! `swarmslam validate SCENARIO`: load and check a scenario without running it.

use super::{CliError, print_out};
use std::path::Path;
use swarmslam_envs::scenario::Scenario;

/// Loads `path` (parse + every value check) and prints `ok: <file> (<n> trials, <estimators>)`.
pub fn validate(path: &Path) -> Result<(), CliError> {
    let scenario = Scenario::load(path)?;
    let ids: Vec<&str> = scenario.estimators().iter().map(|e| e.id()).collect();
    print_out(&ok_line(path, scenario.trials(), &ids))
}

/// The success line.
fn ok_line(path: &Path, trials: u32, ids: &[&str]) -> String {
    let estimators = if ids.is_empty() {
        "no estimators".to_owned()
    } else {
        ids.join(", ")
    };
    let plural = if trials == 1 { "" } else { "s" };
    format!(
        "ok: {} ({trials} trial{plural}, {estimators})\n",
        path.display()
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ok_line_names_file_trials_and_estimators() {
        assert_eq!(
            ok_line(Path::new("s/a.toml"), 20, &["fastslam1", "pso_fastslam"]),
            "ok: s/a.toml (20 trials, fastslam1, pso_fastslam)\n"
        );
        assert_eq!(
            ok_line(Path::new("a.toml"), 1, &[]),
            "ok: a.toml (1 trial, no estimators)\n"
        );
    }
}
