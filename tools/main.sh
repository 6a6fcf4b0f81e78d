#!/usr/bin/env bash
# The main job: builds the release binaries and runs the default job.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup.sh
cargo build --release
# The FMUs: target/fmu/PTJoint.fmu (FMI 2.0) and target/fmu/PTJoint_fmi3.fmu (FMI 3.0).
cargo run --release -q -p fmu_build
