//! Seed ensemble check: trains kernel 0 of a task's built-in skill once per weights seed (the
//! defaults otherwise, on the rendered demo of seed 1), then on the test videos prints each
//! seed's top-1 Acc and the Acc of the ensemble (the candidate with the largest relevance `g`
//! summed over the seeds' networks). Ties go to the first candidate, as in `vgs_learn::infer`.
//! `cargo run --release -p vgs-learn --example ensemble -- [task] [seeds, default 1,2,3]`;
//! `QUICK=1`: background 11–12 and random-target 21–22 only.
#[path = "../tests/common/mod.rs"]
mod common;
use vgs_learn::data::{Demo, FrontEnd, FrontEndConfig};
use vgs_learn::infer::relevance;
use vgs_learn::skill::Skill;
use vgs_learn::train::{train, TrainConfig, TrainOptions};
use vgs_sim::{Setting, Task};

#[global_allocator]
static GLOBAL: mimalloc::MiMalloc = mimalloc::MiMalloc;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let task: Task = args.first().map(|s| s.parse().unwrap()).unwrap_or(Task::Insertion);
    let seeds: Vec<u64> =
        args.get(1).map(|s| s.split(',').map(|x| x.parse().unwrap()).collect()).unwrap_or_else(|| vec![1, 2, 3]);
    let mut skill = Skill::builtin(task.name()).unwrap();
    // Kernel 0 only: its weights and batches are drawn from (seed, kernel 0), as in the full skill.
    skill.kernels.truncate(1);
    let front_config = FrontEndConfig::default();
    let demo_video = common::render(task, Setting::Default, 1, 150, 640, 480);
    let mut front = FrontEnd::new(&front_config, &skill).unwrap();
    let demo = Demo::from_images(demo_video.images.clone(), &mut front, &mut |_| {}).unwrap();
    let models: Vec<_> = seeds
        .iter()
        .map(|&seed| {
            let mut config = TrainConfig { seed, ..TrainConfig::default() };
            config.model.seed = seed;
            let started = std::time::Instant::now();
            let outcome = train(&skill, &front_config, &demo, &config, TrainOptions::default()).unwrap();
            println!("seed {seed} trained in {:.0} s", started.elapsed().as_secs_f64());
            outcome.model
        })
        .collect();
    let quick = std::env::var("QUICK").is_ok();
    let runs = [(Setting::Background, [11u64, 12, 13, 14, 15]), (Setting::RandomTarget, [21, 22, 23, 24, 25])];
    for (setting, videos) in runs {
        for &video_seed in &videos[..if quick { 2 } else { 5 }] {
            let video = common::render(task, setting, video_seed, 150, 640, 480);
            let mut test_front = FrontEnd::new(&front_config, &skill).unwrap();
            // Correct frames per seed, then the ensemble's.
            let mut hits = vec![0usize; models.len() + 1];
            for (f, image) in video.images.iter().enumerate() {
                let prepared = test_front.frame(image).unwrap();
                let frame = &prepared[0];
                if frame.is_empty() {
                    continue;
                }
                let gs: Vec<Vec<f64>> = models.iter().map(|m| relevance(&m.nets[0], frame).unwrap()).collect();
                let sum: Vec<f64> = (0..frame.len()).map(|c| gs.iter().map(|g| g[c]).sum::<f64>()).collect();
                let argmax = |g: &[f64]| vgs_geometry::select::top_p_indices(g, 1).first().copied().unwrap_or(0);
                for (slot, g) in hits.iter_mut().zip(gs.iter().chain(std::iter::once(&sum))) {
                    *slot += usize::from(video.correct(f, 0, &frame.candidate_points(argmax(g))));
                }
            }
            let percent: Vec<String> =
                hits.iter().map(|&h| format!("{:.1}", 100.0 * h as f64 / video.images.len() as f64)).collect();
            println!(
                "{setting} {video_seed}: seeds {seeds:?} {} %, ensemble {} %",
                percent[..models.len()].join(" / "),
                percent[models.len()]
            );
        }
    }
}
