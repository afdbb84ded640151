//! Thinning long series for drawing: an SVG polyline of 10⁵ points is slow to open and no sharper.

/// At most about `max` items of `items`: every `ceil(n / max)`-th, always keeping the last one.
pub fn decimate<T: Copy>(items: &[T], max: usize) -> Vec<T> {
    let n = items.len();
    if n <= max.max(2) {
        return items.to_vec();
    }
    let stride = n.div_ceil(max.max(2) - 1);
    let mut out: Vec<T> = items.iter().step_by(stride).copied().collect();
    if !(n - 1).is_multiple_of(stride) {
        out.push(items[n - 1]);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn keeps_first_and_last_and_bounds_the_length() {
        let v: Vec<u32> = (0..1001).collect();
        let d = decimate(&v, 100);
        assert!(d.len() <= 101, "{}", d.len());
        assert_eq!((d[0], *d.last().unwrap()), (0, 1000));
        assert!(d.windows(2).all(|w| w[0] < w[1]));
        assert_eq!(decimate(&v[..5], 100), v[..5].to_vec());
    }
}
