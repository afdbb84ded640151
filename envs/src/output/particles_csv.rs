//! `<id>_particles.csv`: the particle count of an adaptive particle filter (`amcl`'s
//! KLD-sampling) at each evaluation step of one trial.

use std::fmt::Write;

/// The CSV header line.
pub const PARTICLES_CSV_HEADER: &str = "t,particles\n";

/// One row per evaluation step: its time (nine decimals) and the particle count held after it.
pub fn particles_csv(eval_t: &[f64], counts: &[u32]) -> String {
    let mut s = String::from(PARTICLES_CSV_HEADER);
    for (t, n) in eval_t.iter().zip(counts) {
        // Writing to a String cannot fail.
        let _ = writeln!(s, "{t:.9},{n}");
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_row_per_evaluation_step() {
        let csv = particles_csv(&[0.1, 0.2], &[5000, 812]);
        assert_eq!(csv, "t,particles\n0.100000000,5000\n0.200000000,812\n");
    }
}
