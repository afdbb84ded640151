//! [`FactorGraph`]: the landmark-SLAM problem of a run, built step by step from the frames an
//! estimator sees (docs/estimators.md#smoother). The smoother solves it; the g2o export writes it.

use crate::{ControlNoise, DeadReckoning, Estimator, EstimatorContext};
use nalgebra::Matrix3;
use swarmslam_core::range_bearing::inverse_mounted;
use swarmslam_core::{Point2, Pose2, RangeBearing, Real, SensorFrame, TrueIds};

/// The floor added to an odometry factor's covariance (x, y in m², θ in rad²): one control step
/// has only two noise inputs, so its propagated covariance alone is singular.
pub const ODOMETRY_FLOOR: [Real; 3] = [1e-9, 1e-9, 1e-12];

/// An odometry factor between consecutive pose nodes `to − 1` and `to`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OdometryFactor {
    /// The later node; the earlier one is `to − 1`.
    pub to: usize,
    /// The measured increment in the frame of node `to − 1`: dead reckoning from the identity
    /// over the control steps between the two nodes.
    pub delta: Pose2,
    /// Its covariance (first-order propagation of the odometry noise, plus [`ODOMETRY_FLOOR`]).
    pub cov: Matrix3<Real>,
}

/// A range–bearing observation of landmark `landmark` (an index into
/// [`FactorGraph::landmark_ids`]) from pose node `pose`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LandmarkFactor {
    /// The pose node it was taken at.
    pub pose: usize,
    /// Index of the landmark variable.
    pub landmark: usize,
    /// The measurement.
    pub z: RangeBearing,
}

/// The factor graph of a run in known-association mode.
///
/// - **Pose nodes.** Node 0 is the initial pose (held fixed); then one node per step that carries
///   an observation (landmarks or a scan: the runner's evaluation steps), in time order. Their
///   initial values are dead reckoning: the noise-free motion model applied to the odometry.
/// - **Odometry.** One [`OdometryFactor`] per node after the first.
/// - **Landmarks.** One variable per true landmark id observed (clutter is left out), in order of
///   first sighting, initialised from that sighting; one [`LandmarkFactor`] per observation.
#[derive(Clone, Debug)]
pub struct FactorGraph {
    /// Initial values of the pose nodes.
    pub poses: Vec<Pose2>,
    /// Odometry factors, `odometry[k].to == k + 1`.
    pub odometry: Vec<OdometryFactor>,
    /// The true id of each landmark variable.
    pub landmark_ids: Vec<u32>,
    /// Initial values of the landmark variables.
    pub landmarks: Vec<Point2>,
    /// Observation factors, in time order.
    pub observations: Vec<LandmarkFactor>,
    /// Time of each pose node, seconds (0 for node 0).
    pub times: Vec<Real>,
}

/// Builds a [`FactorGraph`] from the frames of a run, one [`Self::step`] per control step.
#[derive(Clone, Debug)]
pub struct GraphBuilder {
    graph: FactorGraph,
    /// Dead reckoning from the identity since the last node.
    interval: DeadReckoning,
    /// The context with the identity as initial pose (to restart `interval`).
    from_identity: EstimatorContext,
    mount: Pose2,
    /// Landmark variable of each true id seen so far (`usize::MAX`: not yet).
    variable_of_id: Vec<usize>,
}

impl GraphBuilder {
    /// An empty graph holding node 0 at the context's initial pose.
    pub fn new(ctx: &EstimatorContext) -> Self {
        let mut from_identity = ctx.clone();
        from_identity.initial_pose = Pose2::default();
        Self {
            graph: FactorGraph {
                poses: vec![ctx.initial_pose],
                odometry: Vec::new(),
                landmark_ids: Vec::new(),
                landmarks: Vec::new(),
                observations: Vec::new(),
                times: vec![0.0],
            },
            interval: DeadReckoning::new(&from_identity),
            from_identity,
            mount: ctx.sensor_offset,
            variable_of_id: Vec::new(),
        }
    }

    /// The scenario's odometry noise the factors are weighted with.
    pub fn control_noise(&self) -> ControlNoise {
        self.from_identity.control_noise
    }

    /// Consumes one control step: integrates its odometry and, if it carries an observation, adds
    /// a pose node with its odometry factor and landmark factors. Returns true if it added a node.
    pub fn step(&mut self, frame: &SensorFrame) -> bool {
        self.interval.step(frame);
        if !frame.has_observation() {
            return false;
        }
        let est = self.interval.pose();
        let mut cov = est.cov;
        for (d, floor) in ODOMETRY_FLOOR.iter().enumerate() {
            cov[(d, d)] += floor;
        }
        let g = &mut self.graph;
        let last = *g.poses.last().unwrap_or(&Pose2::default());
        let node = g.poses.len();
        g.poses.push(last.compose(&est.pose));
        g.times.push(frame.t);
        g.odometry.push(OdometryFactor {
            to: node,
            delta: est.pose,
            cov,
        });
        self.interval = DeadReckoning::new(&self.from_identity);
        if let Some(obs) = &frame.landmarks {
            for (z, &id) in obs.z.iter().zip(obs.ids.for_known_association()) {
                if id == TrueIds::CLUTTER {
                    continue;
                }
                let slot = id as usize;
                if self.variable_of_id.len() <= slot {
                    self.variable_of_id.resize(slot + 1, usize::MAX);
                }
                if self.variable_of_id[slot] == usize::MAX {
                    self.variable_of_id[slot] = g.landmarks.len();
                    g.landmark_ids.push(id);
                    let (m, _) = inverse_mounted(&g.poses[node], &self.mount, z);
                    g.landmarks.push(m);
                }
                g.observations.push(LandmarkFactor {
                    pose: node,
                    landmark: self.variable_of_id[slot],
                    z: *z,
                });
            }
        }
        true
    }

    /// The graph so far.
    pub fn graph(&self) -> &FactorGraph {
        &self.graph
    }

    /// The graph, consuming the builder.
    pub fn into_graph(self) -> FactorGraph {
        self.graph
    }
}
