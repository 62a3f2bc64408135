//! The software rasterizer: textured triangle meshes seen by a pinhole camera.
//!
//! Rendering is *deferred*: a first pass rasterizes every triangle into a visibility buffer
//! (nearest `1/z`, triangle index and screen-space barycentrics at each pixel centre), a second
//! pass shades each covered pixel exactly once (perspective-correct interpolation of texture
//! and surface coordinates, Lambert + spotlight lighting, gain/offset, sensor noise), and a
//! last pass smooths object silhouettes (anti-aliasing). Besides the RGB image it returns, per
//! pixel, the object id, the object-frame surface point, the camera depth and the role label:
//! the exact ground truth the rest of vgs is measured against.
//!
//! Limits, chosen for speed: no clipping against the near plane (a triangle with a vertex
//! closer than [`NEAR_PLANE`] is dropped; scenes keep geometry in front of the camera), no
//! shadows, both faces of every triangle are drawn and lit from the side facing the camera.

pub mod mesh;
mod pipeline;
mod shade;
pub mod texture;

use std::sync::Arc;

use nalgebra::{Isometry3, Point3, Vector3};

pub use mesh::{Mesh, Vertex};
pub use pipeline::{render, render_into};
pub use texture::{Rgb, Texture};

/// Triangles with a vertex nearer than this camera depth (metres) are not drawn.
pub const NEAR_PLANE: f32 = 0.02;

/// The object id of pixels that show no object.
pub const NO_OBJECT: u16 = 0;

/// Surface appearance: a texture, its scale and a colour multiplier.
#[derive(Debug, Clone)]
pub struct Material {
    /// The texture.
    pub texture: Arc<Texture>,
    /// Texture repeats per metre of surface (texture coordinates are in metres).
    pub repeats_per_metre: f32,
    /// Colour multiplier applied to the texture.
    pub tint: Rgb,
}

impl Material {
    /// A material of `texture` repeating `repeats_per_metre` times per metre, no tint.
    pub fn new(texture: Arc<Texture>, repeats_per_metre: f32) -> Self {
        Self { texture, repeats_per_metre, tint: [1.0; 3] }
    }
}

/// A region of an object's surface that carries a role label in the ground truth, in
/// object-frame surface coordinates (metres).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum RegionShape {
    /// Points within `radius` of `centre`.
    Sphere {
        /// Centre.
        centre: Point3<f64>,
        /// Radius.
        radius: f64,
    },
    /// Points within `radius` of the segment `a–b`.
    Capsule {
        /// First end.
        a: Point3<f64>,
        /// Second end.
        b: Point3<f64>,
        /// Radius.
        radius: f64,
    },
    /// Points within `half_width` of the circle of `radius` around `centre` in the plane
    /// `z = centre.z` (object frame), and within `half_width` of that plane.
    Ring {
        /// Centre.
        centre: Point3<f64>,
        /// Circle radius.
        radius: f64,
        /// Half width of the band.
        half_width: f64,
    },
}

impl RegionShape {
    /// Whether surface point `p` lies in the region.
    pub fn contains(&self, p: &Point3<f64>) -> bool {
        match *self {
            RegionShape::Sphere { centre, radius } => (p - centre).norm_squared() <= radius * radius,
            RegionShape::Capsule { a, b, radius } => {
                let ab = b - a;
                let t = ((p - a).dot(&ab) / ab.norm_squared().max(1e-18)).clamp(0.0, 1.0);
                (p - (a + ab * t)).norm_squared() <= radius * radius
            }
            RegionShape::Ring { centre, radius, half_width } => {
                let d = p - centre;
                let radial = (d.x * d.x + d.y * d.y).sqrt() - radius;
                radial.abs() <= half_width && d.z.abs() <= half_width
            }
        }
    }
}

/// A labelled region on one object.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LabelRegion {
    /// Label written to the parts map (1..=255).
    pub label: u8,
    /// The region.
    pub shape: RegionShape,
}

/// One object to draw.
#[derive(Debug, Clone, Copy)]
pub struct DrawItem<'a> {
    /// Object id written to the id buffer (not [`NO_OBJECT`]).
    pub object_id: u16,
    /// The mesh, in its object frame.
    pub mesh: &'a Mesh,
    /// Object-to-world pose.
    pub pose: Isometry3<f64>,
    /// Appearance.
    pub material: &'a Material,
    /// Role regions on this object, first match wins.
    pub regions: &'a [LabelRegion],
}

/// A spotlight: a cone of light with a soft edge and inverse-square fall-off.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Spotlight {
    /// Position, world frame.
    pub position: Point3<f64>,
    /// Unit direction of the cone axis, world frame.
    pub direction: Vector3<f64>,
    /// Half angle of the fully lit cone, radians.
    pub inner_angle: f64,
    /// Half angle where the light reaches zero, radians.
    pub outer_angle: f64,
    /// Colour × intensity at 1 m.
    pub colour: Rgb,
}

/// Lights and sensor response.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Lighting {
    /// Ambient light.
    pub ambient: Rgb,
    /// Direction the directional light travels, world frame (unit).
    pub sun_direction: Vector3<f64>,
    /// Directional light colour × intensity.
    pub sun: Rgb,
    /// Optional spotlight.
    pub spot: Option<Spotlight>,
    /// Sensor gain multiplying the lit colour.
    pub gain: f32,
    /// Sensor offset added after the gain.
    pub offset: f32,
    /// Standard deviation of Gaussian sensor noise, in `[0, 1]` colour units.
    pub noise_sigma: f32,
    /// Colour of pixels that show no object.
    pub background: Rgb,
}

impl Default for Lighting {
    fn default() -> Self {
        Self {
            ambient: [0.35; 3],
            sun_direction: Vector3::new(0.3, 0.5, -1.0).normalize(),
            sun: [0.75; 3],
            spot: None,
            gain: 1.0,
            offset: 0.0,
            noise_sigma: 1.5 / 255.0,
            background: [0.1; 3],
        }
    }
}

/// Everything a render produces, row-major, `width × height` each.
#[derive(Debug, Clone)]
pub struct RenderedImage {
    /// Width, pixels.
    pub width: u32,
    /// Height, pixels.
    pub height: u32,
    /// RGB bytes, 3 per pixel.
    pub rgb: Vec<u8>,
    /// Object id per pixel ([`NO_OBJECT`] where none).
    pub object_id: Vec<u16>,
    /// Object-frame surface point per pixel (meaningless where the id is [`NO_OBJECT`]).
    pub surface: Vec<[f32; 3]>,
    /// Camera depth per pixel (`f32::INFINITY` where no object).
    pub depth: Vec<f32>,
    /// Role label per pixel (0 outside every role region).
    pub label: Vec<u8>,
}

impl RenderedImage {
    /// An image with no pixels (a buffer for [`render_into`]).
    pub fn empty() -> Self {
        Self { width: 0, height: 0, rgb: vec![], object_id: vec![], surface: vec![], depth: vec![], label: vec![] }
    }

    /// Index of pixel `(x, y)`, or `None` outside the image.
    pub fn index(&self, x: i64, y: i64) -> Option<usize> {
        (x >= 0 && y >= 0 && x < self.width as i64 && y < self.height as i64)
            .then(|| y as usize * self.width as usize + x as usize)
    }

    /// Mean of all RGB bytes, in `[0, 255]`.
    pub fn mean_brightness(&self) -> f64 {
        self.rgb.iter().map(|&b| b as f64).sum::<f64>() / self.rgb.len().max(1) as f64
    }
}
