//! Marginal covariances of the smoother's variables from the Cholesky factor of `JᵀΩJ`: the
//! entries of `Σ = (L Lᵀ)⁻¹` on the pattern of `L` by Takahashi's recurrence (selected inversion),
//! from the last column back. The pattern of `L` is closed under the recurrence (the rows of a
//! column form a clique of the filled graph), so no entry outside it is ever needed, and the cost
//! is `O(Σ_j |L_j|² log |L_j|)`, about that of the factorisation.

use nalgebra_sparse::CscMatrix;
use swarmslam_core::Real;

/// `Σ = (L Lᵀ)⁻¹` on the pattern of the lower-triangular `L`.
pub(crate) struct SelectedInverse<'a> {
    l: &'a CscMatrix<Real>,
    z: Vec<Real>,
}

impl<'a> SelectedInverse<'a> {
    /// Runs the recurrence on `l`. Returns `None` if a diagonal entry is not positive or the
    /// pattern is not that of a Cholesky factor (diagonal first in every column).
    pub fn new(l: &'a CscMatrix<Real>) -> Option<Self> {
        let n = l.ncols();
        let offsets = l.col_offsets();
        let rows = l.row_indices();
        let vals = l.values();
        let mut z = vec![0.0; vals.len()];
        let find = |z: &[Real], i: usize, k: usize| -> Option<Real> {
            let (r, c) = if i >= k { (i, k) } else { (k, i) };
            let lane = &rows[offsets[c]..offsets[c + 1]];
            lane.binary_search(&r).ok().map(|p| z[offsets[c] + p])
        };
        for j in (0..n).rev() {
            let (start, end) = (offsets[j], offsets[j + 1]);
            if start == end || rows[start] != j || vals[start].is_nan() || vals[start] <= 0.0 {
                return None;
            }
            let ljj = vals[start];
            for a in start + 1..end {
                let i = rows[a];
                let mut s = 0.0;
                for b in start + 1..end {
                    s += vals[b] * find(&z, i, rows[b])?;
                }
                z[a] = -s / ljj;
            }
            let s: Real = (start + 1..end).map(|b| vals[b] * z[b]).sum();
            z[start] = 1.0 / (ljj * ljj) - s / ljj;
        }
        Some(Self { l, z })
    }

    /// `Σ[i, k]`, if it lies on the pattern of `L` (or its transpose).
    pub fn entry(&self, i: usize, k: usize) -> Option<Real> {
        let (r, c) = if i >= k { (i, k) } else { (k, i) };
        let offsets = self.l.col_offsets();
        let lane = &self.l.row_indices()[offsets[c]..offsets[c + 1]];
        lane.binary_search(&r).ok().map(|p| self.z[offsets[c] + p])
    }

    /// The `D × D` diagonal block starting at scalar `start` (every variable's own block lies on
    /// the pattern).
    pub fn block<const D: usize>(&self, start: usize) -> nalgebra::SMatrix<Real, D, D> {
        nalgebra::SMatrix::from_fn(|r, c| self.entry(start + r, start + c).unwrap_or(Real::NAN))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::DMatrix;
    use nalgebra_sparse::factorization::CscCholesky;

    #[test]
    fn the_selected_inverse_matches_the_dense_inverse_on_the_pattern() {
        // A sparse SPD matrix: a chain with a few long-range couplings.
        let n = 9;
        let mut a = DMatrix::<Real>::zeros(n, n);
        for i in 0..n {
            a[(i, i)] = 4.0 + i as Real * 0.1;
            if i + 1 < n {
                a[(i, i + 1)] = -1.0;
                a[(i + 1, i)] = -1.0;
            }
        }
        for (i, k) in [(0, 7), (2, 8), (1, 5)] {
            a[(i, k)] = 0.5;
            a[(k, i)] = 0.5;
        }
        let csc = CscMatrix::from(&a);
        let chol = CscCholesky::factor(&csc).unwrap();
        let sel = SelectedInverse::new(chol.l()).unwrap();
        let inv = a.try_inverse().unwrap();
        let mut checked = 0;
        for c in 0..n {
            for r in c..n {
                if let Some(v) = sel.entry(r, c) {
                    assert!(
                        (v - inv[(r, c)]).abs() < 1e-12,
                        "({r},{c}): {v} vs {}",
                        inv[(r, c)]
                    );
                    checked += 1;
                }
            }
        }
        // Every diagonal entry and all chain couplings are on the pattern.
        assert!(checked >= 2 * n - 1, "{checked}");
    }
}
