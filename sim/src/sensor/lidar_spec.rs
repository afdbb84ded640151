//! [`LidarSpec`]: a validated `[sensors.lidar]` section resolved against its preset.

use crate::config::LidarConfig;
use std::f64::consts::PI;
use std::sync::Arc;
use swarmslam_core::ScanLayout;

/// A resolved lidar: preset values with the explicit fields of the config on top.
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

impl LidarSpec {
    /// Resolves a validated `cfg` ([`LidarConfig::validate`]) against its preset
    /// ([`LidarConfig::resolved`]). `dt_controls` is the control step, seconds, of which the scan
    /// period is a whole positive multiple.
    ///
    /// Presets (σ₁ = p_drop = p_rand = 0 for all): `generic_360` 360 beams over 360°,
    /// [0.1, 10) m, σ₀ 0.01 m, 0.1 s; `utm30lx` 1081 beams over 270° (0.25°), [0.03, 30) m,
    /// σ₀ 0.01 m, 0.1 s; `pioneer520` 520 beams over 180° (Δφ = 180°/519), [0.05, 10) m,
    /// σ₀ 0.01 m, 0.1 s.
    pub fn from_config(cfg: &LidarConfig, dt_controls: f64) -> LidarSpec {
        let p = cfg.resolved();
        debug_assert!(
            p.beams >= 1 && p.range_max > p.range_min && p.dt > 0.0 && dt_controls > 0.0,
            "unvalidated lidar"
        );
        let (beams, fov_deg, range_min, range_max) = (p.beams, p.fov_deg, p.range_min, p.range_max);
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
        LidarSpec {
            beams,
            fov,
            full_circle,
            range_min,
            range_max,
            sigma0: p.sigma0,
            sigma1: p.sigma1,
            p_drop: p.p_drop,
            p_rand: p.p_rand,
            dt: p.dt,
            layout,
        }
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::LidarPreset;

    #[test]
    fn presets_and_layouts() {
        let s = LidarSpec::from_config(&LidarConfig::default(), 0.1);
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
        let l = LidarSpec::from_config(&cfg, 0.025).layout();
        assert!((l.angle_increment - 0.25f64.to_radians()).abs() < 1e-12);
        assert!((l.angle(1080) - 135f64.to_radians()).abs() < 1e-12);
        assert_eq!((l.range_min, l.range_max), (0.03, 30.0));
        let cfg = LidarConfig {
            preset: LidarPreset::Pioneer520,
            beams: Some(11),
            sigma1: Some(0.01),
            ..LidarConfig::default()
        };
        let s = LidarSpec::from_config(&cfg, 0.1);
        assert!((s.layout().angle(0) + PI / 2.0).abs() < 1e-12);
        assert!((s.layout().angle(10) - PI / 2.0).abs() < 1e-12);
        assert_eq!((s.beams, s.sigma1, s.range_min), (11, 0.01, 0.05));
    }
}
