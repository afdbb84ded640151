//! `swarmslam optimize`: the P4 benchmark comparison (docs/estimators.md#benchmark-functions, docs/protocols.md#p4) — several
//! optimisers on one benchmark function, many seeded runs, printed as a table (or JSON).
//!
//! ```text
//! swarmslam optimize --function sphere --algorithms pso,fa --population 100 --iterations 500 --runs 30 --seed 1
//! swarmslam optimize --function rastrigin --runs 500 --out runs/rastrigin
//! ```
//!
//! With `--out DIR` the comparison keeps each finished run on disk as it ends ([`store`]), and
//! `summary.json` holds the rows. SIGINT or SIGTERM stops it: the run in flight is dropped, the
//! finished ones are kept (`summary.json` says `"complete": false`), and `--resume` continues.

mod store;

use super::interrupt::Interrupts;
use super::resume::CommandLine;
use super::{CliError, print_out};
use std::path::PathBuf;
use store::{OptimizeDir, OptimizeIdentity};
use swarmslam_envs::output::Existing;
use swarmslam_estimators::optim::{
    ALGORITHMS, Benchmark, CompareSettings, Comparison, OptimiserConfig, RunControl, RunOutcome,
    check_comparison, compare_runs, render_table,
};

/// Arguments of `swarmslam optimize`.
#[derive(Clone, Debug, PartialEq, Eq, clap::Args)]
pub struct OptimizeArgs {
    /// Benchmark function: sphere, matyas, matyas_p4, schaffer_n2, michalewicz,
    /// michalewicz_standard, rastrigin, ackley, rosenbrock.
    #[arg(long)]
    pub function: String,
    /// Comma-separated optimisers (pso, woa, scso, iscso, fa), default parameters of the papers.
    #[arg(long, value_delimiter = ',', default_value = "pso,fa")]
    pub algorithms: Vec<String>,
    /// Agents per run.
    #[arg(long, default_value_t = 100)]
    pub population: usize,
    /// Iterations per run.
    #[arg(long, default_value_t = 500)]
    pub iterations: usize,
    /// Independent runs per optimiser (run r uses seed + r).
    #[arg(long, default_value_t = 30)]
    pub runs: usize,
    /// Base seed.
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// Dimension of the function (P4 uses 2; Matyas and Schaffer N.2 exist only in 2-D).
    #[arg(long, default_value_t = 2)]
    pub dim: usize,
    /// Print the rows as JSON instead of a table.
    #[arg(long)]
    pub json: bool,
    /// Also keep the comparison in DIR: each finished run's outcome (`records/`, stored as it
    /// ends), `summary.json` (the settings and the rows) and `optimize.json` (which comparison
    /// it is). A folder holding another comparison's outputs is refused unless `--force` or
    /// `--resume` is given (the same comparison again rewrites its own); a folder another
    /// command is writing into is refused always.
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Replace the outputs of an earlier comparison in `--out` (`summary.json`, `records/`,
    /// `optimize.json`; other files stay).
    #[arg(long, requires = "out", conflicts_with = "resume")]
    pub force: bool,
    /// Continue the interrupted comparison in `--out`: the runs whose outcomes it holds are not
    /// run again, and the rows equal an uninterrupted comparison's (timings aside). Needs the
    /// same function, dimension, algorithms, population, iterations, runs and seed.
    #[arg(long, requires = "out")]
    pub resume: bool,
}

/// Runs the comparison (keeping each finished run in `--out`, if given) and prints it.
/// Interrupted, writes the finished runs' rows and returns [`CliError::Interrupted`].
///
/// # Errors
/// [`CliError::Optimize`] with the message of the
/// [`swarmslam_estimators::optim::OptimError`] (unknown names, zero runs or agents, …; it lists
/// the valid choices), [`CliError::Output`] for the output folder, or a failure to write stdout.
pub fn run(args: &OptimizeArgs) -> Result<(), CliError> {
    let plan = Plan::of(args).map_err(CliError::Optimize)?;
    let identity = plan.identity(args);
    let existing = Existing::from_flags(args.force, args.resume);
    let (store, finished) = match &args.out {
        Some(out) => {
            let (store, finished) = OptimizeDir::open(out, &identity, existing)?;
            (Some(store), finished)
        }
        None => (None, Vec::new()),
    };
    let interrupts = Interrupts::install()?;
    let cancel = interrupts.flag();
    let keep = |outcome: &RunOutcome| match &store {
        Some(store) => store.store(outcome).map_err(|e| e.to_string()),
        None => Ok(()),
    };
    let control = RunControl {
        finished,
        on_run: Some(&keep),
        cancel: Some(&cancel),
    };
    let comparison = plan.run(control).map_err(CliError::Optimize)?;
    if let Some(store) = &store {
        store.write_summary(&identity, &comparison)?;
    }
    if !comparison.complete {
        return Err(interrupted(
            args,
            &plan,
            &comparison,
            store.as_ref(),
            interrupts.received(),
        ));
    }
    let mut text = if args.json {
        let mut s = serde_json::to_string_pretty(&comparison.rows)
            .map_err(|e| CliError::Optimize(e.to_string()))?;
        s.push('\n');
        s
    } else {
        render_table(&comparison.rows)
    };
    if let (Some(store), false) = (&store, args.json) {
        text.push_str(&format!(
            "wrote {}\n",
            store.path().join(store::SUMMARY_JSON).display()
        ));
    }
    // A closed pipe (`swarmslam optimize … | head -3`) is not an error.
    print_out(&text)
}

/// [`CliError::Interrupted`] for a comparison stopped by `signal` (name, exit status) with the
/// runs of `comparison` finished, saying where they are kept and how to resume.
fn interrupted(
    args: &OptimizeArgs,
    plan: &Plan,
    comparison: &Comparison,
    store: Option<&OptimizeDir>,
    signal: Option<(&str, u8)>,
) -> CliError {
    let (signal, code) = signal.unwrap_or(("a signal", 130));
    let done: usize = comparison.rows.iter().map(|r| r.runs).sum();
    let planned = plan.settings.runs * plan.configs.len();
    let kept = match store {
        Some(store) => {
            let resume = CommandLine::new("optimize")
                .option("--function", Some(&args.function))
                .option("--dim", Some(args.dim))
                .option("--algorithms", Some(plan.labels().join(",")))
                .option("--population", Some(args.population))
                .option("--iterations", Some(args.iterations))
                .option("--runs", Some(args.runs))
                .option("--seed", Some(args.seed))
                .switch("--json", args.json)
                .resume_into(store.path());
            format!(
                "they are kept in {} (summary.json says \"complete\": false); resume with: {resume}",
                store.path().display()
            )
        }
        None => "nothing was kept (without --out); give --out DIR to keep finished runs and \
                 resume them"
            .to_owned(),
    };
    CliError::Interrupted {
        code,
        message: format!("interrupted by {signal} after {done} of {planned} runs; {kept}"),
    }
}

/// A checked comparison: the benchmark, the optimisers by label and the settings.
struct Plan {
    benchmark: Benchmark,
    configs: Vec<(String, OptimiserConfig)>,
    settings: CompareSettings,
}

impl Plan {
    /// The comparison `args` ask for, checked before anything is written or run.
    fn of(args: &OptimizeArgs) -> Result<Self, String> {
        let benchmark = Benchmark::by_name(&args.function, args.dim).map_err(|e| e.to_string())?;
        let algorithms: Vec<&str> = args
            .algorithms
            .iter()
            .map(|a| a.trim())
            .filter(|a| !a.is_empty())
            .collect();
        if algorithms.is_empty() {
            return Err(format!(
                "--algorithms: name at least one of {}",
                ALGORITHMS.join(", ")
            ));
        }
        let configs = algorithms
            .iter()
            .map(|&name| Ok((name.to_owned(), OptimiserConfig::by_name(name)?)))
            .collect::<Result<Vec<_>, _>>()
            .map_err(|e: swarmslam_estimators::optim::OptimError| e.to_string())?;
        let plan = Self {
            benchmark,
            configs,
            settings: CompareSettings {
                population: args.population,
                iterations: args.iterations,
                runs: args.runs,
                seed: args.seed,
            },
        };
        check_comparison(&plan.benchmark, &plan.labelled(), &plan.settings)
            .map_err(|e| e.to_string())?;
        Ok(plan)
    }

    /// The optimisers' labels, in row order.
    fn labels(&self) -> Vec<&str> {
        self.configs.iter().map(|(l, _)| l.as_str()).collect()
    }

    /// The optimisers as [`compare_runs`] takes them.
    fn labelled(&self) -> Vec<(&str, OptimiserConfig)> {
        self.configs
            .iter()
            .map(|(l, c)| (l.as_str(), c.clone()))
            .collect()
    }

    /// The identity of the comparison (`optimize.json`).
    fn identity(&self, args: &OptimizeArgs) -> OptimizeIdentity {
        OptimizeIdentity {
            function: args.function.clone(),
            dim: args.dim,
            algorithms: self.labels().into_iter().map(str::to_owned).collect(),
            population: self.settings.population,
            iterations: self.settings.iterations,
            runs: self.settings.runs,
            seed: self.settings.seed,
        }
    }

    /// Runs the comparison under `control`.
    fn run(&self, control: RunControl<'_>) -> Result<Comparison, String> {
        compare_runs(&self.benchmark, &self.labelled(), self.settings, control)
            .map_err(|e| e.to_string())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use clap::Parser;
    use swarmslam_estimators::optim::ComparisonRow;

    #[derive(Debug, Parser)]
    struct Wrapper {
        #[command(flatten)]
        args: OptimizeArgs,
    }

    fn parse(argv: &[&str]) -> Result<OptimizeArgs, clap::Error> {
        Wrapper::try_parse_from(std::iter::once("optimize").chain(argv.iter().copied()))
            .map(|w| w.args)
    }

    #[test]
    fn arguments_parse_with_p4_defaults() {
        let a = parse(&["--function", "sphere"]).unwrap();
        assert_eq!(a.algorithms, vec!["pso", "fa"]);
        assert_eq!(
            (a.population, a.iterations, a.runs, a.seed, a.dim),
            (100, 500, 30, 0, 2)
        );
        let a = parse(&[
            "--function",
            "rastrigin",
            "--algorithms",
            "pso,woa,iscso",
            "--population",
            "20",
            "--iterations",
            "10",
            "--runs",
            "3",
            "--seed",
            "7",
            "--json",
        ])
        .unwrap();
        assert_eq!(a.algorithms, vec!["pso", "woa", "iscso"]);
        assert!(a.json);
        assert!(parse(&[]).is_err());
        assert!(parse(&["--function", "sphere", "--runs", "-1"]).is_err());
        // Resuming or replacing needs a folder, and not both at once.
        assert!(parse(&["--function", "sphere", "--resume"]).is_err());
        assert!(parse(&["--function", "sphere", "--out", "o", "--force", "--resume"]).is_err());
        let a = parse(&["--function", "sphere", "--out", "o", "--resume"]).unwrap();
        assert_eq!(
            (a.out, a.resume, a.force),
            (Some(PathBuf::from("o")), true, false)
        );
    }

    /// The rows of the comparison `args` ask for.
    fn comparison(args: &OptimizeArgs) -> Result<Vec<ComparisonRow>, String> {
        Ok(Plan::of(args)?.run(RunControl::default())?.rows)
    }

    #[test]
    fn comparison_reports_every_algorithm_and_clean_errors() {
        let mut a = parse(&["--function", "sphere", "--algorithms", "pso, fa"]).unwrap();
        (a.population, a.iterations, a.runs) = (10, 20, 2);
        let rows = comparison(&a).unwrap();
        assert_eq!(rows.len(), 2);
        assert_eq!(
            (rows[0].algorithm.as_str(), rows[1].algorithm.as_str()),
            ("pso", "fa")
        );
        a.function = "sphere9".into();
        let e = comparison(&a).unwrap_err();
        assert!(e.contains("rastrigin") && !e.contains('\n'), "{e}");
        a.function = "sphere".into();
        a.algorithms = vec!["pso".into(), "ga".into()];
        assert!(comparison(&a).unwrap_err().contains("iscso"));
        a.algorithms = vec![String::new()];
        assert!(comparison(&a).is_err());
        a.algorithms = vec!["pso".into()];
        a.runs = 0;
        assert!(comparison(&a).is_err());
        a.runs = 1;
        a.function = "matyas".into();
        a.dim = 3;
        assert!(comparison(&a).is_err());
    }
}
