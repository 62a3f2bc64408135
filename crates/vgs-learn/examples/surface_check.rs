//! The surface check on the rendered scenes (`vgs_learn::mask::surface_is_new`): for each
//! task, how much of each test video's first frame the demo's dominant colours cover, against
//! what the video's own colours cover, and the check's answer.
//! `cargo run --release -p vgs-learn --example surface_check`
use vgs_learn::mask::{surface_is_new, NEW_SURFACE_COVERAGE_RATIO};
use vgs_learn::surface::{SurfaceColours, SURFACE_SHARE};
use vgs_sim::{build_scene, Demonstrator, SceneOptions, SceneSpec, Setting, Task};

/// The masking distance of `SurfaceMask::default()`.
const DISTANCE: f32 = 0.12;

fn first_frame(task: Task, who: Demonstrator, setting: Setting, seed: u64) -> image::RgbImage {
    let spec = SceneSpec { frames: 150, width: 640, height: 480, ..SceneSpec::new(task, who, setting, seed) };
    let frame = build_scene(&spec, &SceneOptions::default()).unwrap().render(0);
    image::RgbImage::from_raw(frame.width, frame.height, frame.rgb).unwrap()
}

fn main() {
    let mut videos: Vec<(Demonstrator, Setting, u64)> = Vec::new();
    videos.extend((11..16).map(|s| (Demonstrator::Human, Setting::Background, s)));
    videos.extend((21..26).map(|s| (Demonstrator::Human, Setting::RandomTarget, s)));
    for seed in [31, 32] {
        for setting in [Setting::RandomTarget, Setting::Background, Setting::Camera] {
            videos.push((Demonstrator::Human, setting, seed));
        }
    }
    videos.extend([61, 62].map(|s| (Demonstrator::Human, Setting::Illumination, s)));
    for (setting, seed) in
        [(Setting::RandomTarget, 31), (Setting::Camera, 41), (Setting::Occlusion, 51), (Setting::Illumination, 61)]
    {
        videos.push((Demonstrator::Robot, setting, seed));
    }
    println!("a new surface: the demo's colours cover < {NEW_SURFACE_COVERAGE_RATIO} of what the video's own cover");
    for task in [Task::Insertion, Task::Sorting, Task::Rim] {
        let demo = SurfaceColours::fit(&first_frame(task, Demonstrator::Human, Setting::Default, 1), SURFACE_SHARE);
        println!("{task:?}: the demo (seed 1) has {} dominant colours", demo.centres.len());
        for &(who, setting, seed) in &videos {
            let image = first_frame(task, who, setting, seed);
            let own = SurfaceColours::fit(&image, SURFACE_SHARE);
            let (by_demo, by_own) = (demo.coverage(&image, DISTANCE), own.coverage(&image, DISTANCE));
            let chroma: Vec<String> = [0.01f32, 0.02, 0.03]
                .iter()
                .map(|&d| {
                    let (a, b) = (demo.chroma_coverage(&image, d), own.chroma_coverage(&image, d));
                    format!("{d}: {:.2}", a / b.max(1e-6))
                })
                .collect();
            println!(
                "  {who:?} {setting} {seed}: covered by the demo's colours {by_demo:.3}, by its own {by_own:.3} (ratio {:.2}; chromaticity ratios {}); new surface: {:?}",
                by_demo / by_own.max(1e-6),
                chroma.join(", "),
                surface_is_new(&demo, &own, &image)
            );
        }
    }
}
