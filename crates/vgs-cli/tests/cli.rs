//! The `vgs` binary: good runs write what they promise, bad arguments get one clear line and a
//! non-zero exit.

use std::path::Path;
use std::process::{Command, Output};

fn vgs(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_vgs")).args(args).output().unwrap()
}

fn refused(args: &[&str], expect: &str) {
    let out = vgs(args);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success(), "{args:?} succeeded");
    assert!(err.contains(expect), "{args:?}: stderr {err:?} lacks {expect:?}");
    assert_eq!(err.trim().lines().count(), 1, "{args:?}: more than one line: {err:?}");
}

#[test]
fn sim_writes_frames_truth_and_preview() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("run");
    let o = out.to_str().unwrap();
    let res = vgs(&[
        "sim",
        "--task",
        "edge",
        "--demonstrator",
        "robot",
        "--setting",
        "camera",
        "--seed",
        "3",
        "--frames",
        "6",
        "--size",
        "160x120",
        "--out",
        o,
    ]);
    assert!(res.status.success(), "{}", String::from_utf8_lossy(&res.stderr));
    for f in
        ["frames/000000.png", "frames/000005.png", "truth/parts/000005.png", "truth.json", "truth.jsonl", "preview.gif"]
    {
        assert!(out.join(f).is_file(), "{f} missing");
    }
    assert!(!out.join("frames/000006.png").exists());
    let lines = std::fs::read_to_string(out.join("truth.jsonl")).unwrap();
    assert_eq!(lines.lines().count(), 6);
    let frame = image::open(out.join("frames/000003.png")).unwrap();
    assert_eq!((frame.width(), frame.height()), (160, 120));
    // A second run into the same directory is refused without --force, accepted with it.
    refused(&["sim", "--frames", "3", "--size", "160x120", "--out", o], "not empty");
    assert!(vgs(&["sim", "--frames", "3", "--size", "160x120", "--out", o, "--force"]).status.success());
    assert!(!out.join("frames/000004.png").exists(), "stale frames of the earlier run remain");
}

#[test]
fn sim_refuses_bad_arguments_with_one_line() {
    let dir = tempfile::tempdir().unwrap();
    let o = dir.path().join("x");
    let o = o.to_str().unwrap();
    refused(&["sim", "--task", "juggling", "--out", o], "unknown task 'juggling'");
    refused(&["sim", "--setting", "fog", "--out", o], "unknown setting 'fog'");
    refused(&["sim", "--demonstrator", "cat", "--out", o], "unknown demonstrator 'cat'");
    refused(&["sim", "--frames", "0", "--out", o], "frames must be between");
    refused(&["sim", "--size", "100000x3", "--out", o], "width must be between");
    refused(&["sim", "--size", "640", "--out", o], "size must look like");
    refused(&["sim", "--table-image", "/nonexistent.png", "--frames", "2", "--out", o], "nonexistent.png");
    assert!(!Path::new(o).join("truth.json").exists());
}

#[test]
fn features_runs_on_a_frame_directory_and_refuses_missing_input() {
    let dir = tempfile::tempdir().unwrap();
    let sim = dir.path().join("sim");
    let s = sim.to_str().unwrap();
    assert!(vgs(&["sim", "--task", "insertion", "--frames", "4", "--size", "320x240", "--out", s]).status.success());
    let feats = dir.path().join("feats");
    let f = feats.to_str().unwrap();
    let frames = sim.join("frames");
    let res = vgs(&["features", frames.to_str().unwrap(), "--n", "30", "--lines", "--out", f]);
    assert!(res.status.success(), "{}", String::from_utf8_lossy(&res.stderr));
    let jsonl = std::fs::read_to_string(feats.join("keypoints.jsonl")).unwrap();
    assert_eq!(jsonl.lines().count(), 4);
    let first: serde_json::Value = serde_json::from_str(jsonl.lines().next().unwrap()).unwrap();
    let points = first["points"].as_array().unwrap();
    assert!(points.len() > 10 && points.len() <= 30, "{} points", points.len());
    assert!(feats.join("overlay.gif").is_file());
    refused(&["features", "/nonexistent/video.mp4", "--out", f], "nonexistent");
    refused(&["features", frames.to_str().unwrap(), "--n", "0", "--out", f], "--n must be");
}

#[test]
fn learn_then_infer_write_a_model_and_per_frame_errors() {
    let dir = tempfile::tempdir().unwrap();
    let demo = dir.path().join("demo");
    let d = demo.to_str().unwrap();
    assert!(vgs(&["sim", "--task", "sorting", "--frames", "8", "--size", "320x240", "--seed", "4", "--out", d])
        .status
        .success());
    let model = dir.path().join("skill");
    let m = model.to_str().unwrap();
    let res = vgs(&["learn", d, "--skill", "sorting", "--out", m, "--iterations", "2", "--seed", "1"]);
    assert!(res.status.success(), "{}", String::from_utf8_lossy(&res.stderr));
    assert!(model.with_extension("safetensors").is_file() && model.with_extension("json").is_file());
    let meta: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(model.with_extension("json")).unwrap()).unwrap();
    assert_eq!(meta["skill"], "sorting");

    let out = dir.path().join("inferred");
    let o = out.to_str().unwrap();
    let res = vgs(&["infer", m, d, "--out", o]);
    assert!(res.status.success(), "{}", String::from_utf8_lossy(&res.stderr));
    let stdout = String::from_utf8_lossy(&res.stdout);
    assert!(stdout.contains("Acc") && stdout.contains("conAcc"), "{stdout}");
    let jsonl = std::fs::read_to_string(out.join("errors.jsonl")).unwrap();
    assert_eq!(jsonl.lines().count(), 8);
    let first: serde_json::Value = serde_json::from_str(jsonl.lines().next().unwrap()).unwrap();
    assert_eq!(first["kernel"], "p2p");
    assert_eq!(first["points"].as_array().unwrap().len(), 2);
    assert!(first["top5"].as_array().unwrap().len() <= 5 && first["confidence"].as_f64().unwrap() > 0.0);
    assert_eq!(std::fs::read_to_string(out.join("errors.csv")).unwrap().lines().count(), 9);
    for f in ["overlay.gif", "error.png"] {
        assert!(out.join(f).is_file(), "{f} missing");
    }
    refused(&["infer", "/nonexistent/model", d, "--out", o], "nonexistent");
    refused(&["learn", d, "--skill", "juggling", "--out", m], "juggling");
    assert_eq!(meta["front_end"]["patch"]["standardise"], true);
    assert_eq!(meta["front_end"]["detector"]["colour"], false);
    assert_eq!(meta["training"]["objective"]["credit_fit"], true);
    assert_eq!(meta["training"]["objective"]["cover_reanchor_px"], 0.5);

    // Without the session-9 and -10 defaults, and on colour: stored in the model, and
    // inference runs with them.
    let plain = dir.path().join("plain");
    let pm = plain.to_str().unwrap();
    let args = ["learn", d, "--skill", "sorting", "--out", pm, "--iterations", "2", "--no-credit-fit"];
    // (`--masked-members 0`: the built-in Sorting's masked network left out, so one half.)
    let switches = ["--plain-patches", "--no-cover-reanchor", "--colour", "--colour-tracking", "--masked-members", "0"];
    let res = vgs(&[&args[..], &switches[..]].concat());
    assert!(res.status.success(), "{}", String::from_utf8_lossy(&res.stderr));
    let meta: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(plain.with_extension("json")).unwrap()).unwrap();
    assert_eq!(meta["front_end"]["patch"]["standardise"], false);
    assert_eq!(meta["front_end"]["detector"]["colour"], true);
    assert_eq!(meta["front_end"]["colour_tracking"], true);
    assert_eq!(meta["training"]["objective"]["credit_fit"], false);
    assert_eq!(meta["training"]["objective"]["cover_reanchor_px"], 0.0);
    assert_eq!(meta["kernels"][0]["settings"]["masked_members"].as_u64(), Some(0));
    // The built-in Sorting kernel keeps its association fit in the model file.
    assert_eq!(meta["kernels"][0]["settings"]["association_fit"], true);
    let res = vgs(&["infer", pm, d, "--out", dir.path().join("plain_out").to_str().unwrap()]);
    assert!(res.status.success(), "{}", String::from_utf8_lossy(&res.stderr));

    // An ensemble of two plain members and one masked one: all three trained and stored
    // (the masked one after the plain ones), and inference runs on it.
    let pair = dir.path().join("pair");
    let em = pair.to_str().unwrap();
    let args = ["learn", d, "--skill", "sorting", "--out", em, "--iterations", "2", "--members", "2"];
    let res = vgs(&[&args[..], &["--masked-members", "1"]].concat());
    assert!(res.status.success(), "{}", String::from_utf8_lossy(&res.stderr));
    let stdout = String::from_utf8_lossy(&res.stdout);
    for unit in ["p2p: 2 iterations", "p2p.member1: 2 iterations", "p2p.member2: 2 iterations"] {
        assert!(stdout.contains(unit), "{unit}: {stdout}");
    }
    let meta: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(pair.with_extension("json")).unwrap()).unwrap();
    assert_eq!(meta["kernels"][0]["members"], 3);
    assert_eq!(
        (meta["kernels"][0]["settings"]["members"].as_u64(), meta["kernels"][0]["settings"]["masked_members"].as_u64()),
        (Some(2), Some(1))
    );
    let res = vgs(&["infer", em, d, "--out", dir.path().join("pair_out").to_str().unwrap()]);
    assert!(res.status.success(), "{}", String::from_utf8_lossy(&res.stderr));
    // Each valid record names the half that answered; the plain model's records name none.
    let halves = |out: &str| -> Vec<Option<String>> {
        let jsonl = std::fs::read_to_string(dir.path().join(out).join("errors.jsonl")).unwrap();
        jsonl
            .lines()
            .map(|l| serde_json::from_str::<serde_json::Value>(l).unwrap())
            .filter(|r| r["valid"] == true)
            .map(|r| r["half"].as_str().map(String::from))
            .collect()
    };
    let gated = halves("pair_out");
    assert!(!gated.is_empty() && gated.iter().all(|h| matches!(h.as_deref(), Some("plain" | "masked"))), "{gated:?}");
    assert!(halves("plain_out").iter().all(Option::is_none));
    // The model keeps the demo's table colours; on a video with another table the masked
    // half answers every frame, and `vgs infer` says why.
    assert!(!meta["demo"]["surface"]["centres"].as_array().unwrap().is_empty(), "{}", meta["demo"]);
    let other = dir.path().join("other_table");
    let ot = other.to_str().unwrap();
    let args = ["sim", "--task", "sorting", "--setting", "background", "--frames", "8", "--size", "320x240"];
    assert!(vgs(&[&args[..], &["--seed", "4", "--out", ot]].concat()).status.success());
    let res = vgs(&["infer", em, ot, "--out", dir.path().join("other_out").to_str().unwrap()]);
    assert!(res.status.success(), "{}", String::from_utf8_lossy(&res.stderr));
    assert!(String::from_utf8_lossy(&res.stdout).contains("is not the demo's"));
    let new_table = halves("other_out");
    assert!(!new_table.is_empty() && new_table.iter().all(|h| h.as_deref() == Some("masked")), "{new_table:?}");
    assert!(!String::from_utf8_lossy(&vgs(&["infer", em, d, "--out", o]).stdout).contains("is not the demo's"));
    for bad in [&["--members", "0"][..], &["--members", "9", "--masked-members", "8"][..]] {
        let res = vgs(&[&["learn", d, "--skill", "sorting", "--out", em][..], bad].concat());
        assert!(!res.status.success(), "{bad:?}");
        let stderr = String::from_utf8_lossy(&res.stderr);
        assert!(stderr.contains("members must be ≥ 1 and members + masked_members at most 16"), "{stderr}");
    }
}
