//! Vertex transform, triangle setup and the visibility pass.

use vgs_geometry::Camera;

use super::shade::{shade, ShadeInput};
use super::{DrawItem, Lighting, RenderedImage, NEAR_PLANE};

/// A vertex after transform: camera-space attributes for shading.
#[derive(Debug, Clone, Copy)]
pub(super) struct CameraVertex {
    /// Camera-frame position.
    pub position: [f32; 3],
    /// Camera-frame normal.
    pub normal: [f32; 3],
    /// Object-frame surface coordinate.
    pub surface: [f32; 3],
    /// Texture coordinate in texture repeats.
    pub uv: [f32; 2],
    /// `1 / z` (0 for vertices too near to draw).
    pub inv_z: f32,
}

/// A triangle ready for shading.
#[derive(Debug, Clone, Copy)]
pub(super) struct SetupTriangle {
    /// Global vertex indices.
    pub vertices: [u32; 3],
    /// Index of the draw item.
    pub item: u16,
    /// Mip level chosen for the whole triangle.
    pub mip_level: u8,
}

/// Marks pixels that no triangle covers in the visibility buffer.
pub(super) const NO_TRIANGLE: u32 = u32::MAX;

/// The visibility buffer: per pixel, the nearest `1/z`, its triangle and barycentrics.
#[derive(Default)]
pub(super) struct Visibility {
    pub inv_depth: Vec<f32>,
    pub triangle: Vec<u32>,
    pub barycentric: Vec<[f32; 2]>,
}

impl Visibility {
    fn reset(&mut self, n: usize) {
        self.inv_depth.clear();
        self.inv_depth.resize(n, 0.0);
        self.triangle.clear();
        self.triangle.resize(n, NO_TRIANGLE);
        self.barycentric.resize(n, [0.0; 2]);
    }
}

/// Working buffers reused between frames rendered on the same thread (allocating ≈ 10 MB per
/// frame afresh costs more in page faults than the shading itself).
#[derive(Default)]
struct Scratch {
    vis: Visibility,
    linear: Vec<super::Rgb>,
}

thread_local! {
    static SCRATCH: std::cell::RefCell<Scratch> = std::cell::RefCell::new(Scratch::default());
}

/// Renders `items` seen by `camera` into a `width × height` image with the given lighting;
/// `noise_seed` seeds the sensor noise (a pure function of seed and pixel).
pub fn render(
    camera: &Camera,
    items: &[DrawItem<'_>],
    lighting: &Lighting,
    width: u32,
    height: u32,
    noise_seed: u64,
) -> RenderedImage {
    let mut out = RenderedImage::empty();
    render_into(camera, items, lighting, width, height, noise_seed, &mut out);
    out
}

/// [`render`] into `out`, reusing its buffers.
pub fn render_into(
    camera: &Camera,
    items: &[DrawItem<'_>],
    lighting: &Lighting,
    width: u32,
    height: u32,
    noise_seed: u64,
    out: &mut RenderedImage,
) {
    let (w, h) = (width as usize, height as usize);
    let k = camera.intrinsics;
    let (fx, fy, cx, cy) = (k.fx as f32, k.fy as f32, k.cx as f32, k.cy as f32);

    let total_vertices: usize = items.iter().map(|i| i.mesh.vertices.len()).sum();
    let mut vertices = Vec::with_capacity(total_vertices);
    // Screen position and 1/z per vertex (z ≤ NEAR_PLANE marks a vertex that can't be drawn).
    let mut screen: Vec<[f32; 4]> = Vec::with_capacity(total_vertices);
    let mut triangles = Vec::new();
    for (item_index, item) in items.iter().enumerate() {
        let to_camera = (camera.world_to_camera * item.pose).to_homogeneous().cast::<f32>();
        let r = to_camera.fixed_view::<3, 3>(0, 0).into_owned();
        let t = to_camera.fixed_view::<3, 1>(0, 3).into_owned();
        let base = vertices.len() as u32;
        let scale = item.material.repeats_per_metre;
        for v in &item.mesh.vertices {
            let p = r * nalgebra::Vector3::from(v.position) + t;
            let n = r * nalgebra::Vector3::from(v.normal);
            let inv_z = if p.z > NEAR_PLANE { 1.0 / p.z } else { 0.0 };
            vertices.push(CameraVertex {
                position: [p.x, p.y, p.z],
                normal: [n.x, n.y, n.z],
                surface: v.surface,
                uv: [v.uv[0] * scale, v.uv[1] * scale],
                inv_z,
            });
            screen.push([fx * p.x * inv_z + cx, fy * p.y * inv_z + cy, inv_z, p.z]);
        }
        let (tex_w, tex_h) = item.material.texture.size();
        let texels_per_repeat = (tex_w * tex_h) as f32;
        for tri in &item.mesh.triangles {
            let g = [tri[0] + base, tri[1] + base, tri[2] + base];
            let s = g.map(|i| screen[i as usize]);
            if s.iter().any(|v| v[3] <= NEAR_PLANE) {
                continue;
            }
            let screen_area =
                0.5 * ((s[1][0] - s[0][0]) * (s[2][1] - s[0][1]) - (s[2][0] - s[0][0]) * (s[1][1] - s[0][1])).abs();
            let uv = g.map(|i| vertices[i as usize].uv);
            let uv_area = 0.5
                * ((uv[1][0] - uv[0][0]) * (uv[2][1] - uv[0][1]) - (uv[2][0] - uv[0][0]) * (uv[1][1] - uv[0][1])).abs();
            let texels_per_pixel = uv_area * texels_per_repeat / screen_area.max(1e-6);
            let mip_level = (0.5 * texels_per_pixel.max(1.0).log2()).floor().clamp(0.0, 15.0) as u8;
            triangles.push(SetupTriangle { vertices: g, item: item_index as u16, mip_level });
        }
    }

    SCRATCH.with_borrow_mut(|scratch| {
        let vis = &mut scratch.vis;
        vis.reset(w * h);
        for (index, tri) in triangles.iter().enumerate() {
            rasterize_triangle(vis, w, h, tri.vertices.map(|i| screen[i as usize]), index as u32);
        }
        let input = ShadeInput {
            items,
            lighting,
            camera,
            width,
            height,
            noise_seed,
            vertices: &vertices,
            triangles: &triangles,
            vis,
        };
        shade(input, &mut scratch.linear, out);
    });
}

/// Writes one triangle into the visibility buffer (pixel centres at `i + 0.5`, nearest wins).
fn rasterize_triangle(vis: &mut Visibility, w: usize, h: usize, s: [[f32; 4]; 3], index: u32) {
    let edge = |a: [f32; 4], b: [f32; 4], x: f32, y: f32| (b[0] - a[0]) * (y - a[1]) - (b[1] - a[1]) * (x - a[0]);
    let area = edge(s[0], s[1], s[2][0], s[2][1]);
    if area.abs() < 1e-9 {
        return;
    }
    // Orient so that the interior has positive edge functions.
    let (s, sign) = if area > 0.0 { (s, 1.0) } else { (s, -1.0) };
    let inv_area = 1.0 / (area * sign);
    let min_x = s.iter().map(|v| v[0]).fold(f32::INFINITY, f32::min);
    let max_x = s.iter().map(|v| v[0]).fold(f32::NEG_INFINITY, f32::max);
    let min_y = s.iter().map(|v| v[1]).fold(f32::INFINITY, f32::min);
    let max_y = s.iter().map(|v| v[1]).fold(f32::NEG_INFINITY, f32::max);
    let x0 = (min_x - 0.5).ceil().max(0.0) as usize;
    let y0 = (min_y - 0.5).ceil().max(0.0) as usize;
    let x1 = ((max_x - 0.5).floor().min(w as f32 - 1.0)).max(-1.0);
    let y1 = ((max_y - 0.5).floor().min(h as f32 - 1.0)).max(-1.0);
    if x1 < 0.0 || y1 < 0.0 || x0 > x1 as usize || y0 > y1 as usize {
        return;
    }
    let (x1, y1) = (x1 as usize, y1 as usize);
    // Edge i is opposite vertex i; its function is the (scaled) barycentric of vertex i.
    let e = [(s[1], s[2]), (s[2], s[0]), (s[0], s[1])];
    let step_x = e.map(|(a, b)| -(b[1] - a[1]) * sign);
    let px0 = x0 as f32 + 0.5;
    for y in y0..=y1 {
        let py = y as f32 + 0.5;
        let row_start = e.map(|(a, b)| edge(a, b, px0, py) * sign);
        // The covered span of this row, widened by a pixel on each side so that rounding in
        // the bound never drops a pixel the per-pixel test below would keep.
        let (mut lo, mut hi) = (0.0f32, (x1 - x0) as f32);
        for k in 0..3 {
            if step_x[k] > 0.0 {
                lo = lo.max(-row_start[k] / step_x[k] - 1.0);
            } else if step_x[k] < 0.0 {
                hi = hi.min(row_start[k] / -step_x[k] + 1.0);
            } else if row_start[k] < 0.0 {
                hi = -1.0;
            }
        }
        if hi < lo {
            continue;
        }
        let (first, last) = (x0 + lo.max(0.0) as usize, x0 + (hi as usize).min(x1 - x0));
        let skip = (first - x0) as f32;
        let mut f = [0, 1, 2].map(|k| row_start[k] + step_x[k] * skip);
        let row = y * w;
        for x in first..=last {
            if f[0] >= 0.0 && f[1] >= 0.0 && f[2] >= 0.0 {
                let b = [f[0] * inv_area, f[1] * inv_area, f[2] * inv_area];
                let inv_z = b[0] * s[0][2] + b[1] * s[1][2] + b[2] * s[2][2];
                let i = row + x;
                if inv_z > vis.inv_depth[i] {
                    vis.inv_depth[i] = inv_z;
                    vis.triangle[i] = index;
                    vis.barycentric[i] = [b[1], b[2]];
                }
            }
            f[0] += step_x[0];
            f[1] += step_x[1];
            f[2] += step_x[2];
        }
    }
}
