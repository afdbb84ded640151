//! Python bindings of swarmslam (issue 4; placeholder).
