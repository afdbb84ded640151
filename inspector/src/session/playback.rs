//! [`Playback`]: play/pause and speed, turned into a number of control steps per frame.

/// Slowest playback speed (simulated seconds per wall-clock second).
pub const MIN_SPEED: f64 = 0.1;
/// Fastest playback speed.
pub const MAX_SPEED: f64 = 100.0;
/// At most this many control steps per frame, so a slow machine stays responsive.
const MAX_STEPS_PER_FRAME: usize = 500;

/// The playback clock: while playing, `speed` simulated seconds pass per wall-clock second.
#[derive(Clone, Debug, PartialEq)]
pub struct Playback {
    /// Whether time advances by itself.
    pub playing: bool,
    /// Speed factor in `[MIN_SPEED, MAX_SPEED]`.
    pub speed: f64,
    /// Fraction of a control step carried over to the next frame.
    carry: f64,
}

impl Default for Playback {
    fn default() -> Self {
        Self {
            playing: false,
            speed: 1.0,
            carry: 0.0,
        }
    }
}

impl Playback {
    /// The number of control steps (of `dt` seconds) due after `frame_dt` wall-clock seconds; 0
    /// when paused. Non-finite or negative inputs count as no time.
    pub fn steps_due(&mut self, frame_dt: f64, dt: f64) -> usize {
        let usable = |v: f64| v.is_finite() && v > 0.0;
        if !self.playing || !usable(dt) || !usable(frame_dt) {
            self.carry = 0.0;
            return 0;
        }
        let speed = self.speed.clamp(MIN_SPEED, MAX_SPEED);
        let due = self.carry + frame_dt * speed / dt;
        let whole = due.floor();
        self.carry = due - whole;
        (whole as usize).min(MAX_STEPS_PER_FRAME)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn steps_accumulate_fractions_and_respect_pause() {
        let mut p = Playback {
            playing: true,
            speed: 0.5,
            ..Playback::default()
        };
        // 0.5 × 0.1 s / 0.1 s = half a step per frame: one step every second frame.
        let steps: Vec<usize> = (0..6).map(|_| p.steps_due(0.1, 0.1)).collect();
        assert_eq!(steps.iter().sum::<usize>(), 3);
        p.speed = 100.0;
        assert_eq!(p.steps_due(1.0 / 50.0, 0.1), 20);
        p.playing = false;
        assert_eq!(p.steps_due(1.0, 0.1), 0);
        p.playing = true;
        p.speed = 1e9;
        assert_eq!(p.steps_due(10.0, 0.1), MAX_STEPS_PER_FRAME);
        assert_eq!(p.steps_due(f64::NAN, 0.1), 0);
    }
}
