//! Raster layers as textures: the methane plume heatmap (steady, built once per session) and
//! each grid SLAM estimator's occupancy grid at the step on display (rebuilt when it changes), and
//! each map-based localiser's likelihood field (steady, built once per session).

use crate::palette;
use crate::session::{GridHistory, Session};
use crate::view_transform::ViewTransform;
use egui::{Color32, ColorImage, Context, Painter, Rect, TextureHandle, TextureOptions, pos2};
use swarmslam_core::Point2;
use swarmslam_estimators::localisation::amcl::LikelihoodField;

/// Methane heatmap resolution, cells along the longer side of the world.
const HEATMAP_CELLS: usize = 256;
/// Largest occupancy texture side, cells (larger grids are subsampled).
const MAX_GRID_TEXTURE: usize = 2048;

/// The textures of one session.
#[derive(Default)]
pub struct Rasters {
    methane: Option<(TextureHandle, Rect)>,
    methane_built: bool,
    grids: Vec<Option<(u64, TextureHandle)>>,
    fields: Vec<Option<TextureHandle>>,
    fields_built: bool,
}

impl Rasters {
    /// Forgets every texture (a new session).
    pub fn clear(&mut self) {
        *self = Self::default();
    }

    /// Draws the methane concentration over the world bounds, log-scaled to its maximum.
    pub fn draw_methane(
        &mut self,
        ctx: &Context,
        painter: &Painter,
        view: &ViewTransform,
        session: &Session,
    ) {
        if !self.methane_built {
            self.methane_built = true;
            self.methane = methane_texture(ctx, session);
        }
        if let Some((tex, world)) = &self.methane {
            let a = view.to_screen(Point2::new(f64::from(world.min.x), f64::from(world.max.y)));
            let b = view.to_screen(Point2::new(f64::from(world.max.x), f64::from(world.min.y)));
            painter.image(tex.id(), Rect::from_two_pos(a, b), uv(), Color32::WHITE);
        }
    }

    /// Draws the likelihood field of each visible estimator that has one (`amcl`): the beam
    /// score per cell, brightest where a beam end point fits a wall best.
    pub fn draw_likelihood(
        &mut self,
        ctx: &Context,
        painter: &Painter,
        view: &ViewTransform,
        session: &Session,
        visible: impl Fn(usize) -> bool,
    ) {
        let n = session.estimator_ids().len();
        if !self.fields_built {
            self.fields_built = true;
            self.fields = (0..n)
                .map(|i| {
                    let f = session.likelihood_field(i)?;
                    let img = field_image(f, palette::estimator(i));
                    Some(ctx.load_texture(format!("likelihood-{i}"), img, TextureOptions::LINEAR))
                })
                .collect();
        }
        for i in 0..n {
            let (Some(Some(tex)), Some(f)) = (self.fields.get(i), session.likelihood_field(i))
            else {
                continue;
            };
            if !visible(i) {
                continue;
            }
            let ((origin, cell), (nx, ny)) = (f.geometry(), f.dims());
            let lo = Point2::new(origin[0], origin[1] + cell * ny as f64);
            let hi = Point2::new(origin[0] + cell * nx as f64, origin[1]);
            painter.image(
                tex.id(),
                Rect::from_two_pos(view.to_screen(lo), view.to_screen(hi)),
                uv(),
                Color32::WHITE,
            );
        }
    }

    /// Draws each visible grid estimator's occupancy at the cursor's step.
    pub fn draw_grids(
        &mut self,
        ctx: &Context,
        painter: &Painter,
        view: &ViewTransform,
        session: &Session,
        visible: impl Fn(usize) -> bool,
    ) {
        let step = session.current().step;
        let n = session.estimator_ids().len();
        self.grids.resize_with(n, || None);
        for i in 0..n {
            let Some(h) = session.grid(i) else { continue };
            if !visible(i) {
                continue;
            }
            let stale = self.grids[i].as_ref().is_none_or(|(s, _)| *s != step);
            if stale {
                let img = grid_image(h, step, palette::estimator(i));
                let tex = ctx.load_texture(format!("occupancy-{i}"), img, TextureOptions::NEAREST);
                self.grids[i] = Some((step, tex));
            }
            if let Some((_, tex)) = &self.grids[i] {
                let lo = Point2::new(h.origin[0], h.origin[1] + h.cell * h.ny as f64);
                let hi = Point2::new(h.origin[0] + h.cell * h.nx as f64, h.origin[1]);
                painter.image(
                    tex.id(),
                    Rect::from_two_pos(view.to_screen(lo), view.to_screen(hi)),
                    uv(),
                    Color32::WHITE,
                );
            }
        }
    }
}

fn uv() -> Rect {
    Rect::from_min_max(pos2(0.0, 0.0), pos2(1.0, 1.0))
}

/// The plume's concentration sampled at cell centres over the bounds (row 0 at the top).
fn methane_texture(ctx: &Context, session: &Session) -> Option<(TextureHandle, Rect)> {
    let layout = session.layout();
    let plume = layout.plume.as_ref()?;
    let (lo, hi) = layout.bounds;
    let (w, h) = (hi.x - lo.x, hi.y - lo.y);
    if !(w.is_finite() && h.is_finite()) || w <= 0.0 || h <= 0.0 {
        return None;
    }
    let cell = w.max(h) / HEATMAP_CELLS as f64;
    let (nx, ny) = ((w / cell).ceil() as usize, (h / cell).ceil() as usize);
    let mut values = Vec::with_capacity(nx * ny);
    for r in 0..ny {
        let y = hi.y - (r as f64 + 0.5) * cell;
        for c in 0..nx {
            let x = lo.x + (c as f64 + 0.5) * cell;
            values.push((plume.concentration(Point2::new(x, y)) - plume.background).max(0.0));
        }
    }
    let max = values.iter().copied().fold(0.0, f64::max);
    if max <= 0.0 {
        return None;
    }
    let scale = (1.0 + max).ln();
    let pixels = values
        .iter()
        .map(|&v| palette::plume(((1.0 + v).ln() / scale) as f32))
        .collect();
    let img = ColorImage::new([nx, ny], pixels);
    let tex = ctx.load_texture("methane", img, TextureOptions::LINEAR);
    let world = Rect::from_min_max(
        pos2(lo.x as f32, (hi.y - ny as f64 * cell) as f32),
        pos2((lo.x + nx as f64 * cell) as f32, hi.y as f32),
    );
    Some((tex, world))
}

/// A likelihood field as an image (row 0 at the top, at most [`MAX_GRID_TEXTURE`] per side, the
/// largest score of each block), scores scaled to the field's range as `color`'s opacity.
fn field_image(f: &LikelihoodField, color: Color32) -> ColorImage {
    let (nx, ny) = f.dims();
    let scores = f.scores();
    let (lo, hi) = scores
        .iter()
        .fold((f32::INFINITY, f32::NEG_INFINITY), |(a, b), &v| {
            (a.min(v), b.max(v))
        });
    let span = if hi > lo { hi - lo } else { 1.0 };
    let sub = nx.max(ny).div_ceil(MAX_GRID_TEXTURE).max(1);
    let (w, ht) = (nx.div_ceil(sub), ny.div_ceil(sub));
    let mut pixels = vec![Color32::TRANSPARENT; w * ht];
    for r in 0..ht {
        let j0 = ny.saturating_sub((r + 1) * sub);
        let j1 = ny - r * sub;
        for c in 0..w {
            let (i0, i1) = (c * sub, ((c + 1) * sub).min(nx));
            let v = (j0..j1)
                .flat_map(|j| (i0..i1).map(move |i| j * nx + i))
                .map(|k| scores[k])
                .fold(lo, f32::max);
            pixels[r * w + c] = color.gamma_multiply(0.7 * (v - lo) / span);
        }
    }
    ColorImage::new([w, ht], pixels)
}

/// The grid at `step` as an image (row 0 at the top), occupied cells in `color`.
fn grid_image(h: &GridHistory, step: u64, color: Color32) -> ColorImage {
    let sub = h.nx.max(h.ny).div_ceil(MAX_GRID_TEXTURE).max(1);
    let (w, ht) = (h.nx.div_ceil(sub), h.ny.div_ceil(sub));
    let mut pixels = vec![Color32::TRANSPARENT; w * ht];
    let fill = color.gamma_multiply(0.8);
    for r in 0..ht {
        let j0 = h.ny.saturating_sub((r + 1) * sub);
        let j1 = h.ny - r * sub;
        for c in 0..w {
            let i0 = c * sub;
            let i1 = ((c + 1) * sub).min(h.nx);
            let any = (j0..j1).any(|j| (i0..i1).any(|i| h.occupied_at(i, j, step)));
            if any {
                pixels[r * w + c] = fill;
            }
        }
    }
    ColorImage::new([w, ht], pixels)
}
