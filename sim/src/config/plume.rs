//! `[world.leak.plume]`: whether the leak's plume is steady or meanders with the wind direction.

use super::check::Table;
use crate::SimError;
use serde::{Deserialize, Serialize};

/// Upper limit of `direction_sigma_deg`, degrees: the meandering model linearises the wind
/// direction's fluctuation (docs/models.md#meandering-plume), which stops being a fair
/// approximation well before this.
pub const MAX_DIRECTION_SIGMA_DEG: f64 = 45.0;

/// `[world.leak.plume]`: the time behaviour of the plume, `model = "..."` plus its parameters.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(tag = "model", rename_all = "snake_case", deny_unknown_fields)]
pub enum PlumeModel {
    /// The steady Gaussian plume (default): the concentration at a point never changes.
    #[default]
    Steady,
    /// A meandering Gaussian plume: the wind direction fluctuates as an Ornstein–Uhlenbeck
    /// process and the plume's centreline follows its history (docs/models.md#meandering-plume).
    /// Its time mean is the steady plume.
    Meandering(MeanderConfig),
}

impl PlumeModel {
    /// Checks the parameters at key path `path` (`world.leak.plume`): see
    /// [`MeanderConfig::validate`].
    ///
    /// # Errors
    /// [`SimError::Invalid`] naming the offending key.
    pub fn validate(&self, path: &str) -> Result<(), SimError> {
        match self {
            PlumeModel::Steady => Ok(()),
            PlumeModel::Meandering(m) => m.validate(path),
        }
    }
}

/// `model = "meandering"`: the wind-direction fluctuation that makes the plume meander.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct MeanderConfig {
    /// Stationary standard deviation σ_φ of the wind direction about `wind_direction_deg`,
    /// degrees (default 10; 0 gives the steady plume).
    pub direction_sigma_deg: f64,
    /// Correlation time τ of the wind-direction fluctuation, seconds (default 10).
    pub direction_tau: f64,
}

impl Default for MeanderConfig {
    fn default() -> Self {
        Self {
            direction_sigma_deg: 10.0,
            direction_tau: 10.0,
        }
    }
}

impl MeanderConfig {
    /// Checks the meander at key path `path` (`world.leak.plume`): `direction_sigma_deg` finite,
    /// ≥ 0 and below [`MAX_DIRECTION_SIGMA_DEG`], `direction_tau` finite and > 0.
    ///
    /// # Errors
    /// [`SimError::Invalid`] naming the offending key.
    pub fn validate(&self, path: &str) -> Result<(), SimError> {
        let at = Table(path);
        at.non_negative("direction_sigma_deg", self.direction_sigma_deg)?;
        at.below(
            "direction_sigma_deg",
            self.direction_sigma_deg,
            MAX_DIRECTION_SIGMA_DEG,
        )?;
        at.positive("direction_tau", self.direction_tau)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Debug, Deserialize)]
    struct Leak {
        #[serde(default)]
        plume: PlumeModel,
    }

    fn parse(text: &str) -> Result<PlumeModel, toml::de::Error> {
        toml::from_str::<Leak>(text).map(|l| l.plume)
    }

    #[test]
    fn the_model_is_parsed_with_defaults_and_strict_keys() {
        assert_eq!(parse("").unwrap(), PlumeModel::Steady);
        assert_eq!(
            parse("[plume]\nmodel = \"steady\"").unwrap(),
            PlumeModel::Steady
        );
        assert_eq!(
            parse("[plume]\nmodel = \"meandering\"").unwrap(),
            PlumeModel::Meandering(MeanderConfig::default())
        );
        assert_eq!(
            parse("[plume]\nmodel = \"meandering\"\ndirection_tau = 3.0").unwrap(),
            PlumeModel::Meandering(MeanderConfig {
                direction_tau: 3.0,
                ..MeanderConfig::default()
            })
        );
        // (Serde ignores the rest of a unit variant's table, `model = "steady"` with a meander
        // key: the scenario loader rejects that, see its tests.)
        for bad in [
            "[plume]\nmodel = \"meandering\"\ndirection_sigma = 3.0",
            "[plume]\nmodel = \"puff\"",
        ] {
            let e = parse(bad).unwrap_err().to_string();
            assert!(e.contains("unknown"), "{bad}: {e}");
        }
    }

    #[test]
    fn bad_parameters_name_their_key() {
        let ok = MeanderConfig::default();
        assert_eq!(
            PlumeModel::Meandering(ok).validate("world.leak.plume"),
            Ok(())
        );
        for (cfg, field, says) in [
            (
                MeanderConfig {
                    direction_sigma_deg: -1.0,
                    ..ok
                },
                "direction_sigma_deg",
                "must be ≥ 0, got -1",
            ),
            (
                MeanderConfig {
                    direction_sigma_deg: f64::NAN,
                    ..ok
                },
                "direction_sigma_deg",
                "must be a finite number, got NaN",
            ),
            (
                MeanderConfig {
                    direction_sigma_deg: 45.0,
                    ..ok
                },
                "direction_sigma_deg",
                "must be < 45, got 45",
            ),
            (
                MeanderConfig {
                    direction_tau: 0.0,
                    ..ok
                },
                "direction_tau",
                "must be > 0, got 0",
            ),
            (
                MeanderConfig {
                    direction_tau: f64::INFINITY,
                    ..ok
                },
                "direction_tau",
                "must be a finite number, got inf",
            ),
            (
                MeanderConfig {
                    direction_tau: -2.0,
                    ..ok
                },
                "direction_tau",
                "must be > 0, got -2",
            ),
        ] {
            let e = PlumeModel::Meandering(cfg)
                .validate("world.leak.plume")
                .unwrap_err();
            let SimError::Invalid { field: f, message } = e;
            assert_eq!(f, format!("world.leak.plume.{field}"));
            assert_eq!(message, says);
        }
    }
}
