mod common;

use common::scratch_dir;
use vgs_vision::features::{features, FeaturesConfig, KEYPOINTS_FILE, OVERLAY_FILE};
use vgs_vision::SourceOptions;

#[test]
fn writes_one_json_line_per_frame_and_an_overlay_gif() {
    let input = scratch_dir("features-in");
    for i in 0..5u64 {
        common::cluttered_frame(320, 240, 100 + i).save(input.join(format!("{i:03}.png"))).unwrap();
    }
    let out = scratch_dir("features-out").join("nested");
    let config =
        FeaturesConfig { source: SourceOptions { stride: 2, ..SourceOptions::default() }, ..FeaturesConfig::default() };
    let mut reports = Vec::new();
    let summary = features(&input, &config, &out, |p| reports.push(*p)).unwrap();
    assert_eq!(summary.frames, 3);
    assert_eq!(reports.len(), 3);
    assert_eq!(reports.last().unwrap().frames_total, Some(3));
    assert_eq!(reports.iter().map(|p| p.frame_index).collect::<Vec<_>>(), vec![0, 2, 4]);
    let text = std::fs::read_to_string(out.join(KEYPOINTS_FILE)).unwrap();
    let lines: Vec<serde_json::Value> = text.lines().map(|l| serde_json::from_str(l).unwrap()).collect();
    assert_eq!(lines.len(), 3);
    let mut total_points = 0;
    for (line, frame) in lines.iter().zip([0, 2, 4]) {
        assert_eq!(line["frame"], frame);
        let points = line["points"].as_array().unwrap();
        assert_eq!(points.len(), 60);
        assert!(points.iter().all(|p| p.as_array().unwrap().len() == 3));
        let first = points[0].as_array().unwrap();
        assert!(first[0].as_f64().unwrap() > 0.0 && first[0].as_f64().unwrap() < 320.0);
        let segments = line["lines"].as_array().unwrap();
        assert!(!segments.is_empty() && segments.len() <= 40);
        assert!(segments.iter().all(|s| s.as_array().unwrap().len() == 4));
        total_points += points.len();
    }
    assert_eq!(summary.keypoints, total_points);
    let gif = summary.overlay_path.clone().unwrap();
    assert_eq!(gif, out.join(OVERLAY_FILE));
    let frames: Vec<_> = vgs_vision::open(&gif, &SourceOptions::default()).unwrap().collect::<Result<_, _>>().unwrap();
    assert_eq!(frames.len(), 3);
    assert_eq!(frames[0].image.dimensions(), (320, 240));
    // Same input, same output.
    let again = scratch_dir("features-again");
    features(&input, &config, &again, |_| {}).unwrap();
    assert_eq!(std::fs::read_to_string(again.join(KEYPOINTS_FILE)).unwrap(), text);
}

#[test]
fn lines_and_overlay_can_be_switched_off_and_bad_input_fails_cleanly() {
    let input = scratch_dir("features-plain");
    common::cluttered_frame(64, 48, 1).save(input.join("0.png")).unwrap();
    let out = scratch_dir("features-plain-out");
    let config = FeaturesConfig { lines: None, overlay: None, ..FeaturesConfig::default() };
    let summary = features(&input, &config, &out, |_| {}).unwrap();
    assert_eq!(summary.overlay_path, None);
    assert!(!out.join(OVERLAY_FILE).exists());
    let text = std::fs::read_to_string(out.join(KEYPOINTS_FILE)).unwrap();
    assert!(text.contains("\"lines\":[]"), "{text}");
    // A broken frame: an error, and no half-written keypoints.jsonl.
    std::fs::write(input.join("1.png"), b"\x89PNG broken").unwrap();
    let out = scratch_dir("features-broken-out");
    let error = features(&input, &config, &out, |_| {}).unwrap_err();
    assert!(error.to_string().contains("1.png"), "{error}");
    assert_eq!(std::fs::read_dir(&out).unwrap().count(), 0);
}

#[test]
fn the_colour_detector_setting_reaches_the_features_output() {
    // A label-grey square on wood of the same luma: only its hue tells it apart.
    let input = scratch_dir("features-colour");
    let square = image::RgbImage::from_fn(160, 120, |x, y| match (40..110).contains(&x) && (30..90).contains(&y) {
        true => image::Rgb([112, 104, 108]),
        false => image::Rgb([142, 100, 60]),
    });
    square.save(input.join("0.png")).unwrap();
    let mut counts = Vec::new();
    for colour in [false, true] {
        let mut config = FeaturesConfig { lines: None, overlay: None, ..FeaturesConfig::default() };
        config.detector.colour = colour;
        let out = scratch_dir(&format!("features-colour-{colour}"));
        counts.push(features(&input, &config, &out, |_| {}).unwrap().keypoints);
    }
    assert_eq!(counts, vec![0, 4]);
}
