//! Axis ranges: the box enclosing what is drawn, padded, optionally stretched to an aspect ratio.

use swarmslam_core::Point2;

/// An axis-aligned box in data units.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Bounds {
    /// Lower-left corner.
    pub min: Point2,
    /// Upper-right corner.
    pub max: Point2,
}

impl Bounds {
    /// The smallest box holding every finite point; `None` if there is none.
    pub fn enclosing(points: impl IntoIterator<Item = Point2>) -> Option<Bounds> {
        points
            .into_iter()
            .filter(|p| p.x.is_finite() && p.y.is_finite())
            .fold(None, |b: Option<Bounds>, p| {
                Some(match b {
                    None => Bounds { min: p, max: p },
                    Some(b) => Bounds {
                        min: b.min.inf(&p),
                        max: b.max.sup(&p),
                    },
                })
            })
    }

    /// Grown by `fraction` of the larger side on every side (at least `min_pad`).
    pub fn padded(self, fraction: f64, min_pad: f64) -> Bounds {
        let side = (self.max - self.min).max();
        let pad = (side * fraction).max(min_pad);
        let d = Point2::new(pad, pad);
        Bounds {
            min: self.min - d,
            max: self.max + d,
        }
    }

    /// Widened along one axis, about its centre, so that width / height equals `aspect`
    /// (so that one metre is as long on x as on y when drawn in an area of that pixel ratio).
    pub fn with_aspect(self, aspect: f64) -> Bounds {
        let (w, h) = (self.max.x - self.min.x, self.max.y - self.min.y);
        let c = (self.min + self.max) * 0.5;
        let (w, h) = if w / h < aspect {
            (h * aspect, h)
        } else {
            (w, w / aspect)
        };
        let half = Point2::new(w / 2.0, h / 2.0);
        Bounds {
            min: c - half,
            max: c + half,
        }
    }

    /// True if `p` lies inside (borders included).
    pub fn contains(&self, p: &Point2) -> bool {
        p.x >= self.min.x && p.x <= self.max.x && p.y >= self.min.y && p.y <= self.max.y
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn enclosing_padding_and_aspect() {
        let b = Bounds::enclosing([
            Point2::new(0.0, 0.0),
            Point2::new(4.0, 1.0),
            Point2::new(f64::NAN, 100.0),
        ])
        .unwrap();
        assert_eq!(
            (b.min, b.max),
            (Point2::new(0.0, 0.0), Point2::new(4.0, 1.0))
        );
        let p = b.padded(0.25, 0.0);
        assert_eq!(
            (p.min, p.max),
            (Point2::new(-1.0, -1.0), Point2::new(5.0, 2.0))
        );
        let a = b.with_aspect(1.0);
        assert_eq!(
            (a.min, a.max),
            (Point2::new(0.0, -1.5), Point2::new(4.0, 2.5))
        );
        assert!(a.contains(&Point2::new(2.0, 2.5)) && !a.contains(&Point2::new(2.0, 2.6)));
        assert!(Bounds::enclosing(Vec::new()).is_none());
    }
}
