//! Augmentation of a frame's patches during training: photometric (off by default), a
//! per-patch rotation ([`AugmentConfig::rotation_deg`], ±35° by default since session 5, not
//! for segment endpoints; see "Rotation" below), context erasing
//! ([`AugmentConfig::context_erase`], off by default, on for the built-in Sorting since
//! session 23; see "Context erasing" below), rival recolouring
//! ([`AugmentConfig::rival_recolour`], likewise; "Rival recolouring" below) and the surface
//! randomisation of
//! [`crate::surface`] ([`AugmentConfig::surface`], off by default: measured there).
//!
//! **Why it exists, and why it is off (measured).** One demo shows one table and one light.
//! With the encoder's convolutions frozen (a bug until session 2), a supervised check with the
//! true candidates as labels (`--example supervised`) reached 98 % on the demo but only 45 % on
//! a `background` video, which suggested augmenting. Once the convolutions train, the same
//! check gives, on the demo / a `background` video / a `random-target` video:
//!
//! | augmentation | demo | background 11 | random-target 21 |
//! |---|---|---|---|
//! | none (the default) | 98.0 % | 82.7 % | 94.7 % |
//! | mild (hue ±0.35 rad, saturation ±0.2, gain ±0.2) | 86.0 % | 43.3 % | 62.7 % |
//! | the ranges below (hue ±π) | 97.3 % | 28.0 % | 10.0 % |
//!
//! So augmenting colour makes one demo generalise *worse*: the colours of the parts are the
//! cue that carries over to a new table. When it is enabled, each training frame gets one
//! random colour transform, applied to all its patches alike (so the relations between the
//! parts of one frame stay), drawn from `(seed, kernel, iteration, frame)`:
//!
//! * a hue rotation about the grey axis by `θ ~ U(−hue, hue)` (luma-preserving up to the
//!   rotation's rounding), and a saturation scale `s ~ U(1 − sat, 1 + sat)` on the chroma;
//! * a brightness gain `~ U(1 − gain, 1 + gain)` and an offset `~ U(−offset, offset)`;
//! * per-pixel Gaussian noise of standard deviation `noise` (on the [0, 1] scale).
//!
//! The transform works on the [0, 1] values: patches are un-normalised with the front end's
//! mean/std, transformed, clamped to [0, 1] and normalised again. Inference never augments.
//!
//! **Rotation.** Each patch of a training frame is turned about its centre by its own angle
//! `~ U(−r, r)` (bilinear, samples outside the patch clamped to its border), so the scorer
//! must recognise a part however it is turned: `random-target` turns the target by up to ±35°,
//! and one demo shows it at one angle. Measured with the supervised check on Insertion p2p
//! (labels, no colour augmentation; demo / background 11, 12 / random-target 21, 22):
//!
//! | rotation (weights seed) | demo | background 11 | background 12 | random-target 21 | random-target 22 |
//! |---|---|---|---|---|---|
//! | none (1) | 100 % | 25.3 % | 0.7 % | 100 % | 29.3 % |
//! | ±35° (1) | 100 % | 37.3 % | 46.0 % | 100 % | 55.3 % |
//! | none (2) | 100 % | 37.3 % | 0 % | 52.7 % | 0 % |
//! | ±35° (2) | 100 % | 35.3 % | 0 % | 88.7 % | 48.0 % |
//! | ±180° (1) | 100 % | 37.3 % | 0 % | 48.7 % | 0 % |
//! | ±35° and hue ±π (1) | 99.3 % | 30.7 % | 0 % | 81.3 % | 18.0 % |
//!
//! Learned (the default objective, `--example sorting -- insertion`, QUICK, p2p top-1 Acc on
//! random-target 21 / 22; background 11 / 12 stay at 0–11 % either way):
//!
//! | weights seed, iterations | no rotation | ±35° |
//! |---|---|---|
//! | 1, 300 | 60.0 / 36.0 % (demo 80 %) | **98.7 / 73.3 %** (demo 99 %) |
//! | 2, 300 | 72.0 / 16.7 % (session 3, probably 400 iterations) | 75.3 / 46.7 % (demo 93 %) |
//! | 3, 300 | — | 1.3 / 1.3 % (demo 0 %: still converging) |
//! | 3, 400 | 60.0 / 58.0 % (demo 56 %) | 46.0 / 2.7 % (demo **100 %**) |
//!
//! Mean over the three seeds (the 400-iteration run for seed 3): 50.5 % without rotation, 57.1 %
//! with. Seed 3 selects the true pair on every demo frame and still generalises worse: one demo
//! constrains the encoder too little either way.
//!
//! **Under the chained reward (the default since session 4), ±35° is better on every seed**
//! (session 5; `--example sorting -- insertion`, QUICK, 400 iterations; p2p top-1 Acc on
//! random-target 21 / 22, background 11 / 12):
//!
//! | weights seed | no rotation: random-target / background | ±35°: random-target / background |
//! |---|---|---|
//! | 1 | 64.0 / 53.3 %, 0 / 18.0 % | **98.0 / 78.7 %**, 0 / 0 % (demo 100 %) |
//! | 2 | 70.7 / 36.0 %, 0 / 1.3 % | **65.3 / 60.7 %**, 0 / 0 % |
//! | 3 | 61.3 / 59.3 % (session 4), 0–1.3 % | **62.7 / 62.0 %**, 0 / 0 % |
//!
//! Per seed the mean over random-target rises 58.7 → 88.4, 53.4 → 63.0, 60.3 → 62.4 %; over all
//! four videos and three seeds 30.4 → 35.6 %. So ±35° is the **default** since session 5. For
//! l2l, whose nodes are segment endpoints, it costs more than it gains (seed 1: background
//! 82.7 / 0 → 70.0 / 0 %, random-target 8.0 / 90.7 → 2.7 / 42.7 %; seed 2 random-target
//! 8.0 / 92.7 → 8.7 / 91.3 %, background 0 / 40.7 → 0 / 0 %): a segment end's patch is
//! oriented by its edge, and that orientation is part of what marks the pen's axis. Kernels fed
//! by segments therefore train without it ([`AugmentConfig::rotate_segments`], default false).
//!
//! **Context erasing** ([`AugmentConfig::context_erase`], since session 23; a kernel can set
//! its own, [`crate::skill::KernelSettings::context_erase`], and the built-in Sorting does,
//! [`crate::skill::SORTING_CONTEXT_ERASE`]). With probability `p` a training patch loses one
//! rectangle of its surroundings ([`erase_context`]): each side drawn from `S/4..=S/2`,
//! placed where it leaves the central square of side `S/3` whole, set to 0 in every channel
//! (the mean of a standardised patch). Why: one demo shows one hand, one table and one mask
//! of them, and a 48-pixel patch around the block's corner is mostly those. On Sorting's
//! marble table (`background` 15) the masked network then took the slot's corner with the
//! L mark's outer corner on every approach frame (g 0.92–0.97; 1–17 % on every weights
//! seed): the demo's masked frames hide the tan hand with the wood, the marble video's pink
//! hand stays, and the block's own grey is half masked on marble. Erasing part of the
//! surroundings teaches the scorer to find the part by what lies at its point. Measured on
//! the full protocol ([`crate::history`], session 23; the mean over weights seeds 0–3, new
//! tables / new target poses, conAcc in brackets):
//!
//! | context erasing on Sorting | Acc | conAcc |
//! |---|---|---|
//! | off (session 22) | 62.6 / 69.9 % | 0.808 / 0.729 |
//! | **p = 0.5** | **67.9 / 71.8 %** | **0.879 / 0.803** |
//! | p = 0.8 (seeds 0, 1 only; at 0.5 these two give 76.3 / 73.5 %) | 68.4 / 77.9 % | 0.838 / 0.809 |
//!
//! **Rival recolouring** ([`AugmentConfig::rival_recolour`], since session 23; a kernel's own
//! [`crate::skill::KernelSettings::rival_recolour`], [`crate::skill::SORTING_RIVAL_RECOLOUR`]
//! 0.5 for the built-in Sorting). Context erasing left Sorting's block point taking a point
//! of the sleeve's cuff on new videos (background 15 on two weights seeds, random-target 21
//! on frames 20–70): in the demo the cuff with the slot's corner is a strong rival (its
//! error falls with the truth's up to the landing), and the network told the two apart by
//! the magenta of the demo's sleeve, which a new sleeve changes. The association fit knows,
//! on each frame it teaches, which candidates it favours (the best association's, with at
//! least half the best one's target: [`rival_nodes`]); every other point is a rival, and
//! with probability `q` its patch gets a random hue ([`recolour_rivals`]: a rotation about
//! the grey axis by `U(−π, π)` on the normalised values, centre and surroundings alike). The
//! favoured points keep their colours, so colour stays the cue for the parts, and a rival
//! comes in any colour. Frames the fit leaves empty, and kernels without the association
//! fit, are not recoloured. Full protocol, with context erasing, over weights seeds 0–3:
//!
//! | rival recolouring on Sorting | Acc | conAcc |
//! |---|---|---|
//! | off (context erasing alone) | 67.9 / 71.8 % | 0.879 / 0.803 |
//! | **q = 0.5** | **77.8 / 78.2 %** | **0.848 / 0.840** |

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};
use vgs_vision::PatchConfig;

use crate::error::{LearnError, Result};
use crate::surface::{randomise_surface, SurfaceColours, SurfaceTexture};
use vgs_geometry::Point2;

/// Ranges of the random colour transform (see the module docs).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct AugmentConfig {
    /// Apply the colour transform. Default false (see the module docs for the measurement).
    pub enabled: bool,
    /// Largest per-patch rotation, degrees (0 = none), applied whether or not `enabled` is.
    /// Default 35 since session 5 (it was 0; see "Rotation" in the module docs).
    pub rotation_deg: f32,
    /// Also rotate the patches of kernels whose nodes are segment endpoints (l2l from
    /// segments). Default false: measured, it costs l2l more than it gains (module docs).
    pub rotate_segments: bool,
    /// Largest hue rotation, radians. Default π (any hue).
    pub hue: f32,
    /// Saturation scale range half-width. Default 0.4.
    pub saturation: f32,
    /// Brightness gain range half-width. Default 0.3.
    pub gain: f32,
    /// Brightness offset range half-width ([0, 1] scale). Default 0.05.
    pub offset: f32,
    /// Pixel noise standard deviation ([0, 1] scale). Default 0.02.
    pub noise: f32,
    /// Re-texture the demo's surface colours (the table) in the training patches
    /// ([`crate::surface`]), whether or not `enabled` is. Default false: measured, it costs
    /// random-target more than it gains on background (module docs of [`crate::surface`]).
    pub surface: bool,
    /// Probability that a frame's surface is re-textured. Default 0.8.
    pub surface_probability: f32,
    /// Largest distance ([0, 1] RGB) of a pixel from a surface colour to count as surface.
    /// Default 0.12.
    pub surface_distance: f32,
    /// Probability that a patch loses one rectangle of its surroundings (see "Context
    /// erasing" in the module docs), whether or not `enabled` is. Default 0 (off).
    pub context_erase: f32,
    /// Largest per-patch zoom, as a factor's natural log: each patch is resampled about its
    /// centre by `exp(U(−z, z))` (with its rotation, one bilinear pass), whether or not
    /// `enabled` is. Default 0 (off): on Sorting, 0.2 with context erasing gained 2 points
    /// of Acc within the weights seeds' spread and cost 0.08–0.10 of conAcc
    /// ([`crate::history`], session 23).
    pub scale_jitter: f32,
    /// Probability that a *rival* node's patch (a point of no candidate the credit fit
    /// favours on its frame, [`crate::objective::FrameAugment::rivals`]) gets a random hue
    /// (a rotation about the grey axis by `U(−π, π)`), whether or not `enabled` is: the
    /// scorer then meets the rivals in colours the demo never showed them in. Default 0 (off).
    pub rival_recolour: f32,
}

impl Default for AugmentConfig {
    fn default() -> Self {
        Self {
            enabled: false,
            rotation_deg: 35.0,
            rotate_segments: false,
            hue: std::f32::consts::PI,
            saturation: 0.4,
            gain: 0.3,
            offset: 0.05,
            noise: 0.02,
            surface: false,
            surface_probability: 0.8,
            surface_distance: 0.12,
            context_erase: 0.0,
            scale_jitter: 0.0,
            rival_recolour: 0.0,
        }
    }
}

impl AugmentConfig {
    /// The settings a kernel whose nodes come from `source` trains with: without rotation for
    /// segment endpoints unless [`AugmentConfig::rotate_segments`].
    pub fn for_source(&self, source: crate::skill::PointSource) -> Self {
        let segments = source == crate::skill::PointSource::Segments;
        let rotation_deg = if segments && !self.rotate_segments { 0.0 } else { self.rotation_deg };
        Self { rotation_deg, ..*self }
    }

    /// The settings one kernel of a skill trains with: [`AugmentConfig::for_source`] for its
    /// point source, and its own context erasing and rival recolouring where it has them
    /// ([`crate::skill::KernelSettings::context_erase`],
    /// [`crate::skill::KernelSettings::rival_recolour`]).
    pub fn for_kernel(&self, kernel: &crate::skill::KernelSettings) -> Self {
        let mut out = self.for_source(kernel.source);
        if let Some(p) = kernel.context_erase {
            out.context_erase = p;
        }
        if let Some(q) = kernel.rival_recolour {
            out.rival_recolour = q;
        }
        out
    }

    /// Whether any part of the augmentation changes patches.
    pub fn any(&self) -> bool {
        self.enabled
            || self.rotation_deg > 0.0
            || self.surface
            || self.context_erase > 0.0
            || self.scale_jitter > 0.0
            || self.rival_recolour > 0.0
    }

    /// Checks ranges.
    pub fn validate(&self) -> Result<()> {
        let fields = [
            self.hue,
            self.saturation,
            self.gain,
            self.offset,
            self.noise,
            self.rotation_deg,
            self.surface_probability,
            self.surface_distance,
            self.context_erase,
            self.scale_jitter,
            self.rival_recolour,
        ];
        if fields.iter().all(|v| v.is_finite() && *v >= 0.0)
            && self.saturation <= 1.0
            && self.gain < 1.0
            && self.surface_probability <= 1.0
            && self.context_erase <= 1.0
            && self.scale_jitter <= 1.0
            && self.rival_recolour <= 1.0
        {
            Ok(())
        } else {
            Err(LearnError::InvalidConfig(
                "augment: all ranges (rotation, surface included) finite and ≥ 0, saturation ≤ 1, gain < 1, surface_probability ≤ 1".into(),
            ))
        }
    }
}

/// One frame's colour transform: `v' = gain·(M v) + offset + noise`, `M` the hue/saturation
/// matrix.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ColourTransform {
    /// Row-major 3×3 colour matrix.
    pub matrix: [[f32; 3]; 3],
    /// Brightness gain.
    pub gain: f32,
    /// Brightness offset.
    pub offset: f32,
}

impl ColourTransform {
    /// A transform drawn from `config`'s ranges.
    pub fn draw(config: &AugmentConfig, rng: &mut impl Rng) -> Self {
        let symmetric =
            |rng: &mut dyn rand::RngCore, half: f32| if half > 0.0 { rng.random_range(-half..=half) } else { 0.0 };
        let theta = symmetric(rng, config.hue);
        let saturation = 1.0 + symmetric(rng, config.saturation);
        let gain = 1.0 + symmetric(rng, config.gain);
        let offset = symmetric(rng, config.offset);
        Self { matrix: hue_saturation_matrix(theta, saturation), gain, offset }
    }
}

/// Rotation by `theta` about the grey axis `(1, 1, 1)/√3` with the chroma (the part orthogonal
/// to the axis) scaled by `saturation`.
pub fn hue_saturation_matrix(theta: f32, saturation: f32) -> [[f32; 3]; 3] {
    let (c, s) = (theta.cos(), theta.sin());
    let third = 1.0 / 3.0;
    let root = (1.0f32 / 3.0).sqrt();
    // Rodrigues: R = cI + s[k]× + (1 − c)kkᵀ, k = (1,1,1)/√3; P = kkᵀ (all 1/3).
    let mut m = [[0.0f32; 3]; 3];
    for (i, row) in m.iter_mut().enumerate() {
        for (j, value) in row.iter_mut().enumerate() {
            let identity = if i == j { 1.0 } else { 0.0 };
            // [k]× for k = (r, r, r): off-diagonal ±r.
            let cross = match (i, j) {
                (0, 1) | (1, 2) | (2, 0) => -root,
                (1, 0) | (2, 1) | (0, 2) => root,
                _ => 0.0,
            };
            let rotation = c * identity + s * cross + (1.0 - c) * third;
            // Chroma scaling: P + saturation·(R − P) where R − P is the rotated chroma part.
            *value = third + saturation * (rotation - third);
        }
    }
    m
}

/// One frame's surface: its patches' centre points and the demo's surface colours.
#[derive(Debug, Clone, Copy)]
pub struct FrameSurface<'a> {
    /// The point each patch is cropped around (`KernelFrame::points`).
    pub points: &'a [Point2<f64>],
    /// The demo's surface colours.
    pub colours: &'a SurfaceColours,
}

/// Applies one frame's augmentation to `patches` (`[count][3][S][S]`, normalised with
/// `patch`), drawn from `seed`: the surface texture first (it is laid out in image
/// coordinates), then each patch's rotation, then the colour transform.
pub fn augment_patches(
    patches: &mut [f32],
    patch: &PatchConfig,
    config: &AugmentConfig,
    seed: u64,
    surface: Option<FrameSurface<'_>>,
) {
    let plane = patch.size * patch.size;
    if let (true, Some(frame)) = (config.surface, surface) {
        let mut rng = ChaCha8Rng::seed_from_u64(seed ^ 0x2545_f491_4f6c_dd1d);
        if rng.random::<f32>() < config.surface_probability {
            let texture = SurfaceTexture::draw(&mut rng);
            randomise_surface(patches, frame.points, patch, frame.colours, config.surface_distance, &texture);
        }
    }
    if config.rotation_deg > 0.0 || config.scale_jitter > 0.0 {
        // Two streams, so that the angles are those of a run without zoom.
        let mut rng = ChaCha8Rng::seed_from_u64(seed ^ 0x5bd1_e995);
        let mut zoom_rng = ChaCha8Rng::seed_from_u64(seed ^ 0x85eb_ca6b);
        let half = config.rotation_deg.to_radians();
        let z = config.scale_jitter;
        for one in patches.chunks_exact_mut(3 * plane) {
            let angle = if half > 0.0 { rng.random_range(-half..=half) } else { 0.0 };
            let zoom = if z > 0.0 { zoom_rng.random_range(-z..=z).exp() } else { 1.0 };
            turn_and_zoom_patch(one, patch.size, angle, zoom);
        }
    }
    if config.context_erase > 0.0 {
        let mut rng = ChaCha8Rng::seed_from_u64(seed ^ 0x9e37_79b9_7f4a_7c15);
        for one in patches.chunks_exact_mut(3 * plane) {
            if rng.random::<f32>() < config.context_erase {
                erase_context(one, patch.size, &mut rng);
            }
        }
    }
    if !config.enabled {
        return;
    }
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let transform = ColourTransform::draw(config, &mut rng);
    for one in patches.chunks_exact_mut(3 * plane) {
        for p in 0..plane {
            let raw: [f32; 3] = std::array::from_fn(|c| one[c * plane + p] * patch.std[c] + patch.mean[c]);
            let mixed = mix_channels(&transform.matrix, raw);
            for (c, mixed) in mixed.into_iter().enumerate() {
                let jitter = if config.noise > 0.0 { config.noise * standard_normal(&mut rng) } else { 0.0 };
                let value = (transform.gain * mixed + transform.offset + jitter).clamp(0.0, 1.0);
                one[c * plane + p] = (value - patch.mean[c]) / patch.std[c];
            }
        }
    }
}

/// One `size`-square, 3-channel patch (`[3][S][S]`) turned by `angle` radians about its
/// centre: bilinear, samples outside the patch clamped to its border.
pub fn rotate_patch(patch: &mut [f32], size: usize, angle: f32) {
    turn_and_zoom_patch(patch, size, angle, 1.0);
}

/// One `size`-square, 3-channel patch (`[3][S][S]`) turned by `angle` radians about its
/// centre and magnified by `zoom` (> 1: the part looks larger), in one bilinear pass,
/// samples outside the patch clamped to its border.
pub fn turn_and_zoom_patch(patch: &mut [f32], size: usize, angle: f32, zoom: f32) {
    let plane = size * size;
    if size == 0 || patch.len() < 3 * plane {
        return;
    }
    let source = patch[..3 * plane].to_vec();
    let (sin, cos) = angle.sin_cos();
    let centre = (size as f32 - 1.0) / 2.0;
    let last = size as f32 - 1.0;
    for row in 0..size {
        for col in 0..size {
            let (dx, dy) = (col as f32 - centre, row as f32 - centre);
            let x = ((cos * dx + sin * dy) / zoom + centre).clamp(0.0, last);
            let y = ((-sin * dx + cos * dy) / zoom + centre).clamp(0.0, last);
            let (x0, y0) = (x.floor() as usize, y.floor() as usize);
            let (x1, y1) = ((x0 + 1).min(size - 1), (y0 + 1).min(size - 1));
            let (fx, fy) = (x - x0 as f32, y - y0 as f32);
            for c in 0..3 {
                let at = |yy: usize, xx: usize| source[c * plane + yy * size + xx];
                let top = at(y0, x0) * (1.0 - fx) + at(y0, x1) * fx;
                let bottom = at(y1, x0) * (1.0 - fx) + at(y1, x1) * fx;
                patch[c * plane + row * size + col] = top * (1.0 - fy) + bottom * fy;
            }
        }
    }
}

/// Sets one random rectangle of a `size`-square patch (`[3][S][S]`, normalised) to 0, the
/// normalised mean: each side `U(S/4, S/2)`, placed uniformly where it leaves the central
/// square of side `S/3` untouched (drawn again up to 16 times: about one patch in a hundred
/// whose draws all cover the centre stays whole).
pub fn erase_context(patch: &mut [f32], size: usize, rng: &mut impl Rng) {
    let plane = size * size;
    if size < 8 || patch.len() < 3 * plane {
        return;
    }
    let (centre_lo, centre_hi) = (size / 3, size - size / 3);
    for _ in 0..16 {
        let (w, h) = (rng.random_range(size / 4..=size / 2), rng.random_range(size / 4..=size / 2));
        let (x, y) = (rng.random_range(0..=size - w), rng.random_range(0..=size - h));
        let apart = x + w <= centre_lo || x >= centre_hi || y + h <= centre_lo || y >= centre_hi;
        if !apart {
            continue;
        }
        for c in 0..3 {
            for row in y..y + h {
                patch[c * plane + row * size + x..c * plane + row * size + x + w].fill(0.0);
            }
        }
        return;
    }
}

/// The rival nodes of a frame for [`recolour_rivals`]: every node of `points` but those of
/// the candidates (`candidates`, flat, `node_count` per candidate) the credit fit favours,
/// i.e. whose fitted change `fitted[j]` (the fit's credit is `−Δ`) lies within `margin` of
/// the frame's lowest.
pub fn rival_nodes(fitted: &[f32], candidates: &[u32], node_count: usize, points: usize, margin: f32) -> Vec<bool> {
    let best = fitted.iter().copied().fold(f32::INFINITY, f32::min);
    let mut rivals = vec![true; points];
    for (j, &change) in fitted.iter().enumerate() {
        if change <= best + margin {
            for &n in candidates.get(j * node_count..(j + 1) * node_count).unwrap_or(&[]) {
                if let Some(r) = rivals.get_mut(n as usize) {
                    *r = false;
                }
            }
        }
    }
    rivals
}

/// Gives each node `n` with `rivals[n]` (a patch of `patches`, `[count][3][S][S]`), with
/// probability `probability`, its own random hue: the matrix of [`hue_saturation_matrix`]
/// for `θ ~ U(−π, π)`, applied to the normalised values. Seeded by `seed`.
pub fn recolour_rivals(patches: &mut [f32], size: usize, rivals: &[bool], probability: f32, seed: u64) {
    let plane = size * size;
    let mut rng = ChaCha8Rng::seed_from_u64(seed ^ 0xc2b2_ae35);
    for (one, &rival) in patches.chunks_exact_mut(3 * plane).zip(rivals) {
        // Two draws per node whatever it is, so one node's draw does not shift the others'.
        let (chance, theta) = (rng.random::<f32>(), rng.random_range(-std::f32::consts::PI..=std::f32::consts::PI));
        if !rival || chance >= probability {
            continue;
        }
        let m = hue_saturation_matrix(theta, 1.0);
        for p in 0..plane {
            let mixed = mix_channels(&m, std::array::from_fn(|c| one[c * plane + p]));
            (0..3).for_each(|c| one[c * plane + p] = mixed[c]);
        }
    }
}

/// `m·v` for one pixel's three channels (row-major `m`).
fn mix_channels(m: &[[f32; 3]; 3], v: [f32; 3]) -> [f32; 3] {
    m.map(|row| row[0] * v[0] + row[1] * v[1] + row[2] * v[2])
}

/// One standard normal sample (Box–Muller; two uniforms per sample is cheap next to a patch).
fn standard_normal(rng: &mut impl Rng) -> f32 {
    let u1: f32 = rng.random_range(f32::EPSILON..1.0);
    let u2: f32 = rng.random();
    (-2.0 * u1.ln()).sqrt() * (2.0 * std::f32::consts::PI * u2).cos()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn apply(m: &[[f32; 3]; 3], v: [f32; 3]) -> [f32; 3] {
        mix_channels(m, v)
    }

    #[test]
    fn hue_rotation_keeps_grey_and_cycles_primaries() {
        let m = hue_saturation_matrix(2.0 * std::f32::consts::PI / 3.0, 1.0);
        let grey = apply(&m, [0.4, 0.4, 0.4]);
        assert!(grey.iter().all(|g| (g - 0.4).abs() < 1e-6), "{grey:?}");
        // 120° about the grey axis maps red onto green or blue.
        let red = apply(&m, [1.0, 0.0, 0.0]);
        let max = red.iter().cloned().fold(f32::MIN, f32::max);
        assert!((max - 1.0).abs() < 1e-5 && red[0].abs() < 1e-5, "{red:?}");
        // Saturation 0 turns every colour into its grey mean.
        let flat = apply(&hue_saturation_matrix(0.7, 0.0), [0.9, 0.3, 0.0]);
        assert!(flat.iter().all(|g| (g - 0.4).abs() < 1e-6), "{flat:?}");
    }

    #[test]
    fn augmentation_is_seeded_and_changes_colour_not_grey_structure() {
        let patch = PatchConfig { size: 2, ..PatchConfig::default() };
        let raw = [0.8f32, 0.2, 0.1, 0.5, 0.3, 0.3, 0.6, 0.5, 0.1, 0.1, 0.7, 0.4];
        let normalise = |v: &[f32]| -> Vec<f32> {
            v.iter().enumerate().map(|(i, &x)| (x - patch.mean[i / 4]) / patch.std[i / 4]).collect()
        };
        let original = normalise(&raw);
        let config = AugmentConfig { enabled: true, noise: 0.0, ..AugmentConfig::default() };
        let (mut a, mut b, mut c) = (original.clone(), original.clone(), original.clone());
        augment_patches(&mut a, &patch, &config, 7, None);
        augment_patches(&mut b, &patch, &config, 7, None);
        augment_patches(&mut c, &patch, &config, 8, None);
        assert_eq!(a, b);
        assert_ne!(a, c);
        assert_ne!(a, original);
        let mut off = original.clone();
        augment_patches(&mut off, &patch, &AugmentConfig { enabled: false, rotation_deg: 0.0, ..config }, 7, None);
        assert_eq!(off, original);
        assert!(AugmentConfig { gain: 1.5, ..config }.validate().is_err());
        assert!(AugmentConfig { rotation_deg: -1.0, ..config }.validate().is_err());
    }

    /// The surface randomisation runs only when asked, with a frame's surface at hand, and at
    /// probability 0 never; it changes surface-coloured pixels and leaves the others.
    #[test]
    fn surface_randomisation_follows_its_switches() {
        let patch = PatchConfig { size: 4, ..PatchConfig::default() };
        let brown = [0.55f32, 0.38, 0.22];
        let blue = [0.1f32, 0.2, 0.8];
        // One patch: left half brown (the surface), right half blue.
        let mut original = vec![0.0f32; 48];
        for p in 0..16 {
            let colour = if p % 4 < 2 { brown } else { blue };
            (0..3).for_each(|c| original[c * 16 + p] = (colour[c] - patch.mean[c]) / patch.std[c]);
        }
        let colours = SurfaceColours { centres: vec![brown] };
        let points = [Point2::new(20.0, 20.0)];
        let frame = || Some(FrameSurface { points: &points, colours: &colours });
        let on =
            AugmentConfig { rotation_deg: 0.0, surface: true, surface_probability: 1.0, ..AugmentConfig::default() };
        assert!(on.any() && !AugmentConfig { rotation_deg: 0.0, ..AugmentConfig::default() }.any());
        let run = |config: &AugmentConfig, surface: Option<FrameSurface<'_>>| {
            let mut data = original.clone();
            augment_patches(&mut data, &patch, config, 5, surface);
            data
        };
        let changed = run(&on, frame());
        let moved: Vec<bool> = (0..16).map(|p| (0..3).any(|c| changed[c * 16 + p] != original[c * 16 + p])).collect();
        // A random texture could match brown by chance on some pixel, not on all eight.
        assert!(moved.iter().enumerate().filter(|(p, _)| p % 4 < 2).filter(|(_, m)| **m).count() >= 7, "{moved:?}");
        assert!(moved.iter().enumerate().all(|(p, m)| p % 4 < 2 || !m), "blue pixels stay: {moved:?}");
        assert_eq!(run(&on, frame()), changed, "seeded");
        assert_eq!(run(&on, None), original, "no surface colours, no change");
        assert_eq!(run(&AugmentConfig { surface_probability: 0.0, ..on }, frame()), original);
        assert_eq!(run(&AugmentConfig { surface: false, ..on }, frame()), original);
        assert!(AugmentConfig { surface_probability: 1.5, ..on }.validate().is_err());
        assert!(AugmentConfig { surface_distance: f32::NAN, ..on }.validate().is_err());
    }

    /// Context erasing zeroes one rectangle of a patch's surroundings, the same in every
    /// channel, never the central square; it is seeded, and at probability 0 does nothing.
    #[test]
    fn context_erasing_spares_the_centre() {
        let size = 24;
        let plane = size * size;
        let original = vec![1.0f32; 3 * plane];
        let config = AugmentConfig { rotation_deg: 0.0, context_erase: 1.0, ..AugmentConfig::default() };
        assert!(config.any() && config.validate().is_ok());
        assert!(AugmentConfig { context_erase: 1.5, ..config }.validate().is_err());
        let p = PatchConfig { size, ..PatchConfig::default() };
        let mut whole = 0;
        for seed in 0..40u64 {
            let mut data = original.clone();
            augment_patches(&mut data, &p, &config, seed, None);
            let erased: Vec<usize> = (0..plane).filter(|&i| data[i] == 0.0).collect();
            let (w_min, w_max) = (size / 4, size / 2);
            whole += erased.is_empty() as usize;
            assert!(erased.is_empty() || (w_min * w_min..=w_max * w_max).contains(&erased.len()), "{}", erased.len());
            assert!(erased.iter().all(|&i| (1..3).all(|c| data[c * plane + i] == 0.0)), "every channel");
            let central = |i: &usize| (8..16).contains(&(i / size)) && (8..16).contains(&(i % size));
            assert!(!erased.iter().any(central), "seed {seed}: the centre is kept");
            let mut again = original.clone();
            augment_patches(&mut again, &p, &config, seed, None);
            assert_eq!(again, data, "seeded");
        }
        assert!(whole <= 3, "{whole} of 40 patches kept whole");
        let mut off = original.clone();
        augment_patches(&mut off, &p, &AugmentConfig { context_erase: 0.0, ..config }, 3, None);
        assert_eq!(off, original);
        // A kernel's own setting replaces the trainer's; without one the trainer's stays.
        use crate::skill::KernelSettings;
        let kernel = KernelSettings::for_kind(vgs_geometry::KernelKind::P2p);
        let trainer = AugmentConfig { context_erase: 0.2, ..AugmentConfig::default() };
        assert_eq!(trainer.for_kernel(&kernel).context_erase, 0.2);
        let own = KernelSettings { context_erase: Some(0.7), ..kernel.clone() };
        assert_eq!(trainer.for_kernel(&own).context_erase, 0.7);
        assert_eq!(trainer.for_kernel(&own).rival_recolour, 0.0);
        let recolouring = KernelSettings { rival_recolour: Some(0.4), ..kernel };
        assert_eq!(trainer.for_kernel(&recolouring).rival_recolour, 0.4);
    }

    /// A zoom of 2 doubles a centred square's side; zoom 1 without a turn leaves the patch
    /// as it is; the zoom's draw leaves the rotation's angles as they were.
    #[test]
    fn patches_zoom_about_their_centre() {
        let size = 16;
        let plane = size * size;
        // Channel 0: a bright 4 × 4 square at the centre.
        let mut original = vec![0.0f32; 3 * plane];
        for row in 6..10 {
            original[row * size + 6..row * size + 10].fill(1.0);
        }
        let lit = |p: &[f32]| p[..plane].iter().filter(|&&v| v > 0.5).count();
        let mut same = original.clone();
        turn_and_zoom_patch(&mut same, size, 0.0, 1.0);
        assert_eq!(same, original);
        let mut big = original.clone();
        turn_and_zoom_patch(&mut big, size, 0.0, 2.0);
        assert!((56..=72).contains(&lit(&big)), "{} lit pixels, 64 expected", lit(&big));
        let mut small = original.clone();
        turn_and_zoom_patch(&mut small, size, 0.0, 0.5);
        assert!(lit(&small) <= 4, "{}", lit(&small));
        let p = PatchConfig { size, ..PatchConfig::default() };
        let turned = AugmentConfig { rotation_deg: 30.0, ..AugmentConfig::default() };
        let zoomed = AugmentConfig { scale_jitter: 0.3, ..turned };
        assert!(zoomed.any() && zoomed.validate().is_ok());
        assert!(AugmentConfig { scale_jitter: 2.0, ..turned }.validate().is_err());
        let run = |config: &AugmentConfig| {
            let mut data = original.clone();
            augment_patches(&mut data, &p, config, 11, None);
            data
        };
        assert_ne!(run(&zoomed), run(&turned));
        assert_eq!(run(&zoomed), run(&zoomed), "seeded");
        let mut by_hand = original.clone();
        let angle = ChaCha8Rng::seed_from_u64(11 ^ 0x5bd1_e995).random_range(-30f32.to_radians()..=30f32.to_radians());
        rotate_patch(&mut by_hand, size, angle);
        assert_eq!(run(&turned), by_hand, "without zoom, the angle of the rotation stream");
    }

    /// Rival recolouring turns only the rivals' hues, at probability 1 every rival's, keeps
    /// grey pixels grey, and is seeded.
    #[test]
    fn only_rivals_are_recoloured() {
        let size = 2;
        let plane = size * size;
        // Three nodes, each: one red pixel, three grey ones.
        let node: Vec<f32> =
            (0..3).flat_map(|c| (0..plane).map(move |p| if p == 0 && c == 0 { 1.0 } else { 0.2 })).collect();
        let original: Vec<f32> = node.iter().cycle().take(3 * node.len()).copied().collect();
        let rivals = [true, false, true];
        let run = |probability: f32, seed: u64| {
            let mut data = original.clone();
            recolour_rivals(&mut data, size, &rivals, probability, seed);
            data
        };
        let all = run(1.0, 4);
        let node_of = |d: &[f32], n: usize| d[n * 3 * plane..(n + 1) * 3 * plane].to_vec();
        assert_ne!(node_of(&all, 0), node_of(&original, 0));
        assert_ne!(node_of(&all, 2), node_of(&original, 2));
        assert_eq!(node_of(&all, 1), node_of(&original, 1), "not a rival");
        for n in [0, 2] {
            for p in 1..plane {
                let grey: Vec<f32> = (0..3).map(|c| all[n * 3 * plane + c * plane + p]).collect();
                assert!(grey.iter().all(|v| (v - 0.2).abs() < 1e-5), "{grey:?}");
            }
        }
        assert_eq!(run(1.0, 4), all, "seeded");
        assert_eq!(run(0.0, 4), original);
        assert!(AugmentConfig { rival_recolour: 1.5, ..AugmentConfig::default() }.validate().is_err());
        // Pairs (0, 1), (2, 3), (1, 4) of five nodes; the fit favours the first and the
        // third (changes −0.5 and −0.49 within 0.02), so nodes 0, 1, 4 are kept.
        let candidates = [0, 1, 2, 3, 1, 4];
        assert_eq!(rival_nodes(&[-0.5, -0.1, -0.49], &candidates, 2, 5, 0.02), [false, false, true, true, false]);
        assert_eq!(rival_nodes(&[-0.5, -0.1, -0.2], &candidates, 2, 5, 0.02), [false, false, true, true, true]);
    }

    /// Kernels fed by segment endpoints train without rotation unless asked to.
    #[test]
    fn segment_kernels_are_not_rotated_by_default() {
        use crate::skill::PointSource;
        let config = AugmentConfig::default();
        assert_eq!(config.rotation_deg, 35.0);
        assert_eq!(config.for_source(PointSource::Keypoints).rotation_deg, 35.0);
        assert_eq!(config.for_source(PointSource::KeypointsSegments).rotation_deg, 35.0);
        assert_eq!(config.for_source(PointSource::Segments).rotation_deg, 0.0);
        let both = AugmentConfig { rotate_segments: true, ..config };
        assert_eq!(both.for_source(PointSource::Segments).rotation_deg, 35.0);
    }

    /// A quarter turn moves the top row onto a side column; 0 leaves the patch as it is; the
    /// rotation is seeded per frame and works without the colour transform.
    #[test]
    fn patches_rotate_about_their_centre() {
        let size = 3;
        // Channel 0: a bright top row; channels 1, 2: zero.
        let mut patch = vec![0.0f32; 27];
        patch[..3].copy_from_slice(&[1.0, 1.0, 1.0]);
        let original = patch.clone();
        rotate_patch(&mut patch, size, 0.0);
        assert_eq!(patch, original);
        rotate_patch(&mut patch, size, std::f32::consts::FRAC_PI_2);
        let column: Vec<f32> = (0..3).map(|r| patch[r * 3]).collect();
        let other: Vec<f32> = (0..3).map(|r| patch[r * 3 + 2]).collect();
        let lit = |v: &[f32]| v.iter().all(|x| (x - 1.0).abs() < 1e-5);
        assert!(lit(&column) ^ lit(&other), "a side column is lit: {patch:?}");
        assert!(patch[9..].iter().all(|&x| x == 0.0));
        let config = AugmentConfig { rotation_deg: 90.0, ..AugmentConfig::default() };
        let p = PatchConfig { size, ..PatchConfig::default() };
        let (mut a, mut b, mut c) = (original.clone(), original.clone(), original.clone());
        augment_patches(&mut a, &p, &config, 3, None);
        augment_patches(&mut b, &p, &config, 3, None);
        augment_patches(&mut c, &p, &config, 4, None);
        assert_eq!(a, b);
        assert_ne!(a, original);
        assert_ne!(a, c);
    }
}
