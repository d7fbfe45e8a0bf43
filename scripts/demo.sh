#!/usr/bin/env bash
# Installs what is missing, builds, and runs the main job.
# Until the reach behaviour lands (issue "State-machine plugin and the reach-mark behaviour"),
# the main job lists the registered plugins.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
bash scripts/setup.sh
cmake -S . -B build -G Ninja
cmake --build build -j"$(nproc)" --target pawprint
./build/pawprint plugins
