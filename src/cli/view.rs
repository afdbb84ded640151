//! `swarmslam view [SCENARIO]`: the interactive inspector (and its `--screenshot` mode).

use super::CliError;
use super::run::RunArgs;
use clap::Args;
use std::path::PathBuf;
use swarmslam_inspector::{ViewOptions, run};

/// Arguments of `swarmslam view`.
#[derive(Debug, Args)]
pub struct ViewArgs {
    /// The scenario file to open (default: `scenarios/default.toml`).
    pub scenario: Option<PathBuf>,
    /// Play for `--frames` frames, save the canvas as this PNG and exit.
    #[arg(long, value_name = "PNG")]
    pub screenshot: Option<PathBuf>,
    /// Frames to play before the screenshot (at a fixed 1/60 s per frame).
    #[arg(long, value_name = "N", default_value_t = 60, requires = "screenshot")]
    pub frames: u32,
    /// Playback speed to start with, ×0.1–×100 (simulated seconds per second).
    #[arg(long, value_name = "X")]
    pub speed: Option<f64>,
    /// Turn on a canvas layer (repeatable): world, truth, estimates, particles, landmarks, swarm,
    /// lidar, occupancy, methane, inspection.
    #[arg(long = "layer", value_name = "NAME")]
    pub layers: Vec<String>,
    /// Window size in points, `WIDTHxHEIGHT`.
    #[arg(long, value_name = "WxH", value_parser = parse_size)]
    pub size: Option<[f32; 2]>,
}

/// Opens the window; returns when it is closed (or the screenshot is saved).
pub fn view(args: ViewArgs) -> Result<(), CliError> {
    if let Some(s) = args.speed
        && !(0.1..=100.0).contains(&s)
    {
        return Err(CliError::View(format!(
            "--speed must be within 0.1–100, got {s}"
        )));
    }
    let scenario = args
        .scenario
        .unwrap_or_else(|| RunArgs::default_scenario().scenario);
    run(ViewOptions {
        scenario: Some(scenario),
        screenshot: args.screenshot.map(|p| (p, args.frames)),
        speed: args.speed,
        size: args.size,
        layers: args.layers,
    })
    .map_err(|e| CliError::View(e.to_string()))
}

fn parse_size(s: &str) -> Result<[f32; 2], String> {
    let (w, h) = s
        .split_once(['x', 'X'])
        .ok_or_else(|| format!("expected WIDTHxHEIGHT, got `{s}`"))?;
    let p = |v: &str| {
        v.trim()
            .parse::<f32>()
            .ok()
            .filter(|x| (200.0..=8000.0).contains(x))
            .ok_or_else(|| format!("a window side must be a number within 200–8000, got `{v}`"))
    };
    Ok([p(w)?, p(h)?])
}
