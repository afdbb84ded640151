//! [`LidarSpec`]: a `[sensors.lidar]` section resolved against its preset and checked.

use crate::SimError;
use crate::config::{LidarConfig, LidarPreset};
use std::f64::consts::PI;
use std::sync::Arc;
use swarmslam_core::ScanLayout;

/// Largest number of beams accepted.
pub const MAX_BEAMS: usize = 100_000;

/// A resolved lidar: preset values with the explicit fields of the config on top, checked.
///
/// Beam layout (docs/models.md#lidar): with a 360° field of view the beams close the circle,
/// `B·Δφ = 2π`, starting at `φ_min = −π` (so for even `B` beam `B/2` points straight ahead);
/// otherwise `Δφ = FOV/(B − 1)` and the fan is centred on the heading, `φ_min = −FOV/2`. A single
/// beam with FOV < 360° points straight ahead.
#[derive(Clone, Debug, PartialEq)]
pub struct LidarSpec {
    /// Number of beams B.
    pub beams: usize,
    /// Field of view, radians, in (0, 2π].
    pub fov: f64,
    /// Whether the beams close the circle (FOV = 360°).
    pub full_circle: bool,
    /// Smallest valid range, metres.
    pub range_min: f64,
    /// Ranges at or beyond this are invalid, metres.
    pub range_max: f64,
    /// Constant range-noise σ₀, metres.
    pub sigma0: f64,
    /// Range-proportional noise σ₁ (σ = σ₀ + σ₁·r), dimensionless.
    pub sigma1: f64,
    /// Probability that a beam returns nothing.
    pub p_drop: f64,
    /// Probability that a beam returns a spurious short range U(r_min, min(r*, r_max)).
    pub p_rand: f64,
    /// Time between scans, seconds (a whole multiple of the control step).
    pub dt: f64,
    layout: Arc<ScanLayout>,
}

/// The values a preset stands for: (beams, fov_deg, range_min, range_max, sigma0, dt).
fn preset_values(p: LidarPreset) -> (usize, f64, f64, f64, f64, f64) {
    match p {
        LidarPreset::Generic360 => (360, 360.0, 0.1, 10.0, 0.01, 0.1),
        // 40 Hz scans processed at 10 Hz (docs/protocols.md#p4).
        LidarPreset::Utm30lx => (1081, 270.0, 0.03, 30.0, 0.01, 0.1),
        LidarPreset::Pioneer520 => (520, 180.0, 0.05, 10.0, 0.01, 0.1),
    }
}

impl LidarSpec {
    /// Resolves `cfg` against its preset and checks it. `dt_controls` is the control step,
    /// seconds; the scan period must be a whole positive multiple of it.
    ///
    /// Presets (σ₁ = p_drop = p_rand = 0 for all): `generic_360` 360 beams over 360°,
    /// [0.1, 10) m, σ₀ 0.01 m, 0.1 s; `utm30lx` 1081 beams over 270° (0.25°), [0.03, 30) m,
    /// σ₀ 0.01 m, 0.1 s; `pioneer520` 520 beams over 180° (Δφ = 180°/519), [0.05, 10) m,
    /// σ₀ 0.01 m, 0.1 s.
    ///
    /// # Errors
    /// [`SimError::Invalid`] with fields `sensors.lidar.<key>`: beams outside `1..=100_000`, a
    /// field of view outside (0, 360], ranges not finite, positive and ordered, a negative σ,
    /// probabilities outside [0, 1], or a period that is not a positive multiple of
    /// `dt_controls`.
    pub fn from_config(cfg: &LidarConfig, dt_controls: f64) -> Result<LidarSpec, SimError> {
        let (beams, fov_deg, range_min, range_max, sigma0, dt) = preset_values(cfg.preset);
        let beams = cfg.beams.unwrap_or(beams);
        let fov_deg = cfg.fov_deg.unwrap_or(fov_deg);
        let range_min = cfg.range_min.unwrap_or(range_min);
        let range_max = cfg.range_max.unwrap_or(range_max);
        let f = |k: &str| format!("sensors.lidar.{k}");
        if !(1..=MAX_BEAMS).contains(&beams) {
            return Err(SimError::invalid(
                f("beams"),
                format!("must be in 1..={MAX_BEAMS}, got {beams}"),
            ));
        }
        if !(fov_deg.is_finite() && fov_deg > 0.0 && fov_deg <= 360.0) {
            return Err(SimError::invalid(
                f("fov_deg"),
                format!("must be in (0, 360], got {fov_deg}"),
            ));
        }
        if !(range_min.is_finite() && range_min > 0.0) {
            return Err(SimError::invalid(
                f("range_min"),
                format!("must be finite and positive, got {range_min}"),
            ));
        }
        if !(range_max.is_finite() && range_max > range_min) {
            return Err(SimError::invalid(
                f("range_max"),
                format!("must be finite and greater than range_min = {range_min}, got {range_max}"),
            ));
        }
        let sigma = |k: &str, v: f64| {
            if v.is_finite() && v >= 0.0 {
                Ok(v)
            } else {
                Err(SimError::invalid(
                    f(k),
                    format!("must be finite and non-negative, got {v}"),
                ))
            }
        };
        let prob = |k: &str, v: f64| {
            if (0.0..=1.0).contains(&v) {
                Ok(v)
            } else {
                Err(SimError::invalid(
                    f(k),
                    format!("must be a probability in [0, 1], got {v}"),
                ))
            }
        };
        let full_circle = fov_deg == 360.0;
        let fov = fov_deg.to_radians();
        let (angle_min, angle_increment) = if full_circle {
            (-PI, 2.0 * PI / beams as f64)
        } else if beams == 1 {
            (0.0, fov)
        } else {
            (-fov / 2.0, fov / (beams - 1) as f64)
        };
        let layout = Arc::new(ScanLayout {
            angle_min,
            angle_increment,
            beams,
            range_min,
            range_max,
        });
        Ok(LidarSpec {
            beams,
            fov,
            full_circle,
            range_min,
            range_max,
            sigma0: sigma("sigma0", cfg.sigma0.unwrap_or(sigma0))?,
            sigma1: sigma("sigma1", cfg.sigma1.unwrap_or(0.0))?,
            p_drop: prob("p_drop", cfg.p_drop.unwrap_or(0.0))?,
            p_rand: prob("p_rand", cfg.p_rand.unwrap_or(0.0))?,
            dt: check_period(cfg.dt.unwrap_or(dt), dt_controls, &f("dt"))?,
            layout,
        })
    }

    /// The beam layout, shared by every scan of this sensor.
    pub fn layout(&self) -> Arc<ScanLayout> {
        Arc::clone(&self.layout)
    }

    /// Distance beyond which hits are not reported, metres: `r_max + 6 σ(r_max)`. A true range
    /// farther than this cannot give a valid reading except with probability below 10⁻⁹, so the
    /// noiseless ranges report such hits as no hit (+∞), and the casts stop there.
    pub fn cast_limit(&self) -> f64 {
        self.range_max + 6.0 * (self.sigma0 + self.sigma1 * self.range_max)
    }
}

/// Checks a sensor period: `dt` must be a whole positive multiple of `dt_controls` (within a
/// relative 10⁻⁹), both finite and positive; `field` names `dt` in errors.
///
/// # Errors
/// [`SimError::Invalid`] naming `field` (or `timing.dt_controls` if that is not positive).
pub fn check_period(dt: f64, dt_controls: f64, field: &str) -> Result<f64, SimError> {
    if !(dt_controls.is_finite() && dt_controls > 0.0) {
        return Err(SimError::invalid(
            "timing.dt_controls",
            format!("must be finite and positive, got {dt_controls}"),
        ));
    }
    let k = dt / dt_controls;
    if !(dt.is_finite()
        && dt > 0.0
        && k.round() >= 1.0
        && (k - k.round()).abs() <= 1e-9 * k.round())
    {
        return Err(SimError::invalid(
            field,
            format!(
                "must be a positive multiple of timing.dt_controls = {dt_controls} s, got {dt}"
            ),
        ));
    }
    Ok(dt)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn presets_and_layouts() {
        let s = LidarSpec::from_config(&LidarConfig::default(), 0.1).unwrap();
        assert_eq!(
            (s.beams, s.range_min, s.range_max, s.sigma0, s.dt),
            (360, 0.1, 10.0, 0.01, 0.1)
        );
        let l = s.layout();
        assert!((l.angle_increment * 360.0 - 2.0 * PI).abs() < 1e-12);
        assert!(l.angle(180).abs() < 1e-12);
        let cfg = LidarConfig {
            preset: LidarPreset::Utm30lx,
            ..LidarConfig::default()
        };
        let l = LidarSpec::from_config(&cfg, 0.025).unwrap().layout();
        assert!((l.angle_increment - 0.25f64.to_radians()).abs() < 1e-12);
        assert!((l.angle(1080) - 135f64.to_radians()).abs() < 1e-12);
        assert_eq!((l.range_min, l.range_max), (0.03, 30.0));
        let cfg = LidarConfig {
            preset: LidarPreset::Pioneer520,
            beams: Some(11),
            sigma1: Some(0.01),
            ..LidarConfig::default()
        };
        let s = LidarSpec::from_config(&cfg, 0.1).unwrap();
        assert!((s.layout().angle(0) + PI / 2.0).abs() < 1e-12);
        assert!((s.layout().angle(10) - PI / 2.0).abs() < 1e-12);
        assert_eq!((s.beams, s.sigma1, s.range_min), (11, 0.01, 0.05));
    }

    #[test]
    fn invalid_values_name_their_field() {
        let cases: [(LidarConfig, &str); 6] = [
            (
                LidarConfig {
                    beams: Some(0),
                    ..Default::default()
                },
                "sensors.lidar.beams",
            ),
            (
                LidarConfig {
                    range_max: Some(0.05),
                    ..Default::default()
                },
                "sensors.lidar.range_max",
            ),
            (
                LidarConfig {
                    sigma0: Some(-1.0),
                    ..Default::default()
                },
                "sensors.lidar.sigma0",
            ),
            (
                LidarConfig {
                    p_drop: Some(1.5),
                    ..Default::default()
                },
                "sensors.lidar.p_drop",
            ),
            (
                LidarConfig {
                    dt: Some(0.15),
                    ..Default::default()
                },
                "sensors.lidar.dt",
            ),
            (
                LidarConfig {
                    fov_deg: Some(400.0),
                    ..Default::default()
                },
                "sensors.lidar.fov_deg",
            ),
        ];
        for (cfg, field) in cases {
            match LidarSpec::from_config(&cfg, 0.1) {
                Err(SimError::Invalid { field: f, .. }) => assert_eq!(f, field),
                other => panic!("{field}: {other:?}"),
            }
        }
        assert!(
            LidarSpec::from_config(
                &LidarConfig {
                    dt: Some(0.3),
                    ..Default::default()
                },
                0.1
            )
            .is_ok()
        );
    }
}
