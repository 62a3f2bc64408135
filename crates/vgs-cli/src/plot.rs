//! A small line chart (‖e_t‖ over frames) drawn with `vgs-vision`'s primitives, so plots need
//! no font files.

use image::{Rgb, RgbImage};
use vgs_vision::overlay::draw::{draw_text, stroke_line};

const COLOURS: [Rgb<u8>; 4] = [Rgb([30, 110, 220]), Rgb([220, 80, 30]), Rgb([40, 160, 60]), Rgb([150, 60, 180])];

/// A `width × height` chart of `series` (name, values; NaN = gap) against the frame index.
pub fn line_chart(title: &str, series: &[(String, Vec<f64>)], width: u32, height: u32) -> RgbImage {
    let mut img = RgbImage::from_pixel(width, height, Rgb([255, 255, 255]));
    let (left, right, top, bottom) = (60.0f32, width as f32 - 16.0, 30.0f32, height as f32 - 30.0);
    let n = series.iter().map(|(_, v)| v.len()).max().unwrap_or(0).max(2);
    let max = series.iter().flat_map(|(_, v)| v.iter().copied()).filter(|x| x.is_finite()).fold(0.0f64, f64::max);
    let max = if max > 0.0 { max * 1.05 } else { 1.0 };
    let axis = Rgb([60, 60, 60]);
    stroke_line(&mut img, (left, bottom), (right, bottom), 1.0, axis, 1.0);
    stroke_line(&mut img, (left, top), (left, bottom), 1.0, axis, 1.0);
    draw_text(&mut img, (left as i64, 8), title, 2, axis);
    draw_text(&mut img, (4, top as i64), &format!("{max:.0}"), 1, axis);
    draw_text(&mut img, (4, bottom as i64 - 8), "0", 1, axis);
    draw_text(&mut img, (right as i64 - 60, bottom as i64 + 10), &format!("frame {}", n - 1), 1, axis);
    let x = |i: usize| left + (right - left) * i as f32 / (n - 1) as f32;
    let y = |v: f64| bottom - (bottom - top) * (v / max) as f32;
    for (s, (name, values)) in series.iter().enumerate() {
        let colour = COLOURS[s % COLOURS.len()];
        for (i, w) in values.windows(2).enumerate() {
            if w[0].is_finite() && w[1].is_finite() {
                stroke_line(&mut img, (x(i), y(w[0])), (x(i + 1), y(w[1])), 1.5, colour, 1.0);
            }
        }
        draw_text(&mut img, (right as i64 - 120, top as i64 + 12 * s as i64), name, 1, colour);
    }
    img
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn chart_draws_the_series_where_it_belongs() {
        // 200×120: plot area x 60..184, y 30..90; max 20 → 21 after headroom.
        let img = line_chart("e", &[("p2p".into(), vec![0.0, 10.0, 20.0])], 200, 120);
        let blue = |x: u32, y: u32| {
            let p = img.get_pixel(x, y).0;
            p[2] > 150 && p[0] < 150
        };
        // Between (122, 61.4) and (184, 32.9) the line passes (153, 47.2).
        assert!((45..50).any(|y| blue(153, y)));
        assert!(!blue(153, 80) && !blue(100, 40));
    }
}
