//! A driven wheel that can spin or lock: its surface speed is a state of its own, so the encoder
//! that reads it sees wheel slip (docs/models.md#bicycle-model).
//!
//! The wheel (or an axle's pair of wheels) has an equivalent mass `m_w = J / r²` at its rim. Each
//! physics step of `Δt` its motor or brake applies a rim force `F_m`, and the tyre passes a
//! longitudinal force `F_x` between rim and ground:
//!
//! ```text
//! m_w (s' − s) / Δt = F_m − F_x,      F_x = C (s' − u)   while the tyre grips
//! ```
//!
//! with `s` the wheel's surface speed, `u` the ground's speed under the contact point along the
//! wheel, and `C` the longitudinal slip stiffness (N per m/s). The grip force is solved implicitly
//! in `s'` ([`Wheel::grip_force`], then [`Wheel::roll`]): `C Δt` is far larger than `m_w`, and the explicit update would
//! ring. When the tyre cannot pass it (the friction circle, applied by the caller), the tyre
//! passes less, and the difference spins the wheel up under traction or slows it down (towards a
//! lock) under braking ([`Wheel::slide`]); the wheel grips again once the motor's force fits.

/// One wheel's spin state.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Wheel {
    /// Surface speed `s = ω r`, m/s.
    pub speed: f64,
    /// Equivalent rim mass `m_w = J / r²`, kg.
    mass: f64,
}

impl Wheel {
    /// A wheel at rest with equivalent rim mass `mass` (kg).
    pub fn new(mass: f64) -> Self {
        Self { speed: 0.0, mass }
    }

    /// The longitudinal force (N) the tyre passes to the ground during a step of `dt` if it grips
    /// throughout: the implicit solution of the module doc's equations for motor force `motor`
    /// (N), ground speed `ground` (m/s) and slip stiffness `stiffness` (N·s/m).
    pub fn grip_force(&self, motor: f64, ground: f64, stiffness: f64, dt: f64) -> f64 {
        stiffness * (self.mass * (self.speed - ground) + dt * motor) / (self.mass + dt * stiffness)
    }

    /// Ends a step in which the tyre passed all of the grip force `grip` ([`Wheel::grip_force`]):
    /// the wheel rolls with the slip `grip / stiffness` over the ground speed `ground`.
    pub fn roll(&mut self, grip: f64, ground: f64, stiffness: f64) {
        self.speed = ground + grip / stiffness;
    }

    /// Ends a step of `dt` in which the tyre passed only `passed` (N) of the motor force `motor`:
    /// the remainder spins the wheel up (traction) or slows it towards a lock (braking).
    pub fn slide(&mut self, motor: f64, passed: f64, dt: f64) {
        self.speed += dt * (motor - passed) / self.mass;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A gripping wheel rolls at the ground's speed plus the slip its force needs; a wheel whose
    /// tyre passes less than the motor pushes spins up.
    #[test]
    fn a_gripping_wheel_rolls_and_a_saturated_one_spins() {
        let (stiffness, dt) = (20_000.0, 0.01);
        let mut w = Wheel::new(25.0);
        w.speed = 2.0;
        let grip = w.grip_force(3000.0, 2.0, stiffness, dt);
        assert!(grip > 0.0 && grip < 3000.0, "{grip}");
        w.roll(grip, 2.0, stiffness);
        assert!((w.speed - (2.0 + grip / stiffness)).abs() < 1e-12);
        // Steady rolling under a constant force: the slip settles where C (s − u) = F_m.
        for _ in 0..200 {
            let g = w.grip_force(3000.0, 2.0, stiffness, dt);
            w.roll(g, 2.0, stiffness);
        }
        assert!(
            (w.speed - (2.0 + 3000.0 / stiffness)).abs() < 1e-9,
            "{}",
            w.speed
        );
        // The tyre passes only 1 000 N: the other 2 000 N spin the wheel up by 0.8 m/s.
        let before = w.speed;
        w.slide(3000.0, 1000.0, dt);
        assert!((w.speed - before - 0.8).abs() < 1e-12, "{}", w.speed);
    }
}
