#!/usr/bin/env bash
# Installs what is missing, builds, and runs every test (ctest prints the summary).
#   scripts/test.sh               normal build in build/ (with the simulator)
#   scripts/test.sh --sanitize    ASan+UBSan build in build-asan/ (benchmarks not built)
#   scripts/test.sh --no-mujoco   build-nomujoco/: PAWPRINT_WITH_MUJOCO=OFF, proves that the
#                                 framework, the other plugins, the tool and the tests that need
#                                 no simulator build and pass without MuJoCo and OSMesa
# Compiles go through ccache when it is installed (scripts/compiler_cache.sh).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
bash scripts/setup.sh
build=build
flags=()
case "${1:-}" in
  --sanitize) build=build-asan; flags=(-DPAWPRINT_SANITIZE=ON -DPAWPRINT_BUILD_BENCH=OFF) ;;
  --no-mujoco) build=build-nomujoco; flags=(-DPAWPRINT_WITH_MUJOCO=OFF -DPAWPRINT_BUILD_BENCH=OFF) ;;
  "") ;;
  *) echo "usage: scripts/test.sh [--sanitize | --no-mujoco]" >&2; exit 2 ;;
esac
source scripts/compiler_cache.sh
cmake -S . -B "$build" -G Ninja "${flags[@]}" "${cache_flags[@]}"
cmake --build "$build" -j"$(nproc)"
if [[ "$build" == build-nomujoco ]]; then
  # Nothing of the simulator may be linked into what this build made.
  if ldd "$build/pawprint" | grep -i -E 'libmujoco|libosmesa'; then
    echo "test.sh: $build/pawprint links MuJoCo or OSMesa" >&2
    exit 1
  fi
fi
# Sanitizer reports must fail the run; leak checking stays on.
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}"
# Mesa's OSMesa keeps a few hundred bytes per context after OSMesaDestroyContext (inside
# libOSMesa, not ours to free); every binary that renders (tests, and `pawprint` run by the CLI
# tests) would fail at exit without this. Nothing of ours is suppressed.
export LSAN_OPTIONS="${LSAN_OPTIONS:-suppressions=$PWD/scripts/lsan-suppressions.txt}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
ctest --test-dir "$build" --output-on-failure -j"$(nproc)"
