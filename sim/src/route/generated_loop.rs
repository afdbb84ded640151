//! The generated non-circular loop of `route.kind = "loop"`: a closed "comb" with narrow passages
//! and sharp turns, deterministic (no randomness: the same box always gives the same loop).
//!
//! Inside `[min, max]` shrunk by a margin `m = min(1 m, 0.1 · shorter side)` to
//! `[x0, x1] × [y0, y1]`, the loop runs
//! 1. east along the bottom from the start `(x0, y0)` to `(x1, y0)`, north to `(x1, y1)`;
//! 2. west along the top through `n` teeth: the top edge is cut into `2n + 1` columns of width
//!    `w = (x1 − x0)/(2n + 1)`; every second column is a tooth that dips south to
//!    `y_d = y0 + 0.4 (y1 − y0)` (down one side, across the column, back up), so neighbouring teeth
//!    form passages `w` wide with 90° corners and hairpins `w` apart;
//! 3. south along the west side back to the start.
//!
//! The tooth count is `n = max(1, floor((x1 − x0 − w₀) / (2 w₀)))` with the target passage width
//! `w₀ = min(2 m, (x1 − x0)/3)`, so a 20 m block gets 4 teeth 2 m apart and a 4 m tank floor one.
//! The first and last waypoints are the start, so the route's first waypoint is skipped on the
//! first step and every loop closes where it began. The polygon is simple (no crossings).

use swarmslam_core::Point2;

/// The waypoints of the comb loop in `[min, max]` (see the module doc), start first and last.
pub fn comb_loop(min: [f64; 2], max: [f64; 2]) -> Vec<Point2> {
    let margin = 1f64.min(0.1 * (max[0] - min[0]).min(max[1] - min[1]));
    let (x0, x1) = (min[0] + margin, max[0] - margin);
    let (y0, y1) = (min[1] + margin, max[1] - margin);
    let target = 2f64.min((x1 - x0) / 3.0);
    let teeth = (((x1 - x0 - target) / (2.0 * target)).floor() as usize).max(1);
    let w = (x1 - x0) / (2 * teeth + 1) as f64;
    let yd = y0 + 0.4 * (y1 - y0);
    let column = |j: usize| x1 - j as f64 * w;

    let mut p = vec![
        Point2::new(x0, y0),
        Point2::new(x1, y0),
        Point2::new(x1, y1),
    ];
    for t in 1..=teeth {
        let (a, b) = (column(2 * t - 1), column(2 * t));
        p.push(Point2::new(a, y1));
        p.push(Point2::new(a, yd));
        p.push(Point2::new(b, yd));
        p.push(Point2::new(b, y1));
    }
    p.push(Point2::new(x0, y1));
    p.push(Point2::new(x0, y0));
    p
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::segments_intersect;

    #[test]
    fn comb_loop_is_closed_simple_inside_and_has_narrow_teeth() {
        let p = comb_loop([0.0, 0.0], [20.0, 20.0]);
        assert_eq!(p.first(), p.last());
        assert_eq!(p.len(), 3 + 4 * 4 + 2);
        for q in &p {
            assert!(
                (1.0..=19.0).contains(&q.x) && (1.0..=19.0).contains(&q.y),
                "{q:?}"
            );
        }
        // Every corner is a right angle.
        for i in 1..p.len() - 1 {
            let (a, b) = (p[i] - p[i - 1], p[i + 1] - p[i]);
            assert!(a.dot(&b).abs() < 1e-9, "corner {i}");
        }
        // No two non-adjacent edges touch.
        let n = p.len() - 1;
        for i in 0..n {
            for j in i + 2..n {
                if i == 0 && j == n - 1 {
                    continue;
                }
                assert!(
                    !segments_intersect(&p[i], &p[i + 1], &p[j], &p[j + 1]),
                    "{i} {j}"
                );
            }
        }
        assert!((p[3].x - p[4].x).abs() < 1e-12 && ((p[4].x - p[5].x) - 2.0).abs() < 1e-12);
        assert_eq!(comb_loop([0.0, 0.0], [20.0, 20.0]), p);
    }
}
