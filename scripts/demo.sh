#!/usr/bin/env bash
# Installs what is missing, builds `pawprint`, and runs the main job: the reach_mark behaviour on
# the simulator (result on stdout, out/contact_sheet.png).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
bash scripts/setup.sh
source scripts/compiler_cache.sh
cmake -S . -B build -G Ninja "${cache_flags[@]}"
cmake --build build -j"$(nproc)" --target pawprint
./build/pawprint run configs/reach_mark.yaml --out out
