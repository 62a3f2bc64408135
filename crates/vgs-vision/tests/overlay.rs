mod common;

use common::scratch_dir;
use image::{Rgb, RgbImage};
use vgs_vision::lines::LineSegment;
use vgs_vision::overlay::{
    draw::text_size, draw_associations, draw_keypoints, draw_label, draw_points, draw_segments, write_png,
    AssociationStyle, GifWriter, LabelStyle, CANDIDATE_COLOUR, HIGHLIGHT_COLOUR,
};
use vgs_vision::Keypoint;

fn black() -> RgbImage {
    RgbImage::new(200, 150)
}

#[test]
fn top1_is_highlighted_and_lower_ranks_fade() {
    let mut image = black();
    // Six horizontal p2p associations, best first; only the top 5 are drawn.
    let ranked: Vec<Vec<[f32; 2]>> = (0..6)
        .map(|rank| {
            let y = 20.5 + 22.0 * rank as f32;
            vec![[20.0, y], [180.0, y]]
        })
        .collect();
    let style = AssociationStyle::default();
    draw_associations(&mut image, &ranked, &style);
    let centre = |rank: usize| *image.get_pixel(100, (20.5 + 22.0 * rank as f32) as u32);
    assert_eq!(centre(0), HIGHLIGHT_COLOUR);
    // Ranks 2..5 in the candidate colour with decreasing opacity.
    let blue: Vec<u8> = (1..5).map(|rank| centre(rank).0[2]).collect();
    assert!(blue.windows(2).all(|w| w[0] > w[1]), "{blue:?}");
    assert!((blue[0] as i32 - (CANDIDATE_COLOUR.0[2] as f32 * 0.9) as i32).abs() <= 2);
    assert_eq!(centre(5), Rgb([0, 0, 0]), "rank 6 must not be drawn");
    // Widths fall with rank: count lit rows in column 100 around each line.
    let thickness = |rank: usize| {
        let y = (20.5 + 22.0 * rank as f32) as i64;
        (y - 8..=y + 8).filter(|&row| image.get_pixel(100, row as u32).0.iter().any(|&c| c > 60)).count()
    };
    assert!(thickness(0) > thickness(1) && thickness(1) >= thickness(4), "{}", thickness(0));
    let (_, width_rank1, _) = style.appearance(1);
    let (_, width_rank4, opacity_rank4) = style.appearance(4);
    assert_eq!((width_rank1, width_rank4), (3.0, 1.0));
    assert!((opacity_rank4 - 0.35).abs() < 1e-6);
}

#[test]
fn points_segments_keypoints_and_labels_draw_and_clip() {
    let mut image = black();
    draw_points(&mut image, &[[50.0, 50.0], [-10.0, 500.0]], 3.0, Rgb([255, 0, 0]));
    assert_eq!(*image.get_pixel(50, 50), Rgb([255, 0, 0]));
    draw_segments(
        &mut image,
        &[
            LineSegment { x1: 10.5, y1: 100.5, x2: 190.5, y2: 100.5 },
            LineSegment { x1: -1e9, y1: 3.0, x2: 1e9, y2: f32::NAN },
        ],
        2.0,
        Rgb([0, 255, 0]),
    );
    assert_eq!(*image.get_pixel(100, 100), Rgb([0, 255, 0]));
    draw_keypoints(&mut image, &[Keypoint { x: 150.5, y: 40.5, score: 1.0 }], 5.0, Rgb([255, 255, 0]));
    assert_eq!(*image.get_pixel(155, 40), Rgb([255, 255, 0]));
    assert_eq!(*image.get_pixel(150, 40), Rgb([0, 0, 0]), "rings are hollow");
    let before = image.clone();
    let style = LabelStyle { background: None, scale: 1, ..LabelStyle::default() };
    let size = draw_label(&mut image, (5, 130), "P2P 0.93", &style);
    assert_eq!(size, (8 * 6 - 1 + 6, 7 + 6));
    assert_eq!(text_size("ab\ncde", 2), ((3 * 6 - 1) * 2, (8 + 7) * 2));
    let changed = image.pixels().zip(before.pixels()).filter(|(a, b)| a != b).count();
    assert!(changed > 40, "{changed} pixels of text");
    // The glyph of 'P' starts with a full column: its top-left pixel is lit.
    assert_eq!(*image.get_pixel(8, 133), Rgb([255, 255, 255]));
    // Entirely outside: nothing happens, nothing panics.
    draw_label(&mut image, (-500, -500), "X", &LabelStyle::default());
    draw_associations(&mut image, &[vec![[f32::INFINITY, 0.0], [1.0, 1.0]]], &AssociationStyle::default());
}

#[test]
fn png_and_gif_are_written_atomically() {
    let dir = scratch_dir("overlay-files");
    let image = common::cluttered_frame(64, 48, 9);
    let png = write_png(dir.join("frame.png"), &image).unwrap();
    assert_eq!(image::open(&png).unwrap().into_rgb8(), image);
    let gif_path = dir.join("anim.gif");
    let mut gif = GifWriter::create(&gif_path, 80).unwrap();
    gif.add_frame(&image).unwrap();
    gif.add_frame(&common::cluttered_frame(64, 48, 10)).unwrap();
    // Nothing visible under the final name before finish, only a hidden temporary file.
    assert!(!gif_path.exists());
    assert!(gif.add_frame(&RgbImage::new(10, 10)).is_err(), "size change");
    assert_eq!(gif.frame_count(), 2);
    gif.finish().unwrap();
    let names: Vec<String> =
        std::fs::read_dir(&dir).unwrap().map(|e| e.unwrap().file_name().to_string_lossy().into_owned()).collect();
    assert_eq!(names.len(), 2, "{names:?}");
    let frames: Vec<_> = vgs_vision::open(&gif_path, &Default::default()).unwrap().collect::<Result<_, _>>().unwrap();
    assert_eq!(frames.len(), 2);
    // A writer dropped unfinished leaves nothing behind.
    let mut abandoned = GifWriter::create(dir.join("abandoned.gif"), 80).unwrap();
    abandoned.add_frame(&image).unwrap();
    drop(abandoned);
    assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 2);
    // Writing into a missing directory is an error naming the path.
    let error = write_png(dir.join("missing/frame.png"), &image).unwrap_err();
    assert!(error.to_string().contains("missing"), "{error}");
}
