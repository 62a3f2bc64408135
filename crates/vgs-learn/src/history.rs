//! The measured history of vgs-learn, session by session: every objective, front-end and
//! world lever tried for issue 4, with its numbers, kept or not.
//!
//! This module holds no code; it is the lab notebook the crate docs point to. The figures
//! were measured on the machine of their session (sessions' machines differ: compare figures
//! within one session only). The current defaults and the state of each bar are in the crate
//! docs ([`crate`]); BENCHMARKS.md has the speed figures of every session.
//!
//! Accuracy (`cargo run --release -p vgs-learn --example sorting`, `QUICK=1` for 2 + 2 test
//! videos, `ROBOT=1` adds robot videos; trained on one rendered human Sorting demo, 150 frames,
//! setting `default`, seed 1, 400 iterations; top-1 Acc by the `vgs_sim::truth` region test —
//! the block's landing corner onto the L mark's inner corner, 2 cm spheres; conAcc = lag-2
//! Pearson of `‖e_t‖`; residual = mean mass outside the top-10 on the test frames):
//!
//! | objective (test: `background` 11–12, `random-target` 21–22) | Acc | conAcc | residual |
//! |---|---|---|---|
//! | independent reward, frozen convolutions (session 1; 5 + 5 videos) | 15.5 / 23.2 % | −0.03…0.88 | — |
//! | tracked reward, frozen convolutions (`background` 11–14; the run stopped there) | 7.3, 0, 6.0, 0 % | 0.99, 0.41, 0.97, 0.53 | 1.1, 15, 0.9, 53 % |
//! | tracked reward, trained convolutions, augmentation on (the default until the supervised check below) | 0 % on all four | 0.98, 0.99, 0.98, 0.18 | 0.03–0.13 % |
//! | — same, robot videos (`ROBOT=1`: random-target 31–32, camera 41–42, occlusion 51–52) | 0 % on all six | means 0.67, 0.61, 0.69 | 0.00, 0.00, 8.3 % |
//! | — same, RSW off (`NORSW=1`) | 0 % on all four | 0.99, 0.95, 0.82, 1.00 | 3.0, 4.2, 0.01, 2.7 % |
//! | — same, GCR off (`GCR=0`) | 0 % on all four | 0.99, 0.94, 0.88, 0.99 | 13, 16, 10, 10 % |
//! | the default of session 2 (tracked reward, trained convolutions, no augmentation, last weights) | 0 % on all four | 0.79, 0.66, 0.65, 0.98 | 3.1, 5.7, 4.2, 0.0 % |
//! | the session-3 default (the same with the best weights by `J`, here those of iteration 398) | 0 % on all four | 0.85, 0.65, 0.66, 0.99 | 2.9, 4.3, 3.6, 0.0 % |
//! | Insertion p2p, best weights by `J` (`QUICK=1`), seeds 1 / 2 / 3 | background 0, 0 / 0, 24.7 / 0, 0 %; random-target 61.3, 43.3 / 72.0, 16.7 / 60.0, 58.0 % | 0.35–0.97 | 0–66 % |
//! | Insertion p2p, last weights (`-- insertion`; 5 + 5 videos: `background` 11–15 / `random-target` 21–25) | 0, 0, 0, 0, 0 / 61.3, 42.7, 0, 61.3, 13.3 % (demo 70 %) | 0.17–0.97 / 0.60–0.97 | 0.0–1.6 % |
//! | Insertion l2l, last weights (same videos) | 0 % on all ten | 0.11–0.54 | 0.06–97 % |
//! | Insertion p2p, last weights, augmentation on (`AUG=1`) | 0, 0, 14.7, 0, 0 / 60.0, 20.0, 4.7, 62.7, 60.7 % | 0.04–0.99 | 0–72 % |
//! | Insertion l2l, last weights, augmentation on | 0 % on background / 0.7, 46.7, 0, 10.0, 0 % | 0.16–0.49 | 0.01–97 % |
//! | **the default since session 4** (chained reward, H 40; seed 1, 400 iterations, `QUICK=1 ROBOT=1`) | 0 % on all four; robot 0, 0, 0, 0, 0, 1.3 % | 0.86, 0.57, 0.32, 0.90; robot means 0.77, 0.51, 0.49 | 0.00–0.16 % |
//! | **the default since session 5** (chained H 40, ±35° rotation; the corner alternatives count; `QUICK=1 ROBOT=1`) | background 0, 0; random-target 3.3, 0 %; robot 0 % on all six (demo 0 %) | 0.14, 0.48, 0.54, 0.97; robot means 0.84, 0.87, 0.64 | 0.00–52 % |
//! | Edge (p2l, 20 keypoints), the session-3 default (400 iterations, best weights; `QUICK=1`) | 0 % on all four (demo 0 %) | 0.99, 0.43, 0.94, 0.72 | 0.0–1.0 % |
//! | Rim (p2c, 10 keypoints), the session-3 default (same) | 0 % on all four (demo 0 %; no correct candidate on the diagnosed demo frames) | 0.88, 0.93, 0.28, 0.71 | 0.0–0.1 % |
//! | — the session-4 default, RSW off (`NORSW=1`) | 0 % on all four | 0.99, 0.83, 0.68, 1.00 | 6.4, 0.02, 0.74, 0.00 % |
//! | — the session-4 default, GCR off (`GCR=0`) | 0 % on all four | 0.20, 0.87, 0.70, 1.00 | 2.1, 0.06, 0.73, 0.00 % |
//! | Edge, the session-4 default (chained, H 40; 400 iterations, `QUICK=1`) | 0 % on all four (demo 0 %) | 0.97, 0.11, 0.98, 0.95 | 0.00–0.03 % |
//! | Rim, the session-4 default (same) | 0 % on all four (demo 0 %) | 0.92, 0.87, 0.16, 0.63 | 0.3–13 % |
//! | **Rim, the session-6 default** (40 keypoints onto detected ellipses, ellipse points snapped to detections, closed at 4 px; QUICK, seed 1) | background 0, 10.7 %; random-target **41.3, 54.0 %** (demo 61 %; seeds 2, 3 below) | 0.81, 0.78, 0.99, 0.69 | 0.00–0.02 % |
//! | **Rim, session 7** (the same front end, vgs-eval's judge with conic nodes on the projected conic; full protocol, seed 1) | background 0, 10.7, 1.3, 0, 0 %; random-target 41.3, 54.0, 0, 52.0, 14.7 % (session 7 notes below) | 0.81, 0.78, 0.99, 0.69 (videos 11, 12, 21, 22) | 0.00–0.02 % |
//! | Edge (p2l, 20 keypoints, 200 iterations, augmentation on) | 0 % on all four | 0.07, 0.13, 0.29, −0.03 | 50–100 % |
//! | Rim (p2c, 10 keypoints, 200 iterations, augmentation on) | 0 % on all four | 0.68, 0.92, 0.25, 0.19 | 2–5 % |
//!
//! Insertion p2p is the one kernel whose demo selection is the truth: the pen tip onto the cap
//! opening on every one of the first 100 demo frames (after that the tip is inside the cap).
//! Here the objective is right: the truth earns 37.8 and the trained top-1 38.3 (seed 1) and
//! 36.3 (seed 2). What falls short is generalisation.
//! Measured with the last weights (before [`best`]):
//! - Seed 1: demo 70 %; `random-target` 35.7 % mean (61 % on two of the five videos);
//!   `background` 0 %.
//! - Seed 2 (`SEED=2 QUICK=1`): demo 90 %; `random-target` 68.7 / 15.3 %; `background`
//!   0 / 22 %.
//! - Seed 3: demo 80 % at iteration 200, then a drift to 0 % by iteration 400; `random-target`
//!   0.7 / 0 %.
//!
//! With the best weights by `J` (the default now), seeds 1 and 2 are unchanged within a few
//! points. Seed 3 keeps its selection: demo 84 % over the first 100 frames, `random-target`
//! 60.0 / 58.0 %. Over the three seeds, `random-target` 21–22 averages 52 % and `background`
//! 11–12 averages 4 %. On the full 5 + 5 protocol, seed 1 with the best weights scores
//! `random-target` 61.3, 43.3, 0, 61.3 and 13.3 % (mean 35.8 %) and `background` 0 % on all
//! five.
//!
//! With labels (`--example supervised -- insertion`), and a correct candidate on every test
//! frame, the network reaches 100 % on the demo and on `random-target` 21, so target poses are
//! learnable. `background` 11 is not learnable the same way: 25 % without augmentation, 40 %
//! with the hue ±π augmentation, 8 % with the mild one. Standardising each patch per channel
//! (`LCN=1`, training and test) gives 30.7 % (30.0 % with augmentation); on Sorting the same
//! change gives 100 / 86.7 / 99.3 %, against 98 / 82.7 / 94.7 % without it. There the table
//! turns blue under a blue cap, and that is a limit of the patch encoder, not of the objective.
//!
//! Edge and Rim are bound by the front end at the learner's keypoint counts: a correct p2l
//! candidate was followed on 14 of 105 moving Edge transitions, and no correct p2c candidate
//! exists on any diagnosed Rim frame (10 keypoints; the front-end bar was measured uncapped).
//!
//! The regularisers (issue 4's two figures, measured with augmentation on): with RSW the mean
//! residual mass outside the top-10 on the test frames is 0.07 %, without it 2.5 % (35×
//! larger; the paper reports ≈ 75 % vs < 0.1 %: our softmax sharpens from the reward alone
//! once the convolutions learn).
//! With GCR off conAcc does **not** drop here (mean 0.95 vs 0.78 with it; the default's mean
//! is pulled down by one video, 0.18), so the issue's second figure is not reproduced; GCR
//! does sharpen the selection (residual 12 % without it).
//!
//! **No accuracy target is met** (Sorting ≥ 95 %). What the tracked reward changed: the
//! selected association now *is* a closing block-to-tray association on every frame of the
//! demo and the test videos (with augmentation: error 258 → 43 px along the demo; conAcc ≈ 0.98
//! on three of four test videos; the paper's < 0.1 % residual mass), where the independent reward picked a far
//! pair, then a rigid pair, then the placed pair. What it did not fix: the *exact* points.
//! With frozen convolutions the selection was the L corner with a printed dot on the block's
//! face that ends 20 px from it (a near-miss); with trained convolutions another tray corner
//! with a block point. Per transition the true pair is in the top 4 % of shrinking
//! candidates (`--example tracked_truth`), but only the last ≈ 10 frames of the approach
//! separate it from its near-misses, and there KLT often loses the block corner (it slides over
//! the mark). Levers not yet tried: more keypoints on the parts, a return (multi-step) reward
//! with a tracker that survives the final approach, a per-frame softmax over fewer, longer-lived
//! candidates. The end-only closure term (`closure`, `closure_end_only`): with γ = 0.5 (frozen
//! convolutions) the true pair's rank fell from ≈ 40 to ≈ 250; with γ = 0.1 at β = 3 / floor
//! 3 (trained convolutions) the top-1 is correct on the placed frames only and static during
//! the carry (oracle Σ r 1.35 against the truth's 13.6) — the end configuration again.
//!
//! A bug found in session 2: the encoder's convolutions multiplied by a copy of their weights
//! taken at construction, so training (and loading) never changed them; every number of
//! session 1 was measured with random convolutions. Fixed in `vgs-model` (regression test
//! `encoder_uses_the_current_conv_weights`).
//!
//! **Objective or optimiser? The objective** (sessions 2–3). The sorting example's oracle line
//! sums the tracked reward `tanh(−βΔ)` over the demo's 107–108 moving transitions for a hard
//! selection, the true associations (mean change of the correct, followed candidates) against
//! the trained top-1. Under every error scale tried, some trained selection that is wrong on
//! (almost) every demo frame earns more than the truth:
//!
//! | scale, β (no augmentation unless noted) | truth | trained top-1 (wrong) |
//! |---|---|---|
//! | log, floor 10 px, β 10 (the default) | 32.3 | 42.2 (24.4 with augmentation, 32.4 with τ = 8) |
//! | log, floor 3 px, β 3 | 13.6 | 21.3 (seed 1), 13.2 (seed 2) |
//! | pixels, β 0.1, end-only closure γ 0.1 | 34.1 | 40.7 (seed 2) |
//! | pixels, β 0.3, end-only closure γ 0.1 | 56.4 | 67.4 |
//!
//! So a better optimiser alone would not help. Why: `--example credit` gives every candidate of
//! every moving frame its own tracked reward. The best correct candidate's rank among the
//! frame's ≈ 1,100 has quartiles 29 / 72 / 193 (β 3, floor 3, gap 2). Floors of 30–100 px or
//! β of 10–30 barely move it (30–32 / 73–83 / 206–250). Gaps up to 8 make it worse
//! (89 / 229 / 408), because KLT loses the block corner more often. The best-credited
//! candidates (`DUMP=1`) are pairs of two points on the moving arm and hand, and T-junctions
//! where the arm crosses the table's far edge: their separation changes at every step as the arm
//! turns. Fitting the network straight to these credits (cross-entropy) gives demo Acc 2 %,
//! test 3.3 / 0.7 %. Suppose only associations that mix moving and still points count
//! (`MIXED=1`, a prior that the demonstrator carries one part to a still target). Then the
//! median rank improves from 72 to 43–53, and block-to-tray near-misses still outrank the truth.
//!
//! The closest configuration so far uses pixel errors with an unsaturated β = 0.1 and the
//! end-only closure γ = 0.1 (`PIXELS=1 BETA=0.1 GAMMA=0.1`, third argument `1`). With seed 1:
//! - the target point is the L's inner corner on every demo frame, and the demo Acc is 40 %;
//! - test Acc is 40.7 / 4.0 / 48.0 / 29.3 %, the first non-zero test accuracy
//!   (conAcc 0.98 / 0.86 / 0.98 / 0.88).
//!
//! Seeds 2–4 reach demo Acc 0, 0 and 23 % (the placed frames only), with oracle sums of 40.7,
//! 41.7 and 42.1 against the truth's 34.1. γ 0.05 or 0.3, β 0.03 or 0.3 and lr 2e-3 are all
//! worse (demo Acc 0–23 %, correct on the placed frames only). It is not the default: one seed
//! of four is luck.
//!
//! **Selection consistency** (`--example consistent_path`). A Viterbi search finds the best hard
//! selection over the demo, with each candidate linked to the next frame by KLT and a penalty α
//! per switch of association. At the default β 10 / floor 10 the best path is 15 % correct
//! (α = 2). With a *linear* reward (β 1–3 at floor 10) and a large α, the best followed
//! association earns less than the truth, counted without its switch penalties:
//! - β 3: 11.3 (one switch) against 14.1;
//! - β 1: 2.7 (no switch) against 4.4.
//!
//! But the truth is linked on only 128 of 148 steps: KLT loses the block corner. With switches
//! cheap, hopping selections win again. The tracked-consistency term
//! ([`objective::ObjectiveConfig::consistency`], off) is the trainable form of that penalty: it
//! pays `α_c Σ g_{t,j} g_{t',k}` over linked candidates.
//! - Counting every link, the selection collapsed onto two tray corners (a static pair is always
//!   linked): β 10 with α_c 0.5, and β 3 / floor 10 with α_c 0.1.
//! - Counting only links of associations that move at least the transition's mean, it picks a
//!   tray corner with a block point: demo Acc 0 % at β 10 / α_c 0.3 and at β 3 / floor 10 /
//!   α_c 0.1. The oracle sums are 39.2 against 32.3 and 13.4 against 12.1.
//!
//! **A return over a horizon** (session 4, [`chain`], [`objective::RewardForm::Chained`], now the
//! default).
//! `--example horizon` gives every candidate of every demo frame the credit `φ(E_t) − φ(E_s)`,
//! its points followed frame by frame up to `H` frames on (`s` the last frame they all reach,
//! `φ = ln(e + f)`). The rank of the best correct candidate per frame (quartiles, Sorting,
//! ≈ 1,140 candidates):
//!
//! | horizon, scale | rank quartiles |
//! |---|---|
//! | 1 frame, floor 3 | 27 / 83 / 214 |
//! | 15 frames | 10 / 44 / 95 |
//! | 40 frames | 7 / 26 / 50 |
//! | 80 frames | 6 / 6 / 16 |
//! | to the end (150) | 5 / 6 / 15 |
//! | 80, covered points end, closed below 12 px, floor 1 | 2 / 4 / 34 |
//! | Insertion p2p, 40, covered points end, closed 12 px, floor 1 | **1 / 1 / 20** |
//!
//! The candidates above the truth on Sorting (`DUMP=1`) are other corner pairs the demonstrator
//! closes too: a block corner onto a corner of the dark slot (the block fills the slot), and tray
//! points KLT dragged onto the arriving block (which the cover rule removes). Their image error
//! at the goal is 1–7 px, the truth's ≈ 9–10 px (the detected corners of block and mark never
//! coincide). Requiring the candidate's points to survive the whole horizon makes it worse
//! (42 at H 40): KLT loses the block corner on the final approach.
//!
//! Trained (`HORIZON=H LOGR=1 CLOSED=12 BETA=1`, QUICK; p2p top-1 Acc on random-target
//! 21 / 22, background 11 / 12):
//! - Insertion p2p, H 40 (these settings are now the defaults), random-target 21 / 22 against
//!   the one-step reward:
//!
//!   | weights seed, iterations | one-step tracked | chained, H 40 |
//!   |---|---|---|
//!   | 1, 300 | 60.0 / 36.0 % (demo 80 %) | **85.3 / 63.3 %** (demo 83 %) |
//!   | 2, 400 | 72.0 / 16.7 % (session 3) | **70.7 / 36.0 %** (demo 92 %) |
//!   | 3, 400 | 60.0 / 58.0 % (demo 56 %) | **61.3 / 59.3 %** (demo 83 %) |
//!
//!   Mean 62.7 % against 50.5 %, better on every seed (by 26, 9 and 1 points per seed).
//!   Background 11 / 12 stays at 0–1.3 % either way. l2l (seed 1) random-target 1.3 / 79.3 %.
//! - Insertion, the full 5 + 5 protocol, seed 1, 400 iterations (the defaults): p2p
//!   random-target 64.0, 53.3, 16.0, 56.0, 12.7 % (mean 40.4 %; one-step, session 3: 61.3,
//!   43.3, 0, 61.3, 13.3 %, mean 35.8 %), background 0, 18.0, 0, 0, 0 % (one-step: 0 on all
//!   five); l2l random-target 1.3, 79.3, 2.7, 21.3, 5.3 % (one-step: 0 on all ten videos),
//!   background 0 %.
//! - Sorting, H 40 (the defaults), seed 1, 400 iterations: demo 0 %, test 0 % on background and
//!   random-target 11–12 / 21–22 (conAcc 0.32–0.90), robot random-target / camera / occlusion
//!   31–32 / 41–42 / 51–52: 0, 0, 0, 0, 0, 1.3 % (conAcc 0.36–0.97). The oracle puts the truth
//!   above this run's top-1 (Σ r 4.63 against 3.03), but with seeds 2 and 3 (demo 0 %, test
//!   0–0.7 %) the trained top-1 out-scores it (5.15 and 5.26). So the chained signal still
//!   admits wrong selections worth more than the truth on Sorting — the slot-corner pairs that
//!   `--example horizon` ranks above it per frame.
//! - Sorting, H 80, seed 1, 300 iterations: demo 0 %, test 0 % (conAcc 0.31–1.00). The oracle
//!   now puts the truth level with the trained top-1 (Σ r 4.63 against 4.50; the one-step
//!   default: 32.3 against 42.2): the signal no longer prefers a wrong association, but the
//!   optimiser does not find the true one (its rank on the demo is 137 at the end).
//!
//! The chained precompute takes 8.3 s at H 40 and 8.9 s at H 80 on the Sorting demo (medians),
//! against 2.4 s for the one-step tracks (BENCHMARKS.md).
//!
//! **Session 5: what the measurements were blind to.** A breakdown of every wrong top-1 (which
//! of the kernel's roles its points touch) and a count of the frames that hold a correct
//! candidate at all (`--example sorting` prints both) showed three things.
//! - *l2l had almost nothing to choose from.* Segment pairs held a correct pen–cap pair on
//!   0 / 51 / 2 / 121 of the 150 frames of background 11 / 12 and random-target 21 / 22: the
//!   pen's and cap's silhouettes break into 8–20 px pieces and the detector kept segments of
//!   20 px and more. At 8 px (`vgs-vision`'s default now) the same videos hold one on
//!   150 / 142 / 45 / 150 frames. The correctness test of line roles now also checks the
//!   line's direction (within 10°, ALGORITHM.md §5.4; short segments across the band no
//!   longer count). Insertion l2l, seed 1, QUICK: background 82.7 / 0 %, random-target
//!   8.0 / 90.7 % (before: 0 / 0 / 1.3 / 79.3 %, by the region test alone). The full 5 + 5
//!   protocol (seed 1, 400 iterations): background 11–15 82.7, 0, 90.0, 0, 0 %, random-target
//!   21–25 8.0, 90.7, 2.0, 72.7, 0 % (mean 34.6 %, before ≈ 11 %); frames holding a correct
//!   pair 150, 142, 142, 0, 149 / 45, 150, 90, 143, 139 of 150. p2p on the same videos is
//!   unchanged (0, 18.0, 0, 0, 0 / 64.0, 53.3, 16.0, 56.0, 12.7 %).
//! - *Sorting's truth was one of four equal answers.* The block's other bottom corners, each
//!   with the slot corner it lands on, close the task as well; the truth now lists them as
//!   alternatives (`vgs-sim`). Per-frame credit ranks of the best correct candidate
//!   (`--example horizon`, quartiles; before → with the alternatives): H 1 27 / 83 / 214 →
//!   12 / 43 / 120; H 40 7 / 26 / 50 → 6 / 13 / 40; H 80 6 / 6 / 16 → 5 / 6 / 10; H 150
//!   5 / 6 / 8; H 80 with the cover rule (`NCC=0.8`) 3 / 4 / 8. Trained, nothing changes: demo
//!   0 % and test 0 % at H 40 and at H 80 (QUICK, seed 1). The trained top-1 pairs a tray
//!   point with a point of the hand or block that approaches it without closing (‖E‖ 61–75 px
//!   at the goal).
//! - *What still out-ranks the truth on Sorting* (`DUMP=1`): a static tray point that the
//!   arriving block covers, paired with the block corner passing over it at that moment (its
//!   track ends there, so the pair is measured "closed"); hand points arriving next to a tray
//!   corner. Giving no credit to candidates whose point got covered (`COVERZERO`) or whose
//!   still point was lost (`STATICLOST=3`) moves H 80 to 3 / 5 / 9 and 2 / 4 / 12, H 40 to
//!   4 / 12 / 30 and 5 / 13 / 34: not enough to try in training.
//! - *Edge's line is a segment, and its demo hardly moved.* p2l over 20 keypoints held a
//!   correct candidate on 13–47 % of the frames (coverage report, seeds 1, 11, 21); keypoints
//!   onto detected segments (`source = "keypoints+segments"`, 60 keypoints × 30 segments,
//!   ≈ 1,760 candidates) on 142–150 of 150. Trained (QUICK, seed 1, 400 iterations) it still
//!   learns 0 %: the demo's tip started 21 px from the edge's line (its start offsets cancelled
//!   in the image; `vgs-sim` now starts it 93 px away). With that fixed it is 0 % again
//!   (demo 0 %, every test top-1 on the ruler's edge but with the wrong point): the selection
//!   is the converse constraint — a ruler point near the goal onto the line of the stylus's
//!   silhouette, which closes as well (oracle Σ r 4.74 against the truth's 3.61). Keypoints
//!   onto segments stay an option, not the Edge default.
//! - *Patch rotation pays under the chained reward.* ±35° per patch (`augment`) lifts Insertion
//!   p2p on random-target 21 / 22 on every seed (98.0 / 78.7, 65.3 / 60.7, 62.7 / 62.0 %
//!   against 64.0 / 53.3, 70.7 / 36.0, 61.3 / 59.3 %; mean 71.2 against 57.4 %), so it is the
//!   default now, except for kernels fed by segment endpoints (l2l), which it costs (see
//!   [`augment`]). The l2l figures above were measured without rotation, and l2l still trains
//!   without it. The full 5 + 5 protocol with the new defaults (seed 1, 400 iterations): p2p
//!   random-target 21–25 98.0, 78.7, 64.0, 74.7, 54.7 % (mean **74.0 %**, before 40.4 %),
//!   background 11–15 0 % on all five (before 0, 18.0, 0, 0, 0 %); l2l identical to the
//!   figures above.
//! - *Insertion p2p on a new table is not a coverage problem*: every background frame holds a
//!   correct candidate, and the wrong top-1s touch neither role (background 11: 142 of 150
//!   frames, residual mass outside the top-10 97 %): the scorer does not recognise the parts
//!   on the new table (a blue table under a blue cap on seed 11).
//!
//! Next levers: for Sorting, credit that does not reward a point for being covered (a pair is
//! closed only if both points are still seen there), and an optimiser that finds the
//! associations the signal does rank first (the demo's top-1 is not the oracle's); for Edge, a
//! way to tell the tool's point onto the target's line from the converse (the line of a p2l
//! candidate on the part that stays still); for Insertion p2p, appearance that survives a new
//! table.
//!
//! **Session 6: Rim learns; a new table is still not learned.**
//! - *p2c from detected ellipses, Rim's default now* ([`skill::PointSource::KeypointsEllipses`],
//!   `vgs_vision::EllipseDetector`): 40 keypoints, each onto five points of each of up to 8
//!   detected ellipses (≤ 320 candidates, against 1,260 quintuples of 10 keypoints, which held
//!   the rim on no frame). Frames with a correct candidate on the test videos: 142, 134 / 122,
//!   137 of 150. Two more changes were needed before anything was learned, both measured on
//!   Rim (QUICK, 400 iterations):
//!   - the ellipse's points are snapped to the next frame's ellipse points in the chained
//!     tracks ([`chain`]; near where they were, else near where KLT puts them): on an edge
//!     KLT slides along the curve, and the passing stylus dragged the rim points 5–11 px
//!     towards itself, which made a stylus point above the tip "close";
//!   - an ellipse kernel closes at 4 px ([`objective::FITTED_CLOSED_PX`]), not 12: a stylus
//!     point 13–16 px above the tip, which never reaches the rim, was "closed" as well as the
//!     tip.
//!
//!   Seed 1 (background 11 / 12, random-target 21 / 22): KLT and 12 px 0 / 0, 0 / 4.0 %
//!   (demo 0 %); detection only 0 % on all four; 4 px only 0 / 0, 0.7 / 2.7 %. With both:
//!
//!   | weights seed | demo | background 11 / 12 | random-target 21 / 22 |
//!   |---|---|---|---|
//!   | 1 | 61 % | 0 / 10.7 % | 41.3 / 54.0 % |
//!   | 2 | 61 % | 0 / 36.0 % | 42.7 / 54.0 % |
//!   | 3 | 61 % | 0 / 0 % | 48.7 / 53.3 % |
//!
//!   Mean 28.4 % over the twelve (0 % before); random-target 49.0 %, background 7.8 %. The
//!   bar is 80 %. Two
//!   other snapping rules measured lower: ellipse points that follow detections from where
//!   they were only (seeds 1 / 2 / 3: 0 / 0, 51.3 / 57.3; 0 / 26.0, 7.3 / 54.0; 0 / 22.0,
//!   49.3 / 53.3 %, mean 26.7 %), and KLT first, then the detection near it (seed 1: 0 / 0,
//!   6.0 / 52.0 %). The demo is right up to the contact (frames 0–90) and wrong after: there
//!   the tip meets the rim's edge and its keypoint merges with the rim or is lost (no correct
//!   candidate on the last ≈ 40 frames). The same two rules for p2l onto segments
//!   (`keypoints+segments`, Edge) measured 0 % on all four videos (demo 0 %), so they apply
//!   to ellipses only ([`skill::PointSource::fitted_nodes`]).
//!
//!   60 keypoints instead of 40 (480 candidates): seeds 1 / 2 background 0.7 / 0, 0 / 32.7 %,
//!   random-target 55.3 / 54.7, 52.0 / 52.0 % (mean 30.9 % against 29.8 % on the same
//!   videos and seeds), the same frames with a correct candidate and the same 60 % demo: no
//!   reason for 50 % more candidates, so 40 stays.
//!
//!   The full 5 + 5 protocol (seed 1): background 11–15 0, 10.7, 1.3, 0, 0 % (mean 2.4 %),
//!   random-target 21–25 41.3, 54.0, 0, 51.3, 14.7 % (mean 32.3 %); frames with a correct
//!   candidate 142, 134, 119, **48** (the checker table), 102 / 122, 137, 147, 141, 138 of
//!   150. Random-target 23 and 25 fail with the truth on ≥ 138 frames, so the choice is at
//!   fault there.
//!
//!   Through the CLI: `vgs learn DEMO --skill rim` (a `vgs sim --task rim` demo, weights seed
//!   0, 400 iterations) reports demo Acc 60.0 % and took 271 s with a clean-clone CI build
//!   beside it; `vgs infer` on random-target 21 gives Acc 41.3 %, conAcc 0.99.
//! - *Surface randomisation* ([`surface`], off): the table under the parts re-textured in the
//!   training patches. It does not make Insertion p2p carry over to a new table (background
//!   0 → 13.8 % over three seeds) and costs random-target (71.2 → 43.4 %); measured in
//!   [`surface`]. With labels (`--example supervised`) the failures are the cases where a
//!   part's colour matches the new table (blue cap on blue fabric, white pen on marble), and
//!   patch sizes 16, 24 and 48 (against 32) do not help either (background 11 / 12: 0 / 0,
//!   2.7 / 6.0, 41.3 / 7.3 against 37.3 / 46.0 %).
//! - *The regularisers on Insertion* (QUICK, seed 1, 400 iterations, the defaults; p2p and l2l
//!   on background 11 / 12 and random-target 21 / 22, eight figures each):
//!
//!   | run | mean Acc | mean conAcc | mean residual mass outside the top-10 |
//!   |---|---|---|---|
//!   | defaults | 44.8 % | 0.48 | 16.5 % |
//!   | RSW off (`NORSW=1`) | 30.3 % | 0.43 | **30.9 %** |
//!   | GCR off (`GCR=0`) | 26.5 % | **0.45** | 18.0 % |
//!
//!   RSW off almost doubles the residual mass (background p2p 93 % on both videos, against
//!   82 / 45 %; random-target p2p reaches 90.0 / 90.7 % though). GCR off lowers conAcc a little
//!   (random-target 0.64 → 0.52 over both kernels). Both are one seed: smaller effects than
//!   the paper's ≈ 75 % against < 0.1 %.
//!
//! **Session 7: Rim's goal frames are judged right; keeping the rim under the stylus does not
//! help learning.**
//! - *The judge rejected Rim's true association on every goal frame.* A detected ellipse puts
//!   its five nodes all round the rim, and the stylus resting on the rim hides the band under
//!   one of them, so the region test failed whatever was selected. A conic role's node now
//!   also counts on the role's projected conic (vgs-eval `conic_node_agrees`, within twice
//!   the tolerance). The examples (`tests/common`) now judge with vgs-eval's `KernelJudge`
//!   itself, as `vgs learn` / `vgs infer` do, instead of a copy of the region test (Insertion:
//!   the same counts on every diagnosed demo frame; the full protocol's l2l moved by ≤ 0.7
//!   points on two videos). Rim test frames with a correct candidate (full protocol):
//!   background 144, 139, 144, 51, 106 (session 6: 142, 134, 119, 48, 102), random-target
//!   148, 147, 149, 144, 149 (122, 137, 147, 141, 138). Learned Rim (the defaults, seed 1):
//!   background 0, 10.7, 1.3, 0, 0 % (2.4 %), random-target 41.3, 54.0, 0, 52.0, 14.7 %
//!   (32.4 %): session 6's figures but for 52.0 against 51.3 % on video 24.
//! - *The ellipse detector loses the rim under the stylus* (vgs-vision): 150 RANSAC samples
//!   missed the disc's edge where a cross-hair links it into a long contour, and an arc cut by
//!   the stylus was fitted alone. [`vgs_vision::EllipseConfig::occlusion_robust`] samples on
//!   while the inlier share says a clean sample may be missing (≤ 600) and refits ellipses over
//!   the edges of all contours near them: demo frames 105–135 (every 5th), which held no
//!   correct candidate, then all do, most at |E| ≈ 1 px (`--example demo_truth`), and the test
//!   frames with a correct candidate rise to 149, 140, 148, 56, 106 / 150, 150, 150, 148, 149.
//!   But the kernel learned from them is worse on new target poses, so it is **not the
//!   default** (`ELLROBUST=1` in the examples):
//!
//!   | detector build (all with the new judge) | seed 1 full protocol, background / random-target | QUICK seeds 1 / 2 / 3 (background 11, 12, random-target 21, 22) |
//!   |---|---|---|
//!   | session 6 (the default) | 2.4 % / 32.4 % | 0, 10.7, 41.3, 54.0 / 0, 36.0, 42.7, 54.0 / 0, 0, 48.7, 53.3 % (session 6's; mean 28.4 %) |
//!   | both steps, first build | 2.0 % / 48.1 % | 0, 10.0, 56.0, 56.0 / 0, 1.3, 0, 57.3 / 0, 24.7, 8.7, 54.0 % (mean 22.3 %) |
//!   | both steps, with the speed-ups | 0 % / 33.3 % | — / 0, 20.7, 2.7, 56.7 % / — |
//!   | both steps, with the review's fixes (`occlusion_robust`) | 2.1 % / 7.3 % | 0, 1.3, 2.7, 22.0 / 0, 20.0, 3.3, 56.0 / 0, 14.0, 8.0, 50.7 % (mean 14.8 %) |
//!
//!   Random-target 21 is the swing video: 41–49 % on every seed with the session-6 detector,
//!   0–9 % on most seeds with the occlusion steps. There the top-1 is the rim's ellipse with
//!   a stylus point above the tip (`TOPDUMP=15`: its error falls 69 → 9 px, it never reaches
//!   the rim). Per video the learned Rim is bimodal: ≈ 55 % (right until the contact, wrong
//!   after: the demo's top-1 after the contact is a stylus point 11 px off the rim) or ≈ 0 %.
//! - *Negative results.* β = 0.3 instead of 1 for the chained reward (to keep gradient where
//!   the tanh saturates: a transition's two frames share one tanh, so a selection that closes
//!   on the first frame leaves the second almost no gradient): Rim seeds 1 / 2 background
//!   0 / 16.0, 0 / 20.7 %, random-target 1.3 / 56.0, 43.3 / 57.3 %; Sorting demo 0–23 %
//!   during training, test 0–6 % (β 0.1: 0–0.7 %). Ellipse kernels closed at 6 px instead
//!   of 4 ([`objective::FITTED_CLOSED_PX`]; with the occlusion steps on): demo Acc 0 %
//!   (≈ 60 % at 4 px), Rim seeds 1 / 2 background 0.7 / 19.3, 0 / 1.3 %, random-target
//!   4.7 / 58.0, 2.7 / 57.3 % (the same build at 4 px, seed 2: 0 / 20.7, 2.7 / 56.7 %). Segment endpoints' patches turned to their
//!   segment ([`skill::KernelSettings::oriented_segment_patches`], off): Insertion l2l,
//!   seed 1, background 11 / 12 0 / 0 % with it against 82.7 / 0 % without, random-target
//!   21 / 22 1.3 / 0.7 % against 8.0 / 91.3 %; p2p unchanged. A Gaussian window on patches
//!   (supervised check, `MASK=8`): Insertion background 11 21.3 % against 40.0 % without it,
//!   background 12 0.7 % against 0 %.
//! - *RSW on the test settings* (Insertion, QUICK, seed 1): without RSW (`NORSW=1`) the
//!   residual mass outside the top-10 is 93.4 / 93.3 % on p2p background (82.4 / 45.4 % with
//!   it) and 0.00–0.11 % on random-target either way: the regulariser matters where the
//!   scorer is unsure. p2p random-target Acc is 90.0 / 90.7 % without it (98.0 / 78.7 %).
//! - *Insertion p2p after the insertion* (`TOPDUMP=10`, seed 1): on random-target 22 the
//!   top-1 is right on frames 0–110 and wrong from 120 on, where it pairs the point at the
//!   opening with the cap's far end (61 px away). Once the tip reaches the opening the two
//!   corners are one detection (the detector's 8 px non-maximum suppression), so the goal
//!   state offers no tip–opening pair, only that point with a neighbour inside the 3 px
//!   tolerance; training never sees the goal state directly (still transitions are
//!   skipped). These ≈ 30 frames are most of what random-target 22 (78.7 %) and 24 (74.7 %)
//!   miss. The same goal-state gap as Rim's after the contact.
//! - *Sorting's credit, per frame* (`--example horizon`, H 80, `HINGE=12 LOGR=1 NCC=0.8`):
//!   the truth's rank quartiles are 2 / 3 / 8, and the pairs above it score within 0.04 of it
//!   (2.97 against 2.93 at frame 16): hand and block points that end 10–15 px from a tray
//!   point, inside the 12 px closure. The signal cannot tell them apart on one demo.
//!
//! **Session 8: single-seed figures do not carry over between machines, and vary ±20 points
//! between weights seeds; four changes for Insertion's goal state and new tables are
//! negative.** (Insertion, `--example sorting -- insertion 400`, full 5 + 5 protocol; p2p
//! random-target Acc per video and mean; background stayed 0 % in every run below except
//! where noted.) A run without `SEED` uses weights seed **0**, `TrainConfig`'s default (and
//! `vgs learn`'s); the sections above call such runs "seed 1", after the demo's scene seed.
//! - *The same code on another machine.* The default build of session 7 (commit `e5227d8`),
//!   re-run here (2 cores, AMD EPYC without AVX-512), gives weights seed 0 p2p random-target
//!   99.3, 77.3, 82.7, 100, 74.0 % (86.7 %), where session 7 measured 98.0, 78.7, 64.0,
//!   74.7, 54.7 % (74.0 %), and l2l background 36.0, 0, 53.3, 0, 0 %, random-target 7.3,
//!   30.7, 0, 58.0, 0.7 % (session 7: 82.7, 0, 90.7, 0, 0 / 8.0, 91.3, 2.0, 72.7, 0 %). Each
//!   run here is deterministic (three runs with the same l2l settings gave identical l2l
//!   figures, and `--example ensemble` reproduced seeds 2 and 3 exactly), so the difference
//!   is floating-point rounding, which training amplifies. Compare runs only on one machine
//!   and over seeds.
//! - *Rim on this machine* (`-- rim 400`, weights seed 0, the session-7 default): background
//!   0 % on all five, random-target 55.3, 56.7, 0, 19.3, 0 % (26.3 %; session 7's machine:
//!   2.4 / 32.4 %).
//! - *Seeds.* Weights seeds 1, 2 and 3 give 67.3, 63.3, 29.3, 60.0, 31.3 % (50.2 %), 74.0,
//!   61.3, 38.0, 53.3, 0 % (45.3 %) and 64.0, 64.7, 2.7, 54.0, 59.3 % (48.9 %): seed 0's
//!   86.7 % is the outlier. An ensemble of seeds 1–3 (`--example ensemble`: the candidate
//!   with the largest relevance summed over the three networks) gives 65.3, 63.3, 30.7,
//!   56.0, 56.7 % (54.4 %; background 0 %), above each member's mean but not near the bar.
//! - *Where seed 0 misses.* On random-target 22, 23 and 25 its top-1 touches both roles'
//!   regions on 149, 149 and 146 frames but is correct on 116, 124 and 111: the misses are
//!   session 7's goal-state pairs (the merged tip-and-opening detection with another point).
//!   Seeds 2 and 3 also lose the demo's own goal frames (`demo hits` 1, 1, 9, 5, 8 of 10 on
//!   frames 100–149 for both; seed 0 10 of 10).
//! - *A smaller non-maximum suppression radius* (`NMS=r` in the examples; 8 px is the
//!   default). At 5 or 6 px the tip and the opening stay two detections at the goal:
//!   random-target 22's goal frames then hold correct pairs with |E| = 6 px, where at 8 px
//!   they hold one, with |E| = 15 px (`SEED=22 LIST=3 NMS=6 cargo run --release -p vgs-learn
//!   --example demo_truth -- insertion random-target`), and a frame has ≈ 45 % more keypoints.
//!   Learned:
//!
//!   | radius | weights seed 0 | seed 2 | seed 3 | mean |
//!   |---|---|---|---|---|
//!   | 8 px (the default) | 86.7 % | 45.3 % | 48.9 % | 60.3 % |
//!   | 6 px | 92.0, 80.0, 46.0, 98.7, 64.0 (76.1 %) | 75.3, 64.0, 68.0, 52.0, 51.3 (62.1 %) | 77.3, 64.0, 13.3, 60.0, 0 (42.9 %) | 60.4 % |
//!   | 5 px | 99.3, 77.3, 42.7, 99.3, 25.3 (68.8 %) | — | — | — |
//!
//!   No gain. The goal-state misses become a different error: the top-1 touches only the
//!   opening's role (random-target 22 at 6 px, seed 0: 30 frames), pairing the opening with a
//!   point that is not the tip. (Background 12 reached 27.3 % once, at 6 px on seed 2.)
//! - *Longer transitions* (`MAXGAP=80`: gaps 40–80, so more transitions end in the goal
//!   state): seed 0 65.3, 63.3, 1.3, 58.0, 12.7 % (40.1 %), seed 2 46.7, 58.0, 0.7, 62.0,
//!   0 % (33.5 %); the demo's goal frames are lost on both (`demo hits` 1, 1, 9, 5, 8 and
//!   4, 1, 9, 5, 8).
//! - *The §9 end-only closure term* (γ = 0.1, third argument `1`), seed 0: 97.3, 54.0, 10.7,
//!   50.7, 41.3 % (50.8 %); background 12 8.0 %.
//! - *Patches centred on their own mean* ([`vgs_vision::PatchConfig::centre`], off;
//!   `CENTREPATCH=1`), so that a part on another table differs less, seed 0: background 0 %
//!   on all five, random-target 65.3, 34.7, 66.7, 1.3, 20.0 % (37.6 %).
//!
//! **Session 9: fitting each frame to its own credit, on standardised patches, lifts the new
//! target poses of Insertion p2p and Rim over four weights seeds; the default since.**
//! (`--example sorting -- insertion 400` / `-- rim 400`, full 5 + 5 protocol, session 8's
//! machine; random-target Acc, mean of the five videos, per weights seed. "Before" is the
//! session-8 default.)
//! - *Why seeds 2 and 3 lost the demo's goal frames.* `--example trainer_credit` prints the
//!   trainer's own chained credit per demo frame (the transitions, tracks and still filter of
//!   [`train()`]). On frames 100–114 it ranks the true pair first, by a wide margin (the tip
//!   with the opening 1.76 against 0.72 for a pen-body point with the opening at frame 110),
//!   yet those seeds' top-1 there was the pen-body pair, under the session-8 objective and
//!   under each of the reward variants in the table (`demo hits` 1, 1, 9, 5, 8 of 10 on
//!   frames 100–149 every time; the best weights were those of iterations 392–396, so not an
//!   early snapshot). The reward's gradient on a candidate's score is `g_j(Δ_j − Δ̄)/τ`: it
//!   vanishes for a candidate the network already rates unlikely. On frames 123–149 the credit
//!   itself is wrong: pairs of two points on the withdrawing arm out-score the truth (its rank
//!   2–17).
//! - *The credit-fit term* ([`objective::ObjectiveConfig::credit_fit`]; `CREDITFIT=α` in the
//!   examples, `0` = off; `vgs learn --no-credit-fit`): `−α·½[H(q_t, g_t) + H(q_{t'}, g_{t'})]`
//!   per transition, `q = softmax(c/η)` from the candidates' own credits `c`, α = 1, η = 0.1.
//!   Its gradient on a score is `½α(q_j − g_j)`. With plain patches the demo is then learned
//!   on all 150 frames (seeds 0 and 2), but it generalises worse, as fitting with labels does
//!   (`--example supervised`). With standardised patches (the default now) the demo's last
//!   goal frames are partly lost again: `demo hits` on frames 100–149 are 7, 8, 1, 0, 1 /
//!   6, 5, 3, 1, 5 / 9, 9, 8, 3, 7 / 10, 9, 10, 10, 10 of 10 for seeds 0–3.
//! - *Standardised patches* ([`vgs_vision::PatchConfig::standardise`]; `LCNPATCH=0/1`,
//!   `vgs learn --plain-patches`): each channel divided by its standard deviation plus 0.1
//!   after centring. With labels (`--example supervised`, its own standardisation `LCN=1`
//!   over the whole plane, `ROT=35 NOAUG=1`, 200 iterations) it takes random-target 21 / 22
//!   from 90.7 / 56.7 % to 100 / 98.0 %, and background 11 / 12 from 38.0 / 14.0 % to
//!   0 / 3.3 %.
//! - Insertion p2p, learned without labels:
//!
//!   | change | seed 0 | seed 1 | seed 2 | seed 3 | mean |
//!   |---|---|---|---|---|---|
//!   | before (session 8) | 86.7 % | 50.2 % | 45.3 % | 48.9 % | 57.8 % |
//!   | standardised patches | 57.6 % | 35.7 % | 57.5 % | 67.3 % | 54.5 % |
//!   | credit fit | 46.1 % | — | 25.9 % | — | — |
//!   | credit fit + standardised patches (first build: the fit's target in f32, the fit on l2l too) | 79.5 % | 50.9 % | 55.1 % | **92.9 %** | 69.6 % |
//!   | **the default now** (this build: the target in f64, no fit on l2l) | 77.9 % | 52.5 % | 60.9 % | 83.1 % | **68.6 %** |
//!   | — η = 0.3 | — | — | 52.7 % | — | — |
//!   | — and transitions from the first frame (`FROMSTART=1`) | 85.3 % | 66.1 % | 48.8 % | 55.1 % | 63.8 % |
//!   | one reward tanh per frame instead of one per transition (code not kept) | 55.1 % | — | — | — | — |
//!   | transitions from the first frame alone ([`train::TrainConfig::from_start`], off) | 40.9 % | — | — | — | — |
//!   | both of the last two | 28.7 % | — | 38.9 % | — | — |
//!
//!   Per video, the default now: seed 0 100, 72.7, 78.7, 52.0, 86.0 %; seed 1 65.3, 56.0,
//!   69.3, 12.7, 59.3 %; seed 2 98.0, 56.0, 30.7, 42.7, 77.3 %; seed 3 94.0, 89.3, 75.3, 76.7,
//!   80.0 %. Three seeds of four gain; seed 0 loses 9 points. Background: 0.9, 2.7, 3.5, 0 %
//!   (up to 12.0 % on one video; before 0–0.7 %). The first build's seed 3 gave 100, 96.7,
//!   78.0, 96.0, 94.0 % (92.9 %, the first ≥ 90 % mean on the protocol); the two builds
//!   differ only by rounding in the fit's target on p2p, which training amplifies (session
//!   8's finding), so the spread between them is the noise of one seed's figure. With the
//!   credit fit alone seed 2 reached 41.3 % on background 11.
//! - Rim (p2c), the same two together:
//!
//!   | | seed 0 | seed 1 | seed 2 | seed 3 | mean |
//!   |---|---|---|---|---|---|
//!   | before (session 8) | 26.3 % | 26.7 % | 39.5 % | 34.0 % | 31.6 % |
//!   | credit fit + standardised patches (first build) | 42.4 % | 48.7 % | 55.5 % | 55.7 % | 50.6 % |
//!   | **the default now** | 36.0 % | 58.4 % | 55.3 % | 56.0 % | **51.4 %** |
//!
//!   Per video now: seed 0 52.0, 56.0, 8.0, 52.7, 11.3 %; seed 1 55.3, 76.7, 52.0, 52.7,
//!   55.3 %; seed 2 56.0, 58.0, 54.0, 50.7, 58.0 %; seed 3 56.0, 58.7, 54.0, 53.3, 58.0 %.
//!   Every seed gains; the ≈ 55 % per video is still "right until the tip touches the rim".
//!   Background: 0, 0.5, 15.1, 8.7 % (before 0, 0, 8.4, 1.5 %; background 13 reaches 40.0 and
//!   46.7 % on seeds 3 and 2).
//! - *Why not for l2l.* With both switches on every kernel (the first build), Insertion l2l's random-target
//!   mean over seeds 0, 2, 3 fell from 28.3 % (19.3 / 36.9 / 28.7 %) to 19.2 % (12.3 / 42.3 /
//!   3.1 %), its background from 20.5 % to 10.4 %. Standardised patches alone raise its
//!   random-target (30.9 / 47.9 / 32.9 %, mean 37.2 %) and lower its background (2.0 / 2.3 /
//!   1.6 %); the credit fit alone takes its random-target to 8.4 % (seeds 0, 2). So the
//!   credit fit skips kernels with a line role ([`objective::ObjectiveConfig::for_kernel`],
//!   [`objective::ObjectiveConfig::credit_fit_lines`]): l2l's credit does not rank its truth
//!   first, and the fit learns whatever the credit ranks first. With standardised patches and
//!   no fit, l2l over seeds 0–3 gave random-target 17.9, 34.0, 33.1, 32.9 % (over seeds 0, 2,
//!   3 28.0 % against 28.3 % before) and background 2.3, 15.9, 0.5, 1.6 % (over seeds 0, 2,
//!   3 1.5 % against 20.5 % before): new tables were lost. So kernels with a line role also
//!   keep plain patches ([`skill::KernelSettings::plain_patches`], their default), and l2l
//!   trains as in session 8: with this commit, weights seed 0 gives l2l background 36.0, 0,
//!   53.3, 0, 0 % and random-target 7.3, 30.7, 0, 58.0, 0.7 %, session 8's figures to the
//!   digit, and p2p the per-video figures of the default above.
//! - Sorting with both (QUICK, seed 0): 0 % on all four videos, as before; its credit ranks
//!   rival pairs above the truth. Edge (p2l) has no credit fit (a line role).
//! - Transitions from the first frame rank the truth first on 38 of the goal frames 100–149
//!   instead of 22 (`FROMSTART=1 STEP=1 --example trainer_credit`), yet learned no better.
//! - *Negative results with labels* (`--example supervised -- insertion`, demo / background
//!   11 / 12 / random-target 21 / 22): a wider network (`WIDTH=64 CONV=16,32,64`) 100 / 12.0 /
//!   0 / 38.0 / 7.3 % against 100 / 34.7 / 0 / 100 / 6.7 % (both without rotation); a
//!   narrower one (`WIDTH=16 CONV=4,8,16`, `ROT=35`) 100 / 4.7 / 0 / 90.0 / 36.0 %; luminance
//!   only 95.3 / 15.3 / 0 / 25.3 / 0.7 %; gradients 100 / 40.0 / 0 / 87.3 / 27.3 %.
//! - The standardised-patch runs of seeds 0 and 2 alone used a first build whose variance
//!   took a second pass over the deviations (the same value to rounding); every other run
//!   used the one-pass build of this commit.
//!
//! **Session 10: a resting point that moves is re-anchored for the cover check; Insertion p2p learns
//! its demo's goal frames on every seed.** (`--example sorting -- insertion 400` / `-- rim
//! 400`, full 5 + 5 protocol, session 8's machine; random-target Acc, mean of the five
//! videos, per weights seed; "before" is the session-9 default, re-run here where marked.)
//! - *Why goal frames had no credit for the truth* (`PROBE=t --example trainer_credit`: for
//!   frame `t`'s correct candidates, their backward `‖E‖` over growing gaps and where each
//!   point's backward track ends). On Rim frame 120 the stylus tip's track ended 3 frames
//!   back: it rested on its first step, so the cover check compared its window with that
//!   first one, and while the tip settled along the rim (≈ 0.3 px a frame) the correlation
//!   fell 0.90 → 0.77 in 5 frames. Every goal-frame track of a part at rest against a
//!   static edge ended so, and the truth's backward credit there was 0. Re-anchoring
//!   ([`objective::ObjectiveConfig::cover_reanchor_px`], [`chain`]) takes the tip back to
//!   frame 97.
//! - Learned, over four weights seeds. Three builds of the rule: the *first* took the window
//!   again where KLT put the point *before* checking it, so a step that moved the point was
//!   never checked (a static point dragged by a passing part would not end; found in
//!   review); the second compared each moved step with the frame before (not kept); the
//!   default now checks a moved step against the last window taken and re-anchors only if
//!   it matched ([`chain`]).
//!
//!   | | seed 0 | seed 1 | seed 2 | seed 3 | mean |
//!   |---|---|---|---|---|---|
//!   | Insertion p2p, before | 77.9 % | 52.5 % | 60.9 % | 83.1 % | 68.6 % |
//!   | — first build | 80.3 % | 76.9 % | 68.9 % | 89.1 % | 78.8 % |
//!   | — compared with the frame before | 72.5 % | 70.7 % | 67.7 % | 93.1 % | 76.0 % |
//!   | — **the default now** | 82.5 % | 81.4 % | 61.3 % | 89.9 % | **78.8 %** |
//!   | Rim, before (seed 0 re-run here: the same 36.0 %) | 36.0 % | 58.4 % | 55.3 % | 56.0 % | 51.4 % |
//!   | — first build | 56.8 % | 56.5 % | 55.7 % | 53.9 % | 55.7 % |
//!   | — **the default now** | 55.6 % | 58.9 % | 56.9 % | 54.3 % | **56.4 %** |
//!
//!   Per video, Insertion p2p now: seed 0 100, 77.3, 62.7, 92.0, 80.7 %; seed 1 100, 77.3,
//!   89.3, 57.3, 83.3 %; seed 2 100, 57.3, 32.0, 56.0, 61.3 %; seed 3 100, 78.0, 98.0, 87.3,
//!   86.0 %. Every seed gains (by 0.4–28.9 points), and the demo is learned on all 150 frames
//!   on every seed (`demo hits` 10 of 10 per 10 frames but two 9s on seed 2; before, frames
//!   100–149 were partly lost on seeds 0–2). Background: 0, 5.2, 4.3, 0 % (before 0.9, 2.7,
//!   3.5, 0 %; the first build 5.3, 3.7, 4.4, 8.4 %). The misses left (first build, seed 2):
//!   on random-target 23, 102 of 150 top-1s touch the tip's region but not the opening's; on
//!   22, 29 touch both regions without being correct.
//!   Rim per video now: seed 0 56.0, 57.3, 54.0, 53.3, 57.3 %; seed 1 56.7, 72.7, 54.0, 53.3,
//!   58.0 %; seed 2 57.3, 60.0, 56.0, 53.3, 58.0 %; seed 3 56.0, 58.0, 53.3, 51.3, 52.7 %;
//!   background 1.5, 14.3, 9.5, 6.3 % (56.7 % on background 13 with seed 1). The first
//!   build's: seed 0 56.0, 62.7, 54.0, 53.3, 58.0 %;
//!   seed 1 56.0, 77.3, 54.0, 53.3, 42.0 %; seed 2 56.7, 58.0, 54.7, 50.7, 58.7 %; seed 3
//!   56.0, 58.0, 48.0, 50.0, 57.3 % (background 0.1, 4.0, 8.8, 14.9 %). No video falls to the
//!   ≈ 0–11 % mode any more, but only one passes 60 %: the demo's frames 90–149 are still
//!   lost (`demo hits` 0–1).
//!   The variants below were measured with the first build.
//! - *Re-anchoring at 0.25 px* (`REANCHOR=0.25`, first build): Insertion p2p 67.9, 78.1, 73.9, 99.3 %
//!   (79.8 % mean; seed 3 100, 99.3, 98.7, 99.3, 99.3 %), background 8.4, 5.7, 3.2, 5.7 %:
//!   level with 0.5 px within the seed noise, so 0.5 px stays. A single seed can now pass the
//!   bar; the spread between seeds (68–99 %) is what keeps the mean below it. Neither the
//!   `oracle` line (Σ r of the trained top-1 on the demo, 5.55–5.95) nor the final objective
//!   (`J` −2.5 to −5.0) orders these eight runs by their test Acc, so neither can choose
//!   among restarts without labels. *An ensemble needs no choice:* `--example ensemble --
//!   insertion 0,1,2,3` (each seed's network reproduces its figures above to the digit; the
//!   candidate with the largest relevance summed over the four) gives random-target 100,
//!   99.3, 81.3, 68.0, 96.0 % (**88.9 %**, against 78.8 % for the members' mean and 89.1 %
//!   for the best member), background 0, 20.0, 2.7, 0, 3.3 %. With the default now the same
//!   ensemble gives 100, 80.0, 55.3, 92.0, 100 % (**85.5 %**; members 78.8 % mean, best
//!   89.9 %), background 0 % on all five. Each member trained in ≈ 44 s
//!   there (2 threads, p2p only). Four networks would cost ≈ 4 × 3.9 ms of inference per
//!   frame (≈ 51 fps with the front end's 4.0 ms, under the 60 fps budget); three, ≈ 64 fps.
//! - *A heavier credit fit* (`CREDITFIT=α`, with re-anchoring): Insertion p2p α = 3 92.8,
//!   85.2, 54.4, 99.5 % (83.0 %), α = 5 78.4, 82.3, 55.2, 98.9 % (78.7 %), against α = 1's
//!   78.8 %; Rim at α = 3 55.7, 56.5, 56.0, 50.0 % (54.6 %, background 1.2, 4.1, 18.0,
//!   6.9 %). The paired change at α = 3 (+12.5, +8.3, −14.5, +10.4 points) is well inside
//!   the seed noise, so α stays 1.
//! - *Why Rim still stops at the contact.* After re-anchoring the tip's backward track from
//!   frame 120 ends at frame 97, where the tip crosses the rim's dark edge: KLT reports it
//!   untracked there whatever the forward–backward tolerance (1–3 px), the detection rescue
//!   radius (3 px) or the residual limit (0.15); a 9 × 9 window follows it to frame 75 but
//!   to the wrong place. The ellipse's nodes stop at frames 114–119: the re-fitted ellipse's
//!   nodes slide along it while the stylus covers the rim, and the 3 px snap fails. Moving a
//!   node onto the next frame's nearest conic instead (tried, not kept) took three of the
//!   five back 45 frames, not the tip. Stitching a backward track that ends to a forward one
//!   that ends beside it would join the tip to the rim points it covers (the forward tracks
//!   ending there began at frames 0–1), so it was not tried.
//! - *l2l keeps the first-window check* ([`objective::ObjectiveConfig::cover_reanchor_lines`],
//!   off): re-anchored, its random-target fell from 19.3 to 4.5 % (seed 0) and from 36.9 to
//!   28.1 % (seed 2), its background from 17.9 to 0 % (seed 0; first build). With the
//!   default now weights seed 0 gives session 8's l2l figures to the digit (background 36.0,
//!   0, 53.3, 0, 0 %, random-target 7.3, 30.7, 0, 58.0, 0.7 %). Edge (p2l, a
//!   line role: plain patches, no credit fit, no re-anchoring) is still 0 % on all four
//!   QUICK videos (seed 0; demo 0 %, conAcc 0.46 / 0.87).
//! - *Sorting* (QUICK, seed 0): 0, 0, 0, 3.3 % (before 0, 0, 0.7, 0 %). Its own training
//!   credit (`STEP=5 --example trainer_credit -- sorting`) ranks the truth 9th–38th on the
//!   first frames of transitions 0–75 and 2nd only on 80–85; the truth's credit there is at
//!   most 2.0 against 2.1–2.6 for its rivals: points on the table's far edge where the arm
//!   crosses it (they slide along the edge as the arm moves), the tray's far corner with hand
//!   or block points arriving beside it, and slot corners with block points that pass them.
//!   Keeping a covered still point in place instead of ending its track (tried, not kept)
//!   moved no rank by more than a few places.
//! - *Resuming a checkpoint written before a setting existed* now reads the setting as it
//!   was then (credit fit and re-anchoring off; their serde defaults), not as today's
//!   default, and a refused resume names each differing setting (`objective.credit_fit
//!   (checkpoint false, this run true)`). `vgs learn --no-cover-reanchor --resume` continues
//!   a checkpoint from session 9; one from before needs `--no-credit-fit --plain-patches`
//!   too (its front end was not recorded, so the patches cannot be checked).
//!
//! **Session 11: ensembles of networks from consecutive seeds; Insertion p2p passes 90 % on
//! new target poses with the protocol's demo (not with two others).** (`--example ensemble -- TASK R SEED [KERNEL]`: one kernel trained as
//! an ensemble of `R` members from weights seeds `SEED … SEED + R − 1`, the full 5 + 5
//! protocol; session 8's machine, one thread per run.)
//! - *The members are the single runs.* Member `r` draws everything a single network draws
//!   from `seed` from `seed + r` ([`train`](mod@train)); trained in one run, the four members
//!   of seed 0 reproduce session 10's per-seed figures to the digit (seed 0: random-target
//!   100, 77.3, 62.7, 92.0, 80.7 %; seed 1: 100, 77.3, 89.3, 57.3, 83.3 %, …), and so does
//!   the arithmetic mean of their `g` (session 10's `ensemble` example: 85.5 %). A test
//!   checks that member `r` equals the run of `seed + r`.
//! - *How to combine them* (random-target Acc per video; background below):
//!
//!   | ensemble (weights seeds) | members (mean of each) | mean of `g` | **softmax of the mean scores** | majority vote |
//!   |---|---|---|---|---|
//!   | Insertion p2p, 0–3 | 82.5, 81.4, 61.3, 89.9 % | 100, 80.0, 55.3, 92.0, 100 % (85.5 %) | **100, 80.0, 98.7, 93.3, 86.0 % (91.6 %)** | 89.6 % |
//!   | Insertion p2p, 4–7 | 92.5, 94.9, 78.8, 95.9 % | 100, 98.7, 93.3, 88.7, 100 % (96.1 %) | **100, 98.7, 94.0, 96.7, 100 % (97.9 %)** | 96.4 % |
//!   | Insertion l2l alone, 0–3 | 33.9, 28.9, 11.7, 20.9 % | 32.9 % | 28.4 % | 32.8 % |
//!   | Rim, 0–3 (session 10 build, arithmetic mean only) | 55.6, 58.9, 56.9, 54.3 % | 56.8 % | — | — |
//!
//!   The mean scores are a product of experts: a candidate must be ranked well by every
//!   member, where the arithmetic mean follows whichever member is most confident (on video
//!   23 of seeds 0–3 one member's 32 % pulled it to 55.3 %; the mean scores give 98.7 %).
//!   That is what [`infer`](mod@infer) does. Background for p2p stays low: 0, 0, 0, 0, 0 %
//!   (mean of `g`) and 0, 12.7, 0, 0, 0 % (mean scores) for seeds 0–3, 7.1 and 5.2 % mean
//!   for seeds 4–7 (the members 0–40.7 % per video).
//! - *How many.* One run of eight members (seeds 0–7) gives, for the mean scores over its
//!   first 1, 2, …, 8 members, random-target 82.5, 89.1, 90.5, 91.6, 96.3, 96.1, 96.4,
//!   96.7 % (background 0, 2.4, 2.9, 2.5, 4.7, 5.7, 5.9, 5.9 %; the mean of `g` over all eight
//!   97.6 %). Three members pass 90 % with seed 0; four is the default, a margin at 4× the
//!   training time (five would jump to 96 %, but through member 4, the best of the eight).
//! - *Half the iterations* (200 per member, the fifth argument; not the default): the
//!   members alone average 83.1 % (seeds 0–3; 78.8 % at 400) and 86.3 % (seeds 4–7; 90.5 %),
//!   the same 84.7 % over the eight. Ensembled, the mean scores give 92.0 and 90.3 % (one
//!   member's confident miss pulls video 23 to 60.7 and 54.7 %), the vote 96.9 and 95.5 %,
//!   the mean of `g` 90.9 and 82.5 %. Over the four ensembles (400 and 200 iterations) the
//!   mean scores average 93.0 %, the vote 94.6 %, the mean of `g` 88.8 %: the choice between
//!   the first two is inside the noise, and at the default 400 iterations the mean scores
//!   win on both ensembles, so they stay. Training took 80 s for four members at 200
//!   iterations: a lever for Insertion's 261 s (`TrainConfig::iterations` is one count for
//!   every kernel today).
//! - *The regularisers on Insertion p2p, where learning works* (issue 4's two figures; one
//!   network, seed 0, `MEMBERS=1 --example sorting -- insertion 400`, means over the five
//!   videos of each setting):
//!
//!   | run | random-target Acc / conAcc / residual outside the top-10 | background Acc / conAcc / residual |
//!   |---|---|---|
//!   | the defaults (session 10's run) | 82.5 % / 0.870 / 75.4 % | 0 % / 0.330 / 89.9 % |
//!   | RSW off (`NORSW=1`) | 86.7 % / 0.875 / **53.2 %** | 3.3 % / **0.163** / 81.9 % |
//!   | GCR off (`GCR=0`) | 93.5 % / **0.911** / 34.8 % | 0.1 % / 0.355 / 72.0 % |
//!   | l2l (the same runs), the defaults | 19.3 % / 0.189 / 6.7 % | 17.9 % / 0.321 / 34.8 % |
//!   | — RSW off | **4.3 %** / 0.149 / 2.2 % | **0 %** / 0.192 / 21.0 % |
//!   | — GCR off | 33.7 % / 0.251 / 0.8 % | 0.1 % / 0.267 / 35.0 % |
//!
//!   Neither of the paper's figures is reproduced here. With RSW off the residual mass is
//!   *smaller* (the paper: ≈ 75 % against < 0.1 %). A guess, not measured apart: the credit
//!   fit (session 9) pulls the selection towards its soft target `softmax(credit/η)`, which
//!   spreads mass over many candidates, and without RSW the reward alone sharpens it more.
//!   With GCR off conAcc does not drop on new target poses.
//!   On a new table, RSW off halves p2p's conAcc (0.33 → 0.16). RSW does matter for l2l's
//!   accuracy: without it random-target falls from 19.3 to 4.3 % and background from 17.9
//!   to 0 %. GCR off's 93.5 % is one seed:
//!   over eight (`GCR=0 --example ensemble -- insertion 4 0` and `… 4 4`) the members
//!   average 81.0 and 89.9 % (the default's 78.8 and 90.5 %), level, and the ensembles
//!   give 97.3 and 95.6 % (the default's 91.6 and 97.9 %), background 0 and 3.6 %. l2l
//!   alone (seeds 0–3): members 40.5, 28.1, 24.3, 26.4 % (mean 29.8 %, the default's
//!   23.9 %; paired +6.6, −0.8, +12.6, +5.5 points), still far below the bar; Rim (seeds 0,
//!   1): 55.6 and 59.5 % (the default's 55.6 and 58.9 %). So α_gcr stays 0.1; for l2l a
//!   lever to measure again.
//! - *Rim's contact frames, one more try* (not kept). Those frames of the demo (90–149) pick
//!   a stylus point 13–16 px above the tip: the tip's backward track ends at frame 97, just
//!   before it closes, so its credit there is no better than that point's. Re-acquiring a
//!   track that KLT lost from a later frame's unclaimed detection (gap closing; `PROBE=120
//!   --example trainer_credit -- rim` with a build that tried it): within 3–5 px of the
//!   position its last velocity predicts, over up to 8 frames, the tip is never regained —
//!   no keypoint is detected on its path while it descends ≈ 4.6 px a frame; within 10 px
//!   of its last position it joins a detection 25 px from where the tip is at frame 75.
//!   The tip needs a tracker that does not rely on keypoints there.
//! - ***Another demo is another result*** (`DEMO=2` / `DEMO=3 --example ensemble --
//!   insertion 4 0`: the same protocol, trained on the demo of render seed 2 or 3 instead of
//!   1). The members alone give random-target 47.1, 17.7, 16.4, 63.7 % (demo 2) and 80.9,
//!   79.9, 59.1, 79.9 % (demo 3); the ensemble's mean scores 31.2 and 62.9 %, the mean of
//!   `g` 34.8 and 83.9 %, the vote 28.1 and 82.5 %; background 8.1 and 11.5 % (mean
//!   scores). So the 90 % holds for the protocol's demo only, and the demo moves the result
//!   more than the weights seed does. And the mean scores were chosen on the protocol's own
//!   test videos (seeds 0–3, confirmed with 4–7 on the same videos): on demo 3 one member's
//!   confident miss on video 23 (3.3 %) pulls them to 18.0 % there, where the mean of `g`
//!   keeps 88.7 %. Over the four 400-iteration ensembles the rules average 70.9 % (mean
//!   scores), 75.1 % (mean of `g`) and 74.2 % (vote): level within the spread, and the mean
//!   scores stay the default only because they are the best on the protocol's demo. Which
//!   demo gives a learnable signal, and why demo 2 does not, is open. What the renders
//!   change with the seed (seen, not measured apart): the demonstrator's skin and sleeve and
//!   the cap's shade — demo 1 a tan hand, a pink sleeve and a dark blue cap; demo 2 a brown
//!   hand close to the table's colour, a *blue* sleeve and a lighter blue cap; demo 3 a
//!   light hand and a purple sleeve; random-target 22 a brown hand, an olive sleeve, a dark
//!   blue cap. And the goal frames are lost again on those demos (`DEMO=2` / `DEMO=3
//!   MEMBERS=1 QUICK=1 --example sorting -- insertion 400`, seed 0): `demo hits` per 10
//!   frames 10 × 9, then 5, 2, 2, 10, 10, 10 (demo 2) and 6, 0, 1, 3, 1, 1 (demo 3), where
//!   demo 1 keeps all 150 since session 10. At demo 3's frame 100 the top-1 pairs the tip
//!   with a point 40 px away (the truth 9 px). The oracle still puts the truth above the
//!   trained top-1 (Σ r 5.35 against 4.78, 5.44 against 5.37). `DEMO=3 PROBE=120
//!   --example trainer_credit -- insertion` shows why there: the one correct candidate's
//!   cap point is detected 5 px further along at frame 120 than at 99 (the opening's corner
//!   slides as the tip covers it), so the truth's error *grows* towards the goal (7.8 px at
//!   frames ≤ 99, 14.7 px at 120) and, past the 12 px closure floor, its backward credit is
//!   negative; its tip's track also ends at 94. On demo 1 the same probe finds four correct
//!   candidates at frame 120, their tips followed back to frame 75; going back, three of
//!   their errors grow (11.5 → 75.9 px over 45 frames: positive credit) and one stays at
//!   8.3 px. A 16 px closure floor (`CLOSED=16`, tried, QUICK, seed 0) does not bring demo
//!   3's goal frames back (`demo hits` 6, 0, 0, 3, 1, 1; random-target 66.7 / 66.0 %); on
//!   demo 1 it keeps all 150 (random-target 100 / 98.7 %, one seed).
//! - *Which kernels get one.* Insertion p2p by default ([`skill::INSERTION_P2P_MEMBERS`]):
//!   its failures differ from seed to seed. l2l's and Rim's do not (every member misses the
//!   same videos: l2l random-target 21, 23 and 25, Rim the contact frames), so an ensemble
//!   gains them little at four times the training time; they keep one network, as does
//!   Sorting (0 % with any seed; its 120 s budget).
//! - *Cost.* Training four p2p members of the Insertion demo took 198–214 s (one thread,
//!   two runs sharing the two cores), ≈ 4 × a single network, the chained precompute shared.
//!   Inference runs the members on one front end, in parallel (rayon; each fused network is
//!   one thread): a textured 640×480 frame at N = 60 takes 12.1 ms with four members (83 fps;
//!   18.6 ms one after the other) against 7.5 ms with one (BENCHMARKS.md, session 11).
//! - *Through the CLI.* `vgs learn --skill insertion` on `vgs sim --task insertion --seed 1`
//!   (261 s: four p2p members of 44–48 s, l2l 79 s) and `vgs infer` on `vgs sim --setting
//!   random-target --seed 23` give p2p Acc 98.7 % (conAcc 0.945), the example's figure for
//!   that video. `vgs demo` now learns Insertion too (90 frames, 100 iterations per network):
//!   p2p 71.1 % on its random-target test video.
//! - *The same model on the other settings* (that CLI model, `vgs sim --task insertion
//!   --demonstrator WHO --setting S --seed 31 / 32`, then `vgs infer`; p2p Acc):
//!
//!   | setting | human | robot |
//!   |---|---|---|
//!   | random-target | 96.7, 99.3 % | 60.0, 34.0 % |
//!   | camera | 98.7, 100 % | 69.3, 100 % |
//!   | occlusion | 86.7, 86.7 % | 78.0, 86.7 % |
//!   | illumination | 2.7, 27.3 % | 8.7, 4.7 % |
//!
//!   A moved camera and occluders are taken in stride; new lighting fails like a new table
//!   (the patches' appearance changes), and a robot holding the pen costs 10–60 points on new
//!   target poses.
//! - *Resuming* a checkpoint of the built-in Insertion skill written before session 11 (one
//!   p2p network) is refused, naming `members per kernel (checkpoint [1, 1], this skill
//!   [4, 1])`; `vgs learn --members 1 --resume` continues it.
//!
//! **Session 12: the table masked out — a new table learned on the protocol, not beyond.** For eleven sessions
//! Insertion p2p scored 0–12 % on every `background` video although nearly every frame held
//! a correct candidate: the scorer learned the demo's wood as part of what a pen tip and a
//! cap look like. Re-colouring the table in training ([`surface`]) and colour augmentation
//! ([`augment`]) had not helped. [`mask`] takes the table out of the input (`SURFMASK=0.12`
//! in the examples, `vgs learn --surface-mask`; off by default): every video's dominant
//! colours are set to grey in the patches, in training and at inference.
//! (All runs on this session's machine, one thread each, two runs sharing the two cores;
//! weights seed 0 unless named; full 5 + 5 protocol; background 11–15, random-target 21–25.)
//! - *With labels* (`--example supervised -- insertion`, `LCN=1 ROT=35 NOAUG=1`, demo /
//!   background 11, 12 / random-target 21, 22): weights seed 1 100 / 0, 3.3 / 100, 98.0 %
//!   without the mask, 100 / **74.7, 57.3** / 100, 55.3 % with it (`SURFMASK=0.12`); seed 2
//!   100 / 0, 32.7 / 100, 76.0 % against 100 / **69.3, 69.3** / 100, 20.7 %. The mask hides
//!   the blue cap on blue fabric (11) and the white pen on marble (12) in part, and still
//!   the parts are found there.
//! - *Learned, one network* (`MEMBERS=1 --example sorting -- insertion 400`):
//!
//!   | front end | p2p background 11–15 | p2p random-target 21–25 | l2l background | l2l random-target |
//!   |---|---|---|---|---|
//!   | unmasked (the default) | 0, 0, 0, 0, 0 % | 100, 77.3, 62.7, 92.0, 80.7 % (82.5) | 36.0, 0, 53.3, 0, 0 % (17.9) | 7.3, 30.7, 0, 58.0, 0.7 % (19.3) |
//!   | masked (`SURFMASK=0.12`) | 83.3, 79.3, 93.3, 0, 99.3 % (71.0) | 99.3, 64.7, 15.3, 76.0, 86.0 % (68.3) | 46.7, 0, 72.0, 0, 0 % (23.7) | 8.0, 68.7, 0, 71.3, 0 % (29.6) |
//!   | masked, detectors on the masked frame (`SURFDETECT=1`, first build) | 98.7, 60.0, 96.0, 79.3, 95.3 % (85.9) | 100, 91.3, 65.3, 20.0, 89.3 % (73.2) | 58.7, 46.7, 62.0, 0, 2.0 % (33.9) | 9.3, 82.7, 0, 4.7, 0.7 % (19.5) |
//!
//! - *Learned, the built-in ensemble of four* (`--example ensemble -- insertion 4 S`, the
//!   mean scores):
//!
//!   | front end | weights seeds | background 11–15 | random-target 21–25 | all ten |
//!   |---|---|---|---|---|
//!   | unmasked (the default) | 0–3 | 2.5 % (session 11) | 91.6 % | 47.0 % |
//!   | unmasked (the default) | 4–7 | 5.2 % | 97.9 % | 51.6 % |
//!   | masked | 0–3 | 95.3, 92.0, 94.7, 0, 100 % (76.4) | 100, 79.3, 8.7, 98.0, 86.0 % (74.4) | **75.4 %** |
//!   | masked | 4–7 | 99.3, 89.3, 100, 0, 100 % (77.7) | 100, 99.3, 16.7, 95.3, 85.3 % (79.3) | **78.5 %** |
//!   | detectors on the masked frame (first build) | 0–3 | 66.0, 93.3, 98.0, 80.0, 98.7 % (87.2) | 100, 78.7, 9.3, 20.0, 82.7 % (58.1) | 72.7 % |
//!   | detectors on the masked frame (first build) | 4–7 | 92.7, 96.0, 96.0, 79.3, 98.7 % (**92.5**) | 99.3, 76.7, 8.0, 20.0, 82.0 % (57.2) | 74.9 % |
//!
//!   So the protocol's new tables are learned (four of five ≥ 89 % with either ensemble),
//!   and new target poses lose 17–19 points on average, almost all on video 23. Detecting on the
//!   masked frame also learns the tiles (background 14) but loses video 24 (20 % on every
//!   member): the ragged edge of a half-masked hand gives the strongest corners there, and the
//!   pen tip loses its keypoint (`--example demo_truth -- insertion random-target`, `SEED=24`:
//!   a correct candidate on 0–3 of the frames sampled, against 2–8 without). Neither reaches
//!   the 90 % bar on both halves (and see below: neither holds beyond these scenes).
//! - *Where it fails.* Background 14 (grey tiles): its grout corners are the frame's
//!   strongest, and no frame holds a correct candidate (masked or not, the detectors see the
//!   frame as it is). Random-target 23: its cap lies turned so that the opening shows as a
//!   dark hole, which the demo never shows; without the mask the wood around it still carried
//!   the networks (62.7 % one network), with it every member misses (0–45 %). And the demo's
//!   tan hand has the wood's colour, so it is masked in training, while lighter or darker
//!   hands in the test videos are not. Showing half of the training frames unmasked (tried,
//!   code not kept: seeds 0–3, masked 76.1 / 70.5 %, on the masked frame 86.3 / 60.4 %)
//!   does not help.
//! - *Beyond the protocol's scenes, it fails* (`MEMBERS=1 HELDOUT=1 --example sorting --
//!   insertion 400`: human videos of scene seeds 31 and 32, the CLI checks' seeds, on
//!   random-target / background / camera; one network, weights seed 0): unmasked 33.3, 70.7
//!   / 0, 0 / 86.7, 88.7 % (mean 46.6), masked **0, 5.3 / 0, 0 / 0, 36.0 %** (6.9). The
//!   masked top-1s hold the pen tip and miss the cap on most frames (those scenes' cap is
//!   teal where the demo's is dark blue). Through the CLI (`vgs learn --skill insertion` with the mask
//!   on, the built-in ensemble, `vgs infer`) the same: random-target 31 / 32 0 / 16.7 %,
//!   camera 0 / 84.0 %, occlusion 1.3 / 73.3 %, illumination 2.7 / 19.3 %, background
//!   0 / 0.7 % (unmasked, session 11: 96.7 / 99.3, 98.7 / 100, 86.7 / 86.7, 2.7 / 27.3 %).
//!   So the mask is **off by default**: what it gains on the protocol's scenes it more
//!   than loses on others. The cap's colour alone does not explain it: a hue rotation of
//!   ±1 rad in training (`HUE=1.0`, on plain patches, `LCNPATCH=0`: the trainer refuses
//!   colour augmentation on standardised ones) leaves random-target 31 / 32 at 0 / 0 %
//!   (plain patches without it: 0 / 0 %). Why the masked scorer fails there is open.
//! - *Detectors on the masked frame, the current rule*: surface pixels
//!   taken as dominant colours or blends of two (tile seams) and a 3 × 3 majority vote
//!   ([`mask::mask_surface_for_detection`]) give the tiles a correct candidate on some
//!   frames and random-target 24 its tip back (`--example demo_truth`); trained (ensemble,
//!   seeds 0–3) background 97.3, 98.7, 98.0, 61.3, 97.3 % (**90.5**), random-target 82.0,
//!   70.7, 10.0, 38.0, 78.7 % (55.9).
//! - *Rim* (`QUICK=1 --example sorting -- rim 400`, background 11, 12 / random-target 21,
//!   22): 0, 0 / 56.0, 57.3 % without the mask, **52.7, 22.0 / 57.3, 61.3 %** with it (demo
//!   hits alike: frames 0–89 right, the contact frames wrong).
//! - *Sorting* (QUICK, seed 0): 0.7, 0, 0, 0 % masked and 0 % on the masked frame (before 0,
//!   0, 0, 3.3 %): its failure is the training signal, not appearance.
//!
//! **Session 13: Sorting's signal, measured again; its labelled corner is invisible in grey.**
//! No default changed. (This session's machine, one thread per run, two runs sharing the two
//! cores; weights seed 0; Sorting `QUICK=1 --example sorting -- sorting 400`: background 11,
//! 12 / random-target 21, 22.)
//! - *What the credit fit chases* (`--example trainer_credit -- sorting`). On the first demo
//!   frames the best-credited candidates pair points where the arm crosses the wall's edge
//!   (`(74,27)–(87,75)`): they close inside their 40-frame window. The truth ranks 19–36th
//!   there and 2–8th on frames 50–90. The defaults train onto such pairs: demo 0 %, test
//!   0.7, 0.7 / 1.3, 2.0 %, Σ r of the trained top-1 3.05 against the truth's 4.81.
//! - *Without the credit fit* (`CREDITFIT=0`) the trainer keeps one association through the
//!   whole demo: the foot of the label's red stripe (the block point the truth candidates use)
//!   with the end of the L mark's arm, at the middle of the slot's left side — 2.75 cm from
//!   the slot corner, outside the 2 cm region. Its Σ r is 5.62 against the truth's 4.81; test
//!   2.0 / 0 %. The objective prefers a near miss.
//! - *Why the demo cannot tell them apart.* The labelled block corner has no luminance
//!   contrast: the shaded label reads (112, 104, 108) against the wood's (142, 100, 60), luma
//!   106 against 108. FAST at threshold 8 never fires there. The nearest detections are 11 and
//!   12 px away (the stripe's foot and a label mark). At threshold 4 the corner scores Harris
//!   2e-9 (rank 102 of 169). In the blue channel alone it is detected (rank 35 of 50, 9.9e-7).
//!   So the truth is measured through points 1 cm from the corner. Their tracks end 10–19 px
//!   from the slot corner, as far as from the arm's end, and the 12 px closure calls both
//!   closed. A 4 px closure (`CLOSED=4`, no fit) moves the selection to a slot corner with a
//!   block point that is no corner (Σ r 7.94 against 5.10; test 0 / 0.3 %). Grey KLT cannot
//!   follow that corner either. A colour-aware detector *and* tracker is the lever not yet
//!   tried (told the truth, the network learns Sorting's appearance: 86.7–100 % with
//!   `--example supervised`, measured above). It is not shown to be enough: a cheap proxy,
//!   the blue channel as the grey image, ranked the truth no better (29–55th on the first
//!   frames, where the rivals are the arm's crossings of the wall's edge, and 1–10th on
//!   frames 50–90).
//! - *Tried, code not kept:*
//!   - covered still points *held* where they rested to the end of the horizon, not ended
//!     (a piece of the static scene does not move when something covers it): truth ranks
//!     unchanged or worse; Sorting 0.3 / 2.3 % (no fit 0 / 0 %; with `CLOSED=4` 0.3 / 0 %);
//!     Rim `QUICK` random-target 62.3 % against 56.7 %, background 0 % either way (one seed,
//!     the contact frames still wrong);
//!   - with it, a lost moving keypoint *carried* by the median step of ≥ 3 tracks within
//!     30 px that moved with it (a silhouette corner whose background changes): 0.3 / 8.3 %
//!     (random-target 22 16.7 %), no fit 0 / 0 %;
//!   - detection and tracking on the blue channel, or on a mix of luma and blue − red
//!     (`to_gray` swapped): truth ranks 29–55 on the first frames, no better;
//!   - the credit-fit temperature η 0.5: 0 / 0.7 %; transitions from the first frame
//!     (`FROMSTART=1`): 0 / 0 % with the fit and without it.
//! - *Surface masking of the static table only* (Insertion; pixels of the table's colours
//!   that are also within 0.03 of the demo's median background, so the demo's tan hand stays
//!   in the patches; code not kept). One network: the protocol's background 89.3, 51.3, 97.3,
//!   0, 52.0 % (58.0), random-target 100, 96.0, 20.0, 54.0, 82.7 % (70.5); held-out seeds 31
//!   / 32 random-target 0 / 28.0, background 0 / 10.0, camera 9.3 / 32.7 % (13.3; the colour
//!   mask 6.9, unmasked 46.6). The held-out top-1s hold the pen tip and miss the cap on 93–136
//!   of 150 frames. Those caps lie turned so that the opening shows as a dark hole, which the
//!   demo never shows (as on random-target 23).
//! - *Unmasked and masked members in one ensemble* (`MIXMASK=1 --example ensemble --
//!   insertion 4 0`: members 0–3 unmasked, 4–7 the same seeds on masked patches, the
//!   detectors on the frame as it is, so both score the same candidates; `geo`):
//!   background 40.0, 78.0, 100, 0, 99.3 % (63.5), random-target 100, 82.0, 76.7, 100, 86.0 %
//!   (88.9); all ten 76.2 % (unmasked four 47.0 %, masked four 75.4 %). The first six
//!   members give 36.9 / 99.7 %. On the held-out scenes (`HELDOUT=1`: seeds 31 / 32) the
//!   masked members fail as before and pull the mix down: random-target 32.7 / 100 %,
//!   background 0 / 0 %, camera 74.7 / 100 % (51.2 %), against 98.0, 0 and 99.3 % (65.8 %)
//!   for the unmasked four alone. Not made a default.
//! - *Gated instead of mixed* (the same runs, `gated`: per frame the top-1 of whichever half,
//!   unmasked or masked, each combined by `geo`, has the larger top `g`): background 2.7,
//!   92.0, 62.7, 0, 100 % (51.5), random-target 100, 80.0, 98.7, 93.3, 86.0 % (91.6);
//!   held-out random-target 93.3 / 92.7 %, background 0 / 0 %, camera 98.7 / 98.0 % (63.8 %).
//!   So the gate keeps the unmasked ensemble's new target poses (91.6 % for it alone), nearly
//!   keeps its held-out scenes (65.8 % alone), and adds about half of what the masked
//!   members learn of the new tables (2.5 → 51.5 %; the masked four alone 76.4 %).
//!   It still misses background 11 (2.7 %: the unmasked half is the more confident there,
//!   wrongly, while the masked members score 29–83 %) and 14 (no correct candidate). The
//!   best trade-off measured so far, not yet a feature: inference would need both front ends
//!   and the model both halves (example only).
//! - *The regularisers under the paper's objective* (no credit fit; `CREDITFIT=0`, one
//!   network, Insertion, `QUICK`; RSW on / off). p2p: the residual mass outside the top-10 is
//!   about the same (0 against 0–0.7 % on three videos, 82.3 against 83.5 % on background
//!   12); conAcc on background
//!   0.672, 0.149 against 0.242, −0.021. l2l: Acc 36.0, 0, 7.3, 30.7 % against 0, 0, 0.7,
//!   17.3 %; conAcc 0.17–0.59 against 0–0.33. So without the credit fit the scores are peaky
//!   with or without RSW (not the paper's 75 % against < 0.1 %), and RSW shows in the
//!   consistency and in l2l's Acc.
//!
//! **Session 14: the gate made a feature; the default of Insertion's p2p kernel.**
//! ([`skill::KernelSettings::masked_members`]; this session's machine, one thread per run, two
//! runs sharing the two cores; weights seed 0, 400 iterations per network, the protocol's
//! demo.)
//! - *Masked members.* A kernel's settings name plain members and masked ones; masked
//!   member `j` trains on the frames' surface-masked patches from plain member `j`'s seeds.
//!   The front end crops each point's patch twice, from the frame and from the frame with the
//!   video's surface colours set to grey (fitted on its first frame, the rule of
//!   [`mask`]), so both halves score the same candidates. Inference gates between the halves
//!   ([`infer`](mod@infer)). A test checks that masked member `j` is exactly what a
//!   `--surface-mask` run with seed `S + j` trains.
//! - *Through `train` and `Inference`* (`--example sorting -- insertion 400`, the built-in
//!   skill: p2p 4 + 4, l2l one network; 770 s of training for the nine networks, two runs
//!   sharing the cores): p2p background 2.7, 92.0, 62.7, 0, 100 % (**51.5 %**), random-target
//!   100, 80.0, 98.7, 93.3, 86.0 % (**91.6 %**), the example's figures of session 13 to the
//!   frame; held-out (`HELDOUT=1`) random-target 93.3 / 92.7 %, background 0 / 0 %, camera
//!   98.7 / 98.0 % (63.8 %). l2l (unchanged, one network): background 36.0, 0, 53.3, 0, 0 %
//!   (17.9 %), random-target 7.3, 30.7, 0, 58.0, 0.7 % (19.3 %).
//! - *Other gates* (the same runs' per-frame scores, `DUMP=path --example ensemble`; protocol
//!   background / random-target, held-out random-target / camera; every gate 0–0.3 % on the
//!   held-out tables):
//!
//! | gate (label-free; which half answers a frame) | background | random-target | held-out random-target | held-out camera |
//! |---|---|---|---|---|
//! | plain half only (session 11's default) | 2.5 % | 91.6 % | 98.0 % | 99.3 % |
//! | masked half only | 76.4 % | 74.4 % | 8.3 % | 42.0 % |
//! | **the larger top `g`** (the default) | 51.5 % | 91.6 % | 93.0 % | 98.3 % |
//! | the larger margin `g₁ − g₂` | 51.3 % | 90.7 % | 81.0 % | 94.7 % |
//! | the larger ratio `g₁ / g₂` | 47.9 % | 86.3 % | 51.7 % | 90.3 % |
//! | more members agreeing with their half's top-1 (then top `g`) | 58.9 % | 87.9 % | 70.3 % | 89.3 % |
//! | each half's top-1 scored by both halves' `g`, product | 64.7 % | 88.4 % | 77.0 % | 88.0 % |
//! | — sum | 52.4 % | 91.7 % | 88.7 % | 98.3 % |
//! | no gate: one softmax over all eight members (session 13's `geo`) | 63.5 % | 88.9 % | 66.3 % | 87.3 % |
//! | an oracle (the plain half when it is right) | 76.4 % | 92.9 % | 98.3 % | 99.3 % |
//!
//!   The larger top `g` loses least where the plain half is right and takes two thirds of
//!   what the masked half adds on new tables. Where it fails: on background 11 the plain
//!   half is the more confident on 146 of 150 frames (median top `g` 0.107 against 0.041)
//!   and wrong, where the masked half alone scores 95.3 %; on 14 neither half has the truth
//!   first. The halves' confidences are not calibrated against each other; a calibration
//!   without labels (each half's confidence on the demo, say) is the next thing to try.
//! - *Rim, one network and one masked* (`MIXMASK=1 --example ensemble -- rim 1 0 0`: Rim's
//!   one kernel, so the built-in skill's seeds; `gated` is the default's answer): the plain
//!   network background 0, 0, 7.3, 0, 0 % (1.5 %), random-target 56.0, 57.3, 54.0, 53.3,
//!   57.3 % (55.6 %); the masked one 52.7, 22.0, 47.3, 0, 20.7 % (28.5 %) and 57.3, 61.3,
//!   52.0, 50.7, 29.3 % (50.1 %); **gated 52.7, 21.3, 47.3, 0, 20.7 % (28.4 %) and 56.0,
//!   57.3, 53.3, 51.3, 38.7 % (51.3 %)**. Held-out (`HELDOUT=1`): plain random-target 33.3 /
//!   52.7 %, background 0 / 0 %, camera 57.3 / 55.3 %; gated 38.7 / 50.0 %, 0 / 54.7 %,
//!   58.7 / 54.0 %. Unlike Insertion's, the masked Rim network holds on the held-out scenes
//!   (a marker's rim is not the table's colour), so the gate gains there too. Made Rim's
//!   default ([`skill::RIM_MASKED_MEMBERS`]). Its other gates (the table above, Rim's
//!   protocol): the margin 28.4 / 54.1 %, one softmax over both 28.5 / 55.5 % — level on the
//!   tables, 3–4 points better on random-target 25 (where the gate takes the masked
//!   network's 29.3 %); kept the one gate for both kernels.
//! - *Insertion l2l, one network and one masked* (`MASKED=4,1 --example sorting -- insertion
//!   400`, and `HELDOUT=1`: the built-in skill with l2l's masked member, through the trainer
//!   and inference; p2p's figures are the ones above to the frame): background 46.7, 0,
//!   72.0, 0, 0 % (**23.7 %**, against 17.9 % for the plain network above), random-target
//!   7.3, 37.3, 0, 70.7, 0 % (**23.1 %**, against 19.3 %); held-out random-target 2.7 /
//!   34.0 % (8.0 / 0.7 % plain), background 0 / 31.3 % (0 / 0 %), camera 0 / 0 % (0 / 0 %).
//!   The kernel trained alone (`MIXMASK=1 --example ensemble -- insertion 1 0 1`, other
//!   seeds: its draws are kernel 0's) shows the same: plain background 0 % on all five,
//!   random-target 7.3, 88.0, 0, 74.0, 0 %; masked 88.7, 0, 70.7, 0, 0 % and 7.3, 92.0, 20.0,
//!   82.0, 0 %; gated 31.9 % and 37.2 %. Made the default
//!   ([`skill::INSERTION_L2L_MASKED_MEMBERS`]). l2l stays far from the 90 % bar: five of
//!   the ten protocol videos stay at 0 %.
//! - *Cost.* The built-in Insertion now trains ten networks (986 s through `vgs learn` on
//!   this machine, where session 11's build trains Sorting in 120–139 s), and its gated p2p
//!   kernel infers in 35.9 ms at N = 60 (BENCHMARKS.md, session 14). [`diagnose`] now scores
//!   CPU networks on the fused path: on candle the progress bar's Acc proxy cost ≈ 12 s of
//!   Sorting's 125 s (116.6 and 119.7 s after, the budget 120 s).
//!
//! **Session 15: a colour front end — the block corner found and followed; the signal still
//! prefers a near miss.** No default changed. (This session's machine, one thread per run, two
//! runs sharing the two cores; `QUICK=1 --example sorting -- TASK 400`: background 11, 12 /
//! random-target 21, 22; knobs `COLOUR=1`, [`vgs_vision::DetectorConfig::colour`], and
//! `COLOURTRACK=1`, [`FrontEndConfig::colour_tracking`].)
//! - *What it is.* FAST runs on the luma and on the two opponent-colour channels
//!   ([`vgs_vision::gray::to_opponent`]: red–green, yellow–blue), the union is ranked by the
//!   Harris response of the structure tensor summed over the three, and the trainer's KLT can
//!   sum its structure matrix and residual over the same three channels
//!   ([`vgs_vision::klt::Pyramid::colour`]). Session 13 found Sorting's labelled block corner
//!   invisible in grey (luma 106 against the wood's 108).
//! - *The corner, found and followed* (`--example colour_track`: the truth's role points
//!   tracked from the demo's first frame). Grey KLT loses `block.corner` at frame 16; on
//!   colour it stays within 5 px of the truth to frame 70 (0.0–4.3 px every 10 frames), then
//!   drifts when the block meets the tray (77 px by frame 90: its corner is a silhouette
//!   corner whose background changes). `block.corner.2` / `.4` hold within 2.2 / 8.6 px to
//!   frame 50 (grey: 10.8–12.8 px by frame 40–60). With colour detection the demo's frames
//!   hold 14–16 correct candidates on the first frames (grey 10–13).
//! - *Sorting* (weights seed 0 unless said): colour detection alone 0, 1.3 / 0, 0 %
//!   (grey, session 13: 0.7, 0.7 / 1.3, 2.0 %); with colour tracking 0, 0 / 1.3, 2.0 % (the
//!   training 195 s against 111 s); colour detection without the credit fit 0 % on all four,
//!   at the 12 px closure and at 4 px. **Colour detection and tracking, no credit fit, closure 4 px: 26.0, 1.3 / 27.3,
//!   22.0 %** (demo hits on frames 120–150 every one; conAcc 0.47–0.93), the first Sorting
//!   figures above a few percent in fifteen sessions — but weights seed 1 gives 0 % on all
//!   four, seed 2 0, 1.3 / 0, 0 %, seed 3 0, 0 / 0, 0.7 % (seed 1 with β 0.25: 0 %), and
//!   weights seed 0 on another demo (render seed 2) 0 % on all four. Seed 0 on the full
//!   protocol: background 26.0, 1.3, 26.7, 0, 0 % (10.8 %), random-target 27.3, 22.0, 24.7,
//!   10.0, 28.0 % (22.4 %). An ensemble of seeds 0–3 (`MEMBERS=4`) takes the failing
//!   members' side: 0, 4.7 / 0, 0 %. Seed 1 selects the near miss of
//!   session 13 again, the foot of the label's stripe onto the end of the L mark's arm (the
//!   example's one-step oracle: Σ r of its top-1 6.27 against 4.94 for the mean correct
//!   candidate; seed 0's top-1 5.69). The truth is now followed, but its tracks still drift
//!   on the frames where the block meets the tray (at the tracker's residual limit 0.04
//!   instead of 0.08 `block.corner` is lost at frame 87 instead, `block.corner.2` still
//!   drifts 33 px by frame 70; `MAXRES`, `--example colour_track`; trained with that limit,
//!   code not kept, seeds 1 and 2 give 0 / 0 / 0 / 0 % and 0.7, 5.3 / 0, 0.7 %). And the trainer's own
//!   chained credit (`--example trainer_credit`, the default 12 px closure and credit fit)
//!   ranks the truth no better on colour: 37–43rd on the first frames (grey 19–36th), 44–100th
//!   on the backward credit of frames 110–140 (grey 8–60th): colour detection adds rivals
//!   as well as the corner. With the credit fit (closure
//!   4 px) 0, 0.7 / 0, 0 %.
//! - *Rim* (built-in, 1 + 1 gated): colour detection, weights seed 0, 52.0, 50.7 / 57.3,
//!   76.7 % against grey 52.7, 21.3 / 56.0, 57.3 %; with colour tracking 52.7, 20.7 / 56.0,
//!   69.3 %. The full protocol at weights seed 1: colour background 42.7, 52.7, 52.0, 0,
//!   16.7 % (32.8 %), random-target 55.3, 60.7, 52.7, 52.7, 57.3 % (55.7 %); grey 52.7,
//!   47.3, 56.0, 0, 18.7 % (34.9 %) and 56.0, 73.3, 54.7, 52.0, 58.0 % (58.8 %). Seed 0's
//!   gain did not hold.
//! - *Edge* (p2l) with colour detection: 0 % on all four, as on grey.
//! - *Kept:* the detector and the tracker as options ([`vgs_vision::DetectorConfig::colour`],
//!   [`FrontEndConfig::colour_tracking`], `vgs learn --colour` / `--colour-tracking`,
//!   `colour = true` in a skill file, [`skill::Skill::colour`]; `vgs features --colour`),
//!   tested (a corner between two surfaces of one luma is found only on colour and followed
//!   only on colour; one channel is the grey tracker exactly), off everywhere by default.
//!   Their cost (BENCHMARKS.md, session 15): detection ≈ 2.2–2.6× the grey detector's, KLT
//!   ≈ 3× per point and ≈ 5× for the pyramids.
//! - *Training on two cores, candle's spin.* `perf` on `vgs learn` (Sorting) put 22 % of all
//!   samples in one `candle-bp-0` thread spinning while it waits for the next elementwise op
//!   (candle spins 25,000 times before it parks). The `vgs` binary now sets
//!   `CANDLE_BARRIER_POOL_SPIN_LIMIT=1000` unless the environment sets it: a quarter less CPU
//!   and 2–15 % less wall time, the same weights to the bit. A program that calls [`train()`]
//!   directly should set it too, before its first candle op.
//!
//! **Session 16: training a third faster, the same networks to the bit; the truth's track
//! mended on the carry, and still 0 %.** No default changed; one option added
//! ([`objective::ObjectiveConfig::still_target_px`]). (This session's machine; the
//! Sorting runs one thread each, two sharing the two cores; `QUICK=1 --example sorting --
//! sorting 400` with session 15's best configuration `COLOUR=1 COLOURTRACK=1 CREDITFIT=0
//! CLOSED=4`.)
//! - *Speed.* `perf` on `vgs learn` (Sorting) found the chained tracks' sampling (30 % of
//!   a 60-iteration run) and candle's backward passes of broadcasts (the sum over rows and
//!   the zero tensors of broadcast views, ≈ a quarter of the training). The tracker now reads
//!   each window whole at its one sub-pixel offset (`vgs_vision::klt`), and bias additions
//!   and layer-norm affines are custom ops with one-sweep backward passes
//!   ([`vgs_model::bias`]), and the convolutions gather whole pixels
//!   ([`vgs_model::layers::Conv3x3::gather_index`]). All give the same values to the bit (tests compare with the old
//!   code), and the trained Sorting model is the same file (SHA-256). `vgs learn` on the
//!   Sorting demo: 102.9 → 69.4 s; with `--colour --colour-tracking` 128.3 → 92.9 s
//!   (the same weights too). BENCHMARKS.md, session 16.
//! - *Where the truth's colour track fails* (`--example colour_track`, `TRACE=block.corner`):
//!   at frames 84–87 the block's bottom edge comes over the blue tray, and KLT slides up the
//!   block's left edge (y 228 → 167 px in three frames) — an aperture slide, not a slow
//!   drift; its residual stays below 0.015.
//! - *Tried in the tracker, code not kept:* a constant-velocity start (the previous step's
//!   displacement) and Tukey-weighted Gauss–Newton steps (scale 0.05–0.2; lost when fewer
//!   than a fifth of the window fits). At frame 90 `block.corner` is 161 px off (lost at 91)
//!   with the start alone, 51 px with the weights (0.1), 41 px with both (0.05), against 78
//!   px plain; every variant still slides at 85–87. Ending a track whose step changes by
//!   more than `a` px between frames cannot tell the slide from the hand's own jitter: the
//!   truth's own acceleration reaches 5.9 px, so `a` = 5 ends `block.corner` at frame 55 and
//!   `a` = 3 at 17.
//! - *Tried in the trainer, code not kept: snapping* (after each KLT step of a chained track,
//!   the nearest keypoint of the next frame within 4 px replaces KLT's estimate; the
//!   example's `SNAP=4`). On the truth it works on the carry: colour `block.corner` stays
//!   within 1.1–1.8 px to frame 90 (plain: 5.0 px at 80, 78 px at 90), then stops on a
//!   static point at frame 97 (18–25 px off from 100); `slot.corner` holds 1.3 px throughout
//!   (plain 4.5–5.0 px from frame 100). The trainer's credit (`--example trainer_credit`,
//!   colour) ranks the truth 16th on frames 0–10 (43rd, 37th without), 32–48th on the goal
//!   frames' backward credit (44–100th), but lower on frames 20–90 (53, 50, 34, 12, 5, 8,
//!   9, 6 against 38, 43, 22, 8, 3, 5, 4, 3). Trained: **weights seed 0 0, 0 / 0, 0 %**
//!   (26.0, 1.3 / 27.3, 22.0 % without snapping), seed 1 0, 0 / 0.7, 0 % (0 % without).
//!   Seed 0's trained top-1 is a tray corner with a block point, Σ r 4.35 against the
//!   truth's 4.94 (the example's one-step oracle): the optimiser stopped short of the truth
//!   rather than preferring a rival. So mending the truth's track does not by itself make it
//!   learnable: Sorting's selection is decided by which of many closing pairs the
//!   optimiser settles on, and that changes with any change to the tracks.
//! - *Longer training* (cheap now): 1,600 iterations instead of 400. Grey defaults, weights
//!   seed 0: 0 % on all four (400: 0.7, 0.7 / 1.3, 2.0 %), demo 0 %, its top-1's Σ r 5.22
//!   against the truth's 4.81. Session 15's best configuration, weights seed 1: 0, 0 / 1.3,
//!   0 % (400: 0 %); the demo Acc proxy reached 23 % at iteration 100 and fell to 0–7 %
//!   after, the top-1's Σ r 6.47 against the truth's 4.94 — the objective's optimum is a
//!   rival, so more steps find it more surely.
//! - *A resting target for p2l and p2c* ([`objective::ObjectiveConfig::still_target_px`],
//!   off; the example's `STILLTARGET=3`): a candidate whose line or conic points move more
//!   than 3 px over a transition gets no change, so the converse constraint (a line through
//!   the moving part onto a resting point, Edge's selection) earns nothing. Edge (QUICK,
//!   weights seed 0): still 0 % on all four — the truth is followed on 30 of 100 moving
//!   transitions and only 36 of 150 frames of random-target 21 hold a correct candidate, so
//!   Edge stays bound by its 20 keypoints. Rim (built-in 1 + 1 gated, full protocol):
//!   seed 0 background 51.3, 46.7, 55.3, 0, 22.0 % (35.1 %, against 28.4 %), random-target
//!   56.0, 56.7, 41.3, 53.3, 30.0 % (47.5 %, against 51.3 %); seed 1 background 54.0, 44.7,
//!   54.7, 0, 18.7 % (34.4 %, against 34.9 %), random-target 56.0, 62.0, 54.7, 52.0, 54.7 %
//!   (55.9 %, against 58.8 %). Means +3.1 points on new tables, −3.4 on new target poses:
//!   not a default.
//! - *Training-step benchmarks* (criterion, one thread): N = 60 217 → 137 ms, N = 200
//!   4.72 → 3.17 s (BENCHMARKS.md, session 16; the table at the top is session 5's).
//!
//! **Session 17: the surface check — Insertion p2p above 90 % on new tables too.** One default
//! added ([`mask::surface_is_new`], [`mask::SurfaceMask::detect_on_new_surface`]); the same
//! networks as before (a model learned from the Sorting demo has the same weights file,
//! SHA-256; its JSON gains the demo's colours).
//! (This session's machine, one thread per run, two runs sharing the two cores; weights
//! seed 0; `--example sorting -- TASK 400`, the full protocol unless said.)
//! - *The gate's failure, read from session 14's per-frame scores.* On a new table the
//!   plain half is confidently wrong (background 11: the more confident on 146 of 150
//!   frames, 0 %), and on the demo's wood it is right (new target poses 91.6 %). A per-frame
//!   confidence cannot tell the two apart, but the table can: whether a video shows the
//!   demo's table is a fact of its first frame. On session 14's dumps, answering with the
//!   masked half on every `background` video and gating the others would have given
//!   Insertion p2p 76.4 % on new tables (the gate 51.5 %), with every other figure equal;
//!   choosing per video by the two halves' median confidence only 57.3 %.
//! - *The check* (`--example surface_check`): the demo's dominant colours (the wood and
//!   the wall, [`surface::SurfaceColours::fit`]) cover, within 0.12 in RGB, 0.00–0.13 of
//!   what a new table's own colours cover on its first frame (the protocol's seeds 11–15,
//!   the held-out 31–32), and 0.92–1.05 wherever the wood shows under the demo's light
//!   (random-target, camera, occlusion; human and robot; Insertion, Sorting and Rim); the
//!   threshold is 0.5. Under a spotlight (`illumination`, human 61–62 and robot 61) the
//!   wood read as new too (0.00–0.02), and there the masked half did worse than the gate:
//!   Insertion p2p human illumination 61 / 62 0 / 8.7 % against 2.7 / 26.7 % (l2l 0 / 0
//!   against 2.0 / 0 %; neither half learns a spotlight). So the check compares
//!   chromaticities (`(r, g) / (r + g + b)` within 0.02,
//!   [`surface::SurfaceColours::chroma_coverage`]): new tables 0.00–0.03, the wood 0.92–1.01,
//!   the wood under a spotlight 0.65–0.85 — the same answer on every protocol and held-out
//!   video as by RGB (so every figure below holds for it), and the spotlight gated as
//!   before.
//! - *Masked half only on a new table* (the example's figures through [`train()`] and
//!   [`Inference`]): Insertion p2p background 95.3, 92.0, 94.7, 0, 100 % (**76.4 %**,
//!   against 51.5 %), random-target 100, 80.0, 98.7, 93.3, 86.0 % (91.6 %, unchanged to the
//!   frame); l2l 23.7 / 23.1 % (unchanged: its gate already answered with the masked
//!   network there); Rim background 52.7, 22.0, 47.3, 0, 20.7 % (28.5 %, against 28.4 %),
//!   random-target 51.3 % (unchanged).
//! - *And the detectors on the masked frame there* ([`mask::SurfaceMask::detect_on_new_surface`]:
//!   the detection rule of session 12, which gave the tiles of background 14 their parts'
//!   corners back but cost random-target 24 its pen tip — now it runs only where the table
//!   is new): **Insertion p2p background 98.0, 98.0, 98.7, 65.3, 97.3 % (91.5 %; conAcc
//!   0.98, 1.00, 1.00, 0.70, 1.00)**, random-target 91.6 % (unchanged); l2l background 52.7,
//!   19.3, 64.7, 16.0, 5.3 % (31.6 %), random-target 23.1 %; Rim background 54.7, 34.0,
//!   38.0, 13.3, 39.3 % (**35.9 %**), random-target 51.3 %. Held-out scenes (`HELDOUT=1`,
//!   seeds 31 / 32): Insertion p2p random-target 93.3 / 92.7 %, camera 98.7 / 98.0 %
//!   (unchanged), background 1.3 / 0.7 % (0 / 0 %: the masked members fail on those
//!   scenes' caps, session 12); l2l background 51.3 / 43.3 % (0 / 31.3 %); Rim background
//!   32.7 / 54.0 % (0 / 54.7 %), random-target 38.7 / 50.0 %, camera 58.7 / 54.0 %
//!   (unchanged).
//! - *Tried, code not kept: holding the selection* (at inference, κ added to the score of
//!   every candidate whose role means lie within r px of the previous frame's top-1's; Rim,
//!   `QUICK`): κ = 2.3, r = 10 px: background 54.7, 35.3 %, random-target 56.0, 57.3 % (the
//!   check alone 54.7, 34.0 / 56.0, 57.3 %) with conAcc 0.84–0.99 (0.72–0.79); κ = 9, r = 20:
//!   59.3, 34.7 / 57.3, 57.3 %, conAcc 0.98–0.99. It smooths the error (conAcc measures
//!   that, not correctness) but does not carry the tip through the contact: from the frame
//!   the stylus touches the rim (random-target 21, frame 85) the held point is a stylus
//!   point 10–15 px above the rim, the tip itself having no keypoint on most contact frames
//!   (a correct candidate on 124 of 150 frames).
//! - *Another weights seed* (`SEED=4`, the defaults with the check): Insertion p2p
//!   background 100, 98.0, 96.0, 65.3, 98.0 % (91.5 %), random-target 100, 99.3, 46.7,
//!   98.7, 99.3 % (**88.8 %**: video 23, the cap whose opening shows as a dark hole); l2l
//!   44.5 / 29.6 %. Seed 8: p2p background 100, 96.7, 99.3, 65.3, 97.3 % (91.7 %),
//!   random-target 100, 98.7, 61.3, 78.7, 100 % (87.7 %); l2l 54.3 / 32.9 %. So the p2p bar
//!   holds on new tables for all three seeds (91.5, 91.5, 91.7 %) and on new target poses
//!   for seed 0 only (91.6, 88.8, 87.7 %: mean 89.4 %).
//! - *The regularisers, with the check* (Insertion, built-in skill; p2p Acc background /
//!   random-target, mean p2p conAcc background / random-target, l2l Acc):
//!
//!   | run | p2p Acc | p2p conAcc | residual mass outside the top-10 (p2p) | l2l Acc |
//!   |---|---|---|---|---|
//!   | defaults, seed 0 | 91.5 / 91.6 % | 0.934 / 0.891 | 46–85 % / 38–71 % | 31.6 / 23.1 % |
//!   | RSW off (`NORSW`), seed 0 | 89.7 / 95.6 % | 0.946 / 0.982 | 47–86 % / 37–72 % | 30.4 / 21.7 % |
//!   | GCR off (`GCR=0`), seed 0 | 91.3 / 97.3 % | 0.955 / 0.974 | 45–88 % / 26–63 % | 27.7 / 29.3 % |
//!   | defaults, seed 4 | 91.5 / 88.8 % | 0.996 / 0.971 | 43–76 % / 41–84 % | 44.5 / 29.6 % |
//!   | GCR off, seed 4 | 90.9 / 92.8 % | 0.991 / 0.946 | 49–83 % / 43–84 % | 50.0 / 38.9 % |
//!   | defaults, seed 8 | 91.7 / 87.7 % | 0.959 / 0.903 | 45–79 % / 30–77 % | 54.3 / 32.9 % |
//!   | GCR off, seed 8 | 91.7 / 85.5 % | 0.948 / 0.932 | 21–82 % / 20–76 % | 42.5 / 40.3 % |
//!
//!   Neither regulariser shows the paper's effect here: without RSW the residual mass is
//!   the same (the paper: ≈ 75 % against < 0.1 %), and without GCR conAcc is not lower
//!   (higher on seed 0 and seed 8's new target poses, lower on seed 4's), and Acc on new
//!   target poses is 4–6 points higher on seeds 0 and 4 — carried mostly by one video each
//!   (random-target 22 on seed 0, 23 on seed 4) — and 2.2 points lower on seed 8. Not a
//!   default. The mass outside the top-10 is large for p2p with every setting, and near 0
//!   for l2l with every setting (0–18 %).
//!
//! **Session 18: what l2l's demo shows, and where RSW acts.** No default changed. (This
//! session's machine, one thread per run, two runs sharing the two cores, 400 iterations per
//! network; `--example sorting`'s new knob `KERNEL=i` trains and judges one kernel of the
//! skill alone, with that kernel's own random draws.)
//! - *The demo barely shows the axis constraint* (`truth_inspect`, vgs-sim: the true l2l
//!   error every 10 frames). On the demo (render seed 1) it reads 22.9, 22.9, 20.8, 19.4,
//!   5.5, 19.1, 30.4, 24.5, 18.6, 12.4, 1.7, 10.5, 0, 0, 0 px: it starts small, dips to
//!   ≈ 5 px at frame 40, rises to ≈ 30 px and only then closes. Every one of render seeds
//!   1–8 shows the same shape (starts 11–40 px, dips to 2–10 px at frames 30–50, back up to
//!   21–32 px); random-target 21–25 start at 5–45 px and rise again to 18–40 px at frames
//!   50–80 before they close. The pen's 3 cm arc carries it across the
//!   cap's line of sight: its start (6 cm to the cap's −y side, towards the camera, 3.5 cm
//!   up) projects close to the cap's image line. Without the arc the error falls
//!   monotonically but from 11–40 px only; started from the cap's +y side instead it falls
//!   from 70–130 px to 0 on every demo and test video measured (with the arc it stays flat
//!   for ≈ 50 frames first). The trainer's one-step oracle agrees: the true associations'
//!   Σ r is 0.97 on the demo (the trained top-1's 3.68), 4.23 from the +y side without the
//!   arc (top-1 4.44–4.80).
//! - *So the world was changed to show it, and the change was not kept.* l2l alone
//!   (`KERNEL=1`, one network and one masked), l2l Acc background / random-target, weights
//!   seeds 0, 4, 8: the current world 29.1 / 37.2, 32.8 / 33.6, 42.7 / 33.3 %; +y start,
//!   no arc 56.1 / 36.7, 32.3 / 48.8, 36.0 / 69.1 % (means 34.9 / 34.7 against 41.5 /
//!   51.5 %, conAcc 0.41–0.68 against 0.16–0.50); +y start with the arc 46.1 / 10.0, 42.3 /
//!   17.2, 50.4 / 26.8 %. But through the built-in skill (its l2l networks take other
//!   draws) l2l gave 40.0 / 14.3 % (seed 0) and 31.1 / 29.9 % (seed 4) against 31.6 /
//!   23.1 and 44.5 / 29.6 % in the current world, and p2p fell: 83.5 / 67.9 % (seed 0) and
//!   83.7 / 85.3 % (seed 4) against 91.5 / 91.6 and 91.5 / 88.8 %. Two new tables (14,
//!   15) hold a correct p2p candidate on only 103 and 128 of 150 frames there (the
//!   ceiling both seeds hit exactly). A better-shown constraint does not by itself make
//!   l2l learnable: its wrong top-1s touch the cap's axis only (both segments on the cap,
//!   or one on the cap and one elsewhere) on most failing frames, in both worlds.
//! - *What l2l selects where it fails* (`TOPDUMP=15 KERNEL=1 VIDEOS=…`; the dump now shows
//!   all four l2l nodes, the top-1's `g` and the best correct candidate's rank and `g`).
//!   On random-target 25 and background 14 and 15 (0 % each) the top-1 pairs a short
//!   segment at the cap (its lower edge or shadow, often outside the axis band) with one on
//!   the demonstrator's hand or wrist — edges that move with the pen, horizontal or
//!   vertical — at `g` 0.17–0.94, while the best correct candidate ranks 4th–243rd with
//!   `g` ≤ 0.01 (a correct candidate is there on 124–139 of 150 frames). On random-target
//!   24 (76.7 %) the truth ranks first on 8 of the 10 frames sampled and 2nd–3rd on the
//!   others. So l2l does not narrowly miss: on those videos the scorer does not take the
//!   pen's short visible segments (the hand covers most of the pen) for the moving line.
//! - *Rim's closure tolerance* is already [`objective::FITTED_CLOSED_PX`] (4 px) for a
//!   fitted conic: `CLOSED=4` and `CLOSED=8` give the default's figures to the frame.
//! - *Where RSW acts, and why it shows no effect by default.* The example now prints each
//!   kernel's mass outside the top-10 on the demo's own frames (where RSW is trained), for
//!   the kernel's answer and for each network alone. Insertion p2p (`KERNEL=0`, which
//!   reproduces the built-in skill's p2p figures to the frame: 91.5 / 91.6 % with RSW,
//!   89.7 / 95.6 % without), weights seed 0:
//!
//!   | run | demo: kernel / networks alone | test videos: kernel | p2p Acc |
//!   |---|---|---|---|
//!   | defaults | 32.0 % / 12–70 % | 67.3 / 52.8 % | 91.5 / 91.6 % |
//!   | RSW off | 31.8 % / 13–69 % | 68.9 / 50.9 % | 89.7 / 95.6 % |
//!   | λ = 10 (`LAMBDA=10`) | 5.9 % / 3.0–12.0 % | 33.0 / 32.6 % | 90.7 / 86.3 % |
//!   | no credit fit (`CREDITFIT=0`) | 0.00 % / 0.00 % | 0.00 / 0.00 % | 70.8 / 87.5 % |
//!   | no credit fit, RSW off | 0.00 % / 0.00–0.01 % | 0.16 / 0.25 % | 69.7 / 86.7 % |
//!   | the paper's top-p form, no fit (`TOPP=1 CREDITFIT=0`) | 21.7 % / 0.00–5.4 % (mean 1.0 %) | — | demo 11 % |
//!   | top-p form, no fit, RSW off | 7.4 % / 0.3–85 % (mean 31.0 %) | — | demo 0 % |
//!
//!   So RSW does what the paper says where the paper's select-out is used: with `‖Ec‖` over
//!   the top-p only, mass outside them costs nothing but RSW, and without it three of the
//!   eight networks leave 56–85 % of it there (the paper: ≈ 75 % against < 0.1 %). (The
//!   kernel's figure there mixes members that disagree; the networks' own figures are the
//!   measure.) But that form does not learn here (demo Acc 0–11 %: the gradient reaches
//!   only the current top few, the collapse noted above). The default charges every
//!   candidate its own change ([`objective::EcForm::All`]), so no mass is left for RSW to
//!   hold back: 0.00 % with or without it. What spreads the default's mass (32 % on the
//!   demo, 53–67 % on the test videos) is the credit fit, whose target `softmax(credit/η)`
//!   shares it among candidates of near-equal credit (the same tip and opening seen through
//!   neighbouring keypoints), and RSW at λ = 0.1 does not counter it. At λ = 10 it does,
//!   in part: the demo's mass outside the top-10 falls from 32 to 5.9 % and the test
//!   videos' from 53–67 to 33 %, at a cost on new target poses (86.3 against 91.6 %: video
//!   23 68.7 against 98.7 %, 22 79.3 against 80.0 %); seed 4 gives 91.2 / 89.9 % (the
//!   default's 91.5 / 88.8 %, demo mass 6.5 %), seed 8 84.1 / 65.5 % (91.7 / 87.7 %; demo
//!   mass 21.4 %, two networks at 59 and 67 %), so λ stays 0.1 (Rim, `QUICK`: λ = 1
//!   and 3 leave the test residual at 45–56 % and 33–34 %, Acc within 2.3 points).
//!   l2l (no fit, the default form): 7.2 / 0.2 % on the test videos with RSW, 1.5 / 0.0 %
//!   without; Rim 44.3 / 42.8 % with, 41.9 / 42.2 % without. (Until this session
//!   [`objective::EcForm::TopP`] applied to the independent reward only; the tracked and
//!   chained changes summed over all candidates whatever it said. It now weights them as
//!   the paper's select-out does, [`objective::FrameStats::g_changes`]; the default is
//!   unchanged, and so is every figure measured with it.)
//!
//! **Session 19: six levers on Sorting, Edge, Rim and Insertion l2l, none kept; Rim's contact
//! frames are learnable with labels and get no credit without.** No default changed and no
//! code kept. (This session's machine, one thread per run, two runs sharing the two cores,
//! 400 iterations; `QUICK=1 --example sorting`: background 11, 12 / random-target 21, 22;
//! weights seed 0 unless said.)
//! - *Sorting, a dark base band on the block* (vgs-sim, the bottom fifth of every side face
//!   printed in the label's ink, so that the bottom corners are grey corners: session 13
//!   found the shaded paper at the wood's luma). Defaults 0.7, 0 / 2.0, 1.3 % (the current
//!   world 0.7, 0.7 / 1.3, 2.0 %); `CLOSED=4` the same; no credit fit, `CLOSED=4` 3.3, 8.0 /
//!   1.3, 2.7 % (seed 1: 0 % on all four); with colour detection and tracking as well (session
//!   15's best configuration) 3.3, 8.0 / 0, 0.7 % (seed 1: 0 %), against 26.0, 1.3 / 27.3,
//!   22.0 % without the band. Why a visible corner is not enough: the best correct candidate
//!   ends the demo 10–13 px apart (the slot corner lies under the block, and the nearest tray
//!   detections are the L mark's corners, 1–1.4 cm off), while the trained top-1s end 9–26 px
//!   apart; without the fit the top-1 was the back-right slot corner with the band's top
//!   above the front-right block corner (Σ r 6.39 against the truth's 5.05). Not kept.
//! - *Sorting, one role must rest* (`still_target_px` extended to p2p: a candidate whose two
//!   points both move more than 3 px over a transition gets no change, which removes the
//!   pairs of arm points and arm-over-wall junctions the credit fit chases on the first
//!   frames; code not kept): 0 % on all four with the fit and without. Without the fit the
//!   top-1 is a block point onto the tray's back-right corner, which ends 23 px off (Σ r
//!   5.08 against the truth's 4.81).
//! - *Edge* (p2l). Keypoints onto segments (`P2LSEG=60`, a correct candidate on 146–150 of
//!   150 frames) with `STILLTARGET=3`: 0 % on background 11, 12 and random-target 21, as
//!   without the rule. A world without the stylus's 4 cm lift (vgs-sim): with the lift the
//!   tip crosses the edge's line of sight halfway, so its true error is 3.7 px by frame 60
//!   of 150 and stays there while the tip slides along the edge; without it the error falls
//!   93 → 58 → 36 → 21 → 8.5 → 1.6 px at frames 0, 50, 60, 80, 90, 100 (`truth_inspect`).
//!   Learned with 20 keypoints: 0, 0 / 0, 22.7 % (seed 0) and 0, 0 / 0, 14.7 % (seed 1),
//!   but the current world gives 0, 0 / 0, 11.3 % at seed 1 too; onto segments 0, 0 / 0,
//!   2.0 %, the truth's Σ r 3.24 against the top-1's 5.05 (a stylus point 34 px above the
//!   tip, onto the ruler's edge). Not kept: Edge stays at 0–15 % on one video in four.
//! - *Rim's contact frames are learnable when told.* With labels (`LCN=1 --example supervised
//!   -- rim`) the network reaches demo 98.7 %, random-target 21 / 22 88.7 / 70.7 % and
//!   background 11 / 12 25.3 / 6.0 %, against the learned 56.0 / 57.3 and 54.7 / 34.0 %:
//!   the learned Rim is right on every demo frame up to frame 90 and wrong on every one
//!   after (demo hits 10 per 10 frames, then 0), where it takes a stylus point 20–30 px
//!   above the tip. *Why they get no credit* (`--example trainer_credit -- rim`): the
//!   trainer's credit ranks the truth 1st on the forward credit of frames 10–80 and on the
//!   backward credit of frames 50–90, but 56th–144th on the backward credit of frames
//!   100–120, and frames 130–149 have none. `PROBE=100` shows why: every point of the true
//!   candidate ends its backward track within 1–3 frames. KLT loses the tip at frame 97 → 96
//!   (its window spans the dark rim band and the white marker, and no keypoint lies within
//!   4 px to rescue it), and the five ellipse nodes end at frames 97–99 (the ellipse is
//!   re-fitted under the stylus and no node lies within the 3 px snap). Tried in the tracks,
//!   code not kept:
//!   - holding a fitted node where its snap fails if it stayed within 3 or 8 px of its start:
//!     two of the five nodes then reach back to frame 55, the tip still ends at 97;
//!   - rescuing a lost keypoint with a detection within 4 px instead of 1.5: no change;
//!   - carrying a lost moving keypoint by the median step of ≥ 3 followed moving tracks
//!     within 30 px: the tip is carried, but with the hand (to (327, 84) at frame 55, where
//!     the truth is near (308, 200)), so its credit is wrong even where its rank improves.
//!
//!   And in the objective (`FITFORWARD`, code not kept): the credit fit on each transition's
//!   first frame only, since the contact frames are only ever second frames and their
//!   backward credit favours the stylus points that survive: Rim 44.3 / 55.7 % (seed 0) and
//!   43.7 / 56.0 % (seed 1), against the defaults' 44.3 / 56.7 and 41.7 / 64.7 %. The
//!   contact frames stay wrong.
//!
//!   And a goal-state signal without tracks (`ARRIVAL=α`, code not kept): an *arrival*
//!   credit on the frames after the last moving transition's start, fitted as the credit fit
//!   is (`softmax(−φ(E)/η)` over the candidates whose point's 11 × 11 window differs from the
//!   demo's first frame's at the same pixel, NCC < 0.8 — something arrived there — and
//!   nearly nothing on the others), one such frame per batch. α = 1: Rim 42.7 / 56.3 %
//!   (seed 0), 32.3 / 55.7 % (seed 1); the goal frames stay wrong. Two reasons, dumped per
//!   frame: the last moving transition starts at frame 107 (the tip's overshoot), so the
//!   wrong frames 90–107 get none of it; and on frames 110–140 the arrived candidates within the 4 px
//!   closure include stylus points 40–80 px above the tip that lie on another of the
//!   frame's eight detected ellipses (E 0.8–2.8 px), which share the top credit with the
//!   tip. A second build (code not kept) counted only candidates whose point arrived and
//!   most of whose ellipse nodes did not (a still target), on every frame where such a
//!   candidate is within the closure tolerance (frames 100–149): there the top credit goes
//!   to stylus points 20–30 px above the tip, at 0.1–0.9 px from the rim's ellipse. *Rim's
//!   goal state is ambiguous in the image*: the stylus lands on the rim's front-left
//!   (200–250° round it), where the rim's outline runs along the stylus in the image, so
//!   the stylus points above the tip lie on the rim's image ellipse as well as the tip does
//!   — the learned top-1 on the contact frames is as closed as the truth, and only the
//!   judge's tip region tells them apart. A landing at the rim's front (255–285°, where the
//!   outline crosses the stylus; vgs-sim, not kept) removes that, but the tip then crosses
//!   the rim's image ellipse on its way (true error 27 → 7.5 → 5.5 → 14.5 → 1.1 px at frames
//!   60–100) and Rim learned no better: 43.7 / 51.3 % (seed 0), 43.7 / 51.7 % (seed 1), the
//!   demo still wrong from frame 80. The levers left: a tracker that follows a thin tip
//!   across the target's edge, and a landing that is unambiguous in the image without a
//!   crossing on the way.
//! - *GCR on Rim* (background / random-target conAcc; Acc in brackets): α_gcr 0: 0.678 /
//!   0.942 (44.0 / 56.7 %); 0.1, the default: 0.646 / 0.757 (44.3 / 56.7 %); 1: 0.745 / 0.927
//!   (45.0 / 57.0 %). Seed 1: GCR off 0.890 / 0.658 (41.3 / 66.7 %), the default 0.867 /
//!   0.492 (41.7 / 64.7 %). Switching GCR off does not lower conAcc on Rim either (on
//!   random-target it raises it on both seeds); the issue's second regulariser figure is
//!   not reproduced (Insertion p2p, session 17: the same).
//! - *Insertion without the pen's arc* (vgs-sim, the 3 cm lift removed, the start kept): the
//!   true l2l error falls monotonically, 22.9 → 21.5 → 14.0 → 6.4 → 1.6 → 0 px at frames 0,
//!   40, 50, 60, 90, 120 (session 18: it dipped to 5.5 px at frame 40 and rose to 30 px).
//!   l2l alone (`KERNEL=1`, the full protocol): 30.1 / 22.1 % against 29.1 / 37.2 %. Not
//!   kept.
//!
//! **Session 20: track rules mend the truth's credit on Sorting, not the training; GCR on
//! adjacent frames; GCR's weight, 30 for Rim.** One default changed: the built-in Rim
//! kernel's α_gcr (last item); no other library code kept. (This session's
//! machine, one thread per run, two runs sharing the two cores, 400 iterations per network;
//! `--example trainer_credit` now follows points on colour where `COLOURTRACK=1` asks for
//! it, as the trainer does, and prints the best correct candidate's points and credit.)
//! - *Why the truth's chained credit was low on Sorting* (colour detection and tracking,
//!   `COLOUR=1 COLOURTRACK=1`, the demo of render seed 1). Two things (the first found by
//!   printing where each point's forward track ends, `FOLLOW=1`):
//!   - *a moving point ended as "covered".* The detected block point nearest the labelled
//!     corner is the foot of the label's stripe, 11 px from the corner. It rests on the
//!     demo's first frames, so its track keeps a cover window, taken again at every step
//!     once it moves (re-anchoring). At frame 89 the block passes over the L mark, the
//!     window stops matching, and the track ends there as if covered. Detections on later
//!     frames join that track, so the truth's credit ended at frame 89 whatever frame it
//!     started on.
//!   - *the horizon rewards passing.* Over 40 frames, a block point passing a tray corner
//!     earns as much as the pair the demonstrator closes.
//!
//!   So one choice of transitions and three track rules were built (code not kept), each a
//!   switch:
//!   - *to the end*: transitions `(t, last)`;
//!   - *free movers*: a point that rested and has since moved more than `d` px loses its
//!     cover window;
//!   - *carry*: a lost moving keypoint takes the median step of the ≥ 3 followed moving
//!     tracks within `r` px;
//!   - *deviation*: a moving keypoint whose step strays more than 1.5 px from that median
//!     takes the median.
//!
//!   The forward-credit rank of the best correct candidate at frames 0, 10, …, 90:
//!
//!   | rules | rank |
//!   |---|---|
//!   | the default (H 40) | 49, 36, 45, 34, 23, 7, 14, 5, 37, 5 |
//!   | to the end | 5, 7, 7, 9, 11, 15, 14, 2, 37, 5 |
//!   | + free movers, 3 px | 2, 2, 3, 3, 2, 17, 1, 2, 15, 5 |
//!   | + free movers 20 px, carry 30 px | 2, 2, 2, 2, 2, 2, 2, 4, 4, 6 |
//!   | + deviation 1.5 px | 3, 3, 3, 3, 2, 1, 1, 1, 1, 3 |
//!
//!   What each rule did to the stripe's foot:
//!   - freed, KLT follows it to frame 98;
//!   - carried, to the end, but it slid along the block's bottom edge onto the L (15 px off
//!     by frame 105);
//!   - with the deviation rule, it stays on the stripe.
//!
//!   But the margins are ties: the truth earns 2.92 against the top's 2.96 at frame 0. Even
//!   followed, the true pair ends 11 px apart, because the block's own corner is not
//!   detected. Its rivals end 6–9 px apart: the back-right slot corner with a block point
//!   that ends over it, and the L arm's end with the stripe's foot.
//! - *Trained* (`QUICK`, weights seed 0). Session 15's configuration (colour detection and
//!   tracking, no credit fit, 4 px closure) gives 26.0, 1.3 / 27.3, 22.0 %, its figures to
//!   the digit. Added to it:
//!   - to the end: 0, 0 / 0, 0.7 %;
//!   - free 20 px, carry 30 px, deviation 1.5 px: 0, 0 / 0, 0.7 %;
//!   - both, and covered still points held where they rested: 0 % on all four, the
//!     selection on a static tray pair (‖E‖ 53 px throughout).
//!
//!   With the credit fit and the 12 px closure (the defaults), the transitions to the end
//!   with the free-mover and carry rules give 0 % on all four; its demo hits are on frames 0–40 only. Free movers
//!   and carry alone give 0, 0 / 0, 0.7 %. All four with the defaults' objective:
//!   - weights seed 0 gives 0.7, 0 / 14.0, 34.7 %, the demo right on 53 of its first 80
//!     frames and on none after (no transition starts after frame 109, so the goal frames
//!     are trained only as the last frame's backward credit);
//!   - seeds 1, 2, 3 give 0 % on all four, or 0.7 / 1.3 % on one video;
//!   - with the horizon's transitions added to the ones to the end, 0, 0.7 / 0, 0.7 %
//!     (seed 0) and 0, 0.7 / 0, 0 % (seed 1).
//!
//!   The better-ranked credit does not train a better selection: near ties stay near
//!   ties, and one weights seed in four learns something, as with session 15's
//!   configuration. (A `QUICK` Sorting run now takes 3–4 minutes, training 52–103 s.)
//!
//!   With session 19's dark base band as well (here every side face's bottom and one side
//!   strip in the label's ink; vgs-sim, not kept), the block's own corner is detected and
//!   followed to the end, yet it ends 8–9 px from the L's inner corner where it lands. The
//!   L arm's end is a resting point; the arriving block drags it 13 px (its cover window
//!   re-anchored step by step), to 3 px from the corner's track. With the 4 px closure and
//!   the rules, that pair is first at every frame from 0 to 60 (credit 3.88 against the
//!   truth's 3.35). Not trained.
//! - *Rim with the track rules* (full protocol, weights seed 0). Free 20 px, carry 30 px and
//!   deviation 1.5 px give 38.0 / 54.9 % against the default's 35.9 / 51.3 %, which is within
//!   a seed's spread. The contact frames' backward credit ranks the truth as before (108th,
//!   144th, 56th at frames 100–120). Holding the fitted nodes of a still ellipse where their
//!   snap fails makes it 134th, 194th and 93rd.
//! - *GCR on adjacent frames* (code not kept). Each transition's first frame was compared
//!   with the demo's next frame instead of with the transition's second frame, which lies
//!   40 frames on. The paper's transitions are consecutive frames, so its GCR asks the
//!   selection to stay put from one frame to the next. Rim, full protocol, mean conAcc on
//!   background / random-target (Acc):
//!
//!   | run | seed 0 | seed 1 |
//!   |---|---|---|
//!   | the default (GCR over the transition) | 0.701 / 0.731 (35.9 / 51.3 %) | 0.666 / 0.632 (37.5 / 58.8 %) |
//!   | GCR off | 0.669 / 0.734 (39.2 / 55.2 %) | 0.743 / 0.687 (37.9 / 59.2 %) |
//!   | adjacent, α_gcr 0.1 | 0.662 / 0.825 (37.7 / 54.1 %) | 0.698 / 0.701 (35.1 / 58.5 %) |
//!   | adjacent, α_gcr 1 | 0.652 / 0.725 (38.0 / 54.4 %) | — |
//!
//!   Over the two seeds, adjacent GCR raises conAcc on new target poses (0.763 against 0.711
//!   with GCR off) and lowers it on new tables (0.680 against 0.706). It also makes training
//!   1.5× slower (191–223 s against 127–150 s), so it was not kept. GCR off is still not
//!   worse than GCR on.
//! - *GCR's weight.* At the default α_gcr = 0.1 the term hardly counts: the normalised
//!   latents of a transition's two frames differ by ‖b̄' − b̄‖² ≈ 0.002–0.012 (the training
//!   log's `gcr`), so it moves `J` by ≈ 10⁻³, against credit-fit terms of 2–6. Rim, full
//!   protocol, mean conAcc on background / random-target (Acc):
//!
//!   | α_gcr | seed 0 | seed 1 | seed 2 |
//!   |---|---|---|---|
//!   | 0 (off) | 0.669 / 0.734 (39.2 / 55.2 %) | 0.743 / 0.687 (37.9 / 59.2 %) | 0.759 / 0.681 (32.0 / 55.9 %) |
//!   | 0.1 (the default) | 0.701 / 0.731 (35.9 / 51.3 %) | 0.666 / 0.632 (37.5 / 58.8 %) | 0.705 / 0.646 (35.5 / 55.5 %) |
//!   | 30 | 0.748 / 0.839 (36.0 / 55.2 %) | 0.678 / 0.710 (37.2 / 58.4 %) | 0.838 / 0.747 (33.3 / 55.1 %) |
//!   | 300 | 0.681 / 0.767 (38.8 / 55.9 %) | — | — |
//!
//!   At α_gcr = 30, switching GCR off lowers conAcc on Rim: over the three seeds the means
//!   are 0.755 / 0.765 with GCR and 0.724 / 0.701 without. New target poses are lower on
//!   every seed, new tables on two of three. Acc stays within a point (35.5 / 56.2 against
//!   36.4 / 56.8 %). This is the issue's second regulariser figure, in the paper's
//!   direction, on one kernel and at a weight 300 times the default.
//!
//!   **Kept for Rim alone**: the built-in Rim kernel takes α_gcr = 30
//!   ([`skill::RIM_GCR_WEIGHT`], a new per-kernel setting [`skill::KernelSettings::gcr_weight`]).
//!   It is not the objective's default, because Insertion (built-in skill, full protocol)
//!   loses at α_gcr = 30:
//!   - weights seed 0: p2p 83.5 / 88.9 % against 91.5 / 91.6 %, with p2p conAcc 0.832 /
//!     0.943 against 0.934 / 0.891; l2l 7.2 / 12.7 % against 31.6 / 23.1 %;
//!   - seed 4: p2p 87.8 / 92.5 % against 91.5 / 88.8 %, with conAcc 0.958 / 0.921 against
//!     0.996 / 0.971; l2l 24.3 / 35.9 % against 44.5 / 29.6 %.
//!
//! **Session 21: the credit fit on associations; Sorting's first learned selection; a
//! batch on two threads.** Three defaults changed: the built-in Sorting kernel fits each
//! *association's* whole-demo credit ([`association`], [`skill::SORTING_ASSOCIATION_FIT`])
//! and has a masked member ([`skill::SORTING_MASKED_MEMBERS`]), and the trainer takes a
//! batch's transitions on their own threads. (This session's machine, one thread
//! per run, two runs sharing the two cores, 400 iterations per network; `QUICK=1 --example
//! sorting -- sorting 400`: background 11, 12 / random-target 21, 22; weights seed 0 unless
//! said.)
//! - *Three world and track levers first, none kept* (code not kept):
//!   - *a slot with play* (vgs-sim: the slot 8 mm wider than the block on every side, so its
//!     corner stays in view ≈ 10 px from the block's at the goal; a pale slot, a dark L mark,
//!     an ink edge round every block face): the truth still ranks 32–42nd on the first
//!     frames (T-junctions of the arm over the table's far edge win there); trained 0 % on
//!     all four, with colour detection and tracking 0 % too, and with session 15's
//!     configuration (no fit, 4 px closure) 0 %: the top-1 took the tray's back-right
//!     corner with a hand point (Σ r 5.29 against the truth's 4.40).
//!   - *a smaller overshoot* (the human's last leg overshooting by 1–2 % instead of 5–9 %):
//!     the credit ranks were no better (truth 19–37th on frames 0–40, 105–645th on the goal
//!     frames). Not trained.
//!   - *T-junctions give no change* (a point whose track slides along an edge of the demo's
//!     median background — gradient ≥ 8 grey levels per pixel, ≥ 70 % of its moving steps
//!     within 0.35 of the edge's direction): it removed the arm-over-edge pairs from the
//!     first frames' credit (top credit 1.31 → 0.26 at frame 0), but trained 0.3, 0 / 1.3,
//!     0 % (colour 0 %): the top-1 took the tray's back-right corner with a block point.
//! - *What was wrong with the fit.* In every run above (and in session 20's) the trained
//!   top-1 earned *less* than the truth under hard selection (oracle Σ r 2.52–4.14 against
//!   4.22–4.81) with the credit fit, and more without it. The fit pulls each frame towards
//!   that frame's best-credited candidates, and those differ from frame to frame: arm
//!   junctions first, the truth on the approach, a hand point onto a tray corner at the
//!   goal. The network fits the mixture.
//! - *The association fit* ([`association`]): every detected point gets the identity of the
//!   chained track it lies on (a detection where a still point rested is that point seen
//!   again), a candidate's association is its set of identities, and each candidate is
//!   fitted to its association's credit summed over every moving transition, forward and
//!   backward (the larger of the two passes). The trainer's credit (`--example
//!   trainer_credit -- sorting`) then ranks the truth **1st on every frame 0–90** (credit
//!   0.77: the L mark's inner corner with the block point nearest the labelled corner,
//!   followed from frame 0 to 95), where each candidate's own credit ranked it 5th–49th.
//!   On frames 100–149 the truth's tracks have ended (the block point is lost at frame 95,
//!   the L corner is dragged 6 px by the landing block and ends at 117), and the best there
//!   is a hand point with the tray's back-right corner (credit 0.58).
//!   - all frames fitted: demo hits 10 per 10 frames on frames 0–90 and 0 after; test 5.3,
//!     1.3 / 23.3, 30.7 % (seed 0) and 0.7, 0 / 1.3, 31.3 % (seed 1) on the forward pass's
//!     identities alone, 3.3, 0.7 / 38.0, 44.7 % (seed 0) and 1.3, 1.3 / 2.7, 46.7 %
//!     (seed 1) with the backward pass's too;
//!   - **a frame whose best association earns less than 0.9 of the demo's best gets no fit**
//!     ([`objective::ObjectiveConfig::association_share`]; the reward term still acts
//!     there): seed 0 **60.0, 2.7 / 76.0, 62.7 %** (conAcc 0.827, 0.295 / 0.987, 0.967),
//!     the demo right on frames 0–90 and 120–149; seed 1 0, 0 / 7.3, 41.3 % (the goal
//!     frames wrong on the demo too); an earlier build of the same rule (identities only for
//!     points seen again after their track *ended*) gave seeds 0–3 28.7 / 39.0, 0.3 / 17.7,
//!     16.0 / 53.7 and 16.3 / 30.3 % (background / random-target means);
//!   - the goal frames taught instead by the best association's still point with the
//!     partners that close on it now (within 12 px): the credit then ranks the truth 1st
//!     at frames 100, 120 and 130, but trained 1.3, 1.3 / 10.0, 25.3 % (seed 0) and 0,
//!     0.7 / 0, 32.0 % (seed 1), the demo's goal frames wrong. Not kept;
//!   - with colour detection and tracking: 0, 0 / 0.7, 0.7 % (its top-1 a slot corner with
//!     the wrong block corner). With two members (`MEMBERS=2`, seed 1): 1.3, 1.3 / 6.7,
//!     74.0 %, in 117 s of training (the budget is 120 s for all of `vgs learn`).
//! - *Elsewhere it does not help, so it is Sorting's alone.* Insertion (built-in skill,
//!   full protocol, seed 0): p2p background 100, 98.0, 96.7, 63.3, 99.3 % (91.5 %, as
//!   before), random-target 100, 31.3, 7.3, 76.7, 85.3 % (60.1 % against 91.6 %); l2l
//!   unchanged (no credit fit on lines). Rim (full protocol): the demo's top-1 wrong on
//!   every frame, background 34.0, 18.7, 0, 4.7, 0 %: its ellipse nodes are snapped to
//!   re-fitted ellipses and keep no identity, so [`objective::ObjectiveConfig::for_kernel`]
//!   leaves kernels with fitted nodes out of it. Edge (`FITLINES=1`, the credit fit on its
//!   p2l kernel too, with associations): 2.7, 0 / 0, 7.3 %, the demo wrong throughout.
//!   Insertion's l2l alone (`KERNEL=1 FITLINES=1`, one network and one masked): 55.3, 56.0
//!   / 16.7, 89.3 % (seed 0) against 70.0, 12.0 / 7.3, 90.7 % without (41.0 / 49.0
//!   against 55.7 / 53.0 %), and 32.7, 30.0 / 6.0, 84.0 % on seed 1 (its baseline not
//!   run): not made a default.
//! - *Also tried on Sorting's landing frames, not kept:* leaving out of training the
//!   transitions the association fit teaches on neither side (seed 1: the landing frames
//!   stay wrong, background 11 0 %; seed 2: 2.0, 3.3 % on the new tables).
//! - **One masked member for Sorting** ([`skill::SORTING_MASKED_MEMBERS`], the session-14
//!   gate and the session-17 surface check, as Insertion's): with the association fit,
//!   `QUICK` 80.7, 33.3 / 76.0, 64.0 % (seed 0) and 83.3, 76.7 / 20.0, 66.0 % (seed 1),
//!   against 60.0, 2.7 / 76.0, 62.7 % and 0, 0 / 7.3, 41.3 % with one network; both at
//!   300 iterations 50.0, 46.0 / 69.3, 51.3 % (seed 0). Its cost was the budget: `vgs
//!   learn` took 113.5 and 116.0 s for the two networks. So:
//! - **A batch's two transitions now train on two threads** ([`train`](mod@train)): `J` is
//!   a mean of per-transition terms, each transition's gradient is taken on its own thread
//!   with its own single-thread pool, and the two are averaged in order (equal to the joint
//!   graph's within 10⁻⁴ relative, `a_batch_split_over_threads_matches_the_joint_graph`;
//!   resuming still gives the uninterrupted run's weights). Candle's CPU barrier pool serves
//!   one caller at a time, so `vgs` sets `CANDLE_NUM_THREADS=1`: `vgs learn` on the Sorting
//!   demo 64.6 → **35.4 s** for one network, **72.0 s** for the built-in two (BENCHMARKS.md,
//!   session 21), the weights the same with any thread setting.
//! - **Sorting with both defaults** (association fit, one plain and one masked network;
//!   the full protocol, weights seed 0): new tables 53.3, 37.3, 12.7, 65.3, 29.3 %
//!   (**39.6 %**, conAcc 0.819), new target poses 75.3, 54.0, 75.3, 82.0, 11.3 % (**59.6 %**,
//!   conAcc 0.915); robot random-target 9.3, 38.0 %, camera 1.3, 12.7 %, occlusion 0, 2.0 %.
//!   At the start of the session: 0.7–2 % on the human videos, 0–1.3 % on the robot's.
//!   Weights seed 1: new tables 86.0, 74.0, 50.7, 74.7, 10.7 % (**59.2 %**, conAcc 0.757),
//!   new target poses 40.7, 58.7, 83.3, 81.3, 51.3 % (**63.1 %**, conAcc 0.725); robot
//!   random-target 6.0, 72.0 %, camera 0.7, 30.0 %, occlusion 0, 0.7 %. Weights seed 2:
//!   18.0, 58.7, 50.0, 64.7, 0 % (**38.3 %**, conAcc 0.851) and 30.7, 60.0, 65.3, 82.7,
//!   10.7 % (**49.9 %**, conAcc 0.915). Weights seed 3: 54.7, 69.3, 39.3, 86.7, 3.3 %
//!   (**50.7 %**, conAcc 0.829) and 52.7, 66.7, 72.7, 76.7, 52.0 % (**64.1 %**, conAcc
//!   0.917). Over seeds 0–3: **47.0 / 59.2 %**.
//! - *The share* ([`objective::ObjectiveConfig::association_share`], the built-in skill,
//!   `QUICK`; the default 0.9 gives 45.3 / 64.7 % on seed 0 and 80.0 / 49.7 % on seed 1):
//!   0.95 the same to the digit on both seeds; 0.8 49.7 / 68.0 % and 81.3 / 20.7 %. 0.9
//!   stays.
//! - *Rim with the two threads* (full protocol, seed 0): background 54.7, 26.0, 40.7, 9.3,
//!   38.7 % (33.9 %, before 36.0 %), random-target 56.0, 57.3, 54.7, 52.7, 57.3 % (55.6 %,
//!   before 55.2 %); conAcc 0.658 / 0.822.
//! - *Insertion with the two threads* (built-in skill, full protocol, seed 0; the gradients
//!   summed in another order train other weights): p2p new tables 98.7, 96.7, 98.7, 65.3,
//!   97.3 % (91.3 %, before 91.5 %), new target poses 100, 98.7, 85.3, 94.7, 100 %
//!   (**95.7 %**, before 91.6 %); l2l 67.3, 16.7, 64.0, 0, 0 % (29.6 %) and 8.0, 91.3, 3.3,
//!   59.3, 0 % (32.4 %), before 31.6 / 23.1 %. Weights seed 4: p2p 98.7, 98.0, 96.7, 65.3,
//!   97.3 % (**91.2 %**) and 100, 98.7, 86.7, 97.3, 96.7 % (**95.9 %**; session 20's build
//!   91.5 / 88.8 %); l2l 28.0 / 35.6 %.
//!
//! **Session 22: the association fit's own temperature; the best association carried onto
//! the landing and goal frames.** Two defaults changed:
//! [`objective::ObjectiveConfig::association_temperature`] (0.02) and
//! [`objective::ObjectiveConfig::association_carry`] (on). (This session's machine, one thread per run, two runs sharing the two cores,
//! 400 iterations per network; `--example sorting` now writes its model with `SAVE=path`
//! and tests a written one with `LOAD=path`, so a model's dump is taken without training
//! it again; `--example trainer_credit` prints, with `IDS=1`, the identities of the truth's
//! points on the landing and goal frames.)
//! - *Where the full protocol failed* (session 21's defaults, weights seed 0, `TOPDUMP=10`):
//!   on the approach (frames 0–80) the top-1 is the truth on most videos; from frame 90 on
//!   it is wrong on most, its target point right (the L mark's inner corner) and its block
//!   point elsewhere, often a point of the sleeve (y ≈ 60–75). The relevances were flat:
//!   the top-1 took 0.01–0.25 of the mass, 70–89 % of it outside the top-10.
//! - *The fit's target was spread over rival associations.* The association credits are
//!   means over every moving transition's two sides, so they lie close together: at frame 0
//!   the truth 0.77, the same block point with the L's outer corner 0.73, with another L
//!   point 0.65. At the per-candidate temperature η = 0.1 the target `softmax(c/η)` gave the
//!   truth ≈ 40 % of its mass. Sorting, `QUICK`, weights seed 0, by the fit's η (background
//!   11, 12 / random-target 21, 22):
//!
//!   | η | Acc | residual mass outside the top-10 (test) |
//!   |---|---|---|
//!   | 0.1 (session 21) | 53.3, 37.3 / 75.3, 54.0 % | 67–84 % |
//!   | **0.02** | **79.3, 59.3 / 62.7, 69.3 %** | 0.2–3 % |
//!   | 0.005 | 56.0, 68.0 / 38.0, 17.3 % | 0.00 % |
//!
//!   Weights seed 1 at 0.02: 86.7, 51.3 / 42.7, 60.7 % (at 0.1: 80.0 / 49.7 % means). So
//!   the association fit takes its own temperature,
//!   [`objective::ObjectiveConfig::association_temperature`], 0.02 (the per-candidate fit
//!   of Insertion p2p and Rim keeps 0.1). The full protocol (new tables / new target poses,
//!   conAcc in brackets):
//!
//!   | weights seed | new tables | new target poses |
//!   |---|---|---|
//!   | 0 | 79.3, 59.3, 56.0, 83.3, 52.7 % (**66.1 %**, 0.756) | 62.7, 69.3, 66.7, 85.3, 22.7 % (**61.3 %**, 0.859) |
//!   | 1 | 86.7, 51.3, 60.0, 56.0, 43.3 % (**59.5 %**, 0.785) | 42.7, 60.7, 64.7, 76.7, 49.3 % (**58.8 %**, 0.857) |
//!   | 2 | 75.3, 42.7, 80.0, 83.3, 51.3 % (**66.5 %**, 0.750) | 40.0, 72.0, 85.3, 83.3, 15.3 % (**59.2 %**, 0.755) |
//!   | 3 | 50.0, 44.0, 49.3, 74.7, 18.0 % (**47.2 %**, 0.735) | 38.0, 8.0, 64.0, 75.3, 52.0 % (**47.5 %**, 0.746) |
//!   | mean | **59.8 %** (session 21: 47.0 %) | **56.7 %** (session 21: 59.2 %) |
//!
//!   Robot videos (seed 0): random-target 16.7, 27.3 %, camera 42.0, 9.3 %, occlusion 11.3,
//!   31.3 % (session 21: 9.3, 38.0 / 1.3, 12.7 / 0, 2.0 %). The test frames' residual mass
//!   outside the top-10 fell from 62–89 % to 0.0–3.0 %. New tables gain 13 points, new
//!   target poses lose 2.5; conAcc is lower (0.76 / 0.86 on seed 0 against 0.82 / 0.92).
//!   The failures stay on the landing and goal frames (90–149).
//! - *Carrying the block's points through the landing, for every association*: session 20's
//!   free-mover, carry and deviation rules (a point that rested loses its cover window
//!   20 px from where it rested; a lost mover takes the median step of the ≥ 3 movers KLT
//!   followed within 30 px; a mover straying 1.5 px from that median takes it), and a new
//!   detection within 4 px of a live moving track that no detection joined taking that
//!   track's identity. The stripe's foot is then followed to frame 149 (ending at
//!   (418, 250), 7 px from the block's corner), the detection at (421, 252) on the goal
//!   frames takes its identity, and the trainer's credit ranks the truth first on every
//!   fitted frame but 98–110 (where a tray point with a moving point scores 0.77 against
//!   0.83). The demo's top-1 is then right on 141 of 150 frames, and on the test videos the
//!   goal frames are right more often, but the approach is not: `QUICK`, seed 0, 54.3 /
//!   68.7 % (against 69.3 / 66.0 %), seed 1 25.3 / 43.3 % (against 69.0 / 51.7 %), the
//!   residual mass 14–51 %. At η = 0.1: 17.7 / 34.3 % and 33.0 / 29.0 %; the rules without
//!   the identities 37.0 / 21.7 %. The approach's top-1 then takes a tray or slot corner as
//!   its target. So the rules do not touch the credits or the fitted frames (next item).
//! - *With labels* (`--example supervised -- sorting`, `LCN=1`, the judge's correct
//!   candidates on every frame; demo / background 11, 12 / random-target 21, 22): with the
//!   trainer's augmentation (±35° rotation, no colour transform: `ROT=35 NOAUG=1`) 100 /
//!   84.7, 43.3 / 88.7, 92.0 % (seed 0) and 98.7 / 41.3, 26.7 / 96.7, 66.0 % (seed 1);
//!   with the colour transform and no rotation 97.3 / 18.7, 22.7 / 67.3, 20.7 % and 90.7 /
//!   8.7, 2.0 / 58.0, 5.3 %; with the colour transform and rotation 91.3 / 82.0, 44.7 /
//!   49.3, 32.7 % (seed 0); with the surface randomisation instead of rotation 92.7 / 65.3,
//!   18.7 / 70.7, 6.0 %. So labels on every frame would lift new target poses (the goal
//!   frames), and new tables are bound by the network as much as by the labels.
//! - *Longer training* (550 iterations, η 0.02, `QUICK`, seed 0): 71.3 / 43.7 % against
//!   69.3 / 66.0 % at 400.
//! - **The carried extension** ([`objective::ObjectiveConfig::association_carry`],
//!   [`association::fit_associations`]; the default since this session). The same
//!   mover rules, kept this time as [`chain::TrackRules::with_movers`], but used only to
//!   *name* the points of the frames the association fit leaves empty: there the candidates
//!   whose carried identities are the demo's best association's take its credit, the others
//!   none; the credits and the fitted frames stay as they were. The trainer's credit then
//!   ranks the truth first on every frame but 105–110 (where the stripe's foot is not
//!   detected), and the demo's top-1 is right on 145–150 of its 150 frames (before: 135).
//!   `QUICK`: seed 0 93.3, 51.3 / 64.0, 53.3 % (72.3 / 58.7 %, against 69.3 / 66.0 %), seed
//!   1 96.7, 61.3 / 84.0, 61.3 % (79.0 / 72.7 %, against 69.0 / 51.7 %). The full protocol:
//!
//!   | weights seed | new tables | new target poses |
//!   |---|---|---|
//!   | 0 | 93.3, 51.3, 50.0, 84.7, 22.0 % (**60.3 %**, 0.727) | 64.0, 53.3, 94.7, 97.3, 20.7 % (**66.0 %**, 0.855) |
//!   | 1 | 96.7, 61.3, 69.3, 36.0, 18.7 % (**56.4 %**, 0.829) | 84.0, 61.3, 66.0, 84.7, 68.7 % (**72.9 %**, 0.877) |
//!   | 2 | 57.3, 86.0, 51.3, 44.7, 21.3 % (**52.1 %**, 0.794) | 57.3, 38.7, 89.3, 88.0, 28.0 % (**60.3 %**, 0.863) |
//!   | 3 | 88.0, 51.3, 74.7, 90.0, 17.3 % (**64.3 %**, 0.774) | 70.0, 47.3, 70.0, 83.3, 56.0 % (**65.3 %**, 0.887) |
//!   | mean | **58.3 %** (η 0.02 alone: 59.8 %) | **66.1 %** (η 0.02 alone: 56.7 %) |
//!
//!   Mean conAcc 0.781 / 0.871 (η 0.02 alone 0.757 / 0.804). The goal frames are now right
//!   on most videos. What fails is the block point on some videos' approach and goal: it
//!   takes a point of the arm, confidently (g 0.6–0.97). On random-target 25 the sleeve is
//!   dark red, and its cuff over the skin looks like the label's dark red stripe ending on
//!   the white block, which is what the block point is (the demo's sleeve is magenta).
//!   Background 15 fails the same way from frame 80 on (17–22 % on every seed).
//! - *Two plain and two masked members at 300 iterations* (η 0.02, `QUICK`, seed 0, 178 s
//!   of training): 36.3 / 46.3 %. *RSW off* (η 0.02, `QUICK`, seed 0): 56.7 / 58.7 %, the
//!   residual mass outside the top-10 0.58 / 0.03 % (with RSW 1.84 / 0.18 %): with the sharp
//!   fit the mass is concentrated with or without RSW. *The surface randomisation* cannot be
//!   trained with standardised patches (the trainer refuses it).
//! - *The share with the carried extension* (`ASSOCSHARE=0.97`, `QUICK`, seed 0): the same
//!   figures as 0.9 to the digit (72.3 / 58.7 %).
//! - *Insertion l2l with the association fit* (`KERNEL=1 FITLINES=1 ASSOCFIT=1`, one plain
//!   and one masked network, `QUICK`; η 0.02 and the carried extension): seed 0 25.3, 24.7 /
//!   4.7, 62.0 % (25.0 / 33.3 %; session 21's fit at η 0.1 55.7 / 53.0 %, no fit 41.0 /
//!   49.0 %), seed 1 56.0, 44.7 / 6.0, 91.3 % (50.3 / 48.7 %). Session 21's missing
//!   baseline, seed 1 without the fit: 72.7, 34.0 / 6.7, 88.7 % (53.3 / 47.7 %; with the fit
//!   at η 0.1 31.4 / 45.0 %). Over the two seeds the fit does not help l2l at either η: l2l
//!   keeps no credit fit.
//! - **48-pixel patches for Sorting** ([`skill::Skill::patch_size`],
//!   [`skill::SORTING_PATCH_SIZE`]; the default for the built-in Sorting since this
//!   session; `PATCH=48`, with the carried extension). `QUICK`: seed 0 86.0 / 72.0 %
//!   (against 72.3 / 58.7 %), seed 1 71.7 / 56.3 % (79.0 / 72.7 %). The full protocol:
//!
//!   | weights seed | new tables | new target poses |
//!   |---|---|---|
//!   | 0 | 77.3, 94.7, 97.3, 62.0, 14.0 % (**69.1 %**, 0.623) | 76.7, 67.3, 82.0, 83.3, 81.3 % (**78.1 %**, 0.834) |
//!   | 1 | 88.7, 54.7, 58.0, 54.7, 16.7 % (**54.5 %**, 0.816) | 32.0, 80.7, 84.0, 74.7, 72.7 % (**68.8 %**, 0.742) |
//!   | 2 | 81.3, 77.3, 72.0, 66.0, 12.0 % (**61.7 %**, 0.848) | 43.3, 38.7, 72.7, 76.0, 71.3 % (**60.4 %**, 0.462) |
//!   | 3 | 93.3, 69.3, 78.0, 83.3, 1.3 % (**65.1 %**, 0.944) | 28.0, 78.7, 88.0, 87.3, 78.7 % (**72.1 %**, 0.876) |
//!   | mean | **62.6 %** (32 px: 58.3 %) | **69.9 %** (32 px: 66.1 %) |
//!
//!   Three seeds of four gain; mean conAcc 0.808 / 0.729 (32 px: 0.781 / 0.871). Random-
//!   target 25, the dark red sleeve, rises from 20.7 to 81.3 % (seed 0): the wider patch
//!   sees the block's print beside the stripe. Background 15 stays the worst video (1–17 %).
//!   Its cost (BENCHMARKS.md, session 22): `vgs learn` on the Sorting demo 69.3 → 93.8 s
//!   (the budget is 120 s), inference at N = 60 10.7 → 12.9 ms a frame (78 fps). The
//!   other skills keep the front end's 32 pixels. The robot videos (seed 0) do not gain:
//!   random-target 2.7, 43.3 %, camera 38.0, 30.0 %, occlusion 19.3, 22.7 % (26.0 % over the
//!   six, against 34.0 % with 32-pixel patches and the carried extension: 44.0, 44.7 /
//!   27.3, 0.7 / 32.7, 54.7 %).
//!   *The other skills at 48 pixels* (`PATCH=48`, full protocol, weights seed 0): Rim
//!   29.5 / 54.0 % (32 px: 33.9 / 55.6 %); Insertion p2p 95.3, 92.0, 99.3, 64.7, 94.7 %
//!   (89.2 %) / 100, 96.7, 22.7, 98.7, 100 % (83.6 %) against 91.3 / 95.7 %, l2l 22.0 /
//!   23.2 % against 29.6 / 32.4 %, training 373 s. So they keep 32 pixels.
//!
//! **Session 23: context erasing and rival recolouring for Sorting.** Two defaults changed:
//! the built-in Sorting kernel trains with context erasing ([`augment`], "Context erasing";
//! [`skill::SORTING_CONTEXT_ERASE`] 0.5) and with rival recolouring ("Rival recolouring";
//! [`skill::SORTING_RIVAL_RECOLOUR`] 0.5). (This session's machine, one thread per run, two
//! runs sharing the two cores, 400 iterations per network; `--example sorting -- sorting
//! 400`, the full protocol unless said.)
//! - *Why background 15 fails.* Marble is the one new table whose greys are the block's: the
//!   surface check hands the video to the masked network, and its mask (distance 0.12)
//!   speckles the block's face, which on this table renders (0.53, 0.59, 0.59) against the
//!   marble centre (0.46, 0.50, 0.55). The demo's mask hides the tan hand with the wood; the
//!   marble video's pink hand stays. Weights seed 0 took the slot's corner with the L mark's
//!   outer corner on every approach frame (a still pair, 13 px apart, g 0.55–0.97); the
//!   plain network alone (`MASKED=0`) 8.7 % on it, a far tray point with the slot corner.
//! - *A tighter mask, not kept* (`SURFMASK`, no erasing): at 0.05 background 15, 11, 12
//!   18.0, 93.3, 89.3 % (seed 0); at 0.08 the full protocol 98.0, 98.7, 93.3, 1.3, 17.3 %
//!   (61.7 %, conAcc 0.908) / 20.7, 91.3, 68.7, 93.3, 69.3 % (68.7 %, 0.918) on seed 0 and
//!   90.7, 80.7, 70.7, 4.7, 27.3 % (54.8 %) / 26.0, 70.7, 76.7, 88.7, 64.0 % (65.2 %) on
//!   seed 1, against 69.1 / 78.1 and 54.5 / 68.8 % at 0.12: the block is whole on marble
//!   and background 15 still fails; background 14 falls to 1–5 %.
//! - **Context erasing** (`ERASE=p`): each training patch loses one rectangle of its
//!   surroundings with probability `p`, the centre kept. At `p` = 0.5:
//!
//!   | weights seed | new tables | new target poses |
//!   |---|---|---|
//!   | 0 | 83.3, 97.3, 96.7, 77.3, 52.7 % (**81.5 %**, 0.833) | 45.3, 67.3, 62.7, 92.7, 74.0 % (**68.4 %**, 0.910) |
//!   | 1 | 94.7, 68.7, 82.0, 58.7, 51.3 % (**71.1 %**, 0.894) | 62.7, 80.0, 80.7, 88.7, 80.7 % (**78.5 %**, 0.935) |
//!   | 2 | 93.3, 77.3, 76.0, 87.3, 2.0 % (**67.2 %**, 0.905) | 20.0, 37.3, 98.7, 72.7, 59.3 % (**57.6 %**, 0.446) |
//!   | 3 | 80.0, 77.3, 82.7, 17.3, 2.0 % (**51.9 %**, 0.885) | 68.0, 85.3, 76.7, 89.3, 93.3 % (**82.5 %**, 0.922) |
//!   | mean | **67.9 %** (session 22: 62.6 %) | **71.8 %** (session 22: 69.9 %) |
//!
//!   Mean conAcc 0.879 / 0.803 (session 22: 0.808 / 0.729). Background 15 rises to 52.7 and
//!   51.3 % on seeds 0 and 1 and stays at 2.0 % on seeds 2 and 3, where the block point
//!   takes a point of the mustard sleeve's cuff, from frame 0 on (g 0.63–0.96; seed 2). At
//!   `p` = 0.8: seed 0 76.7, 78.7, 99.3, 5.3, 18.0 % (55.6 %, 0.834) / 59.3, 96.0, 88.7,
//!   71.3, 70.7 % (77.2 %, 0.843), seed 1 95.3, 75.3, 95.3, 83.3, 56.0 % (81.1 %, 0.841) /
//!   44.0, 86.0, 94.0, 90.0, 78.7 % (78.5 %, 0.774): 73.1 % over the four means against
//!   74.9 % at 0.5, so 0.5 is the default.
//! - *The surface check with context erasing* (the saved seed-0 model, `NOSURFACECHECK=1`:
//!   every background frame gated between the plain and the masked network): 89.3, 90.0,
//!   80.0, 1.3, 26.7 % (57.5 %) against 81.5 % with the check. The check stays.
//! - *Rim with context erasing* (`ERASE=0.5 -- rim`): weights seed 0 40.4 / 56.1 % (conAcc
//!   0.663 / 0.771) against 33.9 / 55.6 % (0.658 / 0.822); seed 1 38.1 / 59.5 % (0.648 /
//!   0.721) against 39.9 / 57.6 % (0.727 / 0.688), the baseline re-run with this build.
//!   +1.8 points on the mean, conAcc down on three numbers of four: Rim keeps none.
//! - *Robot videos* (seed 0, the new default): random-target 34.7, 43.3 %, camera 53.3,
//!   60.7 %, occlusion 24.0, 25.3 % (40.2 % over the six; session 22 26.0 %); seed 1
//!   random-target 22.3 %, camera 53.3 %, occlusion 33.7 % (means of two; 36.4 % over the
//!   six).
//! - *Zoom jitter with context erasing, not kept* (`SCALE=0.2`: each training patch
//!   resampled by `exp(U(−0.2, 0.2))`, [`augment::AugmentConfig::scale_jitter`], off by
//!   default): weights seed 0 78.7, 72.0, 88.7, 78.0, 48.0 % (73.1 %, conAcc 0.815) / 65.3,
//!   95.3, 81.3, 92.0, 86.0 % (84.0 %, 0.922), robot 39.3, 44.0 / 42.0, 44.7 / 31.3, 33.3 %;
//!   seed 1 73.1 / 76.5 % (0.809 / 0.751); seed 2 65.9 / 56.4 % (0.635 / 0.386); seed 3
//!   70.1 / 77.2 % (0.923 / 0.740). Over seeds 0–3 70.6 / 73.5 % against 67.9 / 71.8 %,
//!   but conAcc 0.796 / 0.700 against 0.879 / 0.803 (lower on three seeds of four on
//!   either half), and the robot videos 39.1 against 40.2 %: within the seeds' spread on
//!   Acc, and the consistency bar moves away.
//! - *Context erasing elsewhere, not kept* (`ERASE=0.5`, `QUICK`, weights seed 0):
//!   Insertion l2l alone (`KERNEL=1`, one plain and one masked network) 54.7, 15.3 / 4.7,
//!   67.3 % (35.0 / 36.0 %) against 70.0, 12.0 / 7.3, 90.7 % (41.0 / 49.0 %, session 21);
//!   Edge 0 % on all four (before: 0–15 % on one video in four).
//! - **Rival recolouring** (`RECOLOUR=q`, with context erasing): on each frame the
//!   association fit teaches, the points of no candidate it favours (at least half the
//!   best one's target) are rivals, and each rival's patch gets a random hue with
//!   probability `q`. Why: the block point's remaining rival on new videos is the sleeve's
//!   cuff (background 15 on seeds 2 and 3, random-target 21 frames 20–70 on seed 0), told
//!   apart in the demo by the magenta of its sleeve. At `q` = 0.5 (a first build took the
//!   highest fitted change for the best, so it recoloured nothing and gave the erasing
//!   run's figures to the digit):
//!
//!   | weights seed | new tables | new target poses |
//!   |---|---|---|
//!   | 0 | 98.7, 98.7, 77.3, 97.3, 74.0 % (**89.2 %**, 0.945) | 74.7, 79.3, 79.3, 89.3, 83.3 % (**81.2 %**, 0.898) |
//!   | 1 | 88.0, 83.3, 77.3, 98.7, 46.0 % (**78.7 %**, 0.838) | 19.3, 85.3, 97.3, 92.0, 64.7 % (**71.7 %**, 0.872) |
//!   | 2 | 95.3, 96.7, 98.0, 88.7, 41.3 % (**84.0 %**, 0.778) | 54.7, 51.3, 95.3, 89.3, 98.7 % (**77.9 %**, 0.770) |
//!   | 3 | 74.7, 96.7, 90.7, 24.0, 10.0 % (**59.2 %**, 0.831) | 45.3, 76.7, 94.0, 96.7, 96.7 % (**81.9 %**, 0.819) |
//!   | mean | **77.8 %** (erasing alone: 67.9 %) | **78.2 %** (erasing alone: 71.8 %) |
//!
//!   Every seed gains (the four means of both halves: 85.2, 75.2, 81.0, 70.6 % against
//!   75.0, 74.8, 62.4, 67.2 %). Mean conAcc 0.848 / 0.840 (erasing alone 0.879 / 0.803).
//!   Background 15 is still the worst video (10–74 %), then random-target 21 (19–75 %).
//!   Kernels without the association fit (Insertion, Rim, Edge) never recolour: their
//!   frames have no fitted association to spare.
//!   Robot videos (the new defaults): seed 0 random-target 36.0, 54.7 %, camera 63.3,
//!   79.3 %, occlusion 35.3, 51.3 % (53.3 % over the six; erasing alone 40.2 %); seed 1
//!   48.0, 66.7 / 43.3, 0.7 / 2.0, 2.7 % (27.2 %; erasing alone 36.4 %). `vgs demo`'s
//!   Sorting model (90 demo frames, 100 iterations per network; its masked network right on
//!   28 % of its own demo) scores 7.8 % on its new table (erasing alone 62.2 %, session 22
//!   14.4 %): the recolouring needs the full training to pay. At 250 iterations: 68.9 %,
//!   conAcc 0.996 (`vgs demo --learn-iterations 250`, and since this session `vgs demo`'s
//!   own `--sorting-iterations`, default 250; the demo takes 170 s).
//!   At `q` = 1.0 (every rival recoloured): seed 0 59.3 / 52.9 % (conAcc 0.536 / 0.535),
//!   seed 1 71.7 / 78.8 % (0.884 / 0.956), against 89.2 / 81.2 and 78.7 / 71.7 % at 0.5:
//!   0.5 stays. At `q` = 0.25 (the last runs of the session, two seeds only, so not
//!   made the default): seed 0 96.7, 88.7, 80.7, 88.7, 58.0 % (82.5 %, conAcc 0.767) /
//!   92.0, 95.3, 92.7, 86.7, 77.3 % (88.8 %, 0.981); seed 1 97.3, 81.3, 74.7, 82.7,
//!   58.0 % (78.8 %, 0.901) / 50.0, 90.0, 78.7, 92.0, 87.3 % (79.6 %, 0.883). The two
//!   seeds' four means: 85.7, 79.2 % against 85.2, 75.2 % at 0.5, and background 15 at
//!   58.0 % on both. Seeds 2 and 3 at 0.25 are the next measurement.

// The notebook links to the crate's items by their short names.
#[allow(unused_imports)]
use crate::*;
