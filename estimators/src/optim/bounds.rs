//! [`Bounds`]: the axis-aligned search box `Π_d [lo_d, hi_d]` every optimiser works in.

use super::OptimError;
use rand::Rng;
use swarmslam_core::SimRng;

/// An axis-aligned box `Π_d [lo_d, hi_d]`, validated: `d ≥ 1`, every bound finite, `lo_d < hi_d`
/// and every width `hi_d − lo_d` finite.
///
/// Units are those of the problem (metres and radians for the swarm-FastSLAM pose offsets,
/// dimensionless for the benchmark functions).
///
/// ```
/// use swarmslam_estimators::optim::Bounds;
/// let b = Bounds::new(vec![-1.0, 0.0], vec![1.0, 10.0]).unwrap();
/// assert_eq!(b.dim(), 2);
/// assert_eq!(b.width(1), 10.0);
/// assert!(Bounds::new(vec![1.0], vec![1.0]).is_err());
/// assert!(Bounds::uniform(2, f64::NAN, 1.0).is_err());
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Bounds {
    lo: Vec<f64>,
    hi: Vec<f64>,
}

impl Bounds {
    /// A box from its lower and upper corners.
    ///
    /// # Errors
    /// [`OptimError::DimensionMismatch`] if the lengths differ, [`OptimError::InvalidBounds`] if
    /// the box is empty (`d = 0`), a bound is not finite, `lo_d ≥ hi_d`, or a width overflows.
    pub fn new(lo: Vec<f64>, hi: Vec<f64>) -> Result<Self, OptimError> {
        validate(&lo, &hi)?;
        Ok(Self { lo, hi })
    }

    /// The cube `[lo, hi]^dim`.
    ///
    /// # Errors
    /// As [`Bounds::new`].
    pub fn uniform(dim: usize, lo: f64, hi: f64) -> Result<Self, OptimError> {
        Self::new(vec![lo; dim], vec![hi; dim])
    }

    /// The symmetric box `Π_d [−b_d, b_d]` (the swarm-FastSLAM search box B of docs/estimators.md#swarm-refined-fastslam).
    ///
    /// # Errors
    /// As [`Bounds::new`] (so every half-width must be finite and positive).
    pub fn symmetric(half_widths: &[f64]) -> Result<Self, OptimError> {
        Self::new(
            half_widths.iter().map(|b| -b).collect(),
            half_widths.to_vec(),
        )
    }

    /// Replaces the corners in place, without allocating (used per filter step by the
    /// swarm-FastSLAM framework, whose box adapts to the particle spread).
    ///
    /// # Errors
    /// As [`Bounds::new`], plus [`OptimError::DimensionMismatch`] if the dimension changes. On
    /// error the box is left unchanged.
    pub fn set(&mut self, lo: &[f64], hi: &[f64]) -> Result<(), OptimError> {
        if lo.len() != self.dim() {
            return Err(OptimError::DimensionMismatch {
                what: "bounds",
                expected: self.dim(),
                found: lo.len(),
            });
        }
        validate(lo, hi)?;
        self.lo.copy_from_slice(lo);
        self.hi.copy_from_slice(hi);
        Ok(())
    }

    /// Number of dimensions d.
    pub fn dim(&self) -> usize {
        self.lo.len()
    }

    /// Lower corner.
    pub fn lo(&self) -> &[f64] {
        &self.lo
    }

    /// Upper corner.
    pub fn hi(&self) -> &[f64] {
        &self.hi
    }

    /// Width `hi_d − lo_d` of dimension `d` (> 0).
    ///
    /// # Panics
    /// If `d ≥ dim()` (a caller bug).
    pub fn width(&self, d: usize) -> f64 {
        self.hi[d] - self.lo[d]
    }

    /// Whether `x` lies in the closed box (false for a wrong length or a NaN coordinate).
    pub fn contains(&self, x: &[f64]) -> bool {
        x.len() == self.dim()
            && x.iter()
                .zip(self.lo.iter().zip(&self.hi))
                .all(|(v, (lo, hi))| *v >= *lo && *v <= *hi)
    }

    /// Clamps coordinate `v` of dimension `d` into `[lo_d, hi_d]`.
    ///
    /// A NaN coordinate (which only arises from arithmetic overflow on enormous boxes) is put on
    /// the lower bound, so that the result is always inside the box.
    #[inline]
    pub fn clamp_coord(&self, d: usize, v: f64) -> f64 {
        let (lo, hi) = (self.lo[d], self.hi[d]);
        if v >= lo {
            if v <= hi { v } else { hi }
        } else {
            // v < lo or NaN.
            lo
        }
    }

    /// Clamps every coordinate of `x` (length d) into the box, see [`Bounds::clamp_coord`].
    ///
    /// # Panics
    /// If `x.len() != dim()` (a caller bug).
    #[inline]
    pub fn clamp(&self, x: &mut [f64]) {
        assert_eq!(x.len(), self.dim(), "clamp: wrong dimension");
        for (d, v) in x.iter_mut().enumerate() {
            *v = self.clamp_coord(d, *v);
        }
    }

    /// Fills `x` (length d) with a uniform draw from the box: `x_d = lo_d + U(0,1)·(hi_d − lo_d)`,
    /// one draw per dimension in order.
    ///
    /// # Panics
    /// If `x.len() != dim()` (a caller bug).
    pub fn sample(&self, rng: &mut SimRng, x: &mut [f64]) {
        assert_eq!(x.len(), self.dim(), "sample: wrong dimension");
        for (d, v) in x.iter_mut().enumerate() {
            let u: f64 = rng.random();
            // Rounding can land exactly on hi, never beyond; the clamp is a no-op safeguard.
            *v = self.clamp_coord(d, self.lo[d] + u * self.width(d));
        }
    }
}

fn validate(lo: &[f64], hi: &[f64]) -> Result<(), OptimError> {
    if lo.len() != hi.len() {
        return Err(OptimError::DimensionMismatch {
            what: "upper bounds",
            expected: lo.len(),
            found: hi.len(),
        });
    }
    if lo.is_empty() {
        return Err(OptimError::InvalidBounds {
            dim: 0,
            message: "the box needs at least one dimension".into(),
        });
    }
    for (d, (&l, &h)) in lo.iter().zip(hi).enumerate() {
        let message = if !l.is_finite() || !h.is_finite() {
            format!("bounds must be finite, got [{l}, {h}]")
        } else if l >= h {
            format!("lower bound {l} must be below upper bound {h}")
        } else if !(h - l).is_finite() {
            format!("width of [{l}, {h}] overflows")
        } else {
            continue;
        };
        return Err(OptimError::InvalidBounds { dim: d, message });
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn invalid_boxes_are_rejected_with_the_dimension() {
        let e = Bounds::new(vec![0.0, 2.0], vec![1.0, 1.0]).unwrap_err();
        assert!(matches!(e, OptimError::InvalidBounds { dim: 1, .. }), "{e}");
        let e = Bounds::new(vec![0.0, f64::NEG_INFINITY], vec![1.0, 1.0]).unwrap_err();
        assert!(matches!(e, OptimError::InvalidBounds { dim: 1, .. }), "{e}");
        let e = Bounds::new(vec![-f64::MAX], vec![f64::MAX]).unwrap_err();
        assert!(e.to_string().contains("overflows"), "{e}");
        assert!(Bounds::new(vec![], vec![]).is_err());
        assert!(matches!(
            Bounds::new(vec![0.0], vec![1.0, 2.0]),
            Err(OptimError::DimensionMismatch { .. })
        ));
        assert!(Bounds::symmetric(&[0.1, 0.0]).is_err());
    }

    #[test]
    fn clamp_keeps_nan_and_infinities_inside() {
        let b = Bounds::uniform(3, -1.0, 2.0).unwrap();
        let mut x = [f64::NAN, f64::INFINITY, -7.0];
        b.clamp(&mut x);
        assert_eq!(x, [-1.0, 2.0, -1.0]);
        assert!(b.contains(&x));
        assert!(!b.contains(&[0.0, 0.0]));
    }

    #[test]
    fn set_replaces_in_place_and_keeps_the_box_on_error() {
        let mut b = Bounds::symmetric(&[1.0, 1.0]).unwrap();
        b.set(&[0.0, 0.0], &[3.0, 4.0]).unwrap();
        assert_eq!((b.width(0), b.width(1)), (3.0, 4.0));
        assert!(b.set(&[0.0, 5.0], &[3.0, 4.0]).is_err());
        assert!(b.set(&[0.0], &[3.0]).is_err());
        assert_eq!(b.hi(), &[3.0, 4.0]);
    }
}
