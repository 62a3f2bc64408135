//! # vgs-learn — learning a VGS kernel from one demonstration, and running it
//!
//! VGS-IL's objective and trainer (ALGORITHM.md §4), inference (Appendix B) and skills (§2.4),
//! on top of `vgs-model` (networks), `vgs-vision` (frames, keypoints, patches, lines) and
//! `vgs-geometry` (candidates, errors, select-out).
//!
//! | module | what it holds |
//! |---|---|
//! | [`skill`] | [`Skill`]: named kernel lists, the built-ins (sorting, fitted to associations, one plain + one masked network, insertion = p2p as four plain + four masked networks, gated, + l2l as one + one, folding, screw, edge = p2l, rim = p2c from ellipses, one plain + one masked network, α_gcr 30) and the TOML format |
//! | [`data`] | [`FrontEnd`] and [`Demo`]: per frame and kernel the node points, patches, valid candidates and their errors `E_j`, computed once |
//! | [`inmaxent`] | the InMaxEnt likelihood: closed form (§4.2 table as a test) and the seeded Monte-Carlo estimator |
//! | [`motion`] | tracked error changes: each candidate's own error across a transition, by KLT (training only) |
//! | [`chain`] | chained point tracks for long transitions (shared tracks, covered points end; `RewardForm::Chained`) |
//! | [`association`] | the credit fit's target summed over each association's whole demo (the built-in Sorting's default since session 21) |
//! | [`objective`] | select-out statistics (`‖Ec‖`, RSW, `b̄`) and the objective `J` with RSW, GCR, closure and credit-fit switches |
//! | [`augment`] | augmentation of training patches: a random colour transform per frame (off by default) and a per-patch rotation (±35° by default since session 5, not for segment endpoints), both measured |
//! | [`mask`] | surface masking: each video's dominant colours (the table) set to grey in the patches, in training and at inference (for all patches an option since session 12, off by default; for masked members the default of Insertion p2p since session 14) |
//! | [`surface`] | surface randomisation: the demo's dominant colours (the table) re-textured in training patches |
//! | [`adam`] | Adam with gradient-norm clipping and savable state |
//! | [`best`] | the best weights of a run by the running mean of `J` (handed back at the end) |
//! | [`train`](mod@train) | [`train()`]: per kernel (and per ensemble member), shuffled transition mini-batches (optionally also from the first frame), checkpoints, snapshots, progress |
//! | [`checkpoint`] | atomic checkpoint files; resume continues exactly |
//! | [`diagnose`] | ground-truth diagnostics: Acc proxy and the rank of the true association (§9) |
//! | [`infer`](mod@infer) | [`Inference`] / [`infer()`]: per kernel valid flag, top-1 points, error, confidence, top-5 (an ensemble's members combined by their mean scores, masked members gated against the plain ones); CPU networks on the fused path ([`Backend`]) |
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
//! `J = mean[(1 − w)·r* − α_gcr‖b̄' − b̄‖² − α_fit·H̄]`, `r* = −tanh(β·Δ‖Ec‖) − λ·RSW̄`, `w` from the
//! closed-form InMaxEnt slope at `r*` (the surrogate `stopgrad(1 − w)·r*`), σ0 = 0.55,
//! λ = 0.1, p = 10, α_gcr = 0.1 (the built-in Rim's kernel 30, [`skill::RIM_GCR_WEIGHT`]), Adam (lr 1e-3), clip 1.0, 2 transitions per batch of 40
//! frames each. Deviations, each a switch in [`objective::ObjectiveConfig`] /
//! [`train::TrainConfig`] / [`augment::AugmentConfig`], measured on rendered Sorting and
//! Insertion (numbers in [`history`]):
//! * **Chained horizon reward, the default since session 4** ([`objective::RewardForm::Chained`],
//!   [`chain`]): transitions `(t, t + 40)`, each candidate's points followed frame by frame
//!   (shared tracks; a still point whose window stops matching is covered and ends — the
//!   window re-taken once KLT moves the point, since session 10), its change
//!   `φ(E_s) − φ(E_t)` at the last frame `s` its points all reach, with `φ(E) = log(1 px +
//!   max(E, 12 px))` and β = 1. On Insertion p2p it raises random-target Acc on every one of three
//!   seeds (mean 62.7 % against 50.5 %, numbers in [`history`]). [`train::TrainConfig::one_step_tracked`]
//!   (`vgs learn --reward tracked`) restores the one-step form described next, with its
//!   `log(10 px + E)` scale and β = 10.
//! * **Patch rotation, the default since session 5** ([`augment::AugmentConfig::rotation_deg`]
//!   ±35°, not for l2l's segment endpoints): one demo shows the target at one angle; on
//!   Insertion p2p it raises random-target Acc on every one of three seeds (mean 71.2 %
//!   against 57.4 %, [`augment`]).
//! * **Tracked reward** (one-step, the default until session 4) ([`objective::RewardForm::Tracked`], [`motion`]): `Δ‖Ec‖` of a
//!   transition is `½(Σ_j g_{t,j}Δ_j + Σ_j g_{t',j}Δ'_j)`, each candidate's *own* error change
//!   with its points followed into the other frame by pyramidal KLT (forward–backward checked,
//!   a lost point confirmed by a detection within 1.5 px). The paper's form compares two
//!   independently selected associations; summed over a demo it telescopes to
//!   `‖Ec_first‖ − ‖Ec_last‖`, and the trained network did exactly that: a far pair on the
//!   first frames, a rigid pair during the carry, the true pair only once the block was placed.
//!   Tracking is for training only; inference detects every frame independently.
//! * **Still transitions skipped** ([`train::TrainConfig::skip_still`]): a transition whose mean
//!   `|Δ_j|` is below 10 % of the demo's 90th percentile carries no association signal; its only
//!   gradient (RSW's) sharpened whatever was selected and collapsed training onto static pairs.
//! * Photometric augmentation exists ([`augment`]) but is **off**: measured with the supervised
//!   check, it makes one demo generalise worse (background 83 % → 28–43 %).
//! * `‖Ec‖ = Σ_j g_j φ(‖E_j‖)` over **all** candidates ([`objective::EcForm::All`], §3.5's
//!   "equivalent in the limit" form) with `g = softmax(b/τ)`, τ = 4: with the top-p form, or
//!   τ = 1, the gradient reaches only the current top few candidates and the selection collapses.
//!   With every candidate charged, RSW has no mass outside the top-p to hold back (0.00 % on
//!   Insertion p2p with or without it, without the credit fit); in the top-p form it has the
//!   paper's effect (measured in the session-18 section of [`history`]).
//! * A log error ([`objective::ErrorScale::Log`], a §9 normalised error): the reward measures
//!   each association's *relative* change, so the pair that closes earns more than pairs that
//!   merely shrink (in pixels every block-to-target pair earns the same). With the one-step
//!   reward `φ(E) = log(10 px + E)`; with the chained one `log(1 px + max(E, 12 px))`.
//! * β fixed (1 chained, 10 one-step) instead of §4.1's median rule (`beta: None` keeps the
//!   rule): most one-step transitions barely move, so the median rule saturates every moving
//!   step; β = 10 maps the closing pair's typical step (`Δφ ≈ −0.1`) to `r ≈ 0.76`, what §4.1's
//!   rule aims for. A 40-frame chained change is 10–30× larger, hence β = 1.
//! * **best weights by `J`** ([`train::TrainConfig::keep_best`], on; [`best`]): the trainer
//!   hands back the weights with the highest 50-iteration running mean of the batch objective,
//!   not the last ones. This is model selection by the training objective, without labels. On
//!   Insertion the truth is the optimum, yet Adam drifted away from it: on seed 3, demo Acc 80 %
//!   at iteration 200 became 0 % at 400. Measured in [`history`].
//! * the tracked-consistency term exists ([`objective::ObjectiveConfig::consistency`], off):
//!   `+α_c Σ g_{t,j} g_{t',k}` over candidates linked by KLT, counted only for associations
//!   that move. Measured in [`history`]: it does not change the outcome.
//! * the §9 closure term exists ([`objective::ObjectiveConfig::closure`], off): with the
//!   independent reward it was gamed (far pair first, close pair last).
//! * **the credit fit and standardised patches, the default since session 9 for kernels
//!   without a line role** (line kinds keep plain patches, [`skill::KernelSettings::plain_patches`]):
//!   the credit fit ([`objective::ObjectiveConfig::credit_fit`], α_fit = 1, η = 0.1; `vgs learn
//!   --no-credit-fit` leaves it out): `H̄` is the mean over a transition's two frames of the
//!   cross-entropy from `softmax(credit/η)` to the selection. Together with **patches
//!   standardised per channel** ([`vgs_vision::PatchConfig::standardise`], on in
//!   [`FrontEndConfig`]'s default since session 9; `--plain-patches`) it raised
//!   random-target Acc over weights seeds 0–3 on Insertion p2p (57.8 → 68.6 % mean) and Rim
//!   (31.6 → 51.4 %). Measured in the session-9 section of [`history`], with why l2l gets neither.
//! * transitions from the demo's first frame exist ([`train::TrainConfig::from_start`],
//!   off): a goal-state signal that learned no better (session 9).
//! * **the cover check re-anchored, the default since session 10 for kernels without a line
//!   role** ([`objective::ObjectiveConfig::cover_reanchor_px`], 0.5 px; `vgs learn
//!   --no-cover-reanchor` leaves it out; [`chain`]): once KLT has moved a point that rested
//!   on its first step more than 0.5 px and the cover check there passed, its window there
//!   replaces the first one. The
//!   first-window check ended the tracks of parts that come to rest against a static edge —
//!   the tip entering the cap, the stylus on the rim — so the demo's goal frames had no
//!   credit for the truth. Over weights seeds 0–3 it raised random-target Acc on Insertion
//!   p2p from 68.6 to 78.8 % (every seed gains) and on Rim from 51.4 to 56.4 %. Measured in
//!   the session-10 section of [`history`].
//! * **an ensemble for Insertion's p2p kernel, the default since session 11**
//!   ([`skill::KernelSettings::members`], [`skill::INSERTION_P2P_MEMBERS`] = 4; `vgs learn
//!   --members R` for any skill): member `r` is the network that `--seed S + r` trains alone,
//!   and inference takes the softmax of the members' mean scores ([`infer`](mod@infer)). No
//!   label-free way was found to choose among restarts (session 10), and the seeds' networks
//!   disagree where they fail. On two ensembles of four (weights seeds 0–3, 4–7) random-target
//!   Acc is 91.6 and 97.9 %, against 78.8 and 90.5 % for their members' mean. Measured in the
//!   session-11 section of [`history`], with why the other kernels keep one network.
//! * surface masking exists ([`mask::SurfaceMask`], in [`FrontEndConfig`], off; `vgs learn
//!   --surface-mask`): each video's dominant colours (the table, the wall; fitted on its
//!   first frame) set to grey in the patches, in training and at inference. On the protocol's
//!   videos it learns a new table (Insertion p2p ensembles 2.5 / 5.2 → 76.4 / 77.7 %) at a
//!   cost on new target poses (91.6 / 97.9 → 74.4 / 79.3 %), but on the scenes of seeds 31
//!   and 32 one masked network scores 6.9 % where an unmasked one scores 46.6 %. Measured
//!   in the session-12 section of [`history`].
//! * **masked members for Insertion's kernels and for Rim, the default since session 14**
//!   ([`skill::KernelSettings::masked_members`], [`skill::INSERTION_P2P_MASKED_MEMBERS`] = 4,
//!   [`skill::INSERTION_L2L_MASKED_MEMBERS`] = 1, [`skill::RIM_MASKED_MEMBERS`] = 1;
//!   `vgs learn --masked-members M` for any skill, `--masked-members 0` leaves them out):
//!   the four members trained again on surface-masked patches, and inference **gated**
//!   between the two halves (the more confident half answers, [`infer`](mod@infer)). On the
//!   protocol's videos the new tables go from 2.5 to 51.5 % while new target poses stay at
//!   91.6 %; on the held-out scenes of seeds 31–32 63.8 % against 65.8 %. On Rim (one
//!   network and one masked) the new tables go from 1.5 to 28.4 % and new target poses
//!   from 55.6 to 51.3 %, and the masked network holds on the held-out scenes too. On
//!   Insertion l2l (the same) every setting gains: 17.9 → 23.7 % on new tables, 19.3 →
//!   23.1 % on new target poses, 4.3 → 18.4 % on the held-out scenes' new target poses.
//!   Measured in the session-13 and session-14 sections of [`history`], with five other gates.
//! * **the surface check, the default since session 17** ([`mask::surface_is_new`],
//!   [`infer::ModelDemo`], [`mask::SurfaceMask::detect_on_new_surface`]): a model keeps the
//!   demo's dominant colours, and a video whose first frame they cover less than half as well
//!   as its own colours do (by chromaticity) shows a table the demo did not. There a kernel's masked half
//!   answers every frame (no gate), and the detectors see the frame masked by the detection
//!   rule, so a tiled table's corners no longer crowd out the parts'. On the rendered
//!   scenes the coverage ratio is 0.00–0.03 on every new table, 0.92–1.01 wherever the
//!   demo's wood shows and 0.65–0.85 under a spotlight (`--example surface_check`). Insertion p2p on new tables: 51.5 →
//!   **91.5 %** (new target poses 91.6 %, unchanged); Rim 28.4 → 35.9 %; Insertion l2l
//!   23.7 → 31.6 %. Measured in the session-17 section of [`history`].
//! * **the association fit for Sorting, the default since session 21**
//!   ([`association`], [`objective::ObjectiveConfig::association_fit`],
//!   [`skill::SORTING_ASSOCIATION_FIT`]): each candidate is fitted to the credit of its
//!   *association* (its points' track identities) summed over the whole demo, and a frame
//!   whose best association earns less than 0.9 of the demo's best is not fitted. Each
//!   frame's own best-credited candidates differ from frame to frame (arm junctions, the
//!   truth, a hand point onto a tray corner), and the network had fitted their mixture;
//!   now the demo's top-1 is the truth on every frame up to the landing. Sorting (`QUICK`,
//!   weights seed 0) 0.7–2 % → 60.0, 2.7 / 76.0, 62.7 %; with **one masked member as well**
//!   ([`skill::SORTING_MASKED_MEMBERS`], gated as Insertion's) the full protocol gives 39.6 %
//!   on new tables and 59.6 % on new target poses. On Insertion's p2p the association fit
//!   cost new target poses 31 points and on Rim the demo, so they keep each candidate's own
//!   credit. Measured in the session-21 section of [`history`].
//!   **Its own temperature since session 22**
//!   ([`objective::ObjectiveConfig::association_temperature`], 0.02 against the
//!   per-candidate 0.1): the associations' credits are whole-demo means and lie close
//!   together (the truth 0.77, its rivals 0.65–0.73), and at 0.1 the target gave the truth
//!   ≈ 40 % of its mass. Full protocol over weights seeds 0–3: new tables 47.0 → 59.8 %,
//!   new target poses 59.2 → 56.7 %; the test frames' mass outside the top-10 62–89 % →
//!   0–3 %. **And the carried extension since session 22**
//!   ([`objective::ObjectiveConfig::association_carry`],
//!   [`association::fit_associations`]): the frames the fit leaves empty (the landing
//!   and the goal, where the block's edge points are lost) are taught by the best
//!   association followed there with the mover rules ([`chain::TrackRules::with_movers`]);
//!   the demo's top-1 is then right on 145–150 of 150 frames, and new target poses rise to
//!   66.1 % (new tables 58.3 %). **And 48-pixel patches** ([`skill::SORTING_PATCH_SIZE`],
//!   a skill's own [`skill::Skill::patch_size`]): 62.6 / 69.9 %. Measured in the
//!   session-22 section of [`history`].
//! * **context erasing and rival recolouring for Sorting, the defaults since session 23**
//!   ([`augment::AugmentConfig::context_erase`], a kernel's own
//!   [`skill::KernelSettings::context_erase`], [`skill::SORTING_CONTEXT_ERASE`] 0.5): half
//!   the training patches lose a rectangle of their surroundings (never the centre), so the
//!   scorer finds the block's corner by what lies at it rather than by the hand, table and
//!   mask around it. Full protocol over weights seeds 0–3: 62.6 / 69.9 % → **67.9 /
//!   71.8 %**, conAcc 0.808 / 0.729 → 0.879 / 0.803; robot videos (seed 0) 26.0 → 40.2 %.
//!   On Rim it moved weights seeds 0 and 1 by +6.5 / +0.5 and −1.8 / +1.9 points, so Rim
//!   keeps none. **And rival recolouring** ([`augment::AugmentConfig::rival_recolour`],
//!   [`skill::SORTING_RIVAL_RECOLOUR`] 0.5): on each frame the association fit teaches,
//!   the points of no candidate it favours get a random hue in half their training
//!   patches, so the sleeve's cuff (the block point's last rival on new videos) comes in
//!   any colour while the block's and the slot's corners keep theirs: **77.8 / 78.2 %**,
//!   conAcc 0.848 / 0.840, every weights seed better. Measured in the session-23 section
//!   of [`history`].
//!
//! ## Measured (2 CPU cores shared with other builds, release, mimalloc, `RAYON_NUM_THREADS=1`)
//!
//! Speed, re-measured in session 19 (`cargo bench -p vgs-learn --bench learn`, nothing else
//! running, one run, criterion's point estimates of 10 samples; p2p, default model `h = 32,
//! T = 2`; `RAYON_NUM_THREADS` unset, i.e. both cores, unless said; BENCHMARKS.md, session
//! 19, has every row and the earlier sessions' figures):
//!
//! | what | time |
//! |---|---|
//! | training step, 2 transitions (4 frames, 946 candidates each), one thread | 130 ms (session 16: 122.5 ms) |
//! | training step, 2 transitions at N = 200 (19,900 candidates each), one thread | 2.76 s (session 16: 3.02 s) |
//! | inference, rendered 640×480 Sorting frame, N = 60 | 6.0 ms (candle: 17.8 ms) |
//! | inference, textured 640×480 frame with N = 60 (1,770 pairs): front end 5.7 ms + network 4.6 ms | **9.0 ms (111 fps)** (candle: 25.0 ms) |
//! | the same, Insertion p2p's four plain + four masked members, gated | 34.6 ms (29 fps) |
//! | inference, textured frame with N = 200 (19,900 pairs) | 43.1 ms (candle: 153 ms) |
//! | `vgs learn` on the Sorting demo (150 frames, 400 iterations; wall) | 60.3 s (72 s user); session 21, a batch's transitions on two threads: 35.4 s for one network, 72.0 s for the built-in skill's two (one plain, one masked); session 22, with the carried extension 69.3 s, and with 48-pixel patches **93.8 s**; session 23, with context erasing and rival recolouring, 82.5 s (session 22's settings 84.7 s on that machine) |
//!
//! [`Inference`] runs CPU networks on `vgs_model::FusedNet` (a plain-Rust forward pass over a
//! snapshot of the weights, same scores as candle to ≈ 1e-6), so the ≥ 60 fps target at N = 60
//! holds with a ≈ 1.8× margin (111 fps; the network alone is ≈ 4× faster than candle's, 4.6
//! against 18.3 ms: per-op allocation and dispatch dominate there, DESIGN.md §5). Training
//! runs on candle, a batch's two transitions on two threads (since session 21, [`train`](mod@train)).
//! `vgs learn` on the Sorting demo (chained reward, trainable convolutions, the tracks'
//! precompute included) takes 72.0 s for the built-in skill's plain and masked networks
//! (35.4 s for one; session 19: 60.3 s for one), inside the 120 s budget. Session 5's table (training step
//! ≈ 127 ms, 128 fps at N = 60 on a loaded machine) and the sessions between are in
//! BENCHMARKS.md.
//!
//!
//! ## Where issue 4 stands (session 23)
//!
//! Of issue 4's accuracy bars only Insertion p2p's is met (weights seeds 0 and 4 with session
//! 21's trainer). Sorting moved from 0.7–2 % to 47 / 59 % over four weights seeds
//! (session 21), to 63 / 70 % (session 22) and to 78 / 78 % (session 23). The accuracy figures below come from `--example sorting`, which
//! calls the same [`train()`] and [`Inference`] as `vgs learn` and `vgs infer`; [`history`]
//! has how each was measured and every lever tried since session 1 (kept or not, with its
//! numbers).
//!
//! | bar | now | where it fails |
//! |---|---|---|
//! | Sorting human Acc ≥ 95 %, conAcc ≥ 0.9 | full protocol, weights seed 0: new tables 98.7, 98.7, 77.3, 97.3, 74.0 % (89.2 %, conAcc 0.945), new target poses 74.7, 79.3, 79.3, 89.3, 83.3 % (81.2 %, conAcc 0.898); seed 1: 78.7 / 71.7 %; seed 2: 84.0 / 77.9 %; seed 3: 59.2 / 81.9 %; seeds 0–3 **77.8 / 78.2 %**, conAcc 0.848 / 0.840 (session 23: context erasing and rival recolouring; session 22 62.6 / 69.9 %; session 21 47.0 / 59.2 %; before 0.7–2 %) | background 15 (10–74 %) and random-target 21 (19–75 %); the spread between seeds (new tables 59–89 %); conAcc |
//! | Sorting robot Acc ≥ 90 % | seed 0: random-target 45.3 %, camera 71.3 %, occlusion 43.3 % (53.3 % over the six); seed 1: 57.3, 22.0, 2.3 % (27.2 %) (session 23's defaults; session 22, seed 0: 23.0 / 34.0 / 21.0 %; session 21 seeds 0 / 1: 23.7 / 39.0, 7.0 / 15.3, 1.0 / 0.3 %) | the robot's gripper and arm are not the demo's hand; the occluder's board; one seed near 0 on occlusion |
//! | Insertion p2p ≥ 90 % | session 21's two-thread trainer: weights seed 0 91.3 % new tables, 95.7 % new target poses; seed 4 91.2 / 95.9 % (session 20's build: 91.5 / 91.6 % and 91.5 / 88.8 %) | met on seeds 0 and 4; seed 8 not re-measured with this build (87.7 % on new target poses before: video 23, a cap whose opening shows as a dark hole) |
//! | Insertion l2l ≥ 90 % | 23–54 % (session 21, seed 0: 29.6 / 32.4 %) | the pen's arc crosses the cap's line of sight, so the demo's l2l error dips and rises before it closes |
//! | Edge p2l ≥ 80 % | 0–15 % on one video in four | the stylus tip reaches the edge's line of sight halfway and slides along it |
//! | Rim p2c ≥ 80 % | 32–59 % (full protocol; α_gcr 30, weights seeds 0, 1, 2: 36.0 / 55.2, 37.2 / 58.4, 33.3 / 55.1 %; session 21's trainer, seed 0: 33.9 / 55.6 %, seed 1: 39.9 / 57.6 % (session 23)) | right up to the contact, wrong after: the tip's track ends there, and stylus points above the tip lie on the rim's image ellipse too |
//! | RSW off: residual mass far larger | in the paper's top-p select-out only: three of eight networks without RSW leave 56–85 % outside the top-10, with it all ≤ 5.4 % (Insertion p2p, session 18); by default 31.8 % with RSW off against 32.0 % on, on the demo, and on Sorting since session 22 (the sharp association fit) 0.58 / 0.03 % off against 1.84 / 0.18 % on (test frames, `QUICK`, seed 0) | the default charges every candidate ([`objective::EcForm::All`]) and the credit fit spreads the mass; that top-p form does not learn (demo Acc 0–11 %) |
//! | GCR off: conAcc drops | shown on Rim, whose built-in kernel takes α_gcr = 30 since session 20 ([`skill::RIM_GCR_WEIGHT`]): over three weights seeds conAcc 0.755 / 0.765 with GCR, 0.724 / 0.701 off. At the objective's α_gcr = 0.1 not reproduced on Sorting, Insertion p2p or Rim (not consistently lower off), nor with GCR on adjacent frames | α_gcr = 0.1 moves `J` by ≈ 10⁻³; 30 costs Insertion p2p 8 points on new tables (83.5 against 91.5 %, seed 0), so the other kernels keep 0.1 |
//! | resume = uninterrupted | met (`train` tests) | — |
//! | `vgs learn` Sorting ≤ 120 s; ≥ 60 fps at N = 60 | met: 93.8 s for the built-in two networks on 48-pixel patches (session 22), 82.5 s with session 23's erasing and recolouring (84.7 s for session 22's settings on the same machine); 111 fps (session 19; session 22 re-measured 10.7 ms a frame, 12.9 ms on Sorting's 48-pixel patches, 78 fps) | — |
#![deny(missing_docs)]

pub mod adam;
pub mod association;
pub mod augment;
pub mod best;
pub mod chain;
pub mod checkpoint;
pub mod data;
pub mod diagnose;
pub mod error;
pub mod history;
pub mod infer;
pub mod inmaxent;
pub mod mask;
pub mod motion;
pub mod objective;
pub mod skill;
pub mod surface;
pub mod train;

pub use data::{Demo, FrontEnd, FrontEndConfig, KernelFrame};
pub use error::{LearnError, Result};
pub use infer::{infer, Backend, Inference, KernelOutput, Ranked};
pub use skill::{KernelSettings, PointSource, Skill};
pub use train::{train, Progress, TrainConfig, TrainOptions, TrainOutcome};
