//! `vgs features`: what the front-end sees on a user's own video, before any training.

use std::path::PathBuf;

use anyhow::{Context, Result};
use clap::Args;
use vgs_vision::{features, FeaturesConfig};

#[derive(Args, Debug)]
pub struct FeaturesArgs {
    /// A video file (MP4, AVI, … through ffmpeg), an animated GIF or a directory of frames.
    input: PathBuf,
    /// Keypoints kept per frame (top-N by corner response).
    #[arg(long, default_value_t = 60)]
    n: usize,
    /// Also detect line segments (for the line-to-line kernel).
    #[arg(long)]
    lines: bool,
    /// Detect keypoints on colour (luma and the two opponent-colour channels), which also
    /// finds corners between surfaces of one brightness and different hue (`DetectorConfig::colour`).
    #[arg(long)]
    colour: bool,
    /// Use every k-th frame.
    #[arg(long, default_value_t = 1)]
    stride: usize,
    /// Resize frames to WxH before detection.
    #[arg(long)]
    resize: Option<String>,
    /// Output directory (keypoints.jsonl, overlay.gif).
    #[arg(long)]
    out: PathBuf,
}

pub fn run(args: FeaturesArgs) -> Result<()> {
    if args.n == 0 || args.n > 10_000 {
        anyhow::bail!("--n must be between 1 and 10000, got {}", args.n);
    }
    if args.stride == 0 {
        anyhow::bail!("--stride must be at least 1");
    }
    let mut config = FeaturesConfig::default();
    config.detector.max_keypoints = args.n;
    config.detector.colour = args.colour;
    config.source.stride = args.stride;
    config.source.resize = args.resize.as_deref().map(vgs_sim::spec::parse_size).transpose()?;
    if !args.lines {
        config.lines = None;
    }
    std::fs::create_dir_all(&args.out).with_context(|| format!("creating {}", args.out.display()))?;
    let bar = crate::progress::bar(0, "features");
    let summary = features(&args.input, &config, &args.out, |p| {
        if let Some(total) = p.frames_total {
            bar.set_length(total as u64);
        }
        bar.set_position(p.frames_done as u64);
    })
    .with_context(|| format!("reading {}", args.input.display()))?;
    bar.finish_and_clear();
    println!(
        "{} frames, {} keypoints, {} line segments → {}",
        summary.frames,
        summary.keypoints,
        summary.lines,
        summary.keypoints_path.display()
    );
    Ok(())
}
