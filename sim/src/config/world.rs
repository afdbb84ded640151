use super::check::Table;
use super::plume::PlumeModel;
use super::route::UNREAD_FILE;
use crate::SimError;
use serde::{Deserialize, Serialize};
use std::path::PathBuf;

/// `[world]`: which world to build, `kind = "..."` plus its parameters.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum WorldConfig {
    /// The inside of an oil-filled power-transformer tank, seen from above.
    TransformerTank(TankConfig),
    /// A 20 × 20 m urban gas-pipeline block with valve wells, regulator boxes and a leak.
    PipelineDistrict(DistrictConfig),
    /// Open ground with point landmarks (Bailey-style), optional objects and walls.
    LandmarkField(FieldConfig),
    /// A closed loop round a building with trees, lamp posts and parked cars (P3, docs/models.md#building-loop).
    BuildingLoop(BuildingLoopConfig),
}

impl Default for WorldConfig {
    fn default() -> Self {
        WorldConfig::PipelineDistrict(DistrictConfig::default())
    }
}

/// `world.kind = "transformer_tank"`. The tank floor spans `[0, length] × [0, width]`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct TankConfig {
    /// Tank floor length along x, metres (default 4.0).
    pub length: f64,
    /// Tank floor width along y, metres (default 2.5).
    pub width: f64,
    /// Radius of each of the three winding columns, metres (default 0.3).
    pub winding_radius: f64,
    /// Include the core clamps and the tap-changer as obstacles (default true).
    pub clamps_and_tap_changer: bool,
    /// Replace the built-in point features (bolts, spacer blocks, supports) by this list `[[x, y], …]`.
    pub landmarks: Option<Vec<[f64; 2]>>,
    /// Replace the built-in inspection points (one in front of each winding, one in front of the
    /// tap-changer) by this list `[[x, y], …]`, metres.
    pub inspection_points: Option<Vec<[f64; 2]>>,
    /// The oil the sphere rolls in.
    pub oil: OilConfig,
}

impl Default for TankConfig {
    fn default() -> Self {
        Self {
            length: 4.0,
            width: 2.5,
            winding_radius: 0.3,
            clamps_and_tap_changer: true,
            landmarks: None,
            inspection_points: None,
            oil: OilConfig::default(),
        }
    }
}

/// `[world.oil]`: transformer oil properties used by the sphere's drag (docs/models.md#sphere-in-oil).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct OilConfig {
    /// Density ρ, kg/m³ (default 880, mineral transformer oil).
    pub density: f64,
    /// Dynamic viscosity μ, Pa·s (default 0.012): used for the Reynolds number and the linear
    /// (Stokes) drag term, which is negligible at the sphere's speeds.
    pub viscosity: f64,
    /// Drag coefficient C_d of the sphere (default 0.47).
    pub drag_coefficient: f64,
    /// Stationary standard deviation σ_c of the oil-current drift velocity, m/s (default 0.01).
    pub current_sigma: f64,
    /// Correlation time τ_c of the oil current, seconds (default 10).
    pub current_tau: f64,
}

impl Default for OilConfig {
    fn default() -> Self {
        Self {
            density: 880.0,
            viscosity: 0.012,
            drag_coefficient: 0.47,
            current_sigma: 0.01,
            current_tau: 10.0,
        }
    }
}

/// How much of the district's built environment to place.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum DistrictLayout {
    /// Buildings, fences, kerbs and street furniture (default).
    #[default]
    Full,
    /// Only the perimeter fence: open ground for the P1 routes, which cross the whole block.
    Open,
}

/// `world.kind = "pipeline_district"`. The block spans `[0, 20] × [0, 20]` m.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct DistrictConfig {
    /// Built environment to place (default `full`).
    pub layout: DistrictLayout,
    /// Replace the built-in landmarks (valve wells, regulator boxes, street furniture) by this list.
    pub landmarks: Option<Vec<[f64; 2]>>,
    /// Indices into the landmark list of the key landmarks reported separately
    /// (regulator box #1, #2, valve well #3). Default: the built-in ones.
    pub key_landmarks: Option<Vec<usize>>,
    /// The gas leak and its plume.
    pub leak: LeakConfig,
}

impl Default for DistrictConfig {
    fn default() -> Self {
        Self {
            layout: DistrictLayout::Full,
            landmarks: None,
            key_landmarks: None,
            leak: LeakConfig::default(),
        }
    }
}

/// `[world.leak]`: a Gaussian plume from a ground-level point source, steady unless
/// `[world.leak.plume]` makes it meander.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct LeakConfig {
    /// Whether there is a leak at all (default true).
    pub enabled: bool,
    /// Source position `[x, y]`, metres. Default: at regulator box #2.
    pub source: Option<[f64; 2]>,
    /// Emission rate Q, mg/s (default 500).
    pub emission_rate: f64,
    /// Wind speed u, m/s (default 1.0).
    pub wind_speed: f64,
    /// Direction the wind blows towards, degrees counter-clockwise from +x (default 0).
    pub wind_direction_deg: f64,
    /// Crosswind diffusion: σ_y = a · d^b with d the downwind distance in metres (default a = 0.22).
    pub diffusion_a: f64,
    /// Crosswind diffusion exponent b (default 0.9).
    pub diffusion_b: f64,
    /// Background concentration, mg/m³ (default 0).
    pub background: f64,
    /// `[world.leak.plume]`: steady (default) or meandering.
    pub plume: PlumeModel,
}

impl Default for LeakConfig {
    fn default() -> Self {
        Self {
            enabled: true,
            source: None,
            emission_rate: 500.0,
            wind_speed: 1.0,
            wind_direction_deg: 0.0,
            diffusion_a: 0.22,
            diffusion_b: 0.9,
            background: 0.0,
            plume: PlumeModel::Steady,
        }
    }
}

/// `world.kind = "landmark_field"`: open ground with point landmarks and optional objects.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct FieldConfig {
    /// Point landmarks `[[x, y], …]`, metres.
    pub landmarks: Vec<[f64; 2]>,
    /// A TOML data file whose `landmarks = [[x, y], …]` are appended (e.g.
    /// `data/bailey_example_webmap.toml`), relative to the scenario file. The scenario loader
    /// reads it and appends its landmarks to `landmarks`; the simulator reads no file, so it must
    /// be `None` by the time a world is built.
    pub landmarks_file: Option<PathBuf>,
    /// Obstacles and objects (walls, boxes, posts).
    pub objects: Vec<ObstacleConfig>,
    /// World bounds `[[x_min, y_min], [x_max, y_max]]`. Default: the box around landmarks, objects and
    /// route, grown by 10 m.
    pub bounds: Option<[[f64; 2]; 2]>,
}

/// One object of a landmark field.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "shape", rename_all = "snake_case", deny_unknown_fields)]
pub enum ObstacleConfig {
    /// A circle (post, tree, hydrant).
    Circle {
        /// Centre `[x, y]`, metres.
        center: [f64; 2],
        /// Radius, metres.
        radius: f64,
        /// If true, the centre is also a point landmark (the landmark ground truth of P2).
        #[serde(default)]
        landmark: bool,
        /// Free-text label shown in plots (e.g. "hydrant").
        #[serde(default)]
        label: String,
    },
    /// A rectangle (box, bookshelf, parked car).
    Box {
        /// Centre `[x, y]`, metres.
        center: [f64; 2],
        /// Size `[length, width]`, metres.
        size: [f64; 2],
        /// Yaw, degrees (default 0).
        #[serde(default)]
        yaw_deg: f64,
        /// If true, the centre is also a point landmark.
        #[serde(default)]
        landmark: bool,
        /// Free-text label.
        #[serde(default)]
        label: String,
    },
    /// A wall segment from `a` to `b`.
    Segment {
        /// Start `[x, y]`, metres.
        a: [f64; 2],
        /// End `[x, y]`, metres.
        b: [f64; 2],
    },
    /// The four walls of a rectangular room `[min, max]`.
    Room {
        /// Lower-left corner `[x, y]`, metres.
        min: [f64; 2],
        /// Upper-right corner `[x, y]`, metres.
        max: [f64; 2],
    },
}

/// P3's two weather conditions, mapped to lidar noise and world changes (docs/models.md#building-loop).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum WeatherCondition {
    /// Condition A: static world.
    #[default]
    Sunny,
    /// Condition B: 10 % of trees removed, 25 % of cars shifted, pedestrians and moving cars.
    Cloudy,
}

/// `world.kind = "building_loop"`: the P3 world, a building inside outer walls with gaps, trees,
/// lamp posts and parked cars placed from `layout_seed`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct BuildingLoopConfig {
    /// Seed of the world layout (trees, cars), independent of the trial seed (default 3).
    pub layout_seed: u64,
    /// Weather condition (default `sunny`).
    pub condition: WeatherCondition,
}

impl Default for BuildingLoopConfig {
    fn default() -> Self {
        Self {
            layout_seed: 3,
            condition: WeatherCondition::Sunny,
        }
    }
}

impl WorldConfig {
    /// Checks the world's parameters at key path `path` (`world`): see each kind's `validate`.
    ///
    /// # Errors
    /// [`SimError::Invalid`] naming the offending key.
    pub fn validate(&self, path: &str) -> Result<(), SimError> {
        match self {
            WorldConfig::TransformerTank(t) => t.validate(path),
            WorldConfig::PipelineDistrict(d) => d.validate(path),
            WorldConfig::LandmarkField(f) => f.validate(path),
            WorldConfig::BuildingLoop(_) => Ok(()),
        }
    }
}

impl TankConfig {
    /// Checks a tank at key path `path` (`world`): positive sizes (sides below 1 000 m), finite
    /// landmarks and inspection points, its oil.
    ///
    /// # Errors
    /// [`SimError::Invalid`] naming the offending key.
    pub fn validate(&self, path: &str) -> Result<(), SimError> {
        let at = Table(path);
        at.positive("length", self.length)?;
        at.positive("width", self.width)?;
        at.below("length", self.length, super::limits::MAX_TANK_SIDE)?;
        at.below("width", self.width, super::limits::MAX_TANK_SIDE)?;
        at.positive("winding_radius", self.winding_radius)?;
        if let Some(l) = &self.landmarks {
            at.points("landmarks", l)?;
        }
        if let Some(l) = &self.inspection_points {
            at.points("inspection_points", l)?;
        }
        self.oil.validate(&at.key("oil"))
    }
}

impl OilConfig {
    /// Checks the oil at key path `path` (`world.oil`): positive density and correlation time,
    /// non-negative viscosity, drag and current.
    ///
    /// # Errors
    /// [`SimError::Invalid`] naming the offending key.
    pub fn validate(&self, path: &str) -> Result<(), SimError> {
        let at = Table(path);
        at.positive("density", self.density)?;
        at.non_negative("viscosity", self.viscosity)?;
        at.non_negative("drag_coefficient", self.drag_coefficient)?;
        at.non_negative("current_sigma", self.current_sigma)?;
        at.positive("current_tau", self.current_tau)
    }
}

impl DistrictConfig {
    /// Checks a district at key path `path` (`world`): finite landmarks, key-landmark indices
    /// inside the landmark list (the given one, else the built-in one), its leak.
    ///
    /// # Errors
    /// [`SimError::Invalid`] naming the offending key.
    pub fn validate(&self, path: &str) -> Result<(), SimError> {
        let at = Table(path);
        if let Some(l) = &self.landmarks {
            at.points("landmarks", l)?;
        }
        if let Some(keys) = &self.key_landmarks {
            let (n, list) = match &self.landmarks {
                Some(l) => (l.len(), at.key("landmarks")),
                None => (
                    crate::worlds::district_builtin_landmark_count(),
                    "the built-in landmarks".to_owned(),
                ),
            };
            if let Some((i, k)) = keys.iter().enumerate().find(|(_, k)| **k >= n) {
                return Err(at.invalid(
                    &format!("key_landmarks[{i}]"),
                    format!("index {k} is past the end of {list} ({n} entries)"),
                ));
            }
            at.list_len("key_landmarks", keys.len())?;
        }
        self.leak.validate(&at.key("leak"))
    }
}

impl LeakConfig {
    /// Checks the leak at key path `path` (`world.leak`), enabled or not: a finite source and
    /// wind direction, positive wind speed and diffusion, non-negative emission and background,
    /// the plume model's parameters ([`PlumeModel::validate`]).
    ///
    /// # Errors
    /// [`SimError::Invalid`] naming the offending key.
    pub fn validate(&self, path: &str) -> Result<(), SimError> {
        let at = Table(path);
        if let Some(s) = self.source {
            at.point("source", s)?;
        }
        at.non_negative("emission_rate", self.emission_rate)?;
        at.positive("wind_speed", self.wind_speed)?;
        at.finite("wind_direction_deg", self.wind_direction_deg)?;
        at.positive("diffusion_a", self.diffusion_a)?;
        at.positive("diffusion_b", self.diffusion_b)?;
        at.non_negative("background", self.background)?;
        self.plume.validate(&at.key("plume"))
    }
}

impl FieldConfig {
    /// Checks a landmark field at key path `path` (`world`): finite landmarks, no unread
    /// `landmarks_file`, at most `MAX_LIST` objects, each valid, non-empty bounds.
    ///
    /// # Errors
    /// [`SimError::Invalid`] naming the offending key.
    pub fn validate(&self, path: &str) -> Result<(), SimError> {
        let at = Table(path);
        at.points("landmarks", &self.landmarks)?;
        if self.landmarks_file.is_some() {
            return Err(at.invalid("landmarks_file", UNREAD_FILE));
        }
        at.list_len("objects", self.objects.len())?;
        for (i, o) in self.objects.iter().enumerate() {
            o.validate(&at.key(&format!("objects[{i}]")))?;
        }
        if let Some([min, max]) = self.bounds {
            at.rectangle("bounds[0]", "bounds[1]", min, max)?;
        }
        Ok(())
    }
}

impl ObstacleConfig {
    /// Checks the object at key path `path` (`world.objects[i]`): finite points, positive sizes,
    /// a segment's two distinct ends, a room's non-empty rectangle.
    ///
    /// # Errors
    /// [`SimError::Invalid`] naming the offending key.
    pub fn validate(&self, path: &str) -> Result<(), SimError> {
        let at = Table(path);
        match self {
            ObstacleConfig::Circle { center, radius, .. } => {
                at.point("center", *center)?;
                at.positive("radius", *radius)
            }
            ObstacleConfig::Box {
                center,
                size,
                yaw_deg,
                ..
            } => {
                at.point("center", *center)?;
                at.positive("size[0]", size[0])?;
                at.positive("size[1]", size[1])?;
                at.finite("yaw_deg", *yaw_deg)
            }
            ObstacleConfig::Segment { a, b } => {
                at.point("a", *a)?;
                at.point("b", *b)?;
                // Also rejects ends so close that the length underflows to 0.
                let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
                if a == b || (dx * dx + dy * dy).sqrt() <= 0.0 {
                    return Err(at.invalid("b", "a wall segment needs two distinct ends"));
                }
                Ok(())
            }
            ObstacleConfig::Room { min, max } => at.rectangle("min", "max", *min, *max),
        }
    }
}
