//! Synthetic images and scratch directories shared by the tests and benches.
#![allow(dead_code)]

use image::{Rgb, RgbImage};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::path::PathBuf;

/// A fresh, empty directory under cargo's per-target temporary directory.
pub fn scratch_dir(name: &str) -> PathBuf {
    let base = option_env!("CARGO_TARGET_TMPDIR").map(PathBuf::from).unwrap_or_else(std::env::temp_dir);
    let dir = base.join(format!("vgs-vision-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// A smooth colour texture `f(x, y)` evaluated at continuous coordinates (sub-pixel shifts are
/// exact): sums of sinusoids with wavelengths of 9–40 px.
pub struct SmoothTexture {
    waves: Vec<([f32; 3], f32, f32, f32)>,
}

impl SmoothTexture {
    pub fn new(seed: u64) -> Self {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let waves = (0..8)
            .map(|_| {
                let amplitude =
                    [rng.random_range(0.03..0.09), rng.random_range(0.03..0.09), rng.random_range(0.03..0.09)];
                let wavelength: f32 = rng.random_range(9.0..40.0);
                let angle: f32 = rng.random_range(0.0..std::f32::consts::PI);
                let omega = 2.0 * std::f32::consts::PI / wavelength;
                let phase = rng.random_range(0.0..std::f32::consts::TAU);
                (amplitude, omega * angle.cos(), omega * angle.sin(), phase)
            })
            .collect();
        SmoothTexture { waves }
    }

    /// The colour at continuous `(x, y)`, each channel in [0, 255].
    pub fn at(&self, x: f32, y: f32) -> [f32; 3] {
        let mut value = [0.5f32; 3];
        for (amplitude, wx, wy, phase) in &self.waves {
            let s = (wx * x + wy * y + phase).sin();
            for c in 0..3 {
                value[c] += amplitude[c] * s;
            }
        }
        value.map(|v| (v * 255.0).clamp(0.0, 255.0))
    }

    /// The image whose pixel `(i, j)` shows `f(i + 0.5 − dx, j + 0.5 − dy)`: the texture moved by
    /// `(dx, dy)`.
    pub fn render(&self, width: u32, height: u32, (dx, dy): (f32, f32)) -> RgbImage {
        RgbImage::from_fn(width, height, |i, j| {
            let v = self.at(i as f32 + 0.5 - dx, j as f32 + 0.5 - dy);
            Rgb(v.map(|c| c.round() as u8))
        })
    }
}

/// A cluttered 640×480-style frame: smooth background, many random rectangles and discs of
/// random colours, mild noise — plenty of corners, like a textured table scene.
pub fn cluttered_frame(width: u32, height: u32, seed: u64) -> RgbImage {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let background = SmoothTexture::new(seed ^ 0xBAC6);
    let mut image = background.render(width, height, (0.0, 0.0));
    for _ in 0..120 {
        let colour = Rgb([rng.random::<u8>(), rng.random::<u8>(), rng.random::<u8>()]);
        let (cx, cy) = (rng.random_range(0.0..width as f32), rng.random_range(0.0..height as f32));
        let (half_w, half_h) = (rng.random_range(4.0..40.0f32), rng.random_range(4.0..40.0f32));
        let angle: f32 = rng.random_range(0.0..std::f32::consts::PI);
        let disc = rng.random_bool(0.3);
        let (sin, cos) = angle.sin_cos();
        let reach = half_w.max(half_h) * 1.5;
        let x0 = (cx - reach).max(0.0) as u32;
        let x1 = ((cx + reach) as u32).min(width - 1);
        let y0 = (cy - reach).max(0.0) as u32;
        let y1 = ((cy + reach) as u32).min(height - 1);
        for y in y0..=y1 {
            for x in x0..=x1 {
                let (px, py) = (x as f32 + 0.5 - cx, y as f32 + 0.5 - cy);
                let (u, v) = (cos * px + sin * py, -sin * px + cos * py);
                let inside = if disc { u.hypot(v) < half_w } else { u.abs() < half_w && v.abs() < half_h };
                if inside {
                    image.put_pixel(x, y, colour);
                }
            }
        }
    }
    for pixel in image.pixels_mut() {
        for channel in pixel.0.iter_mut() {
            let noise = rng.random_range(-6i16..=6);
            *channel = (*channel as i16 + noise).clamp(0, 255) as u8;
        }
    }
    image
}

/// Renders a filled convex polygon (anti-aliased by `samples`² supersampling) in `colour` over
/// `image`.
pub fn fill_polygon_antialiased(image: &mut RgbImage, polygon: &[(f32, f32)], colour: [u8; 3], samples: u32) {
    let inside = |x: f32, y: f32| {
        let n = polygon.len();
        let mut sign = 0.0f32;
        for i in 0..n {
            let (ax, ay) = polygon[i];
            let (bx, by) = polygon[(i + 1) % n];
            let cross = (bx - ax) * (y - ay) - (by - ay) * (x - ax);
            if cross != 0.0 {
                if sign == 0.0 {
                    sign = cross.signum();
                } else if cross.signum() != sign {
                    return false;
                }
            }
        }
        true
    };
    let (width, height) = image.dimensions();
    for y in 0..height {
        for x in 0..width {
            let mut covered = 0;
            for sy in 0..samples {
                for sx in 0..samples {
                    let px = x as f32 + (sx as f32 + 0.5) / samples as f32;
                    let py = y as f32 + (sy as f32 + 0.5) / samples as f32;
                    covered += inside(px, py) as u32;
                }
            }
            if covered == 0 {
                continue;
            }
            let t = covered as f32 / (samples * samples) as f32;
            let pixel = image.get_pixel_mut(x, y);
            for (channel, &target) in pixel.0.iter_mut().zip(&colour) {
                let mixed = *channel as f32 * (1.0 - t) + target as f32 * t;
                *channel = mixed.round() as u8;
            }
        }
    }
}

/// Corners of a rectangle of `length` × `width` centred at `centre`, long axis at `angle`.
pub fn rotated_rectangle(centre: (f32, f32), length: f32, width: f32, angle: f32) -> Vec<(f32, f32)> {
    let (sin, cos) = angle.sin_cos();
    let (hl, hw) = (0.5 * length, 0.5 * width);
    [(-hl, -hw), (hl, -hw), (hl, hw), (-hl, hw)]
        .iter()
        .map(|&(u, v)| (centre.0 + cos * u - sin * v, centre.1 + sin * u + cos * v))
        .collect()
}

/// Peak signal-to-noise ratio of two equal-size RGB images, in dB.
pub fn psnr(a: &RgbImage, b: &RgbImage) -> f64 {
    assert_eq!(a.dimensions(), b.dimensions());
    let mse = a.as_raw().iter().zip(b.as_raw()).map(|(&x, &y)| (x as f64 - y as f64).powi(2)).sum::<f64>()
        / a.as_raw().len() as f64;
    if mse == 0.0 {
        return f64::INFINITY;
    }
    10.0 * (255.0f64 * 255.0 / mse).log10()
}
