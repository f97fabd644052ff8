// SPDX-License-Identifier: MIT
/// @file The gmsh (OpenCASCADE) backend of the mesh stage; internal to packforge::mesh.
#pragma once

#include "mesh/gap_policy.hpp"
#include "mesh/mesh_options.hpp"
#include "mesh/tet_mesh.hpp"
#include "packer/pack.hpp"
#include "packer/progress.hpp"

namespace packforge::mesh::detail {

/// Meshes @p pack at the radii of @p decision with gmsh: the pack's conformal OpenCASCADE model
/// (gmsh_geometry.hpp: the domain's faces cut by the spheres and periodic images that reach its
/// boundary, the enclosed spheres as holes of the binder), opposite periodic faces made periodic
/// (setPeriodic, matched by bounding box), and the mesh copied out into a TetMesh (triangles
/// oriented, periodic pairs not yet filled).
/// @param pack a well-formed periodic box, rigid box or cylinder pack
/// @param decision the output of apply_gap_policy for @p pack
/// @param options element_size, elements_per_circle, optimize
/// @throws GeometryError when gmsh fails; Cancelled when @p progress asks
TetMesh mesh_with_gmsh(const Pack& pack, const GapDecision& decision, const MeshOptions& options,
                       Progress& progress);

}  // namespace packforge::mesh::detail
