//! [`Paper`]: the five source papers of docs/protocols.md#the-five-papers and the command-line names of them.

use super::ReproduceError;
use std::fmt;

/// One of the five source papers whose protocol `swarmslam reproduce` runs, or the consistency
/// study beside them.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Paper {
    /// P0: PSO-FastSLAM against "PF SLAM" and FastSLAM in Bailey's simulator (docs/estimators.md#pso_fastslam, docs/protocols.md#p0).
    P0,
    /// P1: ISCSO-FastSLAM against FastSLAM, WOA- and SCSO-FastSLAM, circular and non-circular
    /// routes (docs/estimators.md#woa_fastslam-scso_fastslam-iscso_fastslam, docs/protocols.md#p1).
    P1,
    /// P2: simple feature-based FastSLAM on laser-extracted landmarks (docs/estimators.md#simple_fastslam, docs/protocols.md#p2).
    P2,
    /// P3: dynamic PSO location tracker against Monte Carlo localisation, with a kidnap
    /// (docs/estimators.md#mcl, docs/estimators.md#dpso_tracker, docs/protocols.md#p3).
    P3,
    /// P4: firefly algorithm against PSO on benchmarks and in grid scan-matching SLAM
    /// (docs/protocols.md#p4).
    P4,
    /// The consistency study after Bailey, Nieto and Nebot (ICRA 2006): FastSLAM 1.0/2.0 at three
    /// particle numbers and EKF-SLAM on Bailey's map (docs/protocols.md#consistency).
    Consistency,
}

impl Paper {
    /// All of them, in order.
    pub const ALL: [Paper; 6] = [
        Paper::P0,
        Paper::P1,
        Paper::P2,
        Paper::P3,
        Paper::P4,
        Paper::Consistency,
    ];

    /// The command-line name: `p0` … `p4`, `consistency`.
    pub fn name(self) -> &'static str {
        match self {
            Paper::P0 => "p0",
            Paper::P1 => "p1",
            Paper::P2 => "p2",
            Paper::P3 => "p3",
            Paper::P4 => "p4",
            Paper::Consistency => "consistency",
        }
    }

    /// Index 0…5.
    pub fn index(self) -> usize {
        self as usize
    }

    /// A one-line title of the paper as docs/protocols.md#the-five-papers identifies it.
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
            Paper::Consistency => {
                "Consistency of FastSLAM and EKF-SLAM on Bailey's map (after Bailey, Nieto and Nebot, ICRA 2006)"
            }
        }
    }

    /// Parses `p0` … `p4`, `consistency` (case-insensitive) or `all` into the list to run.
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
        match self {
            Paper::Consistency => f.write_str("Consistency study"),
            _ => f.write_str(&self.name().to_ascii_uppercase()),
        }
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
