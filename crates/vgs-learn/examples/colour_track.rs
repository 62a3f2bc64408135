//! Diagnostic: how far grey and colour KLT follow the truth's role points.
//! For every visible point role of the demo's first frame, tracks it frame by frame with the
//! grey pyramid and with the colour one (`Pyramid::colour`) and prints, every `STEP` frames,
//! each track's distance from the role's true position (`lost@t` once KLT loses it).
//! `cargo run --release -p vgs-learn --example colour_track -- [task] [setting]` (`SEED`, default 1;
//! `MAXRES=r`, the tracker's residual limit, default 0.08).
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
                p = (out.x, out.y);
                if t % step == 0 {
                    let q = &truths[t].roles[role].points[0];
                    let d = ((p.0 as f64 - q[0]).hypot(p.1 as f64 - q[1])) as f32;
                    line += &format!(" {d:5.1}");
                }
            }
            if let Some(t) = lost {
                line += &format!(" lost@{t}");
            }
            println!("{line}");
        }
    }
}
