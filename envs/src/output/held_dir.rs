//! [`HeldDir`]: an output folder held by one command — its lock (`run.lock`) and the JSON file
//! naming whose outputs it holds — and [`Existing::decide`], the one rule by which `run`,
//! `reproduce` and `optimize` treat the outputs an earlier command left in their folder.

use super::{OutputError, io_error};
use crate::atomic_write::{remove_temporary_files, write_atomically, write_bytes_atomically};
use serde::Serialize;
use serde::de::DeserializeOwned;
use std::fs::{File, TryLockError};
use std::path::{Path, PathBuf};

/// The lock file's name.
pub const RUN_LOCK: &str = "run.lock";

/// An output folder held by one command: the lock is held until the value is dropped.
#[derive(Debug)]
pub struct HeldDir {
    dir: PathBuf,
    _lock: File,
}

impl HeldDir {
    /// Creates `dir` if needed, takes its lock (`run.lock`, advisory, whole file) and removes the
    /// temporary files a killed writer left in it ([`remove_temporary_files`]; its sub-folders
    /// are the caller's, [`Self::remove_temporary_files_in`]).
    ///
    /// # Errors
    /// [`OutputError::Locked`] if another command holds the folder, [`OutputError::Io`].
    pub fn lock(dir: &Path) -> Result<Self, OutputError> {
        std::fs::create_dir_all(dir).map_err(|e| io_error(dir, &e))?;
        let lock_path = dir.join(RUN_LOCK);
        let lock = File::options()
            .create(true)
            .truncate(false)
            .write(true)
            .open(&lock_path)
            .map_err(|e| io_error(&lock_path, &e))?;
        match lock.try_lock() {
            Ok(()) => {}
            Err(TryLockError::WouldBlock) => {
                return Err(OutputError::Locked {
                    dir: dir.to_owned(),
                });
            }
            Err(TryLockError::Error(e)) => return Err(io_error(&lock_path, &e)),
        }
        let held = Self {
            dir: dir.to_owned(),
            _lock: lock,
        };
        held.remove_temporary_files_in(dir)?;
        Ok(held)
    }

    /// The folder.
    pub fn path(&self) -> &Path {
        &self.dir
    }

    /// Removes the temporary files a killed writer left in `folder` (a folder of the held one).
    ///
    /// # Errors
    /// [`OutputError::Io`].
    pub fn remove_temporary_files_in(&self, folder: &Path) -> Result<(), OutputError> {
        remove_temporary_files(folder).map_err(|e| io_error(folder, &e))
    }

    /// The folder's JSON file `name` read as a `T`, if the file exists.
    ///
    /// # Errors
    /// [`OutputError::Record`] if it is not such JSON, [`OutputError::Io`].
    pub fn read_json<T: DeserializeOwned>(&self, name: &str) -> Result<Option<T>, OutputError> {
        let path = self.dir.join(name);
        let text = match std::fs::read_to_string(&path) {
            Ok(text) => text,
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(None),
            Err(e) => return Err(io_error(&path, &e)),
        };
        serde_json::from_str(&text)
            .map(Some)
            .map_err(|e| OutputError::Record {
                path,
                message: e.to_string(),
            })
    }

    /// Writes `value` as the folder's JSON file `name` (pretty-printed, with a final newline,
    /// atomically).
    ///
    /// # Errors
    /// [`OutputError::Io`].
    pub fn write_json<T: Serialize>(&self, name: &str, value: &T) -> Result<(), OutputError> {
        let path = self.dir.join(name);
        let mut json = serde_json::to_string_pretty(value).map_err(|e| OutputError::Io {
            path: path.clone(),
            message: e.to_string(),
        })?;
        json.push('\n');
        write_bytes_atomically(&path, json.as_bytes()).map_err(|e| io_error(&path, &e))
    }

    /// Writes `value` in CBOR (binary, every number exact, NaN too) as `folder/name` in the held
    /// folder, atomically (a killed writer never leaves a partial file), creating `folder`.
    ///
    /// # Errors
    /// [`OutputError::Io`].
    pub fn store_cbor<T: Serialize>(
        &self,
        folder: &str,
        name: &str,
        value: &T,
    ) -> Result<(), OutputError> {
        let folder = self.dir.join(folder);
        std::fs::create_dir_all(&folder).map_err(|e| io_error(&folder, &e))?;
        let path = folder.join(name);
        write_atomically(&path, |mut w| {
            ciborium::into_writer(value, &mut w).map_err(std::io::Error::other)?;
            Ok(w)
        })
        .map_err(|e| io_error(&path, &e))
    }

    /// Every `*.cbor` file in `folder` of the held folder (none if it does not exist), read as a
    /// `T`, with its path, in the order of their names.
    ///
    /// # Errors
    /// [`OutputError::Record`] naming a file that cannot be read as a `T`, [`OutputError::Io`].
    pub fn read_cbor<T: DeserializeOwned>(
        &self,
        folder: &str,
    ) -> Result<Vec<(PathBuf, T)>, OutputError> {
        let mut values = Vec::new();
        for path in files_in(&self.dir.join(folder))? {
            if path.extension().is_none_or(|e| e != "cbor") {
                continue;
            }
            values.push((path.clone(), read_cbor_file(&path)?));
        }
        Ok(values)
    }

    /// Removes the file `name` of the held folder, if it exists.
    ///
    /// # Errors
    /// [`OutputError::Io`] (also if `name` is a folder).
    pub fn remove_file(&self, name: &str) -> Result<(), OutputError> {
        let path = self.dir.join(name);
        match std::fs::remove_file(&path) {
            Err(e) if e.kind() != std::io::ErrorKind::NotFound => Err(io_error(&path, &e)),
            _ => Ok(()),
        }
    }

    /// Removes the folder `path` (in the held folder) and everything in it, if it exists.
    ///
    /// # Errors
    /// [`OutputError::Io`].
    pub fn remove_folder(&self, path: &Path) -> Result<(), OutputError> {
        match std::fs::remove_dir_all(path) {
            Err(e) if e.kind() != std::io::ErrorKind::NotFound => Err(io_error(path, &e)),
            _ => Ok(()),
        }
    }
}

/// The CBOR file at `path`, read as a `T`.
///
/// # Errors
/// [`OutputError::Record`] naming the file if it cannot be opened or read as a `T`.
pub(super) fn read_cbor_file<T: DeserializeOwned>(path: &Path) -> Result<T, OutputError> {
    File::open(path)
        .and_then(|file| {
            ciborium::from_reader(std::io::BufReader::new(file)).map_err(std::io::Error::other)
        })
        .map_err(|e| OutputError::Record {
            path: path.to_owned(),
            message: e.to_string(),
        })
}

/// The entries of `folder`, sorted (none if it does not exist).
pub(super) fn files_in(folder: &Path) -> Result<Vec<PathBuf>, OutputError> {
    let entries = match std::fs::read_dir(folder) {
        Ok(entries) => entries,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(Vec::new()),
        Err(e) => return Err(io_error(folder, &e)),
    };
    let mut paths = entries
        .map(|e| e.map(|e| e.path()))
        .collect::<Result<Vec<_>, _>>()
        .map_err(|e| io_error(folder, &e))?;
    paths.sort();
    Ok(paths)
}

/// What to do with an output folder that already holds a command's outputs.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Existing {
    /// Refuse ([`OutputError::Occupied`]) if they are another run's; the outputs of the same
    /// run (the same identity: for `run`, scenario as run, seed, trials, tracks) are replaced,
    /// since running it again writes the same outputs (timings aside) and loses nothing. That
    /// keeps a bare `swarmslam`, run twice into its default folder, working.
    #[default]
    Refuse,
    /// Remove them first (only the command's own kinds of file; other files stay).
    Replace,
    /// Continue that run: it must be the same run (the same identity), and what it finished is
    /// kept. A folder without outputs starts afresh.
    Resume,
}

/// How the identity stored in an output folder compares with the command's own.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum StoredIdentity {
    /// The folder has no identity file.
    Absent,
    /// It names this very run.
    Same,
    /// It names another run: why it differs, for the message.
    Different(String),
}

impl StoredIdentity {
    /// How the identity `stored` in a folder (`None`: no identity file) compares with `mine`
    /// when they are equal or not; `differs(stored)` says how an unequal one differs.
    pub fn compare<T: PartialEq>(
        stored: Option<T>,
        mine: &T,
        differs: impl FnOnce(&T) -> String,
    ) -> Self {
        match stored {
            None => Self::Absent,
            Some(stored) if stored == *mine => Self::Same,
            Some(stored) => Self::Different(differs(&stored)),
        }
    }
}

/// What a command does with its output folder, as [`Existing::decide`] rules.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Action {
    /// Nothing of an earlier run is there: start.
    Start,
    /// Remove the earlier outputs, then start.
    Replace,
    /// Keep what the earlier (interrupted) run finished and continue it.
    Resume,
}

impl Existing {
    /// The mode a command's `--force` and `--resume` flags ask for (the flags exclude each
    /// other; `--resume` wins), [`Existing::Refuse`] without either.
    pub fn from_flags(force: bool, resume: bool) -> Self {
        if resume {
            Self::Resume
        } else if force {
            Self::Replace
        } else {
            Self::Refuse
        }
    }

    /// The rule for an output folder `dir` whose identity file is named `identity_file`:
    /// `found` names the first output of an earlier run there (`None`: the folder holds none;
    /// an identity file alone is no output), `stored` compares the identity file with this run's.
    ///
    /// # Errors
    /// [`OutputError::Occupied`] for another run's outputs under [`Existing::Refuse`];
    /// [`OutputError::Resume`] under [`Existing::Resume`] for another run's outputs or outputs
    /// without an identity file.
    pub fn decide(
        self,
        dir: &Path,
        identity_file: &str,
        found: Option<String>,
        stored: StoredIdentity,
    ) -> Result<Action, OutputError> {
        let Some(what) = found else {
            return Ok(match self {
                Self::Replace => Action::Replace,
                Self::Refuse | Self::Resume => Action::Start,
            });
        };
        match (self, stored) {
            (Self::Replace, _) | (Self::Refuse, StoredIdentity::Same) => Ok(Action::Replace),
            (Self::Refuse, _) => Err(OutputError::Occupied {
                dir: dir.to_owned(),
                what,
            }),
            (Self::Resume, StoredIdentity::Same) => Ok(Action::Resume),
            (Self::Resume, StoredIdentity::Different(message)) => Err(OutputError::Resume {
                dir: dir.to_owned(),
                message,
            }),
            (Self::Resume, StoredIdentity::Absent) => Err(OutputError::Resume {
                dir: dir.to_owned(),
                message: format!(
                    "it holds outputs ({what}) but no {identity_file} saying which run wrote them"
                ),
            }),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn flags_and_stored_identities_map_to_their_cases() {
        assert_eq!(Existing::from_flags(false, false), Existing::Refuse);
        assert_eq!(Existing::from_flags(true, false), Existing::Replace);
        assert_eq!(Existing::from_flags(false, true), Existing::Resume);
        let why = |s: &u8| format!("it holds {s}");
        assert_eq!(
            StoredIdentity::compare(None, &1, why),
            StoredIdentity::Absent
        );
        assert_eq!(
            StoredIdentity::compare(Some(1), &1, why),
            StoredIdentity::Same
        );
        assert_eq!(
            StoredIdentity::compare(Some(2), &1, why),
            StoredIdentity::Different("it holds 2".into())
        );
    }

    #[test]
    fn the_rule_for_each_mode_and_folder() {
        let dir = Path::new("out");
        let decide = |existing: Existing, found: Option<&str>, stored: StoredIdentity| {
            existing.decide(dir, "x.json", found.map(str::to_owned), stored)
        };
        for existing in [Existing::Refuse, Existing::Resume] {
            assert_eq!(
                decide(existing, None, StoredIdentity::Different("seed".into())).unwrap(),
                Action::Start
            );
        }
        assert_eq!(
            decide(Existing::Replace, None, StoredIdentity::Absent).unwrap(),
            Action::Replace
        );
        let found = Some("summary.json");
        assert_eq!(
            decide(Existing::Refuse, found, StoredIdentity::Same).unwrap(),
            Action::Replace
        );
        let e = decide(Existing::Refuse, found, StoredIdentity::Absent).unwrap_err();
        assert!(e.to_string().contains("(summary.json)"), "{e}");
        assert_eq!(
            decide(
                Existing::Replace,
                found,
                StoredIdentity::Different("x".into())
            )
            .unwrap(),
            Action::Replace
        );
        assert_eq!(
            decide(Existing::Resume, found, StoredIdentity::Same).unwrap(),
            Action::Resume
        );
        let e = decide(
            Existing::Resume,
            found,
            StoredIdentity::Different("seed 2".into()),
        );
        assert!(e.unwrap_err().to_string().ends_with(": seed 2"));
        let e = decide(Existing::Resume, found, StoredIdentity::Absent).unwrap_err();
        assert!(e.to_string().contains("no x.json saying"), "{e}");
    }

    #[test]
    fn a_second_holder_is_locked_out_until_the_first_lets_go() {
        let tmp = tempfile::tempdir().unwrap();
        let first = HeldDir::lock(tmp.path()).unwrap();
        let e = HeldDir::lock(tmp.path()).unwrap_err();
        assert!(matches!(e, OutputError::Locked { .. }), "{e}");
        drop(first);
        let held = HeldDir::lock(tmp.path()).unwrap();
        held.write_json("a.json", &[1, 2]).unwrap();
        assert_eq!(
            held.read_json::<Vec<u8>>("a.json").unwrap(),
            Some(vec![1, 2])
        );
        assert_eq!(held.read_json::<Vec<u8>>("b.json").unwrap(), None);
        std::fs::write(tmp.path().join("b.json"), "[1,").unwrap();
        let e = held.read_json::<Vec<u8>>("b.json").unwrap_err();
        assert!(matches!(e, OutputError::Record { .. }), "{e}");
    }
}
