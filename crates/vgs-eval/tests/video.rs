//! The video path: a rendered demonstration survives MP4 encoding and decoding. Needs ffmpeg
//! and FAILS (never skips) without it.

use vgs_eval::round_trip;
use vgs_sim::{build_scene, Demonstrator, SceneOptions, SceneSpec, Setting, Task};
use vgs_vision::source::{FfmpegPaths, VideoWriterOptions};

#[test]
fn a_rendered_demo_survives_mp4_at_30_db_or_better() {
    let ffmpeg = FfmpegPaths::default();
    assert!(
        ffmpeg.ffmpeg_available(),
        "the video path test needs ffmpeg but `{}` does not run: install it with \
         `apt-get update && apt-get install -y --no-install-recommends ffmpeg`",
        ffmpeg.ffmpeg.display()
    );
    let spec = SceneSpec { frames: 30, ..SceneSpec::new(Task::Sorting, Demonstrator::Human, Setting::Default, 5) };
    let scene = build_scene(&spec, &SceneOptions::default()).unwrap();
    let dir = tempfile::tempdir().unwrap();
    let trip = round_trip(&scene, &dir.path().join("sorting.mp4"), &VideoWriterOptions::default()).unwrap();
    assert_eq!(trip.frames_written, 30);
    assert_eq!(trip.frames_read, 30, "decoded frame count");
    assert_eq!(trip.psnr_db.len(), 30);
    for (frame, &db) in trip.psnr_db.iter().enumerate() {
        assert!(db >= 30.0, "frame {frame}: PSNR {db:.1} dB ({:?})", trip.codec);
    }
    eprintln!("{:?}: worst frame {:.1} dB", trip.codec, trip.min_psnr_db().unwrap());
}
