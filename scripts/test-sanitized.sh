#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The test suite under AddressSanitizer and UndefinedBehaviorSanitizer (with LeakSanitizer):
# set-up, a RelWithDebInfo build with -DPACKFORGE_SANITIZE=ON in build-asan/, then ctest there.
# Any sanitizer report aborts the test that triggered it. Extra arguments go to ctest, e.g.
#   bash scripts/test-sanitized.sh -L unit        # the unit tests only (what CI runs)
# The fuzz tests are left out: fuzz/ builds its own sanitized targets with clang.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
build_dir=${PACKFORGE_SANITIZE_BUILD_DIR:-build-asan}
jobs=${PACKFORGE_JOBS:-2}
# -O1 -g1 (line tables only): half the compile CPU of RelWithDebInfo's -O2 -g (app/scene.cpp:
# 6.8 s against 13.4 s), and the sanitizer reports still name file and line. Configured every
# time, so an old build folder picks up these flags; a re-run with unchanged flags rebuilds nothing.
cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPACKFORGE_SANITIZE=ON \
  -DPACKFORGE_BUILD_BENCH=OFF "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG" \
  "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG" >/dev/null
cmake --build "$build_dir" -j "$jobs"

export WM_PROJECT_DIR=/usr/share/openfoam
# Leaks are reported except inside third-party libraries (tests/sanitizer/lsan.supp says which,
# and why); UBSan findings stop the test with a stack.
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$PWD/tests/sanitizer/lsan.supp:print_suppressions=0}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1:suppressions=$PWD/tests/sanitizer/ubsan.supp}
ctest --test-dir "$build_dir" --output-on-failure -j "$jobs" -LE fuzz "$@"
