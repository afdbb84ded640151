//! The state of one inspected run, independent of any UI: the simulation and estimators stepped
//! together, every step's state recorded for scrubbing, and the playback clock.

mod grid_history;
mod playback;
mod snapshot;
mod trial_session;

pub use grid_history::GridHistory;
pub use playback::{MAX_SPEED, MIN_SPEED, Playback};
pub use snapshot::{EstimatorFrame, Snapshot};
pub use trial_session::{HEAVY_HISTORY_STEPS, Session};
