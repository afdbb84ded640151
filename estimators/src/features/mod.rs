//! Feature extraction from raw sensor data: point landmarks from a lidar scan (docs/protocols.md
//! docs/models.md#point-landmark-extraction), which `simple_fastslam` ([`crate::slam::SimpleFastSlam`]) maps.

mod scan_landmarks;

pub use scan_landmarks::{ScanLandmarkConfig, ScanLandmarkExtractor};
