//! The world canvas: layers drawn from the session's snapshot on display, pan/zoom/fit, robot
//! dragging (kidnap) and click-to-inspect.

mod draw_estimates;
mod draw_sensors;
mod draw_world;
mod pick;
mod rasters;
mod shapes;
mod widget;

pub use pick::Selection;
pub use widget::{CanvasEvents, CanvasState, show};
