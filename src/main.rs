//! `swarmslam`: run, validate and list scenarios of the SLAM / localisation testbed.
//!
//! The binary is thin: it parses the command line and calls `swarmslam_envs`. Every error ends as
//! one line `error: <message>` on stderr and exit code 2.

mod cli;

fn main() -> std::process::ExitCode {
    cli::main()
}
