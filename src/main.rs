//! The swarmslam CLI.
fn main() {}
