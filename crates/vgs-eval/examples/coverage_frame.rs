//! Draws what the coverage measurement sees in one frame: role regions tinted (label colour),
//! keypoints (yellow if near a role region, red otherwise), line segments (cyan), and the true
//! role points (white rings); optionally crops and enlarges around a point.
//!
//! `cargo run --release -p vgs-eval --example coverage_frame -- TASK FRAME OUT.png [frames] [seed] [setting] [cx cy half zoom]`
//! with the detector settings taken from `VGS_FAST`, `VGS_NMS`, `VGS_N` when set.

use image::{imageops, Rgb};
use vgs_eval::coverage::rgb_image;
use vgs_eval::SceneJudge;
use vgs_sim::truth::{frame_truth, scene_truth};
use vgs_sim::{build_scene, Demonstrator, SceneOptions, SceneSpec, Setting, Task};
use vgs_vision::overlay::draw::stroke_circle;
use vgs_vision::overlay::{draw_keypoints, draw_segments, write_png};
use vgs_vision::{DetectorConfig, KeypointDetector, LineConfig, LineDetector};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().collect();
    let task: Task = args.get(1).ok_or("task?")?.parse()?;
    let frame: u32 = args.get(2).ok_or("frame?")?.parse()?;
    let out = args.get(3).ok_or("out?")?;
    let frames: u32 = args.get(4).map_or(Ok(75), |s| s.parse())?;
    let seed: u64 = args.get(5).map_or(Ok(1), |s| s.parse())?;
    let setting: Setting = args.get(6).map_or(Ok(Setting::Default), |s| s.parse())?;
    let spec = SceneSpec { frames, ..SceneSpec::new(task, Demonstrator::Human, setting, seed) };
    let scene = build_scene(&spec, &SceneOptions::default())?;
    let judge = SceneJudge::from_truth(&scene_truth(&scene))?;
    let image = scene.render(frame);
    let truth = frame_truth(&scene, frame, &image);
    let mut rgb = rgb_image(&image, frame)?;
    let mut detector = DetectorConfig::default();
    if let Ok(t) = std::env::var("VGS_FAST") {
        detector.fast_threshold = t.parse()?;
    }
    if let Ok(r) = std::env::var("VGS_NMS") {
        detector.nms_radius = r.parse()?;
    }
    if let Ok(n) = std::env::var("VGS_N") {
        detector.max_keypoints = n.parse()?;
    }
    let keypoints = KeypointDetector::new(detector)?.detect(&rgb);
    let segments = LineDetector::new(LineConfig::default())?.detect(&rgb);
    let regions = judge.regions(&image)?;
    let palette = [[255u8, 0, 255], [0, 255, 0], [0, 128, 255], [255, 128, 0]];
    for (i, px) in rgb.pixels_mut().enumerate() {
        let l = image.label[i];
        if l != 0 {
            let c = palette[(l as usize - 1) % palette.len()];
            for k in 0..3 {
                px[k] = ((px[k] as u16 + c[k] as u16) / 2) as u8;
            }
        }
    }
    draw_segments(&mut rgb, &segments, 1.0, Rgb([0, 255, 255]));
    let (near, far): (Vec<_>, Vec<_>) = keypoints.iter().partition(|k| !regions.labels_near(k.position()).is_empty());
    draw_keypoints(&mut rgb, &far, 2.0, Rgb([255, 0, 0]));
    draw_keypoints(&mut rgb, &near, 2.0, Rgb([255, 255, 0]));
    for (name, role) in &truth.roles {
        for p in &role.points {
            stroke_circle(&mut rgb, (p[0] as f32, p[1] as f32), 4.0, 1.0, Rgb([255, 255, 255]), 1.0);
        }
        println!("{name}: visible {} points {:?}", role.visible, role.points);
    }
    println!("{} keypoints ({} near a region), {} segments", keypoints.len(), near.len(), segments.len());
    if let (Some(cx), Some(cy), Some(half), Some(zoom)) = (args.get(7), args.get(8), args.get(9), args.get(10)) {
        let (cx, cy, half, zoom): (u32, u32, u32, u32) = (cx.parse()?, cy.parse()?, half.parse()?, zoom.parse()?);
        let (x0, y0) = (cx.saturating_sub(half), cy.saturating_sub(half));
        let crop = imageops::crop_imm(&rgb, x0, y0, 2 * half, 2 * half).to_image();
        rgb = imageops::resize(&crop, 2 * half * zoom, 2 * half * zoom, imageops::FilterType::Nearest);
    }
    write_png(out, &rgb)?;
    Ok(())
}
