//! `vgs demo`: the whole mission so far on built-in defaults.
//!
//! Today that is the synthetic world and the vision front-end: one human demonstration of each
//! task is rendered with its ground truth into `OUT/<task>/` (frames, parts maps, truth files,
//! preview GIF), the front-end's keypoints (N = 60, plus line segments where a kernel needs
//! lines) go to `OUT/<task>/features/` (`keypoints.jsonl`, `overlay.gif`), a contact sheet
//! `OUT/contact_sheet.png` shows the first, middle and last frame of each with the true
//! association drawn on, and a table reports, per kernel, the error of the true association at
//! the start and at the end of the demonstration (it must close), how often its points are
//! visible, and on how many of those frames at least one candidate association built from the
//! front-end's keypoints is correct (the front-end's bar: ≥ 95 %).

use std::path::{Path, PathBuf};

use anyhow::{Context, Result};
use clap::Args;
use image::{Rgb, RgbImage};
use vgs_eval::coverage::CoverageConfig;
use vgs_geometry::KernelKind;
use vgs_sim::{build_scene, dataset, Demonstrator, SceneOptions, SceneSpec, Setting, Task};
use vgs_vision::FeaturesConfig;

/// Marks a directory as written by `vgs demo`, which may then overwrite it.
const MARKER: &str = ".vgs-demo";

#[derive(Args, Debug)]
pub struct DemoArgs {
    /// Output directory.
    #[arg(long, default_value = "vgs-demo")]
    out: PathBuf,
    /// Frames per demonstration.
    #[arg(long, default_value_t = 90)]
    frames: u32,
    /// Image size, WxH.
    #[arg(long, default_value = "640x480")]
    size: String,
    /// Seed.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Learning iterations for each network of each learned skill, Insertion and Rim (and
    /// Sorting where `--sorting-iterations` is 0; 0 skips learning).
    #[arg(long, default_value_t = 100)]
    learn_iterations: usize,
    /// Learning iterations for each Sorting network, in place of `--learn-iterations` (0: the
    /// same as it). Default 250: at 100 the demo's Sorting networks were under-trained for
    /// their rival recolouring (session 23: 7.8 % on the test video at 100, 68.9 % at 250,
    /// ≈ 30 s more).
    #[arg(long, default_value_t = 250)]
    sorting_iterations: usize,
    /// Overwrite a non-empty directory that `vgs demo` did not write.
    #[arg(long)]
    force: bool,
}

/// Prepares `out`: refuses a non-empty directory that isn't an earlier demo's, unless `force`.
fn prepare(out: &Path, force: bool) -> Result<()> {
    if out.exists() {
        let ours = out.join(MARKER).exists();
        let empty = std::fs::read_dir(out).with_context(|| format!("reading {}", out.display()))?.next().is_none();
        if !ours && !empty && !force {
            anyhow::bail!("{} exists, is not empty and was not written by vgs demo (use --force)", out.display());
        }
    }
    std::fs::create_dir_all(out).with_context(|| format!("creating {}", out.display()))?;
    dataset::atomic_write(&out.join(MARKER), b"written by vgs demo\n")?;
    Ok(())
}

pub fn run(args: DemoArgs) -> Result<()> {
    prepare(&args.out, args.force)?;
    let mut sheet_rows = Vec::new();
    println!(
        "{:<10} {:<6} {:>9} {:>9} {:>8} {:>10} {:>9}",
        "task", "kernel", "start px", "final px", "visible", "keypoints", "covered"
    );
    for &task in Task::ALL {
        let spec = crate::sim::parse_spec(task.name(), "human", "default", args.seed, args.frames, &args.size)?;
        let spec = SceneSpec { demonstrator: Demonstrator::Human, setting: Setting::Default, ..spec };
        let scene = build_scene(&spec, &SceneOptions::default())?;
        let dir = args.out.join(task.name());
        let bar = crate::progress::bar(spec.frames as u64, task.name());
        let summary = dataset::write_dataset(&scene, &dir, true, &|| bar.inc(1))
            .with_context(|| format!("writing {}", dir.display()))?;
        bar.finish_and_clear();
        let mut features = FeaturesConfig::default();
        if !scene.kernels.iter().any(|k| k.kind == KernelKind::L2l) {
            features.lines = None;
        }
        let found = vgs_vision::features(dir.join("frames"), &features, dir.join("features"), |_| {})
            .with_context(|| format!("detecting features in {}", dir.display()))?;
        let per_frame = found.keypoints as f64 / found.frames.max(1) as f64;
        let coverage = vgs_eval::coverage::scene_coverage(&scene, &CoverageConfig::default())
            .with_context(|| format!("measuring the front-end on {}", task.name()))?;
        let last = (spec.frames - 1) as f64;
        for (k, kernel) in scene.kernels.iter().enumerate() {
            let start = scene.kernel_error(k, 0.0).map_or(f64::NAN, |e| e.norm());
            let end = scene.kernel_error(k, last).map_or(f64::NAN, |e| e.norm());
            let visible = summary
                .truth
                .iter()
                .filter(|t| kernel.roles.iter().all(|r| t.roles.get(r).is_some_and(|v| v.visible)))
                .count() as f64
                / summary.truth.len().max(1) as f64;
            println!(
                "{:<10} {:<6} {:>9.1} {:>9.2} {:>7.0}% {:>10.1} {:>8.1}%",
                task.name(),
                kernel.kind.name(),
                start,
                end,
                100.0 * visible,
                per_frame,
                100.0 * coverage.kernels.get(k).and_then(|c| c.fraction()).unwrap_or(f64::NAN)
            );
        }
        let picks = [0, spec.frames / 2, spec.frames - 1];
        let row: Vec<RgbImage> = picks.iter().map(|&f| annotated_frame(&scene, f)).collect();
        sheet_rows.push(row);
    }
    let sheet = contact_sheet(&sheet_rows);
    let path = args.out.join("contact_sheet.png");
    let png = dataset::encode_png(&path, sheet.width(), sheet.height(), 3, sheet.as_raw())?;
    dataset::atomic_write(&path, &png)?;
    if args.learn_iterations > 0 {
        learn_and_infer(&args)?;
    }
    println!(
        "wrote {} (one folder per task, contact_sheet.png, model/, test-sorting/, test-insertion/, test-insertion-background/, test-rim/)",
        args.out.display()
    );
    Ok(())
}

/// The skills `vgs demo` learns, each from its task's rendered human demonstration, and the
/// settings of the fresh test videos it infers on: Sorting (p2p) on another table, as the
/// seed's Table I; Insertion (p2p as four plain and four masked networks, the kernel that
/// passes 90 % on new target poses and on new tables, and l2l) on a random target and on
/// another table (where the surface check hands the answer to the masked networks); Rim
/// (p2c from detected ellipses) on a random target. The first setting's video goes to
/// `test-TASK/`, another's to `test-TASK-SETTING/`.
const LEARNED: [(&str, &[Setting]); 3] = [
    ("sorting", &[Setting::Background]),
    ("insertion", &[Setting::RandomTarget, Setting::Background]),
    ("rim", &[Setting::RandomTarget]),
];

/// Learns each skill of [`LEARNED`] from its task's demonstration and infers on a fresh human
/// test video.
fn learn_and_infer(args: &DemoArgs) -> Result<()> {
    for (task, settings) in LEARNED {
        println!("\nlearning the {task} skill from {} …", args.out.join(task).display());
        let model = args.out.join("model").join(task);
        crate::learn::run(crate::learn::LearnArgs {
            demo: args.out.join(task),
            skill: task.into(),
            out: model.clone(),
            seed: args.seed,
            iterations: Some(match (task, args.sorting_iterations) {
                ("sorting", n) if n > 0 => n,
                _ => args.learn_iterations,
            }),
            resume: false,
            reward: crate::learn::Reward::Chained,
            no_credit_fit: false,
            no_cover_reanchor: false,
            plain_patches: false,
            surface_mask: false,
            colour: false,
            colour_tracking: false,
            members: None,
            masked_members: None,
        })?;
        for (i, setting) in settings.iter().enumerate() {
            let test = match i {
                0 => args.out.join(format!("test-{task}")),
                _ => args.out.join(format!("test-{task}-{}", setting.name())),
            };
            let spec = crate::sim::parse_spec(task, "human", setting.name(), args.seed + 100, args.frames, &args.size)?;
            let scene = build_scene(&spec, &SceneOptions::default())?;
            let bar = crate::progress::bar(scene.spec.frames as u64, "test video");
            dataset::write_dataset(&scene, &test, true, &|| bar.inc(1))
                .with_context(|| format!("writing {}", test.display()))?;
            bar.finish_and_clear();
            let out = test.join("inferred");
            let video = test.clone();
            let scores =
                crate::infer::infer(&crate::infer::InferArgs { model: model.clone(), video, out: out.clone() })?;
            for s in scores {
                let acc = s.acc.map_or("n/a".to_string(), |a| format!("{a:.1} %"));
                println!(
                    "{task} test video ({setting}): {} Acc {acc}, conAcc {:.3} → {}",
                    s.name,
                    s.con_acc,
                    out.display()
                );
            }
        }
    }
    Ok(())
}

/// Frame `frame` with the true association's role points drawn on (green) at half size.
fn annotated_frame(scene: &vgs_sim::Scene, frame: u32) -> RgbImage {
    let image = scene.render(frame);
    let mut rgb = RgbImage::from_raw(image.width, image.height, image.rgb).unwrap_or_default();
    for role in &scene.roles {
        for p in scene.role_pixels(role, frame as f64) {
            draw_cross(&mut rgb, p.x, p.y, Rgb([40, 255, 40]));
        }
    }
    let (w, h) = (rgb.width() / 2, rgb.height() / 2);
    image::imageops::resize(&rgb, w.max(1), h.max(1), image::imageops::FilterType::Triangle)
}

fn draw_cross(img: &mut RgbImage, x: f64, y: f64, colour: Rgb<u8>) {
    if !x.is_finite() || !y.is_finite() {
        return;
    }
    let (cx, cy) = (x.floor() as i64, y.floor() as i64);
    for d in -6i64..=6 {
        for (px, py) in [(cx + d, cy), (cx, cy + d)] {
            if px >= 0 && py >= 0 && (px as u32) < img.width() && (py as u32) < img.height() {
                img.put_pixel(px as u32, py as u32, colour);
            }
        }
    }
}

fn contact_sheet(rows: &[Vec<RgbImage>]) -> RgbImage {
    let (cell_w, cell_h) = rows.first().and_then(|r| r.first()).map_or((1, 1), |i| (i.width(), i.height()));
    let cols = rows.iter().map(|r| r.len()).max().unwrap_or(1) as u32;
    let mut sheet = RgbImage::from_pixel(cols * (cell_w + 4), rows.len() as u32 * (cell_h + 4), Rgb([20, 20, 20]));
    for (r, row) in rows.iter().enumerate() {
        for (c, img) in row.iter().enumerate() {
            image::imageops::overlay(
                &mut sheet,
                img,
                (c as u32 * (cell_w + 4)) as i64,
                (r as u32 * (cell_h + 4)) as i64,
            );
        }
    }
    sheet
}
