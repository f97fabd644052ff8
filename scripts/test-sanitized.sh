#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The test suite under AddressSanitizer and UndefinedBehaviorSanitizer (with LeakSanitizer):
# set-up, a sanitized build (-DPACKFORGE_SANITIZE=ON, -O1 -g1) in build-asan/, then ctest there.
# Any sanitizer report aborts the test that triggered it. Extra arguments go to ctest, e.g.
#   bash scripts/test-sanitized.sh -L unit        # the unit tests only
# The fuzz tests are left out: fuzz/ builds its own sanitized targets with clang.
#   bash scripts/test-sanitized.sh --packer       # what scripts/test.sh (CI) runs, see below
# --packer builds and runs only the test programs of packforge::packer (the pack model, the
# Lubachevsky-Stillinger engine with its event queue and cell tree, the statistics): nothing of
# CGAL, OpenVDB, gmsh or HDF5 to compile, so it costs about 2.4 min of CPU from a fresh clone
# where the whole sanitized suite costs about 30 (bench/README.md, "Sanitized test suite").
# Each program runs once with all its cases; extra arguments go to every program.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
build_dir=${PACKFORGE_SANITIZE_BUILD_DIR:-build-asan}
jobs=${PACKFORGE_JOBS:-2}
packer_only=0
if [[ ${1:-} == --packer ]]; then
  packer_only=1
  shift
fi
# -O1 -g1 (line tables only): half the compile CPU of RelWithDebInfo's -O2 -g (app/scene.cpp:
# 6.8 s against 13.4 s), and the sanitizer reports still name file and line. Configured every
# time, so an old build folder picks up these flags; a re-run with unchanged flags rebuilds nothing.
cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPACKFORGE_SANITIZE=ON \
  -DPACKFORGE_BUILD_BENCH=OFF "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG" \
  "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG" >/dev/null
if ((packer_only)); then
  # The fast test programs that link the packer library alone; tests/CMakeLists.txt writes the list.
  mapfile -t packer_tests < "$build_dir/packer_unit_tests.txt"
  if ((${#packer_tests[@]} == 0)); then
    echo "sanitized packer tests: $build_dir/packer_unit_tests.txt lists no program" >&2
    exit 1
  fi
  cmake --build "$build_dir" -j "$jobs" --target "${packer_tests[@]}"
else
  cmake --build "$build_dir" -j "$jobs"
fi

export WM_PROJECT_DIR=/usr/share/openfoam
# Leaks are reported except inside third-party libraries (tests/sanitizer/lsan.supp says which,
# and why); UBSan findings stop the test with a stack.
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$PWD/tests/sanitizer/lsan.supp:print_suppressions=0}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1:suppressions=$PWD/tests/sanitizer/ubsan.supp}
if ((packer_only)); then
  failed=()
  for t in "${packer_tests[@]}"; do
    echo "sanitized: $t"
    "$build_dir/tests/$t" --gtest_brief=1 "$@" || failed+=("$t")
  done
  if ((${#failed[@]})); then
    echo "sanitized packer tests: ${#failed[@]} of ${#packer_tests[@]} programs FAILED: ${failed[*]}"
    exit 1
  fi
  echo "sanitized packer tests: all ${#packer_tests[@]} programs passed"
  exit 0
fi
ctest --test-dir "$build_dir" --output-on-failure -j "$jobs" -LE fuzz "$@"
