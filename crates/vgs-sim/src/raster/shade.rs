//! The shading pass: attributes, lighting, sensor response, silhouette anti-aliasing.

use nalgebra::{Point3, Vector3};
use vgs_geometry::Camera;

use super::pipeline::{CameraVertex, SetupTriangle, Visibility, NO_TRIANGLE};
use super::{DrawItem, Lighting, RenderedImage, Rgb, NO_OBJECT};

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

/// Lights expressed in the camera frame, `f32`.
struct CameraLights {
    to_sun: [f32; 3],
    spot: Option<(
        /*position*/ [f32; 3],
        /*axis*/ [f32; 3],
        /*cos inner*/ f32,
        /*cos outer*/ f32,
        Rgb,
    )>,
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

/// An approximately standard-normal number from a hash (Irwin–Hall sum of four uniforms).
#[inline]
fn hashed_normal(key: u64) -> f32 {
    let h = splitmix64(key);
    let sum: u32 = (0..4).map(|k| ((h >> (16 * k)) & 0xFFFF) as u32).sum();
    (sum as f32 / 65535.0 - 2.0) * 1.732_050_8
}

pub(super) fn shade(input: ShadeInput<'_>) -> RenderedImage {
    let ShadeInput {
        items,
        lighting,
        camera,
        width,
        height,
        noise_seed,
        vertices,
        triangles,
        vis,
    } = input;
    let n = width as usize * height as usize;
    let rot = camera.world_to_camera.rotation;
    let lights = CameraLights {
        to_sun: f32x3(-(rot * lighting.sun_direction)),
        spot: lighting.spot.map(|s| {
            let p = camera.world_to_camera * s.position;
            (
                f32x3(p.coords),
                f32x3(rot * s.direction),
                s.inner_angle.cos() as f32,
                s.outer_angle.cos() as f32,
                s.colour,
            )
        }),
    };
    let mut linear: Vec<Rgb> = vec![lighting.background; n];
    let mut object_id = vec![NO_OBJECT; n];
    let mut surface = vec![[0.0f32; 3]; n];
    let mut depth = vec![f32::INFINITY; n];
    let mut label = vec![0u8; n];

    for i in 0..n {
        let tri_index = vis.triangle[i];
        if tri_index == NO_TRIANGLE {
            continue;
        }
        let tri = &triangles[tri_index as usize];
        let item = &items[tri.item as usize];
        let v = tri.vertices.map(|k| &vertices[k as usize]);
        let [b1, b2] = vis.barycentric[i];
        let inv_z = vis.inv_depth[i];
        // Perspective-correct weights: screen barycentric / z, renormalised by the pixel's 1/z.
        let c = [
            (1.0 - b1 - b2) / v[0].position[2] / inv_z,
            b1 / v[1].position[2] / inv_z,
            b2 / v[2].position[2] / inv_z,
        ];
        let lerp3 = |f: fn(&CameraVertex) -> [f32; 3]| {
            let (a, b, d) = (f(v[0]), f(v[1]), f(v[2]));
            [
                c[0] * a[0] + c[1] * b[0] + c[2] * d[0],
                c[0] * a[1] + c[1] * b[1] + c[2] * d[1],
                c[0] * a[2] + c[1] * b[2] + c[2] * d[2],
            ]
        };
        let position = lerp3(|v| v.position);
        let surf = lerp3(|v| v.surface);
        let mut normal = lerp3(|v| v.normal);
        let uv = [
            c[0] * v[0].uv[0] + c[1] * v[1].uv[0] + c[2] * v[2].uv[0],
            c[0] * v[0].uv[1] + c[1] * v[1].uv[1] + c[2] * v[2].uv[1],
        ];
        let len = dot(normal, normal).sqrt().max(1e-12);
        let towards_camera = if dot(normal, position) > 0.0 {
            -1.0 / len
        } else {
            1.0 / len
        };
        normal = normal.map(|x| x * towards_camera);

        let albedo = item
            .material
            .texture
            .sample(uv[0], uv[1], tri.mip_level as usize);
        let mut light = lighting.ambient;
        let sun = dot(normal, lights.to_sun).max(0.0);
        for k in 0..3 {
            light[k] += lighting.sun[k] * sun;
        }
        if let Some((sp, axis, cos_inner, cos_outer, colour)) = lights.spot {
            let l = [
                sp[0] - position[0],
                sp[1] - position[1],
                sp[2] - position[2],
            ];
            let d2 = dot(l, l).max(1e-6);
            let inv_d = 1.0 / d2.sqrt();
            let l = l.map(|x| x * inv_d);
            let cos_axis = -dot(l, axis);
            let t = ((cos_axis - cos_outer) / (cos_inner - cos_outer).max(1e-6)).clamp(0.0, 1.0);
            let cone = t * t * (3.0 - 2.0 * t);
            let lambert = dot(normal, l).max(0.0);
            for k in 0..3 {
                light[k] += colour[k] * cone * lambert / d2;
            }
        }
        linear[i] = [0, 1, 2].map(|k| albedo[k] * item.material.tint[k] * light[k]);
        object_id[i] = item.object_id;
        surface[i] = surf;
        depth[i] = 1.0 / inv_z;
        if !item.regions.is_empty() {
            let p = Point3::new(surf[0] as f64, surf[1] as f64, surf[2] as f64);
            if let Some(region) = item.regions.iter().find(|r| r.shape.contains(&p)) {
                label[i] = region.label;
            }
        }
    }

    let rgb = sensor(
        &linear,
        &object_id,
        width as usize,
        height as usize,
        lighting,
        noise_seed,
    );
    RenderedImage {
        width,
        height,
        rgb,
        object_id,
        surface,
        depth,
        label,
    }
}

/// Silhouette anti-aliasing, gain/offset, noise and quantisation to bytes.
fn sensor(
    linear: &[Rgb],
    ids: &[u16],
    w: usize,
    h: usize,
    lighting: &Lighting,
    seed: u64,
) -> Vec<u8> {
    let mut out = vec![0u8; w * h * 3];
    let seed = splitmix64(seed);
    for y in 0..h {
        for x in 0..w {
            let i = y * w + x;
            let id = ids[i];
            let on_silhouette = (x + 1 < w && ids[i + 1] != id)
                || (x > 0 && ids[i - 1] != id)
                || (y + 1 < h && ids[i + w] != id)
                || (y > 0 && ids[i - w] != id);
            let colour = if on_silhouette {
                // 3×3 tent filter over the neighbours that exist.
                let mut acc = [0.0f32; 3];
                let mut weight = 0.0;
                for dy in -1i64..=1 {
                    for dx in -1i64..=1 {
                        let (sx, sy) = (x as i64 + dx, y as i64 + dy);
                        if sx < 0 || sy < 0 || sx >= w as i64 || sy >= h as i64 {
                            continue;
                        }
                        let wgt = ((2 - dx.abs()) * (2 - dy.abs())) as f32;
                        let c = linear[sy as usize * w + sx as usize];
                        for k in 0..3 {
                            acc[k] += wgt * c[k];
                        }
                        weight += wgt;
                    }
                }
                acc.map(|a| a / weight)
            } else {
                linear[i]
            };
            for k in 0..3 {
                let mut value = colour[k] * lighting.gain + lighting.offset;
                if lighting.noise_sigma > 0.0 {
                    value +=
                        lighting.noise_sigma * hashed_normal(seed ^ ((i as u64) * 3 + k as u64));
                }
                out[i * 3 + k] = (value.clamp(0.0, 1.0) * 255.0 + 0.5) as u8;
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hashed_noise_is_roughly_standard_normal() {
        let xs: Vec<f32> = (0..20000u64).map(hashed_normal).collect();
        let mean = xs.iter().sum::<f32>() / xs.len() as f32;
        let var = xs.iter().map(|x| (x - mean) * (x - mean)).sum::<f32>() / xs.len() as f32;
        assert!(mean.abs() < 0.03, "mean {mean}");
        assert!((var - 1.0).abs() < 0.05, "variance {var}");
    }
}
