#!/usr/bin/env bash
# Installs every Debian 12 package strm needs to build, test, run and plot. Idempotent: packages
# already present are left alone, and apt is not even asked when nothing is missing.
set -euo pipefail
packages=(
  build-essential cmake ninja-build git pkg-config
  libeigen3-dev libfcl-dev libompl-dev libbox2d-dev nlohmann-json3-dev
  libboost-dev libboost-graph-dev libboost-serialization-dev libboost-filesystem-dev libboost-system-dev
  libgtest-dev libgmock-dev googletest libbenchmark-dev
  libbenchmark-tools python3-scipy  # Google Benchmark's compare.py (scripts/bench.sh compare)
  clang-14 libclang-rt-14-dev
  python3 python3-pandas python3-matplotlib
  libsqlite3-dev zlib1g-dev             # strm db
  pybind11-dev python3-pybind11 python3-pytest python3-numpy  # import strm (experiments/python/)
  ompl-demos                            # ompl_benchmark_statistics (the --ompl-log progress test)
  slurm-wlm munge
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}" >&2
  sudo_cmd=""
  [ "$(id -u)" -eq 0 ] || sudo_cmd="sudo"
  $sudo_cmd apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq --no-install-recommends "${missing[@]}"
else
  echo "setup: all ${#packages[@]} Debian packages present" >&2
fi
