//! The estimators of P3's protocol: the dynamic PSO tracker at P3's swarm sizes and φ0 values,
//! with and without recovery, P3's particle filter, and `amcl` as the baseline a localisation
//! reviewer expects.

use crate::ReproduceError;
use crate::protocol::estimator;
use swarmslam_envs::scenario::Scenario;
use swarmslam_estimators::EstimatorConfig;

/// P3 Table 1's φ0 values (with recovery, N = 80, S vs C).
pub const PHI0_SWEEP: [f64; 8] = [0.005, 0.02, 0.08, 0.32, 0.64, 0.96, 1.28, 1.60];
/// P3 Table 1's average error (m) and error variance per φ0 of [`PHI0_SWEEP`].
pub const TABLE1: [(f64, f64); 8] = [
    (2.64, 0.26),
    (2.67, 0.46),
    (2.61, 0.28),
    (2.50, 0.25),
    (2.43, 0.17),
    (2.41, 0.09),
    (2.44, 0.07),
    (2.59, 0.09),
];

/// `amcl` as run here: ROS's defaults, odometry alphas 0.02 (the value that fits this scenario's
/// odometry noise, docs/estimators.md#amcl) and augmented MCL's recovery on.
const AMCL: &str = "kind = \"amcl\"\nodom_alpha1 = 0.02\nodom_alpha2 = 0.02\nodom_alpha3 = 0.02\n\
                    odom_alpha4 = 0.02\nrecovery_alpha_slow = 0.001\nrecovery_alpha_fast = 0.1";

/// `max_particles` of `amcl_500k`, the global start sized to the building loop (what
/// `scenarios/amcl_building_loop_global.toml` uses; docs/estimators.md#amcl).
const GLOBAL_PARTICLES: usize = 500_000;

/// Free-space candidates per injected pose of `amcl_guided` (`recovery_candidates`): each
/// injected pose is the best of this many on the current scan (docs/estimators.md#amcl).
const GUIDED_CANDIDATES: usize = 100;

/// One estimator of the protocol.
pub struct Method {
    /// Estimator id (the report's row name).
    pub id: String,
    /// What P3 calls it, or what it is for (the report's second column).
    pub paper: String,
    /// The entry, merged over the shipped scenario's entry of its kind.
    pub config: EstimatorConfig,
}

/// The id of the PSO-80 tracker with `phi0` (φ0 = 1 is plain `pso80`).
pub fn pso80_id(phi0: f64, recovery: bool) -> String {
    let base = if phi0 == 1.0 {
        "pso80".to_owned()
    } else {
        format!("pso80_phi{phi0}")
    };
    if recovery {
        base
    } else {
        format!("{base}_norecovery")
    }
}

/// Every estimator the protocol runs, in report order.
///
/// # Errors
/// [`ReproduceError::Estimator`] if an entry does not merge into a valid one.
pub fn all(s: &Scenario) -> Result<Vec<Method>, ReproduceError> {
    // (id, paper name, the entry)
    let mut out: Vec<(String, String, String)> = Vec::new();
    for n in [30, 60, 80, 100] {
        out.push((
            format!("pso{n}"),
            if n == 80 {
                "PSO-80, φ0 = 1".to_owned()
            } else {
                format!("PSO-{n}")
            },
            format!("kind = \"dpso_tracker\"\nn_individuals = {n}\nphi0 = 1.0"),
        ));
    }
    for phi0 in PHI0_SWEEP {
        out.push((
            pso80_id(phi0, true),
            format!("PSO-80, φ0 = {phi0}"),
            format!("kind = \"dpso_tracker\"\nn_individuals = 80\nphi0 = {phi0:?}"),
        ));
    }
    for phi0 in [1.0, 0.005] {
        out.push((
            pso80_id(phi0, false),
            format!("PSO-80, φ0 = {phi0}, recovery off"),
            format!(
                "kind = \"dpso_tracker\"\nn_individuals = 80\nphi0 = {phi0:?}\nrecovery = false"
            ),
        ));
    }
    for (id, paper, snippet) in [
        (
            "pf100",
            "PF-100",
            "kind = \"mcl\"\nn_particles = 100\nmotion = \"odometry\"",
        ),
        (
            "pf300",
            "PF-300",
            "kind = \"mcl\"\nn_particles = 300\nmotion = \"odometry\"",
        ),
        (
            "pf100_randomwalk",
            "PF-100 without odometry",
            "kind = \"mcl\"\nn_particles = 100\nmotion = \"random_walk\"",
        ),
    ] {
        out.push((id.to_owned(), paper.to_owned(), snippet.to_owned()));
    }
    out.push((
        "amcl".to_owned(),
        "amcl, global start (not in P3)".to_owned(),
        format!("{AMCL}\ninit = \"global\""),
    ));
    out.push((
        "amcl_500k".to_owned(),
        "amcl, global start, 500 000 particles (not in P3)".to_owned(),
        format!("{AMCL}\ninit = \"global\"\nmax_particles = {GLOBAL_PARTICLES}"),
    ));
    out.push((
        "amcl_local".to_owned(),
        "amcl, told the start pose (not in P3)".to_owned(),
        format!("{AMCL}\ninit = \"local\""),
    ));
    out.push((
        "amcl_guided".to_owned(),
        "amcl_local with sensor-guided injection (not in P3)".to_owned(),
        format!("{AMCL}\ninit = \"local\"\nrecovery_candidates = {GUIDED_CANDIDATES}"),
    ));
    out.into_iter()
        .map(|(id, paper, snippet)| {
            Ok(Method {
                config: estimator(s, &id, &snippet)?,
                id,
                paper,
            })
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ids_name_phi0_and_recovery() {
        assert_eq!(pso80_id(1.0, true), "pso80");
        assert_eq!(pso80_id(0.005, true), "pso80_phi0.005");
        assert_eq!(pso80_id(1.0, false), "pso80_norecovery");
        assert_eq!(pso80_id(1.6, false), "pso80_phi1.6_norecovery");
    }

    #[test]
    fn every_method_builds_from_the_shipped_scenario_with_a_unique_id() {
        let path = concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../scenarios/district_kidnap.toml"
        );
        let s = Scenario::load(path).unwrap();
        let methods = all(&s).unwrap();
        assert_eq!(methods.len(), 4 + PHI0_SWEEP.len() + 2 + 3 + 4);
        let mut ids: Vec<&str> = methods.iter().map(|m| m.id.as_str()).collect();
        ids.sort_unstable();
        ids.dedup();
        assert_eq!(ids.len(), methods.len(), "ids are unique");
        for m in &methods {
            assert_eq!(m.config.id(), m.id);
        }
    }
}
