//! Prints, per frame, each role's pixels and visibility and each kernel's true error:
//! `cargo run --release -p vgs-sim --example truth_inspect -- insertion human default 30`.

use vgs_sim::{build_scene, truth::frame_truth, SceneOptions, SceneSpec};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let get = |i: usize, d: &str| args.get(i).cloned().unwrap_or_else(|| d.to_string());
    let spec = SceneSpec {
        frames: get(3, "30").parse()?,
        ..SceneSpec::new(
            get(0, "sorting").parse()?,
            get(1, "human").parse()?,
            get(2, "default").parse()?,
            get(4, "1").parse()?,
        )
    };
    let scene = build_scene(&spec, &SceneOptions::default())?;
    for f in 0..spec.frames {
        let image = scene.render(f);
        let truth = frame_truth(&scene, f, &image);
        let mut line = format!("{f:4}");
        for (name, role) in &truth.roles {
            let pts: Vec<String> = role.points.iter().map(|p| format!("({:.0},{:.0})", p[0], p[1])).collect();
            let vis: String = role.points_visible.iter().map(|&v| if v { '+' } else { '-' }).collect();
            line += &format!("  {name} {} {vis}", pts.join(""));
        }
        for k in 0..scene.kernels.len() {
            line += &format!("  e{k}={:.1}", scene.kernel_error(k, f as f64).map_or(f64::NAN, |e| e.norm()));
        }
        println!("{line}");
    }
    Ok(())
}
