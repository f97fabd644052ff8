# SPDX-License-Identifier: MIT
# Compiler warnings and the optional sanitizer build, applied through one interface target.
add_library(packforge_build_flags INTERFACE)
add_library(packforge::build_flags ALIAS packforge_build_flags)
target_compile_options(packforge_build_flags INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
target_include_directories(packforge_build_flags INTERFACE
  ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/generated)
# GCC's -fsanitize=undefined leaves out float-cast-overflow (a double outside the range of the
# integer it is converted to, e.g. a cell index of a huge or NaN coordinate): it is named here.
# It stays recoverable so that a finding inside a third-party header could be suppressed
# (tests/sanitizer/ubsan.supp); scripts/test-sanitized.sh sets halt_on_error=1, so it still fails.
if(PACKFORGE_SANITIZE)
  target_compile_options(packforge_build_flags INTERFACE -fsanitize=address,undefined,float-cast-overflow
    -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(packforge_build_flags INTERFACE -fsanitize=address,undefined,float-cast-overflow)
endif()
