#!/usr/bin/env bash
# The main job from a fresh Debian 12 machine: install, build (release), and reproduce the paper's
# tables (quick profile). Extra arguments go to `strm reproduce` (e.g. --full).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake --preset release >/dev/null
cmake --build --preset release
./build/release/strm reproduce "$@"
