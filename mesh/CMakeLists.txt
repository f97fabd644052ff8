# SPDX-License-Identifier: MIT
# packforge::mesh: conformal tetrahedral meshes of a pack (gmsh and CGAL backends).
add_library(packforge_mesh STATIC library_version.cpp)
add_library(packforge::mesh ALIAS packforge_mesh)
target_link_libraries(packforge_mesh PUBLIC packforge::packer PRIVATE CGAL::CGAL gmsh::gmsh Eigen3::Eigen)

# The mesh data structure, options, gap policy and quality: no meshing library in these.
target_sources(packforge_mesh PRIVATE
  tet_mesh.cpp
  mesh_options.cpp
  gap_policy.cpp
  gap_merge.cpp
  periodic_nudge.cpp
  mesh_quality.cpp
  periodic_pairs.cpp
  gap_sizing.cpp
  site_grid.cpp
  interface_grading.cpp
  sphere_surface_flips.cpp
  tet_flips.cpp
  volume_conserving_surfaces.cpp
  mesh_pack.cpp
)
# The gmsh (OpenCASCADE) backend, in its own translation unit.
target_sources(packforge_mesh PRIVATE gmsh_backend.cpp gmsh_geometry.cpp gmsh_necks.cpp)
# The CGAL Mesh_3 backend, in its own translation unit (about a minute to compile).
target_sources(packforge_mesh PRIVATE cgal_backend.cpp)
