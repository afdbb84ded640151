//! [`MethaneSensor`]: methane concentration at the robot from the leak's plume.

use super::Plume;
use crate::config::MethaneConfig;
use rand::Rng;
use rand_distr::StandardNormal;
use swarmslam_core::{Point2, SimRng};

/// A methane sensor: reading `c = C(p) + N(0, σ²)`, reported as 0 when below the detection floor,
/// so never negative. Without a plume `C = 0`.
#[derive(Clone, Debug, PartialEq)]
pub struct MethaneSensor {
    sigma: f64,
    floor: f64,
}

impl MethaneSensor {
    /// A sensor with `cfg`'s noise σ (mg/m³) and floor (mg/m³). Never panics; check the config
    /// with [`MethaneConfig::validate`] first.
    pub fn new(cfg: &MethaneConfig) -> Self {
        Self {
            sigma: cfg.sigma,
            floor: cfg.floor.max(0.0),
        }
    }

    /// One reading at `p` of the steady `plume`, mg/m³ (one normal draw when σ > 0).
    pub fn sample(&self, plume: Option<&Plume>, p: Point2, rng: &mut SimRng) -> f64 {
        self.read(plume.map_or(0.0, |pl| pl.concentration(p)), rng)
    }

    /// One reading of the true concentration `truth`, mg/m³ (one normal draw when σ > 0).
    pub fn read(&self, truth: f64, rng: &mut SimRng) -> f64 {
        let noise = if self.sigma > 0.0 {
            self.sigma * rng.sample::<f64, _>(StandardNormal)
        } else {
            0.0
        };
        let c = truth + noise;
        if c < self.floor || c.is_nan() {
            0.0
        } else {
            c.max(0.0)
        }
    }
}
