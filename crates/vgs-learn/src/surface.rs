//! Surface randomisation: the table under the parts, re-coloured in every training frame.
//!
//! **Why.** One demo shows one table. A patch around the pen's tip or a block's corner is mostly
//! table. The scorer therefore learns the table's colour as part of what a pen tip looks like.
//! On a `background` video (marble, blue fabric or tiles instead of wood) the true pair's
//! scores then fall among the others: Insertion p2p scored 0 % on all five background videos
//! with ≥ 97 % of the mass outside the top-10 (session 5). Colour augmentation of the whole
//! patch does not help, because it re-colours the parts too, and their colour is the cue that
//! does carry over ([`crate::augment`]).
//!
//! **What is the surface, without labels.** The colours that cover most of the demo's first
//! frame: k-means with [`SURFACE_CLUSTERS`] centres over a subsample of its pixels, and every
//! centre whose cluster holds at least [`SURFACE_SHARE`] (8 %) of them ([`SurfaceColours::fit`]). The table and
//! the wall dominate a tabletop scene; the parts, hand and target are small. A patch pixel is
//! surface when its colour lies within `surface_distance` (0.12) of a dominant centre (on the [0, 1] scale).
//! Measured on the rendered demos (seed 1), the mask covers the table, and also the hand's
//! skin where it is wood-coloured. The block, the pen, the cap and the tray are left alone.
//!
//! **The replacement.** Per frame (drawn from the frame's augmentation seed), with probability
//! `surface_probability` the surface pixels of all patches get one new texture. Two uniform random
//! colours are mixed by a pattern in *image* coordinates, so neighbouring patches agree. The
//! pattern is flat, stripes or a checker board, turned at a random angle, with a period of
//! 6–160 px. Each pixel keeps its own brightness relative to its centre's (`lum(v) /
//! lum(centre)`), so shadows and the light's fall-off stay. Inference never randomises.
//!
//! **Measured, and off by default** ([`crate::augment::AugmentConfig::surface`]; session 6,
//! Insertion, `--example sorting -- insertion 400` with `QUICK=1 SURF=1`, the other defaults;
//! top-1 Acc on background 11 / 12, random-target 21 / 22):
//!
//! | weights seed | p2p, surface off (the default) | p2p, surface on | l2l, off | l2l, on |
//! |---|---|---|---|---|
//! | 1 | 0 / 0, 98.0 / 78.7 % | 2.0 / **73.3**, 69.3 / 22.0 % | 82.7 / 0, 8.0 / 90.7 % | 0 / 0, 0 / 4.7 % |
//! | 2 | 0 / 0, 65.3 / 60.7 % | 0 / 0, 2.7 / 45.3 % | — | 4.0 / 16.0, 19.3 / 55.3 % |
//! | 3 | 0 / 0, 62.7 / 62.0 % | 0 / 7.3, 73.3 / 48.0 % | — | 53.3 / 23.3, 3.3 / 17.3 % |
//!
//! Over the three seeds p2p background rises from 0 to 13.8 %, but random-target falls from
//! 71.2 to 43.4 % (all four videos: 35.6 against 28.6 %). One seed's 73.3 % on marble does not
//! repeat. With labels (`--example supervised -- insertion`, `ROT=35`, seed 1) it is no
//! better either: background 11 / 12 42.7 / 30.7 % against 37.3 / 46.0 %. The
//! supervised check's errors are the hard cases of colour: on background 11 (blue fabric
//! under the blue cap) 93 of the 94 wrong top-1s have the pen tip and miss the cap; on
//! background 12 (white marble under the white pen) 80 of 81 have the cap and miss the tip.
//! Re-colouring the table does not teach the encoder the shape of a part whose colour matches
//! the table.

use image::RgbImage;
use rand::Rng;
use serde::{Deserialize, Serialize};
use vgs_geometry::Point2;
use vgs_vision::PatchConfig;

/// The least share of the first frame's pixels a colour cluster must hold to count as surface.
pub const SURFACE_SHARE: f32 = 0.08;
/// Number of k-means centres fitted to the first frame's colours.
pub const SURFACE_CLUSTERS: usize = 6;
/// Pixels of the first frame used for the fit: every `SAMPLE_STRIDE`-th.
const SAMPLE_STRIDE: usize = 7;
/// k-means (Lloyd) iterations.
const KMEANS_ITERATIONS: usize = 20;

/// The dominant colours of a demo's surfaces, on the [0, 1] RGB scale.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct SurfaceColours {
    /// Centres of the clusters holding at least `share` of the pixels.
    pub centres: Vec<[f32; 3]>,
}

/// A pixel on the [0, 1] scale the surface colours are fitted on (and matched on, by
/// [`crate::mask`]).
pub(crate) fn unit_rgb(pixel: [u8; 3]) -> [f32; 3] {
    pixel.map(|v| v as f32 / 255.0)
}

/// Rec. 601 luma of a [0, 1] colour.
fn luma(c: [f32; 3]) -> f32 {
    0.299 * c[0] + 0.587 * c[1] + 0.114 * c[2]
}

fn squared_distance(a: [f32; 3], b: [f32; 3]) -> f32 {
    (0..3).map(|i| (a[i] - b[i]) * (a[i] - b[i])).sum()
}

impl SurfaceColours {
    /// Fits the dominant colours of `image`: k-means over every 7th pixel, deterministic (the
    /// centres start at evenly spaced ranks of the samples sorted by luma), keeping the centres
    /// whose cluster holds at least `share` of the samples.
    pub fn fit(image: &RgbImage, share: f32) -> Self {
        let samples: Vec<[f32; 3]> = samples(image).collect();
        if samples.len() < SURFACE_CLUSTERS {
            return Self::default();
        }
        let mut by_luma = samples.clone();
        by_luma.sort_by(|a, b| luma(*a).total_cmp(&luma(*b)));
        let mut centres: Vec<[f32; 3]> =
            (0..SURFACE_CLUSTERS).map(|i| by_luma[(2 * i + 1) * by_luma.len() / (2 * SURFACE_CLUSTERS)]).collect();
        let mut members = vec![0usize; SURFACE_CLUSTERS];
        for _ in 0..KMEANS_ITERATIONS {
            let mut sums = [[0.0f64; 3]; SURFACE_CLUSTERS];
            members.iter_mut().for_each(|m| *m = 0);
            for s in &samples {
                let nearest = nearest_centre(&centres, *s).0;
                members[nearest] += 1;
                (0..3).for_each(|c| sums[nearest][c] += s[c] as f64);
            }
            for (j, centre) in centres.iter_mut().enumerate() {
                if members[j] > 0 {
                    *centre = std::array::from_fn(|c| (sums[j][c] / members[j] as f64) as f32);
                }
            }
        }
        let total = samples.len() as f32;
        let centres =
            centres.into_iter().zip(members).filter(|(_, m)| *m as f32 >= share * total).map(|(c, _)| c).collect();
        Self { centres }
    }

    /// The share of `image`'s pixels (every `SAMPLE_STRIDE`-th, as [`SurfaceColours::fit`]
    /// samples them) within `distance` of a dominant colour; 0 for an empty image or no
    /// colours.
    pub fn coverage(&self, image: &RgbImage, distance: f32) -> f32 {
        share_of_samples(image, |colour| self.matching(colour, distance).is_some())
    }

    /// The share of `image`'s pixels (sampled as [`SurfaceColours::coverage`] samples them)
    /// whose chromaticity `(r, g) / (r + g + b)` lies within `distance` of a dominant
    /// colour's: the colours' hue and saturation without their brightness, so the same
    /// table under a brighter or dimmer light stays covered. Pixels darker than
    /// `r + g + b < 0.15` (on the [0, 1] scale) have no reliable chromaticity and count as
    /// not covered. 0 for an empty image or no colours.
    pub fn chroma_coverage(&self, image: &RgbImage, distance: f32) -> f32 {
        let centres: Vec<[f32; 2]> = self.centres.iter().filter_map(|c| chromaticity(*c)).collect();
        let limit = distance * distance;
        share_of_samples(image, |colour| {
            chromaticity(colour)
                .is_some_and(|q| centres.iter().any(|c| (c[0] - q[0]).powi(2) + (c[1] - q[1]).powi(2) <= limit))
        })
    }

    /// The nearest dominant centre to `colour` within `distance`, if any.
    pub fn matching(&self, colour: [f32; 3], distance: f32) -> Option<[f32; 3]> {
        if self.centres.is_empty() {
            return None;
        }
        let (index, d2) = nearest_centre(&self.centres, colour);
        (d2 <= distance * distance).then(|| self.centres[index])
    }

    /// Whether `colour` lies within `distance` of a dominant colour or of a blend of two (the
    /// segment between two centres): where a textured table's colours meet (a tile's edge
    /// against its grout) the pixels are such blends.
    pub fn matching_blend(&self, colour: [f32; 3], distance: f32) -> bool {
        let limit = distance * distance;
        for (i, a) in self.centres.iter().enumerate() {
            if squared_distance(*a, colour) <= limit {
                return true;
            }
            for b in &self.centres[i + 1..] {
                let ab: [f32; 3] = std::array::from_fn(|c| b[c] - a[c]);
                let length = ab.iter().map(|v| v * v).sum::<f32>();
                if length <= f32::EPSILON {
                    continue;
                }
                let t = ((0..3).map(|c| (colour[c] - a[c]) * ab[c]).sum::<f32>() / length).clamp(0.0, 1.0);
                let nearest: [f32; 3] = std::array::from_fn(|c| a[c] + t * ab[c]);
                if squared_distance(nearest, colour) <= limit {
                    return true;
                }
            }
        }
        false
    }
}

/// The pixels of `image` the fit and the coverages look at: every `SAMPLE_STRIDE`-th, on the
/// [0, 1] scale.
fn samples(image: &RgbImage) -> impl Iterator<Item = [f32; 3]> + '_ {
    image.as_raw().chunks_exact(3).step_by(SAMPLE_STRIDE).map(|p| unit_rgb([p[0], p[1], p[2]]))
}

/// The share of `image`'s [`samples`] for which `covered` holds; 0 for an empty image.
fn share_of_samples(image: &RgbImage, mut covered: impl FnMut([f32; 3]) -> bool) -> f32 {
    let (mut near, mut total) = (0usize, 0usize);
    for colour in samples(image) {
        total += 1;
        near += usize::from(covered(colour));
    }
    if total == 0 {
        0.0
    } else {
        near as f32 / total as f32
    }
}

/// `(r, g) / (r + g + b)` of a [0, 1] colour; `None` below `r + g + b = 0.15`.
fn chromaticity(c: [f32; 3]) -> Option<[f32; 2]> {
    let sum = c[0] + c[1] + c[2];
    (sum >= 0.15).then(|| [c[0] / sum, c[1] / sum])
}

/// Index and squared distance of the centre nearest to `colour` (`centres` non-empty).
fn nearest_centre(centres: &[[f32; 3]], colour: [f32; 3]) -> (usize, f32) {
    let mut best = (0, f32::INFINITY);
    for (j, c) in centres.iter().enumerate() {
        let d = squared_distance(*c, colour);
        if d < best.1 {
            best = (j, d);
        }
    }
    best
}

/// One frame's replacement texture (see the module docs).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SurfaceTexture {
    colours: [[f32; 3]; 2],
    pattern: Pattern,
    /// Unit direction of the pattern and its period in pixels.
    direction: [f32; 2],
    period: f32,
    phase: f32,
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum Pattern {
    Flat,
    Stripes,
    Checker,
}

impl SurfaceTexture {
    /// A texture drawn from `rng`.
    pub fn draw(rng: &mut impl Rng) -> Self {
        let colour = |rng: &mut dyn rand::RngCore| -> [f32; 3] { std::array::from_fn(|_| rng.random::<f32>()) };
        let colours = [colour(rng), colour(rng)];
        let pattern = match rng.random_range(0..3) {
            0 => Pattern::Flat,
            1 => Pattern::Stripes,
            _ => Pattern::Checker,
        };
        let angle: f32 = rng.random_range(0.0..std::f32::consts::PI);
        // Log-uniform period between 6 and 160 px.
        let period = (6.0f32.ln() + rng.random::<f32>() * (160.0f32 / 6.0).ln()).exp();
        Self { colours, pattern, direction: [angle.cos(), angle.sin()], period, phase: rng.random() }
    }

    /// The texture's colour at image pixel `(x, y)`.
    pub fn at(&self, x: f32, y: f32) -> [f32; 3] {
        let along = (x * self.direction[0] + y * self.direction[1]) / self.period + self.phase;
        let across = (-x * self.direction[1] + y * self.direction[0]) / self.period;
        let weight = match self.pattern {
            Pattern::Flat => 0.0,
            Pattern::Stripes => 0.5 + 0.5 * (2.0 * std::f32::consts::PI * along).sin(),
            Pattern::Checker => ((along.floor() + across.floor()).rem_euclid(2.0) == 1.0) as u8 as f32,
        };
        std::array::from_fn(|c| self.colours[0][c] * (1.0 - weight) + self.colours[1][c] * weight)
    }
}

/// Replaces the surface pixels of one frame's patches (`[count][3][S][S]`, normalised with
/// `patch`, cropped around `points` as `vgs_vision::PatchExtractor` crops) with `texture`.
/// Pixels outside the image (all three channels exactly 0) are left alone. Returns the number
/// of pixels replaced.
pub fn randomise_surface(
    patches: &mut [f32],
    points: &[Point2<f64>],
    patch: &PatchConfig,
    colours: &SurfaceColours,
    distance: f32,
    texture: &SurfaceTexture,
) -> usize {
    let size = patch.size;
    let plane = size * size;
    let mut replaced = 0;
    for (one, point) in patches.chunks_exact_mut(3 * plane).zip(points) {
        // The patch's crop origin, as the extractor took it (an unusable point has no patch).
        let anchor = vgs_vision::Keypoint { x: point.x as f32, y: point.y as f32, score: 0.0 };
        let Some((left, top)) = vgs_vision::patches::patch_origin(&anchor, size) else { continue };
        let (left, top) = (left as f32, top as f32);
        for p in 0..plane {
            let normalised = [one[p], one[plane + p], one[2 * plane + p]];
            if normalised == [0.0; 3] {
                continue;
            }
            let raw: [f32; 3] = std::array::from_fn(|c| normalised[c] * patch.std[c] + patch.mean[c]);
            let Some(centre) = colours.matching(raw, distance) else { continue };
            let shade = luma(raw) / luma(centre).max(1e-3);
            let fill = texture.at(left + (p % size) as f32, top + (p / size) as f32);
            for c in 0..3 {
                let value = (fill[c] * shade).clamp(0.0, 1.0);
                one[c * plane + p] = (value - patch.mean[c]) / patch.std[c];
            }
            replaced += 1;
        }
    }
    replaced
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A frame three quarters wood-brown and one quarter a blue part: the fit keeps the brown
    /// and drops the blue (share 0.3); the randomisation re-colours brown pixels only.
    #[test]
    fn the_dominant_colour_is_surface_and_the_part_is_not() {
        let brown = [140u8, 95, 55];
        let blue = [30u8, 60, 200];
        let image = RgbImage::from_fn(64, 64, |x, _| image::Rgb(if x < 48 { brown } else { blue }));
        let colours = SurfaceColours::fit(&image, 0.3);
        assert_eq!(colours.centres.len(), 1, "{colours:?}");
        let c = colours.centres[0];
        assert!((c[0] - 140.0 / 255.0).abs() < 1e-3 && (c[2] - 55.0 / 255.0).abs() < 1e-3, "{c:?}");

        let patch = PatchConfig { size: 4, ..PatchConfig::default() };
        let anchors = [vgs_vision::Keypoint { x: 48.0, y: 10.0, score: 0.0 }];
        let mut data = vgs_vision::extract_patches(&image, &anchors, &patch).expect("valid config").data;
        let original = data.clone();
        let texture = SurfaceTexture {
            colours: [[0.9, 0.9, 0.1], [0.9, 0.9, 0.1]],
            pattern: Pattern::Flat,
            direction: [1.0, 0.0],
            period: 10.0,
            phase: 0.0,
        };
        let points = [Point2::new(48.0, 10.0)];
        let replaced = randomise_surface(&mut data, &points, &patch, &colours, 0.12, &texture);
        // Columns 46, 47 are brown, 48, 49 blue: half the 16 pixels.
        assert_eq!(replaced, 8);
        let plane = 16;
        for p in 0..plane {
            let changed = data[p] != original[p];
            assert_eq!(changed, p % 4 < 2, "pixel {p}");
        }
        // The replaced pixels hold the texture's yellow (shade 1: the pixel is its centre).
        let red = data[0] * patch.std[0] + patch.mean[0];
        assert!((red - 0.9).abs() < 1e-3, "{red}");
        // A patterned texture is read at the pixels the extractor cropped: the patch's
        // top-left pixel is image pixel (46, 8), `vgs_vision::patches::patch_origin`'s.
        let stripes = SurfaceTexture {
            colours: [[0.1, 0.2, 0.3], [0.8, 0.7, 0.6]],
            pattern: Pattern::Stripes,
            period: 3.0,
            ..texture
        };
        let mut striped = original.clone();
        randomise_surface(&mut striped, &points, &patch, &colours, 0.12, &stripes);
        for p in [0, 1, 4, 13] {
            let expect = stripes.at((46 + p % 4) as f32, (8 + p / 4) as f32);
            let got = striped[p] * patch.std[0] + patch.mean[0];
            assert!((got - expect[0]).abs() < 1e-4, "pixel {p}: {got} against {expect:?}");
        }
        // A point that is not finite has no patch to randomise.
        let mut untouched = original.clone();
        let nowhere = [Point2::new(f64::NAN, 10.0)];
        assert_eq!(randomise_surface(&mut untouched, &nowhere, &patch, &colours, 0.12, &texture), 0);
        assert_eq!(untouched, original);
    }

    /// Textures are seeded, vary between draws and agree in image coordinates.
    #[test]
    fn textures_are_seeded_and_patterned() {
        use rand::SeedableRng;
        let draw = |seed| SurfaceTexture::draw(&mut rand_chacha::ChaCha8Rng::seed_from_u64(seed));
        assert_eq!(draw(3), draw(3));
        assert_ne!(draw(3), draw(4));
        let stripes = SurfaceTexture {
            colours: [[0.0; 3], [1.0; 3]],
            pattern: Pattern::Stripes,
            direction: [1.0, 0.0],
            period: 20.0,
            phase: 0.0,
        };
        // Along x the stripes repeat every 20 px; across (y) they are constant.
        assert!((stripes.at(5.0, 0.0)[0] - 1.0).abs() < 1e-5);
        assert!((stripes.at(25.0, 7.0)[0] - 1.0).abs() < 1e-5);
        assert!(stripes.at(15.0, 0.0)[0].abs() < 1e-5);
    }
}
