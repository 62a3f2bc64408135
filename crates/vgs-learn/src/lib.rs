//! # vgs-learn — learning a VGS kernel from one demonstration, and running it
//!
//! VGS-IL's objective and trainer (ALGORITHM.md §4), inference (Appendix B) and skills (§2.4),
//! on top of `vgs-model` (networks), `vgs-vision` (frames, keypoints, patches, lines) and
//! `vgs-geometry` (candidates, errors, select-out).
//!
//! | module | what it holds |
//! |---|---|
//! | [`skill`] | [`Skill`]: named kernel lists, the built-ins (sorting, insertion = p2p + l2l, folding, screw, edge = p2l, rim = p2c) and the TOML format |
//! | [`data`] | [`FrontEnd`] and [`Demo`]: per frame and kernel the node points, patches, valid candidates and their errors `E_j`, computed once |
//! | [`inmaxent`] | the InMaxEnt likelihood: closed form (§4.2 table as a test) and the seeded Monte-Carlo estimator |
//! | [`objective`] | select-out statistics (`‖Ec‖`, RSW, `b̄`) and the objective `J` with RSW, GCR, closure switches |
//! | [`adam`] | Adam with gradient-norm clipping and savable state |
//! | [`train`] | [`train()`]: per kernel, shuffled transition mini-batches, checkpoints, snapshots, progress |
//! | [`checkpoint`] | atomic checkpoint files; resume continues exactly |
//! | [`diagnose`] | ground-truth diagnostics: Acc proxy and the rank of the true association (§9) |
//! | [`infer`](mod@infer) | [`Inference`] / [`infer()`]: per kernel valid flag, top-1 points, error, confidence, top-5 |
//! | [`error`] | [`LearnError`] |
//!
//! ## Public API in one screen
//!
//! ```no_run
//! use vgs_learn::{Demo, FrontEnd, FrontEndConfig, Inference, Skill, TrainConfig, TrainOptions};
//! # fn main() -> Result<(), vgs_learn::LearnError> {
//! let skill = Skill::resolve("sorting")?;                  // built-in name or TOML file
//! let front = FrontEndConfig::default();                   // N = 60 keypoints, 32×32 patches
//! let mut fe = FrontEnd::new(&front, &skill)?;
//! let demo = Demo::from_source("demo.mp4", &Default::default(), &mut fe, &mut |_| {})?;
//! let out = vgs_learn::train(&skill, &front, &demo, &TrainConfig::default(), TrainOptions::default())?;
//! out.model.save("sorting")?;                              // sorting.safetensors + sorting.json
//! let mut run = Inference::load("sorting", &vgs_model::Device::Cpu)?;
//! # let image = image::RgbImage::new(640, 480);
//! for k in run.infer(&image)? {                            // per kernel of the skill
//!     if k.valid { println!("{} {:?} e = {:?} g = {:.2}", k.name, k.points, k.error, k.confidence) }
//! }
//! # Ok(()) }
//! ```
//!
//! ## The objective as implemented, and where it deviates from ALGORITHM.md
//!
//! `J = mean[(1 − w)·r* − α_gcr‖b̄' − b̄‖²]`, `r* = −tanh(β·Δ‖Ec‖) − λ·RSW̄`, `w` from the
//! closed-form InMaxEnt slope at `r*` (the surrogate `stopgrad(1 − w)·r*`), σ0 = 0.55,
//! λ = 0.1, p = 10, α_gcr = 0.1, Adam, clip 1.0, 2 transitions per batch, gap 2. Deviations,
//! each a switch in [`objective::ObjectiveConfig`] / [`train::TrainConfig`], all measured on
//! rendered Sorting (numbers below):
//! * `‖Ec‖ = Σ_j g_j φ(‖E_j‖)` over **all** candidates ([`objective::EcForm::All`], §3.5's
//!   "equivalent in the limit" form) rather than over the top-p: with the top-p form the
//!   gradient reaches only ten random candidates per frame and the network never finds the
//!   closing pair (RSW stayed at 0.98 after 150 iterations).
//! * `φ(E) = log(10 px + E)` ([`objective::ErrorScale::Log`], a §9 normalised error): the
//!   reward then measures each association's *relative* error change; summed over the demo it
//!   is the log closure ratio, so the pair that closes to 0 beats pairs that merely shrink. In
//!   pixels (the paper's form) every block-to-target pair earns the same saturated reward and
//!   training settles on near-miss pairs (rank of the true pair ≈ 150–450 of ≈ 770).
//! * β fixed at 3 instead of §4.1's median rule (`beta: None` keeps the rule): with log errors
//!   the rule gives β ≈ 42, saturating every moving step.
//! * the §9 closure term exists ([`objective::ObjectiveConfig::closure`], off): measured, it
//!   lets the network pick a far pair on the first frames and a close pair on the last ones
//!   (their appearance differs), i.e. it is gamed; so is a long frame gap
//!   ([`train::TrainConfig::max_frame_gap`], default = `frame_gap`).
//!
//! ## Measured (2 shared CPU cores, release, mimalloc; see the repository's reply/report)
//!
//! Filled in by the benches (`cargo bench -p vgs-learn`) and the accuracy example
//! (`cargo run --release -p vgs-learn --example sorting`).
#![deny(missing_docs)]

pub mod adam;
pub mod checkpoint;
pub mod data;
pub mod diagnose;
pub mod error;
pub mod infer;
pub mod inmaxent;
pub mod objective;
pub mod skill;
pub mod train;

pub use data::{Demo, FrontEnd, FrontEndConfig, KernelFrame};
pub use error::{LearnError, Result};
pub use infer::{infer, Inference, KernelOutput, Ranked};
pub use skill::{KernelSettings, PointSource, Skill};
pub use train::{train, Progress, TrainConfig, TrainOptions, TrainOutcome};
