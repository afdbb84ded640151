//! A small software rasteriser for the top-down view: filled polygons and circles, thick lines,
//! dots, with alpha blending, into a row-major RGB8 buffer.
//!
//! Coordinates are pixels, `(0, 0)` at the top-left corner of the top-left pixel; a pixel is
//! covered when its centre is inside the shape (no anti-aliasing: cheap and deterministic).

use swarmslam_sim::debug_draw::Rgb;

/// A view of an RGB8 image buffer of `width × height` pixels.
pub(crate) struct Canvas<'a> {
    buf: &'a mut [u8],
    width: usize,
    height: usize,
    /// Scratch list of scanline crossings, reused across polygons.
    crossings: Vec<f64>,
}

impl<'a> Canvas<'a> {
    /// Wraps `buf`, which must hold `width · height · 3` bytes.
    ///
    /// # Panics
    /// If the buffer has the wrong length (an internal bug).
    pub(crate) fn new(buf: &'a mut [u8], width: usize, height: usize) -> Self {
        assert_eq!(buf.len(), width * height * 3, "canvas buffer length");
        Self {
            buf,
            width,
            height,
            crossings: Vec::with_capacity(16),
        }
    }

    /// Image width, pixels.
    pub(crate) fn width(&self) -> usize {
        self.width
    }

    /// Image height, pixels.
    pub(crate) fn height(&self) -> usize {
        self.height
    }

    /// Fills the whole image with `c`.
    pub(crate) fn clear(&mut self, c: Rgb) {
        for px in self.buf.chunks_exact_mut(3) {
            px.copy_from_slice(&c);
        }
    }

    /// Blends `c` with opacity `alpha ∈ [0, 1]` over the pixels `x0..x1` of row `y` (clipped).
    #[inline]
    fn span(&mut self, y: i64, x0: i64, x1: i64, c: Rgb, alpha: f32) {
        if y < 0 || y >= self.height as i64 {
            return;
        }
        let x0 = x0.max(0) as usize;
        let x1 = (x1.min(self.width as i64)).max(0) as usize;
        if x0 >= x1 {
            return;
        }
        let row = y as usize * self.width * 3;
        let px = &mut self.buf[row + x0 * 3..row + x1 * 3];
        if alpha >= 1.0 {
            for p in px.chunks_exact_mut(3) {
                p.copy_from_slice(&c);
            }
        } else {
            let a = (alpha.clamp(0.0, 1.0) * 256.0) as u32;
            for p in px.chunks_exact_mut(3) {
                for k in 0..3 {
                    let old = u32::from(p[k]);
                    p[k] = ((old * (256 - a) + u32::from(c[k]) * a) >> 8) as u8;
                }
            }
        }
    }

    /// Fills the axis-aligned rectangle `[x0, x1) × [y0, y1)` (pixel centres inside).
    pub(crate) fn fill_rect(&mut self, x0: f64, y0: f64, x1: f64, y1: f64, c: Rgb, alpha: f32) {
        let (ya, yb) = (first_centre(y0.min(y1)), first_centre(y0.max(y1)));
        let (xa, xb) = (first_centre(x0.min(x1)), first_centre(x0.max(x1)));
        for y in ya..yb {
            self.span(y, xa, xb, c, alpha);
        }
    }

    /// Fills the polygon `pts` (any simple or self-intersecting outline, even–odd rule).
    pub(crate) fn fill_polygon(&mut self, pts: &[(f64, f64)], c: Rgb, alpha: f32) {
        if pts.len() < 3 || pts.iter().any(|p| !p.0.is_finite() || !p.1.is_finite()) {
            return;
        }
        let (mut ymin, mut ymax) = (f64::INFINITY, f64::NEG_INFINITY);
        for p in pts {
            ymin = ymin.min(p.1);
            ymax = ymax.max(p.1);
        }
        let ya = first_centre(ymin).max(0);
        let yb = first_centre(ymax).min(self.height as i64);
        let mut crossings = std::mem::take(&mut self.crossings);
        for y in ya..yb {
            let yc = y as f64 + 0.5;
            crossings.clear();
            for i in 0..pts.len() {
                let (a, b) = (pts[i], pts[(i + 1) % pts.len()]);
                if (a.1 <= yc) != (b.1 <= yc) {
                    crossings.push(a.0 + (yc - a.1) / (b.1 - a.1) * (b.0 - a.0));
                }
            }
            crossings.sort_unstable_by(f64::total_cmp);
            for pair in crossings.chunks_exact(2) {
                self.span(y, first_centre(pair[0]), first_centre(pair[1]), c, alpha);
            }
        }
        self.crossings = crossings;
    }

    /// Fills the disc of radius `r` around `(cx, cy)`.
    pub(crate) fn fill_circle(&mut self, cx: f64, cy: f64, r: f64, c: Rgb, alpha: f32) {
        if !(cx.is_finite() && cy.is_finite() && r.is_finite()) || r <= 0.0 {
            return;
        }
        let ya = first_centre(cy - r).max(0);
        let yb = first_centre(cy + r).min(self.height as i64);
        for y in ya..yb {
            let dy = y as f64 + 0.5 - cy;
            let half = (r * r - dy * dy).max(0.0).sqrt();
            self.span(
                y,
                first_centre(cx - half),
                first_centre(cx + half),
                c,
                alpha,
            );
        }
    }

    /// Draws the ring of mean radius `r` and width `w` around `(cx, cy)`.
    pub(crate) fn ring(&mut self, cx: f64, cy: f64, r: f64, w: f64, c: Rgb, alpha: f32) {
        if !(cx.is_finite() && cy.is_finite() && r.is_finite()) || r <= 0.0 {
            return;
        }
        let (ro, ri) = (r + w / 2.0, (r - w / 2.0).max(0.0));
        let ya = first_centre(cy - ro).max(0);
        let yb = first_centre(cy + ro).min(self.height as i64);
        for y in ya..yb {
            let dy = y as f64 + 0.5 - cy;
            let outer = (ro * ro - dy * dy).max(0.0).sqrt();
            if dy.abs() < ri {
                let inner = (ri * ri - dy * dy).sqrt();
                self.span(
                    y,
                    first_centre(cx - outer),
                    first_centre(cx - inner),
                    c,
                    alpha,
                );
                self.span(
                    y,
                    first_centre(cx + inner),
                    first_centre(cx + outer),
                    c,
                    alpha,
                );
            } else {
                self.span(
                    y,
                    first_centre(cx - outer),
                    first_centre(cx + outer),
                    c,
                    alpha,
                );
            }
        }
    }

    /// Draws a line of width `w` pixels from `a` to `b` (a filled quad; at least one pixel wide).
    pub(crate) fn line(&mut self, a: (f64, f64), b: (f64, f64), w: f64, c: Rgb, alpha: f32) {
        let (dx, dy) = (b.0 - a.0, b.1 - a.1);
        let len = dx.hypot(dy);
        if !len.is_finite() {
            return;
        }
        let half = w.max(1.0) / 2.0;
        if len < 1e-9 {
            self.fill_rect(a.0 - half, a.1 - half, a.0 + half, a.1 + half, c, alpha);
            return;
        }
        // Extend by half a pixel at both ends so short lines and joints are not gappy.
        let (ux, uy) = (dx / len * 0.5, dy / len * 0.5);
        let (nx, ny) = (-dy / len * half, dx / len * half);
        let quad = [
            (a.0 - ux + nx, a.1 - uy + ny),
            (b.0 + ux + nx, b.1 + uy + ny),
            (b.0 + ux - nx, b.1 + uy - ny),
            (a.0 - ux - nx, a.1 - uy - ny),
        ];
        self.fill_polygon(&quad, c, alpha);
    }

    /// Sets a square dot of side `size` pixels centred on `(x, y)`.
    pub(crate) fn dot(&mut self, x: f64, y: f64, size: f64, c: Rgb, alpha: f32) {
        let h = size / 2.0;
        self.fill_rect(x - h, y - h, x + h, y + h, c, alpha);
    }

    /// The colour of pixel `(x, y)` (tests).
    #[cfg(test)]
    pub(crate) fn pixel(&self, x: usize, y: usize) -> Rgb {
        let i = (y * self.width + x) * 3;
        [self.buf[i], self.buf[i + 1], self.buf[i + 2]]
    }
}

/// The first pixel index whose centre is at or after coordinate `v` (saturating for huge values).
#[inline]
fn first_centre(v: f64) -> i64 {
    (v - 0.5).ceil().clamp(-1.0e9, 1.0e9) as i64
}

#[cfg(test)]
mod tests {
    use super::*;

    const W: Rgb = [255, 255, 255];
    const K: Rgb = [0, 0, 0];

    fn count(c: &Canvas<'_>, col: Rgb) -> usize {
        let mut n = 0;
        for y in 0..c.height {
            for x in 0..c.width {
                n += usize::from(c.pixel(x, y) == col);
            }
        }
        n
    }

    #[test]
    fn shapes_cover_the_expected_pixels() {
        let mut buf = vec![0u8; 20 * 10 * 3];
        let mut c = Canvas::new(&mut buf, 20, 10);
        c.clear(W);
        c.fill_rect(2.0, 3.0, 6.0, 5.0, K, 1.0);
        assert_eq!(count(&c, K), 8);
        assert_eq!(c.pixel(2, 3), K);
        assert_eq!(c.pixel(6, 3), W);
        c.clear(W);
        // A triangle covering half of a 10×10 square: about 50 pixel centres.
        c.fill_polygon(&[(0.0, 0.0), (10.0, 0.0), (0.0, 10.0)], K, 1.0);
        let n = count(&c, K);
        assert!((45..=55).contains(&n), "{n}");
        c.clear(W);
        c.fill_circle(10.0, 5.0, 4.0, K, 1.0);
        let n = count(&c, K) as f64;
        assert!((n - std::f64::consts::PI * 16.0).abs() < 6.0, "{n}");
        c.clear(W);
        c.line((1.0, 5.0), (19.0, 5.0), 1.0, K, 1.0);
        assert_eq!(count(&c, K), 19);
        c.clear(W);
        // Clipping: shapes far outside the image draw nothing and do not panic.
        c.fill_circle(-1e12, 3.0, 1e6, K, 1.0);
        c.line((-1e9, -1e9), (-1e9, 5.0), 3.0, K, 1.0);
        c.fill_polygon(&[(f64::NAN, 0.0), (1.0, 1.0), (2.0, 0.0)], K, 1.0);
        assert_eq!(count(&c, K), 0);
        c.fill_rect(0.0, 0.0, 1.0, 1.0, K, 0.5);
        assert_eq!(c.pixel(0, 0), [127, 127, 127]);
    }
}
