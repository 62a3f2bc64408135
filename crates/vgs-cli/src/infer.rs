//! `vgs infer`: a learned skill's control error on every frame of a video.

use std::fmt::Write as _;
use std::path::PathBuf;

use anyhow::{Context, Result};
use clap::Args;
use vgs_geometry::metrics::{acc, con_acc};
use vgs_geometry::Point2;
use vgs_learn::infer::Inference;
use vgs_vision::overlay::{draw_associations, AssociationStyle, GifWriter};

use crate::groundtruth::{frames_of, DatasetTruth};

#[derive(Args, Debug)]
pub struct InferArgs {
    /// The model (MODEL.safetensors + MODEL.json; give MODEL).
    pub(crate) model: PathBuf,
    /// A video file, a frame directory, or a `vgs sim` output directory (then Acc and conAcc
    /// against its ground truth are printed too).
    pub(crate) video: PathBuf,
    /// Output directory: errors.csv, errors.jsonl, overlay.gif, error.png.
    #[arg(long)]
    pub(crate) out: PathBuf,
}

/// What `infer` measured, per kernel.
pub struct KernelScores {
    /// Kernel name.
    pub name: String,
    /// Top-1 accuracy (percent) against the ground truth, if there is one.
    pub acc: Option<f64>,
    /// Lag-2 autocorrelation of ‖e_t‖.
    pub con_acc: f64,
    /// Frames with a valid estimate.
    pub valid_frames: usize,
}

pub fn run(args: InferArgs) -> Result<()> {
    for s in infer(&args)? {
        let acc = s.acc.map_or("n/a".to_string(), |a| format!("{a:.1} %"));
        println!("{}: Acc {acc}, conAcc {:.3}, {} frames with an estimate", s.name, s.con_acc, s.valid_frames);
    }
    println!("wrote {}", args.out.display());
    Ok(())
}

pub fn infer(args: &InferArgs) -> Result<Vec<KernelScores>> {
    let mut inference = Inference::load(&args.model, &candle_core::Device::Cpu)
        .with_context(|| format!("loading the model {}", args.model.display()))?;
    let truth = DatasetTruth::load(&args.video)?;
    let judges: Vec<_> =
        inference.skill().kernels.iter().map(|k| truth.as_ref().and_then(|t| t.judge(k.kind))).collect();
    std::fs::create_dir_all(&args.out).with_context(|| format!("creating {}", args.out.display()))?;
    let frames = frames_of(&args.video);
    let names: Vec<String> = inference.skill().kernels.iter().map(|k| k.name.clone()).collect();
    let mut csv = String::from("frame,kernel,kind,valid,confidence,error_norm,error,points\n");
    let mut jsonl = String::new();
    let mut norms: Vec<Vec<f64>> = vec![Vec::new(); names.len()];
    let mut correct: Vec<Vec<bool>> = vec![Vec::new(); names.len()];
    let mut gif = GifWriter::create(args.out.join("overlay.gif"), 100)?;
    let bar = crate::progress::bar(truth.as_ref().map_or(0, |t| t.scene.frames as u64), "inferring");
    for frame in
        vgs_vision::open(&frames, &Default::default()).with_context(|| format!("opening {}", frames.display()))?
    {
        let frame = frame.with_context(|| format!("reading {}", frames.display()))?;
        let outputs = inference.infer(&frame.image)?;
        let mut overlay = frame.image.clone();
        for (k, out) in outputs.iter().enumerate() {
            let norm = out.error.iter().map(|e| e * e).sum::<f64>().sqrt();
            norms[k].push(if out.valid { norm } else { f64::NAN });
            if let (Some(t), Some(Some(judge))) = (&truth, judges.get(k)) {
                let points: Vec<Point2<f64>> = out.points.iter().map(|p| Point2::new(p[0], p[1])).collect();
                correct[k].push(out.valid && t.correct(judge, frame.index, &points));
            }
            let errors: Vec<String> = out.error.iter().map(|e| format!("{e:.3}")).collect();
            let points: Vec<String> = out.points.iter().map(|p| format!("{:.2} {:.2}", p[0], p[1])).collect();
            let _ = writeln!(
                csv,
                "{},{},{},{},{:.5},{:.3},{},{}",
                frame.index,
                out.name,
                out.kind,
                out.valid,
                out.confidence,
                norm,
                errors.join(" "),
                points.join(" ")
            );
            let top5: Vec<serde_json::Value> =
                out.top.iter().map(|r| serde_json::json!({"points": r.points, "g": r.confidence})).collect();
            let mut record = serde_json::json!({
                "frame": frame.index, "kernel": out.kind, "name": out.name, "valid": out.valid,
                "points": out.points, "error": out.error, "confidence": out.confidence, "top5": top5,
            });
            // A kernel with masked members: which half answered.
            if let (Some(half), Some(fields)) = (out.half, record.as_object_mut()) {
                fields.insert("half".into(), half.name().into());
            }
            let _ = writeln!(jsonl, "{record}");
            let ranked: Vec<Vec<[f32; 2]>> =
                out.top.iter().map(|r| r.points.iter().map(|p| [p[0] as f32, p[1] as f32]).collect()).collect();
            draw_associations(&mut overlay, &ranked, &AssociationStyle::default());
        }
        if frame.index % 2 == 0 {
            gif.add_frame(&image::imageops::resize(
                &overlay,
                overlay.width() / 2,
                overlay.height() / 2,
                image::imageops::FilterType::Triangle,
            ))?;
        }
        bar.inc(1);
    }
    bar.finish_and_clear();
    if inference.surface_is_new() == Some(true) {
        println!(
            "the video's table is not the demo's (surface check): kernels with masked networks answered with them"
        );
    }
    gif.finish()?;
    vgs_sim::dataset::atomic_write(&args.out.join("errors.csv"), csv.as_bytes())?;
    vgs_sim::dataset::atomic_write(&args.out.join("errors.jsonl"), jsonl.as_bytes())?;
    let series: Vec<(String, Vec<f64>)> = names.iter().cloned().zip(norms.iter().cloned()).collect();
    let chart = crate::plot::line_chart("|e_t| (px)", &series, 800, 360);
    vgs_vision::overlay::write_png(args.out.join("error.png"), &chart)?;
    Ok(names
        .into_iter()
        .enumerate()
        .map(|(k, name)| KernelScores {
            name,
            acc: (!correct[k].is_empty()).then(|| acc(&correct[k])),
            con_acc: con_acc(&norms[k].iter().map(|x| if x.is_finite() { *x } else { 0.0 }).collect::<Vec<_>>(), 2),
            valid_frames: norms[k].iter().filter(|x| x.is_finite()).count(),
        })
        .collect())
}
