use image::{Rgb, RgbImage};
use vgs_vision::patches::{PatchBatch, PatchConfig, PatchExtractor, IMAGENET_MEAN, IMAGENET_STD, STANDARDISE_FLOOR};
use vgs_vision::Keypoint;

fn keypoint(x: f32, y: f32) -> Keypoint {
    Keypoint { x, y, score: 1.0 }
}

/// Pixel (x, y) has colour (x, y, x + y) (mod 256) — every value tells where it came from.
fn coordinate_image() -> RgbImage {
    RgbImage::from_fn(100, 80, |x, y| Rgb([x as u8, y as u8, (x + y) as u8]))
}

fn normalised(value: u8, channel: usize) -> f32 {
    (value as f32 / 255.0 - IMAGENET_MEAN[channel]) / IMAGENET_STD[channel]
}

#[test]
fn batch_has_the_tensor_shape_and_channel_major_layout() {
    let image = coordinate_image();
    let extractor = PatchExtractor::new(PatchConfig::default()).unwrap();
    let keypoints = [keypoint(50.5, 40.5), keypoint(30.2, 20.9), keypoint(70.0, 60.0)];
    let batch = extractor.extract(&image, &keypoints);
    assert_eq!(batch.shape(), [3, 3, 32, 32]);
    assert_eq!(batch.data.len(), 3 * 3 * 32 * 32);
    assert_eq!(batch.patch_len(), 3072);
    // The keypoint's pixel sits at (S/2, S/2); patch n, channel c, row r, column q is
    // image pixel (floor(x) − 16 + q, floor(y) − 16 + r).
    for (n, k) in keypoints.iter().enumerate() {
        let (px, py) = (k.x.floor() as u32, k.y.floor() as u32);
        for (row, column) in [(16usize, 16usize), (0, 0), (31, 31), (5, 27)] {
            let (ix, iy) = (px + column as u32 - 16, py + row as u32 - 16);
            let pixel = image.get_pixel(ix, iy).0;
            for (c, &value) in pixel.iter().enumerate() {
                let expected = normalised(value, c);
                let got = batch.get(n, c, row, column).unwrap();
                assert!((got - expected).abs() < 1e-6, "n {n} c {c} ({row}, {column})");
                let flat = ((n * 3 + c) * 32 + row) * 32 + column;
                assert_eq!(batch.data[flat], got);
            }
        }
    }
    assert_eq!(batch.patch(2).unwrap().len(), 3072);
    assert!(batch.patch(3).is_none());
    assert!(batch.get(0, 3, 0, 0).is_none());
}

#[test]
fn pixels_outside_the_image_are_zero_after_normalisation() {
    let image = RgbImage::from_pixel(100, 80, Rgb([255, 255, 255]));
    let extractor = PatchExtractor::new(PatchConfig::default()).unwrap();
    // Top-left corner keypoint: patch rows/columns 0..14 fall outside (pixel 2 sits at 16).
    let batch = extractor.extract(&image, &[keypoint(2.5, 3.5), keypoint(99.9, 79.9)]);
    for c in 0..3 {
        let white = normalised(255, c);
        for row in 0..32 {
            for column in 0..32 {
                let inside = column >= 14 && row >= 13;
                let value = batch.get(0, c, row, column).unwrap();
                if inside {
                    assert_eq!(value, white, "({row}, {column}) inside");
                } else {
                    assert_eq!(value, 0.0, "({row}, {column}) outside");
                }
                // Bottom-right keypoint at pixel (99, 79): columns/rows > 16 are outside.
                let inside = column <= 16 && row <= 16;
                let value = batch.get(1, c, row, column).unwrap();
                assert_eq!(value, if inside { white } else { 0.0 });
            }
        }
    }
    // A keypoint far outside gives an all-zero patch, a NaN one too.
    let batch = extractor.extract(&image, &[keypoint(-500.0, 10.0), keypoint(f32::NAN, 3.0)]);
    assert!(batch.data.iter().all(|&v| v == 0.0));
}

#[test]
fn odd_sizes_custom_normalisation_and_buffer_reuse() {
    let image = coordinate_image();
    let config = PatchConfig { size: 5, mean: [0.0; 3], std: [1.0; 3], centre: false, standardise: false };
    let extractor = PatchExtractor::new(config).unwrap();
    let mut batch = PatchBatch::default();
    extractor.extract_into(&image, &[keypoint(10.5, 20.5)], &mut batch);
    assert_eq!(batch.shape(), [1, 3, 5, 5]);
    // Odd size: the keypoint's pixel is the exact centre (2, 2).
    assert_eq!(batch.get(0, 0, 2, 2).unwrap(), 10.0 / 255.0);
    assert_eq!(batch.get(0, 1, 2, 2).unwrap(), 20.0 / 255.0);
    assert_eq!(batch.get(0, 0, 0, 0).unwrap(), 8.0 / 255.0);
    extractor.extract_into(&image, &[], &mut batch);
    assert_eq!(batch.shape(), [0, 3, 5, 5]);
    assert!(batch.data.is_empty());
    assert!(PatchExtractor::new(PatchConfig { size: 0, ..PatchConfig::default() }).is_err());
    let bad_std = PatchConfig { std: [1.0, 0.0, 1.0], ..PatchConfig::default() };
    assert!(PatchExtractor::new(bad_std).is_err());
}

/// `centre` subtracts each channel's mean over the patch's pixels inside the image; the pixels
/// outside stay 0.
#[test]
fn centred_patches_have_zero_mean_inside_the_image() {
    let image = coordinate_image();
    let config = PatchConfig { size: 5, mean: [0.0; 3], std: [1.0; 3], centre: true, standardise: false };
    let extractor = PatchExtractor::new(config).unwrap();
    // Inside: columns 8..=12, rows 18..=22; red is x / 255, green y / 255.
    let batch = extractor.extract(&image, &[keypoint(10.5, 20.5), keypoint(1.0, 1.0)]);
    for i in 0..5 {
        assert!((batch.get(0, 0, 0, i).unwrap() - (i as f32 - 2.0) / 255.0).abs() < 1e-6);
        assert!((batch.get(0, 1, i, 0).unwrap() - (i as f32 - 2.0) / 255.0).abs() < 1e-6);
    }
    // At the corner only columns / rows 0..=3 are inside (mean 1.5); the first column and
    // row of the patch lie outside.
    assert_eq!(batch.get(1, 0, 2, 0).unwrap(), 0.0);
    assert_eq!(batch.get(1, 1, 0, 2).unwrap(), 0.0);
    assert!((batch.get(1, 0, 2, 1).unwrap() + 1.5 / 255.0).abs() < 1e-6);
    assert!((batch.get(1, 1, 4, 2).unwrap() - 1.5 / 255.0).abs() < 1e-6);
    // At (98, 40) columns 96..=99 are inside (red mean 97.5 / 255) and the last one is out;
    // all rows are in (green mean 40 / 255).
    let edge = extractor.extract(&image, &[keypoint(98.0, 40.0)]);
    assert_eq!(edge.get(0, 0, 2, 4).unwrap(), 0.0);
    assert!((edge.get(0, 0, 2, 0).unwrap() + 1.5 / 255.0).abs() < 1e-6);
    assert!((edge.get(0, 1, 0, 1).unwrap() + 2.0 / 255.0).abs() < 1e-6);
    assert!((edge.get(0, 1, 4, 3).unwrap() - 2.0 / 255.0).abs() < 1e-6);
    let inside: f32 = (0..3)
        .map(|c| {
            (1..5).flat_map(|r| (1..5).map(move |x| (r, x))).map(|(r, x)| batch.get(1, c, r, x).unwrap()).sum::<f32>()
        })
        .sum();
    assert!(inside.abs() < 1e-5, "{inside}");
}

/// `standardise` centres each channel and divides it by its standard deviation plus the
/// floor, over the pixels inside the image.
#[test]
fn standardised_patches_have_unit_contrast_up_to_the_floor() {
    let image = coordinate_image();
    // std 0.01: one grey level is 0.392 normalised units.
    let config = PatchConfig { size: 5, mean: [0.0; 3], std: [0.01; 3], centre: false, standardise: true };
    let extractor = PatchExtractor::new(config).unwrap();
    let batch = extractor.extract(&image, &[keypoint(10.5, 20.5), keypoint(1.0, 1.0)]);
    let step = 1.0 / 255.0 / 0.01;
    // Red steps by one level per column: standard deviation √2 levels over the 5 × 5 patch.
    let factor = 1.0 / (2f32.sqrt() * step + STANDARDISE_FLOOR);
    for i in 0..5 {
        let want = (i as f32 - 2.0) * step * factor;
        assert!((batch.get(0, 0, 0, i).unwrap() - want).abs() < 1e-5, "column {i}");
        assert!((batch.get(0, 1, i, 3).unwrap() - want).abs() < 1e-5, "row {i}");
    }
    // Each channel's mean is 0 and its standard deviation σ/(σ + floor), here over the 4 × 4
    // pixels of the corner patch that lie inside the image (σ = √1.25 levels).
    for c in 0..3 {
        let values: Vec<f32> =
            (1..5).flat_map(|r| (1..5).map(move |x| (r, x))).map(|(r, x)| batch.get(1, c, r, x).unwrap()).collect();
        let mean = values.iter().sum::<f32>() / 16.0;
        let sd = (values.iter().map(|v| (v - mean) * (v - mean)).sum::<f32>() / 16.0).sqrt();
        let sigma = if c == 2 { 2.5f32.sqrt() } else { 1.25f32.sqrt() } * step;
        assert!(mean.abs() < 1e-5, "channel {c}: mean {mean}");
        assert!((sd - sigma / (sigma + STANDARDISE_FLOOR)).abs() < 1e-4, "channel {c}: sd {sd}");
        assert_eq!(batch.get(1, c, 0, 2).unwrap(), 0.0);
    }
}
