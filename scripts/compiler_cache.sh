# Sourced by demo.sh and test.sh: compiles go through ccache when it is installed
# (scripts/debian-packages.txt lists it), so that the extra build configurations reuse the normal
# build's objects and a rebuild costs little. Sets the array `cache_flags` for cmake.
cache_flags=()
if command -v ccache >/dev/null; then
  cache_flags=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  # Paths relative to the checkout, so that every clone and build folder shares objects. __FILE__
  # then reads "../plugins/..."; the registry names plugin sources from the repository root anyway.
  export CCACHE_BASEDIR="$PWD"
fi
