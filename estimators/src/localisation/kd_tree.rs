//! A static 2-D k-d tree over reference positions: nearest-neighbour queries without allocation.

/// A balanced 2-D k-d tree stored implicitly (median split, alternating axes, x first).
///
/// [`KdTree2::nearest`] returns the nearest point with ties broken towards the lowest index
/// (docs/estimators.md#reference-scans-and-similarity), in O(log R) expected time and without allocating.
#[derive(Clone, Debug)]
pub struct KdTree2 {
    /// Points in tree order: the median of every sub-range sits at its middle.
    nodes: Vec<([f64; 2], usize)>,
}

impl KdTree2 {
    /// Builds the tree over `points` (index = position in the slice).
    pub fn new(points: &[[f64; 2]]) -> Self {
        let mut nodes: Vec<([f64; 2], usize)> = points
            .iter()
            .copied()
            .enumerate()
            .map(|(i, p)| (p, i))
            .collect();
        build(&mut nodes, 0);
        Self { nodes }
    }

    /// Number of points.
    pub fn len(&self) -> usize {
        self.nodes.len()
    }

    /// True if the tree holds no point.
    pub fn is_empty(&self) -> bool {
        self.nodes.is_empty()
    }

    /// `(index, squared distance)` of the point nearest `q` (lowest index on ties), or `None` if
    /// the tree is empty.
    pub fn nearest(&self, q: [f64; 2]) -> Option<(usize, f64)> {
        if self.nodes.is_empty() {
            return None;
        }
        let mut best = (usize::MAX, f64::INFINITY);
        search(&self.nodes, 0, q, &mut best);
        Some(best)
    }
}

fn build(nodes: &mut [([f64; 2], usize)], axis: usize) {
    if nodes.len() <= 1 {
        return;
    }
    let mid = nodes.len() / 2;
    nodes.select_nth_unstable_by(mid, |a, b| {
        a.0[axis].total_cmp(&b.0[axis]).then(a.1.cmp(&b.1))
    });
    let (left, right) = nodes.split_at_mut(mid);
    build(left, 1 - axis);
    build(&mut right[1..], 1 - axis);
}

fn search(nodes: &[([f64; 2], usize)], axis: usize, q: [f64; 2], best: &mut (usize, f64)) {
    if nodes.is_empty() {
        return;
    }
    let mid = nodes.len() / 2;
    let (p, idx) = nodes[mid];
    let d2 = (p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2);
    if d2 < best.1 || (d2 == best.1 && idx < best.0) {
        *best = (idx, d2);
    }
    let diff = q[axis] - p[axis];
    let (near, far) = if diff < 0.0 {
        (&nodes[..mid], &nodes[mid + 1..])
    } else {
        (&nodes[mid + 1..], &nodes[..mid])
    };
    search(near, 1 - axis, q, best);
    // `<=` keeps equal-distance points on the far side reachable for the lowest-index tie rule.
    if diff * diff <= best.1 {
        search(far, 1 - axis, q, best);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nearest_matches_brute_force_with_lowest_index_ties() {
        let mut pts = Vec::new();
        for i in 0..200 {
            let t = i as f64 * 0.37;
            pts.push([(t * 1.3).sin() * 10.0, (t * 0.7).cos() * 5.0]);
        }
        pts.push(pts[17]); // a duplicate: index 17 must win
        let tree = KdTree2::new(&pts);
        for k in 0..300 {
            let q = [
                (k as f64 * 0.11).cos() * 12.0,
                (k as f64 * 0.23).sin() * 6.0,
            ];
            let mut bf = (0, f64::INFINITY);
            for (i, p) in pts.iter().enumerate() {
                let d2 = (p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2);
                if d2 < bf.1 {
                    bf = (i, d2);
                }
            }
            assert_eq!(tree.nearest(q), Some(bf));
        }
        assert_eq!(tree.nearest(pts[17]).unwrap().0, 17);
    }
}
