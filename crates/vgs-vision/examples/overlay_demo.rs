//! Draws keypoints, line segments, ranked associations and a label on a synthetic scene and
//! writes `overlay_demo.png` into the directory given as the first argument (default `.`).
use image::{Rgb, RgbImage};
use vgs_vision::overlay::{self, AssociationStyle, LabelStyle};
use vgs_vision::{DetectorConfig, KeypointDetector, LineConfig, LineDetector};

fn main() -> Result<(), vgs_vision::VisionError> {
    let out_dir = std::env::args().nth(1).unwrap_or_else(|| ".".into());
    // A bright "pen" and a few blocks on a dark table.
    let mut image = RgbImage::from_fn(640, 480, |x, y| {
        let shade = 40 + ((x / 40 + y / 40) % 2) as u8 * 12;
        Rgb([shade, shade, shade + 8])
    });
    for (x0, y0, w, h, colour) in [
        (80u32, 300u32, 60u32, 50u32, [200u8, 60, 60]),
        (420, 80, 90, 70, [60, 180, 90]),
        (500, 320, 70, 90, [220, 200, 60]),
    ] {
        for y in y0..y0 + h {
            for x in x0..x0 + w {
                image.put_pixel(x, y, Rgb(colour));
            }
        }
    }
    for y in 0..480u32 {
        for x in 0..640u32 {
            let (u, v) = (x as f32 - 320.0, y as f32 - 240.0);
            let along = u * 0.866 - v * 0.5;
            let across = u * 0.5 + v * 0.866;
            if along.abs() < 180.0 && across.abs() < 12.0 {
                image.put_pixel(x, y, Rgb([235, 235, 240]));
            }
        }
    }
    let keypoints = KeypointDetector::new(DetectorConfig::default())?.detect(&image);
    let segments = LineDetector::new(LineConfig::default())?.detect(&image);
    let ranked: Vec<Vec<[f32; 2]>> =
        keypoints.windows(2).take(6).map(|pair| vec![[pair[0].x, pair[0].y], [pair[1].x, pair[1].y]]).collect();
    overlay::draw_segments(&mut image, &segments, 2.0, overlay::SEGMENT_COLOUR);
    overlay::draw_keypoints(&mut image, &keypoints, 4.0, overlay::KEYPOINT_COLOUR);
    overlay::draw_associations(&mut image, &ranked, &AssociationStyle::default());
    let label = format!("{} points, {} lines\ntop-1 p2p: 0.93", keypoints.len(), segments.len());
    overlay::draw_label(&mut image, (6, 6), &label, &LabelStyle::default());
    let path = overlay::write_png(std::path::Path::new(&out_dir).join("overlay_demo.png"), &image)?;
    println!("wrote {}", path.display());
    Ok(())
}
