#!/usr/bin/env bash
# The whole test suite: Rust unit and integration tests (model core, C-ABI host), then the
# Python suite that runs the packaged TriWheel.fmu under fmpy (and a second host), and each of
# its binaries where it runs (win64 under wine, aarch64-linux under qemu; test_cross_platform.py).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
bash validation/setup.sh
# The gates first (seconds): one formatting, and clippy clean with warnings as errors (the
# workspace lints in Cargo.toml: unsafe code only where allowed by name, every unsafe block
# with its SAFETY comment).
cargo fmt --all --check
cargo clippy --release --workspace --all-targets -q -- -D warnings
# Lint and format-check the Python side first (seconds; ruff pinned in requirements.txt, configured with pytest's
# options in validation/pyproject.toml).
.venv/bin/ruff check validation
.venv/bin/ruff format --check validation
# The C-ABI host test loads target/release/libtriwheel.so: build it (and the CLI) first.
cargo build --release --workspace
cargo test --release --workspace
# The cost guard: one default study run's instructions under callgrind, per CPU path, within 3 %
# of validation/cost_guard.json (deterministic, where wall times are not; seconds).
.venv/bin/python validation/cost_guard.py
# All three platforms, and the cross-built test hosts for them.
cargo run --release -q -p fmu-build -- --test-hosts
.venv/bin/python -m pytest -q validation
