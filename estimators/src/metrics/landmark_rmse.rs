//! Landmark association without ids for the landmark RMSE and map counts (docs/estimators.md#metrics, D12): the
//! Hungarian assignment on the Euclidean distance matrix, with gate `d_gate`.

use super::hungarian::hungarian;
use super::{LandmarkAssociation, MapScore, SeenLandmark, score_map};
use swarmslam_core::{LandmarkEstimate, Real};

/// Unknown-id association: the minimum-total-distance assignment between the seen true landmarks
/// and the estimates, keeping only pairs at most `d_gate` metres apart.
///
/// Decision: pairs farther than the gate enter the assignment with the constant cost
/// `d_gate · (min(n, m) + 1)`, larger than any sum of in-gate distances, so the solver first
/// maximises the number of in-gate pairs and then minimises their total distance; the out-of-gate
/// pairs are then dropped (counted as missed and spurious). Assigning on raw distances and
/// dropping afterwards can let one far-off estimate displace a good match.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AssociateHungarian {
    /// Gate, metres (3 m for P0, 1 m for P1/P2).
    pub d_gate: Real,
}

impl AssociateHungarian {
    /// With gate `d_gate` metres.
    pub fn new(d_gate: Real) -> Self {
        Self { d_gate }
    }
}

impl LandmarkAssociation for AssociateHungarian {
    fn associate(
        &self,
        truth: &[SeenLandmark],
        estimates: &[LandmarkEstimate],
        pairs: &mut Vec<(usize, usize)>,
    ) {
        let (n, m) = (truth.len(), estimates.len());
        if n == 0 || m == 0 {
            return;
        }
        let out_of_gate = self.d_gate * (n.min(m) as Real + 1.0);
        let mut cost = Vec::with_capacity(n * m);
        for t in truth {
            for e in estimates {
                let d = (e.mean - t.position).norm();
                cost.push(if d <= self.d_gate { d } else { out_of_gate });
            }
        }
        let (assign, _) = hungarian(&cost, n, m);
        for (i, a) in assign.iter().enumerate() {
            if let Some(j) = *a
                && (estimates[j].mean - truth[i].position).norm() <= self.d_gate
            {
                pairs.push((i, j));
            }
        }
    }
}

/// Scores a map without ids: [`score_map`] with [`AssociateHungarian`].
pub fn score_map_unknown_ids(
    truth: &[SeenLandmark],
    estimates: &[LandmarkEstimate],
    d_gate: Real,
) -> MapScore {
    score_map(truth, estimates, &AssociateHungarian::new(d_gate))
}
