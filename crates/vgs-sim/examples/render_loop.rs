//! Renders one 640×480 Sorting frame many times on one thread (for profilers):
//! `cargo run --release -p vgs-sim --example render_loop -- 200`.

use vgs_sim::{build_scene, Demonstrator, SceneOptions, SceneSpec, Setting, Task};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let n: u32 = std::env::args().nth(1).map_or(Ok(100), |a| a.parse())?;
    let scene = build_scene(
        &SceneSpec::new(Task::Sorting, Demonstrator::Human, Setting::Default, 1),
        &SceneOptions::default(),
    )?;
    let start = std::time::Instant::now();
    let mut image = vgs_sim::raster::RenderedImage::empty();
    for _ in 0..n {
        scene.render_into(75, &mut image);
    }
    let checksum: u64 = image.rgb.iter().map(|&b| b as u64).sum();
    println!("{:.2} ms per frame (checksum {checksum})", start.elapsed().as_secs_f64() * 1e3 / n as f64);
    Ok(())
}
