//! Landmark-map error after association (docs/estimators.md#metrics, "Landmark RMSE after association").
//!
//! The score of a final map pairs the true landmarks seen at least once with the estimated ones,
//! then reports `Σ ‖m̂ − m‖²` over the pairs and the map counts (matched, missed, spurious). How the
//! pairs are found is a [`LandmarkAssociation`]: [`AssociateById`] for estimators that know the
//! true ids, [`AssociateHungarian`] (gated assignment) otherwise; [`association_for`] picks one.

use super::{AssociateHungarian, SquaredErrorSum};
use swarmslam_core::{LandmarkEstimate, Point2, Real};

/// A true landmark that the robot observed at least once during the trial.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct SeenLandmark {
    /// Its true id (index in the world's landmark list).
    pub id: u32,
    /// Its true position, metres.
    pub position: Point2,
}

/// Pairs true landmarks with estimated ones.
pub trait LandmarkAssociation {
    /// Appends `(index into truth, index into estimates)` pairs to `pairs`; each index at most once.
    fn associate(
        &self,
        truth: &[SeenLandmark],
        estimates: &[LandmarkEstimate],
        pairs: &mut Vec<(usize, usize)>,
    );
}

/// Known association: a true landmark is paired with the estimate carrying its id (no gate).
///
/// Estimates without an id, with an id of a landmark never seen, or repeating an id already
/// paired count as spurious.
#[derive(Clone, Copy, Debug, Default)]
pub struct AssociateById;

impl LandmarkAssociation for AssociateById {
    fn associate(
        &self,
        truth: &[SeenLandmark],
        estimates: &[LandmarkEstimate],
        pairs: &mut Vec<(usize, usize)>,
    ) {
        // Sorted (id, truth index) table: binary search, no hash-map ordering anywhere.
        let mut by_id: Vec<(u32, usize)> =
            truth.iter().enumerate().map(|(i, l)| (l.id, i)).collect();
        by_id.sort_unstable();
        let mut taken = vec![false; truth.len()];
        for (j, est) in estimates.iter().enumerate() {
            let Some(id) = est.id else { continue };
            if let Ok(k) = by_id.binary_search_by_key(&id, |&(i, _)| i) {
                let ti = by_id[k].1;
                if !taken[ti] {
                    taken[ti] = true;
                    pairs.push((ti, j));
                }
            }
        }
    }
}

/// The association the metrics use for a map (docs/estimators.md#metrics): by id when every estimate carries one
/// (known data association), else the gated Hungarian assignment with gate `d_gate` metres.
pub fn association_for(
    estimates: &[LandmarkEstimate],
    d_gate: Real,
) -> Box<dyn LandmarkAssociation> {
    if estimates.iter().all(|l| l.id.is_some()) {
        Box::new(AssociateById)
    } else {
        Box::new(AssociateHungarian::new(d_gate))
    }
}

/// The score of one estimated map against the seen true landmarks.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct MapScore {
    /// Σ ‖m̂ − m‖² over matched pairs (m²) and the number of pairs.
    pub squared_error: SquaredErrorSum,
    /// True landmarks seen at least once but unmatched.
    pub missed: usize,
    /// Estimated landmarks not matched to any true one.
    pub spurious: usize,
}

impl MapScore {
    /// Number of matched pairs.
    pub fn matched(&self) -> usize {
        self.squared_error.count
    }

    /// `RMSE_lm = sqrt(mean ‖m̂ − m‖²)` over matched pairs; `None` without pairs.
    pub fn rmse(&self) -> Option<Real> {
        self.squared_error.rmse()
    }
}

/// Scores `estimates` against `truth` with the pairs `association` finds.
pub fn score_map(
    truth: &[SeenLandmark],
    estimates: &[LandmarkEstimate],
    association: &dyn LandmarkAssociation,
) -> MapScore {
    let mut pairs = Vec::new();
    association.associate(truth, estimates, &mut pairs);
    let mut squared_error = SquaredErrorSum::default();
    for &(i, j) in &pairs {
        squared_error.push_squared((estimates[j].mean - truth[i].position).norm_squared());
    }
    MapScore {
        squared_error,
        missed: truth.len() - pairs.len(),
        spurious: estimates.len() - pairs.len(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;
    use nalgebra::Matrix2;

    fn seen(id: u32, x: Real, y: Real) -> SeenLandmark {
        SeenLandmark {
            id,
            position: Point2::new(x, y),
        }
    }

    fn est(id: Option<u32>, x: Real, y: Real) -> LandmarkEstimate {
        LandmarkEstimate {
            id,
            mean: Point2::new(x, y),
            cov: Matrix2::identity(),
        }
    }

    #[test]
    fn id_association_pairs_by_id_and_counts_the_rest() {
        let truth = [seen(4, 0.0, 0.0), seen(1, 10.0, 0.0), seen(7, 0.0, 10.0)];
        let estimates = [
            est(Some(1), 13.0, 4.0), // error 5
            est(Some(4), 0.0, 1.0),  // error 1
            est(Some(4), 0.0, 0.0),  // duplicate id: spurious
            est(Some(9), 0.0, 0.0),  // never seen: spurious
        ];
        let s = score_map(&truth, &estimates, &AssociateById);
        assert_eq!((s.matched(), s.missed, s.spurious), (2, 1, 2));
        assert_relative_eq!(s.rmse().unwrap(), 13.0f64.sqrt(), epsilon = 1e-12);
    }

    #[test]
    fn association_by_id_only_when_every_estimate_has_an_id() {
        // Estimate 0 carries the id of the far landmark: by id it pairs with it (error 10 m);
        // once an estimate lacks an id, the gated assignment pairs both by distance instead.
        let truth = [seen(0, 10.0, 0.0), seen(1, 0.0, 0.0)];
        let with_ids = [est(Some(0), 0.0, 0.0), est(Some(1), 10.0, 0.0)];
        let s = score_map(&truth, &with_ids, association_for(&with_ids, 3.0).as_ref());
        assert_relative_eq!(s.rmse().unwrap(), 10.0, epsilon = 1e-12);
        let mixed = [est(Some(0), 0.0, 0.1), est(None, 10.0, 0.0)];
        let s = score_map(&truth, &mixed, association_for(&mixed, 3.0).as_ref());
        assert_eq!((s.matched(), s.missed, s.spurious), (2, 0, 0));
        assert_relative_eq!(s.rmse().unwrap(), 0.005f64.sqrt(), epsilon = 1e-12);
    }

    #[test]
    fn an_empty_map_has_no_rmse() {
        let s = score_map(&[seen(0, 0.0, 0.0)], &[], &AssociateById);
        assert_eq!(
            (s.matched(), s.missed, s.spurious, s.rmse()),
            (0, 1, 0, None)
        );
    }
}
