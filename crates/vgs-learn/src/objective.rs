//! The VGS-IL objective (ALGORITHM.md §4.5), per mini-batch of transitions `(t, t + gap)`:
//!
//! ```text
//! J = mean_{(t,t')} [ (1 − w)·r*  −  α_gcr·‖b̄_{t'} − b̄_t‖²  (+ α_c·consistency) (− α_fit·credit fit) ]  (+ γ·closure)
//! r* = −tanh(β·(‖Ec_{t'}‖ − ‖Ec_t‖)) − λ·½(RSW_t + RSW_{t'})
//! ‖Ec_t‖ = Σ_{j ∈ top-p} g_j‖E_j‖,   RSW_t = 1 − Σ_{j ∈ top-p} g_j,   b̄_t = Σ_j g_j z_j / ‖·‖
//! ```
//! `g = softmax(b)` over each frame's candidates; `w = d log Z/d r*` is evaluated in closed form
//! at the current `r*` and treated as a constant, so `∇J` is the InMaxEnt gradient
//! `(1 − w)∇r*` ([`crate::inmaxent`]). The trainer maximises `J`.
//!
//! Switches for ablations: [`ObjectiveConfig::rsw`] (λ term), [`ObjectiveConfig::gcr`], and the
//! §9 **closure** extension ([`ObjectiveConfig::closure`], a deviation from the paper, off by
//! default): each batch also takes one frame from the first and one from the last
//! `closure_window` frames of the demo and adds `−γ·log(ε + ‖Ec_end‖/‖Ec_start‖)` (with
//! [`ErrorScale::Log`], whose `‖Ec‖` is already a log, `−γ·(‖Ec_end‖ − ‖Ec_start‖)`), which
//! rewards associations that *close* rather than merely shrink. With the end-only form (the
//! closure default) the start frame is not drawn into the batch at all.
//!
//! The **tracked-consistency** term ([`ObjectiveConfig::consistency`], off, a deviation) adds
//! `α_c·Σ_{(j,k)} g_{t,j} g_{t',k}` per transition: the probability that both frames select
//! the same association, candidate `j` of `t` being candidate `k` of `t'` by KLT
//! ([`TransitionChanges::links`], [`tracked_consistency`]). Only associations that move count
//! (see [`crate::history`] for why and for what it measured).
//!
//! The **credit-fit** term ([`ObjectiveConfig::credit_fit`], a deviation, on by default since
//! session 9 for kernels without a line role) adds
//! `−α_fit·H(q, softmax(b))` per transition (the mean over its two frames), `q = softmax(c/η)` from the
//! candidates' own tracked credits ([`credit_cross_entropy`]): where the reward's gradient has
//! died on a candidate the network rates unlikely, the cross-entropy still pulls the
//! best-credited one up (measured in [`crate::history`], session 9).

use candle_core::{Device, Tensor, D};
use serde::{Deserialize, Serialize};
use vgs_model::{CandidateBatch, FrameCandidates, KernelNet};

use crate::data::KernelFrame;
use crate::error::{LearnError, Result};
use crate::inmaxent::{InMaxEnt, DEFAULT_SIGMA0};

/// How a frame's task error `‖Ec‖` is formed from the relevances (ALGORITHM.md §3.5).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum EcForm {
    /// `Σ_{j ∈ top-p} g_j‖E_j‖` (§3.5's reconstruction of P2's Ec): the gradient reaches only
    /// the current top-p candidates of each frame. With the tracked and chained rewards the
    /// candidates' own changes are weighted the same way (`softmax(b)` on the top-p, 0
    /// elsewhere; since session 18 — before, those rewards summed over all candidates
    /// whatever this said), so mass outside the top-p is held back by RSW alone.
    TopP,
    /// `Σ_j g_j‖E_j‖` over all candidates (§3.5's "equivalent in the limit" form, RSW → 0):
    /// every candidate gets gradient `g_j(‖E_j‖ − ‖Ec‖)`, which lets the untrained network
    /// find the closing association. The default.
    All,
}

/// What the reward's `Δ‖Ec‖` of a transition `(t, t')` compares.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum RewardForm {
    /// `‖Ec_{t'}‖ − ‖Ec_t‖` with each frame's own selection (the paper's form). Summed over a
    /// demo it telescopes to first-minus-last, which the network games (see
    /// [`crate::motion`]).
    Independent,
    /// `½(Σ_j g_{t,j} Δ_j + Σ_j g_{t',j} Δ'_j)`: each candidate's own change `φ(E(t')) −
    /// φ(E(t))`, its points followed by KLT into the other frame ([`crate::motion`]); a
    /// candidate not followed has change 0. A deviation (§9); the default until session 4.
    Tracked,
    /// As [`RewardForm::Tracked`], but each point is followed frame by frame through the whole
    /// transition ([`crate::chain`]: shared tracks, covered points end), and a candidate's
    /// change is taken at the last frame its points all reach. Meant for long transitions
    /// (`TrainConfig::frame_gap` tens of frames): a return over a horizon instead of a step
    /// (deviation, §9; the default since session 4).
    Chained,
}

/// How each candidate's error enters `‖Ec‖` (ALGORITHM.md §9: normalised errors).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case", tag = "form")]
pub enum ErrorScale {
    /// `‖E_j‖` in pixels: the paper's form.
    Pixels,
    /// `log(f + ‖E_j‖)` (a §9 "normalised error" deviation): a step's reward then measures
    /// each association's error change *relative to its size*, and summed over a demo it is
    /// the log of that association's closure ratio, so an association that closes to zero
    /// out-scores one that merely shrinks. The floor `f` (pixels) keeps detector jitter on a
    /// closed pair from dominating.
    Log {
        /// Floor `f`, pixels.
        floor_px: f64,
        /// Closure tolerance `c` (pixels, default 0): errors below it count as closed,
        /// `log(f + max(‖E_j‖, c))` ([`crate::chain`]: detected corners of parts in contact stay
        /// apart by several pixels, and a pair that merges onto one detection must not out-score
        /// them).
        #[serde(default)]
        closed_px: f64,
    },
}

impl ErrorScale {
    /// The transformed error.
    pub fn apply(&self, norm: f32) -> f32 {
        match self {
            ErrorScale::Pixels => norm,
            ErrorScale::Log { floor_px, closed_px } => {
                // Not `f64::max`: it would turn a NaN (an unfollowed candidate) into the tolerance.
                let e = f64::from(norm);
                let e = if e < *closed_px { *closed_px } else { e };
                (e + floor_px).ln() as f32
            }
        }
    }
}

/// Settings of the objective.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ObjectiveConfig {
    /// What `Δ‖Ec‖` compares. Default [`RewardForm::Chained`] over the trainer's 40-frame
    /// transitions (deviation, see [`crate`] and [`crate::chain`]; [`RewardForm::Tracked`]
    /// was the default until session 4).
    pub reward_form: RewardForm,
    /// [`RewardForm::Chained`] only: a point that stops being followed before the transition
    /// ends while still within this many pixels of where it was at its start was covered (a
    /// still point is lost only when something moves over it), and its candidates get no
    /// change — they are not measured "closed" at the moment something covers them. 0 = off
    /// (the default; see [`crate::history`] for what it measured).
    pub still_lost_px: f64,
    /// [`RewardForm::Chained`] only: a point that was still on its first step is checked for
    /// cover against the window where it rested; once KLT has moved it more than this many
    /// pixels from there and that check passed, its window there is what later steps are
    /// checked against (it is settling or starting to move, like a tip sliding into contact,
    /// not covered). Default 0.5 (session 10); 0 = off:
    /// always the first frame's window (until session 9), which ended the tracks of parts
    /// that come to rest against a static edge, and so gave the demo's goal frames no
    /// credit (see [`crate::chain`]). Missing from a saved configuration it reads as 0: such
    /// a file was written before the rule existed.
    #[serde(default)]
    pub cover_reanchor_px: f64,
    /// [`RewardForm::Chained`] only, kernels that bring a point onto a line or a conic (p2l,
    /// p2c): a candidate whose line or conic points move more than this many pixels over a
    /// transition gets no change there. The demonstrator brings the part to a target that
    /// rests; a line through points of the moving part onto a resting point closes as well
    /// and is the converse constraint (Edge's failure, [`crate::history`]). 0 = off. Missing from
    /// a saved configuration it reads as 0. Measured in [`crate::history`] (session 16).
    #[serde(default)]
    pub still_target_px: f64,
    /// Whether kernels with a line role re-anchor the cover check too
    /// ([`ObjectiveConfig::for_kernel`]). Default false: measured on Insertion l2l (weights
    /// seeds 0 and 2) re-anchoring lowered its random-target Acc from 19.3 / 36.9 % to
    /// 4.5 / 28.1 % and its background from 17.9 % to 0 % on seed 0 ([`crate::history`]).
    pub cover_reanchor_lines: bool,
    /// How candidate errors enter `‖Ec‖`. Default `Log { floor_px: 1, closed_px: 12 }`
    /// (deviation, see [`crate`] and [`crate::chain`]; `Pixels` is the paper's form; the
    /// one-step tracked reward used `Log { floor_px: 10, closed_px: 0 }`).
    pub error_scale: ErrorScale,
    /// Reward scale β. `None`: §4.1's rule, `1 / median |Δ‖Ec‖|` over the demo's transitions
    /// with the untrained network, then frozen. Default `Some(1.0)`: over a 40-frame chained
    /// transition the closing association's change is `Δφ ≈ −1` to `−3`, so β = 1 keeps the
    /// reward out of saturation and a larger closure earns more. (The one-step tracked reward
    /// used β = 10: its typical step `Δφ ≈ −0.1` then maps to `r ≈ 0.76`, the value §4.1's rule
    /// aims for; β = 3 let the RSW penalty collapse the selection onto a static pair there.)
    pub beta: Option<f64>,
    /// Alternatives `p` kept by the select-out (RSW, and `‖Ec‖` when [`EcForm::TopP`]).
    /// Default 10.
    pub top_p: usize,
    /// Which candidates `‖Ec‖` sums over. Default [`EcForm::All`].
    pub ec_form: EcForm,
    /// Temperature τ of the relevances inside `‖Ec‖` and `b̄` (`softmax(b/τ)`; RSW and
    /// inference keep τ = 1). τ > 1 keeps gradient on alternatives once the selection is
    /// peaky (an exploration deviation). Default 4 (measured with the tracked reward: τ = 1
    /// collapses onto the first peaky pair).
    pub ec_temperature: f64,
    /// Use the RSW penalty on the reward. Default true.
    pub rsw: bool,
    /// λ of the RSW penalty. Default 0.1.
    pub lambda_rsw: f64,
    /// σ0 of InMaxEnt. Default 0.55.
    pub sigma0: f64,
    /// Use the geometry-consistent regulariser. Default true.
    pub gcr: bool,
    /// α_gcr. Default 0.1.
    pub alpha_gcr: f64,
    /// L2-normalise `b̄` before GCR. Default true.
    pub gcr_normalise: bool,
    /// Subtract the frame's mean latent from `b̄` before normalising, so that GCR compares
    /// what sets the *selected* association apart rather than the latent common to all
    /// candidates (measured: without it `‖b̄' − b̄‖² ≈ 0` and GCR does not bind). Default false.
    pub gcr_center: bool,
    /// Add the tracked-consistency term `α_c · Σ_{(j,k) linked} g_{t,j} g_{t',k}`: the
    /// probability that both frames of a transition select the *same* association, followed
    /// by KLT ([`TransitionChanges::links`]). A deviation (GCR's intent — "a more consistent
    /// selection across frames" — with identity from tracking instead of the latent); needs
    /// [`RewardForm::Tracked`]. Default false.
    pub consistency: bool,
    /// α_c of the tracked-consistency term. Default 0.5.
    pub alpha_consistency: f64,
    /// Add the §9 closure term (deviation, see module docs). Default false.
    pub closure: bool,
    /// γ of the closure term. Default 0.5.
    pub gamma_closure: f64,
    /// ε of the closure term. Default 0.05.
    pub closure_epsilon: f64,
    /// Frames at each end of the demo the closure term draws from. Default 5.
    pub closure_window: usize,
    /// Use only the end frame in the closure term: `−γ·‖Ec_end‖` (log errors) or
    /// `−γ·log(ε + ‖Ec_end‖)` (pixels). The start frame is still, so nothing but this term
    /// constrains its selection and the ratio form is gamed there; the end form asks that the
    /// association the tracked reward finds shrinking is also *small* where the demo ends.
    /// Default true.
    pub closure_end_only: bool,
    /// Add the credit-fit term (a deviation; needs [`RewardForm::Tracked`] or
    /// [`RewardForm::Chained`]): per transition `−α_fit · ½[H(q_t, g_t) + H(q_{t'}, g_{t'})]`,
    /// the cross-entropy from `q = softmax(c/η)`, `c` the candidates' own tracked credits
    /// `−Δ_j` (`−Δ'_j` on the second frame), to the selection `g = softmax(b)`. Why: the
    /// reward's gradient on a candidate's score is `g_j(Δ_j − Δ̄)/τ`, which vanishes for a
    /// candidate the network already rates unlikely; where the selection has settled elsewhere
    /// (Insertion's goal frames on weights seeds 2 and 3) the credit ranks the truth first and
    /// the reward does not move the selection there. The cross-entropy's gradient on a score
    /// is `½α_fit(q_j − g_j)`: large for the best-credited candidate exactly when it is
    /// unlikely. Default true since session 9, for kernels without a line role
    /// ([`ObjectiveConfig::for_kernel`]; measured in [`crate::history`]). Missing from a saved
    /// configuration it reads as false: such a file was written before the term existed.
    #[serde(default)]
    pub credit_fit: bool,
    /// Fit each candidate to its *association's* credit over the whole demo instead of its
    /// own over one transition ([`crate::association`], a deviation; [`RewardForm::Chained`]
    /// with the credit fit only). Default false; a kernel may ask for it
    /// ([`crate::skill::KernelSettings::association_fit`]), and the built-in Sorting does
    /// ([`crate::skill::SORTING_ASSOCIATION_FIT`]: its demo's top-1 became the truth on every
    /// frame up to the landing; on Insertion's p2p it cost new target poses 31 points,
    /// [`crate::history`], session 21). Missing from a saved configuration it reads as false.
    #[serde(default)]
    pub association_fit: bool,
    /// With [`ObjectiveConfig::association_fit`]: a frame whose best association earns less
    /// than this share of the demo's best association's credit gets no fit. Default 0.9.
    #[serde(default = "default_association_share")]
    pub association_share: f64,
    /// With [`ObjectiveConfig::association_fit`]: η of the fit's target `softmax(c/η)`, `c`
    /// the associations' credits. They are means over every moving transition's two sides,
    /// so the gaps between rival associations are a fraction of one transition's (Sorting's
    /// demo: the truth 0.77–0.83, its nearest rivals 0.65–0.73), and the per-candidate
    /// temperature ([`ObjectiveConfig::credit_fit_temperature`], 0.1) spread the target
    /// over them. Default 0.02 (measured in [`crate::history`], session 22). Missing from a
    /// saved configuration it reads as 0.1, the temperature such a file trained with.
    #[serde(default = "default_association_temperature")]
    pub association_temperature: f64,
    /// With [`ObjectiveConfig::association_fit`]: teach the frames it leaves unfitted (the
    /// demo's landing and goal, where the best association's tracks have ended) by that
    /// association *carried* there: the points are followed again with the mover rules
    /// ([`crate::chain::TrackRules::with_movers`]), and on such a frame the candidates whose
    /// carried identities are the best association's take its credit, the others none
    /// ([`crate::association`]). Default true since session 22 (it acts only where the
    /// association fit does: the built-in Sorting; full protocol over weights seeds 0–3, new
    /// target poses 56.7 → 66.1 %, new tables 59.8 → 58.3 %, the demo's top-1 right on
    /// 145–150 of its 150 frames; [`crate::history`]). Missing from a saved configuration it
    /// reads as false: such a file was trained without it.
    #[serde(default)]
    pub association_carry: bool,
    /// Also fit kernels with a line role (l2l, p2l) to their credits. Default false: on
    /// Insertion l2l, whose credit does not rank its truth first, the fit lowered random-target
    /// Acc from 28.3 to 8.4 % (mean of weights seeds 0, 2, 3).
    pub credit_fit_lines: bool,
    /// α_fit of the credit-fit term. Default 1.
    pub credit_fit_weight: f64,
    /// η of the credit-fit target `softmax(c/η)` (log-error units). Default 0.1: a candidate
    /// credited 0.3 less than the best gets ≈ 5 % of its weight.
    pub credit_fit_temperature: f64,
}

impl Default for ObjectiveConfig {
    fn default() -> Self {
        Self {
            reward_form: RewardForm::Chained,
            still_lost_px: 0.0,
            cover_reanchor_px: 0.5,
            still_target_px: 0.0,
            cover_reanchor_lines: false,
            error_scale: ErrorScale::Log { floor_px: 1.0, closed_px: 12.0 },
            beta: Some(1.0),
            top_p: 10,
            ec_form: EcForm::All,
            ec_temperature: 4.0,
            rsw: true,
            lambda_rsw: 0.1,
            sigma0: DEFAULT_SIGMA0,
            gcr: true,
            alpha_gcr: 0.1,
            gcr_normalise: true,
            gcr_center: false,
            consistency: false,
            alpha_consistency: 0.5,
            closure: false,
            gamma_closure: 0.5,
            closure_epsilon: 0.05,
            closure_window: 5,
            closure_end_only: true,
            credit_fit: true,
            association_fit: false,
            association_share: default_association_share(),
            association_temperature: 0.02,
            association_carry: true,
            credit_fit_lines: false,
            credit_fit_weight: 1.0,
            credit_fit_temperature: 0.1,
        }
    }
}

/// The closure tolerance of kernels whose target role is a fitted feature (pixels): a
/// detected ellipse (`keypoints+ellipses`, [`crate::skill::PointSource::fitted_nodes`]); at
/// most this, whatever [`ErrorScale::Log`]'s `closed_px` says.
///
/// Why: the 12 px default is for corners of two parts in contact, whose detections stay
/// ≈ 10 px apart. A fitted ellipse is sub-pixel and a tip on a rim touches it: at 12 px a
/// stylus point 13–16 px above the tip, which never reaches the rim, is "closed" as well as
/// the tip. Measured on Rim (QUICK, seed 1, 400 iterations, 40 keypoints onto ellipses, their
/// points following detections): demo 0 % and test 0 % on all four videos at 12 px;
/// demo 60 %, random-target 51.3 / 57.3 %, background 0 / 0 % at 4 px ([`crate::history`]).
pub const FITTED_CLOSED_PX: f64 = 4.0;

/// [`ObjectiveConfig::association_temperature`] of a saved configuration without it: the
/// per-candidate temperature it trained with.
fn default_association_temperature() -> f64 {
    0.1
}

/// [`ObjectiveConfig::association_share`]'s default (also for saved configurations without it).
fn default_association_share() -> f64 {
    0.9
}

impl ObjectiveConfig {
    /// The rules the chained tracks follow ([`crate::chain::chained_norms`]).
    pub fn track_rules(&self) -> crate::chain::TrackRules {
        crate::chain::TrackRules {
            still_lost_px: self.still_lost_px,
            cover_reanchor_px: self.cover_reanchor_px,
            still_target_px: self.still_target_px,
            free_mover_px: 0.0,
            carry_radius_px: 0.0,
            deviation_px: 0.0,
            carried_identity_px: 0.0,
        }
    }

    /// The settings a `kind` kernel whose nodes come from `source` trains with: for a fitted
    /// target ([`crate::skill::PointSource::fitted_nodes`]) the closure tolerance is at most
    /// [`FITTED_CLOSED_PX`]; a kernel with a line role gets the credit fit only with
    /// [`ObjectiveConfig::credit_fit_lines`], and re-anchors the cover check
    /// ([`ObjectiveConfig::cover_reanchor_px`]) only with
    /// [`ObjectiveConfig::cover_reanchor_lines`]; a kernel with fitted nodes fits each
    /// candidate's own credit, not its association's (on Rim, whose ellipse nodes are
    /// snapped to re-fitted ellipses and so lose their identities, the association fit left
    /// the demo's top-1 wrong on every frame: [`crate::history`], session 21).
    pub fn for_kernel(&self, kind: vgs_geometry::KernelKind, source: crate::skill::PointSource) -> Self {
        let mut out = self.for_source(source);
        if source.fitted_nodes() {
            out.association_fit = false;
        }
        let has_line = kind.spec().has_role(vgs_geometry::kernel::Primitive::Line);
        if has_line && !self.credit_fit_lines {
            out.credit_fit = false;
        }
        if has_line && !self.cover_reanchor_lines {
            out.cover_reanchor_px = 0.0;
        }
        out
    }

    /// The settings one kernel of a skill trains with: [`ObjectiveConfig::for_kernel`] for its
    /// kind and point source, and its own GCR weight and association fit where it has them
    /// ([`crate::skill::KernelSettings::gcr_weight`],
    /// [`crate::skill::KernelSettings::association_fit`]).
    pub fn for_settings(&self, kernel: &crate::skill::KernelSettings) -> Self {
        let mut out = self.for_kernel(kernel.kind, kernel.source);
        if let Some(weight) = kernel.gcr_weight {
            out.alpha_gcr = weight;
        }
        if let Some(fit) = kernel.association_fit {
            out.association_fit = fit;
        }
        out
    }

    /// The closure tolerance part of [`ObjectiveConfig::for_kernel`]: for a fitted target at
    /// most [`FITTED_CLOSED_PX`].
    pub fn for_source(&self, source: crate::skill::PointSource) -> Self {
        let mut out = self.clone();
        if source.fitted_nodes() {
            if let ErrorScale::Log { closed_px, .. } = &mut out.error_scale {
                *closed_px = closed_px.min(FITTED_CLOSED_PX);
            }
        }
        out
    }

    /// Checks ranges.
    pub fn validate(&self) -> Result<()> {
        let finite_pos = |x: f64| x.is_finite() && x > 0.0;
        let finite_nonneg = |x: f64| x.is_finite() && x >= 0.0;
        let ok = self.top_p >= 1
            && finite_pos(self.sigma0)
            && finite_nonneg(self.lambda_rsw)
            && finite_nonneg(self.alpha_gcr)
            && finite_nonneg(self.alpha_consistency)
            && finite_nonneg(self.still_lost_px)
            && finite_nonneg(self.cover_reanchor_px)
            && finite_nonneg(self.still_target_px)
            && (0.0..=1.0).contains(&self.association_share)
            && finite_nonneg(self.gamma_closure)
            && finite_pos(self.closure_epsilon)
            && self.closure_window >= 1
            && finite_pos(self.ec_temperature)
            && finite_nonneg(self.credit_fit_weight)
            && finite_pos(self.credit_fit_temperature)
            && finite_pos(self.association_temperature)
            && self.beta.is_none_or(finite_pos);
        if self.credit_fit && self.reward_form == RewardForm::Independent {
            return Err(LearnError::InvalidConfig(
                "objective: the credit fit needs tracked changes (reward form tracked or chained)".into(),
            ));
        }
        if ok {
            Ok(())
        } else {
            Err(LearnError::InvalidConfig(
                "objective: top_p ≥ 1, closure_window ≥ 1, σ0, β, ε, τ, η > 0, λ, α, γ ≥ 0 (all finite)".into(),
            ))
        }
    }
}

/// The differentiable select-out statistics of one frame.
#[derive(Debug, Clone)]
pub struct FrameStats {
    /// `‖Ec‖` (scalar tensor, pixels).
    pub ec: Tensor,
    /// RSW (scalar tensor).
    pub rsw: Tensor,
    /// `b̄ = Σ g_j z_j` (`[latent]`, normalised if asked).
    pub latent: Tensor,
    /// Scores `b` of the frame's candidates.
    pub scores: Tensor,
    /// The relevances used inside `‖Ec‖` (`softmax(b/τ)`).
    pub g_ec: Tensor,
    /// The relevances that weight the tracked and chained changes ([`reward_delta`]): `g_ec`
    /// with [`EcForm::All`]; with [`EcForm::TopP`] the paper's select-out, `softmax(b)` on
    /// the top-p candidates and 0 elsewhere, so mass outside the top-p costs nothing but RSW.
    pub g_changes: Tensor,
}

/// Photometric augmentation of a batch's frames ([`crate::augment`]): one seed per frame.
#[derive(Debug, Clone)]
pub struct FrameAugment<'a> {
    /// The front end's patch settings (for the normalisation).
    pub patch: &'a vgs_vision::PatchConfig,
    /// The transform's ranges.
    pub config: &'a crate::augment::AugmentConfig,
    /// One seed per frame of the batch.
    pub seeds: Vec<u64>,
    /// The demo's surface colours, for [`crate::augment::AugmentConfig::surface`].
    pub surface: Option<&'a crate::surface::SurfaceColours>,
    /// Per frame, the nodes [`crate::augment::AugmentConfig::rival_recolour`] may recolour
    /// (points of no candidate the credit fit favours there); `None` for a frame the fit
    /// does not teach, or when the vector is shorter than the frames.
    pub rivals: Vec<Option<Vec<bool>>>,
}

/// Runs the network on `frames` (one encoder call, one graph-network call) and returns each
/// frame's statistics. Every frame must have at least one candidate.
pub fn frame_stats(net: &KernelNet, frames: &[&KernelFrame], config: &ObjectiveConfig) -> Result<Vec<FrameStats>> {
    frame_stats_with(net, frames, config, None)
}

/// [`frame_stats`] with the patches of each frame augmented first.
pub fn frame_stats_with(
    net: &KernelNet,
    frames: &[&KernelFrame],
    config: &ObjectiveConfig,
    augment: Option<&FrameAugment<'_>>,
) -> Result<Vec<FrameStats>> {
    let device = net.device().clone();
    let k = net.kind().spec().node_count();
    if frames.iter().any(|f| f.is_empty()) {
        return Err(LearnError::InvalidConfig("frame_stats needs candidates in every frame".into()));
    }
    let mut patches = Vec::with_capacity(frames.iter().map(|f| f.patches.len()).sum());
    let mut described = Vec::with_capacity(frames.len());
    let mut offset = 0;
    for (i, frame) in frames.iter().enumerate() {
        let start = patches.len();
        patches.extend_from_slice(&frame.patches);
        if let Some(a) = augment {
            let seed = a.seeds.get(i).copied().unwrap_or(i as u64);
            let surface = a.surface.map(|colours| crate::augment::FrameSurface { points: &frame.points, colours });
            crate::augment::augment_patches(&mut patches[start..], a.patch, a.config, seed, surface);
            if let (true, Some(Some(rivals))) = (a.config.rival_recolour > 0.0, a.rivals.get(i)) {
                let size = a.patch.size;
                crate::augment::recolour_rivals(&mut patches[start..], size, rivals, a.config.rival_recolour, seed);
            }
        }
        described.push(FrameCandidates {
            indices: &frame.candidates,
            node_offset: offset,
            node_count: frame.points.len(),
        });
        offset += frame.points.len();
    }
    let embeddings = net.encode_slice(&patches, offset)?;
    let batch = CandidateBatch::new(k, &described, &device)?;
    let out = net.score(&embeddings, &batch)?;
    let mut stats = Vec::with_capacity(frames.len());
    for (frame, range) in frames.iter().zip(batch.segments()) {
        let scores = out.scores.narrow(0, range.start, range.len())?;
        let latent = out.latent.narrow(0, range.start, range.len())?;
        stats.push(select_out(frame, scores, &latent, config, &device)?);
    }
    Ok(stats)
}

fn select_out(
    frame: &KernelFrame,
    scores: Tensor,
    latent: &Tensor,
    config: &ObjectiveConfig,
    device: &Device,
) -> Result<FrameStats> {
    let g = candle_nn::ops::log_softmax(&scores, D::Minus1)?.exp()?;
    let g_ec = if config.ec_temperature == 1.0 {
        g.clone()
    } else {
        candle_nn::ops::log_softmax(&(&scores / config.ec_temperature)?, D::Minus1)?.exp()?
    };
    let values: Vec<f32> = scores.to_vec1()?;
    let values: Vec<f64> = values.into_iter().map(f64::from).collect();
    let top = vgs_geometry::select::top_p_indices(&values, config.top_p);
    let top_u32: Vec<u32> = top.iter().map(|&i| i as u32).collect();
    let norms: Vec<f32> = top.iter().map(|&i| config.error_scale.apply(frame.norms[i])).collect();
    let n = top.len();
    let g_top = g.index_select(&Tensor::from_vec(top_u32, n, device)?, 0)?;
    let ec = match config.ec_form {
        EcForm::TopP => (&g_top * Tensor::from_vec(norms, n, device)?)?.sum_all()?,
        EcForm::All => {
            let all: Vec<f32> = frame.norms.iter().map(|&e| config.error_scale.apply(e)).collect();
            (&g_ec * Tensor::from_vec(all, frame.norms.len(), device)?)?.sum_all()?
        }
    };
    let rsw = g_top.sum_all()?.affine(-1.0, 1.0)?;
    let g_changes = match config.ec_form {
        EcForm::All => g_ec.clone(),
        EcForm::TopP => {
            let mut keep = vec![0f32; values.len()];
            top.iter().for_each(|&i| keep[i] = 1.0);
            (&g * Tensor::from_vec(keep, values.len(), device)?)?
        }
    };
    let mut bar = g_ec.unsqueeze(0)?.matmul(latent)?.squeeze(0)?;
    if config.gcr_center {
        bar = (bar - latent.mean(0)?)?;
    }
    if config.gcr_normalise {
        let norm = (bar.sqr()?.sum_all()? + 1e-12)?.sqrt()?;
        bar = bar.broadcast_div(&norm)?;
    }
    Ok(FrameStats { ec, rsw, latent: bar, scores, g_ec, g_changes })
}

/// The per-candidate changes `φ(E(t')) − φ(E(t))` of one transition for
/// [`RewardForm::Tracked`]: `forward` over the first frame's candidates, `backward` over the
/// second's (0 where a candidate was not followed).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct TransitionChanges {
    /// Per candidate of the first frame.
    pub forward: Vec<f32>,
    /// Per candidate of the second frame.
    pub backward: Vec<f32>,
    /// Candidate `j` of the first frame is candidate `k` of the second
    /// ([`crate::motion::TrackedNorms::links`]), kept only where `|forward[j]|` is at least
    /// the transition's mean `|forward|` (an association that moves).
    pub links: Vec<(u32, u32)>,
    /// What the credit fit is fitted to instead of `forward` / `backward` (first frame,
    /// second frame), where set ([`ObjectiveConfig::association_fit`]): each candidate's
    /// association's credit over the whole demo; an empty side is not fitted.
    pub fit: Option<(Vec<f32>, Vec<f32>)>,
}

impl TransitionChanges {
    /// The changes from tracked norms (pixels) and the frames' own norms, on `scale`.
    pub fn new(
        first: &KernelFrame,
        second: &KernelFrame,
        tracked: &crate::motion::TrackedNorms,
        scale: ErrorScale,
    ) -> Self {
        let change = |now: f32, then: f32| {
            let d = scale.apply(now) - scale.apply(then);
            if d.is_finite() {
                d
            } else {
                0.0
            }
        };
        let forward: Vec<f32> =
            first.norms.iter().zip(&tracked.forward).map(|(&at_t, &at_next)| change(at_next, at_t)).collect();
        let backward =
            second.norms.iter().zip(&tracked.backward).map(|(&at_next, &at_t)| change(at_next, at_t)).collect();
        // Consistency counts only for associations that move: a static pair is followed
        // perfectly and would otherwise win the term for free (measured: the selection then
        // collapses onto two tray corners). "Moving" = a change at least the transition's mean.
        let mean_change = forward.iter().map(|d| d.abs()).sum::<f32>() / forward.len().max(1) as f32;
        let links = tracked
            .links
            .iter()
            .copied()
            .filter(|&(j, _)| forward.get(j as usize).is_some_and(|d| d.abs() >= mean_change && *d != 0.0))
            .collect();
        Self { forward, backward, links, fit: None }
    }
}

/// `Δ‖Ec‖`, the change the reward is a function of (scalar tensor): `‖Ec_{t'}‖ − ‖Ec_t‖`
/// without `changes` ([`RewardForm::Independent`]), the relevance-weighted tracked change with
/// them ([`RewardForm::Tracked`]).
pub fn reward_delta(s0: &FrameStats, s1: &FrameStats, changes: Option<&TransitionChanges>) -> Result<Tensor> {
    match changes {
        None => Ok((&s1.ec - &s0.ec)?),
        Some(c) => {
            let device = s0.g_changes.device();
            let forward = Tensor::from_slice(&c.forward, c.forward.len(), device)?;
            let backward = Tensor::from_slice(&c.backward, c.backward.len(), device)?;
            let ahead = (&s0.g_changes * forward)?.sum_all()?;
            let behind = (&s1.g_changes * backward)?.sum_all()?;
            Ok(((ahead + behind)? * 0.5)?)
        }
    }
}

/// `H(q, softmax(scores)) = −Σ_j q_j log softmax(scores)_j` with `q = softmax(−changes/η)`
/// (scalar tensor; [`ObjectiveConfig::credit_fit`]). `changes` are one frame's tracked
/// changes `Δ_j` (negative: the error shrinks), so the target favours the candidates that
/// close most; `q` is a constant.
pub fn credit_cross_entropy(scores: &Tensor, changes: &[f32], eta: f64) -> Result<Tensor> {
    // In f64: a tiny η must not overflow `1/η` into ∞ (and `0·∞` into NaN).
    let credit = |d: f32| -f64::from(d) / eta;
    let best = changes.iter().map(|&d| credit(d)).fold(f64::NEG_INFINITY, f64::max);
    let weights: Vec<f64> = changes.iter().map(|&d| (credit(d) - best).exp()).collect();
    let total: f64 = weights.iter().sum();
    if !(total.is_finite() && total > 0.0) {
        return Err(LearnError::BadDemo("credit fit: a frame without a finite credit".into()));
    }
    let q: Vec<f32> = weights.iter().map(|w| (w / total) as f32).collect();
    let q = Tensor::from_vec(q, changes.len(), scores.device())?;
    let log_g = candle_nn::ops::log_softmax(scores, D::Minus1)?;
    Ok((q * log_g)?.sum_all()?.neg()?)
}

/// `Σ_{(j,k) ∈ links} g_{t,j}·g_{t',k}` (scalar tensor), `g = softmax(b)` of each frame: the
/// probability that the two frames select the same, tracked association.
pub fn tracked_consistency(s0: &FrameStats, s1: &FrameStats, links: &[(u32, u32)]) -> Result<Tensor> {
    let device = s0.scores.device();
    if links.is_empty() {
        return Ok(Tensor::zeros((), candle_core::DType::F32, device)?);
    }
    let (first, second): (Vec<u32>, Vec<u32>) = links.iter().copied().unzip();
    let g0 = candle_nn::ops::softmax(&s0.scores, D::Minus1)?;
    let g1 = candle_nn::ops::softmax(&s1.scores, D::Minus1)?;
    let a = g0.index_select(&Tensor::from_vec(first, links.len(), device)?, 0)?;
    let b = g1.index_select(&Tensor::from_vec(second, links.len(), device)?, 0)?;
    Ok((a * b)?.sum_all()?)
}

/// Monitoring values of one batch.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct BatchLog {
    /// Mean true log-likelihood `ℓ(r*)` over the transitions.
    pub log_likelihood: f64,
    /// Mean reward `r` (before RSW).
    pub reward: f64,
    /// Mean RSW over the frames.
    pub rsw: f64,
    /// Mean GCR penalty `‖b̄' − b̄‖²` (before α).
    pub gcr: f64,
    /// Mean tracked consistency `Σ_{(j,k)} g_{t,j} g_{t',k}` (0 when the term is off).
    pub consistency: f64,
    /// Closure ratio `‖Ec_end‖ / ‖Ec_start‖`, or the end value with
    /// [`ObjectiveConfig::closure_end_only`] (0 when the term is off).
    pub closure_ratio: f64,
    /// Mean credit-fit cross-entropy `H(q, softmax(b))` over the frames (0 when the term is
    /// off).
    #[serde(default)]
    pub credit_fit: f64,
    /// The objective `J` that is maximised.
    pub objective: f64,
}

impl BatchLog {
    /// Adds `other`'s values to these (for averaging the logs of a batch's parts).
    pub fn add(&mut self, other: &BatchLog) {
        for (a, b) in self.values_mut().into_iter().zip(other.values()) {
            *a += b;
        }
    }

    /// Multiplies every value by `factor`.
    pub fn scale(&mut self, factor: f64) {
        for a in self.values_mut() {
            *a *= factor;
        }
    }

    fn values(&self) -> [f64; 8] {
        [
            self.log_likelihood,
            self.reward,
            self.rsw,
            self.gcr,
            self.consistency,
            self.closure_ratio,
            self.credit_fit,
            self.objective,
        ]
    }

    fn values_mut(&mut self) -> [&mut f64; 8] {
        [
            &mut self.log_likelihood,
            &mut self.reward,
            &mut self.rsw,
            &mut self.gcr,
            &mut self.consistency,
            &mut self.closure_ratio,
            &mut self.credit_fit,
            &mut self.objective,
        ]
    }
}

/// `J` for `transitions` (pairs of indices into `stats`; with `changes`, one per transition,
/// the reward is [`RewardForm::Tracked`]'s) and, when the closure term is on, the
/// `(start, end)` frames `closure` (indices into `stats`). Returns the tensor to maximise and
/// its monitoring values.
pub fn objective(
    stats: &[FrameStats],
    transitions: &[(usize, usize)],
    changes: Option<&[&TransitionChanges]>,
    closure: Option<(usize, usize)>,
    beta: f64,
    config: &ObjectiveConfig,
) -> Result<(Tensor, BatchLog)> {
    let likelihood = InMaxEnt { sigma0: config.sigma0 };
    let mut terms = Vec::with_capacity(transitions.len());
    let mut log = BatchLog::default();
    if changes.is_some_and(|c| c.len() != transitions.len()) {
        return Err(LearnError::InvalidConfig("objective: one set of changes per transition".into()));
    }
    for (i, &(a, b)) in transitions.iter().enumerate() {
        let (s0, s1) = (&stats[a], &stats[b]);
        let delta = reward_delta(s0, s1, changes.map(|c| c[i]))?;
        let reward = (delta * beta)?.tanh()?.neg()?;
        let mean_rsw = ((&s0.rsw + &s1.rsw)? * 0.5)?;
        let r_star = if config.rsw { (&reward - (&mean_rsw * config.lambda_rsw)?)? } else { reward.clone() };
        let r_value = f64::from(r_star.to_scalar::<f32>()?);
        let weight = likelihood.slope(r_value);
        let mut term = (&r_star * weight)?;
        let gcr = (&s1.latent - &s0.latent)?.sqr()?.sum_all()?;
        if config.gcr {
            term = (term - (&gcr * config.alpha_gcr)?)?;
        }
        log.log_likelihood += likelihood.log_likelihood(r_value);
        log.reward += f64::from(reward.to_scalar::<f32>()?);
        log.rsw += f64::from(mean_rsw.to_scalar::<f32>()?);
        log.gcr += f64::from(gcr.to_scalar::<f32>()?);
        if let (true, Some(c)) = (config.consistency, changes.map(|c| c[i])) {
            let same = tracked_consistency(s0, s1, &c.links)?;
            log.consistency += f64::from(same.to_scalar::<f32>()?);
            term = (term + (same * config.alpha_consistency)?)?;
        }
        if let (true, Some(c)) = (config.credit_fit, changes.map(|c| c[i])) {
            // The association fit's credits have their own temperature (their scale is a
            // mean over the demo's transitions).
            let (eta, (first, second)) = match c.fit.as_ref() {
                Some((f, b)) => (config.association_temperature, (f, b)),
                None => (config.credit_fit_temperature, (&c.forward, &c.backward)),
            };
            // The association fit leaves a side empty where it teaches nothing.
            let side = |scores: &Tensor, credit: &[f32]| -> Result<Tensor> {
                if credit.is_empty() {
                    Ok(Tensor::new(0f32, scores.device())?)
                } else {
                    credit_cross_entropy(scores, credit, eta)
                }
            };
            let fit = ((side(&s0.scores, first)? + side(&s1.scores, second)?)? * 0.5)?;
            log.credit_fit += f64::from(fit.to_scalar::<f32>()?);
            term = (term - (fit * config.credit_fit_weight)?)?;
        }
        terms.push(term);
    }
    if terms.is_empty() {
        return Err(LearnError::InvalidConfig("objective needs at least one transition".into()));
    }
    let count = terms.len() as f64;
    let mut total = (Tensor::stack(&terms, 0)?.sum_all()? / count)?;
    for v in [
        &mut log.log_likelihood,
        &mut log.reward,
        &mut log.rsw,
        &mut log.gcr,
        &mut log.consistency,
        &mut log.credit_fit,
    ] {
        *v /= count;
    }
    if let (true, Some((start, end))) = (config.closure, closure) {
        let term = if config.closure_end_only {
            let end_value = match config.error_scale {
                ErrorScale::Log { .. } => stats[end].ec.clone(),
                ErrorScale::Pixels => (&stats[end].ec + config.closure_epsilon)?.log()?,
            };
            log.closure_ratio = f64::from(end_value.to_scalar::<f32>()?);
            (end_value * (-config.gamma_closure))?
        } else {
            match config.error_scale {
                // Errors are already logs: the log closure ratio is a difference.
                ErrorScale::Log { .. } => {
                    let log_ratio = (&stats[end].ec - &stats[start].ec)?;
                    log.closure_ratio = f64::from(log_ratio.to_scalar::<f32>()?).exp();
                    (log_ratio * (-config.gamma_closure))?
                }
                ErrorScale::Pixels => {
                    let ratio = (&stats[end].ec / (&stats[start].ec + 1e-6)?)?;
                    log.closure_ratio = f64::from(ratio.to_scalar::<f32>()?);
                    ((ratio + config.closure_epsilon)?.log()? * (-config.gamma_closure))?
                }
            }
        };
        total = (total + term)?;
    }
    log.objective = f64::from(total.to_scalar::<f32>()?);
    Ok((total, log))
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use crate::adam::Adam;
    use vgs_geometry::{ErrorVec, KernelKind, Point2};
    use vgs_model::ModelConfig;

    pub(crate) fn frame(norms: [f32; 3]) -> KernelFrame {
        let patches: Vec<f32> = (0..3 * 3 * 8 * 8).map(|i| ((i * 37 % 101) as f32 / 50.0) - 1.0).collect();
        KernelFrame {
            points: vec![Point2::new(0.0, 0.0), Point2::new(10.0, 0.0), Point2::new(0.0, 10.0)],
            patches,
            masked_patches: Vec::new(),
            candidates: vec![0, 1, 0, 2, 1, 2],
            errors: norms.iter().map(|&n| ErrorVec::scalar(n as f64)).collect(),
            norms: norms.to_vec(),
            detected_nodes_from: None,
            new_surface: false,
        }
    }

    /// A tiny p2p net for unit tests (8×8 patches, width 8); also used by `crate::best`.
    pub(crate) fn small_net() -> KernelNet {
        let config = ModelConfig {
            patch_size: 8,
            conv_channels: vec![4],
            hidden: 8,
            message: 8,
            latent: 8,
            score_hidden: 8,
            ..ModelConfig::default()
        };
        KernelNet::new(KernelKind::P2p, &config, &Device::Cpu).unwrap()
    }

    /// Kernels onto fitted features close at most at FITTED_CLOSED_PX; other sources keep the
    /// setting, and a tolerance already below it stays.
    #[test]
    fn ellipse_kernels_close_tighter() {
        use crate::skill::PointSource;
        let config = ObjectiveConfig::default();
        let closed = |c: &ObjectiveConfig| match c.error_scale {
            ErrorScale::Log { closed_px, .. } => closed_px,
            ErrorScale::Pixels => f64::NAN,
        };
        assert_eq!(closed(&config), 12.0);
        assert_eq!(closed(&config.for_source(PointSource::KeypointsEllipses)), FITTED_CLOSED_PX);
        assert_eq!(config.for_source(PointSource::Keypoints), config);
        assert_eq!(config.for_source(PointSource::KeypointsSegments), config);
        assert_eq!(config.for_source(PointSource::Segments), config);
        let tight = ObjectiveConfig { error_scale: ErrorScale::Log { floor_px: 1.0, closed_px: 2.0 }, ..config };
        assert_eq!(closed(&tight.for_source(PointSource::KeypointsEllipses)), 2.0);
    }

    /// The credit fit reaches kernels without a line role only, unless asked for lines too.
    #[test]
    fn credit_fit_skips_line_kernels_by_default() {
        use crate::skill::PointSource;
        let config = ObjectiveConfig::default();
        assert!(config.credit_fit);
        let fit = |c: &ObjectiveConfig, kind: KernelKind| c.for_kernel(kind, PointSource::Keypoints).credit_fit;
        assert!(fit(&config, KernelKind::P2p) && fit(&config, KernelKind::P2c));
        assert!(!fit(&config, KernelKind::L2l) && !fit(&config, KernelKind::P2l));
        let lines = ObjectiveConfig { credit_fit_lines: true, ..config.clone() };
        assert!(fit(&lines, KernelKind::L2l) && fit(&lines, KernelKind::P2l));
        let off = ObjectiveConfig { credit_fit: false, credit_fit_lines: true, ..config };
        assert!(!fit(&off, KernelKind::P2p) && !fit(&off, KernelKind::L2l));
        // The closure tolerance still follows the source.
        let ellipses = ObjectiveConfig::default().for_kernel(KernelKind::P2c, PointSource::KeypointsEllipses);
        assert_eq!(ellipses.error_scale, ErrorScale::Log { floor_px: 1.0, closed_px: FITTED_CLOSED_PX });
        // The association fit: off by default, and off for fitted nodes when asked for.
        assert!(!ObjectiveConfig::default().for_kernel(KernelKind::P2p, PointSource::Keypoints).association_fit);
        let asked = ObjectiveConfig { association_fit: true, ..ObjectiveConfig::default() };
        assert!(asked.for_kernel(KernelKind::P2p, PointSource::Keypoints).association_fit);
        assert!(!asked.for_kernel(KernelKind::P2c, PointSource::KeypointsEllipses).association_fit);
    }

    /// A configuration saved before the association fit existed reads without it; the share
    /// is checked.
    #[test]
    fn the_association_fit_reads_as_off_from_an_older_file() {
        let mut json = serde_json::to_value(ObjectiveConfig::default()).unwrap();
        let map = json.as_object_mut().unwrap();
        map.remove("association_fit");
        map.remove("association_share");
        map.remove("association_temperature");
        map.remove("association_carry");
        let old: ObjectiveConfig = serde_json::from_value(json).unwrap();
        assert!(!old.association_fit);
        assert!(!old.association_carry);
        assert_eq!(old.association_share, 0.9);
        // A file from before session 22 trained its association fit at the per-candidate η.
        assert_eq!(old.association_temperature, 0.1);
        assert_eq!(ObjectiveConfig::default().association_temperature, 0.02);
        assert!(ObjectiveConfig::default().association_carry);
        assert!(ObjectiveConfig { association_share: 1.5, ..ObjectiveConfig::default() }.validate().is_err());
        assert!(ObjectiveConfig { association_temperature: 0.0, ..ObjectiveConfig::default() }.validate().is_err());
        assert!(ObjectiveConfig::default().validate().is_ok());
    }

    /// A kernel of a skill trains with its kind's settings and its own GCR weight and
    /// association fit, if any.
    #[test]
    fn kernel_settings_bring_their_gcr_weight() {
        let base = ObjectiveConfig::default();
        let rim = &crate::skill::Skill::builtin("rim").unwrap().kernels[0];
        let expected =
            ObjectiveConfig { alpha_gcr: crate::skill::RIM_GCR_WEIGHT, ..base.for_kernel(rim.kind, rim.source) };
        assert_eq!(base.for_settings(rim), expected);
        let sorting = &crate::skill::Skill::builtin("sorting").unwrap().kernels[0];
        let expected = ObjectiveConfig { association_fit: true, ..base.for_kernel(sorting.kind, sorting.source) };
        assert_eq!(base.for_settings(sorting), expected);
        assert_eq!(base.for_settings(sorting).alpha_gcr, 0.1);
        let insertion = &crate::skill::Skill::builtin("insertion").unwrap().kernels[0];
        assert!(!base.for_settings(insertion).association_fit);
    }

    /// The cover check re-anchors on point kernels only, unless line kernels are asked for;
    /// the rules handed to the tracks carry both chain settings.
    #[test]
    fn cover_reanchoring_skips_line_kernels_by_default() {
        use crate::skill::PointSource;
        let config = ObjectiveConfig { still_lost_px: 2.0, ..ObjectiveConfig::default() };
        let reanchor = |c: &ObjectiveConfig, kind: KernelKind| c.for_kernel(kind, PointSource::Keypoints).track_rules();
        let point = reanchor(&config, KernelKind::P2p);
        assert_eq!(
            point,
            crate::chain::TrackRules {
                still_lost_px: 2.0,
                cover_reanchor_px: 0.5,
                still_target_px: 0.0,
                free_mover_px: 0.0,
                carry_radius_px: 0.0,
                deviation_px: 0.0,
                carried_identity_px: 0.0
            }
        );
        assert_eq!(reanchor(&config, KernelKind::P2c).cover_reanchor_px, 0.5);
        assert_eq!(reanchor(&config, KernelKind::L2l).cover_reanchor_px, 0.0);
        assert_eq!(reanchor(&config, KernelKind::P2l).cover_reanchor_px, 0.0);
        let lines = ObjectiveConfig { cover_reanchor_lines: true, ..config.clone() };
        assert_eq!(reanchor(&lines, KernelKind::L2l).cover_reanchor_px, 0.5);
        let off = ObjectiveConfig { cover_reanchor_px: 0.0, cover_reanchor_lines: true, ..config };
        assert_eq!(reanchor(&off, KernelKind::P2p).cover_reanchor_px, 0.0);
        assert!(ObjectiveConfig { cover_reanchor_px: -1.0, ..ObjectiveConfig::default() }.validate().is_err());
    }

    /// Maximising J raises the relevance of the candidate whose error decreases.
    #[test]
    fn ascent_selects_the_decreasing_candidate() {
        for (scale, beta) in [(ErrorScale::Pixels, 0.05), (ErrorScale::Log { floor_px: 1.0, closed_px: 0.0 }, 1.0)] {
            let net = small_net();
            let (before, after) = (frame([100.0, 50.0, 50.0]), frame([10.0, 50.0, 50.0]));
            let config = ObjectiveConfig { error_scale: scale, top_p: 1, ..ObjectiveConfig::default() };
            let mut adam = Adam::new(net.vars(), 0.02).unwrap();
            for _ in 0..40 {
                let stats = frame_stats(&net, &[&before, &after], &config).unwrap();
                let (j, _) = objective(&stats, &[(0, 1)], None, None, beta, &config).unwrap();
                adam.step(&j.neg().unwrap().backward().unwrap(), 1.0).unwrap();
            }
            let g = crate::infer::relevance(&net, &after).unwrap();
            assert!(g[0] > 0.9, "{scale:?}: {g:?}");
        }
    }

    /// With tracked changes, the candidate whose *own* error shrinks wins even though the two
    /// frames' errors are the same (the independent form sees no change at all there).
    #[test]
    fn tracked_ascent_selects_the_candidate_that_shrinks() {
        let net = small_net();
        let (a, b) = (frame([50.0, 50.0, 50.0]), frame([50.0, 50.0, 50.0]));
        let config = ObjectiveConfig { top_p: 1, ec_temperature: 1.0, ..ObjectiveConfig::default() };
        let changes = TransitionChanges {
            forward: vec![0.0, -0.3, 0.1],
            backward: vec![0.0, -0.3, 0.1],
            links: vec![],
            fit: None,
        };
        let stats = frame_stats(&net, &[&a, &b], &config).unwrap();
        let independent: f32 = reward_delta(&stats[0], &stats[1], None).unwrap().to_scalar().unwrap();
        assert!(independent.abs() < 1e-6);
        let mut adam = Adam::new(net.vars(), 0.02).unwrap();
        for _ in 0..40 {
            let stats = frame_stats(&net, &[&a, &b], &config).unwrap();
            let (j, _) = objective(&stats, &[(0, 1)], Some(&[&changes]), None, 1.0, &config).unwrap();
            adam.step(&j.neg().unwrap().backward().unwrap(), 1.0).unwrap();
        }
        let g = crate::infer::relevance(&net, &a).unwrap();
        assert!(g[1] > 0.9, "{g:?}");
        // One set of changes per transition.
        let stats = frame_stats(&net, &[&a, &b], &config).unwrap();
        assert!(objective(&stats, &[(0, 1), (1, 0)], Some(&[&changes]), None, 1.0, &config).is_err());
    }

    /// The credit-fit cross-entropy is `−Σ q log softmax(b)` with `q = softmax(−Δ/η)`, and
    /// ascent on it alone selects the best-credited candidate.
    #[test]
    fn credit_fit_targets_the_best_credited_candidate() {
        let scores = Tensor::new(&[0.5f32, -1.0, 2.0], &Device::Cpu).unwrap();
        let changes = [0.0f32, -0.3, 0.1];
        let h: f32 = credit_cross_entropy(&scores, &changes, 0.1).unwrap().to_scalar().unwrap();
        let q: Vec<f64> = {
            let w: Vec<f64> = changes.iter().map(|&d| (-f64::from(d) / 0.1).exp()).collect();
            let t: f64 = w.iter().sum();
            w.iter().map(|x| x / t).collect()
        };
        let b = [0.5f64, -1.0, 2.0];
        let log_z = b.iter().map(|x| x.exp()).sum::<f64>().ln();
        let want: f64 = -q.iter().zip(&b).map(|(q, b)| q * (b - log_z)).sum::<f64>();
        assert!((f64::from(h) - want).abs() < 1e-5, "{h} vs {want}");
        assert!(credit_cross_entropy(&scores, &[f32::NAN; 3], 0.1).is_err());
        // Ascent with only the credit fit (reward, RSW and GCR weightless) picks candidate 1.
        let net = small_net();
        let (a, b) = (frame([50.0, 50.0, 50.0]), frame([50.0, 50.0, 50.0]));
        let config = ObjectiveConfig { rsw: false, gcr: false, credit_fit: true, ..ObjectiveConfig::default() };
        let c = TransitionChanges { forward: changes.to_vec(), backward: changes.to_vec(), links: vec![], fit: None };
        let mut adam = Adam::new(net.vars(), 0.02).unwrap();
        for _ in 0..40 {
            let stats = frame_stats(&net, &[&a, &b], &config).unwrap();
            let (j, log) = objective(&stats, &[(0, 1)], Some(&[&c]), None, 1e-6, &config).unwrap();
            assert!(log.credit_fit > 0.0);
            adam.step(&j.neg().unwrap().backward().unwrap(), 1.0).unwrap();
        }
        let g = crate::infer::relevance(&net, &a).unwrap();
        assert!(g[1] > 0.9, "{g:?}");
    }

    /// The association fit's targets take [`ObjectiveConfig::association_temperature`], a
    /// candidate's own credit [`ObjectiveConfig::credit_fit_temperature`]: the logged fit
    /// term is the cross-entropy at the matching η.
    #[test]
    fn the_association_fit_has_its_own_temperature() {
        let net = small_net();
        let (a, b) = (frame([50.0, 50.0, 50.0]), frame([50.0, 50.0, 50.0]));
        let config = ObjectiveConfig { rsw: false, gcr: false, credit_fit: true, ..ObjectiveConfig::default() };
        let credit = vec![-0.8f32, -0.7, 0.0];
        let own = TransitionChanges { forward: credit.clone(), backward: credit.clone(), links: vec![], fit: None };
        let fitted = TransitionChanges { fit: Some((credit.clone(), vec![])), ..own.clone() };
        let mut stats = frame_stats(&net, &[&a, &b], &config).unwrap();
        // Distinct scores, so that the two temperatures' targets cost differently.
        for s in &mut stats {
            s.scores = Tensor::new(&[1.0f32, -0.5, 0.3], &Device::Cpu).unwrap();
        }
        let fit_term =
            |c: &TransitionChanges| objective(&stats, &[(0, 1)], Some(&[c]), None, 1e-6, &config).unwrap().1.credit_fit;
        let h = |eta: f64| -> f64 {
            f64::from(credit_cross_entropy(&stats[0].scores, &credit, eta).unwrap().to_scalar::<f32>().unwrap())
        };
        let h1 = f64::from(credit_cross_entropy(&stats[1].scores, &credit, 0.1).unwrap().to_scalar::<f32>().unwrap());
        assert!((fit_term(&own) - 0.5 * (h(0.1) + h1)).abs() < 1e-5);
        // The second side is empty: it teaches nothing.
        assert!((fit_term(&fitted) - 0.5 * h(0.02)).abs() < 1e-5, "{} vs {}", fit_term(&fitted), h(0.02));
        assert!((h(0.02) - h(0.1)).abs() > 0.1, "the temperatures must differ in effect: {} {}", h(0.02), h(0.1));
    }

    #[test]
    fn tracked_changes_use_the_error_scale_and_zero_the_unfollowed() {
        let (a, b) = (frame([10.0, 20.0, 30.0]), frame([5.0, 20.0, 40.0]));
        let tracked = crate::motion::TrackedNorms {
            forward: vec![5.0, f32::NAN, 30.0],
            backward: vec![10.0, 20.0, f32::NAN],
            links: vec![],
        };
        let c = TransitionChanges::new(&a, &b, &tracked, ErrorScale::Pixels);
        assert_eq!(c.forward, vec![-5.0, 0.0, 0.0]);
        assert_eq!(c.backward, vec![-5.0, 0.0, 0.0]);
        let log = TransitionChanges::new(&a, &b, &tracked, ErrorScale::Log { floor_px: 10.0, closed_px: 0.0 });
        assert!((log.forward[0] - (15f32 / 20.0).ln()).abs() < 1e-6);
        // With a closure tolerance of 12 px, 10 → 5 px is no change (both closed); without, it is.
        let closed = TransitionChanges::new(&a, &b, &tracked, ErrorScale::Log { floor_px: 1.0, closed_px: 12.0 });
        let open = TransitionChanges::new(&a, &b, &tracked, ErrorScale::Log { floor_px: 1.0, closed_px: 0.0 });
        assert_eq!((closed.forward[0], closed.backward[0]), (0.0, 0.0));
        // An unfollowed candidate has no change on every scale.
        assert_eq!((closed.forward[1], closed.backward[2]), (0.0, 0.0));
        assert_eq!((open.forward[1], open.backward[2]), (0.0, 0.0));
        assert!(ErrorScale::Log { floor_px: 1.0, closed_px: 12.0 }.apply(f32::NAN).is_nan());
        assert!((open.forward[0] - (6f32 / 11.0).ln()).abs() < 1e-6);
        let scale = ErrorScale::Log { floor_px: 1.0, closed_px: 12.0 };
        assert!((scale.apply(3.0) - 13f32.ln()).abs() < 1e-6);
        assert!((scale.apply(20.0) - 21f32.ln()).abs() < 1e-6);
        // Older model files name no tolerance: it defaults to 0.
        let old: ErrorScale = serde_json::from_str(r#"{"form": "log", "floor_px": 10.0}"#).unwrap();
        assert_eq!(old, ErrorScale::Log { floor_px: 10.0, closed_px: 0.0 });
    }

    #[test]
    fn switches_change_the_objective() {
        let net = small_net();
        let (a, b) = (frame([100.0, 50.0, 20.0]), frame([10.0, 60.0, 50.0]));
        let base = ObjectiveConfig { top_p: 1, error_scale: ErrorScale::Pixels, ..ObjectiveConfig::default() };
        let stats = frame_stats(&net, &[&a, &b], &base).unwrap();
        let value = |config: &ObjectiveConfig, closure: Option<(usize, usize)>| {
            let stats = frame_stats(&net, &[&a, &b], config).unwrap();
            objective(&stats, &[(0, 1)], None, closure, 0.1, config).unwrap().1
        };
        let on = value(&base, None);
        let no_rsw = value(&ObjectiveConfig { rsw: false, ..base.clone() }, None);
        let no_gcr = value(&ObjectiveConfig { gcr: false, ..base.clone() }, None);
        let closure = value(&ObjectiveConfig { closure: true, ..base.clone() }, Some((0, 1)));
        // RSW lowers r*, so ℓ(r*) is higher without it; GCR only subtracts.
        assert!(no_rsw.log_likelihood > on.log_likelihood);
        assert!(no_gcr.objective >= on.objective);
        assert!(closure.closure_ratio > 0.0 && closure.objective != on.objective);
        // ‖Ec‖ over all candidates of a near-uniform selection is near the mean error.
        let ec: f32 = stats[0].ec.to_scalar().unwrap();
        assert!((ec - 170.0 / 3.0).abs() < 15.0, "{ec}");
        assert!(objective(&stats, &[], None, None, 0.1, &base).is_err());
        assert!(ObjectiveConfig { sigma0: 0.0, ..base }.validate().is_err());
    }

    /// The consistency term is `α_c · Σ g_{t,j} g_{t',k}` over the links, and adds exactly
    /// that to `J`; without links it is 0.
    #[test]
    fn tracked_consistency_is_the_linked_joint_relevance() {
        let net = small_net();
        let (a, b) = (frame([50.0, 40.0, 30.0]), frame([45.0, 40.0, 35.0]));
        let base = ObjectiveConfig { top_p: 1, ..ObjectiveConfig::default() };
        let stats = frame_stats(&net, &[&a, &b], &base).unwrap();
        let g0 = crate::infer::relevance(&net, &a).unwrap();
        let g1 = crate::infer::relevance(&net, &b).unwrap();
        let links = vec![(0, 0), (2, 1)];
        let same: f32 = tracked_consistency(&stats[0], &stats[1], &links).unwrap().to_scalar().unwrap();
        let expect = g0[0] * g1[0] + g0[2] * g1[1];
        assert!((f64::from(same) - expect).abs() < 1e-5, "{same} vs {expect}");
        let none: f32 = tracked_consistency(&stats[0], &stats[1], &[]).unwrap().to_scalar().unwrap();
        assert_eq!(none, 0.0);
        let changes = TransitionChanges { forward: vec![0.0; 3], backward: vec![0.0; 3], links, fit: None };
        let value =
            |config: &ObjectiveConfig| objective(&stats, &[(0, 1)], Some(&[&changes]), None, 10.0, config).unwrap().1;
        let off = value(&base);
        let on = value(&ObjectiveConfig { consistency: true, alpha_consistency: 2.0, ..base.clone() });
        assert!((on.consistency - expect).abs() < 1e-5);
        assert!((on.objective - off.objective - 2.0 * expect).abs() < 1e-4, "{} {}", on.objective, off.objective);
    }

    /// With the top-p form the tracked change weighs only the top-p candidates, by `softmax(b)`
    /// (a change outside them costs nothing); with the default form every candidate's.
    #[test]
    fn top_p_form_weighs_only_the_top_candidates_changes() {
        let net = small_net();
        let (a, b) = (frame([50.0, 40.0, 30.0]), frame([45.0, 40.0, 35.0]));
        let g0 = crate::infer::relevance(&net, &a).unwrap();
        let g1 = crate::infer::relevance(&net, &b).unwrap();
        let top = |g: &[f64]| vgs_geometry::select::top_p_indices(g, 1)[0];
        let changes = TransitionChanges {
            forward: vec![-0.2, 0.3, -0.5],
            backward: vec![0.1, -0.4, 0.6],
            links: vec![],
            fit: None,
        };
        let delta = |config: &ObjectiveConfig| {
            let stats = frame_stats(&net, &[&a, &b], config).unwrap();
            f64::from(reward_delta(&stats[0], &stats[1], Some(&changes)).unwrap().to_scalar::<f32>().unwrap())
        };
        let top_p = ObjectiveConfig { top_p: 1, ec_form: EcForm::TopP, ..ObjectiveConfig::default() };
        let (t0, t1) = (top(&g0), top(&g1));
        let expect = 0.5 * (g0[t0] * f64::from(changes.forward[t0]) + g1[t1] * f64::from(changes.backward[t1]));
        assert!((delta(&top_p) - expect).abs() < 1e-5, "{} vs {expect}", delta(&top_p));
        // All candidates, at τ = 1: the full relevance-weighted sum.
        let all = ObjectiveConfig { top_p: 1, ec_temperature: 1.0, ..ObjectiveConfig::default() };
        let sum = |g: &[f64], d: &[f32]| g.iter().zip(d).map(|(g, &d)| g * f64::from(d)).sum::<f64>();
        let expect_all = 0.5 * (sum(&g0, &changes.forward) + sum(&g1, &changes.backward));
        assert!((delta(&all) - expect_all).abs() < 1e-5, "{} vs {expect_all}", delta(&all));
        assert!((expect - expect_all).abs() > 1e-3, "the two forms must differ here");
    }
}
