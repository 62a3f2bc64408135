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
//! | [`train`](mod@train) | [`train()`]: per kernel, shuffled transition mini-batches, checkpoints, snapshots, progress |
//! | [`checkpoint`] | atomic checkpoint files; resume continues exactly |
//! | [`diagnose`] | ground-truth diagnostics: Acc proxy and the rank of the true association (§9) |
//! | [`infer`](mod@infer) | [`Inference`] / [`infer()`]: per kernel valid flag, top-1 points, error, confidence, top-5; CPU networks on the fused path ([`Backend`]) |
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
//! ## Measured (2 CPU cores shared with other builds, release, mimalloc, `RAYON_NUM_THREADS=1`)
//!
//! Speed (`cargo bench -p vgs-learn`; p2p, default model `h = 32, T = 2`; training rows at
//! machine load 1–2, inference rows at load ≈ 4.5 (median of three runs' medians, BENCHMARKS.md);
//! ±30 %):
//!
//! | what | time |
//! |---|---|
//! | training step, 2 transitions (4 frames, ≈ 670 candidates each) | ≈ 127 ms |
//! | training step, 4 frames at N = 200 (19,900 candidates each) | ≈ 4.9 s |
//! | inference, rendered 640×480 Sorting frame (≈ 40 keypoints found, ≈ 700 pairs) | 3.6 ms (candle: 10.7 ms) |
//! | inference, textured 640×480 frame with N = 60 (1,770 pairs): front end 3.9 ms + network 3.8 ms | **7.8 ms (128 fps)** (candle: 22.9 ms, 44 fps) |
//! | inference, textured frame with N = 200 (19,900 pairs) | 32 ms (candle: 191 ms) |
//!
//! [`Inference`] runs CPU networks on `vgs_model::FusedNet` (a plain-Rust forward pass over a
//! snapshot of the weights, same scores as candle to ≈ 1e-6), so the ≥ 60 fps target at N = 60
//! holds with a 2× margin even on the loaded machine; the network is ≈ 4.5× faster than candle's
//! (per-op allocation and dispatch dominated there, DESIGN.md §5). Training still runs on
//! candle. Training the Sorting kernel (400 iterations) takes 39–64 s (`T = 1`: 39 s), inside
//! the 120 s budget.
//!
//! **The training and accuracy figures in this section predate a vgs-model fix**: until then the
//! encoder's convolutions multiplied by a copy of their *initial* kernels, so they never trained
//! (their variables did, unseen). They need re-measuring with trainable convolutions.
//!
//! Accuracy (`cargo run --release -p vgs-learn --example sorting`; trained on one rendered
//! human Sorting demo, 150 frames, setting `default`, seed 1; top-1 Acc by the `vgs_sim::truth`
//! region test; conAcc = lag-2 Pearson of `‖e_t‖`):
//!
//! | test videos (human, 150 frames) | Acc per video | mean Acc | conAcc per video |
//! |---|---|---|---|
//! | `background`, seeds 11–15 | 40.7, 0.0, 36.7, 0.0, 0.0 % | 15.5 % | 0.84, 0.88, 0.78, −0.03, 0.58 |
//! | `random-target`, seeds 21–25 | 41.3, 34.7, 0.0, 33.3, 6.7 % | 23.2 % | 0.60, −0.03, 0.82, 0.05, 0.87 |
//!
//! **The 95 % / 0.9 target is not met.** On the demo itself the top-1 is correct on 33 % of
//! the frames — exactly the frames after the block has been placed (90–149); the median rank
//! of the true association among ≈ 770 candidates goes from ≈ 70 (untrained) to ≈ 15. The
//! learned scorer recognises the *end configuration* (block corner on the L mark), not the two
//! parts while they are apart. The §9 log (top-1 `‖E‖` / best true `‖E‖`, every 10th demo
//! frame): `242/219 242/219 243/220 28/210 28/181 28/135 28/87 28/51 28/34 28/9 9/9 28/19 9/9
//! 9/9 9/9` — before the carry a far pair of about the true length, during the carry a
//! *rigid* 28 px pair (reward 0; once the softmax is peaky the closing pair gets no gradient),
//! after placement the true pair (9 px). With τ = 4 inside `‖Ec‖`
//! ([`objective::ObjectiveConfig::ec_temperature`]) the carry selection becomes a rigid 13 px
//! pair and the four test videos give 42, 28, 41, 29 % (default τ = 1: 41, 0, 41, 35 %):
//! within noise, so τ stays 1. Ablations (same demo, 2 + 2 test videos): the paper's pixel
//! errors with §4.1's β, or the top-p `Ec`: 0–5 % (never finds the pair); the closure term
//! (γ = 1): 0 % (gamed, see above); long frame gaps (2–150): 0–2 %; α_gcr = 10: 0–5 %
//! (`‖b̄' − b̄‖²` stays ≈ 0, GCR as specified does not bind; a centred `b̄`,
//! [`objective::ObjectiveConfig::gcr_center`], with α_gcr = 1: 0 %); RSW off: 0 % (the softmax stays
//! flat); 16-pixel patches: 0 %; `T = 1`: 0–17 %. A *supervised* sanity check with the same
//! network (`--example supervised`, cross-entropy on the true candidates of the demo) reaches
//! 98 % on the demo, 91 % on a `random-target` video but 45 % on a `background` video: the
//! 32×32 patches of the block corner carry the table texture, so even with labels the encoder
//! does not transfer to a new table without augmentation. Edge (p2l, 3,420 candidates per
//! frame at 20 keypoints): 0–6 %, ≈ 1 s per iteration. Insertion (p2p 24 keypoints ≈ 280
//! pairs + l2l from 30 LSD segments, 200 iterations, 16 s): p2p 0 %, l2l 0–6 %; on 29 of 30
//! evaluated demo frames no l2l candidate is correct at all (the detected segments rarely lie
//! in the pen/cap axis regions), so l2l needs a better line front end first. Rim (p2c) was
//! not run. Another training seed (`SEED=1`) gives the same picture: 23 % on the demo (the
//! placed frames), 2–36 % on four test videos; there the true pair ranked 7th at iteration
//! 100 before the selection collapsed onto the placed configuration.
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
pub use infer::{infer, Backend, Inference, KernelOutput, Ranked};
pub use skill::{KernelSettings, PointSource, Skill};
pub use train::{train, Progress, TrainConfig, TrainOptions, TrainOutcome};
