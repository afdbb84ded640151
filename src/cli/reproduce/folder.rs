//! The output folder of `swarmslam reproduce`, held for the whole command: its lock, and
//! `reproduce.json` naming the reproduction whose outputs it holds (the papers and the settings
//! that shape their numbers), checked by the rules of `run` ([`Existing::decide`]). Each run's
//! own folder inside is a [`swarmslam_envs::output::RunDir`] of its own.

use super::super::CliError;
use serde::{Deserialize, Serialize};
use std::path::Path;
use swarmslam_envs::output::{Action, Existing, HeldDir, StoredIdentity};
use swarmslam_reproduce::{Paper, TrialCounts};

/// The file naming the reproduction in the output folder.
pub const REPRODUCE_JSON: &str = "reproduce.json";
/// The report at the top of the folder.
const REPORT_MD: &str = "REPORT.md";
/// Each paper's summary, in its folder: the file that says the paper finished.
const PAPER_SUMMARY: &str = "summary.json";

/// Which reproduction a folder's outputs belong to (`reproduce.json`).
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct ReproduceIdentity {
    /// The papers, in the order they run.
    pub papers: Vec<String>,
    /// Each paper's trial count when `--trials` overrode it (`null`: the protocol's).
    pub trials: Vec<Option<u32>>,
    /// `--max-time`, as written by Rust (exact), if given.
    pub max_time: Option<String>,
    /// `--start-stride`, if given.
    pub start_stride: Option<u64>,
}

impl ReproduceIdentity {
    /// The identity of a reproduction of `papers` with these settings.
    pub fn of(
        papers: &[Paper],
        trials: &TrialCounts,
        max_time: Option<f64>,
        start_stride: Option<u64>,
    ) -> Self {
        Self {
            papers: papers.iter().map(|p| p.name().to_owned()).collect(),
            trials: papers.iter().map(|&p| trials.for_paper(p)).collect(),
            max_time: max_time.map(|t| t.to_string()),
            start_stride,
        }
    }

    /// The reproduction in words, for messages: `p0, p1 (trials 2, 2; --max-time 10)`.
    fn describe(&self) -> String {
        let trials: Vec<String> = self
            .trials
            .iter()
            .map(|t| t.map_or_else(|| "the protocol's".to_owned(), |n| n.to_string()))
            .collect();
        let mut settings = vec![format!("trials {}", trials.join(", "))];
        if let Some(t) = &self.max_time {
            settings.push(format!("--max-time {t}"));
        }
        if let Some(n) = self.start_stride {
            settings.push(format!("--start-stride {n}"));
        }
        format!("{} ({})", self.papers.join(", "), settings.join("; "))
    }
}

/// Takes the output folder `dir` for the reproduction `identity`: locks it for the whole command,
/// deals with an earlier reproduction's outputs there as `existing` says, and writes
/// `reproduce.json`. Replacing removes `REPORT.md` and every paper's `summary.json` (each run's
/// folder is replaced as the run starts), so that nothing claims a paper this reproduction has
/// not finished.
///
/// # Errors
/// [`CliError::Output`]: the folder is locked, holds another reproduction's outputs (refused, or
/// resumed), or cannot be read or written.
pub fn hold(
    dir: &Path,
    identity: &ReproduceIdentity,
    existing: Existing,
) -> Result<HeldDir, CliError> {
    let held = HeldDir::lock(dir)?;
    let stored = held.read_json::<ReproduceIdentity>(REPRODUCE_JSON)?;
    let stored = StoredIdentity::compare(stored, identity, |stored| {
        format!(
            "it holds a reproduction of {}, not {}",
            stored.describe(),
            identity.describe()
        )
    });
    let found = std::iter::once(REPORT_MD.to_owned())
        .chain(Paper::ALL.iter().map(|p| format!("{}/", p.name())))
        .find(|name| dir.join(name).exists());
    match existing.decide(dir, REPRODUCE_JSON, found, stored)? {
        Action::Start | Action::Resume => {}
        Action::Replace => {
            held.remove_file(REPORT_MD)?;
            for p in Paper::ALL {
                held.remove_file(&format!("{}/{PAPER_SUMMARY}", p.name()))?;
            }
            held.remove_file(REPRODUCE_JSON)?;
        }
    }
    held.write_json(REPRODUCE_JSON, identity)?;
    Ok(held)
}

#[cfg(test)]
mod tests {
    use super::*;
    use swarmslam_envs::output::OutputError;

    fn identity(trials: &str) -> ReproduceIdentity {
        let trials = TrialCounts::parse(trials).unwrap();
        ReproduceIdentity::of(&[Paper::P0, Paper::P3], &trials, Some(0.1 + 0.2), None)
    }

    #[test]
    fn another_reproduction_is_refused_and_the_same_one_replaced() {
        let tmp = tempfile::tempdir().unwrap();
        let dir = tmp.path();
        drop(hold(dir, &identity("2"), Existing::Refuse).unwrap());
        std::fs::create_dir(dir.join("p0")).unwrap();
        std::fs::write(dir.join("p0/summary.json"), "{}").unwrap();
        std::fs::write(dir.join("p0/notes.txt"), "mine").unwrap();
        std::fs::write(dir.join(REPORT_MD), "# report").unwrap();

        let e = hold(dir, &identity("p3=1,2"), Existing::Refuse).unwrap_err();
        assert!(
            matches!(e, CliError::Output(OutputError::Occupied { .. })),
            "{e}"
        );
        assert!(e.to_string().contains("(REPORT.md)"), "{e}");
        let e = hold(dir, &identity("p3=1,2"), Existing::Resume).unwrap_err();
        assert!(
            e.to_string().contains(
                "a reproduction of p0, p3 (trials 2, 2; --max-time 0.30000000000000004), \
                 not p0, p3 (trials 2, 1;"
            ),
            "{e}"
        );
        let held = hold(dir, &identity("2"), Existing::Resume).unwrap();
        assert!(dir.join(REPORT_MD).exists());
        let e = hold(dir, &identity("2"), Existing::Resume).unwrap_err();
        assert!(
            matches!(e, CliError::Output(OutputError::Locked { .. })),
            "{e}"
        );
        drop(held);

        // The same reproduction again replaces what claims a finished paper, nothing else.
        drop(hold(dir, &identity("2"), Existing::Refuse).unwrap());
        assert!(!dir.join(REPORT_MD).exists() && !dir.join("p0/summary.json").exists());
        assert!(dir.join("p0/notes.txt").exists());
        std::fs::write(dir.join(REPORT_MD), "# report").unwrap();
        drop(hold(dir, &identity("p3=1,2"), Existing::Replace).unwrap());
        assert!(!dir.join(REPORT_MD).exists());
        let stored: ReproduceIdentity =
            serde_json::from_str(&std::fs::read_to_string(dir.join(REPRODUCE_JSON)).unwrap())
                .unwrap();
        assert_eq!(stored, identity("p3=1,2"));
    }
}
