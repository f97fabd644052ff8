# SPDX-License-Identifier: MIT
# Tests of the Lubachevsky-Stillinger packer (issue 3); included from tests/CMakeLists.txt.
packforge_test(test_ls_units
  SOURCES unit/test_ls_event_queue.cpp unit/test_ls_collision_time.cpp unit/test_ls_candidate_batch.cpp
    unit/test_ls_cell_tree.cpp unit/test_ls_huge_pages.cpp
  LIBS packforge::packer)
packforge_test(test_ls_oracle
  SOURCES unit/test_ls_oracle.cpp
  LIBS packforge::packer)
packforge_test(test_ls_queue_bound
  SOURCES unit/test_ls_queue_bound.cpp unit/test_ls_search_completeness.cpp unit/test_ls_neighbour_lists.cpp
  LIBS packforge::packer)
packforge_test(test_ls_pack
  SOURCES unit/test_ls_pack.cpp
  LIBS packforge::packer)
packforge_test(test_ls_published
  SOURCES unit/test_ls_published.cpp
  LIBS packforge::packer
  LABELS slow)
packforge_test(test_ls_checkpoint
  SOURCES unit/test_ls_checkpoint.cpp
  LIBS packforge::packer)
packforge_test(test_ls_oracle_long
  SOURCES unit/test_ls_oracle_long.cpp
  LIBS packforge::packer
  LABELS slow)
packforge_test(test_ls_neighbour_lists_stress
  SOURCES unit/test_ls_neighbour_lists_stress.cpp
  LIBS packforge::packer)
packforge_test(test_ls_neighbour_lists_jamming
  SOURCES unit/test_ls_neighbour_lists_jamming.cpp
  LIBS packforge::packer
  LABELS slow)
packforge_test(test_ls_layer_search
  SOURCES unit/test_ls_layer_search.cpp
  LIBS packforge::packer)
