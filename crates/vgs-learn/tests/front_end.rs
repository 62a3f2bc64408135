//! The front end: p2l candidates from keypoints onto detected segments
//! (`source = "keypoints+segments"`), and the demo's surface colours.
mod common;

use vgs_geometry::{kernel_error, KernelKind};
use vgs_learn::data::{Demo, FrontEnd, FrontEndConfig};
use vgs_learn::{PointSource, Skill};
use vgs_sim::{Setting, Task};

#[test]
fn p2l_pairs_keypoints_with_segments_and_holds_the_truth_at_the_goal() {
    let mut skill = Skill::builtin("edge").unwrap();
    skill.kernels[0].source = PointSource::KeypointsSegments;
    skill.kernels[0].max_points = 60;
    let video = common::render(Task::Edge, Setting::Default, 1, 20, 640, 480);
    let mut front = FrontEnd::new(&FrontEndConfig::default(), &skill).unwrap();
    let last = video.images.len() - 1;
    let frame = front.frame(&video.images[last]).unwrap().remove(0);
    let n = frame.points.len();
    assert!(n > 60, "keypoints and segment endpoints: {n}");
    // Keypoints come first, then the endpoints of ≤ 30 segments, two each.
    let first_end = frame.candidates.chunks_exact(3).map(|c| c[1] as usize).min().unwrap();
    assert!((n - first_end) % 2 == 0 && (n - first_end) / 2 <= 30, "{first_end} of {n}");
    for (c, idx) in frame.candidates.chunks_exact(3).enumerate() {
        assert!((idx[0] as usize) < first_end && idx[2] == idx[1] + 1 && (idx[1] as usize - first_end) % 2 == 0);
        let points = frame.candidate_points(c);
        let e = kernel_error(KernelKind::P2l, &points).unwrap();
        assert!((e.norm() as f32 - frame.norms[c]).abs() < 1e-3);
    }
    assert!(frame.len() <= first_end * (n - first_end) / 2);
    let correct = (0..frame.len()).filter(|&c| video.correct(last, 0, &frame.candidate_points(c))).count();
    assert!(correct > 0, "no keypoint onto the ruler's edge segment at the goal");
}

/// The demo's surface colours (for the training augmentation's surface randomisation) are
/// the wood table's, fitted on the first frame: brown, and neither the blue cap nor the white
/// pen; a `background` demo's blue fabric is found instead.
#[test]
fn a_demo_knows_its_table_colours() {
    let skill = Skill::builtin("insertion").unwrap();
    let fc = FrontEndConfig::default();
    let fit = |setting, seed| {
        let video = common::render(Task::Insertion, setting, seed, 2, 640, 480);
        let mut front = FrontEnd::new(&fc, &skill).unwrap();
        Demo::from_images(video.images, &mut front, &mut |_| {}).unwrap().surface.centres
    };
    let wood = fit(Setting::Default, 1);
    assert!(wood.len() >= 2, "{wood:?}");
    // Every centre is brown (red > green > blue), far from the cap's blue and the pen's white.
    assert!(wood.iter().all(|c| c[0] > c[1] + 0.08 && c[1] > c[2] + 0.08), "{wood:?}");
    let fabric = fit(Setting::Background, 11);
    assert!(!fabric.is_empty() && fabric.iter().all(|c| c[2] > c[0] + 0.15), "{fabric:?}");
}

/// p2c from keypoints onto detected ellipses (Rim's default): each candidate is a keypoint and five points of
/// one ellipse, its stored error is the kernel's, and on Rim's first frames some candidate is
/// the stylus tip onto the marker's rim.
#[test]
fn p2c_pairs_keypoints_with_ellipses_and_holds_the_truth() {
    let skill = Skill::builtin("rim").unwrap();
    // The built-in Rim kernel: 40 keypoints onto the detected ellipses.
    assert_eq!((skill.kernels[0].source, skill.kernels[0].max_points), (PointSource::KeypointsEllipses, 40));
    let video = common::render(Task::Rim, Setting::Default, 1, 20, 640, 480);
    let mut front = FrontEnd::new(&FrontEndConfig::default(), &skill).unwrap();
    for t in [0, 5] {
        let frame = front.frame(&video.images[t]).unwrap().remove(0);
        let n = frame.points.len();
        let first_conic = frame.candidates.chunks_exact(6).map(|c| c[1] as usize).min().unwrap();
        let ellipses = (n - first_conic) / 5;
        assert!((n - first_conic) % 5 == 0 && (1..=8).contains(&ellipses), "{first_conic} of {n}");
        assert_eq!(frame.len(), first_conic * ellipses, "every keypoint onto every ellipse");
        for (c, idx) in frame.candidates.chunks_exact(6).enumerate() {
            assert!((idx[0] as usize) < first_conic);
            assert!((1..6).all(|k| idx[k] == idx[1] + k as u32 - 1) && (idx[1] as usize - first_conic) % 5 == 0);
            let e = kernel_error(KernelKind::P2c, &frame.candidate_points(c)).unwrap();
            assert!((e.norm() as f32 - frame.norms[c]).abs() < 1e-3);
        }
        let correct = (0..frame.len()).filter(|&c| video.correct(t, 0, &frame.candidate_points(c))).count();
        assert!(correct > 0, "frame {t}: no keypoint onto the rim's ellipse");
    }
}

/// Insertion's l2l kernel keeps plain patches (`KernelSettings::plain_patches`, the default
/// for line kinds) while its p2p kernel's are standardised (the front end's default); a
/// kernel set to plain in a standardising front end gets the plain front end's patches.
#[test]
fn line_kernels_keep_plain_patches() {
    let skill = Skill::builtin("insertion").unwrap();
    assert!(!skill.kernels[0].plain_patches && skill.kernels[1].plain_patches);
    let video = common::render(Task::Insertion, Setting::Default, 1, 2, 320, 240);
    let standardised_config = FrontEndConfig::default();
    assert!(standardised_config.patch.standardise);
    let mut plain_config = FrontEndConfig::default();
    plain_config.patch.standardise = false;
    let standardised = FrontEnd::new(&standardised_config, &skill).unwrap().frame(&video.images[1]).unwrap();
    let plain = FrontEnd::new(&plain_config, &skill).unwrap().frame(&video.images[1]).unwrap();
    assert!(!standardised[1].patches.is_empty());
    assert_eq!(standardised[1].patches, plain[1].patches, "l2l: plain patches");
    assert_eq!(standardised[0].points, plain[0].points);
    assert_ne!(standardised[0].patches, plain[0].patches, "p2p: standardised patches");
    // Turned off for l2l, its patches are standardised too.
    let mut all = skill.clone();
    all.kernels[1].plain_patches = false;
    let both = FrontEnd::new(&standardised_config, &all).unwrap().frame(&video.images[1]).unwrap();
    assert_ne!(both[1].patches, plain[1].patches);
    assert_eq!(both[0].patches, standardised[0].patches);
}

/// Surface masking: the patches show the parts on mid grey, not the table, with the
/// detectors' points unchanged; a new video's table is fitted again (`FrontEnd::new_video`),
/// and a front end that is not told keeps the old table's colours and leaves the new one in.
#[test]
fn surface_masking_hides_the_table_from_the_patches() {
    use vgs_learn::mask::{SurfaceMask, MASKED_GREY};
    use vgs_learn::surface::{SurfaceColours, SURFACE_SHARE};
    let skill = Skill::builtin("insertion").unwrap();
    let mut fc = FrontEndConfig::default();
    fc.patch.standardise = false;
    let plain = fc.clone();
    fc.surface_mask = SurfaceMask::on();
    assert_eq!(
        fc.surface_mask,
        SurfaceMask { enabled: true, distance: 0.12, detect_on_masked: false, detect_on_new_surface: true }
    );
    let wood = common::render(Task::Insertion, Setting::Default, 1, 2, 640, 480);
    let fabric = common::render(Task::Insertion, Setting::Background, 11, 2, 640, 480);
    // Per frame: (patch pixels within 0.12 of `colours`, pixels at the masked grey, pixels).
    let count = |frame: &vgs_learn::data::KernelFrame, colours: &SurfaceColours| {
        let plane = fc.patch.size * fc.patch.size;
        let (mut surface, mut grey, mut all) = (0, 0, 0);
        for patch in frame.patches.chunks_exact(3 * plane) {
            for p in 0..plane {
                let raw: [f32; 3] = std::array::from_fn(|c| patch[c * plane + p] * fc.patch.std[c] + fc.patch.mean[c]);
                // 0.119: a pixel right at the 0.12 edge may round either way through the normalisation.
                surface += usize::from(colours.matching(raw, 0.119).is_some());
                grey += usize::from(raw.iter().zip(MASKED_GREY).all(|(v, g)| (v - g as f32 / 255.0).abs() < 1e-3));
                all += 1;
            }
        }
        (surface, grey, all)
    };
    let wood_colours = SurfaceColours::fit(&wood.images[0], SURFACE_SHARE);
    let fabric_colours = SurfaceColours::fit(&fabric.images[0], SURFACE_SHARE);
    let mut front = FrontEnd::new(&fc, &skill).unwrap();
    front.frame(&wood.images[0]).unwrap(); // fits the colours
    let masked = front.frame(&wood.images[1]).unwrap().remove(0);
    let unmasked = FrontEnd::new(&plain, &skill).unwrap().frame(&wood.images[1]).unwrap().remove(0);
    assert_eq!(masked.points, unmasked.points);
    assert_eq!(masked.candidates, unmasked.candidates);
    let (surface, grey, all) = count(&masked, &wood_colours);
    assert_eq!(surface, 0, "table pixels left in the patches");
    assert!(grey > all / 5 && grey < all * 19 / 20, "{grey} of {all} masked");
    let (surface_before, _, _) = count(&unmasked, &wood_colours);
    assert!(surface_before > all / 5, "{surface_before} of {all}: the table filled the patches");
    // The same front end on a new video, not told: the fabric stays.
    let stale = front.frame(&fabric.images[1]).unwrap().remove(0);
    assert!(count(&stale, &fabric_colours).0 > all / 10);
    front.new_video();
    front.frame(&fabric.images[0]).unwrap();
    let fresh = front.frame(&fabric.images[1]).unwrap().remove(0);
    assert_eq!(count(&fresh, &fabric_colours).0, 0);
    // A distance that is not a distance is refused.
    for distance in [f32::NAN, -0.1, f32::INFINITY] {
        let bad = FrontEndConfig { surface_mask: SurfaceMask { distance, ..SurfaceMask::on() }, ..fc.clone() };
        assert!(FrontEnd::new(&bad, &skill).is_err(), "{distance}");
    }
}

/// The surface check in the front end: told the demo's wood, a skill with masked members
/// marks a video on the demo's table as such and one on grey tiles as new; on the tiles the
/// detectors then see the frame masked by the detection rule (`detect_on_new_surface`), so
/// the tiles' corners give no keypoints and the part's do. Without masked members, or without
/// the demo's colours, nothing is checked.
#[test]
fn a_new_table_is_found_and_detected_on_masked() {
    use vgs_learn::surface::{SurfaceColours, SURFACE_SHARE};
    let part = |image: &mut image::RgbImage| {
        for v in 100..140 {
            for u in 140..180 {
                image.put_pixel(u, v, image::Rgb([200, 40, 40]));
            }
        }
    };
    let mut wood = image::RgbImage::from_pixel(320, 240, image::Rgb([140, 95, 55]));
    part(&mut wood);
    // Dark square tiles on a light ground (four corners each).
    let mut tiles = image::RgbImage::from_fn(320, 240, |u, v| match (u % 40 < 20, v % 40 < 20) {
        (true, true) => image::Rgb([90, 84, 77]),
        _ => image::Rgb([204, 198, 184]),
    });
    part(&mut tiles);
    let mut skill = Skill::builtin("sorting").unwrap();
    skill.kernels[0].masked_members = 1;
    let on_part = |frame: &vgs_learn::data::KernelFrame| {
        frame.points.iter().filter(|p| (136.0..184.0).contains(&p.x) && (96.0..144.0).contains(&p.y)).count()
    };
    let frame_of = |skill: &Skill, config: &FrontEndConfig, demo: Option<SurfaceColours>, image| {
        let mut front = FrontEnd::new(config, skill).unwrap();
        front.set_demo_surface(demo);
        let frame = front.frame(image).unwrap().remove(0);
        (front.surface_is_new(), frame)
    };
    let demo = Some(SurfaceColours::fit(&wood, SURFACE_SHARE));
    let config = FrontEndConfig::default();
    let (check, frame) = frame_of(&skill, &config, demo.clone(), &wood);
    assert_eq!((check, frame.new_surface), (Some(false), false));
    let (check, frame) = frame_of(&skill, &config, demo.clone(), &tiles);
    assert_eq!((check, frame.new_surface), (Some(true), true));
    assert!(!frame.points.is_empty() && on_part(&frame) == frame.points.len(), "{:?}", frame.points);
    // The detectors on the frame as it is find the tiles' corners too.
    let mut as_is = config.clone();
    as_is.surface_mask.detect_on_new_surface = false;
    let (_, frame) = frame_of(&skill, &as_is, demo.clone(), &tiles);
    assert!(frame.new_surface && frame.points.len() > on_part(&frame) + 10, "{}", frame.points.len());
    // No check without the demo's colours or without masked members.
    let (check, frame) = frame_of(&skill, &config, None, &tiles);
    assert_eq!((check, frame.new_surface), (None, false));
    let (check, frame) = frame_of(&Skill::builtin("screw").unwrap(), &config, demo, &tiles);
    assert_eq!((check, frame.new_surface), (None, false));
}
