// SPDX-License-Identifier: MIT
/// @file The CGAL Mesh_3 backend of the mesh stage (rigid boxes and cylinders with rigid ends);
/// internal to packforge::mesh. Its one translation unit holds the heavy Mesh_3 instantiation.
#pragma once

#include "mesh/gap_policy.hpp"
#include "mesh/mesh_options.hpp"
#include "mesh/tet_mesh.hpp"
#include "packer/pack.hpp"
#include "packer/progress.hpp"

namespace packforge::mesh::detail {

/// Meshes @p pack at the radii of @p decision with CGAL Mesh_3: a labeled implicit domain
/// (0 outside, 1 binder, 2 + i inside particle i or a neck it owns under the merge policy) with
/// the domain's edges (box edges, cylinder end circles) and the necks' circles on their spheres as
/// polyline features, box edges meeting at bit-identical corners; perturb and exude when
/// options.optimize. Surface size follows the curvature rule through facet_distance.
/// Known limitation: two calls in one process can give slightly different meshes (seen: 15 203
/// and 15 210 tetrahedra) even with CGAL's default generator reseeded; Mesh_3 seems to order some
/// work by handle address. The gmsh backend is deterministic (tested).
/// @throws ScenarioError for a periodic domain (use gmsh); GeometryError when CGAL fails;
///   Cancelled when @p progress asks before meshing starts
TetMesh mesh_with_cgal(const Pack& pack, const GapDecision& decision, const MeshOptions& options,
                       Progress& progress);

}  // namespace packforge::mesh::detail
