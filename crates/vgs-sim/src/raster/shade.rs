//! The shading pass: attributes, lighting, sensor response, silhouette anti-aliasing.

use nalgebra::{Point3, Vector3};

use vgs_geometry::Camera;

use super::pipeline::{CameraVertex, SetupTriangle, Visibility, NO_TRIANGLE};
use super::texture::Level;
use super::{DrawItem, LabelRegion, Lighting, RenderedImage, Rgb, NO_OBJECT};

pub(super) struct ShadeInput<'a> {
    pub items: &'a [DrawItem<'a>],
    pub lighting: &'a Lighting,
    pub camera: &'a Camera,
    pub width: u32,
    pub height: u32,
    pub noise_seed: u64,
    pub vertices: &'a [CameraVertex],
    pub triangles: &'a [SetupTriangle],
    pub vis: &'a Visibility,
}

/// The spotlight in the camera frame, `f32`.
#[derive(Clone, Copy)]
struct CameraSpot {
    position: [f32; 3],
    axis: [f32; 3],
    cos_outer: f32,
    /// `1 / (cos inner − cos outer)`.
    inv_range: f32,
    colour: Rgb,
}

/// Lights expressed in the camera frame, `f32`.
struct CameraLights {
    to_sun: [f32; 3],
    spot: Option<CameraSpot>,
}

fn dot(a: [f32; 3], b: [f32; 3]) -> f32 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn f32x3(v: Vector3<f64>) -> [f32; 3] {
    [v.x as f32, v.y as f32, v.z as f32]
}

/// SplitMix64: a counter-based hash, so noise is a pure function of (seed, pixel, channel).
#[inline]
fn splitmix64(mut x: u64) -> u64 {
    x = x.wrapping_add(0x9E37_79B9_7F4A_7C15);
    x = (x ^ (x >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    x = (x ^ (x >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    x ^ (x >> 31)
}

/// Entries of the noise table.
const NOISE_TABLE: usize = 2048;

/// A fixed table of standard-normal triples (Box–Muller from a fixed seed). The sensor noise
/// of a pixel is the table entry picked by a hash of (seed, pixel): a pure function of both,
/// at the price of a lookup instead of three generated normals (it was 12 % of a frame).
fn noise_table() -> &'static [[f32; 3]; NOISE_TABLE] {
    static TABLE: std::sync::OnceLock<[[f32; 3]; NOISE_TABLE]> = std::sync::OnceLock::new();
    TABLE.get_or_init(|| {
        let mut table = [[0.0f32; 3]; NOISE_TABLE];
        let mut key = 0x5EED_u64;
        let mut uniform = || {
            key = key.wrapping_add(1);
            ((splitmix64(key) >> 11) as f64 + 0.5) / (1u64 << 53) as f64
        };
        for entry in table.iter_mut() {
            for value in entry.iter_mut() {
                let (u1, u2) = (uniform(), uniform());
                *value = ((-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()) as f32;
            }
        }
        table
    })
}

/// The noise triple of pixel `i` under hashed seed `seed`.
#[inline(always)]
fn pixel_noise(table: &[[f32; 3]; NOISE_TABLE], seed: u64, i: usize) -> [f32; 3] {
    table[(splitmix64(seed ^ i as u64) >> 53) as usize & (NOISE_TABLE - 1)]
}

/// Everything the per-pixel loop needs about one triangle, gathered once per triangle.
///
/// Attributes divided by depth are affine in the screen barycentrics `(b1, b2)`, so each one is
/// stored as `a0 + b1·d1 + b2·d2` (already divided by `z`): a pixel then costs two
/// multiply-adds and one multiply by `z` per attribute.
struct TriangleShading {
    /// Surface (3), texture coordinates (2), normal (3), camera-space position (3), each as
    /// `[a0, d1, d2]`.
    attributes: [[f32; 3]; 11],
    /// The face normal turned towards the camera.
    normal: [f32; 3],
    /// +1 or −1: turns interpolated vertex normals towards the camera.
    facing: f32,
    /// Whether the vertex normals differ (smooth shading).
    smooth: bool,
    /// Ambient + sun light of the flat face, times the material tint.
    flat_light: Rgb,
}

fn triangle_shading(
    tri: &SetupTriangle,
    vertices: &[CameraVertex],
    lighting: &Lighting,
    to_sun: [f32; 3],
    tint: Rgb,
) -> TriangleShading {
    let v = tri.vertices.map(|k| &vertices[k as usize]);
    let e1 = [0, 1, 2].map(|k| v[1].position[k] - v[0].position[k]);
    let e2 = [0, 1, 2].map(|k| v[2].position[k] - v[0].position[k]);
    let face = [e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]];
    let len = dot(face, face).sqrt().max(1e-20);
    // The camera is at the origin: a face looks at it when its normal points against v0.
    let towards = if dot(face, v[0].position) > 0.0 { -1.0 / len } else { 1.0 / len };
    let normal = face.map(|x| x * towards);
    let smooth = dot(v[0].normal, v[1].normal) < 0.9999 || dot(v[0].normal, v[2].normal) < 0.9999;
    let facing = if dot(v[0].normal, normal) < 0.0 { -1.0 } else { 1.0 };
    let sun = dot(normal, to_sun).max(0.0);
    let flat_light = [0, 1, 2].map(|k| (lighting.ambient[k] + lighting.sun[k] * sun) * tint[k]);
    let attribute = |get: &dyn Fn(&CameraVertex) -> f32| {
        let a = v.map(|x| get(x) * x.inv_z);
        [a[0], a[1] - a[0], a[2] - a[0]]
    };
    let attributes = [
        attribute(&|x| x.surface[0]),
        attribute(&|x| x.surface[1]),
        attribute(&|x| x.surface[2]),
        attribute(&|x| x.uv[0]),
        attribute(&|x| x.uv[1]),
        attribute(&|x| x.normal[0]),
        attribute(&|x| x.normal[1]),
        attribute(&|x| x.normal[2]),
        attribute(&|x| x.position[0]),
        attribute(&|x| x.position[1]),
        attribute(&|x| x.position[2]),
    ];
    TriangleShading { attributes, normal, facing, smooth, flat_light }
}

/// What shading one run of pixels of one triangle needs.
struct Run<'a> {
    ts: &'a TriangleShading,
    level: &'a Level,
    object_id: u16,
    regions: &'a [LabelRegion],
    tint: Rgb,
    lighting: &'a Lighting,
    lights: &'a CameraLights,
    sensor: Sensor,
}

/// Shades pixels `span` of one triangle; `SMOOTH` interpolates vertex normals, `SPOT` adds
/// the spotlight.
fn shade_run<const SMOOTH: bool, const SPOT: bool>(
    run: &Run<'_>,
    span: std::ops::Range<usize>,
    vis: &Visibility,
    linear: &mut [Rgb],
    out: &mut RenderedImage,
) {
    let ts = run.ts;
    let lighting = run.lighting;
    // Slices of the span, so the loop below indexes without bounds checks.
    let first = span.start;
    let bary = &vis.barycentric[span.clone()];
    let inv_depth = &vis.inv_depth[span.clone()];
    let linear = &mut linear[span.clone()];
    let rgb = &mut out.rgb[3 * span.start..3 * span.end];
    let ids = &mut out.object_id[span.clone()];
    let surfaces = &mut out.surface[span.clone()];
    let depths = &mut out.depth[span.clone()];
    let labels = &mut out.label[span.clone()];
    for j in 0..bary.len() {
        let [b1, b2] = bary[j];
        let z = 1.0 / inv_depth[j];
        let at = |k: usize| {
            let a = &ts.attributes[k];
            (a[0] + b1 * a[1] + b2 * a[2]) * z
        };
        let surf = [at(0), at(1), at(2)];
        let (normal, mut light) = if SMOOTH {
            let n = [at(5), at(6), at(7)];
            let scale = ts.facing / dot(n, n).sqrt().max(1e-12);
            let n = n.map(|x| x * scale);
            let sun = dot(n, run.lights.to_sun).max(0.0);
            (n, [0, 1, 2].map(|k| (lighting.ambient[k] + lighting.sun[k] * sun) * run.tint[k]))
        } else {
            (ts.normal, ts.flat_light)
        };
        if SPOT {
            if let Some(spot) = &run.lights.spot {
                let position = [at(8), at(9), at(10)];
                let sp = spot.position;
                let l = [sp[0] - position[0], sp[1] - position[1], sp[2] - position[2]];
                let d2 = dot(l, l).max(1e-6);
                let inv_d = 1.0 / d2.sqrt();
                let cos_axis = -dot(l, spot.axis) * inv_d;
                // Most pixels lie outside the cone: nothing more to do for them.
                if cos_axis > spot.cos_outer {
                    let t = ((cos_axis - spot.cos_outer) * spot.inv_range).min(1.0);
                    let cone = t * t * (3.0 - 2.0 * t);
                    let lambert = dot(normal, l).max(0.0) * inv_d;
                    let strength = cone * lambert * inv_d * inv_d;
                    for ((l, c), t) in light.iter_mut().zip(spot.colour).zip(run.tint) {
                        *l += c * strength * t;
                    }
                }
            }
        }
        let albedo = run.level.sample(at(3), at(4));
        let colour = [albedo[0] * light[0], albedo[1] * light[1], albedo[2] * light[2]];
        linear[j] = colour;
        rgb[3 * j..3 * j + 3].copy_from_slice(&run.sensor.bytes(colour, first + j));
        ids[j] = run.object_id;
        surfaces[j] = surf;
        depths[j] = z;
        labels[j] = if run.regions.is_empty() {
            0
        } else {
            let p = Point3::new(surf[0] as f64, surf[1] as f64, surf[2] as f64);
            run.regions.iter().find(|r| r.shape.contains(&p)).map_or(0, |r| r.label)
        };
    }
}

/// Sizes every buffer of `out` for a `width × height` frame (the shading pass then writes
/// every pixel of every buffer, so old contents need no clearing).
fn resize(out: &mut RenderedImage, width: u32, height: u32) {
    let n = width as usize * height as usize;
    out.width = width;
    out.height = height;
    out.rgb.resize(3 * n, 0);
    out.object_id.resize(n, NO_OBJECT);
    out.surface.resize(n, [0.0; 3]);
    out.depth.resize(n, f32::INFINITY);
    out.label.resize(n, 0);
}

pub(super) fn shade(input: ShadeInput<'_>, linear: &mut Vec<Rgb>, out: &mut RenderedImage) {
    let ShadeInput { items, lighting, camera, width, height, noise_seed, vertices, triangles, vis } = input;
    let n = width as usize * height as usize;
    let rot = camera.world_to_camera.rotation;
    let lights = CameraLights {
        to_sun: f32x3(-(rot * lighting.sun_direction)),
        spot: lighting.spot.map(|s| CameraSpot {
            position: f32x3((camera.world_to_camera * s.position).coords),
            axis: f32x3(rot * s.direction),
            cos_outer: s.outer_angle.cos() as f32,
            inv_range: 1.0 / ((s.inner_angle.cos() - s.outer_angle.cos()) as f32).max(1e-6),
            colour: s.colour,
        }),
    };
    let shading: Vec<TriangleShading> = triangles
        .iter()
        .map(|t| triangle_shading(t, vertices, lighting, lights.to_sun, items[t.item as usize].material.tint))
        .collect();
    linear.resize(n, lighting.background);
    resize(out, width, height);

    let sensor = Sensor::new(lighting, noise_seed);
    // Pixels come in runs of the same triangle (spans of a scanline, or whole rows of the
    // table): look the triangle up once per run and shade the run with the right variant.
    let mut start = 0;
    while start < n {
        let tri_index = vis.triangle[start];
        let mut end = start + 1;
        while end < n && vis.triangle[end] == tri_index {
            end += 1;
        }
        if tri_index == NO_TRIANGLE {
            linear[start..end].fill(lighting.background);
            for i in start..end {
                out.rgb[3 * i..3 * i + 3].copy_from_slice(&sensor.bytes(lighting.background, i));
            }
            out.object_id[start..end].fill(NO_OBJECT);
            out.surface[start..end].fill([0.0; 3]);
            out.depth[start..end].fill(f32::INFINITY);
            out.label[start..end].fill(0);
        } else {
            let tri = &triangles[tri_index as usize];
            let item = &items[tri.item as usize];
            let run = Run {
                ts: &shading[tri_index as usize],
                level: item.material.texture.level(tri.mip_level as usize),
                object_id: item.object_id,
                regions: item.regions,
                tint: item.material.tint,
                lighting,
                lights: &lights,
                sensor,
            };
            let span = start..end;
            match (run.ts.smooth, lights.spot.is_some()) {
                (false, false) => shade_run::<false, false>(&run, span, vis, linear, out),
                (true, false) => shade_run::<true, false>(&run, span, vis, linear, out),
                (false, true) => shade_run::<false, true>(&run, span, vis, linear, out),
                (true, true) => shade_run::<true, true>(&run, span, vis, linear, out),
            }
        }
        start = end;
    }
    smooth_silhouettes(linear, &out.object_id, width as usize, height as usize, &sensor, &mut out.rgb);
}

/// `round(255·x)` for `x` clamped to `[0, 1]`, without a saturating float-to-int conversion:
/// adding 2²³ puts the rounded integer in the low mantissa bits (a measured 10 % of a frame
/// went to `as u8`).
#[inline]
#[allow(clippy::manual_clamp)] // max/min: no NaN assertion in the hottest line
fn to_byte(x: f32) -> u8 {
    const MAGIC: f32 = 8_388_608.0;
    ((x.max(0.0).min(1.0) * 255.0 + MAGIC).to_bits() & 0xFF) as u8
}

/// The sensor: gain, offset, noise and quantisation of a linear colour to bytes.
#[derive(Clone, Copy)]
struct Sensor {
    gain: f32,
    offset: f32,
    sigma: f32,
    seed: u64,
    table: &'static [[f32; 3]; NOISE_TABLE],
}

impl Sensor {
    fn new(lighting: &Lighting, seed: u64) -> Self {
        Self {
            gain: lighting.gain,
            offset: lighting.offset,
            sigma: lighting.noise_sigma,
            seed: splitmix64(seed),
            table: noise_table(),
        }
    }

    /// The bytes of pixel `i` showing `colour` (the noise is a pure function of seed and pixel).
    #[inline(always)]
    fn bytes(&self, colour: Rgb, i: usize) -> [u8; 3] {
        let n = pixel_noise(self.table, self.seed, i);
        let s = self.sigma;
        [
            to_byte(colour[0] * self.gain + self.offset + s * n[0]),
            to_byte(colour[1] * self.gain + self.offset + s * n[1]),
            to_byte(colour[2] * self.gain + self.offset + s * n[2]),
        ]
    }
}

/// Silhouette anti-aliasing: pixels next to a pixel of another object get the tent-filtered
/// colour of their neighbourhood (every other pixel's bytes were written while shading).
fn smooth_silhouettes(linear: &[Rgb], ids: &[u16], w: usize, h: usize, sensor: &Sensor, out: &mut [u8]) {
    for y in 0..h {
        let row = &ids[y * w..(y + 1) * w];
        let above = if y > 0 { &ids[(y - 1) * w..y * w] } else { row };
        let below = if y + 1 < h { &ids[(y + 1) * w..(y + 2) * w] } else { row };
        for x in 0..w {
            let id = row[x];
            let left = row[x.saturating_sub(1)];
            let right = row[(x + 1).min(w - 1)];
            if left != id || right != id || above[x] != id || below[x] != id {
                let i = y * w + x;
                out[3 * i..3 * i + 3].copy_from_slice(&sensor.bytes(tent(linear, w, h, x, y), i));
            }
        }
    }
}

/// The 3×3 tent-filtered colour at `(x, y)` over the neighbours inside the image.
fn tent(linear: &[Rgb], w: usize, h: usize, x: usize, y: usize) -> Rgb {
    let mut acc = [0.0f32; 3];
    let mut weight = 0.0;
    for sy in y.saturating_sub(1)..=(y + 1).min(h - 1) {
        for sx in x.saturating_sub(1)..=(x + 1).min(w - 1) {
            let wgt = ((2 - sx.abs_diff(x)) * (2 - sy.abs_diff(y))) as f32;
            let c = linear[sy * w + sx];
            for k in 0..3 {
                acc[k] += wgt * c[k];
            }
            weight += wgt;
        }
    }
    acc.map(|a| a / weight)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bytes_round_and_clamp() {
        assert_eq!(
            [to_byte(-1.0), to_byte(0.0), to_byte(0.5 / 255.0 + 1e-4), to_byte(1.0), to_byte(7.0)],
            [0, 0, 1, 255, 255]
        );
        assert_eq!(to_byte(100.4 / 255.0), 100);
        assert_eq!(to_byte(100.6 / 255.0), 101);
    }

    #[test]
    fn pixel_noise_is_roughly_standard_normal() {
        let table = noise_table();
        let xs: Vec<f32> = (0..20000).flat_map(|i| pixel_noise(table, 99, i)).collect();
        let mean = xs.iter().sum::<f32>() / xs.len() as f32;
        let var = xs.iter().map(|x| (x - mean) * (x - mean)).sum::<f32>() / xs.len() as f32;
        assert!(mean.abs() < 0.03, "mean {mean}");
        assert!((var - 1.0).abs() < 0.05, "variance {var}");
    }
}
