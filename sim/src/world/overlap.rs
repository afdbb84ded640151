//! [`World::overlap`]: how deep a shape placed in the world sits inside the static obstacles
//! and the movers, measured on the geometry, not read from the solver's contact list.

use super::World;
use super::world::collider_of;
use crate::geometry::Primitive;
use rapier2d::parry::query;

/// What a shape overlaps most deeply, from [`World::overlap`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Overlap {
    /// Deepest penetration into any static obstacle, metres (0 when clear of all of them).
    pub static_depth: f64,
    /// Index in `layout.obstacles` of that obstacle, when the depth is positive.
    pub static_obstacle: Option<usize>,
    /// Deepest penetration into any mover at the world's current time, metres.
    pub mover_depth: f64,
}

impl World {
    /// How deep `shape` (in world coordinates) sits inside the static obstacles and the movers at
    /// the current time: the exact shape-against-shape penetration depth (parry's contact
    /// query), over the obstacles whose bounding box meets the shape's. A wall segment has no
    /// inside, so a body that crossed one completely shows no depth: check the path too.
    pub fn overlap(&self, shape: &Primitive) -> Overlap {
        let probe = collider_of(shape).build();
        let (lo, hi) = shape.aabb();
        let mut out = Overlap {
            static_depth: 0.0,
            static_obstacle: None,
            mover_depth: 0.0,
        };
        let depth_against = |other: &rapier2d::prelude::Collider| -> f64 {
            match query::contact(
                probe.position(),
                probe.shape(),
                other.position(),
                other.shape(),
                0.0,
            ) {
                Ok(Some(c)) => f64::from(-c.dist).max(0.0),
                _ => 0.0,
            }
        };
        for (i, (&h, (blo, bhi))) in self
            .obstacle_colliders
            .iter()
            .zip(self.obstacle_bounds())
            .enumerate()
        {
            if bhi.x < lo.x || blo.x > hi.x || bhi.y < lo.y || blo.y > hi.y {
                continue;
            }
            if let Some(c) = self.physics.colliders.get(h) {
                let d = depth_against(c);
                if d > out.static_depth {
                    out.static_depth = d;
                    out.static_obstacle = Some(i);
                }
            }
        }
        for &b in &self.mover_bodies {
            let Some(body) = self.physics.bodies.get(b) else {
                continue;
            };
            for &h in body.colliders() {
                if let Some(c) = self.physics.colliders.get(h) {
                    out.mover_depth = out.mover_depth.max(depth_against(c));
                }
            }
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::WorldConfig;
    use swarmslam_core::Point2;

    fn room() -> World {
        let cfg: WorldConfig = toml::from_str(
            r#"
            kind = "landmark_field"
            objects = [
              { shape = "box", center = [5.0, 0.0], size = [2.0, 2.0] },
              { shape = "segment", a = [-5.0, -3.0], b = [-5.0, 3.0] },
            ]
            "#,
        )
        .unwrap();
        World::new(crate::worlds::build_layout(&cfg).unwrap(), 100.0)
    }

    fn disc(x: f64, r: f64) -> Primitive {
        Primitive::Circle {
            center: Point2::new(x, 0.0),
            radius: r,
        }
    }

    #[test]
    fn the_depth_is_the_geometric_penetration() {
        let w = room();
        // Clear of everything.
        let o = w.overlap(&disc(0.0, 0.5));
        assert_eq!((o.static_depth, o.static_obstacle), (0.0, None));
        // 0.3 m into the box's face at x = 4.
        let o = w.overlap(&disc(3.8, 0.5));
        assert!((o.static_depth - 0.3).abs() < 1e-5, "{o:?}");
        assert_eq!(o.static_obstacle, Some(0));
        // Centred on the wall segment: the radius.
        let o = w.overlap(&disc(-5.0, 0.4));
        assert!((o.static_depth - 0.4).abs() < 1e-5, "{o:?}");
        assert_eq!(o.static_obstacle, Some(1));
        // A rotated box reaching 0.2 m into the square.
        let o = w.overlap(&Primitive::Box {
            center: Point2::new(3.0, 0.0),
            half_extents: [1.2, 0.1],
            yaw: 0.0,
        });
        assert!((o.static_depth - 0.2).abs() < 1e-5, "{o:?}");
    }
}
