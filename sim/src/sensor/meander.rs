//! [`MeanderingPlume`]: the leak's plume under a fluctuating wind direction
//! (docs/models.md#meandering-plume).

use super::Plume;
use rand::Rng;
use rand_distr::StandardNormal;
use swarmslam_core::{Point2, SimRng};

/// The smallest instantaneous crosswind spread, as a fraction of the steady plume's σ_y: where
/// the meander's variance would leave less, the spread is held here (and the time mean there is
/// wider than the steady plume).
pub const MIN_RELATIVE_SPREAD: f64 = 0.2;

/// Most wind-direction steps a plume remembers: the history reaches the farthest corner of the
/// world, but no further back than this many control steps (a very slow wind in a fine control
/// step); points whose gas is older take the oldest remembered centreline offset.
pub const MAX_HISTORY_STEPS: usize = 1 << 20;

/// A meandering Gaussian plume (Gifford's fluctuating plume with the centreline advected by an
/// Ornstein–Uhlenbeck wind direction): the steady [`Plume`] it is built on is its time mean.
///
/// The wind blows at the plume's speed `u` towards `θ₀ + φ(t)`, where `θ₀` is the plume's wind
/// direction and `φ` an Ornstein–Uhlenbeck process of stationary standard deviation σ_φ and
/// correlation time τ, advanced exactly once per control step `Δt`:
///
/// ```text
/// φ_{k+1} = ρ φ_k + σ_φ √(1 − ρ²) ξ_k,   ρ = exp(−Δt / τ),   ξ_k ~ N(0, 1),   φ_0 ~ N(0, σ_φ²)
/// ```
///
/// The wind is uniform in space, so the gas released at time `t − T` has moved crosswind (in the
/// frame of `θ₀`) by `y_c(T) = Σ u Δt sin φ` over the steps since; it sits at downwind distance
/// `≈ u T`. A point at downwind distance `d` and crosswind offset `c` therefore sees the gas
/// released `T = d / u` ago, spread about that centreline by the relative spread `σ_r`:
///
/// ```text
/// C = background + Q / (π u σ_r σ_z) · exp(−(c − y_c(d/u))² / (2 σ_r²))
/// σ_r² = max(σ_y² − σ_m², (MIN_RELATIVE_SPREAD · σ_y)²),   σ_z = σ_y
/// σ_m² = 2 (u σ_φ)² τ² (T/τ − 1 + e^(−T/τ))                (Taylor 1921: the variance of y_c)
/// ```
///
/// with `σ_y` the steady plume's spread, so that averaged over the meander (`y_c ~ N(0, σ_m²)`)
/// the concentration is the steady plume's. Before the first step the process has already run
/// for the plume's whole travel time across the world, so the plume is fully developed at t = 0.
/// Upwind (`d ≤ 0`) it is the background, and inside a solid zero, as for the steady plume.
#[derive(Clone, Debug)]
pub struct MeanderingPlume {
    plume: Plume,
    /// σ_φ, radians.
    sigma: f64,
    /// τ, seconds.
    tau: f64,
    /// The control step Δt, seconds.
    dt: f64,
    /// ρ = exp(−Δt/τ).
    decay: f64,
    /// σ_φ √(1 − ρ²).
    kick: f64,
    /// The current wind-direction offset φ, radians.
    phi: f64,
    /// Ring of the cumulative crosswind displacement `Y_k = Σ_{j ≤ k} u Δt sin φ_j`, metres, one
    /// entry per step; `history[head]` is now.
    history: Vec<f64>,
    head: usize,
    rng: SimRng,
}

impl MeanderingPlume {
    /// The meandering version of `plume` (which must have [`Plume::meander`], else `None`) over a
    /// world of `bounds`, for control step `dt` (seconds, > 0), drawing from `rng` (the trial's
    /// `world/plume` stream). Allocates its history here, never in [`Self::advance`].
    pub fn new(plume: &Plume, bounds: (Point2, Point2), dt: f64, mut rng: SimRng) -> Option<Self> {
        let m = plume.meander?;
        let (lo, hi) = bounds;
        let reach = [lo, hi, Point2::new(lo.x, hi.y), Point2::new(hi.x, lo.y)]
            .iter()
            .map(|q| (q - plume.source).norm())
            .fold(0.0, f64::max);
        let steps = (reach / (plume.wind_speed * dt)).ceil();
        let len = if steps.is_finite() && steps < MAX_HISTORY_STEPS as f64 {
            steps as usize + 2
        } else {
            MAX_HISTORY_STEPS
        };
        let sigma = m.direction_sigma_deg.to_radians();
        let decay = (-dt / m.direction_tau).exp();
        let phi = sigma * rng.sample::<f64, _>(StandardNormal);
        let mut s = Self {
            plume: plume.clone(),
            sigma,
            tau: m.direction_tau,
            dt,
            decay,
            kick: sigma * (1.0 - decay * decay).sqrt(),
            phi,
            history: vec![0.0; len],
            head: 0,
            rng,
        };
        for _ in 1..len {
            s.advance();
        }
        Some(s)
    }

    /// The steady plume this one meanders about (its time mean).
    pub fn plume(&self) -> &Plume {
        &self.plume
    }

    /// The current wind-direction offset φ from the mean wind direction, radians.
    pub fn direction_offset(&self) -> f64 {
        self.phi
    }

    /// Advances the wind direction and the centreline by one control step (one normal draw; no
    /// allocation).
    pub fn advance(&mut self) {
        self.phi = self.decay * self.phi + self.kick * self.rng.sample::<f64, _>(StandardNormal);
        let y = self.history[self.head] + self.plume.wind_speed * self.dt * self.phi.sin();
        self.head = (self.head + 1) % self.history.len();
        self.history[self.head] = y;
    }

    /// The crosswind offset `y_c(T)` of the centreline, metres, at the gas released `age` seconds
    /// ago (linear between steps; ages beyond the history take its oldest entry).
    pub fn centreline_offset(&self, age: f64) -> f64 {
        let n = self.history.len();
        let steps = (age / self.dt).clamp(0.0, (n - 1) as f64);
        let back = steps.floor() as usize;
        let at = |k: usize| self.history[(self.head + n - k.min(n - 1)) % n];
        let frac = steps - back as f64;
        let then = at(back) + frac * (at(back + 1) - at(back));
        self.history[self.head] - then
    }

    /// The variance σ_m² of the centreline offset of gas `age` seconds old, m² (Taylor 1921).
    pub fn meander_variance(&self, age: f64) -> f64 {
        let x = age / self.tau;
        let v = self.plume.wind_speed * self.sigma * self.tau;
        (2.0 * v * v * (x + (-x).exp_m1())).max(0.0)
    }

    /// Ground-level concentration at `p` now, mg/m³ (see the type's documentation).
    pub fn concentration(&self, p: Point2) -> f64 {
        self.plume.concentration_with(p, |d, sigma| {
            let age = d / self.plume.wind_speed;
            let floor = MIN_RELATIVE_SPREAD * sigma;
            let relative = (sigma * sigma - self.meander_variance(age)).max(floor * floor);
            (self.centreline_offset(age), relative.sqrt())
        })
    }
}
