//! [`Session`]: one trial of a scenario stepped by the inspector, with its recorded history.

use super::{EstimatorFrame, GridHistory, Snapshot};
use crate::InspectorError;
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::sync::Arc;
use std::time::Instant;
use swarmslam_core::{Pose2, ScanLayout, TrueIds};
use swarmslam_envs::scenario::Scenario;
use swarmslam_envs::trial_setup::{SetupError, TrialSetup};
use swarmslam_estimators::Estimator;
use swarmslam_sim::debug_draw::{DebugShape, draw_world};
use swarmslam_sim::{Simulation, WorldLayout};

/// Particles and swarms are kept for this many most recent steps only (older snapshots keep
/// poses, maps and numbers): a 1000-particle filter over a long run would otherwise hold
/// gigabytes.
pub const HEAVY_HISTORY_STEPS: usize = 2000;

/// Trial 0 of a scenario, as `swarmslam run` runs it (seed `trial_seed(seed, 0)`, every
/// estimator stepped on the same frame, D1), one control step at a time, with the state after
/// every step recorded so that the view can scrub back without re-simulating.
///
/// The *cursor* is the recorded step on display. [`Session::step`] moves it forward: through the
/// recording if it is behind, else by simulating one more step.
pub struct Session {
    scenario: Scenario,
    sim: Simulation,
    estimators: Vec<Box<dyn Estimator>>,
    ids: Vec<String>,
    layout: WorldLayout,
    shapes: Vec<DebugShape>,
    history: Vec<Snapshot>,
    grids: Vec<Option<GridHistory>>,
    lidar: Option<Arc<ScanLayout>>,
    cursor: usize,
    /// Set once a step panicked: the session does not simulate past it.
    failed: Option<String>,
}

impl Session {
    /// Builds trial 0 with [`TrialSetup`] (simulation, estimators and what they need, e.g. the
    /// reference-scan database of `mcl`) and records the initial state.
    ///
    /// # Errors
    /// [`InspectorError::Simulation`] or [`InspectorError::Estimator`].
    pub fn new(scenario: Scenario) -> Result<Self, InspectorError> {
        let TrialSetup {
            sim, estimators, ..
        } = TrialSetup::for_trial(&scenario, 0).map_err(|e| match e {
            SetupError::Simulation(e) => InspectorError::Simulation(e),
            SetupError::Estimator { id, source } => InspectorError::Estimator { id, source },
        })?;
        let ids = scenario
            .estimators()
            .iter()
            .map(|e| e.id().to_owned())
            .collect();
        let layout = sim.world().layout.clone();
        let mut shapes = Vec::new();
        draw_world(&layout, &mut shapes);
        let grids = estimators
            .iter()
            .map(|e| e.occupancy().map(GridHistory::new))
            .collect();
        let lidar = sim.lidar_layout();
        let mut session = Self {
            scenario,
            sim,
            estimators,
            ids,
            layout,
            shapes,
            history: Vec::new(),
            grids,
            lidar,
            cursor: 0,
            failed: None,
        };
        let first = session.capture(vec![0.0; session.estimators.len()]);
        session.history.push(first);
        Ok(session)
    }

    /// The scenario being inspected.
    pub fn scenario(&self) -> &Scenario {
        &self.scenario
    }

    /// The likelihood field of estimator `i` (`amcl`), if it has one.
    pub fn likelihood_field(
        &self,
        i: usize,
    ) -> Option<&swarmslam_estimators::localisation::amcl::LikelihoodField> {
        self.estimators.get(i)?.likelihood_field()
    }

    /// The estimator ids, in scenario order.
    pub fn estimator_ids(&self) -> &[String] {
        &self.ids
    }

    /// The world's layout (trial 0).
    pub fn layout(&self) -> &WorldLayout {
        &self.layout
    }

    /// The world's static drawing: bounds, obstacles, landmarks, inspection targets, leak
    /// source ([`draw_world`]; movers are drawn at the time on display).
    pub fn world_shapes(&self) -> &[DebugShape] {
        &self.shapes
    }

    /// The control step, seconds.
    pub fn dt(&self) -> f64 {
        self.sim.dt()
    }

    /// Every recorded step, oldest first (index = step number).
    pub fn history(&self) -> &[Snapshot] {
        &self.history
    }

    /// Index of the snapshot on display.
    pub fn cursor(&self) -> usize {
        self.cursor
    }

    /// The snapshot on display.
    pub fn current(&self) -> &Snapshot {
        &self.history[self.cursor]
    }

    /// Shows recorded step `index` (clamped to the recording).
    pub fn set_cursor(&mut self, index: usize) {
        self.cursor = index.min(self.history.len() - 1);
    }

    /// True if the cursor is on the newest recorded step (where simulation continues).
    pub fn is_live(&self) -> bool {
        self.cursor + 1 == self.history.len()
    }

    /// True if the trial has ended (route complete, time limit, or a terminal status).
    pub fn is_finished(&self) -> bool {
        self.sim.is_done()
    }

    /// The occupancy grid history of estimator `i`, if it maps into a grid.
    pub fn grid(&self, i: usize) -> Option<&GridHistory> {
        self.grids.get(i).and_then(Option::as_ref)
    }

    /// Moves the cursor one step forward: replays the recording, or simulates one control step
    /// when the cursor is at its end. Returns `Ok(false)` (and does nothing) at the end of the
    /// trial, or after a failed step.
    ///
    /// # Errors
    /// [`InspectorError::Step`] if the simulation or an estimator panics in this step (a defect,
    /// or an input nothing validated): the panic is caught, nothing of the step is recorded, and
    /// the session keeps its history but simulates no further.
    pub fn step(&mut self) -> Result<bool, InspectorError> {
        if !self.is_live() {
            self.cursor += 1;
            return Ok(true);
        }
        if self.sim.is_done() || self.failed.is_some() {
            return Ok(false);
        }
        let t = self.current().t;
        let fail = |s: &mut Self, what: String, payload: Box<dyn std::any::Any + Send>| {
            let message = panic_message(payload.as_ref());
            s.failed = Some(message.clone());
            InspectorError::Step { what, t, message }
        };
        let sim = &mut self.sim;
        if let Err(p) = catch_unwind(AssertUnwindSafe(|| sim.step(None))) {
            return Err(fail(self, "the simulation".to_owned(), p));
        }
        let frame = self.sim.frame();
        let step = frame.step;
        let mut times = Vec::with_capacity(self.estimators.len());
        let mut panicked = None;
        for (i, est) in self.estimators.iter_mut().enumerate() {
            let start = Instant::now();
            if let Err(p) = catch_unwind(AssertUnwindSafe(|| est.step(frame))) {
                panicked = Some((i, p));
                break;
            }
            times.push(start.elapsed().as_secs_f64() * 1e6);
        }
        if let Some((i, p)) = panicked {
            let what = format!("estimator `{}`", self.ids[i]);
            return Err(fail(self, what, p));
        }
        for (grid, est) in self.grids.iter_mut().zip(&self.estimators) {
            if let (Some(h), Some(g)) = (grid.as_mut(), est.occupancy()) {
                h.record(g, step);
            }
        }
        let snapshot = self.capture(times);
        self.history.push(snapshot);
        self.cursor = self.history.len() - 1;
        self.trim_heavy();
        Ok(true)
    }

    /// The message of the panic that stopped the session, if a step failed.
    pub fn failure(&self) -> Option<&str> {
        self.failed.as_deref()
    }

    /// Moves the cursor one step back (no-op at the start).
    pub fn step_back(&mut self) {
        self.cursor = self.cursor.saturating_sub(1);
    }

    /// Kidnaps the robot to `position` (heading kept) now; the estimators are not told, as with
    /// a scripted kidnap event. Only at the newest recorded step.
    ///
    /// # Errors
    /// [`InspectorError::NotLive`] when the cursor is scrubbed back.
    pub fn kidnap_to(&mut self, position: [f64; 2]) -> Result<(), InspectorError> {
        if !self.is_live() {
            return Err(InspectorError::NotLive);
        }
        let heading = self.sim.truth().theta;
        self.sim
            .kidnap(Pose2::new(position[0], position[1], heading));
        let truth = self.sim.truth();
        let last = self
            .history
            .last_mut()
            .expect("a session always holds its initial snapshot");
        last.truth = truth;
        last.kidnapped = true;
        Ok(())
    }

    /// The state now, as a snapshot (`times`: each estimator's step time, µs).
    fn capture(&self, times: Vec<f64>) -> Snapshot {
        let frame = self.sim.frame();
        let estimators = self
            .estimators
            .iter()
            .zip(times)
            .map(|(est, step_time_us)| {
                let mut particles = Vec::new();
                est.particles(&mut particles);
                let mut swarm = Vec::new();
                let swarm_agents = est.swarm(&mut swarm);
                EstimatorFrame {
                    pose: est.pose(),
                    particles,
                    landmarks: est.landmarks(),
                    swarm,
                    swarm_agents,
                    diagnostics: est.diagnostics(),
                    step_time_us,
                }
            })
            .collect();
        let observed = frame
            .landmarks
            .as_ref()
            .map(|o| {
                o.ids
                    .for_known_association()
                    .iter()
                    .copied()
                    .filter(|&id| id != TrueIds::CLUTTER)
                    .collect()
            })
            .unwrap_or_default();
        Snapshot {
            step: self.sim.step_index(),
            t: self.sim.time(),
            truth: self.sim.truth(),
            estimators,
            lidar: frame.lidar.as_ref().map(|s| s.ranges.clone()),
            observed,
            kidnapped: false,
            mover_times: self.sim.world().mover_times().collect(),
        }
    }

    /// Frees the particles and swarms of the snapshot that just fell out of the recent window.
    fn trim_heavy(&mut self) {
        if let Some(old) = self
            .history
            .len()
            .checked_sub(HEAVY_HISTORY_STEPS + 1)
            .and_then(|i| self.history.get_mut(i))
        {
            for e in &mut old.estimators {
                e.particles = Vec::new();
                e.swarm = Vec::new();
            }
        }
    }

    /// The lidar scan on display: the newest at or before the cursor, with the truth it was
    /// taken from (within the last 50 steps, so a stale scan is not drawn).
    pub fn recent_scan(&self) -> Option<(&Snapshot, &[f64])> {
        let lo = self.cursor.saturating_sub(50);
        self.history[lo..=self.cursor]
            .iter()
            .rev()
            .find_map(|s| s.lidar.as_deref().map(|r| (s, r)))
    }

    /// The lidar's beam layout, if the scenario has a lidar.
    pub fn lidar_layout(&self) -> Option<&ScanLayout> {
        self.lidar.as_deref()
    }
}

/// The text of a panic payload (`&str` or `String`, as `panic!` makes them).
fn panic_message(payload: &(dyn std::any::Any + Send)) -> String {
    payload
        .downcast_ref::<&str>()
        .map(|s| (*s).to_owned())
        .or_else(|| payload.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "a panic without a message".to_owned())
}

#[cfg(test)]
mod tests {
    use super::*;
    use swarmslam_core::{PoseEstimate, SensorFrame};

    /// An estimator that panics on its third step: what a defect in an estimator looks like.
    struct PanicsOnThirdStep(u32);

    impl Estimator for PanicsOnThirdStep {
        fn step(&mut self, _frame: &SensorFrame) {
            self.0 += 1;
            assert!(self.0 < 3, "index out of bounds in step {}", self.0);
        }
        fn pose(&self) -> PoseEstimate {
            PoseEstimate::certain(Pose2::default())
        }
    }

    #[test]
    fn a_panicking_estimator_stops_the_session_with_its_message_and_keeps_the_history() {
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/fixtures/small.toml");
        let mut s = Session::new(Scenario::load(path).unwrap()).unwrap();
        s.estimators[0] = Box::new(PanicsOnThirdStep(0));
        assert!(s.step().unwrap());
        assert!(s.step().unwrap());
        let t = s.current().t;
        let e = s.step().unwrap_err().to_string();
        let id = &s.estimator_ids()[0];
        assert!(
            e.starts_with(&format!("estimator `{id}` failed at t = {t:.2} s")),
            "{e}"
        );
        assert!(e.contains("index out of bounds in step 3"), "{e}");
        assert_eq!(s.failure(), Some("index out of bounds in step 3"));
        // Nothing of the failed step is recorded; the session simulates no further but scrubs.
        assert_eq!(s.history().len(), 3);
        assert!(!s.step().unwrap());
        s.set_cursor(0);
        assert!(s.step().unwrap());
        assert_eq!(s.cursor(), 1);
    }
}
