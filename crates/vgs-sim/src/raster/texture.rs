//! Textures: linear-RGB `f32` images with a mip chain, sampled bilinearly with wrap-around.
//!
//! Procedural generators (value/Perlin noise, checker, stripes, label-like print, low-texture
//! matte) are pure functions of their parameters and a seed. Image files (PNG/JPEG) load
//! through the `image` crate. The renderer picks one mip level per triangle from its
//! texel-to-pixel ratio, which keeps minified textures from aliasing (stable keypoints).

use std::path::Path;

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use crate::SimError;

/// An RGB colour with components in `[0, 1]` (linear, no gamma).
pub type Rgb = [f32; 3];

/// One level of a texture.
#[derive(Debug, Clone)]
pub(crate) struct Level {
    width: usize,
    height: usize,
    /// Linear texels while the mip chain is built (emptied afterwards).
    texels: Vec<Rgb>,
    /// The texels as 8-bit RGBA in little-endian `u32`s, the form sampled.
    packed: Vec<u32>,
    /// `width − 1` and `height − 1`: sides are powers of two, so wrapping is a mask.
    mask: (u32, u32),
    /// `log2(width)`.
    shift: u32,
}

fn pack(texels: &[Rgb]) -> Vec<u32> {
    let byte = |x: f32| (x.clamp(0.0, 1.0) * 255.0 + 0.5) as u32;
    texels.iter().map(|t| byte(t[0]) | byte(t[1]) << 8 | byte(t[2]) << 16 | 0xFF00_0000).collect()
}

fn level(width: usize, height: usize, texels: Vec<Rgb>) -> Level {
    let packed = pack(&texels);
    Level { width, height, texels, packed, mask: (width as u32 - 1, height as u32 - 1), shift: width.trailing_zeros() }
}

/// Blends two RGBA texels, `f/256` of the way from `a` to `b` (`f ∈ [0, 256]`), two channels
/// per multiply.
#[inline(always)]
fn lerp_rgba(a: u32, b: u32, f: u32) -> u32 {
    let g = 256 - f;
    let rb = (((a & 0x00FF_00FF) * g + (b & 0x00FF_00FF) * f) >> 8) & 0x00FF_00FF;
    let ga = (((a >> 8) & 0x00FF_00FF) * g + ((b >> 8) & 0x00FF_00FF) * f) & 0xFF00_FF00;
    rb | ga
}

/// A texture with its mip chain (level 0 is the full resolution).
#[derive(Debug, Clone)]
pub struct Texture {
    levels: Vec<Level>,
}

impl Texture {
    /// A texture from level-0 texels (row-major); builds the mip chain by 2×2 box filtering.
    /// `None` unless both sides are powers of two (wrapping is then a bit mask, which keeps
    /// sampling cheap) and match `texels.len()`.
    pub fn from_texels(width: usize, height: usize, texels: Vec<Rgb>) -> Option<Self> {
        if !width.is_power_of_two()
            || !height.is_power_of_two()
            || texels.len() != width * height
            || width > 1 << 14
            || height > 1 << 14
        {
            return None;
        }
        let mut levels = vec![level(width, height, texels)];
        while let Some(last) = levels.last() {
            if last.width == 1 && last.height == 1 {
                break;
            }
            let (w, h) = ((last.width / 2).max(1), (last.height / 2).max(1));
            let mut texels = Vec::with_capacity(w * h);
            for y in 0..h {
                for x in 0..w {
                    let mut acc = [0.0f32; 3];
                    for (dx, dy) in [(0, 0), (1, 0), (0, 1), (1, 1)] {
                        let sx = (2 * x + dx).min(last.width - 1);
                        let sy = (2 * y + dy).min(last.height - 1);
                        let t = last.texels[sy * last.width + sx];
                        for c in 0..3 {
                            acc[c] += 0.25 * t[c];
                        }
                    }
                    texels.push(acc);
                }
            }
            levels.push(level(w, h, texels));
        }
        // The f32 texels only feed the next level's box filter; sampling reads `packed`.
        for level in &mut levels {
            level.texels = Vec::new();
        }
        Some(Self { levels })
    }

    /// A texture of one colour.
    pub fn solid(colour: Rgb) -> Self {
        Self { levels: vec![level(1, 1, vec![colour])] }
    }

    /// A texture from `f(x, y)` evaluated on a `size × size` grid of texel centres in `[0, 1)²`.
    pub fn from_fn(size: usize, f: impl Fn(f32, f32) -> Rgb) -> Self {
        let inv = 1.0 / size.max(1) as f32;
        let texels =
            (0..size * size).map(|i| f(((i % size) as f32 + 0.5) * inv, ((i / size) as f32 + 0.5) * inv)).collect();
        Self::from_texels(size.max(1), size.max(1), texels).unwrap_or_else(|| Self::solid([0.5; 3]))
    }

    /// Loads a PNG or JPEG file (sRGB bytes mapped to `[0, 1]` as they are).
    pub fn from_file(path: &Path) -> Result<Self, SimError> {
        let img = image::open(path).map_err(|e| SimError::Texture(format!("{}: {e}", path.display())))?.to_rgb8();
        let (w, h) = (img.width() as usize, img.height() as usize);
        let texels = img.pixels().map(|p| [p[0] as f32 / 255.0, p[1] as f32 / 255.0, p[2] as f32 / 255.0]).collect();
        Self::from_texels(w, h, texels).ok_or_else(|| SimError::Texture(format!("{}: empty image", path.display())))
    }

    /// Width and height of level 0, in texels.
    pub fn size(&self) -> (usize, usize) {
        (self.levels[0].width, self.levels[0].height)
    }

    /// Number of mip levels.
    pub fn level_count(&self) -> usize {
        self.levels.len()
    }

    /// Bilinear sample at texture coordinates `(u, v)` (wrapping, 1.0 = one texture width) on
    /// mip `level` (clamped to the chain).
    #[inline]
    pub fn sample(&self, u: f32, v: f32, level: usize) -> Rgb {
        self.level(level).sample(u, v)
    }

    /// Mip level `level` (clamped to the chain).
    #[inline]
    pub(crate) fn level(&self, level: usize) -> &Level {
        &self.levels[level.min(self.levels.len() - 1)]
    }
}

impl Level {
    /// Bilinear sample at `(u, v)`, wrapping (see [`Texture::sample`]).
    #[inline(always)]
    pub(crate) fn sample(&self, u: f32, v: f32) -> Rgb {
        // Fixed point with 8 fraction bits, shifted by half a texel to texel centres. Sides are
        // powers of two, so wrapping is a mask on the integer, also for negative coordinates
        // (truncation instead of floor there moves a sample by 1/256 texel).
        let fixed = |t: f32, n: usize| ((t * (n * 256) as f32) as i32).wrapping_sub(128) as u32;
        let (fu, fv) = (fixed(u, self.width), fixed(v, self.height));
        let (x0, y0) = ((fu >> 8) & self.mask.0, (fv >> 8) & self.mask.1);
        let (x1, y1) = ((x0 + 1) & self.mask.0, (y0 + 1) & self.mask.1);
        let (fx, fy) = (fu & 0xFF, fv & 0xFF);
        let row0 = (y0 << self.shift) as usize;
        let row1 = (y1 << self.shift) as usize;
        let top = lerp_rgba(self.packed[row0 + x0 as usize], self.packed[row0 + x1 as usize], fx);
        let bottom = lerp_rgba(self.packed[row1 + x0 as usize], self.packed[row1 + x1 as usize], fx);
        let c = lerp_rgba(top, bottom, fy);
        const SCALE: f32 = 1.0 / 255.0;
        [(c & 0xFF) as f32 * SCALE, ((c >> 8) & 0xFF) as f32 * SCALE, ((c >> 16) & 0xFF) as f32 * SCALE]
    }
}

/// Seeded 2-D gradient (Perlin) noise on a periodic lattice of `period` cells, values ≈ `[-1, 1]`.
#[derive(Debug, Clone)]
pub struct PerlinNoise {
    gradients: Vec<[f32; 2]>,
    period: usize,
}

impl PerlinNoise {
    /// Noise with `period` lattice cells per unit square (at least 1), from `seed`.
    pub fn new(period: usize, seed: u64) -> Self {
        let period = period.max(1);
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let gradients = (0..period * period)
            .map(|_| {
                let a: f32 = rng.random_range(0.0..std::f32::consts::TAU);
                [a.cos(), a.sin()]
            })
            .collect();
        Self { gradients, period }
    }

    /// Noise at `(x, y)` in the unit square (periodic).
    pub fn at(&self, x: f32, y: f32) -> f32 {
        let p = self.period as f32;
        let (x, y) = (x * p, y * p);
        let (x0, y0) = (x.floor(), y.floor());
        let (fx, fy) = (x - x0, y - y0);
        let fade = |t: f32| t * t * t * (t * (t * 6.0 - 15.0) + 10.0);
        let n = self.period as i64;
        let grad = |ix: i64, iy: i64, dx: f32, dy: f32| {
            let g = self.gradients[(iy.rem_euclid(n) * n + ix.rem_euclid(n)) as usize];
            g[0] * dx + g[1] * dy
        };
        let (ix, iy) = (x0 as i64, y0 as i64);
        let n00 = grad(ix, iy, fx, fy);
        let n10 = grad(ix + 1, iy, fx - 1.0, fy);
        let n01 = grad(ix, iy + 1, fx, fy - 1.0);
        let n11 = grad(ix + 1, iy + 1, fx - 1.0, fy - 1.0);
        let (u, v) = (fade(fx), fade(fy));
        let top = n00 + (n10 - n00) * u;
        let bottom = n01 + (n11 - n01) * u;
        (top + (bottom - top) * v) * std::f32::consts::SQRT_2
    }

    /// Fractal sum of `octaves` octaves (each twice the frequency, half the amplitude), ≈ `[-1, 1]`.
    pub fn fbm(&self, x: f32, y: f32, octaves: u32) -> f32 {
        let (mut sum, mut amp, mut freq, mut norm) = (0.0, 1.0, 1.0, 0.0);
        for _ in 0..octaves.max(1) {
            sum += amp * self.at(x * freq, y * freq);
            norm += amp;
            amp *= 0.5;
            freq *= 2.0;
        }
        sum / norm
    }
}

fn mix(a: Rgb, b: Rgb, t: f32) -> Rgb {
    let t = t.clamp(0.0, 1.0);
    [a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t, a[2] + (b[2] - a[2]) * t]
}

/// Fractal Perlin noise blended between two colours (`period` cells, 4 octaves).
pub fn noise_texture(size: usize, period: usize, a: Rgb, b: Rgb, seed: u64) -> Texture {
    let noise = PerlinNoise::new(period, seed);
    Texture::from_fn(size, |x, y| mix(a, b, 0.5 + 0.6 * noise.fbm(x, y, 4)))
}

/// A checkerboard of `cells × cells` squares.
pub fn checker_texture(size: usize, cells: usize, a: Rgb, b: Rgb) -> Texture {
    let cells = cells.max(1) as f32;
    Texture::from_fn(size, |x, y| if ((x * cells) as i64 + (y * cells) as i64) % 2 == 0 { a } else { b })
}

/// Stripes along `x` (`count` periods across the texture), their edges warped by noise
/// (a wood-grain look when `warp > 0`).
pub fn stripe_texture(size: usize, count: usize, a: Rgb, b: Rgb, warp: f32, seed: u64) -> Texture {
    let noise = PerlinNoise::new(4, seed);
    let count = count.max(1) as f32;
    Texture::from_fn(size, |x, y| {
        let phase = (x + warp * noise.fbm(x, y, 3)) * count * std::f32::consts::TAU;
        mix(a, b, 0.5 + 0.5 * phase.sin())
    })
}

/// A label-like print: a paper colour with a coloured band, blocks of "text" lines, a disc
/// logo and a bar code, laid out from `seed`. Richly textured, for the Sorting block.
pub fn label_texture(size: usize, paper: Rgb, ink: Rgb, accent: Rgb, seed: u64) -> Texture {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let band = (rng.random_range(0.05..0.2f32), rng.random_range(0.25..0.35f32));
    let logo = (rng.random_range(0.6..0.8f32), rng.random_range(0.6..0.8f32), rng.random_range(0.08..0.14f32));
    let words: Vec<(f32, f32, f32)> = (0..28)
        .map(|i| {
            let line = 0.42 + 0.045 * (i / 4) as f32;
            let start = 0.06 + 0.11 * (i % 4) as f32 + rng.random_range(0.0..0.02f32);
            (line, start, start + rng.random_range(0.04..0.09f32))
        })
        .collect();
    let bars: Vec<f32> = (0..24).map(|_| rng.random_range(0.002..0.012f32)).collect();
    let grain = PerlinNoise::new(16, seed ^ 0x9e37);
    Texture::from_fn(size, |x, y| {
        let mut c = paper;
        if y > band.0 && y < band.1 {
            c = accent;
        }
        for &(line, a, b) in &words {
            if y > line && y < line + 0.02 && x > a && x < b && x < 0.5 {
                c = ink;
            }
        }
        let (dx, dy) = (x - logo.0, y - logo.1);
        let r = (dx * dx + dy * dy).sqrt();
        if r < logo.2 && (r > 0.6 * logo.2 || dx > 0.0) {
            c = accent;
        }
        if y > 0.88 && y < 0.97 && x > 0.55 && x < 0.95 {
            let mut pos = 0.55;
            for (i, w) in bars.iter().enumerate() {
                if x >= pos && x < pos + w && i % 2 == 0 {
                    c = ink;
                }
                pos += w * 1.4;
            }
        }
        mix(c, [0.0; 3], 0.06 * (grain.at(x, y) + 1.0))
    })
}

/// A low-texture matte surface: one colour with a faint, low-frequency variation.
pub fn matte_texture(size: usize, colour: Rgb, seed: u64) -> Texture {
    let noise = PerlinNoise::new(2, seed);
    Texture::from_fn(size, |x, y| {
        let k = 1.0 + 0.03 * noise.at(x, y);
        [colour[0] * k, colour[1] * k, colour[2] * k]
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mip_chain_ends_at_one_texel_and_keeps_the_mean() {
        let t = checker_texture(64, 8, [0.0; 3], [1.0; 3]);
        assert_eq!(t.level_count(), 7);
        let top = t.sample(0.5, 0.5, 6);
        assert!((top[0] - 0.5).abs() < 1.0 / 255.0);
    }

    #[test]
    fn sampling_wraps_and_interpolates() {
        let t = Texture::from_texels(2, 1, vec![[0.0; 3], [1.0; 3]]).unwrap();
        // Centre of texel 0 and texel 1, then halfway between (wrapping across the seam too).
        assert!((t.sample(0.25, 0.5, 0)[0] - 0.0).abs() < 1e-6);
        assert!((t.sample(0.75, 0.5, 0)[0] - 1.0).abs() < 1e-6);
        assert!((t.sample(0.5, 0.5, 0)[0] - 0.5).abs() < 2.0 / 255.0);
        assert!((t.sample(1.0, 0.5, 0)[0] - 0.5).abs() < 2.0 / 255.0);
        assert!((t.sample(1.25, 0.5, 0)[0] - 0.0).abs() < 1e-6);
    }

    #[test]
    fn procedural_textures_are_seeded() {
        let a = noise_texture(32, 4, [0.0; 3], [1.0; 3], 1);
        let b = noise_texture(32, 4, [0.0; 3], [1.0; 3], 1);
        let c = noise_texture(32, 4, [0.0; 3], [1.0; 3], 2);
        assert_eq!(a.sample(0.3, 0.3, 0), b.sample(0.3, 0.3, 0));
        assert_ne!(a.sample(0.3, 0.3, 0), c.sample(0.3, 0.3, 0));
    }

    #[test]
    fn matte_is_low_texture_and_label_is_not() {
        let spread = |t: &Texture| {
            let v: Vec<f32> =
                (0..1024).map(|i| t.sample((i % 32) as f32 / 32.0, (i / 32) as f32 / 32.0, 0)[0]).collect();
            let m = v.iter().sum::<f32>() / v.len() as f32;
            (v.iter().map(|x| (x - m) * (x - m)).sum::<f32>() / v.len() as f32).sqrt()
        };
        let matte = matte_texture(128, [0.5; 3], 3);
        let label = label_texture(128, [0.9; 3], [0.1; 3], [0.8, 0.2, 0.1], 3);
        assert!(spread(&matte) < 0.03);
        assert!(spread(&label) > 0.1);
    }

    #[test]
    fn bad_texel_counts_are_refused() {
        assert!(Texture::from_texels(0, 4, vec![]).is_none());
        assert!(Texture::from_texels(2, 2, vec![[0.0; 3]; 3]).is_none());
        assert!(Texture::from_texels(3, 2, vec![[0.0; 3]; 6]).is_none());
        assert!(Texture::from_file(Path::new("/nonexistent/x.png")).is_err());
    }
}
