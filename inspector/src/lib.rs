//! # swarmslam_inspector — the interactive inspector behind `swarmslam view`
//!
//! An egui/eframe app (glow renderer) that shows what the estimators believe during one trial:
//! the world, the true path, each estimator's path, particles, map with 2σ ellipses, the
//! optimiser swarm, lidar rays, occupancy grids and the methane plume; with play/pause/step,
//! a timeline over the recorded history, editable parameters, live numbers and plots.
//!
//! Structure: [`session`] holds the simulation state and its history and knows nothing of the
//! UI; [`InspectorApp`] is the UI as one `ui(&mut egui::Ui)` function (driven by egui_kittest in
//! the tests); [`native::run`] wraps it in an eframe window. Each side, top and bottom panel is a
//! small `Panel` over a narrow `InspectorState` (session, parameters, layers, playback, messages)
//! and asks the app for what only it can do (open, re-run, capture, export) by a request. What
//! the world looks like, shapes and colours, comes from the simulator's backend-free
//! [`swarmslam_sim::debug_draw`] description, shared with the Gym frame and `report.svg`.

mod app;
pub mod canvas;
mod error;
pub mod export;
mod inspector_state;
pub mod layers;
pub mod native;
pub mod palette;
mod panels;
pub mod params;
pub mod scenario_list;
pub mod screenshot;
pub mod session;
pub mod view_transform;

pub use app::InspectorApp;
pub use error::InspectorError;
pub use native::{ViewOptions, run};
