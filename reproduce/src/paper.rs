//! [`Paper`]: the five source papers of ALGORITHMS.md §0.1 and the command-line names of them.

use super::ReproduceError;
use std::fmt;

/// One of the five source papers whose protocol `swarmslam reproduce` runs.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Paper {
    /// P0: PSO-FastSLAM against "PF SLAM" and FastSLAM in Bailey's simulator (§2.8, §3.1).
    P0,
    /// P1: ISCSO-FastSLAM against FastSLAM, WOA- and SCSO-FastSLAM, circular and non-circular
    /// routes (§2.9, §3.2).
    P1,
    /// P2: simple feature-based FastSLAM on laser-extracted landmarks (§2.10, §3.3).
    P2,
    /// P3: dynamic PSO location tracker against Monte Carlo localisation, with a kidnap
    /// (§2.11, §2.12, §3.4).
    P3,
    /// P4: firefly algorithm against PSO on benchmarks and in grid scan-matching SLAM
    /// (§2.13–§2.15, §3.5).
    P4,
}

impl Paper {
    /// All five, in order.
    pub const ALL: [Paper; 5] = [Paper::P0, Paper::P1, Paper::P2, Paper::P3, Paper::P4];

    /// The command-line name: `p0` … `p4`.
    pub fn name(self) -> &'static str {
        match self {
            Paper::P0 => "p0",
            Paper::P1 => "p1",
            Paper::P2 => "p2",
            Paper::P3 => "p3",
            Paper::P4 => "p4",
        }
    }

    /// Index 0…4.
    pub fn index(self) -> usize {
        self as usize
    }

    /// A one-line title of the paper as ALGORITHMS.md §0.1 identifies it.
    pub fn title(self) -> &'static str {
        match self {
            Paper::P0 => "PSO-FastSLAM vs PF SLAM vs FastSLAM in Bailey's simulator",
            Paper::P1 => {
                "Improved sand cat swarm optimised SLAM (ISCSO-FastSLAM), pipeline quadruped"
            }
            Paper::P2 => "A simple implementation of feature-based FastSLAM",
            Paper::P3 => {
                "A dynamic swarm for visual location tracking (dynamic PSO vs particle filter)"
            }
            Paper::P4 => "Firefly algorithm vs particle swarm optimisation for SLAM problems",
        }
    }

    /// Parses `p0` … `p4` (case-insensitive) or `all` into the list of papers to run.
    ///
    /// # Errors
    /// [`ReproduceError::UnknownPaper`] for anything else.
    pub fn parse_selection(text: &str) -> Result<Vec<Paper>, ReproduceError> {
        let t = text.trim().to_ascii_lowercase();
        if t == "all" {
            return Ok(Self::ALL.to_vec());
        }
        Self::ALL
            .iter()
            .find(|p| p.name() == t)
            .map(|p| vec![*p])
            .ok_or_else(|| ReproduceError::UnknownPaper(text.to_owned()))
    }
}

impl fmt::Display for Paper {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.name().to_ascii_uppercase())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn selections_parse_and_unknown_names_fail() {
        assert_eq!(Paper::parse_selection("all").unwrap(), Paper::ALL.to_vec());
        assert_eq!(Paper::parse_selection(" P3 ").unwrap(), vec![Paper::P3]);
        assert!(matches!(
            Paper::parse_selection("p5"),
            Err(ReproduceError::UnknownPaper(s)) if s == "p5"
        ));
        assert_eq!(Paper::P4.to_string(), "P4");
        assert_eq!(Paper::P2.index(), 2);
    }
}
