#!/usr/bin/env bash
# The test command (README): builds the workspace in release mode and runs every test.
# The video tests need Debian's ffmpeg; it is installed here when missing and we may.
set -euo pipefail
cd "$(dirname "$0")/.."
if ! command -v ffmpeg >/dev/null 2>&1; then
  if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null 2>&1; then
    echo "installing ffmpeg (needed by the video tests)…"
    apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends ffmpeg >/dev/null
  else
    echo "ffmpeg is missing: install it (sudo apt-get install --no-install-recommends ffmpeg) and rerun" >&2
    exit 1
  fi
fi
# The spin limit `vgs` sets for candle's barrier pool (vgs-cli's main: on two cores the
# default spin takes a core from the work); results do not depend on it.
export CANDLE_BARRIER_POOL_SPIN_LIMIT="${CANDLE_BARRIER_POOL_SPIN_LIMIT:-1000}"
cargo test --release --workspace
