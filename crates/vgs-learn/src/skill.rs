//! Skills: a named list of kernels with their settings (ALGORITHM.md §2.4). Each kernel of a
//! skill is trained on the same demo, independently.
//!
//! Built in ([`Skill::builtin`]): `sorting`, `folding`, `screw` (p2p), `insertion`
//! (p2p as an ensemble of [`INSERTION_P2P_MEMBERS`] networks and as many masked ones, gated;
//! and l2l, one network and [`INSERTION_L2L_MASKED_MEMBERS`] masked), `edge` (p2l), `rim` (p2c, one network and [`RIM_MASKED_MEMBERS`] masked, gated; GCR weight [`RIM_GCR_WEIGHT`]); `sorting` fits associations ([`SORTING_ASSOCIATION_FIT`]; one network and [`SORTING_MASKED_MEMBERS`] masked, gated; [`SORTING_PATCH_SIZE`]-pixel patches; context erasing [`SORTING_CONTEXT_ERASE`]).
//! A skill file is TOML:
//!
//! ```toml
//! name = "insertion"
//! colour = false          # detect keypoints on colour too (luma + opponent channels); default false
//! patch_size = 48         # patch side in pixels instead of the front end's (default: the front end's, 32)
//!
//! [[kernel]]
//! kind = "p2p"            # p2p | p2l | l2l | p2c (required)
//! name = "tip"            # optional, default: the kind; unique in the skill
//! source = "keypoints"    # keypoints | segments (l2l only) | keypoints+segments (p2l only)
//!                         # | keypoints+ellipses (p2c only); default: segments for l2l
//! max_points = 60         # keypoints (or segments) used, strongest first
//! max_segments = 30       # segments used by keypoints+segments, longest first
//! max_ellipses = 8        # ellipses used by keypoints+ellipses, best covered first
//! max_candidates = 120000 # cap on candidates per frame (vgs-geometry's cap rule)
//! min_point_separation_px = 5.0
//! min_line_length_px = 8.0
//!
//! [[kernel]]
//! kind = "l2l"
//! max_points = 30
//! oriented_segment_patches = false # segment endpoints' patches turned to their segment
//! plain_patches = true              # skip the patch standardisation (the default for l2l, p2l)
//! members = 1                       # networks trained, their scores averaged (an ensemble; default 1)
//! masked_members = 0                # more networks, on surface-masked patches, gated against them (default 0)
//! gcr_weight = 30.0                 # this kernel's α_gcr instead of the objective's (default: the objective's)
//! association_fit = true            # fit each association's whole-demo credit (default: the objective's)
//! context_erase = 0.5               # share of training patches losing a rectangle of their surroundings (default: the trainer's, 0)
//! rival_recolour = 0.5              # share of rival points' training patches given a random hue (default: the trainer's, 0)
//! ```
//! Omitted fields take the kind's defaults ([`KernelSettings::for_kind`]); unknown fields are
//! errors.

use std::path::Path;

use serde::{Deserialize, Serialize};
use vgs_geometry::{CandidateConfig, KernelKind};

use crate::error::{LearnError, Result};

/// Where a kernel's nodes come from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum PointSource {
    /// Detected keypoints (strongest first).
    Keypoints,
    /// Endpoints of detected line segments (l2l only: a candidate is a pair of segments).
    Segments,
    /// Keypoints for the point role, detected segments for the line role (p2l only: a
    /// candidate is a keypoint onto a segment's line, `vgs_geometry`'s
    /// `enumerate_point_line_candidates`).
    #[serde(rename = "keypoints+segments")]
    KeypointsSegments,
    /// Keypoints for the point role, five points on a detected ellipse for the conic role
    /// (p2c only: a candidate is a keypoint onto an ellipse, `vgs_vision::EllipseDetector`).
    #[serde(rename = "keypoints+ellipses")]
    KeypointsEllipses,
}

impl PointSource {
    /// Whether the kernel's target role comes from a fitted feature after its keypoints: its
    /// nodes are snapped to detections in the chained reward ([`crate::chain`]) and close at
    /// most at `objective::FITTED_CLOSED_PX`. Ellipses only: for p2l onto segments
    /// (`keypoints+segments`) the same two rules measured no gain on Edge (demo 0 %, QUICK,
    /// seed 1), and a segment's endpoints shift along its line from frame to frame.
    pub fn fitted_nodes(self) -> bool {
        self == PointSource::KeypointsEllipses
    }
}

fn default_max_ellipses() -> usize {
    8
}

fn default_max_segments() -> usize {
    30
}

/// The most ensemble members a kernel may have ([`KernelSettings::members`]; the model
/// file's cap).
pub const MAX_MEMBERS: usize = vgs_model::MAX_MEMBERS;

/// Ensemble members of the built-in Insertion skill's p2p kernel (since session 11; the
/// other built-in kernels have one). Over two ensembles of four (weights seeds 0–3 and
/// 4–7) trained on the protocol's demo its random-target Acc is 91.6 and 97.9 %, against
/// 78.8 and 90.5 % for their members alone; on two other demos 31.2 and 62.9 % (members
/// 36 and 75 %; [`crate::history`], session 11). Its cost: four times the p2p training time, and
/// four networks per frame at inference.
pub const INSERTION_P2P_MEMBERS: usize = 4;

/// Masked members of the built-in Insertion skill's p2p kernel
/// ([`KernelSettings::masked_members`], since session 14): the same four seeds trained again
/// on surface-masked patches, gated against the plain four. Measured on the protocol's
/// videos ([`crate::history`], sessions 13–14): changed background 2.5 → 51.5 %, random target
/// 91.6 % either way; on the held-out scenes of seeds 31–32 63.8 % against 65.8 %. Its cost:
/// the p2p training time doubles, and eight networks score each frame.
pub const INSERTION_P2P_MASKED_MEMBERS: usize = 4;

/// Masked members of the built-in Insertion skill's l2l kernel (since session 14; one plain
/// network, one masked, gated). Measured through the trainer and inference ([`crate::history`],
/// session 14): changed background 17.9 → 23.7 %, random target 19.3 → 23.1 %; held-out
/// scenes of seeds 31–32 random target 4.3 → 18.4 %, background 0 → 15.7 %, camera 0 %
/// either way.
pub const INSERTION_L2L_MASKED_MEMBERS: usize = 1;

/// Masked members of the built-in Rim skill's p2c kernel (since session 14; one plain
/// network, one masked, gated). Measured on the protocol's videos ([`crate::history`], session 14):
/// changed background 1.5 → 28.4 %, random target 55.6 → 51.3 %; on the held-out scenes of
/// seeds 31–32 background 0 → 27.3 %, random target 43.0 → 44.3 %, camera 56.3 % either way.
/// Its cost: twice the training time, two networks per frame.
pub const RIM_MASKED_MEMBERS: usize = 1;

/// GCR's weight for the built-in Rim kernel (since session 20; [`KernelSettings::gcr_weight`]).
/// At the objective's α_gcr = 0.1 the term moves `J` by ≈ 10⁻³ and switching it off does not
/// lower conAcc. At 30, over weights seeds 0–2 on the full protocol, Rim's mean conAcc is
/// 0.755 / 0.765 on new tables / new target poses, against 0.691 / 0.670 at 0.1 and
/// 0.724 / 0.701 with GCR off, and Acc stays within a point (35.5 / 56.2 % against
/// 36.3 / 55.2 %). The same weight costs Insertion's p2p 8 points on new tables, so it is
/// Rim's alone ([`crate::history`], session 20).
pub const RIM_GCR_WEIGHT: f64 = 30.0;

/// Whether the built-in Sorting kernel fits each association's whole-demo credit
/// ([`KernelSettings::association_fit`], since session 21; [`crate::association`]). Over
/// weights seeds 0–3 (`QUICK`: background 11, 12 / random-target 21, 22) Sorting's Acc rose
/// from 0.7–2 % to 31.3 / 69.3 % (seed 0) and 0 / 24.3 % (seed 1) with this build, its demo's
/// top-1 the truth on every frame up to the landing (since session 22 at its own temperature,
/// [`crate::objective::ObjectiveConfig::association_temperature`], and carried onto the
/// landing and goal frames, [`crate::objective::ObjectiveConfig::association_carry`]: full
/// protocol, weights seeds 0–3, 58.3 / 66.1 %). On Insertion's p2p the same fit cost new
/// target poses 31 points (91.6 → 60.1 %, new tables 91.5 % either way), and on Rim it left
/// the demo wrong on every frame, so it is Sorting's alone ([`crate::history`], session 21).
pub const SORTING_ASSOCIATION_FIT: bool = true;

/// The patch side of the built-in Sorting skill ([`Skill::patch_size`], since session 22;
/// the front end's default is 32). With 48-pixel patches the block's labelled corner is seen
/// with more of the block's print around it. Full protocol (new tables / new target poses,
/// [`crate::history`], session 22): over weights seeds 0–3 62.6 / 69.9 % against 58.3 / 66.1 %
/// with 32-pixel patches (conAcc 0.808 / 0.729 against 0.781 / 0.871); `vgs learn` on the
/// Sorting demo 93.8 s (69.3 s), inference 12.9 ms a frame at N = 60 (10.7 ms).
pub const SORTING_PATCH_SIZE: usize = 48;

/// The context erasing of the built-in Sorting kernel ([`KernelSettings::context_erase`],
/// since session 23): half its training patches lose a rectangle of their surroundings, so
/// the scorer learns a part by what lies at its point, not by the hand, table or mask around
/// it. See [`crate::augment`] ("Context erasing") for the measurement.
pub const SORTING_CONTEXT_ERASE: f32 = 0.5;

/// The rival recolouring of the built-in Sorting kernel ([`KernelSettings::rival_recolour`],
/// since session 23): half the training patches of the points the association fit does not
/// favour on their frame get a random hue, so the scorer meets the rivals (the sleeve's
/// cuff, the hand, the tray's corners) in colours the demo never showed, while the block's
/// corner and the slot's keep theirs. See [`crate::augment`] ("Rival recolouring").
pub const SORTING_RIVAL_RECOLOUR: f32 = 0.5;

/// The smallest and largest [`Skill::patch_size`] (the patch encoder halves its input three
/// times; past 128 pixels a patch is a fifth of the frame).
pub const MIN_PATCH_SIZE: usize = 8;
/// See [`MIN_PATCH_SIZE`].
pub const MAX_PATCH_SIZE: usize = 128;

/// Masked members of the built-in Sorting kernel ([`KernelSettings::masked_members`], since
/// session 21: one plain network and one masked, gated, with the surface check handing a new
/// table to the masked one). With the association fit, on `QUICK` (background 11, 12 /
/// random-target 21, 22) it raised new tables from 31.3 to 57.0 % (weights seed 0) and from
/// 0 to 80.0 % (seed 1), new target poses 69.3 → 70.0 % and 24.3 → 43.0 %; on the full
/// protocol (seed 0) 39.6 % on new tables against 14.0 %, 59.6 % on new target poses
/// against 47.2 %. `vgs learn` on the Sorting demo takes 72 s with it (35 s without; the
/// budget is 120 s) since the trainer runs a batch's transitions on two threads.
pub const SORTING_MASKED_MEMBERS: usize = 1;

/// One kernel of a skill and its front-end settings.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct KernelSettings {
    /// Unique name in the skill (prefixes tensor names in model files).
    pub name: String,
    /// Kernel kind.
    #[serde(with = "kind_name")]
    pub kind: KernelKind,
    /// Where nodes come from.
    pub source: PointSource,
    /// Keypoints (or segments) used, strongest first.
    pub max_points: usize,
    /// Segments used by [`PointSource::KeypointsSegments`], longest first. Default 30.
    #[serde(default = "default_max_segments")]
    pub max_segments: usize,
    /// Ellipses used by [`PointSource::KeypointsEllipses`], best covered first. Default 8.
    #[serde(default = "default_max_ellipses")]
    pub max_ellipses: usize,
    /// Cap on the unfiltered candidate count per frame.
    pub max_candidates: u64,
    /// Points closer than this to a stronger one are dropped, pixels.
    pub min_point_separation_px: f64,
    /// Lines shorter than this are skipped, pixels.
    pub min_line_length_px: f64,
    /// Turn each segment endpoint's patch so that its segment runs along the patch's +x axis,
    /// towards the other endpoint (an orientation like SIFT's, taken from the segment): a
    /// part turned on the table then gives the same patches. Default off (measured worse on
    /// Insertion l2l, [`crate::history`]). The turned patches are what surface randomisation
    /// ([`crate::surface`]) then sees, as if axis-aligned: do not combine the two.
    #[serde(default)]
    pub oriented_segment_patches: bool,
    /// This kernel's patches skip the front end's per-channel standardisation
    /// ([`vgs_vision::PatchConfig::standardise`], on by default since session 9). Default:
    /// on for kinds with a line role (l2l, p2l), off otherwise. Why: on Insertion l2l the
    /// standardised patches lowered the background videos from 20.5 to 1.5 % (mean of weights
    /// seeds 0, 2, 3) while new target poses stayed level (28.3 → 28.0 %); p2p and p2c gain
    /// with them ([`crate::history`]). A model file without the field reads false.
    #[serde(default)]
    pub plain_patches: bool,
    /// Networks trained for this kernel, an ensemble (since session 11): member `r` is the
    /// network a run with `seed + r` (weights and mini-batches) would train alone, and
    /// inference takes the softmax of the members' mean scores `b` ([`crate::infer`](mod@crate::infer)). Training and inference time grow with
    /// the count. Default 1 (and what a model file without the field reads); at most
    /// [`MAX_MEMBERS`].
    #[serde(default = "vgs_model::default_members")]
    pub members: usize,
    /// More networks for this kernel, trained on **surface-masked** patches (since session
    /// 14; [`crate::mask`]: the video's dominant colours set to grey, whatever
    /// [`crate::FrontEndConfig::surface_mask`]'s `enabled` says, at its `distance`). Masked
    /// member `j` is what plain member `j` is, trained on the masked patches (the same seeds,
    /// weights and mini-batches); in the model file the masked members follow the plain ones.
    /// Inference combines each half by the softmax of its mean scores and **gates**: the
    /// answer is the half whose top relevance is the larger ([`crate::infer`](mod@crate::infer)).
    /// Why: plain patches carry the demo's table into the selection (a new table fails), masked
    /// ones lose the scene where the masked colours are the parts' own; each half is the more
    /// confident where it is right more often than not (measured, [`crate::history`]). Default 0 (no
    /// gate, what a model file without the field reads); `members + masked_members` is at most
    /// [`MAX_MEMBERS`].
    #[serde(default)]
    pub masked_members: usize,
    /// This kernel's GCR weight α_gcr, in place of the objective's
    /// ([`crate::objective::ObjectiveConfig::alpha_gcr`]); `None` (the default, what a file
    /// without the field reads): the objective's. GCR itself stays switched by
    /// [`crate::objective::ObjectiveConfig::gcr`]. The built-in Rim sets [`RIM_GCR_WEIGHT`].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub gcr_weight: Option<f64>,
    /// Whether this kernel's credit fit is fitted to each association's whole-demo credit
    /// ([`crate::objective::ObjectiveConfig::association_fit`]), in place of the objective's
    /// setting; `None` (the default, what a file without the field reads): the objective's.
    /// The built-in Sorting sets it ([`SORTING_ASSOCIATION_FIT`]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub association_fit: Option<bool>,
    /// The probability that a training patch of this kernel loses a rectangle of its
    /// surroundings ([`crate::augment::AugmentConfig::context_erase`]), in place of the
    /// trainer's; `None` (the default, what a file without the field reads): the trainer's
    /// (0, off). The built-in Sorting sets [`SORTING_CONTEXT_ERASE`].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub context_erase: Option<f32>,
    /// The probability that a rival node's training patch of this kernel gets a random hue
    /// ([`crate::augment::AugmentConfig::rival_recolour`]; it acts only with the association
    /// fit), in place of the trainer's; `None` (the default, what a file without the field
    /// reads): the trainer's (0, off). The built-in Sorting sets [`SORTING_RIVAL_RECOLOUR`].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rival_recolour: Option<f32>,
}

impl KernelSettings {
    /// Defaults per kind (§3.3's caps): p2p 60 keypoints (1,770 pairs), p2l 20 keypoints
    /// (3,420), l2l 30 segments (435 pairs), p2c 40 keypoints onto up to 8 detected ellipses
    /// (≤ 320; since session 6, was 10 keypoints, 1,260 quintuple candidates, which held the
    /// rim on no frame: vgs-eval's `rim_ellipses_give_the_learner_a_correct_candidate`).
    pub fn for_kind(kind: KernelKind) -> Self {
        let (source, max_points) = match kind {
            KernelKind::P2p => (PointSource::Keypoints, 60),
            KernelKind::P2l => (PointSource::Keypoints, 20),
            KernelKind::L2l => (PointSource::Segments, 30),
            // p2c from ellipses since session 6: five of 10 keypoints held the rim on no frame.
            KernelKind::P2c => (PointSource::KeypointsEllipses, 40),
        };
        let geometry = CandidateConfig::default();
        Self {
            name: kind.name().to_string(),
            kind,
            source,
            max_points,
            max_segments: default_max_segments(),
            max_ellipses: default_max_ellipses(),
            max_candidates: geometry.max_candidates,
            min_point_separation_px: geometry.min_point_separation_px,
            min_line_length_px: geometry.min_line_length_px,
            oriented_segment_patches: false,
            plain_patches: kind.spec().has_role(vgs_geometry::kernel::Primitive::Line),
            members: 1,
            masked_members: 0,
            gcr_weight: None,
            association_fit: None,
            context_erase: None,
            rival_recolour: None,
        }
    }

    /// Networks in all: the plain members, then the masked ones.
    pub fn networks(&self) -> usize {
        self.members + self.masked_members
    }

    /// Whether network `r` (of [`KernelSettings::networks`]) reads the masked patches.
    pub fn is_masked_member(&self, r: usize) -> bool {
        r >= self.members
    }

    /// The seed offset of network `r`: `r` for a plain member, `r − members` for a masked
    /// one (masked member `j` is plain member `j` on other patches).
    pub fn seed_offset(&self, r: usize) -> usize {
        if self.is_masked_member(r) {
            r - self.members
        } else {
            r
        }
    }

    /// The candidate-enumeration settings.
    pub fn candidate_config(&self) -> CandidateConfig {
        CandidateConfig {
            max_candidates: self.max_candidates,
            min_point_separation_px: self.min_point_separation_px,
            min_line_length_px: self.min_line_length_px,
            ..CandidateConfig::default()
        }
    }

    /// Checks ranges and that segments are only used by l2l.
    pub fn validate(&self) -> Result<()> {
        let bad = |m: String| Err(LearnError::InvalidConfig(format!("kernel {}: {m}", self.name)));
        if self.max_points == 0 || self.max_points > 10_000 {
            return bad("max_points must be in 1..=10000".into());
        }
        if self.source == PointSource::Segments && self.kind != KernelKind::L2l {
            return bad(format!("source = segments needs kind l2l, not {}", self.kind));
        }
        if self.source == PointSource::KeypointsSegments && self.kind != KernelKind::P2l {
            return bad(format!("source = keypoints+segments needs kind p2l, not {}", self.kind));
        }
        if self.source == PointSource::KeypointsEllipses && self.kind != KernelKind::P2c {
            return bad(format!("source = keypoints+ellipses needs kind p2c, not {}", self.kind));
        }
        if self.max_segments == 0 || self.max_segments > 10_000 {
            return bad("max_segments must be in 1..=10000".into());
        }
        if self.max_ellipses == 0 || self.max_ellipses > 1_000 {
            return bad("max_ellipses must be in 1..=1000".into());
        }
        if self.name.is_empty() || self.name.contains(['.', '/']) {
            return bad("name must be non-empty without '.' or '/'".into());
        }
        if self.members == 0 || self.networks() > MAX_MEMBERS {
            return bad(format!("members must be ≥ 1 and members + masked_members at most {MAX_MEMBERS}"));
        }
        if self.gcr_weight.is_some_and(|a| !a.is_finite() || a < 0.0) {
            return bad("gcr_weight must be finite and ≥ 0".into());
        }
        for (field, share) in [("context_erase", self.context_erase), ("rival_recolour", self.rival_recolour)] {
            if share.is_some_and(|p| !(0.0..=1.0).contains(&p)) {
                return bad(format!("{field} must be in 0..=1"));
            }
        }
        self.candidate_config().validate()?;
        Ok(())
    }
}

/// A named list of kernels.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Skill {
    /// Skill name.
    pub name: String,
    /// The kernels, in output order.
    pub kernels: Vec<KernelSettings>,
    /// The skill is learned with keypoints detected on colour
    /// ([`vgs_vision::DetectorConfig::colour`]: the luma and the two opponent-colour channels);
    /// `vgs learn` sets it in the front end it stores in the model, so inference detects the
    /// same way. Default false (`vgs learn --colour` turns it on for any skill); a model reads
    /// it back from its front end.
    #[serde(default)]
    pub colour: bool,
    /// The side of the patches it is learned on ([`vgs_vision::PatchConfig::size`]), in place
    /// of the front end's; `vgs learn` sets it in the front end it stores in the model, so
    /// inference cuts the same patches. `None` (the default): the front end's. The built-in
    /// Sorting takes [`SORTING_PATCH_SIZE`].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub patch_size: Option<usize>,
}

/// The built-in skill names.
pub const BUILTIN_SKILLS: [&str; 6] = ["sorting", "insertion", "folding", "screw", "edge", "rim"];

impl Skill {
    /// A skill of one kernel with the kind's defaults.
    pub fn single(name: &str, kind: KernelKind) -> Self {
        Self { name: name.into(), kernels: vec![KernelSettings::for_kind(kind)], colour: false, patch_size: None }
    }

    /// One of [`BUILTIN_SKILLS`]; `None` for another name.
    pub fn builtin(name: &str) -> Option<Self> {
        Some(match name {
            "sorting" => Self {
                name: name.into(),
                kernels: vec![KernelSettings {
                    association_fit: Some(SORTING_ASSOCIATION_FIT),
                    masked_members: SORTING_MASKED_MEMBERS,
                    context_erase: Some(SORTING_CONTEXT_ERASE),
                    rival_recolour: Some(SORTING_RIVAL_RECOLOUR),
                    ..KernelSettings::for_kind(KernelKind::P2p)
                }],
                colour: false,
                patch_size: Some(SORTING_PATCH_SIZE),
            },
            "folding" | "screw" => Self::single(name, KernelKind::P2p),
            "insertion" => Self {
                name: name.into(),
                kernels: vec![
                    KernelSettings {
                        members: INSERTION_P2P_MEMBERS,
                        masked_members: INSERTION_P2P_MASKED_MEMBERS,
                        ..KernelSettings::for_kind(KernelKind::P2p)
                    },
                    KernelSettings {
                        masked_members: INSERTION_L2L_MASKED_MEMBERS,
                        ..KernelSettings::for_kind(KernelKind::L2l)
                    },
                ],
                colour: false,
                patch_size: None,
            },
            "edge" => Self::single(name, KernelKind::P2l),
            "rim" => Self {
                name: name.into(),
                kernels: vec![KernelSettings {
                    masked_members: RIM_MASKED_MEMBERS,
                    gcr_weight: Some(RIM_GCR_WEIGHT),
                    ..KernelSettings::for_kind(KernelKind::P2c)
                }],
                colour: false,
                patch_size: None,
            },
            _ => return None,
        })
    }

    /// Parses a TOML skill (format in the module docs); `path` only names the source in errors.
    pub fn from_toml(text: &str, path: &Path) -> Result<Self> {
        let bad = |message: String| LearnError::Skill { path: path.to_path_buf(), message };
        let file: SkillFile = toml::from_str(text).map_err(|e| bad(e.to_string()))?;
        if file.kernel.is_empty() {
            return Err(bad("a skill needs at least one [[kernel]]".into()));
        }
        let kernels = file
            .kernel
            .into_iter()
            .map(|k| {
                let kind: KernelKind = k.kind.parse().map_err(|e| bad(format!("{e}")))?;
                let d = KernelSettings::for_kind(kind);
                let source = match k.source.as_deref() {
                    None => d.source,
                    Some("keypoints") => PointSource::Keypoints,
                    Some("segments") => PointSource::Segments,
                    Some("keypoints+segments") => PointSource::KeypointsSegments,
                    Some("keypoints+ellipses") => PointSource::KeypointsEllipses,
                    Some(other) => {
                        return Err(bad(format!(
                            "unknown source {other:?} (keypoints, segments, keypoints+segments, keypoints+ellipses)"
                        )))
                    }
                };
                Ok(KernelSettings {
                    name: k.name.unwrap_or(d.name),
                    kind,
                    source,
                    max_points: k.max_points.unwrap_or(d.max_points),
                    max_segments: k.max_segments.unwrap_or(d.max_segments),
                    max_ellipses: k.max_ellipses.unwrap_or(d.max_ellipses),
                    max_candidates: k.max_candidates.unwrap_or(d.max_candidates),
                    min_point_separation_px: k.min_point_separation_px.unwrap_or(d.min_point_separation_px),
                    min_line_length_px: k.min_line_length_px.unwrap_or(d.min_line_length_px),
                    oriented_segment_patches: k.oriented_segment_patches.unwrap_or(d.oriented_segment_patches),
                    plain_patches: k.plain_patches.unwrap_or(d.plain_patches),
                    members: k.members.unwrap_or(d.members),
                    masked_members: k.masked_members.unwrap_or(d.masked_members),
                    gcr_weight: k.gcr_weight.or(d.gcr_weight),
                    association_fit: k.association_fit.or(d.association_fit),
                    context_erase: k.context_erase.or(d.context_erase),
                    rival_recolour: k.rival_recolour.or(d.rival_recolour),
                })
            })
            .collect::<Result<Vec<_>>>()?;
        let skill =
            Self { name: file.name, kernels, colour: file.colour.unwrap_or(false), patch_size: file.patch_size };
        skill.validate().map_err(|e| bad(e.to_string()))?;
        Ok(skill)
    }

    /// Reads a TOML skill file.
    pub fn from_file(path: impl AsRef<Path>) -> Result<Self> {
        let path = path.as_ref();
        let text =
            std::fs::read_to_string(path).map_err(|source| LearnError::Io { path: path.to_path_buf(), source })?;
        Self::from_toml(&text, path)
    }

    /// A built-in name or a TOML file path.
    pub fn resolve(name_or_path: &str) -> Result<Self> {
        match Self::builtin(name_or_path) {
            Some(skill) => Ok(skill),
            None => Self::from_file(name_or_path),
        }
    }

    /// The training units: `(kernel, network)` for every network of every kernel (plain
    /// members, then masked ones), kernel then network order (what [`crate::train()`] trains
    /// one after the other).
    pub fn units(&self) -> Vec<(usize, usize)> {
        self.kernels
            .iter()
            .enumerate()
            .flat_map(|(k, settings)| (0..settings.networks()).map(move |r| (k, r)))
            .collect()
    }

    /// Whether any kernel has masked members (the front end then masks their patches too).
    pub fn has_masked_members(&self) -> bool {
        self.kernels.iter().any(|k| k.masked_members > 0)
    }

    /// Checks every kernel and that names are unique.
    pub fn validate(&self) -> Result<()> {
        if self.kernels.is_empty() {
            return Err(LearnError::InvalidConfig(format!("skill {} has no kernel", self.name)));
        }
        if let Some(size) = self.patch_size.filter(|s| !(MIN_PATCH_SIZE..=MAX_PATCH_SIZE).contains(s)) {
            return Err(LearnError::InvalidConfig(format!(
                "skill {}: patch_size must be in {MIN_PATCH_SIZE}..={MAX_PATCH_SIZE}, got {size}",
                self.name
            )));
        }
        for (i, k) in self.kernels.iter().enumerate() {
            k.validate()?;
            if self.kernels[..i].iter().any(|o| o.name == k.name) {
                return Err(LearnError::InvalidConfig(format!("kernel name {:?} used twice", k.name)));
            }
        }
        Ok(())
    }
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct SkillFile {
    name: String,
    colour: Option<bool>,
    patch_size: Option<usize>,
    #[serde(default)]
    kernel: Vec<KernelFile>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct KernelFile {
    kind: String,
    name: Option<String>,
    source: Option<String>,
    max_points: Option<usize>,
    max_segments: Option<usize>,
    max_ellipses: Option<usize>,
    max_candidates: Option<u64>,
    min_point_separation_px: Option<f64>,
    min_line_length_px: Option<f64>,
    oriented_segment_patches: Option<bool>,
    plain_patches: Option<bool>,
    members: Option<usize>,
    masked_members: Option<usize>,
    gcr_weight: Option<f64>,
    association_fit: Option<bool>,
    context_erase: Option<f32>,
    rival_recolour: Option<f32>,
}

/// Serialises a [`KernelKind`] by its short name.
mod kind_name {
    use serde::{Deserialize, Deserializer, Serializer};
    use vgs_geometry::KernelKind;

    pub fn serialize<S: Serializer>(kind: &KernelKind, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(kind.name())
    }

    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<KernelKind, D::Error> {
        let name = String::deserialize(d)?;
        name.parse().map_err(serde::de::Error::custom)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn builtins() {
        for name in BUILTIN_SKILLS {
            let skill = Skill::builtin(name).unwrap();
            skill.validate().unwrap();
        }
        let kinds: Vec<_> = Skill::builtin("insertion").unwrap().kernels.iter().map(|k| k.kind).collect();
        assert_eq!(kinds, [KernelKind::P2p, KernelKind::L2l]);
        let members: Vec<_> = Skill::builtin("insertion").unwrap().kernels.iter().map(|k| k.members).collect();
        assert_eq!(members, [INSERTION_P2P_MEMBERS, 1]);
        let insertion = Skill::builtin("insertion").unwrap();
        let masked: Vec<_> = insertion.kernels.iter().map(|k| k.masked_members).collect();
        assert_eq!(masked, [INSERTION_P2P_MASKED_MEMBERS, INSERTION_L2L_MASKED_MEMBERS]);
        assert!(insertion.has_masked_members() && Skill::builtin("sorting").unwrap().has_masked_members());
        assert!(!Skill::builtin("screw").unwrap().has_masked_members());
        let rim = &Skill::builtin("rim").unwrap().kernels[0];
        assert_eq!((rim.members, rim.masked_members, rim.networks()), (1, RIM_MASKED_MEMBERS, 2));
        assert_eq!(rim.gcr_weight, Some(RIM_GCR_WEIGHT));
        let sorting = &Skill::builtin("sorting").unwrap().kernels[0];
        assert_eq!(sorting.gcr_weight, None, "other kernels take the objective's weight");
        assert_eq!(sorting.association_fit, Some(SORTING_ASSOCIATION_FIT));
        assert_eq!(sorting.context_erase, Some(SORTING_CONTEXT_ERASE));
        assert_eq!((sorting.rival_recolour, rim.rival_recolour), (Some(SORTING_RIVAL_RECOLOUR), None));
        assert_eq!(rim.context_erase, None, "other kernels take the trainer's erasing");
        assert_eq!(Skill::builtin("sorting").unwrap().patch_size, Some(SORTING_PATCH_SIZE));
        assert_eq!(Skill::builtin("insertion").unwrap().patch_size, None);
        assert_eq!((sorting.members, sorting.masked_members), (1, SORTING_MASKED_MEMBERS));
        assert_eq!(rim.association_fit, None, "other kernels take the objective's setting");
        // Units: the four plain p2p members, the four masked ones, then l2l.
        let units = insertion.units();
        assert_eq!(units.len(), INSERTION_P2P_MEMBERS + INSERTION_P2P_MASKED_MEMBERS + 2);
        assert_eq!((units[4], units[8], units[9]), ((0, 4), (1, 0), (1, 1)));
        let p2p = &insertion.kernels[0];
        assert_eq!((0..8).map(|r| p2p.seed_offset(r)).collect::<Vec<_>>(), [0, 1, 2, 3, 0, 1, 2, 3]);
        assert_eq!((0..8).filter(|&r| p2p.is_masked_member(r)).count(), 4);
        assert_eq!(Skill::builtin("sorting").unwrap().kernels[0].members, 1);
        assert_eq!(Skill::builtin("rim").unwrap().kernels[0].kind, KernelKind::P2c);
        assert!(Skill::builtin("juggling").is_none());
    }

    /// A one-kernel skill of `kind` with `source` and `field = value` from TOML; checks that its
    /// JSON names the source and round-trips, and returns it with the kernel the JSON of an older
    /// model file (without `field`) loads to.
    fn source_round_trip(kind: &str, source: &str, field: &str, value: usize) -> (KernelSettings, KernelSettings) {
        let text = format!(
            "name = \"x\"\n[[kernel]]\nkind = \"{kind}\"\nsource = \"{source}\"\nmax_points = 40\n{field} = {value}\n"
        );
        let skill = Skill::from_toml(&text, Path::new("x.toml")).unwrap();
        let json = serde_json::to_string(&skill).unwrap();
        assert!(json.contains(&format!("\"{source}\"")), "{json}");
        assert_eq!(serde_json::from_str::<Skill>(&json).unwrap(), skill);
        let old = json.replace(&format!(",\"{field}\":{value}"), "");
        let loaded = serde_json::from_str::<Skill>(&old).unwrap().kernels.remove(0);
        (skill.kernels[0].clone(), loaded)
    }

    /// p2l may take its line from detected segments; the field round-trips and old model files
    /// (without `max_segments`) still load.
    #[test]
    fn p2l_from_keypoints_and_segments() {
        let (k, old) = source_round_trip("p2l", "keypoints+segments", "max_segments", 20);
        assert_eq!((k.source, k.max_points, k.max_segments), (PointSource::KeypointsSegments, 40, 20));
        assert_eq!(old.max_segments, 30);
    }

    /// p2c may take its conic from detected ellipses; the field round-trips, old model files
    /// (without `max_ellipses`) load with the default, and other kinds refuse the source.
    #[test]
    fn p2c_from_keypoints_and_ellipses() {
        let (k, old) = source_round_trip("p2c", "keypoints+ellipses", "max_ellipses", 5);
        assert_eq!((k.source, k.max_points, k.max_ellipses), (PointSource::KeypointsEllipses, 40, 5));
        assert_eq!(old.max_ellipses, 8);
        for bad in [
            "name = \"x\"\n[[kernel]]\nkind = \"p2l\"\nsource = \"keypoints+ellipses\"\n",
            "name = \"x\"\n[[kernel]]\nkind = \"p2c\"\nsource = \"keypoints+ellipses\"\nmax_ellipses = 0\n",
        ] {
            assert!(Skill::from_toml(bad, Path::new("bad.toml")).is_err(), "{bad}");
        }
    }

    /// A skill file may name its patch side; out of range it is an error.
    #[test]
    fn a_skill_names_its_patch_size() {
        let text = "name = \"s\"\npatch_size = 40\n[[kernel]]\nkind = \"p2p\"\n";
        let skill = Skill::from_toml(text, Path::new("s.toml")).unwrap();
        assert_eq!(skill.patch_size, Some(40));
        let plain = Skill::from_toml(&text.replace("patch_size = 40\n", ""), Path::new("s.toml")).unwrap();
        assert_eq!(plain.patch_size, None);
        for bad in ["4", "400"] {
            let err = Skill::from_toml(&text.replace("40", bad), Path::new("s.toml")).unwrap_err();
            assert!(err.to_string().contains("patch_size"), "{err}");
        }
    }

    #[test]
    fn toml_round_trip_and_errors() {
        let text = "name = \"x\"\n[[kernel]]\nkind = \"p2p\"\nmax_points = 30\nmembers = 3\nmasked_members = 2\n[[kernel]]\nkind = \"l2l\"\nname = \"axis\"\n";
        let skill = Skill::from_toml(text, Path::new("x.toml")).unwrap();
        assert_eq!(skill.kernels[0].max_points, 30);
        assert_eq!((skill.kernels[0].members, skill.kernels[1].members), (3, 1));
        assert_eq!((skill.kernels[0].masked_members, skill.kernels[1].masked_members), (2, 0));
        assert_eq!(skill.kernels[0].networks(), 5);
        // A kernel's own GCR weight: none unless asked (and none in a model file without it).
        assert_eq!((skill.kernels[0].gcr_weight, skill.kernels[1].gcr_weight), (None, None));
        let weighted =
            Skill::from_toml(&text.replace("members = 3\n", "members = 3\ngcr_weight = 30.0\n"), Path::new("x.toml"))
                .unwrap();
        assert_eq!(weighted.kernels[0].gcr_weight, Some(30.0));
        let fitted = Skill::from_toml(
            &text.replace("members = 3\n", "members = 3\nassociation_fit = true\n"),
            Path::new("x.toml"),
        )
        .unwrap();
        assert_eq!((fitted.kernels[0].association_fit, fitted.kernels[1].association_fit), (Some(true), None));
        assert!(!serde_json::to_string(&skill.kernels[0]).unwrap().contains("association_fit"));
        let erased = Skill::from_toml(
            &text.replace("members = 3\n", "members = 3\ncontext_erase = 0.25\n"),
            Path::new("x.toml"),
        )
        .unwrap();
        assert_eq!((erased.kernels[0].context_erase, erased.kernels[1].context_erase), (Some(0.25), None));
        let recoloured = Skill::from_toml(
            &text.replace("members = 3\n", "members = 3\nrival_recolour = 0.75\n"),
            Path::new("x.toml"),
        )
        .unwrap();
        assert_eq!((recoloured.kernels[0].rival_recolour, recoloured.kernels[1].rival_recolour), (Some(0.75), None));
        assert!(!serde_json::to_string(&skill.kernels[0]).unwrap().contains("rival_recolour"));
        assert!(!serde_json::to_string(&skill.kernels[0]).unwrap().contains("context_erase"));
        assert!(!serde_json::to_string(&skill.kernels[0]).unwrap().contains("gcr_weight"));
        // `colour` is off unless the file asks; a skill without it (an older JSON) reads false.
        assert!(!skill.colour);
        let coloured = Skill::from_toml(&format!("colour = true\n{text}"), Path::new("x.toml")).unwrap();
        assert!(coloured.colour && coloured.kernels == skill.kernels);
        let json = serde_json::to_string(&coloured).unwrap().replace(",\"colour\":true", "");
        assert_eq!(serde_json::from_str::<Skill>(&json).unwrap(), skill);
        assert!(BUILTIN_SKILLS.iter().all(|name| Skill::builtin(name).is_some_and(|s| !s.colour)));
        // Settings JSON of a model file written before masked members reads none.
        let mut older = serde_json::to_value(&skill.kernels[0]).unwrap();
        older.as_object_mut().unwrap().remove("masked_members");
        assert_eq!(serde_json::from_value::<KernelSettings>(older).unwrap().masked_members, 0);
        // Settings JSON of a model file written before ensembles reads one member.
        let mut old = serde_json::to_value(&skill.kernels[1]).unwrap();
        old.as_object_mut().unwrap().remove("members");
        assert_eq!(serde_json::from_value::<KernelSettings>(old).unwrap().members, 1);
        assert_eq!(skill.kernels[1].name, "axis");
        assert_eq!(skill.kernels[1].source, PointSource::Segments);
        let json = serde_json::to_string(&skill).unwrap();
        assert_eq!(serde_json::from_str::<Skill>(&json).unwrap(), skill);
        for bad in [
            "name = \"x\"\n",
            "name = \"x\"\n[[kernel]]\nkind = \"p9p\"\n",
            "name = \"x\"\n[[kernel]]\nkind = \"p2p\"\nsource = \"segments\"\n",
            "name = \"x\"\n[[kernel]]\nkind = \"l2l\"\nsource = \"keypoints+segments\"\n",
            "name = \"x\"\n[[kernel]]\nkind = \"p2l\"\nsource = \"keypoints+segments\"\nmax_segments = 0\n",
            "name = \"x\"\n[[kernel]]\nkind = \"p2p\"\ncolour = 3\n",
            "name = \"x\"\n[[kernel]]\nkind = \"p2p\"\n[[kernel]]\nkind = \"p2p\"\n",
            "name = \"x\"\n[[kernel]]\nkind = \"p2p\"\nmax_points = 0\n",
            "name = \"x\"\n[[kernel]]\nkind = \"p2p\"\nmembers = 0\n",
            "name = \"x\"\n[[kernel]]\nkind = \"p2p\"\nmembers = 17\n",
            "name = \"x\"\n[[kernel]]\nkind = \"p2p\"\nmembers = 9\nmasked_members = 8\n",
            "name = \"x\"\n[[kernel]]\nkind = \"p2p\"\ngcr_weight = -1.0\n",
            "name = \"x\"\n[[kernel]]\nkind = \"p2p\"\ncontext_erase = 1.5\n",
            "name = \"x\"\n[[kernel]]\nkind = \"p2p\"\nrival_recolour = -0.5\n",
            "[[kernel",
        ] {
            let err = Skill::from_toml(bad, Path::new("bad.toml")).unwrap_err();
            assert!(matches!(err, LearnError::Skill { .. }), "{bad}: {err}");
        }
    }
}
