//! [`StepMean`]: what an encoder or gyro reports for a control step, the mean of its readings over
//! the step's physics steps.

/// The running mean of `N` readings over one control step's physics steps.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct StepMean<const N: usize> {
    /// Sum of each reading since the last [`StepMean::clear`].
    sum: [f64; N],
    /// Physics steps summed.
    samples: u32,
}

impl<const N: usize> StepMean<N> {
    /// No readings yet.
    pub fn new() -> Self {
        Self {
            sum: [0.0; N],
            samples: 0,
        }
    }

    /// Starts a control step: forgets the last step's readings.
    pub fn clear(&mut self) {
        *self = Self::new();
    }

    /// Adds one physics step's readings.
    pub fn add(&mut self, readings: [f64; N]) {
        for (sum, x) in self.sum.iter_mut().zip(readings) {
            *sum += x;
        }
        self.samples += 1;
    }

    /// The mean of each reading this step; `None` if no physics step was read (kinematic truth).
    pub fn mean(&self) -> Option<[f64; N]> {
        if self.samples == 0 {
            return None;
        }
        let k = 1.0 / f64::from(self.samples);
        Some(self.sum.map(|s| s * k))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_mean_is_over_the_steps_since_the_last_clear() {
        let mut m = StepMean::<2>::new();
        assert_eq!(m.mean(), None);
        m.add([1.0, -2.0]);
        m.add([3.0, 4.0]);
        assert_eq!(m.mean(), Some([2.0, 1.0]));
        m.clear();
        assert_eq!(m.mean(), None);
        m.add([5.0, 6.0]);
        assert_eq!(m.mean(), Some([5.0, 6.0]));
    }
}
