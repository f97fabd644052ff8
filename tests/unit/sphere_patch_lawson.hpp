// SPDX-License-Identifier: MIT
/// @file The surface-only form of the convex sphere patches (Lawson's flips on a triangulated
/// patch, nothing else), the reference that tet_flips.hpp make_sphere_patches_convex must
/// reproduce in a tetrahedral mesh. It ran on gmsh's surface mesh until gmsh 4.8's cost of
/// re-adding each surface (proportional to the whole model) moved the flips into the finished
/// mesh; the library no longer needs it, the tests do.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "packer/vec3.hpp"

namespace packforge::mesh::testing {

/// Flips interior edges of a triangulated patch of a sphere surface until no edge is reflex.
///
/// Why: a surface mesher working in a sphere's (u, v) parameter plane leaves some edges whose two
/// triangles fold outward (the fourth vertex lies outside the plane of the other three). The
/// four vertices of such a pair lie on the sphere, so their tetrahedron is a sliver, and it sits
/// in the binder next to the particle where no 3D optimiser can remove it (every vertex is a
/// surface vertex). For points on a sphere the convex triangulation is the Delaunay one
/// (the circumcircle of a triangle on the sphere is the sphere's intersection with its plane), so
/// Lawson's flips (Lawson 1977; Edelsbrunner, "Geometry and Topology for Mesh Generation", ch. 2)
/// with "d outside the plane of abc" as the non-Delaunay test end with every edge convex.
///
/// Edges on the patch boundary (used by one triangle) are never flipped; a flip that would fold a
/// triangle or duplicate an edge is skipped.
/// @param nodes coordinates indexed by the triangles' entries, world units
/// @param triangles the patch, each triangle with its normal (b - a) x (c - a) pointing away from
///   @p centre; rewritten in place, orientation kept
/// @param centre the sphere's centre, world units
/// @return the number of flips made
std::size_t make_sphere_patch_convex(const std::vector<Vec3>& nodes,
                                     std::vector<std::array<std::uint32_t, 3>>& triangles, const Vec3& centre);

}  // namespace packforge::mesh::testing
