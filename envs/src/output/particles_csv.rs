//! `<id>_particles.csv`: a particle filter's health at each evaluation step of one trial
//! (docs/estimators.md#particle-set-health).

use crate::runner::ParticleHealth;
use std::fmt::Write;

/// The CSV header line.
pub const PARTICLES_CSV_HEADER: &str =
    "t,particles,neff,distinct_poses,lineages,resamplings,injected,on_box_face\n";

/// One row per evaluation step: its time (nine decimals), the particle count, `N_eff` (six
/// decimals), the distinct poses, the surviving lineages, the resamplings since the previous row,
/// the poses injected by the last resampling and the particles on a face of the swarm step's
/// search box; a value an estimator does not report is empty.
pub fn particles_csv(eval_t: &[f64], health: &[ParticleHealth]) -> String {
    let mut s = String::from(PARTICLES_CSV_HEADER);
    let opt = |v: Option<u32>| v.map(|v| v.to_string()).unwrap_or_default();
    for (t, h) in eval_t.iter().zip(health) {
        let neff = h.neff.map(|v| format!("{v:.6}")).unwrap_or_default();
        // Writing to a String cannot fail.
        let _ = writeln!(
            s,
            "{t:.9},{},{neff},{},{},{},{},{}",
            opt(h.particles),
            h.distinct,
            opt(h.lineages),
            h.resamplings,
            opt(h.injected),
            opt(h.on_box_face)
        );
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_row_per_evaluation_step_with_empty_fields_for_what_is_not_reported() {
        let a = ParticleHealth {
            particles: Some(5000),
            neff: Some(812.25),
            distinct: 4000,
            lineages: Some(37),
            resamplings: 1,
            injected: Some(3),
            on_box_face: None,
        };
        let b = ParticleHealth {
            distinct: 100,
            on_box_face: Some(97),
            ..ParticleHealth::default()
        };
        let csv = particles_csv(&[0.1, 0.2], &[a, b]);
        assert_eq!(
            csv,
            "t,particles,neff,distinct_poses,lineages,resamplings,injected,on_box_face\n\
             0.100000000,5000,812.250000,4000,37,1,3,\n\
             0.200000000,,,100,,0,,97\n"
        );
    }
}
