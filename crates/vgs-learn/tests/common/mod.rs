//! Shared by the tests and examples: rendered demos and their correctness test, vgs-eval's
//! judge (each point in its role's region of the label map within `tolerance_px`,
//! interchangeable roles in either order, line roles' direction, hidden conic nodes on the
//! projected conic), the same test as `vgs learn` / `vgs infer` on a `vgs sim` directory.
#![allow(dead_code)]

use image::RgbImage;
use vgs_eval::{KernelJudge, RegionMap};
use vgs_geometry::{KernelKind, Point2};
use vgs_sim::{build_scene, Demonstrator, SceneOptions, SceneSpec, Setting, Task};

/// The examples' held-out human scenes (`HELDOUT=1`): scene seeds 31 and 32, the CLI checks'
/// seeds (other hands, sleeves and caps than the protocol's), on random-target, background
/// and camera.
pub fn heldout_videos() -> Vec<(Setting, Vec<u64>)> {
    [Setting::RandomTarget, Setting::Background, Setting::Camera].into_iter().map(|s| (s, vec![31, 32])).collect()
}

/// One rendered video: frames and, per frame, the label map.
pub struct Rendered {
    pub images: Vec<RgbImage>,
    pub labels: Vec<Vec<u8>>,
    pub width: u32,
    pub height: u32,
    /// Per kernel of the scene: its kind and the label of each of its roles (role order), for
    /// its roles first and then for each of its equally correct alternatives.
    pub kernels: Vec<(KernelKind, Vec<Vec<u8>>)>,
    pub tolerance_px: f64,
    /// Per frame, each line role's label and projected segment (the direction test).
    pub lines: Vec<Vec<(u8, [Point2<f64>; 2])>>,
    /// Per frame, each conic role's label and projected conic (hidden nodes near the curve
    /// count, vgs-eval's `conic_node_agrees`).
    pub conics: Vec<Vec<(u8, vgs_geometry::Conic)>>,
    /// Per kernel, vgs-eval's judge with the alternatives and without them (built once).
    judges: Vec<Option<(KernelJudge, KernelJudge)>>,
}

pub fn render(task: Task, setting: Setting, seed: u64, frames: u32, width: u32, height: u32) -> Rendered {
    render_by(task, Demonstrator::Human, setting, seed, frames, width, height)
}

pub fn render_by(
    task: Task,
    demonstrator: Demonstrator,
    setting: Setting,
    seed: u64,
    frames: u32,
    width: u32,
    height: u32,
) -> Rendered {
    let spec = SceneSpec { frames, width, height, ..SceneSpec::new(task, demonstrator, setting, seed) };
    let scene = build_scene(&spec, &SceneOptions::default()).unwrap();
    let mut images = Vec::new();
    let mut labels = Vec::new();
    let mut lines = Vec::new();
    let mut conics = Vec::new();
    for f in 0..frames {
        let r = scene.render(f);
        labels.push(r.label.clone());
        // The frame's truth and vgs-eval's readers of it, as `vgs learn` / `vgs infer` do.
        let truth = vgs_sim::truth::frame_truth(&scene, f, &r);
        let label_of = |name: &str| scene.roles.iter().find(|role| role.name == name).map(|role| role.label);
        lines.push(vgs_eval::correct::line_segments(&truth, label_of));
        conics.push(vgs_eval::correct::role_conics(&truth, label_of));
        images.push(RgbImage::from_raw(r.width, r.height, r.rgb).unwrap());
    }
    let kernels: Vec<(KernelKind, Vec<Vec<u8>>)> = scene
        .kernels
        .iter()
        .map(|k| {
            let labels_of = |names: &[String]| -> Vec<u8> {
                names.iter().map(|name| scene.roles.iter().find(|r| &r.name == name).unwrap().label).collect()
            };
            let tuples = std::iter::once(&k.roles).chain(&k.alternatives).map(|names| labels_of(names)).collect();
            (k.kind, tuples)
        })
        .collect();
    let judges = kernels
        .iter()
        .map(|(kind, tuples)| {
            let strict = KernelJudge::new(*kind, tuples.first()?).ok()?;
            let mut all = strict.clone();
            for alternative in &tuples[1..] {
                all.add_alternative(alternative).ok()?;
            }
            Some((all, strict))
        })
        .collect();
    Rendered { images, labels, width, height, kernels, tolerance_px: scene.tolerance_px, lines, conics, judges }
}

impl Rendered {
    /// Whether point `p` is within `tolerance_px` of a pixel (as its unit square) labelled
    /// `label` on frame `frame` (vgs-eval's region test; never for label 0).
    pub fn near_label(&self, frame: usize, p: &Point2<f64>, label: u8) -> bool {
        self.regions(frame).is_some_and(|regions| regions.in_region(*p, label))
    }

    /// Frame `frame`'s region map (vgs-eval's), `None` past the last frame.
    fn regions(&self, frame: usize) -> Option<RegionMap<'_>> {
        RegionMap::new(self.labels.get(frame)?, self.width, self.height, self.tolerance_px).ok()
    }

    /// The correctness test of kernel `kernel` on `frame` (its roles or one of its
    /// alternatives): vgs-eval's [`KernelJudge::is_correct_with_shapes`], with the frame's
    /// line-role segments and conic-role conics, as `vgs learn` / `vgs infer` judge.
    pub fn correct(&self, frame: usize, kernel: usize, points: &[Point2<f64>]) -> bool {
        self.correct_by(frame, kernel, points, false)
    }

    fn correct_by(&self, frame: usize, kernel: usize, points: &[Point2<f64>], strict: bool) -> bool {
        let judge = self.judges.get(kernel).and_then(Option::as_ref).map(|(all, only)| if strict { only } else { all });
        let (Some(judge), Some(regions)) = (judge, self.regions(frame)) else { return false };
        judge.is_correct_with_shapes(&regions, points, &self.lines[frame], &self.conics[frame]).unwrap_or(false)
    }
}

impl Rendered {
    /// Which of kernel `kernel`'s roles the association's points touch on `frame`: one flag per
    /// role, set when all nodes of some role of the association fall in that role's region.
    /// A diagnostic for wrong top-1s (is it the object end or the target end that is off?).
    /// Role `r` counts as touched when it is touched for the roles or for any alternative.
    /// Region test only (no line direction, no conic leniency), so on Rim's goal frames a
    /// correct association may show its rim untouched; any role of the kernel may touch `r`
    /// (a p2c point lying on the rim touches the rim's role).
    pub fn roles_hit(&self, frame: usize, kernel: usize, points: &[Point2<f64>]) -> Vec<bool> {
        let Some((kind, tuples)) = self.kernels.get(kernel) else { return vec![] };
        let spec = kind.spec();
        let roles = tuples.first().map_or(0, Vec::len);
        if points.len() != spec.node_count() {
            return vec![false; roles];
        }
        (0..roles)
            .map(|r| {
                tuples.iter().any(|labels| {
                    spec.roles
                        .iter()
                        .any(|role| role.nodes.iter().all(|&n| self.near_label(frame, &points[n], labels[r])))
                })
            })
            .collect()
    }

    /// [`Rendered::correct`] with the kernel's roles only (no alternatives): the strict test.
    pub fn correct_strict(&self, frame: usize, kernel: usize, points: &[Point2<f64>]) -> bool {
        self.correct_by(frame, kernel, points, true)
    }
}

/// A `width`×`height` image of seeded random 8×8 colour blocks (xorshift): corners and edges
/// everywhere, so the detector finds N keypoints for any N the tests and benches use.
pub fn colour_blocks(width: u32, height: u32) -> RgbImage {
    let (columns, rows) = (width.div_ceil(8), height.div_ceil(8));
    let mut x: u64 = 0x2545_F491_4F6C_DD1D;
    let colours: Vec<[u8; 3]> = (0..columns * rows)
        .map(|_| {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            [(x & 255) as u8, (x >> 8) as u8, (x >> 16) as u8]
        })
        .collect();
    RgbImage::from_fn(width, height, |u, v| image::Rgb(colours[((v / 8) * columns + u / 8) as usize]))
}

/// The examples' `P2LSEG=N` knob: p2l kernels take N keypoints onto the detected segments
/// (`source = "keypoints+segments"`); and `P2CELL=N`: p2c kernels take N keypoints onto the
/// detected ellipses (`source = "keypoints+ellipses"`).
pub fn feature_sources_from_knobs(skill: &mut vgs_learn::Skill) {
    let knobs = [
        ("P2LSEG", KernelKind::P2l, vgs_learn::PointSource::KeypointsSegments),
        ("P2CELL", KernelKind::P2c, vgs_learn::PointSource::KeypointsEllipses),
    ];
    for (knob, kind, source) in knobs {
        if let Some(n) = std::env::var(knob).ok().and_then(|s| s.parse().ok()) {
            for k in skill.kernels.iter_mut().filter(|k| k.kind == kind) {
                k.source = source;
                k.max_points = n;
            }
        }
    }
    // ORIENT=0 / ORIENT=1: segment endpoints' patches turned to their segment (all kernels).
    if let Some(on) = std::env::var("ORIENT").ok().and_then(|s| s.parse::<u8>().ok()) {
        skill.kernels.iter_mut().for_each(|k| k.oriented_segment_patches = on == 1);
    }
}

/// The examples' front-end knobs on the default settings: `PATCH=S` (patch side), `NMS=r` (the
/// keypoint detector's non-maximum suppression radius, pixels; default 8), `CENTREPATCH=1`
/// (each patch's own per-channel mean subtracted, `vgs_vision::PatchConfig::centre`),
/// `LCNPATCH=0` / `LCNPATCH=1` (patches standardised per channel or not,
/// `PatchConfig::standardise`; on by default since session 9) and
/// `ELLROBUST=1` (the ellipse detector's occlusion steps, `EllipseConfig::occlusion_robust`) and
/// `SURFMASK=d` / `SURFDETECT=1` (surface masking at colour distance `d`, `0` = off;
/// detectors on the masked frame; `vgs_learn::mask`).
pub fn front_end_from_knobs() -> vgs_learn::FrontEndConfig {
    let mut config = vgs_learn::FrontEndConfig::default();
    config.patch.size = env("PATCH", config.patch.size);
    config.detector.nms_radius = env("NMS", config.detector.nms_radius);
    if std::env::var("CENTREPATCH").is_ok() {
        // Session 8's mean-only centring, without the standardisation.
        (config.patch.centre, config.patch.standardise) = (true, false);
    }
    if let Some(on) = std::env::var("LCNPATCH").ok().and_then(|s| s.parse::<u8>().ok()) {
        config.patch.standardise = on == 1;
    }
    if std::env::var("ELLROBUST").is_ok() {
        config.ellipses = vgs_vision::EllipseConfig::occlusion_robust();
    }
    // SURFMASK=d: surface masking at colour distance d; SURFMASK=0: off; SURFDETECT=1: the
    // detectors run on the masked frame (`vgs_learn::mask`).
    if let Some(distance) = std::env::var("SURFMASK").ok().and_then(|s| s.parse::<f32>().ok()) {
        config.surface_mask = match distance > 0.0 {
            true => vgs_learn::mask::SurfaceMask { distance, ..vgs_learn::mask::SurfaceMask::on() },
            false => vgs_learn::mask::SurfaceMask::off(),
        };
    }
    // COLOUR=1: keypoints detected on colour (luma and opponent channels), `DetectorConfig::colour`;
    // COLOURTRACK=1: the trainer's KLT on colour, `FrontEndConfig::colour_tracking`.
    if let Some(on) = std::env::var("COLOUR").ok().and_then(|s| s.parse::<u8>().ok()) {
        config.detector.colour = on == 1;
    }
    if let Some(on) = std::env::var("COLOURTRACK").ok().and_then(|s| s.parse::<u8>().ok()) {
        config.colour_tracking = on == 1;
    }
    if std::env::var("SURFDETECT").is_ok_and(|v| v == "1") {
        config.surface_mask.detect_on_masked = true;
    }
    // NEWDETECT=0: detectors on the frame as it is on new surfaces too,
    // `SurfaceMask::detect_on_new_surface`.
    if std::env::var("NEWDETECT").is_ok_and(|v| v == "0") {
        config.surface_mask.detect_on_new_surface = false;
    }
    config
}

/// The examples' network-size knobs on `config`: `WIDTH=w` (node state, message, latent and
/// score-head widths), `CONV=a,b,c` (the encoder's output channels per layer) and `ROUNDS=T`.
pub fn model_from_knobs(config: &mut vgs_model::ModelConfig) {
    if let Some(w) = std::env::var("WIDTH").ok().and_then(|s| s.parse().ok()) {
        (config.hidden, config.message, config.latent, config.score_hidden) = (w, w, w, w);
    }
    if let Ok(list) = std::env::var("CONV") {
        if let Ok(channels) = list.split(',').map(str::parse).collect::<Result<Vec<usize>, _>>() {
            config.conv_channels = channels;
        }
    }
    config.rounds = env("ROUNDS", config.rounds);
}

/// An environment knob of the examples: `k` parsed, or `d` when unset or unparsable.
pub fn env<T: std::str::FromStr>(k: &str, d: T) -> T {
    std::env::var(k).ok().and_then(|s| s.parse().ok()).unwrap_or(d)
}
