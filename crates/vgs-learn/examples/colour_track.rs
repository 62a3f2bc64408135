//! Diagnostic: how far grey and colour KLT follow the truth's role points.
//! For every visible point role of the demo's first frame, tracks it frame by frame with the
//! grey pyramid and with the colour one (`Pyramid::colour`) and prints, every `STEP` frames,
//! each track's distance from the role's true position (`lost@t` once KLT loses it).
//! `cargo run --release -p vgs-learn --example colour_track -- [task] [setting]` (`SEED`, default 1;
//! `MAXRES=r`, the tracker's residual limit, default 0.08; `SNAP=r`: after each step the
//! nearest detection of the learner's detector (N 60, on colour for the colour tracks)
//! within `r` px replaces KLT's estimate; `TRACE=role`: that role's track frame by frame).
#[path = "../tests/common/mod.rs"]
mod common;
use vgs_sim::{build_scene, truth, Demonstrator, SceneOptions, SceneSpec, Setting, Task};
use vgs_vision::klt::{track_points, KltConfig, Pyramid};

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let task: Task = args.first().map(|s| s.parse().unwrap()).unwrap_or(Task::Sorting);
    let setting: Setting = args.get(1).map(|s| s.parse().unwrap()).unwrap_or(Setting::Default);
    let spec = SceneSpec {
        frames: 150,
        width: 640,
        height: 480,
        ..SceneSpec::new(task, Demonstrator::Human, setting, common::env("SEED", 1))
    };
    let scene = build_scene(&spec, &SceneOptions::default()).unwrap();
    // MAXRES=r: KltConfig::max_residual (default 0.08).
    let klt = KltConfig { max_residual: common::env("MAXRES", 0.08f32), ..KltConfig::default() };
    let step = common::env("STEP", 10usize);
    let renders: Vec<_> = (0..spec.frames).map(|f| scene.render(f)).collect();
    let truths: Vec<_> = renders.iter().enumerate().map(|(f, r)| truth::frame_truth(&scene, f as u32, r)).collect();
    let images: Vec<image::RgbImage> =
        renders.iter().map(|r| image::RgbImage::from_raw(r.width, r.height, r.rgb.clone()).unwrap()).collect();
    // SNAP=r: after each step a detection (the learner's detector, colour as the tracker, N 60)
    // within r px of KLT's estimate replaces it.
    let snap = common::env("SNAP", 0.0f32);
    let mut detections: Vec<Vec<Vec<(f32, f32)>>> = Vec::new();
    for colour in [false, true] {
        let config = vgs_vision::DetectorConfig { colour, max_keypoints: 60, ..Default::default() };
        let mut detector = vgs_vision::KeypointDetector::new(config).unwrap();
        detections.push(if snap > 0.0 {
            images.iter().map(|i| detector.detect(i).iter().map(|k| (k.x, k.y)).collect()).collect()
        } else {
            vec![Vec::new(); images.len()]
        });
    }
    for (name, colour) in [("grey", false), ("colour", true)] {
        let pyramids: Vec<Pyramid> = images
            .iter()
            .map(|i| {
                if colour {
                    Pyramid::colour(i, klt.levels)
                } else {
                    Pyramid::new(&vgs_vision::gray::to_gray(i), klt.levels)
                }
            })
            .collect();
        let mut roles: Vec<&String> = truths[0].roles.keys().collect();
        roles.sort();
        for role in roles {
            let r0 = &truths[0].roles[role];
            if r0.kind != "point" || !r0.visible {
                continue;
            }
            let mut p = (r0.points[0][0] as f32, r0.points[0][1] as f32);
            let mut line = format!("{name:6} {role:16}");
            let mut lost = None;
            for t in 1..images.len() {
                let out = track_points(&pyramids[t - 1], &pyramids[t], &[p], &klt)[0];
                if !out.is_tracked() {
                    lost = Some(t);
                    break;
                }
                if std::env::var("TRACE").is_ok_and(|r| &r == role) {
                    let q = &truths[t].roles[role].points[0];
                    let (x, y, r) = (out.x, out.y, out.residual);
                    println!("{name} {t} track ({x:.1}, {y:.1}) truth ({:.1}, {:.1}) residual {r:.3}", q[0], q[1]);
                }
                p = (out.x, out.y);
                let nearest = detections[usize::from(colour)][t]
                    .iter()
                    .map(|&(dx, dy)| ((dx - p.0).hypot(dy - p.1), (dx, dy)))
                    .filter(|(d, _)| *d <= snap)
                    .min_by(|a, b| a.0.total_cmp(&b.0));
                if let Some((_, q)) = nearest {
                    p = q;
                }
                if t % step == 0 {
                    let q = &truths[t].roles[role].points[0];
                    let d = ((p.0 as f64 - q[0]).hypot(p.1 as f64 - q[1])) as f32;
                    line += &format!(" {d:5.1}");
                }
            }
            if let Some(t) = lost {
                let q = &truths[t - 1].roles[role].points[0];
                let d = ((p.0 as f64 - q[0]).hypot(p.1 as f64 - q[1])) as f32;
                line += &format!(" lost@{t} ({d:.1} px before)");
            }
            println!("{line}");
        }
    }
}
