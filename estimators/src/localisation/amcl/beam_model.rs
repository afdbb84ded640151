//! The beam model's expected range: a ray cast through the occupancy map (ROS `map_calc_range`).

use swarmslam_core::{OccupancyMap, Real};

/// Distance from `(x, y)` along heading `a` to the first occupied cell, metres, or `max_range`
/// if none is met within it (cells off the map count as occupied, as unknown cells do in ROS).
/// Walks the cells the ray crosses in order (Amanatides–Woo traversal), so no thin wall is
/// stepped over.
pub fn expected_range(map: &OccupancyMap, x: Real, y: Real, a: Real, max_range: Real) -> Real {
    let res = map.resolution();
    let o = map.origin();
    let (w, h) = map.dims();
    let (u, v) = ((x - o[0]) / res, (y - o[1]) / res);
    if !(u >= 0.0 && v >= 0.0 && (u as usize) < w && (v as usize) < h) {
        return 0.0;
    }
    let (mut i, mut j) = (u as i64, v as i64);
    let (dx, dy) = (a.cos(), a.sin());
    let step_i: i64 = if dx > 0.0 { 1 } else { -1 };
    let step_j: i64 = if dy > 0.0 { 1 } else { -1 };
    let next = |c: i64, s: i64, pos: Real, d: Real| -> Real {
        if d == 0.0 {
            Real::INFINITY
        } else {
            let boundary = if s > 0 { (c + 1) as Real } else { c as Real };
            (boundary - pos) / d
        }
    };
    // Parameters in cells along the unit direction.
    let mut t_i = next(i, step_i, u, dx);
    let mut t_j = next(j, step_j, v, dy);
    let dt_i = if dx == 0.0 {
        Real::INFINITY
    } else {
        1.0 / dx.abs()
    };
    let dt_j = if dy == 0.0 {
        Real::INFINITY
    } else {
        1.0 / dy.abs()
    };
    let t_max = max_range / res;
    let mut t = 0.0;
    loop {
        if i < 0 || j < 0 || i as usize >= w || j as usize >= h {
            return (t * res).min(max_range);
        }
        if map.is_occupied(i as usize, j as usize) {
            return (t * res).min(max_range);
        }
        if t_i < t_j {
            t = t_i;
            t_i += dt_i;
            i += step_i;
        } else {
            t = t_j;
            t_j += dt_j;
            j += step_j;
        }
        if t > t_max {
            return max_range;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_ray_stops_at_the_first_occupied_cell() {
        let mut map = OccupancyMap::free([0.0, 0.0], 0.1, 100, 100).unwrap();
        for j in 0..100 {
            map.set_occupied(60, j);
        }
        let r = expected_range(&map, 1.05, 5.05, 0.0, 30.0);
        assert!((r - 4.95).abs() < 1e-9, "{r}");
        let diag = expected_range(&map, 1.05, 1.05, std::f64::consts::FRAC_PI_4, 30.0);
        assert!(
            (diag - 4.95 * std::f64::consts::SQRT_2).abs() < 0.15,
            "{diag}"
        );
        assert_eq!(
            expected_range(&map, 1.05, 5.05, std::f64::consts::PI, 0.5),
            0.5
        );
        assert!((expected_range(&map, 1.05, 5.05, std::f64::consts::PI, 30.0) - 1.05).abs() < 1e-9);
        assert_eq!(
            expected_range(&map, -1.0, 5.0, 0.0, 30.0),
            0.0,
            "off the map"
        );
    }
}
