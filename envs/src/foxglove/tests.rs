//! Every message matches its schema document field for field, and a file reads back with the
//! `mcap` crate's reader.

use super::messages::*;
use super::*;
use serde_json::Value;
use std::io::Cursor;
use swarmslam_core::{Point2, Pose2};

/// Checks `v` against the schema `s`: an object has exactly the described properties, an array's
/// items match, a `maxItems: 0` array is empty, and scalars have the described type.
fn conforms(v: &Value, s: &Value, at: &str) {
    match s["type"].as_str().unwrap() {
        "object" => {
            let props = s["properties"].as_object().unwrap();
            let obj = v
                .as_object()
                .unwrap_or_else(|| panic!("{at}: not an object"));
            let mut have: Vec<&String> = obj.keys().collect();
            let mut want: Vec<&String> = props.keys().collect();
            have.sort();
            want.sort();
            assert_eq!(have, want, "{at}");
            let required: Vec<&str> = s["required"]
                .as_array()
                .unwrap()
                .iter()
                .map(|r| r.as_str().unwrap())
                .collect();
            assert_eq!(required.len(), want.len(), "{at}: every field is required");
            for (k, p) in props {
                conforms(&obj[k], p, &format!("{at}.{k}"));
            }
        }
        "array" => {
            let items = v.as_array().unwrap_or_else(|| panic!("{at}: not an array"));
            if s["maxItems"] == 0 {
                assert!(items.is_empty(), "{at}");
            }
            for (i, item) in items.iter().enumerate() {
                conforms(item, &s["items"], &format!("{at}[{i}]"));
            }
        }
        "number" => assert!(v.is_f64() || v.is_u64(), "{at}: {v}"),
        "integer" => assert!(v.is_u64(), "{at}: {v}"),
        "string" => assert!(v.is_string(), "{at}"),
        "boolean" => assert!(v.is_boolean(), "{at}"),
        other => panic!("{at}: unknown type {other}"),
    }
}

const STYLE: MarkerStyle = MarkerStyle {
    diameter: 0.2,
    rgb: [255, 0, 0],
};

/// A labelled marker and an unlabelled one.
fn two_markers() -> [Marker; 2] {
    [
        Marker {
            at: Point2::new(3.0, 4.0),
            id: Some(7),
        },
        Marker {
            at: Point2::new(0.0, 1.0),
            id: None,
        },
    ]
}

fn examples() -> Vec<(Schema, Value)> {
    let p = Pose2::new(1.0, -2.0, 0.5);
    let geometry = ScanGeometry {
        angle_min: -1.0,
        angle_increment: 0.5,
    };
    vec![
        (
            Schema::LaserScan,
            laser_scan(5, BASE_FRAME, &p, geometry, &[1.0, f64::INFINITY, 2.5]),
        ),
        (
            Schema::FrameTransform,
            frame_transform(5, WORLD_FRAME, BASE_FRAME, &p),
        ),
        (Schema::PoseInFrame, pose_in_frame(5, WORLD_FRAME, &p)),
        (
            Schema::SceneUpdate,
            scene_update(5, WORLD_FRAME, "l", STYLE, &two_markers()),
        ),
        (Schema::MethaneSample, methane_sample(5, 1.5)),
    ]
}

#[test]
fn every_message_has_exactly_the_fields_of_its_schema() {
    let shown: Vec<Schema> = examples().iter().map(|(s, _)| *s).collect();
    assert_eq!(shown, Schema::ALL);
    for (schema, message) in examples() {
        let doc = schema.document();
        assert_eq!(doc["$id"], schema.name());
        conforms(&message, &doc, schema.name());
    }
}

#[test]
fn messages_carry_the_time_the_pose_and_the_scan() {
    let ns = nanos(12.345_678_9);
    assert_eq!(ns, 12_345_678_900);
    assert_eq!((nanos(-1.0), nanos(f64::NAN)), (0, 0));
    let p = Pose2::new(1.0, -2.0, 0.5);
    let tf = frame_transform(ns, WORLD_FRAME, BASE_FRAME, &p);
    assert_eq!(tf["timestamp"]["sec"], 12);
    assert_eq!(tf["timestamp"]["nsec"], 345_678_900);
    assert_eq!(tf["translation"]["y"], -2.0);
    let (z, w) = (
        tf["rotation"]["z"].as_f64().unwrap(),
        tf["rotation"]["w"].as_f64().unwrap(),
    );
    assert!((2.0 * z.atan2(w) - 0.5).abs() < 1e-12);
    let geometry = ScanGeometry {
        angle_min: -1.0,
        angle_increment: 0.5,
    };
    let scan = laser_scan(ns, BASE_FRAME, &p, geometry, &[1.0, f64::INFINITY, 2.5]);
    assert_eq!(scan["end_angle"], 0.0, "three beams from -1 rad by 0.5 rad");
    assert_eq!(scan["ranges"], serde_json::json!([1.0, 0.0, 2.5]));
    let labels = scene_update(ns, WORLD_FRAME, "l", STYLE, &two_markers());
    let entity = &labels["entities"][0];
    assert_eq!(entity["spheres"].as_array().unwrap().len(), 2);
    assert_eq!(entity["texts"].as_array().unwrap().len(), 1);
    assert_eq!(entity["texts"][0]["text"], "7");
}

#[test]
fn a_file_reads_back_with_its_schemas_topics_and_messages() {
    let mut log = McapLog::new(Cursor::new(Vec::new())).unwrap();
    let a = log.topic("/a", Schema::FrameTransform).unwrap();
    let b = log.topic("/b", Schema::FrameTransform).unwrap();
    let c = log.topic("/c", Schema::MethaneSample).unwrap();
    let p = Pose2::new(1.0, 2.0, 0.0);
    for k in 0..3u64 {
        log.write(a, k, &frame_transform(k, WORLD_FRAME, BASE_FRAME, &p))
            .unwrap();
    }
    log.write(b, 9, &frame_transform(9, WORLD_FRAME, "x", &p))
        .unwrap();
    log.write(c, 4, &methane_sample(4, 2.0)).unwrap();
    let bytes = log.finish().unwrap().into_inner();

    let summary = mcap::Summary::read(&bytes).unwrap().unwrap();
    assert_eq!(
        summary.schemas.len(),
        2,
        "a schema record per type, not per topic"
    );
    let stats = summary.stats.unwrap();
    assert_eq!(stats.message_count, 5);
    assert_eq!((stats.message_start_time, stats.message_end_time), (0, 9));
    let mut seen = Vec::new();
    for m in mcap::MessageStream::new(&bytes).unwrap() {
        let m = m.unwrap();
        let schema = m.channel.schema.as_ref().unwrap();
        assert_eq!(schema.encoding, "jsonschema");
        assert_eq!(m.channel.message_encoding, "json");
        let v: Value = serde_json::from_slice(&m.data).unwrap();
        seen.push((
            m.channel.topic.clone(),
            schema.name.clone(),
            m.sequence,
            m.log_time,
        ));
        if m.channel.topic == "/c" {
            assert_eq!(v["concentration"], 2.0);
        }
        let doc: Value = serde_json::from_slice(&schema.data).unwrap();
        assert_eq!(doc["$id"], schema.name.as_str());
    }
    let topic = |t: &str, s: &str, q: u32, ns: u64| (t.to_owned(), s.to_owned(), q, ns);
    assert_eq!(
        seen,
        [
            topic("/a", "foxglove.FrameTransform", 0, 0),
            topic("/a", "foxglove.FrameTransform", 1, 1),
            topic("/a", "foxglove.FrameTransform", 2, 2),
            topic("/b", "foxglove.FrameTransform", 0, 9),
            topic("/c", "swarmslam.MethaneSample", 0, 4),
        ]
    );
}
