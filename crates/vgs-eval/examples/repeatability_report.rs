//! Prints keypoint repeatability per task under the camera and illumination settings (the
//! numbers of the crate docs' table).
//!
//! `cargo run --release -p vgs-eval --example repeatability_report -- [frames 96] [seed 1] [stride 6]`

use vgs_eval::{repeatability, RepeatabilityConfig};
use vgs_sim::{build_scene, Demonstrator, SceneOptions, SceneSpec, Setting, Task};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().collect();
    let frames: u32 = args.get(1).map_or(Ok(96), |s| s.parse())?;
    let seed: u64 = args.get(2).map_or(Ok(1), |s| s.parse())?;
    let stride: u32 = args.get(3).map_or(Ok(6), |s| s.parse())?;
    let config = RepeatabilityConfig { frame_stride: stride, ..RepeatabilityConfig::default() };
    println!("| task | camera | illumination |\n|---|---|---|");
    for &task in Task::ALL {
        let build = |setting| {
            let spec = SceneSpec { frames, ..SceneSpec::new(task, Demonstrator::Human, setting, seed) };
            build_scene(&spec, &SceneOptions::default())
        };
        let reference = build(Setting::Default)?;
        let mut cells = Vec::new();
        for setting in [Setting::Camera, Setting::Illumination] {
            let r = repeatability(&reference, &build(setting)?, &config)?;
            cells.push(format!("{:.2} ({}/{})", r.fraction().unwrap_or(f64::NAN), r.repeated, r.visible));
        }
        println!("| {} | {} |", task.name(), cells.join(" | "));
    }
    Ok(())
}
