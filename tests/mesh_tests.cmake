# SPDX-License-Identifier: MIT
# Tests of the mesh stage, its exporters and the real-client checks (issue 6).
packforge_test(test_mesh_gmsh SOURCES unit/test_mesh_gmsh.cpp LIBS packforge::mesh)

# Sample meshes of a periodic and two bounded packs in every format: written by one gtest run
# registered as a ctest fixture, then read by the real clients (meshio, OpenFOAM).
set(PACKFORGE_MESH_SAMPLES ${CMAKE_CURRENT_BINARY_DIR}/mesh_samples)
add_executable(test_mesh_samples unit/test_mesh_samples.cpp)
target_link_libraries(test_mesh_samples PRIVATE packforge::exporters GTest::gtest_main packforge::build_flags)
add_test(NAME mesh_write_samples COMMAND test_mesh_samples)
set(PACKFORGE_MESH_SC_SAMPLES ${CMAKE_CURRENT_BINARY_DIR}/mesh_sc_samples)
set_tests_properties(mesh_write_samples PROPERTIES FIXTURES_SETUP mesh_samples LABELS unit
  ENVIRONMENT "PACKFORGE_MESH_SAMPLES=${PACKFORGE_MESH_SAMPLES};PACKFORGE_MESH_SC_SAMPLES=${PACKFORGE_MESH_SC_SAMPLES}")

add_test(NAME mesh_meshio_read
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/python/mesh_meshio_read.py ${PACKFORGE_MESH_SAMPLES})
set_tests_properties(mesh_meshio_read PROPERTIES FIXTURES_REQUIRED mesh_samples LABELS real_client)

add_test(NAME mesh_openfoam_checkmesh
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/python/mesh_openfoam_checkmesh.py ${PACKFORGE_MESH_SAMPLES}
          ${CMAKE_CURRENT_SOURCE_DIR}/openfoam)
set_tests_properties(mesh_openfoam_checkmesh PROPERTIES FIXTURES_REQUIRED mesh_samples LABELS real_client
  ENVIRONMENT "WM_PROJECT_DIR=/usr/share/openfoam")

# dolfinx reads the XDMF with its tags and solves conduction with a DG0 conductivity per cell tag;
# laplacianFoam solves the same problem per cellZone (least-squares gradients, corrected
# Laplacian); k_eff from both agree within the issue's 2 % on the fine sample (h = 1, 24 elements
# per circle; measured 0.8 %; 1.8 % on the coarse one, the two converging from either side).
add_test(NAME mesh_keff_dolfinx_openfoam
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/python/mesh_keff_compare.py ${PACKFORGE_MESH_SAMPLES}/fine_rigid_box
          ${CMAKE_CURRENT_SOURCE_DIR}/openfoam 0.02)
set_tests_properties(mesh_keff_dolfinx_openfoam PROPERTIES FIXTURES_REQUIRED mesh_samples LABELS "real_client;slow"
  ENVIRONMENT "WM_PROJECT_DIR=/usr/share/openfoam")
# One conductivity everywhere: the exact k_eff is 1 and both solvers must give it (P1 is exact for
# the linear solution; the finite-volume scheme is consistent on the non-orthogonal cells).
add_test(NAME mesh_keff_uniform_exact
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/python/mesh_keff_compare.py ${PACKFORGE_MESH_SAMPLES}/rigid_box
          ${CMAKE_CURRENT_SOURCE_DIR}/openfoam 1e-4 --uniform)
set_tests_properties(mesh_keff_uniform_exact PROPERTIES FIXTURES_REQUIRED mesh_samples LABELS real_client
  ENVIRONMENT "WM_PROJECT_DIR=/usr/share/openfoam")

packforge_test(test_mesh_gap SOURCES unit/test_mesh_gap.cpp unit/test_mesh_surface.cpp unit/sphere_patch_lawson.cpp
               LIBS packforge::mesh)
# The merge gap policy: necks, bodies, and meshes of touching particles with both backends.
packforge_test(test_mesh_merge SOURCES unit/test_mesh_merge.cpp LIBS packforge::mesh)
# The graded size function against the brute-force minimum over every sphere.
packforge_test(test_mesh_grading SOURCES unit/test_mesh_grading.cpp LIBS packforge::mesh)
# The volume-conserving step: particle volumes exact after it, pairs matched, bound kept.
packforge_test(test_mesh_volume_conservation SOURCES unit/test_mesh_volume_conservation.cpp LIBS packforge::mesh)
packforge_test(test_mesh_flips SOURCES unit/test_mesh_flips.cpp unit/sphere_patch_lawson.cpp LIBS packforge::mesh)

add_test(NAME mesh_gmsh_read
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/python/mesh_gmsh_read.py ${PACKFORGE_MESH_SAMPLES})
set_tests_properties(mesh_gmsh_read PROPERTIES FIXTURES_REQUIRED mesh_samples LABELS real_client)

# dolfinx_mpc periodic constraints on the periodic sample: conduction with a mean gradient.
add_test(NAME mesh_dolfinx_periodic
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/python/mesh_dolfinx_periodic.py ${PACKFORGE_MESH_SAMPLES}/periodic_box)
set_tests_properties(mesh_dolfinx_periodic PROPERTIES FIXTURES_REQUIRED mesh_samples LABELS "real_client;slow")
# The same on the merged periodic sample (gap policy "merge", bodies crossing the face x = 0):
# every upper-face node constrained, the solution equal to its master's there (about 4 s).
add_test(NAME mesh_dolfinx_periodic_merge
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/python/mesh_dolfinx_periodic.py
          ${PACKFORGE_MESH_SAMPLES}/merge_periodic_box --every-node)
set_tests_properties(mesh_dolfinx_periodic_merge PROPERTIES FIXTURES_REQUIRED mesh_samples LABELS real_client)

# The simple cubic array: the mesh path's k_eff (dolfinx P1 on our meshes at h = 0.2 .. 0.07)
# converges at about second order to the dolfinx reference that the voxel path is checked against.
add_test(NAME mesh_sc_array_convergence
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/python/mesh_sc_convergence.py ${PACKFORGE_MESH_SC_SAMPLES})
set_tests_properties(mesh_sc_array_convergence PROPERTIES FIXTURES_REQUIRED mesh_samples LABELS "real_client;slow")
