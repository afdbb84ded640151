//! Feature extraction from raw sensor data: point landmarks from a lidar scan (ALGORITHMS.md
//! §1.5.2), and `simple_fastslam` (§2.10), the FastSLAM 1.0 preset that runs on them.

mod scan_landmarks;
mod simple_fastslam;

pub use scan_landmarks::{ScanLandmarkConfig, ScanLandmarkExtractor};
pub use simple_fastslam::{SimpleFastSlam, SimpleFastSlamConfig};
