// SPDX-License-Identifier: MIT
/// @file Topological improvement of a finished tetrahedral mesh: edge removal and 2-3 face flips
/// around its worst tetrahedra, keeping every node and every boundary, interface and contact
/// triangle, so that tags and periodic node pairs are unchanged.
#pragma once

#include <cstddef>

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
