//! [`render_report`]: the Markdown of `REPORT.md` — a header (command, date, commit, machine),
//! then per paper its protocol, sections, tables and verdicts.

use super::report_model::{Block, PaperReport, Table, Verdict};
use std::fmt::Write as _;

/// What the top of the report states about how it was made.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct ReportHeader {
    /// The command line that generated the report.
    pub command: String,
    /// The date and time of generation (UTC).
    pub date: String,
    /// The source commit it was built from.
    pub commit: String,
    /// The machine it ran on (cores, load caveat).
    pub machine: String,
}

/// Renders the whole report.
pub fn render_report(header: &ReportHeader, papers: &[PaperReport]) -> String {
    let mut s = String::new();
    s.push_str("# Reproduction of the five source papers\n\n");
    let _ = writeln!(s, "- **Command:** `{}`", header.command);
    let _ = writeln!(s, "- **Date:** {}", header.date);
    let _ = writeln!(s, "- **Commit:** {}", header.commit);
    let _ = writeln!(s, "- **Machine:** {}", header.machine);
    let total: f64 = papers.iter().map(|p| p.wall_s).sum();
    let _ = writeln!(s, "- **Wall-clock time:** {total:.0} s in total\n");
    s.push_str(
        "Each section runs a paper's protocol (docs/protocols.md) on the shipped scenario files, \
         puts our measured numbers beside the paper's, and checks the qualitative expectation \
         docs/protocols.md states. Outcomes: **yes** (the result shows it), **partly** (part of it, or \
         only within the trial-to-trial noise), **no** (it does not), **not measured**. Orderings \
         are judged on the pooled value and on the per-trial paired differences (all estimators of \
         a trial see the same data, D1): a difference counts as clear when its mean is more than \
         two standard errors from zero. A verdict of several parts is **no** when any part is \
         clearly reversed or fewer than half of them hold, and NEES comparisons are judged trial by \
         trial on per-trial medians. Nothing was tuned toward a paper's number. Timings depend \
         on the machine and its load; compare them as ratios within one run.\n\n",
    );
    s.push_str("Contents: ");
    let links: Vec<String> = papers
        .iter()
        .map(|p| format!("[{}](#{})", p.paper, p.paper.name()))
        .collect();
    s.push_str(&links.join(" · "));
    s.push_str("\n\n");
    for p in papers {
        render_paper(&mut s, p);
    }
    s
}

fn render_paper(s: &mut String, p: &PaperReport) {
    let _ = writeln!(s, "<a id=\"{}\"></a>\n", p.paper.name());
    let _ = writeln!(s, "## {} — {}\n", p.paper, p.paper.title());
    let _ = writeln!(s, "**Protocol.** {}\n", p.protocol);
    let _ = writeln!(
        s,
        "Raw numbers: `{}/summary.json`. Wall-clock time of this paper: {:.0} s.\n",
        p.paper.name(),
        p.wall_s
    );
    if !p.runs.is_empty() {
        // Each run's report.svg (written beside REPORT.md by write_reproduction): trial 0's map,
        // the position error over time and, for filters with a covariance, the ANEES against its
        // χ² band.
        let links: Vec<String> = p
            .runs
            .iter()
            .map(|m| {
                format!(
                    "[{}]({}/{}/report.svg)",
                    m.label,
                    p.paper.name(),
                    super::write::run_dir_name(&m.label)
                )
            })
            .collect();
        let _ = writeln!(
            s,
            "Figures in the output folder beside this report (map, error and ANEES over time \
             against the band): {}.\n",
            links.join(" · ")
        );
    }
    for f in &p.figures {
        let _ = writeln!(
            s,
            "![{}]({}/{})\n\n*{}*\n",
            f.caption,
            p.paper.name(),
            f.file,
            f.caption
        );
    }
    for section in &p.sections {
        let _ = writeln!(s, "### {}\n", section.heading);
        for block in &section.blocks {
            match block {
                Block::Text(t) => {
                    s.push_str(t.trim_end());
                    s.push_str("\n\n");
                }
                Block::Table(t) => render_table(s, t),
                Block::Verdicts(v) => render_verdicts(s, v),
            }
        }
    }
}

fn escape(cell: &str) -> String {
    cell.replace('|', "\\|").replace('\n', " ")
}

fn render_table(s: &mut String, t: &Table) {
    if !t.caption.is_empty() {
        let _ = writeln!(s, "*{}*\n", t.caption);
    }
    let row = |cells: &[String]| {
        let inner: Vec<String> = cells.iter().map(|c| escape(c)).collect();
        format!("| {} |\n", inner.join(" | "))
    };
    s.push_str(&row(&t.header));
    s.push_str(&row(&vec!["---".to_owned(); t.header.len()]));
    for r in &t.rows {
        s.push_str(&row(r));
    }
    s.push('\n');
}

fn render_verdicts(s: &mut String, verdicts: &[Verdict]) {
    let mut t = Table::new(
        "Expectations (docs/protocols.md) and whether our result shows them",
        &["expectation", "shown?", "why we think so"],
    );
    for v in verdicts {
        t.push(vec![
            v.expectation.clone(),
            format!("**{}**", v.outcome.word()),
            v.reason.clone(),
        ]);
    }
    render_table(s, &t);
}

#[cfg(test)]
mod tests {
    use super::super::Paper;
    use super::super::report_model::{Outcome, Section};
    use super::*;

    #[test]
    fn a_report_has_its_header_sections_tables_and_verdicts() {
        let mut section = Section::new("Accuracy");
        section.text("Some text.");
        let mut t = Table::new("cap", &["a", "b|c"]);
        t.push(vec!["1.0".into(), "x".into()]);
        section.table(t);
        section.verdicts(vec![Verdict {
            expectation: "A < B".into(),
            outcome: Outcome::Partly,
            reason: "within noise".into(),
        }]);
        let paper = PaperReport {
            paper: Paper::P2,
            protocol: "20 trials".into(),
            sections: vec![section],
            runs: Vec::new(),
            extra: serde_json::Value::Null,
            figures: Vec::new(),
            data_files: Vec::new(),
            wall_s: 1.0,
        };
        let header = ReportHeader {
            command: "swarmslam reproduce p2".into(),
            date: "today".into(),
            commit: "abc".into(),
            machine: "2 cores".into(),
        };
        let md = render_report(&header, &[paper]);
        for needle in [
            "`swarmslam reproduce p2`",
            "## P2 — ",
            "### Accuracy",
            "| a | b\\|c |",
            "| 1.0 | x |",
            "**partly**",
            "**Commit:** abc",
        ] {
            assert!(md.contains(needle), "{needle} missing in\n{md}");
        }
    }
}
