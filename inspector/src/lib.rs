//! The swarmslam inspector: the egui/eframe app behind `swarmslam view` (issue 5; placeholder).
