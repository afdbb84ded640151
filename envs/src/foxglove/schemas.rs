//! The JSON schema documents of the messages this crate writes into MCAP files, under the names
//! Foxglove recognises (`foxglove.LaserScan`, ...) and, for the messages Foxglove has no schema
//! for, under `swarmslam.*`. Each document describes exactly the fields [`super::messages`] emits.

use serde_json::{Value, json};

/// A message type: its schema name and its JSON schema document.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Schema {
    /// `foxglove.LaserScan`: one planar lidar scan.
    LaserScan,
    /// `foxglove.FrameTransform`: the pose of a child frame in its parent frame.
    FrameTransform,
    /// `foxglove.PoseInFrame`: a pose in a named frame.
    PoseInFrame,
    /// `foxglove.SceneUpdate`: spheres and labels drawn in the 3D panel.
    SceneUpdate,
    /// `swarmslam.MethaneSample`: one methane concentration reading.
    MethaneSample,
}

impl Schema {
    /// Every schema, in the order a file registers them.
    pub const ALL: [Self; 5] = [
        Self::LaserScan,
        Self::FrameTransform,
        Self::PoseInFrame,
        Self::SceneUpdate,
        Self::MethaneSample,
    ];

    /// The schema name, which is how Foxglove matches a channel to its panels.
    pub fn name(self) -> &'static str {
        match self {
            Self::LaserScan => "foxglove.LaserScan",
            Self::FrameTransform => "foxglove.FrameTransform",
            Self::PoseInFrame => "foxglove.PoseInFrame",
            Self::SceneUpdate => "foxglove.SceneUpdate",
            Self::MethaneSample => "swarmslam.MethaneSample",
        }
    }

    /// The JSON schema document (draft 2020-12) of the messages of this type.
    pub fn document(self) -> Value {
        let (title, properties) = match self {
            Self::LaserScan => (
                "One planar lidar scan in the robot frame",
                json!({
                    "timestamp": timestamp(),
                    "frame_id": text("the frame the scan is attached to"),
                    "pose": pose("the sensor mount in that frame: the origin and heading of the scan"),
                    "start_angle": number("bearing of the first beam in the sensor frame, rad"),
                    "end_angle": number("bearing of the last beam in the sensor frame, rad"),
                    "ranges": numbers("range of each beam, m, beams equally spaced from start_angle to end_angle; 0 where the beam had no return"),
                    "intensities": empty("no intensities are measured"),
                }),
            ),
            Self::FrameTransform => (
                "The pose of a child frame in its parent frame",
                json!({
                    "timestamp": timestamp(),
                    "parent_frame_id": text("the parent frame"),
                    "child_frame_id": text("the child frame"),
                    "translation": vector3("origin of the child frame in the parent frame, m"),
                    "rotation": quaternion("rotation of the child frame in the parent frame (about z only)"),
                }),
            ),
            Self::PoseInFrame => (
                "An estimated robot pose in a frame",
                json!({
                    "timestamp": timestamp(),
                    "frame_id": text("the frame the pose is in"),
                    "pose": pose("the pose, m and a rotation about z"),
                }),
            ),
            Self::SceneUpdate => (
                "Landmarks drawn as spheres, with their ids as labels",
                json!({
                    "deletions": empty("nothing is deleted: an entity is replaced by the next one of the same id"),
                    "entities": {"type": "array", "items": scene_entity()},
                }),
            ),
            Self::MethaneSample => (
                "One methane concentration reading",
                json!({
                    "timestamp": timestamp(),
                    "concentration": number("measured methane concentration, mg/m^3"),
                }),
            ),
        };
        object_document(self.name(), title, properties)
    }
}

fn object_document(name: &str, title: &str, properties: Value) -> Value {
    let mut doc = object(title, properties);
    doc["$schema"] = json!("https://json-schema.org/draft/2020-12/schema");
    doc["$id"] = json!(name);
    doc
}

/// An object whose every property is required.
fn object(description: &str, properties: Value) -> Value {
    let required: Vec<&String> = properties
        .as_object()
        .map(|p| p.keys().collect())
        .unwrap_or_default();
    json!({
        "type": "object",
        "description": description,
        "properties": properties,
        "required": required,
    })
}

fn number(description: &str) -> Value {
    json!({"type": "number", "description": description})
}

fn integer(description: &str) -> Value {
    json!({"type": "integer", "minimum": 0, "description": description})
}

fn text(description: &str) -> Value {
    json!({"type": "string", "description": description})
}

fn boolean(description: &str) -> Value {
    json!({"type": "boolean", "description": description})
}

fn numbers(description: &str) -> Value {
    json!({"type": "array", "items": {"type": "number"}, "description": description})
}

/// An array this crate always writes empty.
fn empty(description: &str) -> Value {
    json!({"type": "array", "maxItems": 0, "description": description})
}

/// A time or a duration: whole seconds and nanoseconds.
fn seconds(description: &str) -> Value {
    object(
        description,
        json!({
            "sec": integer("whole seconds"),
            "nsec": integer("nanoseconds past sec, below 1e9"),
        }),
    )
}

fn timestamp() -> Value {
    seconds("simulated time of the message")
}

fn vector3(description: &str) -> Value {
    object(
        description,
        json!({"x": number("m"), "y": number("m"), "z": number("m, always 0")}),
    )
}

fn quaternion(description: &str) -> Value {
    object(
        description,
        json!({
            "x": number("always 0"),
            "y": number("always 0"),
            "z": number("sin(theta / 2)"),
            "w": number("cos(theta / 2)"),
        }),
    )
}

fn pose(description: &str) -> Value {
    object(
        description,
        json!({
            "position": vector3("position, m"),
            "orientation": quaternion("heading theta as a rotation about z"),
        }),
    )
}

fn colour() -> Value {
    object(
        "colour, each channel in [0, 1]",
        json!({"r": number("red"), "g": number("green"), "b": number("blue"), "a": number("opacity")}),
    )
}

fn scene_entity() -> Value {
    let sphere = object(
        "one landmark",
        json!({
            "pose": pose("the landmark's position in the entity's frame"),
            "size": vector3("diameter along each axis, m"),
            "color": colour(),
        }),
    );
    let label = object(
        "a landmark's id beside it",
        json!({
            "pose": pose("where the label stands in the entity's frame"),
            "billboard": boolean("always true: the label faces the camera"),
            "font_size": number("pixels (scale_invariant)"),
            "scale_invariant": boolean("always true"),
            "color": colour(),
            "text": text("the landmark id"),
        }),
    );
    object(
        "a set of landmarks in one frame",
        json!({
            "timestamp": timestamp(),
            "frame_id": text("the frame the primitives are in"),
            "id": text("entity id; a later entity with the same id replaces it"),
            "lifetime": seconds("how long the entity is shown; 0: until replaced"),
            "frame_locked": boolean("false: drawn where the frame was at timestamp"),
            "metadata": empty("no metadata"),
            "arrows": empty("unused"),
            "cubes": empty("unused"),
            "spheres": {"type": "array", "items": sphere},
            "cylinders": empty("unused"),
            "lines": empty("unused"),
            "triangles": empty("unused"),
            "texts": {"type": "array", "items": label},
            "models": empty("unused"),
        }),
    )
}
