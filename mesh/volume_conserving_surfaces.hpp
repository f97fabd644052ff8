// SPDX-License-Identifier: MIT
/// @file Volume-conserving particle surfaces: a step on the finished tetrahedral mesh (any
/// backend) that moves each particle's interface nodes outward until the particle's meshed volume
/// equals its sphere's. Surface nodes on a sphere make an inscribed polyhedron, short by about
/// the mean chord sag times the area (7.1 % of the volume at 12 elements per circle, 4.6 % at 16;
/// bench/README.md "Meshes"), which would otherwise undo the gap policy's 1 % volume budget.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "mesh/tet_mesh.hpp"

namespace packforge::mesh {

/// What the volume-conserving step did.
struct VolumeConservationReport {
  std::size_t particles = 0;      ///< particles whose volume was corrected (nodes moved)
  std::size_t left_with_necks = 0;  ///< left as they are: they share nodes with another particle
  std::size_t left_on_walls = 0;  ///< left as they are: their surface meets a rigid wall
  /// Particles for which some nodes were held back (their tetrahedra would have broken the
  /// quality bound) and the rest moved further: their volume is still exact.
  std::size_t held_back = 0;
  /// Particles whose move was halved until the bound held: their volume stays short.
  std::size_t limited = 0;
  std::size_t moved_nodes = 0;
  double largest_move = 0;  ///< longest node displacement, world units
  /// Largest |V_mesh / V_exact - 1| over the particles considered, before and after the step
  /// (the particles left as they are included).
  double largest_error_before = 0;
  double largest_error_after = 0;
  /// Largest |V_mesh / V_exact - 1| over the limited particles after the step (0 when none).
  double largest_limited_error = 0;
  /// The least dihedral angle every tetrahedron touching a moved node keeps, degrees.
  double min_dihedral_bound_deg = 0;
  /// The least radius ratio (mesh_quality.hpp) every tetrahedron touching a moved node keeps.
  double min_radius_ratio_bound = 0;
};

/// Moves each particle's interface nodes outward so that the particle's meshed volume (its
/// tetrahedra, periodic images included) equals the volume of its sphere.
///
/// Node i of particle p's interface (radius R) moves by delta_i = alpha_p * s_i along the radial
/// direction from p's centre, or from the centre of the periodic image it belongs to, with
/// s_i = mean e^2 / (8 R) over its incident interface edges e, the sag of a chord of length e
/// below the sphere: nodes of the fine surface elements in the thin gaps barely move, the coarse
/// ones most, which is where the inscribed polyhedron lies deepest. The volume is a cubic in
/// alpha_p (every node moves linearly with it); alpha_p is found by the secant method to 1e-12
/// relative. A node on one planar face of the domain (a cap circle where the sphere crosses a
/// periodic face) moves within that face, along the circle's radius, by delta_i R / rho (rho the
/// circle's radius, the factor capped at 2; the gap policy keeps crossings steeper than 30 deg):
/// to first order it then lies at R + delta_i from the centre like its neighbours on the sphere.
/// The nodes of a periodic pair (or of a chain across the faces) get one displacement vector, so
/// x(slave) = x(master) + L e_axis still holds. Nodes on a domain edge, corner or the cylinder
/// wall, and nodes of two particles (the merge policy's necks and contact surfaces), do not move;
/// a particle with such a shared node is left as it is, as is one whose surface meets a rigid
/// wall (its exact volume is not a sphere's; the gap policy keeps particles off rigid walls).
///
/// Safety: every tetrahedron touching a moved node must stay positively oriented with its
/// smallest dihedral angle at least @p bound_deg, by default the mesh's smallest before the step,
/// and its radius ratio at least the mesh's smallest before the step, so that the step never
/// lowers either extreme (a bound of 5 deg let the 500-sphere pack at 12 elements per circle fall
/// from 9.40 to 5.01 deg; bench/README.md "Session 7"); a tetrahedron already below a bound may
/// not get worse. Where
/// a tetrahedron fails, its moved nodes are held back and alpha_p solved again for the others (up
/// to four rounds); should it still fail, alpha_p is halved until the bound holds (the particle's
/// volume then stays short, and it is counted as limited). Particles are taken in index order,
/// each check seeing the nodes already moved, so the bound holds in the final mesh.
/// Binder tetrahedra lose what the particles gain: the domain's volume is unchanged.
/// @param mesh a mesh whose periodic_pairs are matched; nodes are moved in place
/// @param centres per pack particle, the centre it was meshed at, world units
/// @param radii per pack particle, the radius it was meshed at (0: not meshed), world units
/// @param leave per pack particle, true to leave it as it is (empty: none), e.g. merged particles
/// @param bound_deg the least dihedral angle of a tetrahedron touching a moved node, degrees
///   (empty: the mesh's smallest before the step); one already below it may not get worse
/// @throws InternalError when the arrays do not match the mesh's particles
VolumeConservationReport conserve_particle_volumes(TetMesh& mesh, const std::vector<Vec3>& centres,
                                                   const std::vector<double>& radii, const std::vector<bool>& leave,
                                                   std::optional<double> bound_deg = std::nullopt);

/// Each particle's meshed volume: the sum of its tetrahedra's volumes, indexed by pack particle
/// (mesh.particle_count entries), world units cubed.
std::vector<double> particle_volumes(const TetMesh& mesh);

}  // namespace packforge::mesh
