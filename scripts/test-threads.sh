#!/usr/bin/env bash
# The tests that run threads (the VectorEnv and its worker pool, async send/recv, vectorised and multi-threaded
# training, the sweep's worker processes, rendering in workers, several Python threads on one env) under
# ThreadSanitizer (gcc's). Builds only those test programs, the CLI they call and the Python module into BUILD_DIR
# (default build-tsan/), benchmarks off. The Python tests run in Debian's python3 with the TSan runtime preloaded:
# the interpreter is not instrumented, but its GIL is a pthread lock, which TSan sees.
# Suppressions: tests/sanitizers/tsan.supp, third-party libraries only, each with its reason. docs/testing.md gives
# the time this takes. Extra arguments go to ctest.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${BUILD_DIR:-$root/build-tsan}"
jobs="${JOBS:-$(nproc)}"
# The programs whose tests start threads or worker processes.
tests=(test_vector_env test_vectorised_training test_harness_cli test_train_resume test_navigation_vision)
mkdir -p "$build_dir"
start=$(date +%s)
cmake -S "$root" -B "$build_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" \
  -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g1" -DSAFEGYM_SANITIZE=thread -DSAFEGYM_WITH_PYTHON=ON \
  -DSAFEGYM_BUILD_BENCH=OFF >"$build_dir/configure.log" 2>&1 || { cat "$build_dir/configure.log" >&2; exit 1; }
cmake --build "$build_dir" -j "$jobs" --target "${tests[@]}" safegym_python
built=$(date +%s)
export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:suppressions=$root/tests/sanitizers/tsan.supp"
cd "$build_dir"
pattern="$(IFS='|'; echo "^(${tests[*]}):")"
status=0
# Left out: test_navigation_vision's case that builds every Vision id one after another on one thread. It starts no
# thread; after some dozens of GL contexts made on that thread, TSan's deadlock detector stops the process ("CHECK
# failed: n_all_locks_ < 64", in a lock MuJoCo's mj_loadXML takes): in its view the thread then holds 64 locks, taken
# and released inside libraries built without TSan (Mesa, LLVM, MuJoCo). scripts/test.sh runs the case.
ctest --output-on-failure --no-tests=error -j "$jobs" -R "$pattern" -E "every Vision id builds" "$@" || status=$?
# Python: several threads on one Env and one VectorEnv, and the VectorEnv's own worker threads.
LD_PRELOAD="$(gcc -print-file-name=libtsan.so.2)" PYTHONPATH="$build_dir/python" PYTHONDONTWRITEBYTECODE=1 \
  SAFEGYM_CLI="$build_dir/apps/safegym" /usr/bin/python3 -m pytest -q -p no:cacheprovider \
  "$root/python/tests/test_errors.py" "$root/python/tests/test_vector_env.py" -k "thread or vector" || status=$?
echo "test-threads: build $((built - start)) s, tests $(($(date +%s) - built)) s"
exit $status
