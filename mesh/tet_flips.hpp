// SPDX-License-Identifier: MIT
/// @file Topological improvement of a finished tetrahedral mesh: edge removal and 2-3 face flips
/// around its worst tetrahedra, keeping every node and every boundary, interface and contact
/// triangle, so that tags and periodic node pairs are unchanged.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "mesh/tet_mesh.hpp"

namespace packforge::mesh {

/// What improve_by_flips did.
struct FlipReport {
  std::size_t candidates = 0;     ///< tetrahedra below the target angle at the start
  std::size_t edge_removals = 0;  ///< edges removed (the n-to-(2n-4) flips, 3-2 and 4-4 included)
  std::size_t face_flips = 0;     ///< 2-3 flips
  std::size_t nodes_inserted = 0; ///< interior nodes inserted where no flip helped
  std::size_t remaining = 0;      ///< tetrahedra still below the target angle at the end
  double min_dihedral_before_deg = 180;
  double min_dihedral_after_deg = 180;
};

/// What make_sphere_patches_convex did.
struct ConvexPatchReport {
  std::size_t reflex_before = 0;  ///< reflex patch edges at the start
  std::size_t flips = 0;          ///< surface edges flipped
  std::size_t reflex_after = 0;   ///< reflex patch edges left (no valid retriangulation of their rings)
};

/// Makes the triangulated sphere patches of a finished mesh convex: Lawson's flips of
/// sphere_surface_flips.hpp (a reflex edge of two triangles of one patch is replaced by the other
/// diagonal of its quadrilateral, until no edge is reflex), each done in the tetrahedral mesh.
///
/// Why here and not on the surface mesh before the volume mesh: gmsh 4.8 can only replace a
/// surface's triangles by clearing the surface and adding nodes and elements again, and every
/// addition rebuilds its node cache over the whole model, which made that quadratic in the pack
/// (168 s of 5 000 spheres' 573 s). Here each flip is local: the tetrahedra round the edge on
/// either side are replaced by the best triangulations of their half rings (the edge removal of
/// improve_by_flips with an open ring), and the fold (a, b, c, d) passes to the particle; every
/// node stays, the two regions keep their volumes up to that of the fold, and the flips of a
/// patch are the same as those before the volume mesh (the convex triangulation of points on a
/// sphere with a fixed boundary is unique up to ties), except where a ring has no valid
/// triangulation (counted in reflex_after).
/// @param mesh a conformal mesh, positively oriented tetrahedra, interface triangles oriented out
///   of their particle; its tetrahedra and triangles are changed in place, tags kept
/// @param triangle_patch for each triangle, the index of its sphere patch in @p centres, or -1 for
///   a triangle that is never flipped (boundary faces, contacts, merged necks); edges between two
///   patches are never flipped
/// @param centres each patch's sphere centre, in the coordinates of the nodes, world units
ConvexPatchReport make_sphere_patches_convex(TetMesh& mesh, const std::vector<std::int32_t>& triangle_patch,
                                             const std::vector<Vec3>& centres);

/// Removes slivers by flips, worst tetrahedron first (the edge removal of Shewchuk, "Two discrete
/// optimization algorithms for the topological improvement of tetrahedral meshes", 2002: the ring
/// of tetrahedra around an edge is replaced by the triangulation of its ring polygon that
/// maximizes the smallest dihedral angle, found by dynamic programming; and the 2-3 flip of a
/// face). A flip is made only when it raises the smallest dihedral angle of the tetrahedra it
/// replaces. Edges and faces of the mesh's triangles are never flipped, and tetrahedra of
/// different regions (material, particle) are never joined, so the surface meshes, every tag and
/// every node stay as they were.
///
/// Slivers with all four nodes on surfaces (a thin particle cap between a face disc and the sphere,
/// a thin binder layer) are the ones a mesher's optimiser leaves, since it moves only interior
/// nodes; flips need no node to move.
/// @param mesh a conformal mesh with positively oriented tetrahedra; changed in place
/// @param target_deg tetrahedra whose smallest dihedral angle is below this are worked on, degrees
/// @param passes sweeps over the tetrahedra below the target
FlipReport improve_by_flips(TetMesh& mesh, double target_deg = 12, int passes = 4);

}  // namespace packforge::mesh
