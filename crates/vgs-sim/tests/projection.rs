//! The rasterizer against the camera model: vertices land where `K·pose·X` says, and surface
//! coordinates round-trip pixel → 3-D point → pixel.

use std::sync::Arc;

use nalgebra::{Matrix3x4, Point3, Vector3, Vector4};
use vgs_geometry::{Camera, Intrinsics};
use vgs_sim::raster::texture::noise_texture;
use vgs_sim::raster::{render, DrawItem, Lighting, Material, Mesh, RenderedImage};

fn camera() -> Camera {
    Camera::look_at(
        Intrinsics::from_hfov(640, 480, 55f64.to_radians()),
        Point3::new(0.05, -0.45, 0.35),
        Point3::new(0.0, 0.02, 0.0),
        Vector3::z(),
    )
    .unwrap()
}

/// `K · [R | t] · X`, dehomogenised, written out independently of `Camera::project`.
fn k_pose_x(camera: &Camera, x: &Point3<f64>) -> (f64, f64) {
    let m = camera.world_to_camera.to_homogeneous();
    let rt = Matrix3x4::from_fn(|r, c| m[(r, c)]);
    let p = camera.intrinsics.matrix() * rt * Vector4::new(x.x, x.y, x.z, 1.0);
    (p.x / p.z, p.y / p.z)
}

fn scene_image(camera: &Camera, pose: nalgebra::Isometry3<f64>) -> (RenderedImage, Mesh) {
    let mesh = Mesh::grid(0.3, 0.2, 6, 4);
    let material = Material::new(Arc::new(noise_texture(64, 4, [0.2; 3], [0.9; 3], 3)), 5.0);
    let items = [DrawItem { object_id: 1, mesh: &mesh, pose, material: &material, regions: &[] }];
    (render(camera, &items, &Lighting::default(), 640, 480, 0), mesh)
}

fn surface_at(image: &RenderedImage, x: i64, y: i64) -> Option<Vector3<f64>> {
    let i = image.index(x, y)?;
    (image.object_id[i] == 1).then(|| {
        let s = image.surface[i];
        Vector3::new(s[0] as f64, s[1] as f64, s[2] as f64)
    })
}

#[test]
fn mesh_vertices_land_at_k_pose_x() {
    let cam = camera();
    let pose = vgs_geometry::pose::from_xyz_rpy(0.01, 0.03, 0.02, 0.1, -0.05, 0.3);
    let (image, mesh) = scene_image(&cam, pose);
    let mut checked = 0;
    // Interior vertices of the grid: locate each one in the image from the rendered surface
    // coordinates (nearest pixel, then one Newton step with the local Jacobian), and compare
    // with the independent projection.
    for v in mesh.vertices.iter().filter(|v| v.position[0].abs() < 0.14 && v.position[1].abs() < 0.09) {
        let x = Vector3::new(v.position[0] as f64, v.position[1] as f64, v.position[2] as f64);
        let (u, w) = k_pose_x(&cam, &(pose * Point3::from(x)));
        let (px, py) = (u.floor() as i64, w.floor() as i64);
        let (Some(s), Some(sx), Some(sy)) =
            (surface_at(&image, px, py), surface_at(&image, px + 1, py), surface_at(&image, px, py + 1))
        else {
            continue;
        };
        // The grid is flat (z = 0): solve the 2×2 system in its plane.
        let j = nalgebra::Matrix2::new(sx.x - s.x, sy.x - s.x, sx.y - s.y, sy.y - s.y);
        let Some(inv) = j.try_inverse() else { continue };
        let d = inv * nalgebra::Vector2::new(x.x - s.x, x.y - s.y);
        let (found_u, found_v) = (px as f64 + 0.5 + d.x, py as f64 + 0.5 + d.y);
        assert!(
            (found_u - u).abs() < 0.5 && (found_v - w).abs() < 0.5,
            "vertex {x:?}: rendered at ({found_u:.3}, {found_v:.3}), K·pose·X = ({u:.3}, {w:.3})"
        );
        checked += 1;
    }
    assert!(checked >= 10, "only {checked} vertices checked");
}

#[test]
fn surface_coordinates_round_trip() {
    let cam = camera();
    let pose = vgs_geometry::pose::from_xyz_rpy(-0.02, 0.0, 0.01, -0.2, 0.1, -0.4);
    let (image, _) = scene_image(&cam, pose);
    let mut worst: f64 = 0.0;
    let mut count = 0;
    for y in (0..480).step_by(7) {
        for x in (0..640).step_by(7) {
            let Some(s) = surface_at(&image, x, y) else { continue };
            let p = cam.project(&(pose * Point3::from(s))).unwrap();
            worst = worst.max((p.x - (x as f64 + 0.5)).hypot(p.y - (y as f64 + 0.5)));
            count += 1;
        }
    }
    assert!(count > 500, "only {count} pixels on the object");
    assert!(worst < 0.5, "worst round trip {worst} px");
}

#[test]
fn nearer_surfaces_hide_farther_ones() {
    let cam = camera();
    let near = Mesh::cuboid([0.05, 0.05, 0.05]);
    let far = Mesh::grid(0.5, 0.5, 1, 1);
    let material = Material::new(Arc::new(vgs_sim::raster::Texture::solid([0.5; 3])), 1.0);
    let items = [
        DrawItem {
            object_id: 2,
            mesh: &near,
            pose: nalgebra::Isometry3::translation(0.0, 0.02, 0.03),
            material: &material,
            regions: &[],
        },
        DrawItem { object_id: 1, mesh: &far, pose: nalgebra::Isometry3::identity(), material: &material, regions: &[] },
    ];
    let image = render(&cam, &items, &Lighting::default(), 640, 480, 0);
    let centre = cam.project(&Point3::new(0.0, 0.02, 0.03)).unwrap();
    let i = image.index(centre.x as i64, centre.y as i64).unwrap();
    assert_eq!(image.object_id[i], 2);
    let corner = cam.project(&Point3::new(0.2, 0.2, 0.0)).unwrap();
    let i = image.index(corner.x as i64, corner.y as i64).unwrap();
    assert_eq!(image.object_id[i], 1);
    assert!(image.depth[i] > 0.3 && image.depth[i] < 1.5);
}
