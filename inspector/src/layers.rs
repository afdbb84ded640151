//! [`Layers`]: which parts of the canvas are drawn.

/// The canvas layers, each toggled by a checkbox of the same name.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Layers {
    /// World geometry and landmarks.
    pub world: bool,
    /// The true path up to the cursor.
    pub truth: bool,
    /// Each estimator's path and current pose.
    pub estimates: bool,
    /// Particle clouds.
    pub particles: bool,
    /// Estimated landmark means with 2σ ellipses.
    pub landmark_estimates: bool,
    /// The optimiser swarm of the step on display.
    pub swarm: bool,
    /// Lidar rays and hits.
    pub lidar: bool,
    /// Occupancy grids of grid SLAM estimators.
    pub occupancy: bool,
    /// The likelihood field of map-based localisers (`amcl`).
    pub likelihood: bool,
    /// The methane plume's concentration.
    pub methane: bool,
    /// Inspection targets.
    pub inspection: bool,
    /// Per estimator (scenario order): whether it is drawn at all.
    pub estimator_visible: Vec<bool>,
}

impl Default for Layers {
    fn default() -> Self {
        Self {
            world: true,
            truth: true,
            estimates: true,
            particles: true,
            landmark_estimates: true,
            swarm: false,
            lidar: false,
            occupancy: true,
            likelihood: false,
            methane: false,
            inspection: true,
            estimator_visible: Vec::new(),
        }
    }
}

impl Layers {
    /// The toggles with their labels, in panel order.
    pub fn toggles(&mut self) -> [(&'static str, &mut bool); 11] {
        [
            ("World and landmarks", &mut self.world),
            ("True path", &mut self.truth),
            ("Estimated paths", &mut self.estimates),
            ("Particles", &mut self.particles),
            ("Landmark estimates (2σ)", &mut self.landmark_estimates),
            ("Optimiser swarm", &mut self.swarm),
            ("Lidar rays", &mut self.lidar),
            ("Occupancy grid", &mut self.occupancy),
            ("Likelihood field (amcl)", &mut self.likelihood),
            ("Methane plume", &mut self.methane),
            ("Inspection targets", &mut self.inspection),
        ]
    }

    /// The names [`Self::set`] accepts, in panel order.
    pub const NAMES: [&'static str; 11] = [
        "world",
        "truth",
        "estimates",
        "particles",
        "landmarks",
        "swarm",
        "lidar",
        "occupancy",
        "likelihood",
        "methane",
        "inspection",
    ];

    /// Turns the layer called `name` (one of [`Self::NAMES`]) on or off; false if unknown.
    pub fn set(&mut self, name: &str, on: bool) -> bool {
        match Self::NAMES.iter().position(|n| *n == name) {
            Some(k) => {
                *self.toggles()[k].1 = on;
                true
            }
            None => false,
        }
    }

    /// Whether estimator `i` is drawn.
    pub fn shows_estimator(&self, i: usize) -> bool {
        self.estimates && self.estimator_visible.get(i).copied().unwrap_or(true)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_match_toggles() {
        let mut l = Layers::default();
        assert!(!l.lidar);
        assert!(l.set("lidar", true) && l.lidar);
        assert!(l.set("world", false) && !l.world);
        assert!(l.set("landmarks", false) && !l.landmark_estimates);
        assert!(!l.set("nope", true));
        assert!(!l.likelihood);
        assert!(l.set("likelihood", true) && l.likelihood);
    }
}
