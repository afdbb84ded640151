//! The Hungarian (Kuhn–Munkres) algorithm for the rectangular linear assignment problem, O(n²m)
//! with `n = min(rows, cols)` and `m = max(rows, cols)` (Kuhn 1955; the shortest augmenting path
//! form with row and column potentials, as in Jonker–Volgenant and the e-maxx formulation).

use swarmslam_core::Real;

/// Minimum-cost assignment of the `rows × cols` row-major cost matrix `cost`.
///
/// Every row is assigned to a distinct column when `rows ≤ cols`, every column to a distinct row
/// otherwise. Returns, for each row, its column (`None` if unassigned because `rows > cols`) and
/// the total cost (of the given matrix). Non-finite entries are treated as a penalty of
/// `10⁶ · max(1, max |finite cost|)`, so the algorithm stays well defined.
///
/// # Panics
/// If `cost.len() != rows * cols` (an internal bug in the caller).
pub fn hungarian(cost: &[Real], rows: usize, cols: usize) -> (Vec<Option<usize>>, Real) {
    assert_eq!(cost.len(), rows * cols, "cost matrix has the wrong size");
    if rows == 0 || cols == 0 {
        return (vec![None; rows], 0.0);
    }
    let big = cost
        .iter()
        .filter(|c| c.is_finite())
        .fold(0.0, |m: Real, c| m.max(c.abs()))
        .max(1.0)
        * 1e6;
    let transposed = rows > cols;
    let (n, m) = if transposed {
        (cols, rows)
    } else {
        (rows, cols)
    };
    let at = |i: usize, j: usize| {
        let c = if transposed {
            cost[j * cols + i]
        } else {
            cost[i * cols + j]
        };
        if c.is_finite() { c } else { big }
    };
    // 1-based potentials u (rows), v (cols); p[j] = row matched to column j (0 = none).
    let mut u = vec![0.0; n + 1];
    let mut v = vec![0.0; m + 1];
    let mut p = vec![0usize; m + 1];
    let mut way = vec![0usize; m + 1];
    let mut minv = vec![0.0; m + 1];
    let mut used = vec![false; m + 1];
    for i in 1..=n {
        p[0] = i;
        let mut j0 = 0;
        minv.fill(Real::INFINITY);
        used.fill(false);
        loop {
            used[j0] = true;
            let i0 = p[j0];
            let mut delta = Real::INFINITY;
            let mut j1 = 0;
            for j in 1..=m {
                if !used[j] {
                    let cur = at(i0 - 1, j - 1) - u[i0] - v[j];
                    if cur < minv[j] {
                        minv[j] = cur;
                        way[j] = j0;
                    }
                    if minv[j] < delta {
                        delta = minv[j];
                        j1 = j;
                    }
                }
            }
            for j in 0..=m {
                if used[j] {
                    u[p[j]] += delta;
                    v[j] -= delta;
                } else {
                    minv[j] -= delta;
                }
            }
            j0 = j1;
            if p[j0] == 0 {
                break;
            }
        }
        loop {
            let j1 = way[j0];
            p[j0] = p[j1];
            j0 = j1;
            if j0 == 0 {
                break;
            }
        }
    }
    let mut assign = vec![None; rows];
    let mut total = 0.0;
    for (j, &pj) in p.iter().enumerate().skip(1) {
        if pj != 0 {
            let (r, c) = if transposed {
                (j - 1, pj - 1)
            } else {
                (pj - 1, j - 1)
            };
            assign[r] = Some(c);
            total += cost[r * cols + c];
        }
    }
    (assign, total)
}
