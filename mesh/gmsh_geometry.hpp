// SPDX-License-Identifier: MIT
/// @file The OpenCASCADE model of a pack for the gmsh backend: the domain solid, the spheres and
/// their periodic images, cut into conformal volumes each labelled binder or particle. Internal
/// to packforge::mesh (gmsh's global model is the output).
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>

#include "mesh/gap_policy.hpp"
#include "packer/pack.hpp"
#include "packer/progress.hpp"

namespace packforge::mesh::detail {

/// What one volume of the model is.
struct Piece {
  std::int32_t material = 0;   ///< index into GapDecision::materials (0 binder)
  std::int32_t particle = -1;  ///< particle index in the pack, -1 for binder
  Vec3 centre;  ///< centre of the sphere (or periodic image) this piece is part of, world units
};

/// The model that build_pack_geometry left in gmsh (synchronized).
struct PackGeometry {
  std::map<int, Piece> volume_piece;  ///< gmsh volume tag -> what it is
  std::size_t fragmented = 0;  ///< spheres and images that cut the domain's boundary
  std::size_t enclosed = 0;    ///< spheres added as holes of the binder volume, no boolean
};

/// Builds the pack's conformal volumes in gmsh's current model (OpenCASCADE kernel).
///
/// The 3-D OpenCASCADE fragment of the domain solid with every sphere costs more than linearly
/// in the number of spheres that cut the boundary (it sorts all faces into solids; seen: 52 s
/// CPU for 1 502 cutting spheres), so when the gap policy has separated every pair of spheres by
/// more than @p margin the model is built from surfaces instead:
/// - a sphere clear of the boundary by more than @p margin cuts nothing: it is its own volume,
///   and its surface is a hole shell of the binder;
/// - the domain's faces are fragmented (2-D) with the surfaces of the spheres that reach the
///   boundary and their periodic images that reach into the domain (6.7 s for those 1 502);
///   each image's cap is the volume bounded by its surface pieces inside the domain and the
///   face discs inside it; the binder's outer shell is the face pieces outside every sphere and
///   the caps' spherical pieces.
/// Neighbouring volumes share their faces, so the mesh is conformal. Without that separation
/// the domain solid is fragmented with every sphere and image (3-D), as before.
/// @param pack the pack (domain, centres wrapped or not), world units
/// @param decision radii to mesh (0: not meshed), material per particle, min_gap applied
/// @param margin the clearance from the boundary, and the least pair gap, above which the
///   surface construction is used, world units (a few hundred times the geometry tolerance)
/// @param progress polled for cancellation
/// @throws GeometryError where a sphere covers a whole face of the domain; Cancelled when
///   @p progress asks; whatever gmsh throws
PackGeometry build_pack_geometry(const Pack& pack, const GapDecision& decision, double margin, Progress& progress);

}  // namespace packforge::mesh::detail
