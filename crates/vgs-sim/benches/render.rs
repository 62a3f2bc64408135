//! Rendering speed of a 640×480 task frame on one core (the frame in the middle of the demo,
//! where the demonstrator is moving over the scene).

use criterion::{criterion_group, criterion_main, Criterion};
use vgs_sim::{build_scene, Demonstrator, SceneOptions, SceneSpec, Setting, Task};

fn render(c: &mut Criterion) {
    let mut group = c.benchmark_group("render_640x480");
    for (task, demonstrator, setting) in [
        (Task::Sorting, Demonstrator::Human, Setting::Default),
        (Task::Insertion, Demonstrator::Human, Setting::Default),
        (Task::Folding, Demonstrator::Human, Setting::Default),
        (Task::Sorting, Demonstrator::Robot, Setting::Illumination),
    ] {
        let spec = SceneSpec::new(task, demonstrator, setting, 1);
        let Ok(scene) = build_scene(&spec, &SceneOptions::default()) else {
            continue;
        };
        let triangles: usize = scene.objects.iter().map(|o| o.mesh.triangles.len()).sum();
        let name = format!("{task}-{demonstrator}-{setting}-{triangles}tri");
        group.bench_function(name, |b| b.iter(|| scene.render(75)));
    }
    group.finish();
}

criterion_group!(benches, render);
criterion_main!(benches);
