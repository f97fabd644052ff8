// SPDX-License-Identifier: MIT
/// @file The mesh stage: a conformal tetrahedral mesh of a pack, tagged by material and particle,
/// periodic where the pack is.
///
/// Usage (the scene's [mesh] section maps onto MeshOptions field by field):
/// @code
///   mesh::MeshOptions options{.backend = mesh::parse_backend(section.backend),
///                             .element_size = section.element_size,
///                             .min_gap = section.min_gap,
///                             .gap_policy = mesh::parse_gap_policy(section.gap_policy),
///                             .cutoff_diameter = section.cutoff_diameter.value_or(0.0)};
///   mesh::MeshResult result = mesh::mesh_pack(pack, options, progress);
///   exporters::write_meshes(folder, "pack", result, section.formats);  // exporters/meshes/mesh_writers.hpp
/// @endcode
#pragma once

#include "mesh/gap_policy.hpp"
#include "mesh/mesh_options.hpp"
#include "mesh/mesh_quality.hpp"
#include "mesh/tet_flips.hpp"
#include "mesh/tet_mesh.hpp"
#include "mesh/volume_conserving_surfaces.hpp"
#include "packer/pack.hpp"
#include "packer/progress.hpp"

namespace packforge::mesh {

/// A mesh with what the gap policy changed and how good the elements are.
struct MeshResult {
  TetMesh mesh;
  GapDecision gaps;        ///< radii meshed, volume fraction change per material
  QualityReport quality;   ///< dihedral angles, radius ratios, inverted elements
  FlipReport flips;        ///< what the sliver removal after the backend did (tet_flips.hpp)
  std::vector<double> exact_volumes;  ///< per material, of the spheres as meshed (world units^3)
  std::vector<double> mesh_volumes;   ///< per material, sum of tetrahedron volumes
  /// Per material, the sum of tetrahedron volumes before the volume-conserving step (equal to
  /// mesh_volumes when MeshOptions::conserve_particle_volume is off).
  std::vector<double> mesh_volumes_before_conservation;
  VolumeConservationReport conservation;  ///< what the volume-conserving step did (if on)
  double seconds = 0;      ///< wall time of the backend
};

/// Meshes @p pack. Not re-entrant with the gmsh backend (gmsh is one global state per process):
/// call it from one thread at a time.
/// @param pack a well-formed pack in a periodic box, rigid box or cylinder (world units)
/// @param options see MeshOptions; the gmsh backend handles every domain, the cgal backend rigid
///   boxes and cylinders with rigid ends (ScenarioError otherwise)
/// @param progress reports "meshing" and is polled for cancellation
/// @throws ScenarioError for invalid options; GeometryError for a malformed pack or when the
///   backend fails; Cancelled when @p progress asks
MeshResult mesh_pack(const Pack& pack, const MeshOptions& options, Progress& progress);

/// The exact volume of each material after the gap policy (spheres at their meshed radii and,
/// under merge, the necks in their owners' materials; the binder the rest of the domain), world units cubed, indexed like decision.materials.
std::vector<double> exact_material_volumes(const Pack& pack, const GapDecision& decision);

}  // namespace packforge::mesh
