//! The fuzz harness shared by the fuzz tests: the shipped scenarios, the cases, the property
//! checks, and a watchdog that turns a hang into a failure naming the case.

pub mod mutate;

use proptest::prelude::*;
use proptest::test_runner::{Config, RngSeed};
use std::path::PathBuf;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Mutex, OnceLock};
use std::time::{Duration, Instant};
use swarmslam_envs::scenario::ScenarioError;
use toml_edit::Value;

/// The shipped scenarios (`scenarios/*.toml`), sorted by name: `(path, text)`.
pub fn shipped() -> &'static [(PathBuf, String)] {
    static SHIPPED: OnceLock<Vec<(PathBuf, String)>> = OnceLock::new();
    SHIPPED.get_or_init(|| {
        let dir = PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../scenarios"));
        let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
            .unwrap()
            .map(|e| e.unwrap().path())
            .filter(|p| p.extension().is_some_and(|e| e == "toml"))
            .collect();
        files.sort();
        assert!(files.len() >= 10, "{} scenarios", files.len());
        files
            .into_iter()
            .map(|p| {
                let text = std::fs::read_to_string(&p).unwrap();
                (p, text)
            })
            .collect()
    })
}

/// How an override's key is made.
#[derive(Clone, Debug)]
pub enum Key {
    /// A key path of the scenario (index modulo their number) with `suffix` appended.
    Existing(usize, String),
    /// Any text.
    Raw(String),
}

/// An override key.
pub fn key() -> impl Strategy<Value = Key> {
    let suffix = prop_oneof![
        6 => Just(String::new()),
        1 => Just(".x".to_owned()),
        1 => Just("[0]".to_owned()),
        1 => Just("[99999999999999999999]".to_owned()),
        1 => Just("[4294967296]".to_owned()),
        1 => Just("[".to_owned()),
        1 => Just("..".to_owned()),
        1 => "[a-z0-9_.\\[\\]]{0,6}",
    ];
    prop_oneof![
        5 => (any::<usize>(), suffix).prop_map(|(n, s)| Key::Existing(n, s)),
        1 => "[a-z0-9_.\\[\\] é\u{0}]{0,24}".prop_map(Key::Raw),
    ]
}

impl Key {
    /// The key text for a scenario with key paths `keys`.
    pub fn text(&self, keys: &[String]) -> String {
        match self {
            Key::Existing(n, suffix) if !keys.is_empty() => {
                format!("{}{suffix}", keys[n % keys.len()])
            }
            Key::Existing(_, suffix) => suffix.clone(),
            Key::Raw(s) => s.clone(),
        }
    }
}

/// Up to three overrides.
pub fn overrides() -> impl Strategy<Value = Vec<(Key, Value)>> {
    prop::collection::vec((key(), mutate::any_value()), 0..3)
}

/// The number of cases of each fuzz test: `SWARMSLAM_FUZZ_CASES`, else `default`.
pub fn cases(default: u32) -> u32 {
    std::env::var("SWARMSLAM_FUZZ_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(default)
}

/// False if `SWARMSLAM_FUZZ_RUN=0`: valid scenarios are counted, not run.
pub fn runs_valid_scenarios() -> bool {
    std::env::var("SWARMSLAM_FUZZ_RUN").map_or(true, |v| v != "0")
}

/// A proptest configuration with a fixed seed (`SWARMSLAM_FUZZ_SEED`, else `seed`), `cases`
/// cases and no failure files.
pub fn config(cases: u32, seed: u64) -> Config {
    let seed = std::env::var("SWARMSLAM_FUZZ_SEED")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(seed);
    Config {
        cases,
        rng_seed: RngSeed::Fixed(seed),
        failure_persistence: None,
        max_shrink_iters: 2_000,
        ..Config::default()
    }
}

/// Checks that `e` is a scenario error with a location: it names `file` and, but for an
/// unreadable file, a line:column or a key; and it is one line.
pub fn assert_located(e: &ScenarioError, file: &std::path::Path) {
    let text = e.to_string();
    assert!(!text.contains('\n'), "not one line: {text}");
    assert_eq!(e.file(), file, "{text}");
    let located =
        e.position().is_some() || e.field().is_some() || matches!(e, ScenarioError::Read { .. });
    assert!(located, "no line, column or key: {text}");
}

/// Longest a single case may take before it counts as a hang.
fn hang_limit() -> Duration {
    Duration::from_secs(
        std::env::var("SWARMSLAM_FUZZ_HANG_S")
            .ok()
            .and_then(|s| s.parse().ok())
            .unwrap_or(120),
    )
}

/// Marks the start of a case for the watchdog: a case running past [`hang_limit`] ends the
/// process with the case's description on stderr (a hang fails instead of stalling the suite).
pub fn watch(case: &dyn std::fmt::Debug) -> CaseGuard {
    static STARTED_MS: AtomicU64 = AtomicU64::new(0);
    static CASE: Mutex<String> = Mutex::new(String::new());
    static EPOCH: OnceLock<Instant> = OnceLock::new();
    let epoch = *EPOCH.get_or_init(|| {
        std::thread::spawn(|| {
            let limit = hang_limit();
            loop {
                std::thread::sleep(Duration::from_millis(250));
                let started = STARTED_MS.load(Ordering::Relaxed);
                let now = EPOCH.get().map_or(0, |e| e.elapsed().as_millis() as u64);
                if started > 0 && now.saturating_sub(started) > limit.as_millis() as u64 {
                    let case = CASE.lock().map(|c| c.clone()).unwrap_or_default();
                    eprintln!("fuzz: a case ran over {limit:?} (a hang): {case}");
                    std::process::exit(3);
                }
            }
        });
        Instant::now()
    });
    if let Ok(mut c) = CASE.lock() {
        *c = format!("{case:?}");
    }
    STARTED_MS.store(epoch.elapsed().as_millis() as u64 + 1, Ordering::Relaxed);
    CaseGuard(&STARTED_MS)
}

/// Ends the watch of a case when dropped.
pub struct CaseGuard(&'static AtomicU64);

impl Drop for CaseGuard {
    fn drop(&mut self) {
        self.0.store(0, Ordering::Relaxed);
    }
}
