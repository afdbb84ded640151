//! Saving the canvas as PNG: crop the window screenshot to the canvas and encode it.

use crate::InspectorError;
use egui::{ColorImage, Rect};
use std::path::Path;

/// The part of `image` (physical pixels) under `rect` (points, `pixels_per_point` pixels each),
/// clamped to the image.
pub fn crop(image: &ColorImage, rect: Rect, pixels_per_point: f32) -> ColorImage {
    let [w, h] = image.size;
    let px = |v: f32, max: usize| ((v * pixels_per_point).round().max(0.0) as usize).min(max);
    let (x0, x1) = (px(rect.min.x, w), px(rect.max.x, w));
    let (y0, y1) = (px(rect.min.y, h), px(rect.max.y, h));
    let (cw, ch) = (x1.saturating_sub(x0), y1.saturating_sub(y0));
    let mut pixels = Vec::with_capacity(cw * ch);
    for y in y0..y0 + ch {
        pixels.extend_from_slice(&image.pixels[y * w + x0..y * w + x0 + cw]);
    }
    ColorImage::new([cw, ch], pixels)
}

/// Writes `image` as an 8-bit RGBA PNG at `path` (parent folders created).
///
/// # Errors
/// [`InspectorError::Screenshot`] if the image is empty or the file cannot be written.
pub fn write_png(image: &ColorImage, path: &Path) -> Result<(), InspectorError> {
    let err = |message: String| InspectorError::Screenshot {
        path: path.to_owned(),
        message,
    };
    let [w, h] = image.size;
    if w == 0 || h == 0 {
        return Err(err("the image is empty".to_owned()));
    }
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(|e| err(e.to_string()))?;
    }
    let file = std::fs::File::create(path).map_err(|e| err(e.to_string()))?;
    let width = u32::try_from(w).map_err(|e| err(e.to_string()))?;
    let height = u32::try_from(h).map_err(|e| err(e.to_string()))?;
    let mut enc = png::Encoder::new(std::io::BufWriter::new(file), width, height);
    enc.set_color(png::ColorType::Rgba);
    enc.set_depth(png::BitDepth::Eight);
    let mut writer = enc.write_header().map_err(|e| err(e.to_string()))?;
    let bytes: Vec<u8> = image
        .pixels
        .iter()
        .flat_map(|c| c.to_srgba_unmultiplied())
        .collect();
    writer
        .write_image_data(&bytes)
        .map_err(|e| err(e.to_string()))?;
    writer.finish().map_err(|e| err(e.to_string()))
}

#[cfg(test)]
mod tests {
    use super::*;
    use egui::{Color32, pos2};

    #[test]
    fn crop_takes_the_canvas_pixels_and_the_png_decodes() {
        let mut img = ColorImage::new([8, 6], vec![Color32::BLACK; 48]);
        img.pixels[2 * 8 + 4] = Color32::RED; // (x 4, y 2)
        // 2 pixels per point: points (2, 1)–(3, 2) are pixels (4, 2)–(6, 4).
        let c = crop(
            &img,
            Rect::from_min_max(pos2(2.0, 1.0), pos2(3.0, 2.0)),
            2.0,
        );
        assert_eq!(c.size, [2, 2]);
        assert_eq!(c.pixels[0], Color32::RED);
        assert_eq!(c.pixels[3], Color32::BLACK);
        let big = crop(
            &img,
            Rect::from_min_max(pos2(-5.0, -5.0), pos2(50.0, 50.0)),
            1.0,
        );
        assert_eq!(big.size, [8, 6]);

        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("sub/shot.png");
        write_png(&c, &path).unwrap();
        let decoder =
            png::Decoder::new(std::io::BufReader::new(std::fs::File::open(&path).unwrap()));
        let reader = decoder.read_info().unwrap();
        assert_eq!((reader.info().width, reader.info().height), (2, 2));
        let empty = ColorImage::new([0, 0], Vec::new());
        assert!(write_png(&empty, &path).is_err());
    }
}
