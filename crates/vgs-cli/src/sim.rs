//! `vgs sim`: render one demonstration.

use std::path::PathBuf;

use anyhow::{Context, Result};
use clap::Args;
use vgs_sim::{build_scene, dataset, spec, Demonstrator, SceneOptions, SceneSpec, Setting, Task};

#[derive(Args, Debug)]
pub struct SimArgs {
    /// Task: sorting, insertion, folding, screw, edge, rim.
    #[arg(long, default_value = "sorting")]
    task: String,
    /// Demonstrator: human or robot.
    #[arg(long, default_value = "human")]
    demonstrator: String,
    /// Setting: default, background, random-target, camera, occlusion, out-of-view, illumination.
    #[arg(long, default_value = "default")]
    setting: String,
    /// Seed of every random choice.
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// Number of frames.
    #[arg(long, default_value_t = 150)]
    frames: u32,
    /// Image size, WxH.
    #[arg(long, default_value = "640x480")]
    size: String,
    /// A PNG/JPEG to use as the table texture.
    #[arg(long)]
    table_image: Option<PathBuf>,
    /// Sub-frame renders averaged per frame (motion blur); 1 = none.
    #[arg(long, default_value_t = 1)]
    motion_blur: u32,
    /// Output directory.
    #[arg(long)]
    out: PathBuf,
    /// Overwrite a non-empty output directory.
    #[arg(long)]
    force: bool,
}

/// Parses the names and size into a spec (one clear error per bad argument).
pub fn parse_spec(
    task: &str,
    demonstrator: &str,
    setting: &str,
    seed: u64,
    frames: u32,
    size: &str,
) -> Result<SceneSpec> {
    let (width, height) = spec::parse_size(size)?;
    let spec = SceneSpec {
        task: task.parse::<Task>()?,
        demonstrator: demonstrator.parse::<Demonstrator>()?,
        setting: setting.parse::<Setting>()?,
        seed,
        frames,
        width,
        height,
    };
    spec.validate()?;
    Ok(spec)
}

pub fn run(args: SimArgs) -> Result<()> {
    let spec = parse_spec(&args.task, &args.demonstrator, &args.setting, args.seed, args.frames, &args.size)?;
    if args.motion_blur == 0 || args.motion_blur > 64 {
        anyhow::bail!("--motion-blur must be between 1 and 64, got {}", args.motion_blur);
    }
    let options = SceneOptions { table_image: args.table_image.clone(), motion_blur_samples: args.motion_blur };
    let scene = build_scene(&spec, &options)?;
    let bar = crate::progress::bar(spec.frames as u64, "rendering");
    let summary = dataset::write_dataset(&scene, &args.out, args.force, &|| bar.inc(1))
        .with_context(|| format!("writing {}", args.out.display()))?;
    bar.finish_and_clear();
    println!(
        "wrote {} frames of {} / {} / {} (seed {}) to {}",
        summary.frames,
        spec.task,
        spec.demonstrator,
        spec.setting,
        spec.seed,
        summary.dir.display()
    );
    Ok(())
}
