//! `kind = "amcl"` parameters. Names and defaults follow ROS `amcl` wherever ROS has the
//! parameter (so a ROS user can carry a parameter file over); the few keys of our own say so.

use crate::EstimatorError;
use serde::{Deserialize, Serialize};

/// The laser model (ROS `laser_model_type`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum LaserModel {
    /// Likelihood field (*Probabilistic Robotics* §6.4): each beam end point is scored by its
    /// distance to the nearest occupied cell. Default.
    #[default]
    LikelihoodField,
    /// Beam model (*Probabilistic Robotics* §6.3): each beam is ray cast in the map and its
    /// measured range scored against the expected one (hit, short, max and random parts).
    Beam,
}

/// Where the particles start (our key; ROS sets the start pose through `initial_pose_*` or the
/// `global_localization` service).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum AmclInit {
    /// Gaussian around the scenario's start pose with `initial_cov_xx`, `initial_cov_yy`,
    /// `initial_cov_aa` (ROS's initial-pose behaviour). Default.
    #[default]
    Local,
    /// Uniform over the map's free cells, heading uniform (ROS's `global_localization`), with
    /// `max_particles` particles.
    Global,
}

/// `kind = "amcl"`: adaptive Monte Carlo localisation on the known floor plan
/// (docs/estimators.md#amcl).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct AmclConfig {
    /// Cell size of the occupancy map rasterised from the world's static geometry, metres
    /// (our key; ROS reads it from the map). Default: 0.05.
    pub map_resolution: f64,
    /// Start distribution. Default: `local`.
    pub init: AmclInit,
    /// Initial variance of x, m² (`init = "local"`). Default: 0.25 (ROS: 0.5 m σ).
    pub initial_cov_xx: f64,
    /// Initial variance of y, m². Default: 0.25.
    pub initial_cov_yy: f64,
    /// Initial variance of the heading, rad². Default: (π/12)² ≈ 0.0685.
    pub initial_cov_aa: f64,
    /// Lower bound of the KLD-adapted particle count. Default: 100.
    pub min_particles: usize,
    /// Upper bound of the particle count. Default: 5000.
    pub max_particles: usize,
    /// KLD-sampling error bound ε between the true and the estimated distribution. Default: 0.01.
    pub kld_err: f64,
    /// Upper standard-normal quantile z_{1−δ} of KLD-sampling. Default: 0.99.
    pub kld_z: f64,
    /// KLD histogram bin size in x and y, metres (ROS's fixed kd-tree cell). Default: 0.5.
    pub kld_bin_xy: f64,
    /// KLD histogram bin size in heading, degrees (ROS's fixed kd-tree cell). Default: 10.
    pub kld_bin_theta_deg: f64,
    /// Translation, metres, that triggers a filter update. Default: 0.2.
    pub update_min_d: f64,
    /// Rotation, radians, that triggers a filter update. Default: π/6.
    pub update_min_a: f64,
    /// Filter updates between resamplings. Default: 2.
    pub resample_interval: u32,
    /// Decay rate of the long-term likelihood average (augmented MCL); 0 disables recovery.
    /// Default: 0.
    pub recovery_alpha_slow: f64,
    /// Decay rate of the short-term likelihood average (augmented MCL); 0 disables recovery.
    /// Default: 0.
    pub recovery_alpha_fast: f64,
    /// How augmented MCL's averages start (docs/estimators.md#amcl): `false` (ROS) starts both at
    /// the first update's score; `true` corrects both for a start at zero, so `w_slow` is the
    /// exponentially weighted mean of the scores seen so far and carries no trace of the start
    /// cloud. Not a ROS parameter. Default: false.
    pub recovery_bias_correction: bool,
    /// Free-space candidates scored on the current scan for each injected pose; the best one is
    /// injected (sensor-guided injection, docs/estimators.md#amcl). `1` is ROS: one uniform draw.
    /// Not a ROS parameter. Default: 1.
    pub recovery_candidates: usize,
    /// Rotation noise from rotation (odometry model α1). Default: 0.2.
    pub odom_alpha1: f64,
    /// Rotation noise from translation (α2). Default: 0.2.
    pub odom_alpha2: f64,
    /// Translation noise from translation (α3). Default: 0.2.
    pub odom_alpha3: f64,
    /// Translation noise from rotation (α4). Default: 0.2.
    pub odom_alpha4: f64,
    /// Laser model. Default: `likelihood_field`.
    pub laser_model_type: LaserModel,
    /// Beams used per scan, evenly sub-sampled. Default: 30.
    pub laser_max_beams: usize,
    /// Weight of the hit (Gaussian) part. Default: 0.95.
    pub laser_z_hit: f64,
    /// Weight of the short-reading part (beam model only). Default: 0.1.
    pub laser_z_short: f64,
    /// Weight of the max-range part (beam model only). Default: 0.05.
    pub laser_z_max: f64,
    /// Weight of the uniform random part. Default: 0.05.
    pub laser_z_rand: f64,
    /// σ of the hit part, metres. Default: 0.2.
    pub laser_sigma_hit: f64,
    /// Exponential rate of the short-reading part, 1/m (beam model only). Default: 0.1.
    pub laser_lambda_short: f64,
    /// Largest distance to an obstacle the likelihood field resolves, metres. Default: 2.0.
    pub laser_likelihood_max_dist: f64,
}

impl Default for AmclConfig {
    fn default() -> Self {
        Self {
            map_resolution: 0.05,
            init: AmclInit::Local,
            initial_cov_xx: 0.25,
            initial_cov_yy: 0.25,
            initial_cov_aa: (std::f64::consts::PI / 12.0).powi(2),
            min_particles: 100,
            max_particles: 5000,
            kld_err: 0.01,
            kld_z: 0.99,
            kld_bin_xy: 0.5,
            kld_bin_theta_deg: 10.0,
            update_min_d: 0.2,
            update_min_a: std::f64::consts::PI / 6.0,
            resample_interval: 2,
            recovery_alpha_slow: 0.0,
            recovery_alpha_fast: 0.0,
            recovery_bias_correction: false,
            recovery_candidates: 1,
            odom_alpha1: 0.2,
            odom_alpha2: 0.2,
            odom_alpha3: 0.2,
            odom_alpha4: 0.2,
            laser_model_type: LaserModel::LikelihoodField,
            laser_max_beams: 30,
            laser_z_hit: 0.95,
            laser_z_short: 0.1,
            laser_z_max: 0.05,
            laser_z_rand: 0.05,
            laser_sigma_hit: 0.2,
            laser_lambda_short: 0.1,
            laser_likelihood_max_dist: 2.0,
        }
    }
}

/// Largest number of cells of one occupancy map (2·10⁸ cells, about 200 MB at one byte per
/// cell); a finer resolution over a larger world is refused rather than exhausting memory.
pub const MAX_MAP_CELLS: usize = 200_000_000;

/// Most particles one filter may hold.
pub const MAX_AMCL_PARTICLES: usize = 1_000_000;

/// Most free-space candidates scored per injected pose (`recovery_candidates`).
pub const MAX_RECOVERY_CANDIDATES: usize = 10_000;

impl AmclConfig {
    /// Checks every parameter; the error names the key.
    ///
    /// # Errors
    /// [`EstimatorError::InvalidParameter`].
    pub fn validate(&self) -> Result<(), EstimatorError> {
        let bad = |field: &str, message: String| {
            Err(EstimatorError::InvalidParameter {
                field: field.into(),
                message,
            })
        };
        let positive = [
            ("map_resolution", self.map_resolution),
            ("kld_err", self.kld_err),
            ("kld_bin_xy", self.kld_bin_xy),
            ("kld_bin_theta_deg", self.kld_bin_theta_deg),
            ("laser_sigma_hit", self.laser_sigma_hit),
            ("laser_lambda_short", self.laser_lambda_short),
            ("laser_likelihood_max_dist", self.laser_likelihood_max_dist),
        ];
        for (field, v) in positive {
            if !(v.is_finite() && v > 0.0) {
                return bad(field, format!("must be finite and > 0, got {v}"));
            }
        }
        let non_negative = [
            ("initial_cov_xx", self.initial_cov_xx),
            ("initial_cov_yy", self.initial_cov_yy),
            ("initial_cov_aa", self.initial_cov_aa),
            ("update_min_d", self.update_min_d),
            ("update_min_a", self.update_min_a),
            ("odom_alpha1", self.odom_alpha1),
            ("odom_alpha2", self.odom_alpha2),
            ("odom_alpha3", self.odom_alpha3),
            ("odom_alpha4", self.odom_alpha4),
        ];
        for (field, v) in non_negative {
            if !(v.is_finite() && v >= 0.0) {
                return bad(field, format!("must be finite and ≥ 0, got {v}"));
            }
        }
        let probabilities = [
            ("kld_z", self.kld_z),
            ("recovery_alpha_slow", self.recovery_alpha_slow),
            ("recovery_alpha_fast", self.recovery_alpha_fast),
            ("laser_z_hit", self.laser_z_hit),
            ("laser_z_short", self.laser_z_short),
            ("laser_z_max", self.laser_z_max),
            ("laser_z_rand", self.laser_z_rand),
        ];
        for (field, v) in probabilities {
            if !(v.is_finite() && (0.0..=1.0).contains(&v)) {
                return bad(field, format!("must be in [0, 1], got {v}"));
            }
        }
        if self.kld_z == 0.0 {
            return bad("kld_z", "must be > 0".into());
        }
        let mix = match self.laser_model_type {
            LaserModel::LikelihoodField => self.laser_z_hit + self.laser_z_rand,
            LaserModel::Beam => {
                self.laser_z_hit + self.laser_z_short + self.laser_z_max + self.laser_z_rand
            }
        };
        if mix <= 0.0 {
            return bad(
                "laser_z_hit",
                "the laser model's weights z_hit, z_rand (and z_short, z_max for the beam model) \
                 are all 0"
                    .into(),
            );
        }
        if !(1..=MAX_AMCL_PARTICLES).contains(&self.min_particles) {
            return bad(
                "min_particles",
                format!(
                    "must be in 1..={MAX_AMCL_PARTICLES}, got {}",
                    self.min_particles
                ),
            );
        }
        if !(self.min_particles..=MAX_AMCL_PARTICLES).contains(&self.max_particles) {
            return bad(
                "max_particles",
                format!(
                    "must be in min_particles..={MAX_AMCL_PARTICLES} (min_particles = {}), got {}",
                    self.min_particles, self.max_particles
                ),
            );
        }
        if !(1..=MAX_RECOVERY_CANDIDATES).contains(&self.recovery_candidates) {
            return bad(
                "recovery_candidates",
                format!(
                    "must be in 1..={MAX_RECOVERY_CANDIDATES}, got {}",
                    self.recovery_candidates
                ),
            );
        }
        if self.resample_interval == 0 {
            return bad("resample_interval", "must be ≥ 1".into());
        }
        if self.laser_max_beams < 2 {
            return bad(
                "laser_max_beams",
                format!("must be ≥ 2, got {}", self.laser_max_beams),
            );
        }
        let (slow, fast) = (self.recovery_alpha_slow, self.recovery_alpha_fast);
        if (slow > 0.0 || fast > 0.0) && !(slow > 0.0 && slow < fast) {
            return bad(
                "recovery_alpha_slow",
                format!(
                    "recovery needs 0 < recovery_alpha_slow < recovery_alpha_fast ≤ 1 (or both 0 \
                     to disable it), got {slow} and {fast}"
                ),
            );
        }
        Ok(())
    }

    /// Whether augmented MCL's random-pose injection is on.
    pub fn recovery(&self) -> bool {
        self.recovery_alpha_slow > 0.0 && self.recovery_alpha_fast > 0.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn field_of(c: AmclConfig) -> String {
        match c.validate() {
            Err(EstimatorError::InvalidParameter { field, .. }) => field,
            other => panic!("expected an invalid parameter, got {other:?}"),
        }
    }

    #[test]
    fn defaults_are_valid_and_bad_values_name_their_key() {
        AmclConfig::default().validate().unwrap();
        let d = AmclConfig::default;
        assert_eq!(
            field_of(AmclConfig {
                map_resolution: 0.0,
                ..d()
            }),
            "map_resolution"
        );
        assert_eq!(
            field_of(AmclConfig {
                map_resolution: f64::NAN,
                ..d()
            }),
            "map_resolution"
        );
        assert_eq!(
            field_of(AmclConfig {
                min_particles: 0,
                ..d()
            }),
            "min_particles"
        );
        assert_eq!(
            field_of(AmclConfig {
                min_particles: 600,
                max_particles: 500,
                ..d()
            }),
            "max_particles"
        );
        assert_eq!(
            field_of(AmclConfig {
                laser_z_hit: 1.5,
                ..d()
            }),
            "laser_z_hit"
        );
        assert_eq!(
            field_of(AmclConfig {
                laser_z_rand: -0.1,
                ..d()
            }),
            "laser_z_rand"
        );
        assert_eq!(field_of(AmclConfig { kld_z: 0.0, ..d() }), "kld_z");
        assert_eq!(
            field_of(AmclConfig {
                resample_interval: 0,
                ..d()
            }),
            "resample_interval"
        );
        assert_eq!(
            field_of(AmclConfig {
                laser_max_beams: 1,
                ..d()
            }),
            "laser_max_beams"
        );
        assert_eq!(
            field_of(AmclConfig {
                odom_alpha3: -1.0,
                ..d()
            }),
            "odom_alpha3"
        );
        assert_eq!(
            field_of(AmclConfig {
                recovery_alpha_slow: 0.1,
                recovery_alpha_fast: 0.01,
                ..d()
            }),
            "recovery_alpha_slow"
        );
        assert_eq!(
            field_of(AmclConfig {
                laser_z_hit: 0.0,
                laser_z_rand: 0.0,
                ..d()
            }),
            "laser_z_hit"
        );
        for recovery_candidates in [0, MAX_RECOVERY_CANDIDATES + 1] {
            assert_eq!(
                field_of(AmclConfig {
                    recovery_candidates,
                    ..d()
                }),
                "recovery_candidates"
            );
        }
        let recovering = AmclConfig {
            recovery_alpha_slow: 0.001,
            recovery_alpha_fast: 0.1,
            ..d()
        };
        recovering.validate().unwrap();
        assert!(recovering.recovery() && !d().recovery());
    }

    #[test]
    fn unknown_keys_are_rejected() {
        let e = toml::from_str::<AmclConfig>("laser_z_hitt = 0.9").unwrap_err();
        assert!(e.to_string().contains("laser_z_hitt"), "{e}");
        let c: AmclConfig = toml::from_str("init = \"global\"\nmax_particles = 20000").unwrap();
        assert_eq!((c.init, c.max_particles), (AmclInit::Global, 20000));
    }
}
