//! Feature extraction from raw sensor data: point landmarks from a lidar scan (docs/protocols.md
//! docs/models.md#point-landmark-extraction), and `simple_fastslam` (docs/estimators.md#simple_fastslam), the FastSLAM 1.0 preset that runs on them.

mod scan_landmarks;
mod simple_fastslam;

pub use scan_landmarks::{ScanLandmarkConfig, ScanLandmarkExtractor};
pub use simple_fastslam::{SimpleFastSlam, SimpleFastSlamConfig};
