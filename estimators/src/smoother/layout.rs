//! [`Layout`]: the variables of a [`FactorGraph`] in elimination order and the sparsity pattern of
//! its normal equations, computed once per solve.

use super::graph::FactorGraph;
use nalgebra_sparse::pattern::SparsityPattern;

/// Where each variable's scalars sit, and where each factor's blocks of the Hessian sit in the
/// values of its CSC matrix.
#[derive(Clone, Debug)]
pub(crate) struct Layout {
    /// First scalar of pose node `i` (`usize::MAX` for the fixed node 0).
    pub pose_start: Vec<usize>,
    /// First scalar of landmark `l`.
    pub landmark_start: Vec<usize>,
    /// Scalars in all.
    pub dim: usize,
    /// The full (symmetric) pattern of `JᵀΩJ`.
    pub pattern: SparsityPattern,
    /// Position in the CSC values of each scalar's diagonal entry.
    pub diagonal: Vec<usize>,
}

/// A factor's two variables: `(start, dimension)` of each, `None` for the fixed node.
pub(crate) type BlockPair = [Option<(usize, usize)>; 2];

impl Layout {
    /// Orders the variables by time of last use: pose nodes in time order, each landmark right
    /// after the last pose node that observes it. Eliminating in that order keeps the fill of the
    /// Cholesky factor to the landmarks "active" across a node (seen before and after it), which
    /// for a route that keeps revisiting its landmarks is all of them: `O(P·L)` entries for `P`
    /// poses and `L` landmarks, `O(P·L²)` work.
    pub fn new(graph: &FactorGraph) -> Self {
        let poses = graph.poses.len();
        let mut last_seen = vec![0usize; graph.landmarks.len()];
        for f in &graph.observations {
            last_seen[f.landmark] = last_seen[f.landmark].max(f.pose);
        }
        let mut landmarks_after = vec![Vec::new(); poses];
        for (l, &p) in last_seen.iter().enumerate() {
            landmarks_after[p].push(l);
        }
        let mut pose_start = vec![usize::MAX; poses];
        let mut landmark_start = vec![0; graph.landmarks.len()];
        let mut dim = 0;
        for (i, after) in landmarks_after.iter().enumerate() {
            if i > 0 {
                pose_start[i] = dim;
                dim += 3;
            }
            for &l in after {
                landmark_start[l] = dim;
                dim += 2;
            }
        }
        let mut layout = Self {
            pose_start,
            landmark_start,
            dim,
            pattern: SparsityPattern::zeros(0, 0),
            diagonal: Vec::new(),
        };
        layout.build_pattern(graph);
        layout
    }

    /// The variables of each factor, odometry factors first, then observations, as
    /// `(start, dim)` pairs.
    pub fn factor_blocks<'a>(
        &'a self,
        graph: &'a FactorGraph,
    ) -> impl Iterator<Item = BlockPair> + 'a {
        let pose = |i: usize| (i > 0).then(|| (self.pose_start[i], 3));
        let odometry = graph
            .odometry
            .iter()
            .map(move |f| [pose(f.to - 1), pose(f.to)]);
        let observations = graph
            .observations
            .iter()
            .map(move |f| [pose(f.pose), Some((self.landmark_start[f.landmark], 2))]);
        odometry.chain(observations)
    }

    fn build_pattern(&mut self, graph: &FactorGraph) {
        // Neighbouring variables of each variable (by first scalar), itself included.
        let mut neighbours: Vec<Vec<(usize, usize)>> = vec![Vec::new(); self.dim];
        let blocks: Vec<BlockPair> = self.factor_blocks(graph).collect();
        for pair in &blocks {
            for a in pair.iter().flatten() {
                for b in pair.iter().flatten() {
                    neighbours[b.0].push(*a);
                }
            }
        }
        let mut offsets = Vec::with_capacity(self.dim + 1);
        let mut rows = Vec::new();
        self.diagonal = vec![0; self.dim];
        offsets.push(0);
        let mut col = 0;
        while col < self.dim {
            let list = &mut neighbours[col];
            list.sort_unstable();
            list.dedup();
            let width = list.iter().find(|(s, _)| *s == col).map_or(1, |(_, d)| *d);
            for c in 0..width {
                for &(start, d) in list.iter() {
                    for r in 0..d {
                        if start + r == col + c {
                            self.diagonal[col + c] = rows.len();
                        }
                        rows.push(start + r);
                    }
                }
                offsets.push(rows.len());
            }
            col += width;
        }
        self.pattern =
            SparsityPattern::try_from_offsets_and_indices(self.dim, self.dim, offsets, rows)
                .unwrap_or_else(|_| SparsityPattern::zeros(self.dim, self.dim));
    }

    /// Position in the CSC values of entry `(row_start + r, col_start + c)`, which must lie in
    /// the pattern (both variables share a factor).
    pub fn position(&self, row_start: usize, col_start: usize, r: usize, c: usize) -> usize {
        let lane = self.pattern.lane(col_start + c);
        let base = self.pattern.major_offsets()[col_start + c];
        base + lane.partition_point(|&i| i < row_start) + r
    }
}
