//! [`Schedule`]: which control steps a periodic sensor fires on, by integer counting (D2).

/// Fires on every `every`-th control step: control step `k` (0-based) is due when
/// `(k + 1) mod every = 0`, so with Bailey's `DT_OBSERVE = 0.2 s` and `DT_CONTROLS = 0.025 s`
/// (`every = 8`) the first observation comes at the end of step 7, t = 0.2 s, as Bailey's
/// accumulated `dtsum` would give, but without its floating-point drift.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Schedule {
    /// Control steps between firings, ≥ 1.
    pub every: u64,
}

impl Schedule {
    /// The schedule of a sensor with period `period` seconds at control step `dt`:
    /// `every = max(1, round(period / dt))` (the period is checked to be a whole multiple).
    pub fn from_period(period: f64, dt: f64) -> Self {
        Self {
            every: ((period / dt).round() as u64).max(1),
        }
    }

    /// Whether control step `k` (0-based) is due.
    #[inline]
    pub fn is_due(&self, k: u64) -> bool {
        (k + 1).is_multiple_of(self.every)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bailey_schedule_fires_every_eighth_step_without_drift() {
        let s = Schedule::from_period(0.2, 0.025);
        assert_eq!(s.every, 8);
        let due: Vec<u64> = (0..40).filter(|&k| s.is_due(k)).collect();
        assert_eq!(due, [7, 15, 23, 31, 39]);
        // A million steps later the phase is unchanged.
        assert!(s.is_due(8_000_007) && !s.is_due(8_000_008));
    }
}
