//! `swarmslam optimize`: the P4 benchmark comparison (docs/estimators.md#benchmark-functions, docs/protocols.md#p4) — several
//! optimisers on one benchmark function, many seeded runs, printed as a table (or JSON).
//!
//! ```text
//! swarmslam optimize --function sphere --algorithms pso,fa --population 100 --iterations 500 --runs 30 --seed 1
//! ```

use std::io::Write;
use swarmslam_estimators::optim::{ALGORITHMS, Benchmark, ComparisonRow, compare_on, render_table};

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
}

/// Runs the comparison and prints it. Errors (unknown names, zero runs or agents, …) are
/// returned as one-line messages that list the valid choices.
///
/// # Errors
/// The message of the [`swarmslam_estimators::optim::OptimError`], or a failure to write stdout.
pub fn run(args: OptimizeArgs) -> Result<(), String> {
    let rows = comparison(&args)?;
    let text = if args.json {
        let mut s = serde_json::to_string_pretty(&rows).map_err(|e| e.to_string())?;
        s.push('\n');
        s
    } else {
        render_table(&rows)
    };
    let mut out = std::io::stdout().lock();
    match out.write_all(text.as_bytes()).and_then(|()| out.flush()) {
        // A closed pipe (`swarmslam optimize … | head -3`) is not an error.
        Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => {
            Err(format!("cannot write to standard output: {e}"))
        }
        _ => Ok(()),
    }
}

/// The rows `run` prints.
fn comparison(args: &OptimizeArgs) -> Result<Vec<ComparisonRow>, String> {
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
    compare_on(
        &benchmark,
        &algorithms,
        args.population,
        args.iterations,
        args.runs,
        args.seed,
    )
    .map_err(|e| e.to_string())
}

#[cfg(test)]
mod tests {
    use super::*;
    use clap::Parser;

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
