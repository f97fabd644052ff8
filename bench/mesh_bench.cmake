# SPDX-License-Identifier: MIT
# Benchmark of the mesh stage (issue 6): run time against error for several element sizes.
add_executable(bench_mesh bench_mesh.cpp)
target_link_libraries(bench_mesh PRIVATE packforge::mesh packforge::build_flags)
# The gap policies compared ("shrink", "merge") on one pack (a pack file or the RSA pack above).
add_executable(bench_mesh_merge bench_mesh_merge.cpp)
target_link_libraries(bench_mesh_merge PRIVATE packforge::exporters packforge::build_flags)
# Accuracy: the simple cubic array (or the RSA pack) meshed and written for dolfinx
# (bench/bench_mesh_accuracy.py computes k_eff and its error against the reference).
add_executable(bench_mesh_accuracy bench_mesh_accuracy.cpp)
target_link_libraries(bench_mesh_accuracy PRIVATE packforge::exporters packforge::build_flags)
