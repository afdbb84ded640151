//! The command line: argument parsing, dispatch to the subcommands, and error reporting.

mod error;
mod export;
mod interrupt;
mod list;
mod optimize;
mod replay;
mod reproduce;
mod resume;
mod run;
mod table;
mod validate;
mod view;

pub use error::CliError;

use clap::{Parser, Subcommand};
use std::io::Write;
use std::path::PathBuf;
use std::process::ExitCode;

/// Exit code of every error (usage errors included, as clap does).
const EXIT_ERROR: u8 = 2;

/// Physics-simulated testbed for SLAM and localisation on inspection robots.
///
/// Without a subcommand, runs `scenarios/default.toml` with its trials.
#[derive(Debug, Parser)]
#[command(name = "swarmslam", version, about, long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Option<Command>,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Run a scenario's Monte Carlo trials, print the summary table and write the outputs.
    Run(run::RunArgs),
    /// Check a scenario file without running it.
    Validate {
        /// The scenario file (`scenarios/*.toml`).
        scenario: PathBuf,
    },
    /// List the worlds, robots, sensors and estimators a scenario can use.
    List,
    /// Compare swarm optimisers on a benchmark function (P4, docs/estimators.md#benchmark-functions).
    Optimize(optimize::OptimizeArgs),
    /// Open the interactive inspector on a scenario (one trial, step by step).
    View(view::ViewArgs),
    /// Write each trial's complete measurement log (numpy `.npz` and `log.json`) for other tools.
    Export(export::ExportArgs),
    /// Run estimators on an exported log instead of the simulator, with the outputs of `run`.
    Replay(replay::ReplayArgs),
    /// Run the source papers' protocols (p0 … p4), the consistency study, or all, and write REPORT.md.
    Reproduce(reproduce::ReproduceArgs),
}

/// Parses the command line, runs the command, and maps every error to `error: …` and exit code 2
/// (an interrupted run: its one line and 130 or 143).
pub fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => return usage_error(&e),
    };
    let outcome = match cli.command {
        None => run::run(&run::RunArgs::default_scenario()),
        Some(Command::Run(args)) => run::run(&args),
        Some(Command::Validate { scenario }) => validate::validate(&scenario),
        Some(Command::List) => list::list(),
        Some(Command::Optimize(args)) => optimize::run(&args),
        Some(Command::View(args)) => view::view(args),
        Some(Command::Reproduce(args)) => reproduce::run(&args),
        Some(Command::Export(args)) => export::export(&args),
        Some(Command::Replay(args)) => replay::replay(&args),
    };
    match outcome {
        Ok(()) => ExitCode::SUCCESS,
        Err(CliError::Interrupted { code, message }) => {
            let _ = writeln!(std::io::stderr().lock(), "{message}");
            ExitCode::from(code)
        }
        Err(e) => {
            report(&e.to_string());
            ExitCode::from(EXIT_ERROR)
        }
    }
}

/// Help and version go to stdout with success; anything else is a one-line usage error.
fn usage_error(e: &clap::Error) -> ExitCode {
    use clap::error::ErrorKind;
    if matches!(e.kind(), ErrorKind::DisplayHelp | ErrorKind::DisplayVersion) {
        // Nothing sensible is left to do if stdout is gone.
        let _ = e.print();
        return ExitCode::SUCCESS;
    }
    let rendered = e.render().to_string();
    let first = rendered
        .lines()
        .map(str::trim)
        .find(|l| !l.is_empty())
        .unwrap_or("invalid arguments");
    let first = first.strip_prefix("error:").map_or(first, str::trim);
    report(&format!("{first} (see `swarmslam --help`)"));
    ExitCode::from(EXIT_ERROR)
}

/// Prints `error: <message>` as a single line on stderr.
fn report(message: &str) {
    let line = message.replace(['\n', '\r'], " ");
    let _ = writeln!(std::io::stderr().lock(), "error: {line}");
}

/// Writes `text` to stdout. A closed pipe (`swarmslam list | head -1`) is not an error.
fn print_out(text: &str) -> Result<(), CliError> {
    let mut out = std::io::stdout().lock();
    match out.write_all(text.as_bytes()).and_then(|()| out.flush()) {
        Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => Err(CliError::Stdout(e)),
        _ => Ok(()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use clap::CommandFactory;

    #[test]
    fn the_command_line_is_well_formed() {
        Cli::command().debug_assert();
    }

    #[test]
    fn run_arguments_parse() {
        let cli = Cli::try_parse_from([
            "swarmslam",
            "run",
            "x.toml",
            "--trials",
            "3",
            "--seed",
            "9",
            "--out",
            "o",
            "--quiet",
            "--threads",
            "2",
            "--max-time",
            "5.5",
        ])
        .unwrap();
        let Some(Command::Run(a)) = cli.command else {
            panic!("not a run command");
        };
        assert_eq!(a.scenario, PathBuf::from("x.toml"));
        assert_eq!(
            (a.trials.trials, a.trials.seed, a.threads),
            (Some(3), Some(9), Some(2))
        );
        assert_eq!(
            (a.out, a.quiet, a.trials.max_time),
            (Some(PathBuf::from("o")), true, Some(5.5))
        );
        assert!(Cli::try_parse_from(["swarmslam", "run", "x.toml", "--trials", "-1"]).is_err());
        assert!(
            Cli::try_parse_from(["swarmslam"])
                .unwrap()
                .command
                .is_none()
        );
    }
}
