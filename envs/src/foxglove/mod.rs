//! MCAP files that Foxglove opens: the one place that knows the message schemas
//! ([`Schema`]), how the crate's values become Foxglove messages ([`messages`]) and how they are
//! written ([`McapLog`]). `swarmslam export` writes the measurement log with it
//! (`crate::export`), `swarmslam run --mcap` the estimates ([`crate::output`]); the topics and
//! frames are documented in docs/log_format.md#mcap.

pub mod messages;
mod schemas;
mod writer;

pub use schemas::Schema;
pub use writer::{McapLog, Topic};

/// The fixed frame everything is placed in.
pub const WORLD_FRAME: &str = "world";
/// The true robot body frame (world → base is the truth).
pub const BASE_FRAME: &str = "base";
/// The topic of the truth, `world` → [`BASE_FRAME`] (`foxglove.FrameTransform`).
pub const TRUTH_TOPIC: &str = "/truth/tf";
/// The topic of the true landmarks, in `world` (`foxglove.SceneUpdate`, once at t = 0).
pub const TRUE_LANDMARKS_TOPIC: &str = "/landmarks/truth";
/// How the true landmarks are drawn: green spheres of 0.3 m.
const TRUE_LANDMARKS_STYLE: messages::MarkerStyle = messages::MarkerStyle {
    diameter: 0.3,
    rgb: [40, 160, 60],
};

/// Writes the true landmarks `(id, position)` on [`TRUE_LANDMARKS_TOPIC`] at t = 0: entity
/// `landmarks` in [`WORLD_FRAME`], a green sphere per landmark labelled with its id.
///
/// # Errors
/// An I/O error of the output.
pub fn write_true_landmarks<W: std::io::Write + std::io::Seek>(
    log: &mut McapLog<W>,
    landmarks: impl Iterator<Item = (u32, swarmslam_core::Point2)>,
) -> std::io::Result<()> {
    let topic = log.topic(TRUE_LANDMARKS_TOPIC, Schema::SceneUpdate)?;
    let markers: Vec<messages::Marker> = landmarks
        .map(|(id, at)| messages::Marker {
            at,
            id: Some(u64::from(id)),
        })
        .collect();
    let update =
        messages::scene_update(0, WORLD_FRAME, "landmarks", TRUE_LANDMARKS_STYLE, &markers);
    log.write(topic, 0, &update)
}

#[cfg(test)]
pub(crate) mod read_back;
#[cfg(test)]
mod tests;
