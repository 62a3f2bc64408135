//! Detected ellipses drawn on images: `cargo run --release -p vgs-vision --example
//! ellipse_preview -- OUT_DIR IMAGE...` writes `OUT_DIR/<name>` per image and prints each
//! ellipse (centre, semi-axes, angle, coverage) and the detection time.
use std::path::Path;
use vgs_vision::{overlay, EllipseConfig, EllipseDetector};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let out = args.next().ok_or("usage: ellipse_preview OUT_DIR IMAGE...")?;
    std::fs::create_dir_all(&out)?;
    let mut detector = EllipseDetector::new(EllipseConfig::default())?;
    for path in args {
        let mut image = image::open(&path)?.to_rgb8();
        let start = std::time::Instant::now();
        let found = detector.detect(&image);
        let took = start.elapsed();
        println!("{path}: {} ellipse(s) in {:.1} ms", found.len(), took.as_secs_f64() * 1e3);
        for d in &found {
            let e = &d.ellipse;
            println!(
                "  centre ({:.1}, {:.1}) axes {:.1} × {:.1} angle {:.1}° coverage {:.2} inliers {}",
                e.centre.x,
                e.centre.y,
                e.semi_axes.0,
                e.semi_axes.1,
                e.angle.to_degrees(),
                d.coverage,
                d.inliers
            );
        }
        overlay::draw_ellipses(&mut image, &found, 1.0, image::Rgb([0, 255, 0]));
        let name = Path::new(&path).file_name().ok_or("image path without a file name")?;
        overlay::write_png(Path::new(&out).join(name), &image)?;
    }
    Ok(())
}
