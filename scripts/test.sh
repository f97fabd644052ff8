#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The whole test suite: set-up and build (scripts/build.sh), the packer's unit tests under
# AddressSanitizer + UndefinedBehaviorSanitizer + LeakSanitizer (scripts/test-sanitized.sh
# --packer, build-asan/; about 2 minutes more from a fresh clone), then every ctest case of the
# Release build. ctest's summary line ("100% tests passed, 0 tests failed out of N") is printed
# last, followed by one line only when the sanitized tests failed. Extra arguments go to ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
build_dir=${PACKFORGE_BUILD_DIR:-build}
sanitized=0
bash scripts/test-sanitized.sh --packer || sanitized=$?
# Real-client tools (OpenFOAM v1912 reads its installation from here; see shared toolchain notes).
export WM_PROJECT_DIR=/usr/share/openfoam
status=0
ctest --test-dir "$build_dir" --output-on-failure -j "${PACKFORGE_JOBS:-2}" "$@" || status=$?
if ((sanitized)); then
  echo "The sanitized packer tests failed (scripts/test-sanitized.sh --packer, output above)."
  exit 1
fi
exit "$status"
