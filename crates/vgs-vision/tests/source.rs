mod common;

use common::scratch_dir;
use image::{Rgb, RgbImage};
use vgs_vision::source::{open, SourceFormat, SourceOptions};
use vgs_vision::VisionError;

/// A 40×30 image whose every pixel is `(value, 255 − value, 7)`.
fn solid(value: u8) -> RgbImage {
    RgbImage::from_pixel(40, 30, Rgb([value, 255 - value, 7]))
}

#[test]
fn frame_directory_is_sorted_by_name_and_skips_other_files() {
    let dir = scratch_dir("dir-sorted");
    // Natural order: 2 < 10 < 100; mixed formats; non-image files and subdirectories skipped.
    solid(10).save(dir.join("frame_10.png")).unwrap();
    solid(2).save(dir.join("frame_2.png")).unwrap();
    solid(100).save(dir.join("frame_100.jpg")).unwrap();
    image::DynamicImage::ImageRgb8(solid(50)).into_luma8().save(dir.join("frame_50.pgm")).unwrap();
    std::fs::write(dir.join("notes.txt"), "not a frame").unwrap();
    std::fs::write(dir.join(".hidden.png"), "not a frame either").unwrap();
    std::fs::create_dir(dir.join("sub.png")).unwrap();
    let source = open(&dir, &SourceOptions::default()).unwrap();
    assert_eq!(source.format(), SourceFormat::Directory);
    assert_eq!(source.frame_count_hint(), Some(4));
    let frames: Vec<_> = source.collect::<Result<_, _>>().unwrap();
    let indices: Vec<usize> = frames.iter().map(|f| f.index).collect();
    assert_eq!(indices, vec![0, 1, 2, 3]);
    let reds: Vec<u8> = frames.iter().map(|f| f.image.get_pixel(5, 5).0[0]).collect();
    assert_eq!(reds[0], 2);
    assert_eq!(reds[1], 10);
    assert!((140..=175).contains(&reds[2]), "grey PGM frame: {}", reds[2]);
    assert!((reds[3] as i32 - 100).abs() <= 3, "JPEG frame: {}", reds[3]);
    // The grey frame comes out as RGB with equal channels.
    let grey = frames[2].image.get_pixel(5, 5).0;
    assert_eq!(grey[0], grey[1]);
}

#[test]
fn stride_resize_and_frame_limit() {
    let dir = scratch_dir("dir-stride");
    for i in 0..10u8 {
        solid(i * 20).save(dir.join(format!("f{i:02}.png"))).unwrap();
    }
    let options = SourceOptions { stride: 3, resize: Some((20, 16)), ..SourceOptions::default() };
    let source = open(&dir, &options).unwrap();
    assert_eq!(source.frame_count_hint(), Some(4));
    let frames: Vec<_> = source.collect::<Result<_, _>>().unwrap();
    assert_eq!(frames.iter().map(|f| f.index).collect::<Vec<_>>(), vec![0, 3, 6, 9]);
    assert!(frames.iter().all(|f| f.image.dimensions() == (20, 16)));
    assert_eq!(frames[1].image.get_pixel(3, 3).0[0], 60);
    let limited = SourceOptions { max_frames: Some(2), ..options.clone() };
    assert_eq!(open(&dir, &limited).unwrap().count(), 2);
    let zero = SourceOptions { stride: 0, ..SourceOptions::default() };
    assert!(matches!(open(&dir, &zero), Err(VisionError::InvalidConfig(_))));
}

#[test]
fn empty_directory_and_missing_path_are_clear_errors() {
    let dir = scratch_dir("dir-empty");
    std::fs::write(dir.join("readme.md"), "nothing").unwrap();
    let error = open(&dir, &SourceOptions::default()).unwrap_err();
    assert!(matches!(error, VisionError::NoFrames { .. }));
    assert!(error.to_string().contains("dir-empty"), "{error}");
    let error = open(dir.join("missing.mp4"), &SourceOptions::default()).unwrap_err();
    assert!(matches!(error, VisionError::Io { .. }));
    assert!(error.to_string().contains("missing.mp4"), "{error}");
}

#[test]
fn truncated_png_is_an_error_naming_the_file_and_frame() {
    let dir = scratch_dir("dir-truncated");
    solid(1).save(dir.join("a_0.png")).unwrap();
    common::cluttered_frame(64, 48, 1).save(dir.join("a_1.png")).unwrap();
    let bytes = std::fs::read(dir.join("a_1.png")).unwrap();
    std::fs::write(dir.join("a_1.png"), &bytes[..bytes.len() / 2]).unwrap();
    solid(3).save(dir.join("a_2.png")).unwrap();
    let mut source = open(&dir, &SourceOptions::default()).unwrap();
    assert!(source.next().unwrap().is_ok());
    let error = source.next().unwrap().unwrap_err();
    let message = error.to_string();
    assert!(matches!(error, VisionError::Decode { frame: 1, .. }), "{message}");
    assert!(message.contains("a_1.png") && message.contains("frame 1"), "{message}");
    // The stream ends after the error.
    assert!(source.next().is_none());
}

#[test]
fn frames_of_different_sizes_need_a_resize() {
    let dir = scratch_dir("dir-sizes");
    solid(1).save(dir.join("0.png")).unwrap();
    RgbImage::new(20, 20).save(dir.join("1.png")).unwrap();
    let results: Vec<_> = open(&dir, &SourceOptions::default()).unwrap().collect();
    assert_eq!(results.len(), 2);
    let error = results[1].as_ref().unwrap_err();
    assert!(matches!(error, VisionError::FrameSizeChanged { frame: 1, .. }), "{error}");
    let resized = SourceOptions { resize: Some((10, 10)), ..SourceOptions::default() };
    assert_eq!(open(&dir, &resized).unwrap().filter(|r| r.is_ok()).count(), 2);
}

#[test]
fn gif_round_trips_through_the_overlay_writer() {
    let dir = scratch_dir("gif");
    let path = dir.join("anim.gif");
    let mut writer = vgs_vision::overlay::GifWriter::create(&path, 50).unwrap();
    let colours = [[255, 0, 0], [0, 255, 0], [0, 0, 255], [250, 250, 250], [20, 20, 20]];
    for colour in colours {
        writer.add_frame(&RgbImage::from_pixel(32, 24, Rgb(colour))).unwrap();
    }
    writer.finish().unwrap();
    let source = open(&path, &SourceOptions::default()).unwrap();
    assert_eq!(source.format(), SourceFormat::Gif);
    let frames: Vec<_> = source.collect::<Result<_, _>>().unwrap();
    assert_eq!(frames.len(), colours.len());
    for (frame, colour) in frames.iter().zip(colours) {
        assert_eq!(frame.image.dimensions(), (32, 24));
        let got = frame.image.get_pixel(10, 10).0;
        for c in 0..3 {
            assert!((got[c] as i32 - colour[c] as i32).abs() <= 8, "{got:?} vs {colour:?}");
        }
    }
    // Truncated GIF: an error naming the file, never a panic.
    let bytes = std::fs::read(&path).unwrap();
    let broken = dir.join("broken.gif");
    std::fs::write(&broken, &bytes[..bytes.len() * 2 / 3]).unwrap();
    let outcome: Result<Vec<_>, _> = open(&broken, &SourceOptions::default()).and_then(|s| s.collect());
    let error = outcome.unwrap_err();
    assert!(error.to_string().contains("broken.gif"), "{error}");
    // Not a GIF at all.
    std::fs::write(dir.join("empty.gif"), b"").unwrap();
    let error = open(dir.join("empty.gif"), &SourceOptions::default()).unwrap_err();
    assert!(error.to_string().contains("empty.gif"), "{error}");
}
