# SPDX-License-Identifier: MIT
# packforge::packer: the pack model, the Lubachevsky-Stillinger packer and pack statistics.
# Depends on the standard library and fmt only.
add_library(packforge_packer STATIC
  domain.cpp
  length_unit.cpp
  pack.cpp
  pack_measures.cpp
  pack_validator.cpp
  pair_search.cpp
  population.cpp
  size_distribution.cpp
  species.cpp
)
add_library(packforge::packer ALIAS packforge_packer)
target_link_libraries(packforge_packer PUBLIC packforge::build_flags fmt::fmt)

# Pack statistics (issue 4): n_c(X), g(r), g_ij, wall-layer densities, reference lattices.
add_subdirectory(stats)
# The Lubachevsky-Stillinger packer (issue 3).
target_sources(packforge_packer PRIVATE
  cell_tree.cpp
  event_queue.cpp
  ls_candidate_batch.cpp
  ls_checkpoint.cpp
  ls_collision_rule.cpp
  ls_engine.cpp
  ls_initial_state.cpp
  ls_pack.cpp
)
# The vector kernels of the candidate test must round as the scalar code does: no fused
# multiply-adds (see ls_candidate_batch.cpp).
set_source_files_properties(ls_candidate_batch.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
