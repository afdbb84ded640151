//! Test support: an MCAP file read back with the `mcap` crate's reader, by topic.

use serde_json::Value;
use std::collections::BTreeMap;

/// One message: its schema name, log time (ns) and decoded JSON.
pub(crate) type Read = (String, u64, Value);

/// The messages of the MCAP file `bytes` by topic, in file order. Checks that every channel is
/// JSON with a `jsonschema` schema whose document names the schema.
pub(crate) fn topics(bytes: &[u8]) -> BTreeMap<String, Vec<Read>> {
    let mut topics = BTreeMap::<String, Vec<Read>>::new();
    for m in mcap::MessageStream::new(bytes).unwrap() {
        let m = m.unwrap();
        let schema = m.channel.schema.as_ref().unwrap();
        assert_eq!(schema.encoding, "jsonschema");
        assert_eq!(m.channel.message_encoding, "json");
        let doc: Value = serde_json::from_slice(&schema.data).unwrap();
        assert_eq!(doc["$id"], schema.name.as_str());
        topics.entry(m.channel.topic.clone()).or_default().push((
            schema.name.clone(),
            m.log_time,
            serde_json::from_slice(&m.data).unwrap(),
        ));
    }
    topics
}

/// Asserts that the JSON number `v` is `x` up to serde_json's parsing (which is not exact in the
/// last bits; the writer is, and the pytest compares bit for bit).
pub(crate) fn assert_close(v: &Value, x: f64) {
    let got = v.as_f64().unwrap_or_else(|| panic!("{v} is not a number"));
    assert!((got - x).abs() <= 1e-12 * x.abs().max(1.0), "{got} != {x}");
}
