//! Landmark SLAM: FastSLAM 1.0 and 2.0 over a persistent shared landmark tree, and the EKF-SLAM
//! baseline (docs/estimators.md#landmark-ekf, docs/estimators.md#data-association, docs/estimators.md#fastslam).
//!
//! Also `simple_fastslam` ([`SimpleFastSlam`]): FastSLAM 1.0 on the point landmarks that
//! [`crate::features::ScanLandmarkExtractor`] extracts from each lidar scan.

mod association;
mod config;
mod ekf_slam;
mod fastslam1;
mod fastslam2;
pub(crate) mod fastslam_core;
pub(crate) mod fastslam_hook;
pub(crate) mod fastslam_particle;
pub(crate) mod fastslam_update;
mod gaussian;
mod landmark_ekf;
mod landmark_map;
mod noise;
mod sensor_mount;
mod simple_fastslam;

pub use association::{
    Association, AssociationScratch, KnownIds, UnknownAssociation, associate_unknown,
};
pub use config::{
    DataAssociation, EkfSlamConfig, FastSlamConfig, InitMode, JointWeight, MapEstimate,
    NeffKeyword, NeffThreshold,
};
pub use ekf_slam::EkfSlam;
pub use fastslam_update::JOINT_WEIGHT_MAX_OBSERVATIONS;
pub use fastslam1::FastSlam1;
pub use fastslam2::FastSlam2;
pub use gaussian::{Chol2, JITTER, LN_2PI, cholesky_in_place, log_density_stacked};
pub use landmark_ekf::{
    Landmark, Linearised, MIN_RELATIVE_EIGENVALUE, apply_update, ensure_positive_definite,
    inverse_jacobian_pose, update_landmark,
};
pub use landmark_map::{BRANCHING, LandmarkMap, Positioned};
pub use noise::{FilterNoise, NoiseOverrides};
pub use sensor_mount::SensorMount;
pub use simple_fastslam::{SimpleFastSlam, SimpleFastSlamConfig};
