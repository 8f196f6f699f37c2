#!/usr/bin/env bash
# The one test command: the Rust tests (release build), then the Python analysis tests (their
# venv analysis/.venv is created when missing; the OpenFOAM smoke tests among them run where
# OpenFOAM is installed and are skipped, with the reason, where it is not).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
cargo test --release
bash analysis/run_tests.sh
