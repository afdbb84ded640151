//! A steady Gaussian gas plume from a ground-level point source.

use swarmslam_core::Point2;

/// A steady Gaussian plume: concentration in mg/m³ at a ground point (see [`Plume::concentration`]).
#[derive(Clone, Debug, PartialEq)]
pub struct Plume {
    /// Source position, metres.
    pub source: Point2,
    /// Emission rate Q, mg/s.
    pub emission_rate: f64,
    /// Wind speed u, m/s.
    pub wind_speed: f64,
    /// Direction the wind blows towards, radians.
    pub wind_direction: f64,
    /// σ_y = a · d^b.
    pub diffusion_a: f64,
    /// Exponent b of σ_y.
    pub diffusion_b: f64,
    /// Background concentration, mg/m³.
    pub background: f64,
}
