//! Prints the front-end coverage of every task (the numbers of the crate docs' table).
//!
//! `cargo run --release -p vgs-eval --example coverage_report -- [--frames 75] [--seed 1]
//!  [--fast T] [--n N] [--nms R] [--lines points|segments] [--line-min L] [--max-lines M] [--line-gradient G] [--line-density D] [--cap] [--conics points|ellipses] [--tasks a,b] [--setting S] [--robot]`
//! (`--cap`: the front end's default candidate cap instead of none)

use vgs_eval::{scene_coverage, ConicSource, CoverageConfig, LineSource};
use vgs_sim::{build_scene, Demonstrator, SceneOptions, SceneSpec, Setting, Task};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let value = |flag: &str| args.iter().position(|a| a == flag).and_then(|i| args.get(i + 1)).cloned();
    let frames: u32 = value("--frames").map_or(Ok(75), |s| s.parse())?;
    let seed: u64 = value("--seed").map_or(Ok(1), |s| s.parse())?;
    let setting: Setting = value("--setting").map_or(Ok(Setting::Default), |s| s.parse())?;
    let demonstrator = if args.iter().any(|a| a == "--robot") { Demonstrator::Robot } else { Demonstrator::Human };
    let mut config = CoverageConfig::default();
    if let Some(t) = value("--fast") {
        config.detector.fast_threshold = t.parse()?;
    }
    if let Some(n) = value("--n") {
        config.detector.max_keypoints = n.parse()?;
    }
    if let Some(r) = value("--nms") {
        config.detector.nms_radius = r.parse()?;
    }
    if let Some(l) = value("--line-min") {
        config.lines.min_length = l.parse()?;
    }
    if let Some(m) = value("--max-lines") {
        config.lines.max_lines = m.parse()?;
    }
    if let Some(g) = value("--line-gradient") {
        config.lines.min_gradient = g.parse()?;
    }
    if let Some(d) = value("--line-density") {
        config.lines.min_density = d.parse()?;
    }
    if args.iter().any(|a| a == "--cap") {
        config.candidates = vgs_geometry::CandidateConfig::default();
    }
    match value("--lines").as_deref() {
        Some("points") => config.line_source = LineSource::Points,
        Some("segments") => config.line_source = LineSource::Segments,
        _ => {}
    }
    match value("--conics").as_deref() {
        Some("points") => config.conic_source = ConicSource::Points,
        Some("ellipses") => config.conic_source = ConicSource::Ellipses,
        _ => {}
    }
    let tasks: Vec<Task> = match value("--tasks") {
        Some(list) => list.split(',').map(|t| t.parse()).collect::<Result<_, _>>()?,
        None => Task::ALL.to_vec(),
    };
    for task in tasks {
        let spec = SceneSpec { frames, ..SceneSpec::new(task, demonstrator, setting, seed) };
        let scene = build_scene(&spec, &SceneOptions::default())?;
        let coverage = scene_coverage(&scene, &config)?;
        for k in &coverage.kernels {
            println!(
                "{:<10} {} {:>3}/{:<3} = {:>6.1} %  missed {:?}",
                task.name(),
                k.kind,
                k.covered_frames,
                k.visible_frames,
                100.0 * k.fraction().unwrap_or(f64::NAN),
                k.missed_frames
            );
        }
    }
    Ok(())
}
