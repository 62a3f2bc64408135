//! Keypoint repeatability under a change of setting, measured with the world's geometry.
//!
//! Two scenes built from the same spec except the setting (same seed, so the objects move
//! identically; only the camera or the lights differ) are rendered at the same frames. For
//! every keypoint of the reference render that lies in a role region:
//! 1. its *anchor* pixel is the nearest-to-camera pixel showing an object in the 3×3 window
//!    around it (a corner on a silhouette belongs to the front surface); the keypoint counts
//!    only if the anchor's label is not 0;
//! 2. the anchor's object and surface point give its world position at that frame
//!    ([`Scene::surface_to_world`]: `Scene::object_pose` times the surface point, the cloth's
//!    rest point deformed first), projected with the other scene's camera; the keypoint's
//!    sub-pixel offset from the anchor's own projection is carried over;
//! 3. it is *visible* there when a pixel of the 3×3 window around the projection shows the
//!    same object at a surface point within [`RepeatabilityConfig::surface_tolerance_m`];
//!    hidden keypoints are not counted;
//! 4. it is *repeated* when the other render has a keypoint within
//!    [`RepeatabilityConfig::radius_px`] of the projection.
//!
//! Repeatability = repeated / visible. Measured values are in the crate docs' table.

use nalgebra::{Point2, Point3};
use rayon::prelude::*;
use serde::Serialize;
use vgs_sim::raster::{RenderedImage, NO_OBJECT};
use vgs_sim::Scene;
use vgs_vision::{DetectorConfig, Keypoint, KeypointDetector};

use crate::coverage::{bar_detector, measured_frames, rgb_image};
use crate::EvalError;

/// How repeatability is measured.
#[derive(Debug, Clone, PartialEq)]
pub struct RepeatabilityConfig {
    /// The detector (both renders).
    pub detector: DetectorConfig,
    /// A keypoint is re-detected within this distance, pixels.
    pub radius_px: f64,
    /// A mapped point is visible when the other render shows its surface point within this
    /// distance, metres.
    pub surface_tolerance_m: f64,
    /// Measure every `frame_stride`-th frame (≥ 1).
    pub frame_stride: u32,
}

impl Default for RepeatabilityConfig {
    /// The coverage bar's detector, 2 px, 3 mm, every 6th frame.
    fn default() -> Self {
        Self { detector: bar_detector(), radius_px: 2.0, surface_tolerance_m: 0.003, frame_stride: 6 }
    }
}

/// Repeatability counts over the measured frames.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize)]
pub struct Repeatability {
    /// Frames measured.
    pub frames: u32,
    /// Reference keypoints in a role region.
    pub in_regions: u32,
    /// Of those, visible in the other render (the ones counted).
    pub visible: u32,
    /// Of those, re-detected within the radius.
    pub repeated: u32,
}

impl Repeatability {
    /// `repeated / visible`, `None` when nothing was counted.
    pub fn fraction(&self) -> Option<f64> {
        (self.visible > 0).then(|| self.repeated as f64 / self.visible as f64)
    }

    fn add(self, other: Repeatability) -> Repeatability {
        Repeatability {
            frames: self.frames + other.frames,
            in_regions: self.in_regions + other.in_regions,
            visible: self.visible + other.visible,
            repeated: self.repeated + other.repeated,
        }
    }
}

/// Repeatability of the keypoints of `reference` in `other` (same spec but the setting).
pub fn repeatability(
    reference: &Scene,
    other: &Scene,
    config: &RepeatabilityConfig,
) -> Result<Repeatability, EvalError> {
    check_comparable(reference, other)?;
    if !(config.radius_px.is_finite() && config.radius_px >= 0.0) {
        return Err(EvalError::InvalidConfig(format!("radius_px must be finite and ≥ 0, got {}", config.radius_px)));
    }
    if !(config.surface_tolerance_m.is_finite() && config.surface_tolerance_m >= 0.0) {
        return Err(EvalError::InvalidConfig(format!(
            "surface_tolerance_m must be finite and ≥ 0, got {}",
            config.surface_tolerance_m
        )));
    }
    let frames = measured_frames(reference.spec.frames, config.frame_stride)?;
    let detector = KeypointDetector::new(config.detector.clone())?;
    let counts = frames
        .par_iter()
        .map_init(
            || (detector.clone(), RenderedImage::empty(), RenderedImage::empty()),
            |(detector, a, b), &frame| {
                reference.render_into(frame, a);
                other.render_into(frame, b);
                check_buffers(a, frame)?;
                check_buffers(b, frame)?;
                let keys_a = detector.detect(&rgb_image(a, frame)?);
                let keys_b = detector.detect(&rgb_image(b, frame)?);
                Ok(frame_repeatability(reference, other, frame, (a, &keys_a), (b, &keys_b), config))
            },
        )
        .collect::<Result<Vec<Repeatability>, EvalError>>()?;
    Ok(counts.into_iter().fold(Repeatability::default(), Repeatability::add))
}

/// The spec must agree in everything but the setting, and the objects must correspond.
fn check_comparable(reference: &Scene, other: &Scene) -> Result<(), EvalError> {
    let (a, b) = (&reference.spec, &other.spec);
    let same = a.task == b.task
        && a.demonstrator == b.demonstrator
        && a.seed == b.seed
        && a.frames == b.frames
        && (a.width, a.height) == (b.width, b.height);
    if !same {
        return Err(EvalError::MismatchedScenes(format!("{a:?} vs {b:?}")));
    }
    let names = |s: &Scene| s.objects.iter().map(|o| o.name.clone()).collect::<Vec<_>>();
    let (na, nb) = (names(reference), names(other));
    if nb.len() < na.len() || nb[..na.len()] != na[..] {
        return Err(EvalError::MismatchedScenes(format!("objects differ: {na:?} vs {nb:?}")));
    }
    Ok(())
}

/// Counts of one frame, given both renders and their keypoints.
fn frame_repeatability(
    reference: &Scene,
    other: &Scene,
    frame: u32,
    (a, keys_a): (&RenderedImage, &[Keypoint]),
    (b, keys_b): (&RenderedImage, &[Keypoint]),
    config: &RepeatabilityConfig,
) -> Repeatability {
    let mut counts = Repeatability { frames: 1, ..Repeatability::default() };
    for key in keys_a {
        let Some(mapped) = map_point(reference, other, frame, a, key.position()) else {
            continue;
        };
        counts.in_regions += u32::from(mapped.label != 0);
        if mapped.label == 0 || !shows(b, mapped.pixel, mapped.object, &mapped.surface, config.surface_tolerance_m) {
            continue;
        }
        counts.visible += 1;
        if keys_b.iter().any(|k| (k.position() - mapped.pixel).norm() <= config.radius_px) {
            counts.repeated += 1;
        }
    }
    counts
}

/// Where a pixel of the reference render lands in the other scene.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MappedPoint {
    /// Its position in the other scene's image, pixels.
    pub pixel: Point2<f64>,
    /// Object id (1-based, as in the id buffer) of its anchor pixel.
    pub object: u16,
    /// The anchor's surface point (object frame).
    pub surface: Point3<f64>,
    /// The anchor's role label (0 = none).
    pub label: u8,
}

/// Maps point `p` of `reference`'s render `image` of `frame` into `other`'s image by the
/// scenes' geometry (module docs, steps 1–2); `None` where no object is near `p` or the
/// point is behind either camera. `image` must be a render of `reference`.
pub fn map_point(
    reference: &Scene,
    other: &Scene,
    frame: u32,
    image: &RenderedImage,
    p: Point2<f64>,
) -> Option<MappedPoint> {
    let anchor = anchor_pixel(image, p.x, p.y)?;
    let object = *image.object_id.get(anchor)?;
    let index = (object as usize).checked_sub(1).filter(|&i| i < reference.objects.len().min(other.objects.len()))?;
    let s = image.surface.get(anchor)?;
    let surface = Point3::new(s[0] as f64, s[1] as f64, s[2] as f64);
    let world = reference.surface_to_world(index, &surface, frame as f64);
    let here = reference.camera.project(&world)?;
    let there = other.camera.project(&world)?;
    Some(MappedPoint { pixel: there + (p - here), object, surface, label: *image.label.get(anchor)? })
}

/// Every per-pixel buffer of `image` holds `width × height` entries.
fn check_buffers(image: &RenderedImage, frame: u32) -> Result<(), EvalError> {
    let n = image.width as usize * image.height as usize;
    let ok = image.rgb.len() == 3 * n
        && image.object_id.len() == n
        && image.surface.len() == n
        && image.depth.len() == n
        && image.label.len() == n;
    if ok {
        Ok(())
    } else {
        Err(EvalError::BadRender { frame })
    }
}

/// Index of the nearest-to-camera object pixel in the 3×3 window around `(x, y)`.
fn anchor_pixel(image: &RenderedImage, x: f64, y: f64) -> Option<usize> {
    let (cx, cy) = (x.floor() as i64, y.floor() as i64);
    (-1..=1)
        .flat_map(|dy| (-1..=1).map(move |dx| (cx + dx, cy + dy)))
        .filter_map(|(px, py)| image.index(px, py))
        .filter(|&i| image.object_id.get(i).is_some_and(|&id| id != NO_OBJECT))
        .min_by(|&i, &j| depth(image, i).total_cmp(&depth(image, j)))
}

fn depth(image: &RenderedImage, i: usize) -> f32 {
    image.depth.get(i).copied().unwrap_or(f32::INFINITY)
}

/// Whether the 3×3 window around `p` shows object `id` within `tolerance` of `surface`.
fn shows(image: &RenderedImage, p: Point2<f64>, id: u16, surface: &Point3<f64>, tolerance: f64) -> bool {
    if !(p.x.is_finite() && p.y.is_finite()) {
        return false;
    }
    let (cx, cy) = (p.x.floor() as i64, p.y.floor() as i64);
    (-1..=1).flat_map(|dy| (-1..=1).map(move |dx| (cx + dx, cy + dy))).filter_map(|(x, y)| image.index(x, y)).any(|i| {
        let (Some(&object), Some(s)) = (image.object_id.get(i), image.surface.get(i)) else {
            return false;
        };
        object == id && (Point3::new(s[0] as f64, s[1] as f64, s[2] as f64) - surface).norm() <= tolerance
    })
}
