//! `vgs` — learn a robot manipulation skill from one video (VGS-IL), drive a robot with it.
//!
//! This binary only parses arguments, reports progress and calls the library crates:
//!
//! | command | what it does | library |
//! |---|---|---|
//! | `vgs sim` | renders one demonstration with exact ground truth | `vgs-sim` |
//! | `vgs features` | keypoints and line segments of a video, GIF or frame directory | `vgs-vision` |
//! | `vgs learn` | learns a skill's kernels from one demonstration | `vgs-learn` |
//! | `vgs infer` | a learned skill's control error on every frame of a video | `vgs-learn` |
//! | `vgs demo` | the whole mission so far, on built-in defaults | all |

mod demo;
mod features;
mod groundtruth;
mod infer;
mod learn;
mod plot;
mod progress;
mod sim;

#[global_allocator]
static GLOBAL: mimalloc::MiMalloc = mimalloc::MiMalloc;

use std::process::ExitCode;

use clap::{Parser, Subcommand};

#[derive(Parser)]
#[command(name = "vgs", version, about = "Visual geometric skills: learn a manipulation skill from one video")]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Render a synthetic demonstration with exact ground truth.
    Sim(sim::SimArgs),
    /// Detect the front-end's keypoints (and lines) on a video and draw them.
    Features(features::FeaturesArgs),
    /// Learn a skill from one demonstration video.
    Learn(learn::LearnArgs),
    /// Run a learned skill on a video: per-frame control errors, overlays, a plot.
    Infer(infer::InferArgs),
    /// Run the whole mission so far on built-in defaults and write everything it shows.
    Demo(demo::DemoArgs),
}

/// The spin limit of candle's CPU barrier pool (the `candle-bp-*` threads of its parallel
/// elementwise ops), set unless the user's environment sets it.
///
/// Why: a pool worker spins 25,000 times (candle's default) before it parks, waiting for the
/// next op. On two cores that spinning takes a core from the main thread and `gemm`'s
/// workers: `perf` on `vgs learn` (Sorting) put 22 % of all samples in that spin loop.
/// With 1,000 spins `vgs learn` on the Sorting demo uses a quarter less CPU (117–119 s of
/// user time against 153–156 s) and its wall time is 2–15 % shorter (runs interleaved with
/// the default: 104.6 and 106.8 s against 109.0 and 107.3 s; an earlier batch 105.3 and
/// 118.7 s against 122.4 and 127.2 s; BENCHMARKS.md, session 15). The weights are the same
/// to the bit.
const CANDLE_SPIN_LIMIT: &str = "1000";

/// The worker count of candle's CPU barrier pool, set unless the user's environment sets it
/// (`CANDLE_NUM_THREADS`; 1 = the pool's ops run inline on the calling thread).
///
/// Why: the trainer takes a batch's two transitions on two threads (vgs-learn's
/// `train`), and candle's one process-wide barrier pool serves one caller at a time, so the
/// two would queue for it. With the ops inline on each thread `vgs learn` on the Sorting demo
/// takes 34.6 s instead of 66.7 s (one run each, nothing else running, the same weights file;
/// BENCHMARKS.md, session 21). Inference runs on vgs-model's fused network, not on candle.
const CANDLE_THREADS: &str = "1";

fn main() -> ExitCode {
    // Before any candle op creates the pool, and while this process has one thread.
    if std::env::var_os("CANDLE_BARRIER_POOL_SPIN_LIMIT").is_none() {
        std::env::set_var("CANDLE_BARRIER_POOL_SPIN_LIMIT", CANDLE_SPIN_LIMIT);
    }
    if std::env::var_os("CANDLE_NUM_THREADS").is_none() {
        std::env::set_var("CANDLE_NUM_THREADS", CANDLE_THREADS);
    }
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Sim(args) => sim::run(args),
        Command::Demo(args) => demo::run(args),
        Command::Features(args) => features::run(args),
        Command::Learn(args) => learn::run(args),
        Command::Infer(args) => infer::run(args),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(err) => {
            // One line: the outermost context and its causes.
            let chain: Vec<String> = err.chain().map(|e| e.to_string()).collect();
            eprintln!("error: {}", chain.join(": "));
            ExitCode::FAILURE
        }
    }
}
