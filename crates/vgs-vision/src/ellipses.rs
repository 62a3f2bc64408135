//! Ellipses for the point-to-conic kernel: edge contours fitted by RANSAC, kept when edges
//! cover enough of their perimeter.
//!
//! A conic role (the rim of a round marker, a cup's lip) is five points on one ellipse.
//! Five keypoints rarely lie on the same rim (Rim's p2c held no correct candidate on any
//! diagnosed frame at the learner's keypoint counts, session 4), so the p2c kernel can take
//! its conic from detected ellipses instead (vgs-learn's `source = "keypoints+ellipses"`).
//!
//! Steps on the luma image:
//! 1. Sobel gradient; edge pixels are local maxima of the magnitude along the gradient
//!    (four directions), at least [`EllipseConfig::min_gradient`] grey levels per pixel;
//! 2. 8-connected contours of edge pixels, each at least [`EllipseConfig::min_points`] long
//!    and with a bounding box that an allowed ellipse arc could fill;
//! 3. per contour, RANSAC: five random pixels of the contour, their conic
//!    ([`vgs_geometry::Conic::fit_five_points_fast`]), its inliers (Sampson distance within
//!    [`EllipseConfig::inlier_px`]); with [`EllipseConfig::max_iterations`] above
//!    [`EllipseConfig::iterations`], sampling goes on while the best ellipse's inlier share
//!    (if at least a quarter) says a clean sample may still be missing; the best real ellipse
//!    within the size bounds is refitted to its inliers
//!    ([`vgs_geometry::Conic::fit_least_squares`]) and, with
//!    [`EllipseConfig::refit_over_edges`] and if edges cover at least `min_coverage − 0.2` of
//!    it, to the edge pixels of *all* contours within 2 px and then 1.5 px of it (the arcs of
//!    a rim that a resting stylus cuts apart pin it together); then the same on what is left
//!    of the contour, up to [`EllipseConfig::per_contour`] ellipses;
//! 4. an ellipse is kept when, of its samples (about one per pixel of perimeter, evenly
//!    spaced in the ellipse's parameter, so denser at the ends of the major axis), at least
//!    [`EllipseConfig::min_coverage`] have an edge pixel (of any contour: the stylus crossing
//!    a rim breaks it) in the 3 × 3 pixels around them;
//! 5. duplicates (centres and semi-axes within 2 px: a contour fitted twice, two arcs of one
//!    rim) keep the longer covered arc; the [`EllipseConfig::max_ellipses`] with the longest
//!    covered arc (coverage × perimeter) first, so a rim outranks the small closed blobs of a
//!    print.
//!
//! The two occlusion steps are off by default ([`EllipseConfig::occlusion_robust`] turns both
//! on): measured in session 7, they keep the rim under the stylus on Rim's goal frames but the
//! p2c kernel learned with them did worse on new target poses.
//!
//! Deterministic: the RANSAC samples come from [`EllipseConfig::seed`] and the contour's
//! rank. Coordinates are pixel centres (`(i + 0.5, j + 0.5)`), no sub-pixel edge refinement:
//! the least-squares refit over a contour averages the half-pixel quantisation out.

use crate::gray::{to_gray, Gradients};
use crate::VisionError;
use image::{GrayImage, RgbImage};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};
use vgs_geometry::{Conic, Ellipse, Point2};

/// Parameters of the ellipse detector.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct EllipseConfig {
    /// Smallest gradient magnitude of an edge pixel, grey levels (0–255) per pixel. Default 12.
    pub min_gradient: f32,
    /// Fewest pixels of a contour, and of an ellipse's inliers. Default 20.
    pub min_points: usize,
    /// Smallest semi-minor axis, pixels. Default 4.
    pub min_semi_axis: f32,
    /// Largest semi-major axis, pixels. Default 200.
    pub max_semi_axis: f32,
    /// Largest ratio of the semi-major to the semi-minor axis. Default 6 (a circle seen 10°
    /// above its plane).
    pub max_axis_ratio: f32,
    /// Largest Sampson distance of an inlier, pixels. Default 1.5.
    pub inlier_px: f32,
    /// Smallest fraction of the perimeter's samples with an edge pixel in the 3 × 3 pixels
    /// around them. Default 0.6.
    pub min_coverage: f32,
    /// RANSAC samples per contour and ellipse (fewer once nine in ten of the contour's pixels
    /// lie on one ellipse). Default 150.
    pub iterations: usize,
    /// RANSAC samples per contour and ellipse at most: once an allowed ellipse with at least
    /// [`EllipseConfig::min_points`] inliers, and a quarter or more of the contour, is found,
    /// sampling goes on past [`EllipseConfig::iterations`] until a sample of five of its
    /// inliers would have been drawn with 99 % confidence (the usual `ln 0.01 / ln(1 − w⁵)`,
    /// `w` its inlier share), within this cap. A value at or below `iterations` means no
    /// extension. Default 150 (none; [`EllipseConfig::occlusion_robust`] says 600).
    pub max_iterations: usize,
    /// Refit each contour ellipse that edges nearly cover to the edge pixels of all contours
    /// near it (module docs, step 3). Default off ([`EllipseConfig::occlusion_robust`] turns
    /// it on).
    pub refit_over_edges: bool,
    /// Ellipses fitted per contour at most. Default 2.
    pub per_contour: usize,
    /// Keep at most this many ellipses. Default 8.
    pub max_ellipses: usize,
    /// Seed of the RANSAC samples. Default 0.
    pub seed: u64,
}

impl Default for EllipseConfig {
    fn default() -> Self {
        Self {
            min_gradient: 12.0,
            min_points: 20,
            min_semi_axis: 4.0,
            max_semi_axis: 200.0,
            max_axis_ratio: 6.0,
            inlier_px: 1.5,
            min_coverage: 0.6,
            iterations: 150,
            max_iterations: 150,
            refit_over_edges: false,
            per_contour: 2,
            max_ellipses: 8,
            seed: 0,
        }
    }
}

impl EllipseConfig {
    /// The defaults with the two steps that keep a rim under a resting stylus: sampling up to
    /// 600 times per contour and the refit over all edges. On the Rim demo they put a correct
    /// candidate on every goal frame (none on frames 105–135 by default), yet the p2c kernel
    /// learned from them is worse on new target poses (vgs-learn's session-7 notes), so they
    /// are not the default. 17.3 ms against 12.8 ms on the cluttered bench frame.
    pub fn occlusion_robust() -> Self {
        Self { max_iterations: 600, refit_over_edges: true, ..Self::default() }
    }

    /// Checks that every value is in range.
    pub fn validate(&self) -> Result<(), VisionError> {
        let positive = |v: f32| v.is_finite() && v > 0.0;
        let ok = self.min_gradient.is_finite()
            && self.min_gradient >= 0.0
            && self.min_points >= 5
            && positive(self.min_semi_axis)
            && positive(self.max_semi_axis)
            && self.max_semi_axis >= self.min_semi_axis
            && self.max_axis_ratio.is_finite()
            && self.max_axis_ratio >= 1.0
            && positive(self.inlier_px)
            && (0.0..=1.0).contains(&self.min_coverage)
            && self.iterations > 0
            && self.per_contour > 0
            && self.max_ellipses > 0;
        if ok {
            Ok(())
        } else {
            Err(VisionError::InvalidConfig(format!(
                "EllipseConfig out of range (min_gradient ≥ 0, min_points ≥ 5, 0 < min_semi_axis ≤ \
                 max_semi_axis, max_axis_ratio ≥ 1, inlier_px > 0, min_coverage in [0, 1], \
                 iterations, per_contour and max_ellipses ≥ 1): {self:?}"
            )))
        }
    }
}

/// A detected ellipse and how well edges support it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DetectedEllipse {
    /// The ellipse.
    pub ellipse: Ellipse,
    /// Fraction of its perimeter's samples with an edge pixel in the 3 × 3 pixels around them.
    pub coverage: f32,
    /// Inliers, on its contour, of the contour's RANSAC ellipse (before the refit over all
    /// edges).
    pub inliers: usize,
}

impl DetectedEllipse {
    /// Five points on the ellipse at parameters 0°, 72°, …, 288°: the conic nodes of a p2c
    /// candidate (their order does not matter to the kernel).
    pub fn conic_points(&self) -> [Point2<f64>; 5] {
        let e = &self.ellipse;
        std::array::from_fn(|k| e.point_at(std::f64::consts::TAU * k as f64 / 5.0))
    }
}

/// Reusable ellipse detector (buffers kept between frames).
#[derive(Debug, Clone)]
pub struct EllipseDetector {
    config: EllipseConfig,
    gradients: Gradients,
    /// 1 for an edge pixel, 2 once assigned to a contour.
    edges: Vec<u8>,
}

const EDGE: u8 = 1;
/// Smallest inlier share of a contour's best ellipse for which RANSAC samples past
/// [`EllipseConfig::iterations`].
const MIN_EXTENDED_SHARE: f64 = 0.25;
/// A contour's ellipse is refitted over all edges only if its coverage is at most this much
/// below [`EllipseConfig::min_coverage`].
const REFINE_COVERAGE_SLACK: f32 = 0.2;
/// Tolerances (pixels) of the two refits over all edges near a contour's ellipse.
const REFINE_TOLERANCES_PX: [f64; 2] = [2.0, 1.5];
const TAKEN: u8 = 2;

impl EllipseDetector {
    /// A detector with the given configuration (validated).
    pub fn new(config: EllipseConfig) -> Result<Self, VisionError> {
        config.validate()?;
        Ok(Self { config, gradients: Gradients::default(), edges: Vec::new() })
    }

    /// The configuration in use.
    pub fn config(&self) -> &EllipseConfig {
        &self.config
    }

    /// Ellipses of an RGB frame (via its luma).
    pub fn detect(&mut self, image: &RgbImage) -> Vec<DetectedEllipse> {
        self.detect_gray(&to_gray(image))
    }

    /// Ellipses of a grey image, longest covered arc first.
    pub fn detect_gray(&mut self, gray: &GrayImage) -> Vec<DetectedEllipse> {
        self.mark_edges(gray);
        let (width, height) = (self.gradients.width, self.gradients.height);
        let contours = self.contours();
        // The edge map of every contour pixel, for the coverage test.
        let covered = |x: f64, y: f64, edges: &[u8]| {
            let (cx, cy) = (x.floor() as i64, y.floor() as i64);
            (-1..=1).any(|dy| {
                (-1..=1).any(|dx| {
                    let (px, py) = (cx + dx, cy + dy);
                    px >= 0 && py >= 0 && (px as usize) < width && (py as usize) < height && {
                        edges[py as usize * width + px as usize] != 0
                    }
                })
            })
        };
        let mut found: Vec<DetectedEllipse> = Vec::new();
        for (rank, contour) in contours.iter().enumerate() {
            let mut rng =
                ChaCha8Rng::seed_from_u64(self.config.seed ^ (rank as u64).wrapping_mul(0x9e37_79b9_7f4a_7c15));
            let mut left: Vec<Point2<f64>> = contour.clone();
            for _ in 0..self.config.per_contour {
                if left.len() < self.config.min_points {
                    break;
                }
                let Some((conic, inliers)) = self.ransac(&left, &mut rng) else { break };
                let Some(fitted) = conic.ellipse() else { break };
                let coverage_of = |e: &Ellipse| {
                    let samples = e.perimeter().ceil().max(8.0) as usize;
                    let hits = e.points(samples, 0.0).iter().filter(|p| covered(p.x, p.y, &self.edges)).count();
                    hits as f32 / samples as f32
                };
                // Only a contour ellipse that edges nearly support is refitted over all edges:
                // scanning the box of every junk hypothesis doubled the time on cluttered frames.
                // The refit is kept only if edges cover it at least as well.
                let (ellipse, coverage) = match coverage_of(&fitted) {
                    c if !self.config.refit_over_edges || c + REFINE_COVERAGE_SLACK < self.config.min_coverage => {
                        (fitted, c)
                    }
                    c => {
                        let refined = self.refine_over_all_edges(&conic, fitted, inliers.len());
                        match coverage_of(&refined) {
                            r if r >= c => (refined, r),
                            _ => (fitted, c),
                        }
                    }
                };
                if coverage >= self.config.min_coverage && inliers.len() >= self.config.min_points {
                    found.push(DetectedEllipse { ellipse, coverage, inliers: inliers.len() });
                }
                let mut is_inlier = vec![false; left.len()];
                inliers.iter().for_each(|&i| is_inlier[i] = true);
                left = left.into_iter().zip(is_inlier).filter(|(_, inlier)| !inlier).map(|(p, _)| p).collect();
            }
        }
        // Longest covered arc first: a rim outranks the small closed blobs of a print.
        let covered_length = |d: &DetectedEllipse| f64::from(d.coverage) * d.ellipse.perimeter();
        found.sort_by(|a, b| covered_length(b).total_cmp(&covered_length(a)));
        let mut kept: Vec<DetectedEllipse> = Vec::new();
        for candidate in found {
            let duplicate = kept.iter().any(|k| {
                (k.ellipse.centre - candidate.ellipse.centre).norm() < 2.0
                    && (k.ellipse.semi_axes.0 - candidate.ellipse.semi_axes.0).abs() < 2.0
                    && (k.ellipse.semi_axes.1 - candidate.ellipse.semi_axes.1).abs() < 2.0
            });
            if !duplicate {
                kept.push(candidate);
            }
        }
        kept.truncate(self.config.max_ellipses);
        kept
    }

    /// Edge pixels: gradient maxima along the (quantised) gradient direction.
    fn mark_edges(&mut self, gray: &GrayImage) {
        self.gradients.compute_into(gray);
        let (width, height) = (self.gradients.width, self.gradients.height);
        self.edges.clear();
        self.edges.resize(width * height, 0);
        if width < 3 || height < 3 {
            return;
        }
        // Raw Sobel values are 8× a per-pixel grey-level derivative.
        let threshold = (8.0 * self.config.min_gradient).powi(2);
        let magnitude = |i: usize| {
            let (gx, gy) = (self.gradients.gx[i] as f32, self.gradients.gy[i] as f32);
            gx * gx + gy * gy
        };
        for y in 1..height - 1 {
            for x in 1..width - 1 {
                let i = y * width + x;
                let m = magnitude(i);
                if m < threshold {
                    continue;
                }
                let (gx, gy) = (self.gradients.gx[i] as f32, self.gradients.gy[i] as f32);
                // Neighbours along the gradient: horizontal, vertical or one of the diagonals.
                let step = if gx.abs() > 2.414 * gy.abs() {
                    1
                } else if gy.abs() > 2.414 * gx.abs() {
                    width
                } else if (gx > 0.0) == (gy > 0.0) {
                    width + 1
                } else {
                    width - 1
                };
                if m >= magnitude(i - step) && m > magnitude(i + step) {
                    self.edges[i] = EDGE;
                }
            }
        }
    }

    /// 8-connected contours of edge pixels (pixel centres), long enough and of a plausible
    /// extent, in raster order of their first pixel.
    fn contours(&mut self) -> Vec<Vec<Point2<f64>>> {
        let (width, height) = (self.gradients.width, self.gradients.height);
        let min_extent = f64::from(self.config.min_semi_axis);
        let max_extent = 2.0 * f64::from(self.config.max_semi_axis) + 2.0;
        let mut contours = Vec::new();
        let mut stack = Vec::new();
        for start in 0..width * height {
            if self.edges[start] != EDGE {
                continue;
            }
            self.edges[start] = TAKEN;
            stack.push(start);
            let mut pixels = Vec::new();
            while let Some(i) = stack.pop() {
                pixels.push(i);
                let (x, y) = ((i % width) as i64, (i / width) as i64);
                for dy in -1..=1 {
                    for dx in -1..=1 {
                        let (nx, ny) = (x + dx, y + dy);
                        if nx < 0 || ny < 0 || nx as usize >= width || ny as usize >= height {
                            continue;
                        }
                        let n = ny as usize * width + nx as usize;
                        if self.edges[n] == EDGE {
                            self.edges[n] = TAKEN;
                            stack.push(n);
                        }
                    }
                }
            }
            if pixels.len() < self.config.min_points {
                continue;
            }
            let points: Vec<Point2<f64>> =
                pixels.iter().map(|&i| Point2::new((i % width) as f64 + 0.5, (i / width) as f64 + 0.5)).collect();
            let (lo, hi) = points
                .iter()
                .fold((Point2::new(f64::MAX, f64::MAX), Point2::new(f64::MIN, f64::MIN)), |(lo, hi), p| {
                    (Point2::new(lo.x.min(p.x), lo.y.min(p.y)), Point2::new(hi.x.max(p.x), hi.y.max(p.y)))
                });
            let extent = (hi.x - lo.x).max(hi.y - lo.y);
            if extent >= min_extent && extent <= max_extent {
                contours.push(points);
            }
        }
        contours
    }

    /// The contour's ellipse refitted to the edge pixels of *every* contour near it, twice.
    ///
    /// A stylus resting on a rim cuts the rim's edge into arcs, and the edge linking joins
    /// them to the stylus's silhouette: fitted to one arc, the rim came out several pixels off
    /// (Rim demo, frames 100–149). The edges near the fitted curve (within
    /// [`REFINE_TOLERANCES_PX`]) from all arcs pin the whole ellipse. A pass that leaves the
    /// bounds or gathers fewer edge pixels than the contour's inliers is not taken (the
    /// caller also keeps the contour's ellipse if edges cover the refit less).
    fn refine_over_all_edges(&self, conic: &Conic, fitted: Ellipse, contour_inliers: usize) -> Ellipse {
        let mut best = (*conic, fitted);
        for tolerance in REFINE_TOLERANCES_PX {
            let near = self.edges_near(&best.0, &best.1, tolerance);
            if near.len() < contour_inliers.max(self.config.min_points) {
                break;
            }
            let Some(refit) = Conic::fit_least_squares(&near).ok() else { break };
            let Some(ellipse) = refit.ellipse().filter(|e| self.allowed(e)) else { break };
            best = (refit, ellipse);
        }
        best.1
    }

    /// Edge pixels (of any contour) within `tolerance` pixels (Sampson distance) of `conic`.
    fn edges_near(&self, conic: &Conic, ellipse: &Ellipse, tolerance: f64) -> Vec<Point2<f64>> {
        let (width, height) = (self.gradients.width, self.gradients.height);
        let reach = ellipse.semi_axes.0 + tolerance + 1.0;
        let span = |c: f64, limit: usize| {
            let lo = (c - reach).floor().max(0.0) as usize;
            let hi = ((c + reach).ceil().max(0.0) as usize).min(limit);
            lo..hi
        };
        let mut near = Vec::new();
        for y in span(ellipse.centre.y, height) {
            for x in span(ellipse.centre.x, width) {
                if self.edges[y * width + x] == 0 {
                    continue;
                }
                let p = Point2::new(x as f64 + 0.5, y as f64 + 0.5);
                if conic.is_near(&p, tolerance) {
                    near.push(p);
                }
            }
        }
        near
    }

    /// The best conic of `points` by RANSAC and its inliers (indices), refitted to them.
    fn ransac(&self, points: &[Point2<f64>], rng: &mut ChaCha8Rng) -> Option<(Conic, Vec<usize>)> {
        let tolerance = f64::from(self.config.inlier_px);
        let is_inlier = |conic: &Conic, p: &Point2<f64>| conic.sampson_distance(p).is_ok_and(|d| d.abs() <= tolerance);
        let inliers_of =
            |conic: &Conic| -> Vec<usize> { (0..points.len()).filter(|&i| is_inlier(conic, &points[i])).collect() };
        let mut best: Option<(Conic, usize)> = None;
        let mut wanted = self.config.iterations;
        let mut drawn = 0;
        while drawn < wanted {
            drawn += 1;
            let mut sample = [Point2::origin(); 5];
            for slot in sample.iter_mut() {
                *slot = points[rng.random_range(0..points.len())];
            }
            let Some(conic) = Conic::fit_five_points_fast(&sample) else { continue };
            if !conic.ellipse().is_some_and(|e| self.allowed(&e)) {
                continue;
            }
            // Inliers counted only as far as they can still beat the best (perf: this count
            // and the five-point fits are the detector's time on cluttered frames).
            let need = best.as_ref().map_or(0, |(_, b)| b + 1).max(self.config.min_points);
            let mut count = 0;
            for (i, p) in points.iter().enumerate() {
                if count + (points.len() - i) < need {
                    break;
                }
                count += usize::from(is_inlier(&conic, p));
            }
            if count >= need {
                best = Some((conic, count));
                if 10 * count >= 9 * points.len() {
                    break; // nine in ten points on it: no sample will do much better
                }
                // A long contour that merges a rim with a print's lines (a cross-hair touching
                // it) holds the rim on well under half its pixels: 150 samples then missed it
                // on about one Rim frame in ten.
                // Below a quarter, even the cap rarely draws a clean sample: junk contours
                // (print, texture) stop at the minimum.
                let share = count as f64 / points.len() as f64;
                let needed = (0.01f64.ln() / (1.0 - share.powi(5)).ln()).ceil();
                if needed.is_finite() && share >= MIN_EXTENDED_SHARE {
                    let cap = self.config.max_iterations.max(self.config.iterations);
                    wanted = (needed as usize).clamp(self.config.iterations, cap);
                }
            }
        }
        let (conic, _) = best?;
        let inliers = inliers_of(&conic);
        let subset: Vec<Point2<f64>> = inliers.iter().map(|&i| points[i]).collect();
        // The refit over every inlier, unless it leaves the bounds (then the sample's conic).
        let refit = Conic::fit_least_squares(&subset).ok().filter(|c| c.ellipse().is_some_and(|e| self.allowed(&e)));
        let conic = refit.unwrap_or(conic);
        let inliers = inliers_of(&conic);
        Some((conic, inliers))
    }

    /// Within the size and shape bounds.
    fn allowed(&self, e: &Ellipse) -> bool {
        let (a, b) = e.semi_axes;
        b >= f64::from(self.config.min_semi_axis)
            && a <= f64::from(self.config.max_semi_axis)
            && a <= f64::from(self.config.max_axis_ratio) * b
    }
}

/// Ellipses with a one-off detector.
pub fn detect_ellipses(image: &RgbImage, config: &EllipseConfig) -> Result<Vec<DetectedEllipse>, VisionError> {
    Ok(EllipseDetector::new(config.clone())?.detect(image))
}
