//! The side, top and bottom panels, one concern each.

pub mod export_panel;
pub mod layers_panel;
pub mod numbers;
pub mod params_panel;
pub mod plots;
pub mod scenario_picker;
pub mod selection;
pub mod toolbar;
