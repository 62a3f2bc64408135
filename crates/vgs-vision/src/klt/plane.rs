//! One channel of one pyramid level as floats, and the three ways the tracker reads it: a
//! bilinear sample at a point ([`Plane::sample`]), a whole window of samples at one sub-pixel
//! offset ([`Plane::window`]), and the half-resolution level below ([`Plane::half`]).
//!
//! Written for speed, and every fast path gives the per-sample formula's values **to the
//! bit** (tests below), so tracks, and the networks trained on them, do not change:
//! - a window's samples share one fractional offset: where `x + d` is exact for each integer
//!   offset `d` of the window ([`exact_offsets`]: nearly always), the bilinear weights
//!   are the same for every pixel and the window is read row by row without a floor or a
//!   bounds check per sample (profiled in session 16: `Plane::sample` was 22 % of a
//!   `vgs learn` run's samples when it trained only 60 iterations);
//! - halving reads the interior without clamping (session 16: 4 ms of a 640×480 grey
//!   pyramid's build, most of it the clamp of every filter tap).

use image::GrayImage;

/// A float grey image, row-major.
#[derive(Debug, Clone)]
pub(super) struct Plane {
    pub(super) width: usize,
    pub(super) height: usize,
    pub(super) values: Vec<f32>,
}

/// `⌊v⌋` as an integer without a libm call (`NaN` → 0, as `v.floor() as i64` gives).
#[inline]
pub(super) fn floor_i64(v: f32) -> i64 {
    let t = v as i64;
    if (t as f32) > v {
        t - 1
    } else {
        t
    }
}

/// Whether every `f32` sum `c + d`, `d` an integer in `[-radius, radius]`, and `c + d − 0.5`
/// is exact. They all lie in `[0, hi]`, `hi = c + radius`; they are multiples of the spacing
/// `s` of floats in `hi`'s binade when `c` is one and `s ≤ 0.5`, and every multiple of `s`
/// below `hi`'s binade's top is a float.
#[inline]
pub(super) fn exact_offsets(c: f32, radius: i64) -> bool {
    let c = f64::from(c);
    let (lo, hi) = (c - radius as f64 - 0.5, c + radius as f64);
    if !(lo >= 0.0 && (1.0..4_194_304.0).contains(&hi)) {
        return false;
    }
    let spacing = (hi.log2().floor() - 23.0).exp2();
    spacing <= 0.5 && (c / spacing).fract() == 0.0
}

impl Plane {
    pub(super) fn from_gray(gray: &GrayImage) -> Self {
        Plane {
            width: gray.width() as usize,
            height: gray.height() as usize,
            values: gray.as_raw().iter().map(|&v| v as f32 / 255.0).collect(),
        }
    }

    #[inline]
    fn at(&self, x: i64, y: i64) -> f32 {
        let x = x.clamp(0, self.width as i64 - 1) as usize;
        let y = y.clamp(0, self.height as i64 - 1) as usize;
        self.values[y * self.width + x]
    }

    /// Bilinear sample at continuous coordinates (pixel centres at `i + 0.5`).
    ///
    /// The floor is a truncation corrected for negatives (exact for every finite value), and a
    /// sample whose 2 × 2 neighbourhood lies inside the plane reads it without clamping. Same
    /// values as the clamped formula everywhere.
    #[inline]
    pub(super) fn sample(&self, x: f32, y: f32) -> f32 {
        let (fx, fy) = (x - 0.5, y - 0.5);
        let (x0, y0) = (floor_i64(fx), floor_i64(fy));
        let (ax, ay) = (fx - x0 as f32, fy - y0 as f32);
        let inside = x0 >= 0 && y0 >= 0 && x0 + 1 < self.width as i64 && y0 + 1 < self.height as i64;
        let (v00, v10, v01, v11) = if inside {
            let i = y0 as usize * self.width + x0 as usize;
            let row = &self.values[i..i + self.width + 2];
            (row[0], row[1], row[self.width], row[self.width + 1])
        } else {
            (self.at(x0, y0), self.at(x0 + 1, y0), self.at(x0, y0 + 1), self.at(x0 + 1, y0 + 1))
        };
        let top = v00 * (1.0 - ax) + v10 * ax;
        let bottom = v01 * (1.0 - ax) + v11 * ax;
        top * (1.0 - ay) + bottom * ay
    }

    /// Appends to `out` `sample(cx + dx, cy + dy)` for `dy`, then `dx`, in `-radius..=radius`
    /// (row-major, `(2·radius + 1)²` values; the coordinates as `f32` sums, as a caller writing
    /// the loop would compute them). The same values as those calls to the bit.
    pub(super) fn window(&self, cx: f32, cy: f32, radius: i64, out: &mut Vec<f32>) {
        let side = (2 * radius + 1) as usize;
        let fast = exact_offsets(cx, radius) && exact_offsets(cy, radius);
        // With exact sums the floor of every column is the centre's plus the offset, and the
        // fractional part (hence every weight) is the centre's.
        let (fx, fy) = (cx - 0.5, cy - 0.5);
        let (x0, y0) = (floor_i64(fx) - radius, floor_i64(fy) - radius);
        let span = side as i64;
        let inside = x0 >= 0 && y0 >= 0 && x0 + span < self.width as i64 && y0 + span < self.height as i64;
        if !(fast && inside) {
            for dy in -radius..=radius {
                for dx in -radius..=radius {
                    out.push(self.sample(cx + dx as f32, cy + dy as f32));
                }
            }
            return;
        }
        let (ax, ay) = (fx - floor_i64(fx) as f32, fy - floor_i64(fy) as f32);
        let (bx, by) = (1.0 - ax, 1.0 - ay);
        let width = self.width;
        for row in 0..side {
            let start = (y0 as usize + row) * width + x0 as usize;
            let upper = &self.values[start..start + side + 1];
            let lower = &self.values[start + width..start + width + side + 1];
            for i in 0..side {
                let top = upper[i] * bx + upper[i + 1] * ax;
                let bottom = lower[i] * bx + lower[i + 1] * ax;
                out.push(top * by + bottom * ay);
            }
        }
    }

    /// Half resolution with the `[1 3 3 1] / 8` filter in both directions (edges repeated).
    pub(super) fn half(&self) -> Plane {
        let (width, height) = ((self.width / 2).max(1), (self.height / 2).max(1));
        const TAPS: [f32; 4] = [0.125, 0.375, 0.375, 0.125];
        // The taps summed left to right, as `Iterator::sum` does (its −0.0 start changes no
        // sum: −0 + a is a for every a).
        let filter = |v: [f32; 4]| ((TAPS[0] * v[0] + TAPS[1] * v[1]) + TAPS[2] * v[2]) + TAPS[3] * v[3];
        // Output `x` reads input `2x − 1 … 2x + 2`: inside for `1 ≤ x` and `2x + 2 < size`.
        let interior = |out: usize, size: usize| 1..out.min(size.saturating_sub(1) / 2).max(1);
        let mut rows = vec![0.0f32; width * self.height];
        let columns = interior(width, self.width);
        for y in 0..self.height {
            let source = &self.values[y * self.width..(y + 1) * self.width];
            let target = &mut rows[y * width..(y + 1) * width];
            for (x, value) in target.iter_mut().enumerate() {
                let base = 2 * x as i64 - 1;
                *value = if columns.contains(&x) {
                    let b = base as usize;
                    filter([source[b], source[b + 1], source[b + 2], source[b + 3]])
                } else {
                    filter([0, 1, 2, 3].map(|k| self.at(base + k, y as i64)))
                };
            }
        }
        let rows = Plane { width, height: self.height, values: rows };
        let mut values = vec![0.0f32; width * height];
        let lines = interior(height, self.height);
        for y in 0..height {
            let base = 2 * y as i64 - 1;
            let target = &mut values[y * width..(y + 1) * width];
            if lines.contains(&y) {
                let b = base as usize;
                let taps: [&[f32]; 4] = [0, 1, 2, 3].map(|k| &rows.values[(b + k) * width..(b + k + 1) * width]);
                for (x, value) in target.iter_mut().enumerate() {
                    *value = filter([taps[0][x], taps[1][x], taps[2][x], taps[3][x]]);
                }
            } else {
                for (x, value) in target.iter_mut().enumerate() {
                    *value = filter([0, 1, 2, 3].map(|k| rows.at(x as i64, base + k)));
                }
            }
        }
        Plane { width, height, values }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The clamped formula the fast sampler replaces.
    fn reference(plane: &Plane, x: f32, y: f32) -> f32 {
        let (fx, fy) = (x - 0.5, y - 0.5);
        let (x0, y0) = (fx.floor(), fy.floor());
        let (ax, ay) = (fx - x0, fy - y0);
        let (x0, y0) = (x0 as i64, y0 as i64);
        let top = plane.at(x0, y0) * (1.0 - ax) + plane.at(x0 + 1, y0) * ax;
        let bottom = plane.at(x0, y0 + 1) * (1.0 - ax) + plane.at(x0 + 1, y0 + 1) * ax;
        top * (1.0 - ay) + bottom * ay
    }

    /// The filter as first written: every tap clamped, summed by `Iterator::sum`.
    fn reference_half(plane: &Plane) -> Plane {
        let (width, height) = ((plane.width / 2).max(1), (plane.height / 2).max(1));
        const TAPS: [f32; 4] = [0.125, 0.375, 0.375, 0.125];
        let mut rows = vec![0.0f32; width * plane.height];
        for y in 0..plane.height {
            for x in 0..width {
                let base = 2 * x as i64 - 1;
                rows[y * width + x] = (0..4).map(|k| TAPS[k] * plane.at(base + k as i64, y as i64)).sum();
            }
        }
        let rows = Plane { width, height: plane.height, values: rows };
        let mut values = vec![0.0f32; width * height];
        for y in 0..height {
            let base = 2 * y as i64 - 1;
            for x in 0..width {
                values[y * width + x] = (0..4).map(|k| TAPS[k] * rows.at(x as i64, base + k as i64)).sum();
            }
        }
        Plane { width, height, values }
    }

    fn textured(width: u32, height: u32) -> Plane {
        Plane::from_gray(&GrayImage::from_fn(width, height, |x, y| {
            image::Luma([((x * 37 + y * 91 + x * y * 13) % 256) as u8])
        }))
    }

    #[test]
    fn the_fast_sampler_equals_the_clamped_formula() {
        let plane = textured(7, 5);
        for i in -40..=100 {
            for j in -30..=70 {
                let (x, y) = (i as f32 * 0.093 - 0.7, j as f32 * 0.087 - 0.9);
                assert_eq!(plane.sample(x, y), reference(&plane, x, y), "at ({x}, {y})");
            }
        }
        for v in [-2.5f32, -1.0, -0.2, 0.0, 0.3, 1.0, 7.9, f32::NAN] {
            assert_eq!(floor_i64(v), v.floor() as i64, "{v}");
        }
    }

    #[test]
    fn a_window_equals_its_samples_to_the_bit() {
        let plane = textured(300, 140);
        let mut out = Vec::new();
        let mut fast_paths = 0;
        // Centres across binade boundaries (64, 128, 256), the edges and outside.
        for i in 0..=700 {
            for j in [-3.0f32, 0.2, 7.77, 63.3, 64.01, 100.123_45, 127.9, 136.5, 150.0] {
                let (cx, cy) = (i as f32 * 0.4371 - 5.0, j + i as f32 * 1e-3);
                for radius in [1i64, 3, 7, 8] {
                    out.clear();
                    plane.window(cx, cy, radius, &mut out);
                    let mut k = 0;
                    for dy in -radius..=radius {
                        for dx in -radius..=radius {
                            let expected = plane.sample(cx + dx as f32, cy + dy as f32);
                            assert_eq!(out[k].to_bits(), expected.to_bits(), "({cx}, {cy}) r {radius} ({dx}, {dy})");
                            k += 1;
                        }
                    }
                    fast_paths += usize::from(exact_offsets(cx, radius) && exact_offsets(cy, radius));
                }
            }
        }
        assert!(fast_paths > 5_000, "the fast path must be exercised: {fast_paths}");
    }

    #[test]
    fn halving_equals_the_clamped_filter_to_the_bit() {
        for (width, height) in [(1, 1), (2, 1), (3, 3), (4, 5), (7, 9), (64, 48), (65, 47), (640, 480)] {
            let plane = textured(width, height);
            let (fast, reference) = (plane.half(), reference_half(&plane));
            assert_eq!((fast.width, fast.height), (reference.width, reference.height));
            let bits = |p: &Plane| p.values.iter().map(|v| v.to_bits()).collect::<Vec<_>>();
            assert_eq!(bits(&fast), bits(&reference), "{width}×{height}");
        }
    }
}
