#!/usr/bin/env bash
# Main job: set up, build TriWheel.fmu, run the default walking cycle through it under fmpy,
# write results/triwheel_default.csv, the two figures and a summary; then a short drive
# (results/drive/: its CSV, the path in top view and the drive torques).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
bash validation/setup.sh
cargo run --release -q -p fmu-build
# The study runner's native loop helper (validation/lean-loop); studies run without it, slower.
cargo build --release -q -p triwheel-lean-loop
.venv/bin/python validation/main_job.py "$@"
# The short drive (straight, then a 1 m circle): results/drive/.
.venv/bin/python validation/drive_demo.py
