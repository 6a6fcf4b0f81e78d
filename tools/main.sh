#!/usr/bin/env bash
# The main job: builds the four FMUs (PTJoint and ArmStiffness, FMI 2.0 and 3.0)
# into target/fmu/ and runs the embedded default reaching trial through
# ArmStiffness.fmu, writing target/fmu/reach.csv, reach_stiffness.svg and
# reach_forces.svg. Also builds the `armstiff` command-line tool.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup.sh
cargo build --release --bin armstiff
cargo run --release -p fmu_build -- --win64
