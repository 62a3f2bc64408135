//! Anti-aliased, alpha-blended drawing primitives on `RgbImage`.
//!
//! Every shape is defined by a distance: a pixel's coverage is `clamp(half_width + 0.5 − d, 0, 1)`
//! where `d` is the distance from the pixel centre to the ideal shape, and the colour is blended
//! with `alpha × coverage`. Coordinates are continuous pixels (centre of pixel `(i, j)` at
//! `(i + 0.5, j + 0.5)`); shapes partly or wholly outside the image are clipped, never an error.

use super::font::{glyph, ADVANCE, GLYPH_HEIGHT, GLYPH_WIDTH, LINE_HEIGHT};
use image::{Rgb, RgbImage};

/// Blends `colour` into pixel `(x, y)` with opacity `alpha` ∈ [0, 1] (ignored outside the image).
#[inline]
pub fn blend_pixel(image: &mut RgbImage, x: i64, y: i64, colour: Rgb<u8>, alpha: f32) {
    if x < 0 || y < 0 || x >= image.width() as i64 || y >= image.height() as i64 || alpha <= 0.0 {
        return;
    }
    let alpha = alpha.min(1.0);
    let pixel = image.get_pixel_mut(x as u32, y as u32);
    for (channel, &target) in pixel.0.iter_mut().zip(&colour.0) {
        let mixed = *channel as f32 + (target as f32 - *channel as f32) * alpha;
        *channel = mixed.round().clamp(0.0, 255.0) as u8;
    }
}

/// A filled disc of radius `radius` centred at `(cx, cy)`.
pub fn fill_disc(image: &mut RgbImage, (cx, cy): (f32, f32), radius: f32, colour: Rgb<u8>, alpha: f32) {
    if !(cx.is_finite() && cy.is_finite() && radius.is_finite()) || radius <= 0.0 {
        return;
    }
    let reach = radius + 1.0;
    let Some((x0, y0, x1, y1)) = clip_box(image, cx - reach, cy - reach, cx + reach, cy + reach) else {
        return;
    };
    for y in y0..=y1 {
        for x in x0..=x1 {
            let d = (x as f32 + 0.5 - cx).hypot(y as f32 + 0.5 - cy);
            let coverage = (radius + 0.5 - d).clamp(0.0, 1.0);
            blend_pixel(image, x, y, colour, alpha * coverage);
        }
    }
}

/// A circle outline of radius `radius` and line width `width`.
pub fn stroke_circle(image: &mut RgbImage, (cx, cy): (f32, f32), radius: f32, width: f32, colour: Rgb<u8>, alpha: f32) {
    if !(cx.is_finite() && cy.is_finite() && radius.is_finite() && width.is_finite()) {
        return;
    }
    let reach = radius + width + 1.0;
    let Some((x0, y0, x1, y1)) = clip_box(image, cx - reach, cy - reach, cx + reach, cy + reach) else {
        return;
    };
    for y in y0..=y1 {
        for x in x0..=x1 {
            let d = ((x as f32 + 0.5 - cx).hypot(y as f32 + 0.5 - cy) - radius).abs();
            let coverage = (0.5 * width + 0.5 - d).clamp(0.0, 1.0);
            blend_pixel(image, x, y, colour, alpha * coverage);
        }
    }
}

/// A straight stroke of width `width` with round caps from `a` to `b`.
///
/// Walks the major axis and covers only the band around the line, so long lines cost
/// `O(length × width)`, not the bounding box.
pub fn stroke_line(image: &mut RgbImage, a: (f32, f32), b: (f32, f32), width: f32, colour: Rgb<u8>, alpha: f32) {
    let values = [a.0, a.1, b.0, b.1, width];
    if values.iter().any(|v| !v.is_finite()) || width <= 0.0 {
        return;
    }
    let half = 0.5 * width;
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let length_sq = dx * dx + dy * dy;
    let distance = |px: f32, py: f32| {
        let t = if length_sq > 0.0 { (((px - a.0) * dx + (py - a.1) * dy) / length_sq).clamp(0.0, 1.0) } else { 0.0 };
        (px - (a.0 + t * dx)).hypot(py - (a.1 + t * dy))
    };
    let reach = half + 1.0;
    let horizontal = dx.abs() >= dy.abs();
    // Along the major axis (clipped to the image), cover the band of the minor axis.
    let (start, end, size_major, size_minor) = if horizontal {
        (a.0.min(b.0), a.0.max(b.0), image.width(), image.height())
    } else {
        (a.1.min(b.1), a.1.max(b.1), image.height(), image.width())
    };
    let mut plot = |x: i64, y: i64| {
        let coverage = (half + 0.5 - distance(x as f32 + 0.5, y as f32 + 0.5)).clamp(0.0, 1.0);
        blend_pixel(image, x, y, colour, alpha * coverage);
    };
    let first = ((start - reach).floor() as i64).max(0);
    let last = ((end + reach).ceil() as i64).min(size_major as i64 - 1);
    let slope = if horizontal {
        if dx != 0.0 {
            dy / dx
        } else {
            0.0
        }
    } else if dy != 0.0 {
        dx / dy
    } else {
        0.0
    };
    let band = reach * (1.0 + slope * slope).sqrt() + 1.0;
    for major in first..=last {
        let centre_major = (major as f32 + 0.5).clamp(start, end);
        let centre_minor =
            if horizontal { a.1 + (centre_major - a.0) * slope } else { a.0 + (centre_major - a.1) * slope };
        let low = ((centre_minor - band).floor() as i64).max(0);
        let high = ((centre_minor + band).ceil() as i64).min(size_minor as i64 - 1);
        for minor in low..=high {
            if horizontal {
                plot(major, minor);
            } else {
                plot(minor, major);
            }
        }
    }
}

/// A filled axis-aligned rectangle `[x, x + width) × [y, y + height)` in whole pixels.
pub fn fill_rect(image: &mut RgbImage, (x, y): (i64, i64), (width, height): (u32, u32), colour: Rgb<u8>, alpha: f32) {
    let x_end = (x + width as i64).min(image.width() as i64);
    let y_end = (y + height as i64).min(image.height() as i64);
    for row in y.max(0)..y_end {
        for column in x.max(0)..x_end {
            blend_pixel(image, column, row, colour, alpha);
        }
    }
}

/// Size in pixels of `text` drawn at `scale` (lines split at `\n`).
pub fn text_size(text: &str, scale: u32) -> (u32, u32) {
    let scale = scale.max(1);
    let lines = text.split('\n').count() as u32;
    let longest = text.split('\n').map(|l| l.chars().count()).max().unwrap_or(0) as u32;
    if longest == 0 {
        return (0, lines * LINE_HEIGHT * scale);
    }
    ((longest * ADVANCE - (ADVANCE - GLYPH_WIDTH)) * scale, ((lines - 1) * LINE_HEIGHT + GLYPH_HEIGHT) * scale)
}

/// Draws `text` with its top-left corner at pixel `(x, y)`, each font pixel `scale`×`scale`.
pub fn draw_text(image: &mut RgbImage, (x, y): (i64, i64), text: &str, scale: u32, colour: Rgb<u8>) {
    let scale = scale.max(1) as i64;
    for (line_number, line) in text.split('\n').enumerate() {
        let top = y + line_number as i64 * LINE_HEIGHT as i64 * scale;
        for (column, character) in line.chars().enumerate() {
            let left = x + column as i64 * ADVANCE as i64 * scale;
            for (row, bits) in glyph(character).iter().enumerate() {
                for bit in 0..GLYPH_WIDTH as i64 {
                    if bits & (1 << (GLYPH_WIDTH as i64 - 1 - bit)) == 0 {
                        continue;
                    }
                    for sy in 0..scale {
                        for sx in 0..scale {
                            let px = left + bit * scale + sx;
                            let py = top + row as i64 * scale + sy;
                            blend_pixel(image, px, py, colour, 1.0);
                        }
                    }
                }
            }
        }
    }
}

/// The pixel box covering `[x0, x1] × [y0, y1]` clipped to the image, or `None` if empty.
fn clip_box(image: &RgbImage, x0: f32, y0: f32, x1: f32, y1: f32) -> Option<(i64, i64, i64, i64)> {
    let x0 = (x0.floor() as i64).max(0);
    let y0 = (y0.floor() as i64).max(0);
    let x1 = (x1.ceil() as i64).min(image.width() as i64 - 1);
    let y1 = (y1.ceil() as i64).min(image.height() as i64 - 1);
    (x0 <= x1 && y0 <= y1).then_some((x0, y0, x1, y1))
}
