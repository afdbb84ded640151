//! The world canvas: layers drawn from the session's snapshot on display, pan/zoom/fit, robot
//! dragging (kidnap) and click-to-inspect.

mod canvas;
mod draw_estimates;
mod draw_sensors;
mod draw_world;
mod pick;
mod rasters;
mod shapes;

pub use canvas::{CanvasEvents, CanvasState, show};
pub use pick::Selection;
