//! A steady Gaussian gas plume from a ground-level point source.

use crate::config::{LeakConfig, MeanderConfig, PlumeModel};
use crate::geometry::Primitive;
use swarmslam_core::Point2;

/// Downwind distance below which σ_y and σ_z stop shrinking, metres: the size of the leaking
/// fitting. It keeps the concentration finite next to the source.
pub const PLUME_NEAR_FIELD: f64 = 0.1;

/// A steady Gaussian plume: concentration in mg/m³ at a ground point (see [`Plume::concentration`]).
///
/// With [`Plume::meander`] set, the simulation carries a
/// [`MeanderingPlume`](super::MeanderingPlume) whose time mean this steady plume is; the plume
/// itself stays the time-independent description (and the time-mean picture).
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
    /// The solids the gas cannot be inside (the district's buildings and the leaking regulator
    /// box): the concentration is zero in them.
    pub solids: Vec<Primitive>,
    /// The wind-direction fluctuation of a meandering plume (`world.leak.plume.model =
    /// "meandering"`), `None` for the steady model.
    pub meander: Option<MeanderConfig>,
}

impl Plume {
    /// The plume of a validated `[world.leak]` ([`LeakConfig::validate`]), or `None` if the leak
    /// is disabled. `default_source` is used when `leak.source` is absent (the district puts it
    /// on the downwind face of regulator box #2); `solids` are the obstacles the gas is not in
    /// ([`Plume::solids`]).
    pub fn from_config(
        cfg: &LeakConfig,
        default_source: Point2,
        solids: Vec<Primitive>,
    ) -> Option<Plume> {
        if !cfg.enabled {
            return None;
        }
        debug_assert_eq!(cfg.validate("world.leak"), Ok(()), "unvalidated leak");
        Some(Plume {
            source: cfg
                .source
                .map_or(default_source, |[x, y]| Point2::new(x, y)),
            emission_rate: cfg.emission_rate,
            wind_speed: cfg.wind_speed,
            wind_direction: cfg.wind_direction_deg.to_radians(),
            diffusion_a: cfg.diffusion_a,
            diffusion_b: cfg.diffusion_b,
            background: cfg.background,
            solids,
            meander: match cfg.plume {
                PlumeModel::Steady => None,
                PlumeModel::Meandering(m) => Some(m),
            },
        })
    }

    /// Ground-level concentration at `p`, mg/m³.
    ///
    /// With `d` the downwind and `c` the crosswind coordinate of `p − source` (metres) in the wind
    /// frame, the ground-level Gaussian plume of a ground-level source, with its reflection off the
    /// ground, is
    ///
    /// ```text
    /// C(p) = background + Q / (π · u · σ_y · σ_z) · exp(−c² / (2 σ_y²))     for d > 0
    /// C(p) = background                                                       for d ≤ 0 (upwind)
    /// σ_y = σ_z = a · max(d, d₀)^b,   d₀ = PLUME_NEAR_FIELD = 0.1 m
    /// ```
    ///
    /// with Q in mg/s and u in m/s, so C is in mg/m³. Choice: σ_z follows the same power law as
    /// σ_y (the configuration gives one law; near the ground over tens of metres the two are of
    /// the same order), and both stop shrinking at d₀ so that C stays finite next to the source.
    /// Obstacles do not deflect the plume; inside one of [`Plume::solids`] C is zero.
    pub fn concentration(&self, p: Point2) -> f64 {
        self.concentration_with(p, |_, sigma| (0.0, sigma))
    }

    /// The concentration at `p` of a plume whose crosswind profile at downwind distance `d` is
    /// centred at crosswind offset `y_c` with spread `σ_r` instead of 0 and σ_y, where
    /// `(y_c, σ_r) = centre(d, σ_y)`: `C = background + Q / (π u σ_r σ_z) · exp(−(c − y_c)² /
    /// (2 σ_r²))` downwind, `background` upwind, 0 inside a solid. `centre = (0, σ_y)` is
    /// [`Plume::concentration`], operation for operation.
    pub(crate) fn concentration_with(
        &self,
        p: Point2,
        centre: impl FnOnce(f64, f64) -> (f64, f64),
    ) -> f64 {
        if self.solids.iter().any(|s| s.distance(&p) < 0.0) {
            return 0.0;
        }
        let r = p - self.source;
        let (s, c) = self.wind_direction.sin_cos();
        let d = c * r.x + s * r.y;
        if d <= 0.0 {
            return self.background;
        }
        let cross = -s * r.x + c * r.y;
        let sigma = self.diffusion_a * d.max(PLUME_NEAR_FIELD).powf(self.diffusion_b);
        let (offset, spread) = centre(d, sigma);
        let peak = self.emission_rate / (std::f64::consts::PI * self.wind_speed * spread * sigma);
        self.background + peak * (-0.5 * ((cross - offset) / spread).powi(2)).exp()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn plume() -> Plume {
        Plume::from_config(&LeakConfig::default(), Point2::new(2.0, 3.0), Vec::new()).unwrap()
    }

    #[test]
    fn closed_form_values() {
        let p = plume();
        // Default: Q = 500 mg/s, u = 1 m/s, a = 0.22, b = 0.9, wind towards +x.
        let sigma = 0.22 * 5f64.powf(0.9);
        let on_axis = 500.0 / (std::f64::consts::PI * sigma * sigma);
        assert!((p.concentration(Point2::new(7.0, 3.0)) - on_axis).abs() < 1e-9 * on_axis);
        let off = on_axis * (-0.5 * (0.7 / sigma).powi(2)).exp();
        assert!((p.concentration(Point2::new(7.0, 3.7)) - off).abs() < 1e-9 * on_axis);
        assert_eq!(p.concentration(Point2::new(1.0, 3.0)), 0.0);
        assert!(p.concentration(Point2::new(2.0 + 1e-9, 3.0)).is_finite());
        // The plume decays downwind and is symmetric across the wind.
        assert!(p.concentration(Point2::new(12.0, 3.0)) < p.concentration(Point2::new(7.0, 3.0)));
        assert_eq!(
            p.concentration(Point2::new(7.0, 2.0)),
            p.concentration(Point2::new(7.0, 4.0))
        );
    }

    #[test]
    fn wind_direction_rotates_the_plume() {
        let cfg = LeakConfig {
            wind_direction_deg: 90.0,
            background: 0.5,
            ..LeakConfig::default()
        };
        let p = Plume::from_config(&cfg, Point2::new(0.0, 0.0), Vec::new()).unwrap();
        // Crosswind at zero downwind distance: background only.
        assert_eq!(p.concentration(Point2::new(3.0, 0.0)), 0.5);
        assert!(p.concentration(Point2::new(0.0, 3.0)) > 10.0);
        assert_eq!(p.concentration(Point2::new(0.0, -3.0)), 0.5);
    }

    #[test]
    fn a_disabled_leak_has_no_plume() {
        let cfg = LeakConfig {
            enabled: false,
            ..LeakConfig::default()
        };
        assert_eq!(Plume::from_config(&cfg, Point2::zeros(), Vec::new()), None);
    }
}
