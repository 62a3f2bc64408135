//! What training sees: one demo frame's patches, as stored and after the training
//! augmentation (surface randomisation, rotation, colour transform as configured).
//! `cargo run --release -p vgs-learn --example augment_preview -- [task] [frame] [out.png]`
//! (`SURF=1`: surface on, `ROT=deg`, `AUG=1`: colour on). Row 0 is the stored patches, rows
//! 1–5 five augmentation seeds; one column per node point (at most 24).
//! `MASKED=setting:seed`: instead, the frame of that video as surface masking
//! (`vgs_learn::mask::SurfaceMask`, distance `SURFMASK`, default 0.12) hands it to the patches.
#[path = "../tests/common/mod.rs"]
mod common;
use image::{Rgb, RgbImage};
use vgs_learn::augment::{augment_patches, AugmentConfig, FrameSurface};
use vgs_learn::data::{Demo, FrontEnd, FrontEndConfig};
use vgs_learn::skill::Skill;
use vgs_sim::{Setting, Task};

fn main() {
    let mut args = std::env::args().skip(1);
    let task: Task = args.next().and_then(|s| s.parse().ok()).unwrap_or(Task::Insertion);
    let frame: usize = args.next().and_then(|s| s.parse().ok()).unwrap_or(30);
    let out = args.next().unwrap_or_else(|| "augment_preview.png".into());
    let skill = Skill::builtin(task.name()).unwrap();
    let fc = FrontEndConfig::default();
    if let Ok(which) = std::env::var("MASKED") {
        let (setting, seed) = which.split_once(':').unwrap_or((which.as_str(), "1"));
        let setting: Setting = setting.parse().unwrap();
        let video = common::render(task, setting, seed.parse().unwrap(), (frame + 1) as u32, 640, 480);
        let colours = vgs_learn::surface::SurfaceColours::fit(&video.images[0], vgs_learn::surface::SURFACE_SHARE);
        println!("surface colours: {:?}", colours.centres);
        let distance = common::env("SURFMASK", vgs_learn::mask::SurfaceMask::default().distance);
        vgs_learn::mask::mask_surface(&video.images[frame], &colours, distance).save(&out).unwrap();
        println!("wrote {out}");
        return;
    }
    let video = common::render(task, Setting::Default, 1, (frame + 1) as u32, 640, 480);
    let mut front = FrontEnd::new(&fc, &skill).unwrap();
    let demo = Demo::from_images(video.images.clone(), &mut front, &mut |_| {}).unwrap();
    println!("surface colours: {:?}", demo.surface.centres);
    let config = AugmentConfig {
        surface: std::env::var("SURF").is_ok(),
        rotation_deg: common::env("ROT", 0.0),
        enabled: std::env::var("AUG").is_ok(),
        ..AugmentConfig::default()
    };
    let kernel = &demo.frames[frame][0];
    let size = fc.patch.size;
    let plane = 3 * size * size;
    let columns = kernel.points.len().min(24);
    let mut image = RgbImage::new((columns * (size + 2)) as u32, (6 * (size + 2)) as u32);
    for row in 0..6 {
        let mut patches = kernel.patches.clone();
        if row > 0 {
            let surface = FrameSurface { points: &kernel.points, colours: &demo.surface };
            augment_patches(&mut patches, &fc.patch, &config, row as u64, Some(surface));
        }
        for (col, one) in patches.chunks_exact(plane).take(columns).enumerate() {
            for p in 0..size * size {
                let px: [u8; 3] = std::array::from_fn(|c| {
                    ((one[c * size * size + p] * fc.patch.std[c] + fc.patch.mean[c]) * 255.0).clamp(0.0, 255.0) as u8
                });
                let (x, y) = (col * (size + 2) + p % size, row * (size + 2) + p / size);
                image.put_pixel(x as u32, y as u32, Rgb(px));
            }
        }
    }
    image.save(&out).unwrap();
    println!("wrote {out}");
}
