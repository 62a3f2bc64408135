//! Triangle meshes and their builders (boxes, cylinders/prisms, cones, discs and rings,
//! grids for planes and cloth).
//!
//! Every vertex carries its position in the object frame, its *surface coordinate* (the
//! object-frame point it shows at rest: equal to the position for rigid meshes, the rest-state
//! point for a deformed cloth), a texture coordinate in metres (the material's scale maps metres
//! to texture repeats, so texel density is uniform across faces) and a normal.

use nalgebra::{Point3, Vector3};

/// One mesh vertex (object frame, `f32`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Vertex {
    /// Position in the object frame, metres.
    pub position: [f32; 3],
    /// Object-frame surface coordinate shown by this vertex at rest, metres.
    pub surface: [f32; 3],
    /// Texture coordinate, metres along the surface.
    pub uv: [f32; 2],
    /// Unit normal in the object frame.
    pub normal: [f32; 3],
}

/// A triangle mesh (no winding convention: the renderer draws both sides).
#[derive(Debug, Clone, Default)]
pub struct Mesh {
    /// Vertices.
    pub vertices: Vec<Vertex>,
    /// Triangles as vertex indices.
    pub triangles: Vec<[u32; 3]>,
}

fn v3(p: Vector3<f64>) -> [f32; 3] {
    [p.x as f32, p.y as f32, p.z as f32]
}

impl Mesh {
    /// Appends `other` (indices shifted).
    pub fn append(&mut self, other: &Mesh) {
        let base = self.vertices.len() as u32;
        self.vertices.extend_from_slice(&other.vertices);
        self.triangles.extend(other.triangles.iter().map(|t| [t[0] + base, t[1] + base, t[2] + base]));
    }

    /// The mesh with every vertex mapped by the rigid transform `pose` (positions, surface
    /// coordinates and normals alike).
    pub fn transformed(mut self, pose: &nalgebra::Isometry3<f64>) -> Self {
        for v in &mut self.vertices {
            let p = pose * Point3::new(v.position[0] as f64, v.position[1] as f64, v.position[2] as f64);
            let s = pose * Point3::new(v.surface[0] as f64, v.surface[1] as f64, v.surface[2] as f64);
            let n = pose.rotation * Vector3::new(v.normal[0] as f64, v.normal[1] as f64, v.normal[2] as f64);
            v.position = v3(p.coords);
            v.surface = v3(s.coords);
            v.normal = v3(n);
        }
        self
    }

    fn push_quad(&mut self, corners: [Vector3<f64>; 4], normal: Vector3<f64>, uv: [[f64; 2]; 4]) {
        let base = self.vertices.len() as u32;
        for (c, t) in corners.iter().zip(uv) {
            self.vertices.push(Vertex {
                position: v3(*c),
                surface: v3(*c),
                uv: [t[0] as f32, t[1] as f32],
                normal: v3(normal),
            });
        }
        self.triangles.push([base, base + 1, base + 2]);
        self.triangles.push([base, base + 2, base + 3]);
    }

    /// An axis-aligned box centred on the origin with edge lengths `size` (metres).
    pub fn cuboid(size: [f64; 3]) -> Self {
        let h = Vector3::new(size[0] / 2.0, size[1] / 2.0, size[2] / 2.0);
        let mut mesh = Mesh::default();
        // For each axis and sign: the face normal and two in-face axes.
        for axis in 0..3 {
            for sign in [-1.0, 1.0] {
                let (a, b) = ((axis + 1) % 3, (axis + 2) % 3);
                let mut n = Vector3::zeros();
                n[axis] = sign;
                let corner = |sa: f64, sb: f64| {
                    let mut p = Vector3::zeros();
                    p[axis] = sign * h[axis];
                    p[a] = sa * h[a];
                    p[b] = sb * h[b];
                    p
                };
                let uv = |sa: f64, sb: f64| [(sa + 1.0) * h[a], (sb + 1.0) * h[b]];
                mesh.push_quad(
                    [corner(-1.0, -1.0), corner(1.0, -1.0), corner(1.0, 1.0), corner(-1.0, 1.0)],
                    n,
                    [uv(-1.0, -1.0), uv(1.0, -1.0), uv(1.0, 1.0), uv(-1.0, 1.0)],
                );
            }
        }
        mesh
    }

    /// A cylinder (or an `n`-sided prism for small `segments`) of `radius` along `+z` from
    /// `z = 0` to `z = length`, with both caps; smooth side normals.
    pub fn cylinder(radius: f64, length: f64, segments: usize) -> Self {
        Self::frustum(radius, radius, length, segments)
    }

    /// A cone of base `radius` at `z = 0` with its apex at `z = length`.
    pub fn cone(radius: f64, length: f64, segments: usize) -> Self {
        Self::frustum(radius, 0.0, length, segments)
    }

    /// A capped frustum: radius `r0` at `z = 0`, `r1` at `z = length`.
    pub fn frustum(r0: f64, r1: f64, length: f64, segments: usize) -> Self {
        let n = segments.max(3);
        let mut mesh = Mesh::default();
        let slope = (r0 - r1) / length.max(1e-9);
        for i in 0..=n {
            let a = std::f64::consts::TAU * i as f64 / n as f64;
            let (c, s) = (a.cos(), a.sin());
            let normal = Vector3::new(c, s, slope).normalize();
            for (r, z) in [(r0, 0.0), (r1, length)] {
                let p = Vector3::new(r * c, r * s, z);
                mesh.vertices.push(Vertex {
                    position: v3(p),
                    surface: v3(p),
                    uv: [(a * r0.max(r1)) as f32, z as f32],
                    normal: v3(normal),
                });
            }
        }
        for i in 0..n as u32 {
            let (a, b, c, d) = (2 * i, 2 * i + 1, 2 * i + 2, 2 * i + 3);
            mesh.triangles.push([a, c, b]);
            mesh.triangles.push([b, c, d]);
        }
        for (r, z, sign) in [(r0, 0.0, -1.0), (r1, length, 1.0)] {
            if r > 0.0 {
                mesh.append(&Self::disc(r, n).transformed(&nalgebra::Isometry3::from_parts(
                    nalgebra::Translation3::new(0.0, 0.0, z),
                    if sign > 0.0 {
                        nalgebra::UnitQuaternion::identity()
                    } else {
                        nalgebra::UnitQuaternion::from_euler_angles(std::f64::consts::PI, 0.0, 0.0)
                    },
                )));
            }
        }
        mesh
    }

    /// A capped cylinder of `radius` from `a` to `b` (object frame).
    pub fn tube(a: Vector3<f64>, b: Vector3<f64>, radius: f64, segments: usize) -> Self {
        let axis = b - a;
        let rotation = nalgebra::UnitQuaternion::rotation_between(&Vector3::z(), &axis)
            .unwrap_or_else(|| nalgebra::UnitQuaternion::from_euler_angles(std::f64::consts::PI, 0.0, 0.0));
        Self::cylinder(radius, axis.norm(), segments)
            .transformed(&nalgebra::Isometry3::from_parts(nalgebra::Translation3::from(a), rotation))
    }

    /// A flat disc of `radius` in the plane `z = 0`, normal `+z`.
    pub fn disc(radius: f64, segments: usize) -> Self {
        Self::ring(0.0, radius, segments)
    }

    /// A flat annulus between `inner` and `outer` radius in the plane `z = 0`, normal `+z`
    /// (a disc when `inner == 0`).
    pub fn ring(inner: f64, outer: f64, segments: usize) -> Self {
        let n = segments.max(3);
        let mut mesh = Mesh::default();
        let up = [0.0f32, 0.0, 1.0];
        for i in 0..=n {
            let a = std::f64::consts::TAU * i as f64 / n as f64;
            for r in [inner, outer] {
                let p = Vector3::new(r * a.cos(), r * a.sin(), 0.0);
                mesh.vertices.push(Vertex {
                    position: v3(p),
                    surface: v3(p),
                    uv: [p.x as f32, p.y as f32],
                    normal: up,
                });
            }
        }
        for i in 0..n as u32 {
            let (a, b, c, d) = (2 * i, 2 * i + 1, 2 * i + 2, 2 * i + 3);
            if inner > 0.0 {
                mesh.triangles.push([a, b, c]);
            }
            mesh.triangles.push([b, d, c]);
        }
        mesh
    }

    /// A flat `sx × sy` rectangle in the plane `z = 0` centred on the origin, split into
    /// `nx × ny` quads, normal `+z` (planes, walls, cloth at rest).
    pub fn grid(sx: f64, sy: f64, nx: usize, ny: usize) -> Self {
        let (nx, ny) = (nx.max(1), ny.max(1));
        let mut mesh = Mesh::default();
        for j in 0..=ny {
            for i in 0..=nx {
                let p = Vector3::new(sx * (i as f64 / nx as f64 - 0.5), sy * (j as f64 / ny as f64 - 0.5), 0.0);
                mesh.vertices.push(Vertex {
                    position: v3(p),
                    surface: v3(p),
                    uv: [(p.x + sx / 2.0) as f32, (p.y + sy / 2.0) as f32],
                    normal: [0.0, 0.0, 1.0],
                });
            }
        }
        let row = (nx + 1) as u32;
        for j in 0..ny as u32 {
            for i in 0..nx as u32 {
                let a = j * row + i;
                mesh.triangles.push([a, a + 1, a + row + 1]);
                mesh.triangles.push([a, a + row + 1, a + row]);
            }
        }
        mesh
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn builders_have_the_expected_counts_and_extent() {
        let b = Mesh::cuboid([0.1, 0.2, 0.3]);
        assert_eq!((b.vertices.len(), b.triangles.len()), (24, 12));
        let max_z = b.vertices.iter().map(|v| v.position[2]).fold(f32::MIN, f32::max);
        assert!((max_z - 0.15).abs() < 1e-6);
        let c = Mesh::cylinder(0.01, 0.1, 16);
        assert_eq!(c.triangles.len(), 2 * 16 + 2 * 16);
        let g = Mesh::grid(1.0, 1.0, 4, 3);
        assert_eq!((g.vertices.len(), g.triangles.len()), (20, 24));
        let cone = Mesh::cone(0.01, 0.02, 12);
        let apex = cone.vertices.iter().map(|v| v.position[2]).fold(f32::MIN, f32::max);
        assert!((apex - 0.02).abs() < 1e-6);
    }

    #[test]
    fn indices_are_in_range() {
        let mut m = Mesh::cuboid([1.0; 3]);
        m.append(&Mesh::ring(0.1, 0.2, 8));
        assert!(m.triangles.iter().flatten().all(|&i| (i as usize) < m.vertices.len()));
    }

    #[test]
    fn transform_moves_surface_with_position() {
        let pose = vgs_geometry::pose::from_xyz_rpy(1.0, 2.0, 3.0, 0.0, 0.0, 0.5);
        let m = Mesh::cuboid([0.1; 3]).transformed(&pose);
        assert!(m.vertices.iter().all(|v| v.position == v.surface));
        assert!((m.vertices[0].position[0] - 1.0).abs() < 0.1);
    }
}
