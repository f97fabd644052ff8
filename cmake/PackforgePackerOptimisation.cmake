# SPDX-License-Identifier: MIT
# How the packer library is compiled for speed (issue 3: events per CPU second): for the building
# machine's CPU and with link-time optimisation. Neither may change a result: the packer's
# floating-point operations are never contracted into fused multiply-adds (which round once
# instead of twice), so every setting gives the same event sequences and packs to the bit
# (`bench_packer fingerprint`; bench/README.md "Packer", session 7, for the figures and for
# profile-guided optimisation, which was slower and is not offered).
include_guard(GLOBAL)
include(CheckCXXCompilerFlag)
include(CheckIPOSupported)

option(PACKFORGE_NATIVE "Compile the packer library for this machine's CPU (-march=native)" ON)
option(PACKFORGE_PACKER_LTO "Link-time optimisation of the packer library" ON)

# Applies the settings above to the packer library @p target.
function(packforge_optimise_packer target)
  target_compile_options(${target} PRIVATE -ffp-contract=off)
  if(PACKFORGE_NATIVE)
    check_cxx_compiler_flag(-march=native PACKFORGE_HAVE_MARCH_NATIVE)
    if(PACKFORGE_HAVE_MARCH_NATIVE)
      target_compile_options(${target} PRIVATE -march=native)
    endif()
  endif()
  # Not with the sanitizers: their builds are for finding faults, and LTO would only slow them.
  if(PACKFORGE_PACKER_LTO AND NOT PACKFORGE_SANITIZE)
    check_ipo_supported(RESULT lto_ok OUTPUT lto_why LANGUAGES CXX)
    if(lto_ok)
      set_property(TARGET ${target} PROPERTY INTERPROCEDURAL_OPTIMIZATION ON)
    else()
      message(STATUS "packforge: no link-time optimisation of the packer (${lto_why})")
    endif()
  endif()
endfunction()
