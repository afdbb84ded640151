//! [`McapLog`]: an MCAP file of JSON messages on named topics, each topic with one of the
//! [`Schema`]s.

use super::Schema;
use mcap::records::MessageHeader;
use mcap::{McapError, WriteOptions, Writer};
use serde_json::Value;
use std::collections::BTreeMap;
use std::io::{self, Seek, Write};

/// The `library` field of the files' header.
const LIBRARY: &str = concat!("swarmslam ", env!("CARGO_PKG_VERSION"));

/// A topic opened by [`McapLog::topic`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Topic {
    channel: u16,
}

/// An MCAP file being written: chunked, uncompressed, JSON-encoded messages whose schemas are
/// JSON schema documents (`jsonschema`), as Foxglove reads them. Log and publish time are the
/// simulated time in nanoseconds.
pub struct McapLog<W: Write + Seek> {
    writer: Writer<W>,
    schemas: BTreeMap<&'static str, u16>,
    sequence: BTreeMap<u16, u32>,
}

fn to_io(e: McapError) -> io::Error {
    match e {
        McapError::Io(e) => e,
        other => io::Error::other(other),
    }
}

impl<W: Write + Seek> McapLog<W> {
    /// Starts a file on `out`.
    ///
    /// # Errors
    /// An I/O error of `out`.
    pub fn new(out: W) -> io::Result<Self> {
        let writer = WriteOptions::new()
            .compression(None)
            .library(LIBRARY)
            .create(out)
            .map_err(to_io)?;
        Ok(Self {
            writer,
            schemas: BTreeMap::new(),
            sequence: BTreeMap::new(),
        })
    }

    /// Opens topic `name` carrying messages of `schema` (its schema record is written once per
    /// file, with the first topic that uses it).
    ///
    /// # Errors
    /// An I/O error of the output, or MCAP's limit of 65 535 channels.
    pub fn topic(&mut self, name: &str, schema: Schema) -> io::Result<Topic> {
        let id = match self.schemas.get(schema.name()) {
            Some(&id) => id,
            None => {
                let doc = serde_json::to_vec(&schema.document()).map_err(io::Error::other)?;
                let id = self
                    .writer
                    .add_schema(schema.name(), "jsonschema", &doc)
                    .map_err(to_io)?;
                self.schemas.insert(schema.name(), id);
                id
            }
        };
        let channel = self
            .writer
            .add_channel(id, name, "json", &BTreeMap::new())
            .map_err(to_io)?;
        Ok(Topic { channel })
    }

    /// Writes `message` on `topic` at `ns` nanoseconds of simulated time.
    ///
    /// # Errors
    /// An I/O error of the output.
    pub fn write(&mut self, topic: Topic, ns: u64, message: &Value) -> io::Result<()> {
        let data = serde_json::to_vec(message).map_err(io::Error::other)?;
        let sequence = self.sequence.entry(topic.channel).or_insert(0);
        let header = MessageHeader {
            channel_id: topic.channel,
            sequence: *sequence,
            log_time: ns,
            publish_time: ns,
        };
        *sequence = sequence.wrapping_add(1);
        self.writer
            .write_to_known_channel(&header, &data)
            .map_err(to_io)
    }

    /// Writes the summary and the footer and returns the output.
    ///
    /// # Errors
    /// An I/O error of the output.
    pub fn finish(mut self) -> io::Result<W> {
        self.writer.finish().map_err(to_io)?;
        Ok(self.writer.into_inner())
    }
}
