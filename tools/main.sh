#!/usr/bin/env bash
# The main job: builds the release binaries and runs the default job.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup.sh
cargo build --release
