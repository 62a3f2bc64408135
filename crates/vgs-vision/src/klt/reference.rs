//! The tracker as written before its windows were read whole (session 16), kept to check
//! that the fast path gives the same tracks to the bit.
#![cfg(test)]

use super::{lost, LossReason, Pyramid, TrackStatus, TrackedPoint};
use crate::KltConfig;

fn track_one_reference(previous: &Pyramid, next: &Pyramid, x: f32, y: f32, config: &KltConfig) -> TrackedPoint {
    let levels = previous.levels.len().min(next.levels.len());
    let channels = previous.channel_count().min(next.channel_count());
    let (width, height) = previous.size();
    let inside = |px: f32, py: f32| px >= 0.0 && py >= 0.0 && px < width as f32 && py < height as f32;
    if !x.is_finite() || !y.is_finite() || !inside(x, y) || channels == 0 {
        return lost(x, y, LossReason::LeftImage);
    }
    let radius = config.window_radius as i64;
    let window_pixels = ((2 * radius + 1) * (2 * radius + 1)) as f32;
    // Per pixel of the window and per channel: the structure matrix and the residual are
    // sums over the channels; the thresholds stay per window pixel (and, for the residual,
    // per channel), so one channel gives the grey tracker exactly.
    let samples = window_pixels * channels as f32;
    let (mut guess_x, mut guess_y) = (0.0f32, 0.0f32);
    for level in (0..levels).rev() {
        let scale = 0.5f32.powi(level as i32);
        let (ux, uy) = (x * scale, y * scale);
        let (planes_i, planes_j) = (&previous.levels[level][..channels], &next.levels[level][..channels]);
        // Window of the previous frame: values and gradients, channel by channel.
        let mut window = Vec::with_capacity(samples as usize);
        let (mut gxx, mut gxy, mut gyy) = (0.0f32, 0.0f32, 0.0f32);
        for (channel, image_i) in planes_i.iter().enumerate() {
            for dy in -radius..=radius {
                for dx in -radius..=radius {
                    let (sx, sy) = (ux + dx as f32, uy + dy as f32);
                    let value = image_i.sample(sx, sy);
                    let ix = 0.5 * (image_i.sample(sx + 1.0, sy) - image_i.sample(sx - 1.0, sy));
                    let iy = 0.5 * (image_i.sample(sx, sy + 1.0) - image_i.sample(sx, sy - 1.0));
                    gxx += ix * ix;
                    gxy += ix * iy;
                    gyy += iy * iy;
                    window.push((channel as u32, dx as f32, dy as f32, value, ix, iy));
                }
            }
        }
        let determinant = gxx * gyy - gxy * gxy;
        let min_eigenvalue = 0.5 * (gxx + gyy - ((gxx - gyy) * (gxx - gyy) + 4.0 * gxy * gxy).sqrt());
        if min_eigenvalue / window_pixels < config.min_eigenvalue || determinant <= 0.0 {
            if level == 0 {
                return lost(x, y, LossReason::Untextured);
            }
            guess_x *= 2.0;
            guess_y *= 2.0;
            continue;
        }
        let (mut vx, mut vy) = (0.0f32, 0.0f32);
        for _ in 0..config.max_iterations {
            let (mut bx, mut by) = (0.0f32, 0.0f32);
            for &(channel, dx, dy, value, ix, iy) in &window {
                let moved = planes_j[channel as usize].sample(ux + guess_x + vx + dx, uy + guess_y + vy + dy);
                let difference = value - moved;
                bx += difference * ix;
                by += difference * iy;
            }
            let step_x = (gyy * bx - gxy * by) / determinant;
            let step_y = (gxx * by - gxy * bx) / determinant;
            vx += step_x;
            vy += step_y;
            if !vx.is_finite() || !vy.is_finite() {
                return lost(x, y, LossReason::LeftImage);
            }
            if step_x.hypot(step_y) < config.epsilon {
                break;
            }
        }
        guess_x += vx;
        guess_y += vy;
        if level > 0 {
            guess_x *= 2.0;
            guess_y *= 2.0;
        }
        if level == 0 {
            let (new_x, new_y) = (x + guess_x, y + guess_y);
            if !inside(new_x, new_y) {
                return lost(x, y, LossReason::LeftImage);
            }
            let residual = window
                .iter()
                .map(|&(channel, dx, dy, value, _, _)| {
                    (value - planes_j[channel as usize].sample(new_x + dx, new_y + dy)).abs()
                })
                .sum::<f32>()
                / samples;
            if residual > config.max_residual {
                return lost(x, y, LossReason::ResidualTooLarge);
            }
            return TrackedPoint { x: new_x, y: new_y, status: TrackStatus::Tracked, residual };
        }
    }
    lost(x, y, LossReason::Untextured)
}

mod tests {
    use super::*;
    use image::{GrayImage, RgbImage};

    fn texture(width: u32, height: u32, shift: (f32, f32), seed: u32) -> RgbImage {
        RgbImage::from_fn(width, height, |x, y| {
            let (u, v) = (x as f32 - shift.0, y as f32 - shift.1);
            let wave = |a: f32, b: f32, c: f32| {
                (127.5 + 60.0 * (a * u + b * v + c).sin() + 50.0 * (b * u - a * v).cos()) as u8
            };
            let s = seed as f32;
            image::Rgb([wave(0.11, 0.07, s), wave(0.05, 0.13, 1.0 + s), wave(0.09, -0.06, 2.0 + s)])
        })
    }

    #[test]
    fn the_windowed_tracker_equals_the_sample_by_sample_one_to_the_bit() {
        let config = KltConfig::default();
        let small = KltConfig { window_radius: 3, levels: 2, ..KltConfig::default() };
        let (first, next) = (texture(300, 200, (0.0, 0.0), 1), texture(300, 200, (2.7, -1.9), 1));
        let grey = |i: &RgbImage| -> GrayImage { crate::gray::to_gray(i) };
        let pairs = [
            (Pyramid::new(&grey(&first), 3), Pyramid::new(&grey(&next), 3)),
            (Pyramid::colour(&first, 3), Pyramid::colour(&next, 3)),
        ];
        // Interior points, points near every edge and binade boundary, outside ones.
        let mut points = Vec::new();
        for i in 0..60 {
            for j in 0..40 {
                points.push((i as f32 * 5.13 - 3.0, j as f32 * 5.07 - 2.0));
            }
        }
        points.extend([(63.9, 64.2), (128.1, 127.7), (256.3, 100.0), (299.4, 199.6), (0.2, 0.3), (f32::NAN, 5.0)]);
        let mut tracked = 0;
        for (a, b) in &pairs {
            for config in [&config, &small] {
                for &(x, y) in &points {
                    let (fast, reference) =
                        (super::super::track_one(a, b, x, y, config), track_one_reference(a, b, x, y, config));
                    assert_eq!(fast.status, reference.status, "({x}, {y})");
                    assert_eq!(
                        (fast.x.to_bits(), fast.y.to_bits(), fast.residual.to_bits()),
                        (reference.x.to_bits(), reference.y.to_bits(), reference.residual.to_bits()),
                        "({x}, {y}): {fast:?} against {reference:?}"
                    );
                    tracked += usize::from(fast.is_tracked());
                }
            }
        }
        assert!(tracked > 4_000, "most points must be tracked for the check to mean something: {tracked}");
    }
}
