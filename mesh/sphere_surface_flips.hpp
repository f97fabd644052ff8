// SPDX-License-Identifier: MIT
/// @file The reflex-edge test of a sphere surface's triangulation: the rule by which
/// tet_flips.hpp make_sphere_patches_convex makes each particle's surface patches convex.
///
/// Why convex: a surface mesher working in a sphere's (u, v) parameter plane leaves some edges
/// whose two triangles fold outward (the fourth vertex lies outside the plane of the other three).
/// The four vertices of such a pair lie on the sphere, so their tetrahedron is a sliver in the
/// binder next to the particle, where no 3D optimiser can remove it (every vertex is a surface
/// vertex). For points on a sphere the convex triangulation is the Delaunay one, so Lawson's flips
/// (Lawson 1977; Edelsbrunner, "Geometry and Topology for Mesh Generation", ch. 2) with this test
/// as the non-Delaunay test end with every edge convex.
#pragma once

#include "packer/vec3.hpp"

namespace packforge::mesh {

/// Whether the edge shared by triangles (a, b, c) and (b, a, d), both with outward normals, is
/// reflex: d lies on the outer side of the plane of (a, b, c), beyond a relative tolerance.
bool is_reflex_edge(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);

}  // namespace packforge::mesh
