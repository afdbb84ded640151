//! P3 (docs/protocols.md#p3, docs/estimators.md#mcl, docs/estimators.md#dpso_tracker,
//! docs/estimators.md#amcl): the dynamic PSO tracker (`dpso_tracker`) against Monte Carlo
//! localisation (`mcl`) and `amcl`, on recorded rounds of `district_kidnap.toml` in P3's protocol:
//! training and test rounds, localisation restarted at every 10th test scan, S vs S, C vs C and
//! S vs C pairings, P3's φ0 sweep, recovery ablation and kidnap.

mod experiment;
mod methods;
mod tables;

use super::ReproduceError;
use super::protocol::Protocol;
use super::report_model::PaperReport;
use experiment::{Batch, Condition, Rounds, run_batches};
use methods::{PHI0_SWEEP, pso80_id};
use swarmslam_envs::scenario::ScenarioFile;
use swarmslam_sim::config::{EventConfig, WeatherCondition, WorldConfig};

/// Rounds per condition (P3: three sunny and three cloudy rounds).
pub const ROUNDS: u32 = 3;
/// Localisation restarts at every `START_STRIDE`-th scan of the test round (D23; P3: every scan).
pub const START_STRIDE: usize = 10;
/// Condition C's lidar noise σ_0 (m) and dropout probability (docs/protocols.md#p3).
pub const CONDITION_B_LIDAR: (f64, f64) = (0.06, 0.05);

/// The batch of P3's parameter experiments (Tables 1–3): one exemplary pair, trained on sunny
/// round 1 and tested on cloudy round 1.
const EXEMPLARY: &str = "exemplary S vs C";
/// The kidnapped runs, on the exemplary pair.
const KIDNAP: &str = "kidnap";
/// The pairings of P3 Table 4.
const PAIRINGS: [(&str, Condition, Condition); 3] = [
    ("S vs S", Condition::S, Condition::S),
    ("C vs C", Condition::C, Condition::C),
    ("S vs C", Condition::S, Condition::C),
];
/// The PSO trackers of P3's swarm-size experiment (Table 1's N and Table 2's rows).
const SWARM_SIZE_IDS: [&str; 4] = ["pso30", "pso60", "pso80", "pso100"];
/// The particle filters beside the PSO trackers on the exemplary pair (Table 2's other rows).
const BASELINE_IDS: [&str; 7] = [
    "pf100",
    "pf300",
    "pf100_randomwalk",
    "amcl",
    "amcl_500k",
    "amcl_local",
    "amcl_guided",
];
/// The methods of P3 Table 4, and `amcl_local`.
const TABLE4_IDS: [&str; 5] = ["pf100", "pf300", "pso80_phi0.005", "pso80", "amcl_local"];
/// The methods of the kidnap runs.
const KIDNAP_IDS: [&str; 7] = [
    "pso80",
    "pso80_norecovery",
    "pso80_phi0.005",
    "pf100",
    "pf300",
    "amcl_local",
    "amcl_guided",
];

fn no_events(f: &mut ScenarioFile) {
    f.events
        .retain(|e| !matches!(e, EventConfig::Kidnap { .. }));
}

fn cloudy(f: &mut ScenarioFile) {
    no_events(f);
    if let WorldConfig::BuildingLoop(w) = &mut f.world {
        w.condition = WeatherCondition::Cloudy;
    }
    if let Some(l) = &mut f.sensors.lidar {
        l.sigma0 = Some(CONDITION_B_LIDAR.0);
        l.p_drop = Some(CONDITION_B_LIDAR.1);
    }
}

/// Runs the P3 protocol.
pub(crate) fn run(p: &Protocol<'_>) -> Result<PaperReport, ReproduceError> {
    let shipped = p.load("district_kidnap.toml")?;
    let sunny = p.edited(&shipped, no_events)?;
    let overcast = p.edited(&shipped, cloudy)?;
    let methods = methods::all(&shipped)?;
    // Two rounds at least: a pair needs a training and a different test round.
    let n = p.trials(ROUNDS).max(2);
    let stride = p.start_stride(START_STRIDE);
    let rounds = Rounds::record(p, &sunny, &overcast, n, &methods)?;

    let mut exemplary_ids: Vec<String> = SWARM_SIZE_IDS.iter().map(|s| (*s).to_owned()).collect();
    exemplary_ids.extend(PHI0_SWEEP.iter().map(|&v| pso80_id(v, true)));
    exemplary_ids.extend([pso80_id(1.0, false), pso80_id(0.005, false)]);
    exemplary_ids.extend(BASELINE_IDS.iter().map(|s| (*s).to_owned()));
    let exemplary = experiment::Pair {
        train: (Condition::S, 0),
        test: (Condition::C, 0),
    };
    let mut batches = vec![Batch {
        label: EXEMPLARY,
        pairs: vec![exemplary],
        methods: exemplary_ids.iter().map(String::as_str).collect(),
        kidnap: false,
    }];
    for (label, train, test) in PAIRINGS {
        batches.push(Batch {
            label,
            pairs: rounds.pairs(train, test),
            methods: TABLE4_IDS.to_vec(),
            kidnap: false,
        });
    }
    batches.push(Batch {
        label: KIDNAP,
        pairs: vec![exemplary],
        methods: KIDNAP_IDS.to_vec(),
        kidnap: true,
    });
    let results = run_batches(p, &rounds, &methods, &batches, stride)?;

    let k = rounds.scans(Condition::C, 0);
    let starts = k.div_ceil(stride);
    let protocol = format!(
        "`district_kidnap.toml` (a 253 m loop round a building, 360-beam lidar at 1 Hz, Pioneer \
         3-DX at 0.6 m/s), recorded as {n} rounds per condition{reduced}: sunny (S, our condition \
         A, as shipped) and cloudy (C: `world.condition = \"cloudy\"`, lidar σ_0 = {} m, p_drop \
         = {}), each with its own noise seed and without the scripted kidnap. As in P3 §5, one \
         run pairs a training round, whose scans at their true poses form the reference \
         database, with a different test round, and localises on the test round once round the \
         loop from a fresh estimator (global initialisation for the PSO trackers, `mcl` and \
         `amcl`; `amcl_local` and `amcl_guided` are told the start pose); this is repeated from every {stride}th \
         scan of the test round ({starts} starts of k = {k} scans{stride_note}; P3 starts at \
         every scan). The error of a run is its mean position error over the k scans; a \
         method's error is the mean over runs and its error variance the variance over runs. \
         P3's parameter experiments (Tables 1–3) use one exemplary pair (train S round 1, test \
         C round 1); Table 4 loops over all ordered pairs: S vs S and C vs C ({} pairs each) and \
         S vs C ({} pairs). The kidnap (P3 §6.1) jumps the test index by k/2 after k/2 scans, \
         on the exemplary pair. The replays are recorded frames, so every method sees exactly \
         the same data. `amcl` localises on the world's floor plan, not on the training round, \
         so its runs depend on the test round only.",
        CONDITION_B_LIDAR.0,
        CONDITION_B_LIDAR.1,
        n * (n - 1),
        n * n,
        reduced = p.reduction_note(),
        stride_note = if stride == START_STRIDE {
            ""
        } else {
            ", stride set by --start-stride"
        },
    );
    let sections = vec![
        tables::comparison(&results, EXEMPLARY, &methods),
        tables::table4(&results),
        tables::sweeps(&results, EXEMPLARY),
        tables::kidnap(&results, KIDNAP, k),
        tables::not_reproduced(),
    ];
    Ok(PaperReport {
        paper: p.paper,
        protocol,
        sections,
        runs: Vec::new(),
        extra: serde_json::json!({ "replays": results.to_json(), "start_stride": stride, "rounds_per_condition": n }),
        figures: Vec::new(),
        data_files: Vec::new(),
        wall_s: 0.0,
    })
}
