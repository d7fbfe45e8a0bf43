#!/usr/bin/env bash
# Installs what is missing, builds, and runs every test (ctest prints the summary).
#   scripts/test.sh             normal build in build/
#   scripts/test.sh --sanitize  ASan+UBSan build in build-asan/ (benchmarks not built)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
bash scripts/setup.sh
build=build
flags=()
if [[ "${1:-}" == "--sanitize" ]]; then
  build=build-asan
  flags=(-DPAWPRINT_SANITIZE=ON -DPAWPRINT_BUILD_BENCH=OFF)
fi
cmake -S . -B "$build" -G Ninja "${flags[@]}"
cmake --build "$build" -j"$(nproc)"
# Sanitizer reports must fail the run; leak checking stays on.
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}"
# Mesa's OSMesa keeps a few hundred bytes per context after OSMesaDestroyContext (inside
# libOSMesa, not ours to free); every binary that renders (tests, and `pawprint` run by the CLI
# tests) would fail at exit without this. Nothing of ours is suppressed.
export LSAN_OPTIONS="${LSAN_OPTIONS:-suppressions=$PWD/scripts/lsan-suppressions.txt}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
ctest --test-dir "$build" --output-on-failure -j"$(nproc)"
