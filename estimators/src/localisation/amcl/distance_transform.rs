//! The exact Euclidean distance transform of a binary grid (Felzenszwalb & Huttenlocher,
//! "Distance Transforms of Sampled Functions", Theory of Computing 8, 2012): the squared distance
//! from every cell to the nearest occupied cell, in cells², by the 1-D lower envelope of parabolas
//! over each column and then over each row. O(cells) time; exact, not the chamfer approximation.
//!
//! Hand-written rather than taken from an image-processing crate: the transform is forty lines,
//! and the crates that offer it (`imageproc`) would bring an image stack into the estimators.

/// Squared distance standing for "no occupied cell in this line" (larger than any real one).
const FAR: f64 = 1e20;

/// Squared Euclidean distances, in cells², from each cell of the `width × height` grid `occupied`
/// (row-major from the bottom, non-zero = occupied) to the nearest occupied cell; `None` if no cell
/// is occupied (every distance would be infinite).
pub fn squared_distance_transform(
    occupied: &[u8],
    width: usize,
    height: usize,
) -> Option<Vec<f64>> {
    assert_eq!(occupied.len(), width * height, "grid size");
    if !occupied.iter().any(|&c| c != 0) {
        return None;
    }
    let mut d: Vec<f64> = occupied
        .iter()
        .map(|&c| if c != 0 { 0.0 } else { FAR })
        .collect();
    let n = width.max(height);
    let mut line = vec![0.0; n];
    let mut out = vec![0.0; n];
    let mut v = vec![0usize; n];
    let mut z = vec![0.0; n + 1];
    // Columns.
    for i in 0..width {
        for j in 0..height {
            line[j] = d[j * width + i];
        }
        lower_envelope(&line[..height], &mut out[..height], &mut v, &mut z);
        for j in 0..height {
            d[j * width + i] = out[j];
        }
    }
    // Rows.
    for j in 0..height {
        let row = &mut d[j * width..(j + 1) * width];
        line[..width].copy_from_slice(row);
        lower_envelope(&line[..width], &mut out[..width], &mut v, &mut z);
        row.copy_from_slice(&out[..width]);
    }
    Some(d)
}

/// `out[q] = min_p (q − p)² + f[p]`: the lower envelope of the parabolas rooted at each `p`.
/// `v` and `z` are scratch of length ≥ `f.len()` and `f.len() + 1`.
fn lower_envelope(f: &[f64], out: &mut [f64], v: &mut [usize], z: &mut [f64]) {
    let n = f.len();
    let mut k = 0usize;
    v[0] = 0;
    z[0] = f64::NEG_INFINITY;
    z[1] = f64::INFINITY;
    let intersect = |q: usize, p: usize| -> f64 {
        let (q, p) = (q as f64, p as f64);
        ((f[q as usize] + q * q) - (f[p as usize] + p * p)) / (2.0 * (q - p))
    };
    for q in 1..n {
        let mut s = intersect(q, v[k]);
        while s <= z[k] {
            k -= 1;
            s = intersect(q, v[k]);
        }
        k += 1;
        v[k] = q;
        z[k] = s;
        z[k + 1] = f64::INFINITY;
    }
    k = 0;
    for (q, o) in out.iter_mut().enumerate() {
        while z[k + 1] < q as f64 {
            k += 1;
        }
        let dq = q as f64 - v[k] as f64;
        *o = dq * dq + f[v[k]];
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn brute_force(occ: &[u8], w: usize, h: usize) -> Vec<f64> {
        let pts: Vec<(f64, f64)> = (0..w * h)
            .filter(|&k| occ[k] != 0)
            .map(|k| ((k % w) as f64, (k / w) as f64))
            .collect();
        (0..w * h)
            .map(|k| {
                let (x, y) = ((k % w) as f64, (k / w) as f64);
                pts.iter()
                    .map(|(px, py)| (x - px).powi(2) + (y - py).powi(2))
                    .fold(f64::INFINITY, f64::min)
            })
            .collect()
    }

    #[test]
    fn a_single_occupied_cell_gives_squared_euclidean_distances() {
        let (w, h) = (7, 5);
        let mut occ = vec![0u8; w * h];
        occ[2 * w + 3] = 1;
        let d = squared_distance_transform(&occ, w, h).unwrap();
        assert_eq!(d[2 * w + 3], 0.0);
        assert_eq!(d[0], 9.0 + 4.0);
        assert_eq!(d[4 * w + 6], 9.0 + 4.0);
        assert_eq!(d[2 * w], 9.0);
    }

    #[test]
    fn an_empty_grid_has_no_transform() {
        assert!(squared_distance_transform(&[0; 12], 4, 3).is_none());
    }

    proptest! {
        #[test]
        fn equals_the_brute_force_distances(
            w in 1usize..12, h in 1usize..12, seed in proptest::collection::vec(0u8..6, 144)
        ) {
            let mut occ: Vec<u8> = seed[..w * h].iter().map(|&s| u8::from(s == 0)).collect();
            occ[0] = 1;
            let d = squared_distance_transform(&occ, w, h).unwrap();
            prop_assert_eq!(d, brute_force(&occ, w, h));
        }
    }
}
