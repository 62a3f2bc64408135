//! Video tests. They need ffmpeg and FAIL (never skip) without it: CI installs ffmpeg.
mod common;

use common::{psnr, scratch_dir, SmoothTexture};
use image::RgbImage;
use vgs_vision::source::{open, FfmpegPaths, SourceFormat, SourceOptions, VideoCodec, VideoWriter, VideoWriterOptions};
use vgs_vision::VisionError;

fn require_ffmpeg() {
    let paths = FfmpegPaths::default();
    assert!(
        paths.ffmpeg_available(),
        "ffmpeg is required by the video tests but `{}` does not run: install it with \
         `apt-get update && apt-get install -y --no-install-recommends ffmpeg`",
        paths.ffmpeg.display()
    );
}

/// 20 frames of a texture drifting by (1.5, 0.7) px per frame.
fn synthetic_frames(count: usize, width: u32, height: u32) -> Vec<RgbImage> {
    let texture = SmoothTexture::new(2024);
    (0..count).map(|i| texture.render(width, height, (1.5 * i as f32, 0.7 * i as f32))).collect()
}

fn encode(path: &std::path::Path, frames: &[RgbImage], options: &VideoWriterOptions) -> VideoCodec {
    let (width, height) = frames[0].dimensions();
    let mut writer = VideoWriter::create(path, width, height, options).unwrap();
    for frame in frames {
        writer.write_frame(frame).unwrap();
    }
    let codec = writer.codec();
    assert_eq!(writer.frames_written(), frames.len());
    writer.finish().unwrap();
    codec
}

#[test]
fn mp4_round_trip_keeps_every_frame_at_30_db_or_better() {
    require_ffmpeg();
    let dir = scratch_dir("video-mp4");
    let path = dir.join("textured.mp4");
    let frames = synthetic_frames(20, 320, 240);
    let codec = encode(&path, &frames, &VideoWriterOptions::default());
    assert_ne!(codec, VideoCodec::Auto);
    // No temporary file is left behind.
    let leftovers: Vec<_> = std::fs::read_dir(&dir).unwrap().filter_map(|e| e.ok()).collect();
    assert_eq!(leftovers.len(), 1, "{leftovers:?}");
    let source = open(&path, &SourceOptions::default()).unwrap();
    assert_eq!(source.format(), SourceFormat::Video);
    assert_eq!(source.frame_count_hint(), Some(20));
    let decoded: Vec<_> = source.collect::<Result<_, _>>().unwrap();
    assert_eq!(decoded.len(), 20);
    for (i, (frame, original)) in decoded.iter().zip(&frames).enumerate() {
        assert_eq!(frame.index, i);
        let quality = psnr(&frame.image, original);
        assert!(quality >= 30.0, "frame {i}: PSNR {quality:.1} dB ({codec:?})");
    }
}

#[test]
fn avi_mjpeg_and_mpeg4_round_trip_with_stride_and_resize() {
    require_ffmpeg();
    let dir = scratch_dir("video-avi");
    let frames = synthetic_frames(9, 160, 120);
    for (name, codec) in [("clip.avi", VideoCodec::Mjpeg), ("clip_mpeg4.mp4", VideoCodec::Mpeg4)] {
        let path = dir.join(name);
        let options = VideoWriterOptions { codec, ..VideoWriterOptions::default() };
        encode(&path, &frames, &options);
        let options = SourceOptions { stride: 4, resize: Some((80, 60)), ..SourceOptions::default() };
        let decoded: Vec<_> = open(&path, &options).unwrap().collect::<Result<_, _>>().unwrap();
        assert_eq!(decoded.iter().map(|f| f.index).collect::<Vec<_>>(), vec![0, 4, 8], "{name}");
        assert!(decoded.iter().all(|f| f.image.dimensions() == (80, 60)));
        let full: Vec<_> = open(&path, &SourceOptions::default()).unwrap().collect::<Result<_, _>>().unwrap();
        assert_eq!(full.len(), 9, "{name}");
        assert!(psnr(&full[4].image, &frames[4]) >= 28.0, "{name}");
    }
}

#[test]
fn truncated_corrupt_and_empty_videos_are_errors_naming_the_file() {
    require_ffmpeg();
    let dir = scratch_dir("video-broken");
    let good = dir.join("good.mp4");
    encode(&good, &synthetic_frames(20, 160, 120), &VideoWriterOptions::default());
    let bytes = std::fs::read(&good).unwrap();
    let cases: Vec<(&str, Vec<u8>)> = vec![
        ("truncated_half.mp4", bytes[..bytes.len() / 2].to_vec()),
        ("truncated_end.mp4", bytes[..bytes.len() - 200].to_vec()),
        ("noise.mp4", (0..50_000u32).map(|i| (i.wrapping_mul(2654435761) >> 13) as u8).collect()),
        ("empty.mp4", Vec::new()),
    ];
    for (name, content) in cases {
        let path = dir.join(name);
        std::fs::write(&path, content).unwrap();
        let outcome: Result<Vec<_>, VisionError> =
            open(&path, &SourceOptions::default()).and_then(|source| source.collect());
        let error = outcome.expect_err(name);
        let message = error.to_string();
        assert!(message.contains(name), "{name}: {message}");
    }
}

#[test]
fn damage_after_the_header_is_an_error_naming_the_frame() {
    require_ffmpeg();
    let dir = scratch_dir("video-faststart");
    let good = dir.join("good.mp4");
    encode(&good, &synthetic_frames(20, 160, 120), &VideoWriterOptions::default());
    // Move the index to the front, so a truncated file still opens and lists 20 frames.
    let front = dir.join("front.mp4");
    let status = std::process::Command::new(FfmpegPaths::default().ffmpeg)
        .args(["-v", "error", "-y", "-i"])
        .arg(&good)
        .args(["-c", "copy", "-movflags", "+faststart"])
        .arg(&front)
        .status()
        .unwrap();
    assert!(status.success());
    let bytes = std::fs::read(&front).unwrap();
    let cut = dir.join("cut.mp4");
    std::fs::write(&cut, &bytes[..bytes.len() * 6 / 10]).unwrap();
    let mut source = open(&cut, &SourceOptions::default()).unwrap();
    assert_eq!(source.frame_count_hint(), Some(20));
    let mut decoded = 0;
    let error = loop {
        match source.next() {
            Some(Ok(_)) => decoded += 1,
            Some(Err(error)) => break error,
            None => panic!("a truncated video ended without an error after {decoded} frames"),
        }
    };
    assert!(decoded < 20);
    let message = error.to_string();
    assert!(matches!(error, VisionError::Ffmpeg { frame: Some(f), .. } if f == decoded), "{message}");
    assert!(message.contains("cut.mp4") && message.contains(&format!("frame {decoded}")), "{message}");
}

#[test]
fn stopping_early_does_not_hang_and_frames_can_be_limited() {
    require_ffmpeg();
    let dir = scratch_dir("video-early");
    let path = dir.join("long.mp4");
    encode(&path, &synthetic_frames(30, 320, 240), &VideoWriterOptions::default());
    let mut source = open(&path, &SourceOptions::default()).unwrap();
    assert!(source.next().unwrap().is_ok());
    drop(source); // kills ffmpeg, which is blocked on a full pipe
    let limited = SourceOptions { max_frames: Some(3), ..SourceOptions::default() };
    assert_eq!(open(&path, &limited).unwrap().count(), 3);
}

#[test]
fn missing_ffmpeg_is_a_clear_error_saying_how_to_install_it() {
    // Runs without ffmpeg too: the programs are pointed at paths that do not exist.
    let dir = scratch_dir("video-missing");
    let path = dir.join("any.mp4");
    std::fs::write(&path, b"whatever").unwrap();
    let nowhere = FfmpegPaths { ffmpeg: "/nonexistent/ffmpeg".into(), ffprobe: "/nonexistent/ffprobe".into() };
    let options = SourceOptions { ffmpeg: nowhere.clone(), ..SourceOptions::default() };
    let error = open(&path, &options).unwrap_err();
    assert!(matches!(error, VisionError::FfmpegMissing { .. }), "{error}");
    let message = error.to_string();
    assert!(message.contains("apt-get install") && message.contains("ffmpeg"), "{message}");
    let writer_options = VideoWriterOptions { ffmpeg: nowhere, ..VideoWriterOptions::default() };
    let error = VideoWriter::create(dir.join("out.mp4"), 64, 48, &writer_options).unwrap_err();
    assert!(matches!(error, VisionError::FfmpegMissing { .. }), "{error}");
    // Odd sizes and missing extensions are refused before ffmpeg runs.
    let error = VideoWriter::create(dir.join("odd.mp4"), 63, 48, &VideoWriterOptions::default());
    assert!(matches!(error, Err(VisionError::InvalidConfig(_))));
    let error = VideoWriter::create(dir.join("no_extension"), 64, 48, &VideoWriterOptions::default());
    assert!(matches!(error, Err(VisionError::InvalidConfig(_))));
}
