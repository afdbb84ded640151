//! The lawnmower sweep of `route.kind = "lawnmower"`.

use swarmslam_core::Point2;

/// Rows `y = min_y + k·spacing` (`k = 0, 1, …` while `y ≤ max_y`) swept alternately east and west
/// across `[min_x, max_x]`, starting at `min` and joined at the row ends. An open path: the route
/// ends at the last row's end.
pub fn lawnmower(min: [f64; 2], max: [f64; 2], spacing: f64) -> Vec<Point2> {
    let rows = ((max[1] - min[1]) / spacing + 1e-9).floor() as usize + 1;
    let mut p = Vec::with_capacity(2 * rows);
    for k in 0..rows {
        let y = min[1] + k as f64 * spacing;
        let (a, b) = if k % 2 == 0 {
            (min[0], max[0])
        } else {
            (max[0], min[0])
        };
        p.push(Point2::new(a, y));
        p.push(Point2::new(b, y));
    }
    p
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lawnmower_alternates_rows_and_covers_the_box() {
        let p = lawnmower([0.0, 0.0], [4.0, 2.0], 1.0);
        let expect = [
            (0.0, 0.0),
            (4.0, 0.0),
            (4.0, 1.0),
            (0.0, 1.0),
            (0.0, 2.0),
            (4.0, 2.0),
        ];
        assert_eq!(p.len(), expect.len());
        for (q, e) in p.iter().zip(expect) {
            assert_eq!((q.x, q.y), e);
        }
    }
}
