//! Feature extraction from raw sensor data: point landmarks from a lidar scan (ALGORITHMS.md
//! §1.5.2), which `simple_fastslam` ([`crate::slam::SimpleFastSlam`]) maps.

mod scan_landmarks;

pub use scan_landmarks::{ScanLandmarkConfig, ScanLandmarkExtractor};
