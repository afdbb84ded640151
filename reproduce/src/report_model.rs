//! The report's content model: per paper a [`PaperReport`] of [`Section`]s, each a sequence of
//! text, [`Table`]s and [`Verdict`]s; [`super::render_report`] turns it into Markdown.

use super::{Measured, Paper};

/// Whether a measured result shows a qualitative expectation of docs/protocols.md.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Outcome {
    /// The result shows it.
    Yes,
    /// Part of it holds, or it holds but within the trial-to-trial noise.
    Partly,
    /// The result does not show it.
    No,
    /// This reproduction does not measure it (the reason says why).
    NotMeasured,
}

impl Outcome {
    /// The word printed in the report.
    pub fn word(self) -> &'static str {
        match self {
            Outcome::Yes => "yes",
            Outcome::Partly => "partly",
            Outcome::No => "no",
            Outcome::NotMeasured => "not measured",
        }
    }
}

/// One expectation, the outcome, and why.
#[derive(Clone, Debug, PartialEq)]
pub struct Verdict {
    /// The expectation, as docs/protocols.md states it (shortened).
    pub expectation: String,
    /// Whether our result shows it.
    pub outcome: Outcome,
    /// The numbers and reasoning behind the outcome.
    pub reason: String,
}

/// A table of formatted cells.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Table {
    /// One line above the table.
    pub caption: String,
    /// Column headings.
    pub header: Vec<String>,
    /// Rows of cells, each as long as `header`.
    pub rows: Vec<Vec<String>>,
}

impl Table {
    /// An empty table with `caption` and `header`.
    pub fn new(caption: impl Into<String>, header: &[&str]) -> Self {
        Self {
            caption: caption.into(),
            header: header.iter().map(|s| (*s).to_owned()).collect(),
            rows: Vec::new(),
        }
    }

    /// Appends a row.
    pub fn push(&mut self, row: Vec<String>) {
        self.rows.push(row);
    }
}

/// One block of a section, in order.
#[derive(Clone, Debug, PartialEq)]
pub enum Block {
    /// A paragraph of Markdown text.
    Text(String),
    /// A table.
    Table(Table),
    /// Expectations with their outcomes.
    Verdicts(Vec<Verdict>),
}

/// A titled part of a paper's report.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Section {
    /// Heading.
    pub heading: String,
    /// Content, in order.
    pub blocks: Vec<Block>,
}

impl Section {
    /// An empty section.
    pub fn new(heading: impl Into<String>) -> Self {
        Self {
            heading: heading.into(),
            blocks: Vec::new(),
        }
    }

    /// Appends a paragraph.
    pub fn text(&mut self, text: impl Into<String>) {
        self.blocks.push(Block::Text(text.into()));
    }

    /// Appends a table.
    pub fn table(&mut self, table: Table) {
        self.blocks.push(Block::Table(table));
    }

    /// Appends expectations with their outcomes.
    pub fn verdicts(&mut self, verdicts: Vec<Verdict>) {
        self.blocks.push(Block::Verdicts(verdicts));
    }
}

/// An SVG figure of a paper's section.
#[derive(Clone, Debug, PartialEq)]
pub struct Figure {
    /// File name inside the paper's folder (e.g. `anees.svg`).
    pub file: String,
    /// One line under the figure.
    pub caption: String,
    /// The SVG document.
    pub svg: String,
}

/// Everything one paper's reproduction produced.
#[derive(Clone, Debug)]
pub struct PaperReport {
    /// The paper.
    pub paper: Paper,
    /// What was run and with how many trials, in one paragraph (states every reduction).
    pub protocol: String,
    /// The sections of the report.
    pub sections: Vec<Section>,
    /// The simulation runs, with their records and summaries.
    pub runs: Vec<Measured>,
    /// Further raw numbers for `summary.json` (e.g. the optimiser benchmark rows).
    pub extra: serde_json::Value,
    /// Figures written into the paper's folder and shown in its section.
    pub figures: Vec<Figure>,
    /// Data files written into the paper's folder beside `summary.json` (e.g. a per-scan CSV
    /// log): (file name, contents).
    pub data_files: Vec<(String, String)>,
    /// Wall-clock time of the whole paper, seconds.
    pub wall_s: f64,
}
