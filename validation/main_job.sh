#!/usr/bin/env bash
# Main job: set up, build TriWheel.fmu, run the default walking cycle through it under fmpy,
# write results/triwheel_default.csv, the two figures and a summary.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
bash validation/setup.sh
cargo run --release -q -p fmu-build
.venv/bin/python validation/main_job.py "$@"
