//! Tiny and empty images never panic anywhere.
use image::RgbImage;
use vgs_vision::lines::LineSegment;
use vgs_vision::overlay::{self, AssociationStyle, LabelStyle};
use vgs_vision::{DetectorConfig, Keypoint, KeypointDetector, LineConfig, LineDetector, PatchConfig, PatchExtractor};

#[test]
fn every_stage_accepts_empty_and_tiny_images() {
    let keypoint = Keypoint { x: 0.5, y: 0.5, score: 1.0 };
    for (width, height) in [(0, 0), (1, 1), (0, 5), (7, 3), (17, 17)] {
        let mut image = RgbImage::new(width, height);
        let config = DetectorConfig { max_keypoints: usize::MAX, ..DetectorConfig::default() };
        assert!(KeypointDetector::new(config).unwrap().detect(&image).is_empty());
        assert!(LineDetector::new(LineConfig::default()).unwrap().detect(&image).is_empty());
        let batch = PatchExtractor::new(PatchConfig::default()).unwrap().extract(&image, &[keypoint]);
        assert_eq!(batch.shape(), [1, 3, 32, 32]);
        overlay::draw_keypoints(&mut image, &[keypoint], 4.0, overlay::KEYPOINT_COLOUR);
        overlay::draw_segments(
            &mut image,
            &[LineSegment { x1: 0.0, y1: 0.0, x2: 9.0, y2: 9.0 }],
            2.0,
            overlay::SEGMENT_COLOUR,
        );
        overlay::draw_associations(&mut image, &[vec![[0.0, 0.0], [5.0, 5.0]]], &AssociationStyle::default());
        overlay::draw_label(&mut image, (0, 0), "ok", &LabelStyle::default());
    }
}
