//! Click-to-inspect: the thing under the pointer (robot, true landmark, estimated landmark,
//! particle) and its details at the step on display.

use crate::session::Session;
use crate::view_transform::ViewTransform;
use egui::Pos2;
use swarmslam_core::Point2;

/// How close a click must be to a thing to pick it, screen points.
pub const PICK_RADIUS: f32 = 10.0;

/// What was clicked.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Selection {
    /// The robot (true pose).
    Robot,
    /// A true landmark, by id.
    Landmark(u32),
    /// Entry `index` of estimator `estimator`'s map.
    EstimatedLandmark {
        /// Estimator index (scenario order).
        estimator: usize,
        /// Index in its map.
        index: usize,
    },
    /// Particle `index` of estimator `estimator`.
    Particle {
        /// Estimator index (scenario order).
        estimator: usize,
        /// Particle index.
        index: usize,
    },
}

impl Selection {
    /// The closest thing to screen position `at` within `PICK_RADIUS` (10 screen points); ties go to the robot,
    /// then true landmarks, estimated landmarks, particles. `visible(i)`: estimator i is drawn.
    pub fn pick(
        session: &Session,
        view: &ViewTransform,
        at: Pos2,
        visible: impl Fn(usize) -> bool,
    ) -> Option<Self> {
        let mut best: Option<(f32, Self)> = None;
        let mut consider = |p: Point2, s: Self| {
            let d = view.to_screen(p).distance(at);
            if d <= PICK_RADIUS && best.is_none_or(|(bd, _)| d < bd) {
                best = Some((d, s));
            }
        };
        let now = session.current();
        consider(now.truth.position(), Self::Robot);
        for l in &session.layout().landmarks {
            consider(l.position, Self::Landmark(l.id));
        }
        for (estimator, e) in now.estimators.iter().enumerate() {
            if !visible(estimator) {
                continue;
            }
            for (index, l) in e.landmarks.iter().enumerate() {
                consider(l.mean, Self::EstimatedLandmark { estimator, index });
            }
            for (index, (p, _)) in e.particles.iter().enumerate() {
                consider(p.position(), Self::Particle { estimator, index });
            }
        }
        best.map(|(_, s)| s)
    }

    /// Lines describing the selection at the step on display (empty if it no longer exists,
    /// e.g. a particle index after scrubbing to a step without particles).
    pub fn describe(&self, session: &Session) -> Vec<String> {
        let now = session.current();
        let ids = session.estimator_ids();
        match *self {
            Self::Robot => {
                let t = now.truth;
                vec![
                    "robot (true sensor pose)".to_owned(),
                    format!("x = {:.3} m, y = {:.3} m", t.x, t.y),
                    format!("heading = {:.1}°", t.theta.to_degrees()),
                    "drag it to kidnap the robot".to_owned(),
                ]
            }
            Self::Landmark(id) => session
                .layout()
                .landmarks
                .iter()
                .find(|l| l.id == id)
                .map(|l| {
                    let key = session.layout().key_landmarks.contains(&id);
                    let d = (l.position - now.truth.position()).norm();
                    vec![
                        format!("true landmark #{id}{}", if key { " (key)" } else { "" }),
                        format!("x = {:.3} m, y = {:.3} m", l.position.x, l.position.y),
                        format!("{d:.2} m from the robot"),
                        format!(
                            "detected this step: {}",
                            if now.observed.contains(&id) {
                                "yes"
                            } else {
                                "no"
                            }
                        ),
                    ]
                })
                .unwrap_or_default(),
            Self::EstimatedLandmark { estimator, index } => now
                .estimators
                .get(estimator)
                .and_then(|e| e.landmarks.get(index))
                .map(|l| {
                    let sx = l.cov[(0, 0)].max(0.0).sqrt();
                    let sy = l.cov[(1, 1)].max(0.0).sqrt();
                    let mut v = vec![
                        format!("{} map entry {index}", ids[estimator]),
                        format!("mean x = {:.3} m, y = {:.3} m", l.mean.x, l.mean.y),
                        format!(
                            "σx = {sx:.3} m, σy = {sy:.3} m, σxy = {:.4} m²",
                            l.cov[(0, 1)]
                        ),
                    ];
                    if let Some(id) = l.id {
                        v.push(format!("created for true landmark #{id}"));
                        if let Some(t) = session.layout().landmarks.iter().find(|t| t.id == id) {
                            v.push(format!("error {:.3} m", (l.mean - t.position).norm()));
                        }
                    }
                    v
                })
                .unwrap_or_default(),
            Self::Particle { estimator, index } => now
                .estimators
                .get(estimator)
                .and_then(|e| e.particles.get(index).map(|p| (e, p)))
                .map(|(e, (p, w))| {
                    let best = e.best_particle() == Some(index);
                    vec![
                        format!(
                            "{} particle {index}{}",
                            ids[estimator],
                            if best { " (best)" } else { "" }
                        ),
                        format!(
                            "x = {:.3} m, y = {:.3} m, θ = {:.1}°",
                            p.x,
                            p.y,
                            p.theta.to_degrees()
                        ),
                        format!("weight {w:.4e}"),
                        format!(
                            "{:.3} m from the truth",
                            (p.position() - now.truth.position()).norm()
                        ),
                    ]
                })
                .unwrap_or_default(),
        }
    }
}
