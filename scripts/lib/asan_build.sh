# The ASan + UBSan build that scripts/test-sanitize.sh and scripts/fuzz.sh share (sourced by both). clang, -O1 with
# line tables so reports name file and line, libFuzzer's coverage instrumentation on every library
# (-DSAFEGYM_FUZZ=ON), the tests and the fuzz targets on, the Python module and the benchmarks off. One build serves
# both scripts, so CI (.ci/run) compiles the libraries under ASan once instead of twice (once with gcc for the
# tests and once with clang for libFuzzer, before 2026-12-25).

# asan_build_configure ROOT BUILD_DIR: configure BUILD_DIR (a build dir left by another compiler is configured anew).
asan_build_configure() {
  local root="$1" build_dir="$2"
  command -v clang++ >/dev/null || { echo "$0: clang++ is not installed (scripts/setup.sh installs clang)" >&2; exit 1; }
  mkdir -p "$build_dir"
  if [ -f "$build_dir/CMakeCache.txt" ] && ! grep -q "^CMAKE_CXX_COMPILER:.*clang++" "$build_dir/CMakeCache.txt"; then
    rm -rf "$build_dir/CMakeCache.txt" "$build_dir/CMakeFiles"
  fi
  CC=clang CXX=clang++ cmake -S "$root" -B "$build_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g1" -DSAFEGYM_SANITIZE=address \
    -DSAFEGYM_FUZZ=ON -DSAFEGYM_BUILD_TESTS=ON -DSAFEGYM_WITH_PYTHON=OFF -DSAFEGYM_BUILD_BENCH=OFF \
    >"$build_dir/configure.log" 2>&1 || { cat "$build_dir/configure.log" >&2; exit 1; }
}
