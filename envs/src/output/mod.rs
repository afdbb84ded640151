//! The files a run writes: `summary.json`, `errors.csv`, `report.svg`, per-trial TUM
//! trajectories (`evo_ape tum truth.tum <id>.tum` reproduces the trial's position RMSE) and
//! per-trial final maps (`<id>_landmarks.csv`) and particle counts of adaptive particle filters
//! (`<id>_particles.csv`); on request, per-trial MCAP files of the truth and the estimates
//! (`run.mcap`, [`write_mcaps`]). Every file is written atomically
//! ([`crate::atomic_write`]). [`RunDir`] holds an output folder for one run: its lock, which run
//! it belongs to, and the finished trials' records a run stores as it goes and resumes from
//! (on [`HeldDir`], the lock and identity file every resumable command's folder has).

mod error;
mod errors_csv;
mod held_dir;
mod landmarks_csv;
mod mcap_run;
mod particles_csv;
mod report;
mod run_dir;
mod streamed;
mod tum;
mod write;

pub use error::OutputError;
pub use errors_csv::{ERRORS_CSV_HEADER, errors_csv};
pub use held_dir::{Action, Existing, HeldDir, RUN_LOCK, StoredIdentity};
pub use landmarks_csv::{LANDMARKS_CSV_HEADER, has_map, landmarks_csv};
pub use mcap_run::{RUN_MCAP, trial_mcap, write_mcaps};
pub use particles_csv::{PARTICLES_CSV_HEADER, particles_csv};
pub use report::{ErrorBand, colour, hex, render_nees_figure, render_report};
pub use run_dir::{RECORDS_DIR, RUN_JSON, RunDir, RunIdentity};
pub use streamed::{StreamOptions, StreamedOutputs, write_streamed_outputs};
pub use tum::{TUM_HEADER, parse_tum, push_tum_line, tum_trajectory};
pub(crate) use write::io_error;
pub use write::{WrittenOutputs, render_outputs, trial_dir_name, write_outputs};
