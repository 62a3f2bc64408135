//! The synthetic world's promises: determinism, ground truth, settings, closing
//! demonstrations, distinct demonstrators.

use vgs_sim::raster::RenderedImage;
use vgs_sim::truth::frame_truth;
use vgs_sim::world::VISIBILITY_WINDOW_PX;
use vgs_sim::{build_scene, Demonstrator, Scene, SceneOptions, SceneSpec, Setting, Task};

fn scene(task: Task, demonstrator: Demonstrator, setting: Setting, seed: u64, frames: u32, size: (u32, u32)) -> Scene {
    let spec = SceneSpec { frames, width: size.0, height: size.1, ..SceneSpec::new(task, demonstrator, setting, seed) };
    build_scene(&spec, &SceneOptions::default()).unwrap()
}

fn full(task: Task, demonstrator: Demonstrator, setting: Setting, seed: u64) -> Scene {
    scene(task, demonstrator, setting, seed, 150, (640, 480))
}

#[test]
fn same_spec_same_bytes_different_seed_differs() {
    let a = scene(Task::Insertion, Demonstrator::Human, Setting::Occlusion, 5, 20, (160, 120));
    let b = scene(Task::Insertion, Demonstrator::Human, Setting::Occlusion, 5, 20, (160, 120));
    let c = scene(Task::Insertion, Demonstrator::Human, Setting::Occlusion, 6, 20, (160, 120));
    for f in [0, 9, 19] {
        let (ia, ib, ic) = (a.render(f), b.render(f), c.render(f));
        assert_eq!(ia.rgb, ib.rgb);
        assert_eq!(ia.label, ib.label);
        assert_eq!(frame_truth(&a, f, &ia), frame_truth(&b, f, &ib));
        assert_ne!(ia.rgb, ic.rgb);
    }
}

#[test]
fn dataset_files_are_byte_identical_across_runs() {
    let dirs = [tempfile::tempdir().unwrap(), tempfile::tempdir().unwrap()];
    for d in &dirs {
        let s = scene(Task::Folding, Demonstrator::Robot, Setting::Camera, 3, 8, (128, 96));
        vgs_sim::dataset::write_dataset(&s, d.path(), true, &|| {}).unwrap();
    }
    for rel in ["truth.json", "truth.jsonl", "frames/000004.png", "truth/parts/000007.png", "preview.gif"] {
        let a = std::fs::read(dirs[0].path().join(rel)).unwrap();
        let b = std::fs::read(dirs[1].path().join(rel)).unwrap();
        assert!(!a.is_empty() && a == b, "{rel} differs");
    }
    // The truth files name what the contract says.
    let truth: serde_json::Value =
        serde_json::from_slice(&std::fs::read(dirs[0].path().join("truth.json")).unwrap()).unwrap();
    for key in
        ["task", "demonstrator", "setting", "seed", "frames", "width", "height", "labels", "tolerance_px", "kernels"]
    {
        assert!(truth.get(key).is_some(), "truth.json lacks {key}");
    }
    let line = std::fs::read_to_string(dirs[0].path().join("truth.jsonl")).unwrap();
    let first: serde_json::Value = serde_json::from_str(line.lines().next().unwrap()).unwrap();
    assert_eq!(first["frame"], 0);
    assert!(first["roles"]["cloth.corner"]["points"][0].as_array().unwrap().len() == 2);
    assert_eq!(first["camera"]["K"].as_array().unwrap().len(), 3);
    assert_eq!(first["camera"]["pose"].as_array().unwrap().len(), 4);
    assert!(first["objects"]["cloth"].is_array());
}

/// Whether any pixel in the visibility window around `p` carries `label`.
fn label_near(image: &RenderedImage, p: [f64; 2], label: u8) -> bool {
    let (cx, cy) = (p[0].floor() as i64, p[1].floor() as i64);
    (-VISIBILITY_WINDOW_PX..=VISIBILITY_WINDOW_PX).any(|dy| {
        (-VISIBILITY_WINDOW_PX..=VISIBILITY_WINDOW_PX)
            .any(|dx| image.index(cx + dx, cy + dy).is_some_and(|i| image.label[i] == label))
    })
}

#[test]
fn visible_role_points_carry_their_labels_on_every_task() {
    for &task in Task::ALL {
        let s = scene(task, Demonstrator::Human, Setting::Default, 11, 40, (640, 480));
        let mut visible_points = 0;
        let mut total_points = 0;
        for f in (0..40).step_by(3) {
            let image = s.render(f);
            let truth = frame_truth(&s, f, &image);
            for role in &s.roles {
                let view = &truth.roles[&role.name];
                for (p, &vis) in view.points.iter().zip(&view.points_visible) {
                    total_points += 1;
                    if vis {
                        visible_points += 1;
                        assert!(
                            label_near(&image, *p, role.label),
                            "{task} frame {f}: {} at {p:?} is visible but unlabelled",
                            role.name
                        );
                    }
                }
            }
        }
        let fraction = visible_points as f64 / total_points as f64;
        assert!(fraction > 0.7, "{task}: only {:.0} % of role points visible in the default setting", 100.0 * fraction);
    }
}

#[test]
fn occlusion_hides_role_points_for_a_stretch() {
    for task in [Task::Sorting, Task::Screw] {
        let occluded = full(task, Demonstrator::Robot, Setting::Occlusion, 2);
        let plain = full(task, Demonstrator::Robot, Setting::Default, 2);
        // The kernel's own roles (an alternative, such as a block's back corner, may always be hidden).
        let names = &occluded.kernels[0].roles;
        let (mut run, mut longest) = (0, 0);
        for f in 60..130 {
            let (a, b) = (frame_truth(&occluded, f, &occluded.render(f)), frame_truth(&plain, f, &plain.render(f)));
            let hidden = names.iter().any(|n| !a.roles[n].visible);
            let shown = names.iter().all(|n| b.roles[n].visible);
            run = if hidden && shown { run + 1 } else { 0 };
            longest = longest.max(run);
        }
        assert!(longest >= 5, "{task}: the occluder hid role points for only {longest} consecutive frames");
    }
}

#[test]
fn out_of_view_takes_the_object_out_of_the_frame_and_back() {
    for task in [Task::Sorting, Task::Insertion, Task::Folding] {
        let s = full(task, Demonstrator::Human, Setting::OutOfView, 4);
        let carried = s.roles[0].object as u16 + 1;
        let present: Vec<bool> = (0..150).step_by(2).map(|f| s.render(f).object_id.contains(&carried)).collect();
        let first_absent = present.iter().position(|&p| !p);
        assert!(present[0], "{task}: object not in view at the start");
        assert!(first_absent.is_some(), "{task}: object never left the frame");
        assert!(present[first_absent.unwrap()..].contains(&true), "{task}: object never came back");
        assert!(*present.last().unwrap(), "{task}: object not in view at the end");
    }
}

#[test]
fn camera_setting_changes_k_pose() {
    let a = full(Task::Sorting, Demonstrator::Human, Setting::Default, 9);
    let b = full(Task::Sorting, Demonstrator::Human, Setting::Camera, 9);
    let pa = a.camera.intrinsics.matrix() * a.camera.world_to_camera.to_homogeneous().fixed_view::<3, 4>(0, 0);
    let pb = b.camera.intrinsics.matrix() * b.camera.world_to_camera.to_homogeneous().fixed_view::<3, 4>(0, 0);
    assert!((pa - pb).norm() > 1.0, "K·pose barely moved");
    // The same world point lands somewhere else.
    let x = nalgebra::Point3::new(0.0, 0.05, 0.0);
    let (ua, ub) = (a.camera.project(&x).unwrap(), b.camera.project(&x).unwrap());
    assert!((ua - ub).norm() > 5.0);
}

#[test]
fn illumination_changes_mean_brightness_by_a_fifth() {
    for task in [Task::Sorting, Task::Rim] {
        let a = full(task, Demonstrator::Human, Setting::Default, 1).render(100).mean_brightness();
        let b = full(task, Demonstrator::Human, Setting::Illumination, 1).render(100).mean_brightness();
        assert!((b - a).abs() / a >= 0.2, "{task}: brightness {a:.1} → {b:.1}");
    }
}

#[test]
fn background_setting_changes_the_table() {
    let a = full(Task::Screw, Demonstrator::Human, Setting::Default, 3).render(0);
    let b = full(Task::Screw, Demonstrator::Human, Setting::Background, 3).render(0);
    // Bottom-left corner: table only.
    let i = (470 * 640 + 10) * 3;
    let diff: i32 = (0..3).map(|k| (a.rgb[i + k] as i32 - b.rgb[i + k] as i32).abs()).sum();
    assert!(diff > 30, "table colour barely changed: {diff}");
}

#[test]
fn random_target_moves_the_target() {
    let a = full(Task::Sorting, Demonstrator::Human, Setting::Default, 8);
    let b = full(Task::Sorting, Demonstrator::Human, Setting::RandomTarget, 8);
    let goal = |s: &Scene| s.role_pixels(&s.roles[1], 149.0)[0];
    assert!((goal(&a) - goal(&b)).norm() > 10.0);
}

#[test]
fn sorting_lists_the_other_block_corners_as_alternatives() {
    let s = scene(Task::Sorting, Demonstrator::Human, Setting::Default, 1, 4, (64, 48));
    let kernel = &s.kernels[0];
    assert_eq!(kernel.roles, ["block.corner", "slot.corner"]);
    assert_eq!(kernel.alternatives.len(), 3);
    let truth = vgs_sim::truth::scene_truth(&s);
    assert_eq!(truth.kernels[0].alternatives, kernel.alternatives);
    assert_eq!(truth.labels.len(), 8, "four block corners and four slot corners, each its own label");
    let insertion =
        vgs_sim::truth::scene_truth(&scene(Task::Insertion, Demonstrator::Human, Setting::Default, 1, 4, (64, 48)));
    assert!(insertion.kernels.iter().all(|k| k.alternatives.is_empty()));
    let json = serde_json::to_string(&insertion.kernels[0]).unwrap();
    assert!(!json.contains("alternatives"), "left out when empty: {json}");
}

/// Edge's tip starts well away from the edge's line in the image (it began 21 px from it
/// until session 5, so the demonstration's p2l error hardly changed).
#[test]
fn edge_starts_far_from_the_line() {
    for seed in [0, 1, 2] {
        let s = full(Task::Edge, Demonstrator::Human, Setting::Default, seed);
        let start = s.kernel_error(0, 0.0).unwrap().norm();
        assert!(start > 50.0, "seed {seed}: the tip starts {start:.1} px from the edge's line");
    }
}

#[test]
fn every_demonstration_closes_its_constraints() {
    for &task in Task::ALL {
        for &who in Demonstrator::ALL {
            for seed in [0, 1] {
                let s = full(task, who, Setting::Default, seed);
                for (k, kernel) in s.kernels.iter().enumerate() {
                    let start = s.kernel_error(k, 0.0).unwrap().norm();
                    let end = s.kernel_error(k, 149.0).unwrap().norm();
                    assert!(end < 3.0, "{task}/{who}/{seed} {}: final error {end:.2} px", kernel.kind);
                    assert!(end * 5.0 <= start, "{task}/{who}/{seed} {}: {start:.1} → {end:.2} px", kernel.kind);
                    // An alternative states the same task: its roles close as well.
                    for names in &kernel.alternatives {
                        let pixel = |name: &String, t: f64| {
                            let role = s.roles.iter().find(|r| &r.name == name).unwrap();
                            s.role_pixels(role, t)[0]
                        };
                        let gap = |t: f64| (pixel(&names[0], t) - pixel(&names[1], t)).norm();
                        assert!(gap(149.0) < 3.0, "{task}/{who}/{seed} {names:?}: final error {:.2} px", gap(149.0));
                        assert!(gap(149.0) * 5.0 <= gap(0.0), "{task}/{who}/{seed} {names:?}");
                    }
                }
            }
        }
    }
}

#[test]
fn human_error_curves_go_up_somewhere_and_mostly_fall() {
    for &task in Task::ALL {
        let human = full(task, Demonstrator::Human, Setting::Default, 2);
        let curve: Vec<f64> = (0..150).map(|f| human.kernel_error(0, f as f64).unwrap().norm()).collect();
        let rises = curve.windows(2).filter(|w| w[1] > w[0] + 0.05).count();
        assert!(rises > 0, "{task}: the human's error never goes up");
        let falls = curve.windows(2).filter(|w| w[1] < w[0] - 0.05).count();
        assert!(falls > rises, "{task}: the human's error does not mostly fall");
    }
}

/// Mean colour of the pixels showing any of the named objects.
fn mean_colour(s: &Scene, image: &RenderedImage, names: &[&str]) -> [f64; 3] {
    let ids: Vec<u16> = names.iter().filter_map(|n| s.object_index(n)).map(|i| i as u16 + 1).collect();
    let mut sum = [0.0; 3];
    let mut n = 0.0;
    for (i, id) in image.object_id.iter().enumerate() {
        if ids.contains(id) {
            for (acc, &byte) in sum.iter_mut().zip(&image.rgb[3 * i..3 * i + 3]) {
                *acc += byte as f64;
            }
            n += 1.0;
        }
    }
    assert!(n > 100.0, "demonstrator barely visible ({n} pixels)");
    sum.map(|c| c / n)
}

#[test]
fn human_and_robot_look_different() {
    for task in [Task::Sorting, Task::Edge] {
        let h = full(task, Demonstrator::Human, Setting::Default, 5);
        let r = full(task, Demonstrator::Robot, Setting::Default, 5);
        let ch = mean_colour(&h, &h.render(60), &["hand", "sleeve"]);
        let cr = mean_colour(&r, &r.render(60), &["gripper", "jaws", "arm_upper", "arm_fore"]);
        let d: f64 = (0..3).map(|k| (ch[k] - cr[k]).abs()).sum();
        assert!(d > 40.0, "{task}: human {ch:?} vs robot {cr:?}");
    }
}
